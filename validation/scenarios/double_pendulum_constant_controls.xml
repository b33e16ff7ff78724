<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's DoublePendulum (two pins, no muscles) driven by its two CoordinateActuators
     at constant controls, Torq1 3 and Torq2 -1.5 (optimal_force 1: 3 and -1.5 N m), for 1 s
     from the file's default pose: the conditions of
     validation/reference/generate_osim_forward.py double_pendulum. -->
<scenario name="double_pendulum_constant_controls" version="1">
  <model file="../../../shared/models/opensim/DoublePendulum/double_pendulum.osim"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <controls>
    <constant actuator="Torq1" value="3"/>
    <constant actuator="Torq2" value="-1.5"/>
  </controls>
</scenario>
