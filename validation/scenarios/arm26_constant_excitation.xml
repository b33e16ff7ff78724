<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's Arm26 (shoulder and elbow, six muscles wrapping cylinders and ellipsoids) with
     every muscle excited at 0.5 for 1 s from OpenSim's default state: the conditions of
     validation/reference/generate_osim_forward.py arm26. Initial activations are the .osim
     file's default_activation (the validation case takes them from the converted file). -->
<scenario name="arm26_constant_excitation" version="1">
  <model file="../../../shared/models/opensim/Arm26/arm26.osim"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.5"/>
</scenario>
