<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Convergence: global error against integrator tolerance (planar arm)"
    description="The muscle-driven planar arm (data/models/planar_arm.xml: three links, nine Millard muscles with elastic tendons) under stepped and sinusoidal excitations, run at rtol = atol from 1e-3 to 1e-8 and compared with the same scenario at 1e-11: the largest joint-angle error over the run. CVODE controls the local error per step; the global error should shrink with the tolerance and stay within a modest factor of it.">
  <computation kind="convergence" scenario="validation/scenarios/planar_arm_convergence.xml"
      relative_tolerances="1e-3 1e-4 1e-5 1e-6 1e-7 1e-8" reference_tolerance="1e-11" error_scale="1"/>
  <reference source="self-convergence: myospace at rtol = atol = 1e-11 (CVODE BDF), whose own error is far below the loosest runs' (the error at 1e-8 bounds it)"/>
  <metric kind="max_ratio" tolerance="250"
      reason="global error per unit of requested tolerance (x 1 rad): CVODE controls the local error per step, so the global error of this short, non-chaotic run is a modest multiple of the tolerance (observed 19 to 195, varying with the step sequence: 195 at rtol 1e-5); a ratio beyond 250 would mean the runs no longer honour their tolerance"/>
</validation_case>
