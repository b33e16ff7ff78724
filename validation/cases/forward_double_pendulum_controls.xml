<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="DoublePendulum driven by its CoordinateActuators against OpenSim 4.6"
    description="OpenSim's DoublePendulum converted from its .osim file (strictly: its two CoordinateActuators are kept), the actuators at constant controls 3 and -1.5 (3 and -1.5 N m) for 1 s from the file's default pose, integrated by CVODE at rtol 1e-8; both joint angles against OpenSim 4.6's run with a PrescribedController of the same constants.">
  <computation kind="forward_simulation" scenario="validation/scenarios/double_pendulum_constant_controls.xml"
      columns="q1.q q2.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_double_pendulum.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py double_pendulum, PrescribedController with Constant controls Torq1 3 and Torq2 -1.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="q1.q q2.q" tolerance="1e-6"
      reason="two rigid bodies and two constant torques, no muscle model: both integrators run at 1e-8 over 1 s, so the angles agree to about 1e-7 rad; 1e-6 rad leaves a factor of ten for the integrators' error"/>
</validation_case>
