<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Rajagopal2016 forward simulation with wrapping against OpenSim 4.6: pelvis translations"
    description="OpenSim's Rajagopal2016 (80 muscles, 40 wrap cylinders; its 17 CoordinateActuators kept, with no input: control 0, as in OpenSim) with every muscle excited at 0.5 for 0.5 s from OpenSim's default state, falling freely, knees held at 0 and the gastrocnemii over their shank cylinders only (their condyle cylinders removed on both sides): the conditions under which OpenSim 4.6 is exact (validation/reference/generate_osim_forward.py rajagopal2016_exact). CVODE at rtol 1e-8 against OpenSim's Runge-Kutta-Merson at accuracy 1e-8.">
  <computation kind="forward_simulation" scenario="validation/scenarios/rajagopal2016_exact.xml"
      drop_wrap_objects="Gastroc_at_condyles_r Gastroc_at_condyles_l"
      columns="pelvis_tx.q pelvis_ty.q pelvis_tz.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_rajagopal2016_exact.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py rajagopal2016_exact, PrescribedController with constant excitation 0.5, knees locked, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits"/>
  <metric kind="max_abs" tolerance="1e-5"
      reason="the issue's bound for Rajagopal2016 with wrapping (1e-5 m): both integrators run at 1e-8, so what remains is the difference between the two implementations of the same model"/>
</validation_case>
