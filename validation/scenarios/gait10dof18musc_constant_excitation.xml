<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's Gait10dof18musc (two legs and a torso, eighteen muscles, pelvis free in the sagittal plane) with
     every muscle excited at 0.5 for 1 s from OpenSim's default state: the conditions of
     validation/reference/generate_osim_forward.py. Initial activations are the .osim file's
     default_activation (the validation case takes them from the converted file). -->
<scenario name="gait10dof18musc_constant_excitation" version="1">
  <model file="../../../shared/models/opensim/Gait10dof18musc/gait10dof18musc.osim"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.5"/>
</scenario>
