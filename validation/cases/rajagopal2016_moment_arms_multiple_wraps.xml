<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Rajagopal2016 gastrocnemii where both their surfaces touch: against OpenSim 4.6 (report)"
    description="The gastrocnemii of Rajagopal2016 wrap two cylinders; where both are in contact, OpenSim 4.6 measures the path (and its force directions) with tangent points it has since moved (Point::getLocationInGround caches a wrap point's ground position at its first use; PathWrapPoint::setLocation does not invalidate it), so its length is not the length of its own final path and its moment arms come from an unbalanced set of point forces (it reports a moment arm about pelvis_tilt for a muscle that spans only the knee and ankle). Reported, not judged (docs/model-format.md, Wrapping).">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/Rajagopal2016/Rajagopal2016.osim"
      states="validation/reference/opensim46_moment_arms_rajagopal2016_states.csv" min_wrapping_surfaces="2"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_rajagopal2016.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length and Muscle.computeMomentArm at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length moment_arm" mode="report_only"
      reason="report only: OpenSim 4.6's multiple-wrap lengths use stale tangent points (see the description)"/>
</validation_case>
