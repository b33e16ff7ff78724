<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's gait2392_thelen2003muscle.osim: 23 coordinates, 92 Thelen2003Muscles (free pelvis, no ground contact, so it falls)
     with every muscle excited at 0.5 for 1 s from OpenSim's default state: the conditions
     of validation/reference/generate_osim_forward.py gait2392_thelen. Initial activations are the
     .osim file's default_activation (the validation case takes them from the converted file). -->
<scenario name="gait2392_thelen_constant_excitation" version="1">
  <model file="../../../shared/models/opensim/Gait2392_Simbody/gait2392_thelen2003muscle.osim"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.5"/>
</scenario>
