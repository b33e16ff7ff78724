<?xml version="1.0" encoding="UTF-8"?>
<!-- Rajagopal2016 as in rajagopal2016_constant_excitation.xml (every muscle at 0.5 for 0.5 s
     from OpenSim's default state, falling freely; its CoordinateActuators are kept and get
     no input, control 0, as in OpenSim) with both knees held at 0 (locked in OpenSim,
     a constant prescribed motion here). The validation case also removes the
     gastrocnemii's condyle cylinders, as validation/reference/generate_osim_forward.py
     rajagopal2016_exact does, so that no path has two wraps in contact at once: there, and
     in a moving walker_knee, OpenSim 4.6 is not exact (see that script). -->
<scenario name="rajagopal2016_exact" version="1">
  <model file="../../../shared/models/opensim/Rajagopal2016/Rajagopal2016.osim"/>
  <time start="0" end="0.5"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <prescribed_motion>
    <constant coordinate="knee_angle_r" value="0"/>
    <constant coordinate="knee_angle_l" value="0"/>
  </prescribed_motion>
  <excitations default="0.5"/>
</scenario>
