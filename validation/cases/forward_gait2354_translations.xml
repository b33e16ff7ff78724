<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Gait2354 forward simulation against OpenSim 4.6: pelvis translation"
    description="The run of forward_gait2354_rotations; the pelvis translations against OpenSim 4.6's run.">
  <computation kind="forward_simulation" scenario="validation/scenarios/gait2354_constant_excitation.xml"
      columns="pelvis_tx.q pelvis_ty.q pelvis_tz.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_gait2354.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py gait2354, PrescribedController with constant excitation 0.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits; coordinate values only"/>
  <metric kind="max_abs" tolerance="1e-5"
      reason="the issue's bound for translations of the full-body models (1e-5 m)"/>
</validation_case>
