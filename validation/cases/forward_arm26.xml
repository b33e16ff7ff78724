<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="arm26 forward simulation with wrapping against OpenSim 4.6"
    description="OpenSim's arm26 (six muscles over cylinders and ellipsoids: TRI, TRIlonghh, TRIlongglen, BIClonghh) converted from its .osim file with its wrap objects, every muscle excited at 0.5 for 1 s from OpenSim's default state, integrated by CVODE at rtol 1e-8; shoulder and elbow angles against OpenSim 4.6's run at accuracy 1e-8.">
  <computation kind="forward_simulation" scenario="validation/scenarios/arm26_constant_excitation.xml"
      columns="r_shoulder_elev.q r_elbow_flex.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_arm26.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py arm26, PrescribedController, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits"/>
  <metric kind="max_abs" tolerance="1e-4"
      reason="the issue's bound for forward runs with wrapping (1e-4 rad): both integrators run at 1e-8, so what remains is the difference between the two implementations of the same models"/>
</validation_case>
