<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="BouncingBlock (weak spring) forward simulation against OpenSim 4.6: block height"
    description="OpenSim's BouncingBlock with its 20 N/m spring converted from its .osim file (point-on-line constraints, Hunt-Crossley heel contact, point-to-point spring, knee coordinate limit force, hip bushing; no muscles), 1 s from OpenSim's default state, integrated by CVODE at rtol 1e-8; the block's height (its y translation; x and z are held by the point-on-line constraint) against OpenSim 4.6's run.">
  <computation kind="forward_simulation" scenario="validation/scenarios/bouncing_block_weak_spring.xml"
      columns="yTranslation.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_bouncing_block_weak_spring.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forces.py, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits"/>
  <metric kind="max_abs" tolerance="1e-4"
      reason="the issue's bound for translations (1e-4 m): both integrators run at 1e-8; what remains is two integrators stepping through the stiff heel contact (1e8 N/m^2)"/>
</validation_case>
