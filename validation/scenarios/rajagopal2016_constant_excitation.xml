<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's Rajagopal2016 full-body model (39 coordinates, 80 muscles, free pelvis, no
     ground contact, so it falls) with every muscle excited at 0.5 for 0.5 s from OpenSim's
     default state; its CoordinateActuators (torso and arms) are kept and get no input
     (control 0, so no force, as in OpenSim without a controller): the
     conditions of validation/reference/generate_osim_forward.py rajagopal2016. Initial
     activations are the .osim file's default_activation. -->
<scenario name="rajagopal2016_constant_excitation" version="1">
  <model file="../../../shared/models/opensim/Rajagopal2016/Rajagopal2016.osim"/>
  <time start="0" end="0.5"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.5"/>
</scenario>
