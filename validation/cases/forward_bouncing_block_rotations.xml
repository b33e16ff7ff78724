<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="BouncingBlock forward simulation against OpenSim 4.6: rotations"
    description="OpenSim's BouncingBlock converted from its .osim file (point-on-line constraints, Hunt-Crossley heel contact, point-to-point spring, knee coordinate limit force, hip bushing; no muscles), 1 s from OpenSim's default state, integrated by CVODE at rtol 1e-8; its rotations (the block's z rotation, the two leg pins) against OpenSim 4.6's run.">
  <computation kind="forward_simulation" scenario="validation/scenarios/bouncing_block.xml"
      columns="zRotation.q pin1_rot.q pin2_rot.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_bouncing_block.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forces.py, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits"/>
  <metric kind="max_abs" tolerance="1e-3"
      reason="the issue's bound for rotations (1e-3 rad): both integrators run at 1e-8; what remains is two integrators stepping through the stiff heel contact (1e8 N/m^2)"/>
</validation_case>
