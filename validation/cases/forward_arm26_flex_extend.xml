<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="arm26 elbow flexion and extension through its range, with wrapping, against OpenSim 4.6"
    description="OpenSim's arm26 with its wrap objects and the shoulder held at 0: elbow flexors at 0.3 and triceps at 0.05 for 0.5 s, then flexors 0.05 and triceps 0.15 (10 ms ramps); the elbow flexes from 0 to 2.25 rad, where the TRI cylinder wraps the triceps, and extends back to 0.27 rad (contact onset and lift-off on the way). CVODE at rtol 1e-8 against OpenSim 4.6 at accuracy 1e-8.">
  <computation kind="forward_simulation" scenario="validation/scenarios/arm26_flex_extend.xml"
      columns="r_elbow_flex.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_arm26_flex_extend.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py arm26_flex_extend, PrescribedController, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits"/>
  <metric kind="max_abs" tolerance="1e-4"
      reason="the issue's bound for forward runs with wrapping (1e-4 rad): both integrators run at 1e-8, so what remains is the difference between the two implementations of the same models"/>
</validation_case>
