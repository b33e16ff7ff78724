<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="arm26 TRIlong where two of its surfaces touch: against OpenSim 4.6 (report)"
    description="TRIlong of OpenSim's arm26 wraps the TRIlongglen cylinder and the TRIlonghh ellipsoid at once at 90 deg shoulder elevation. OpenSim 4.6 measures such paths with tangent points it has since moved (Point::getLocationInGround caches a wrap point's ground position at its first use; PathWrapPoint::setLocation does not invalidate it): at shoulder 90, elbow 0 its reported length is 0.329506 m while its own final path, measured consistently, is 0.325732 m; ours is 0.325729 m. Reported, not judged: the reference is not exact here (docs/model-format.md, Wrapping).">
  <computation kind="moment_arms" model_file="../shared/models/opensim/Arm26/arm26.osim"
      names="TRIlong" min_wrapping_surfaces="2"/>
  <reference label="OpenSim 4.6" file="../shared/data/published/opensim46_reference_outputs/opensim46_arm26_moment_arms.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): arm26.osim with its wrapping, GeometryPath length and computeMomentArm (SOURCE.txt of opensim46_reference_outputs)"
      details="9 decimals (m)"/>
  <metric kind="max_abs" columns="mt_length_m moment_arm_elbow_m moment_arm_shoulder_m" mode="report_only"
      reason="report only: OpenSim 4.6's multiple-wrap lengths use stale tangent points (see the description)"/>
</validation_case>
