<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Arnold2010 paths where two surfaces touch at once: against OpenSim 4.6 (report)"
    description="Where two of a path's surfaces are in contact at once, OpenSim 4.6 measures the path and its force directions with tangent points it has since moved (docs/model-format.md, Wrapping). Reported, not judged.">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim"
      states="validation/reference/opensim46_moment_arms_arnold2010_states.csv" min_wrapping_surfaces="2"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_arnold2010.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length and Muscle.computeMomentArm at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length moment_arm" mode="report_only"
      reason="report only: OpenSim 4.6's multiple-wrap lengths use stale tangent points"/>
</validation_case>
