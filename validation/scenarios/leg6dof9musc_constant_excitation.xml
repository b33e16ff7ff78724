<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's Leg6Dof9Musc (one leg, nine muscles, pelvis free in the sagittal plane) with
     every muscle excited at 0.5 for 1 s from OpenSim's default state: the conditions of
     validation/reference/generate_osim_forward.py. Initial activations are the .osim file's
     default_activation (the validation case takes them from the converted file). -->
<scenario name="leg6dof9musc_constant_excitation" version="1">
  <model file="../../../shared/models/opensim/Leg6Dof9Musc/leg6dof9musc.osim"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.5"/>
</scenario>
