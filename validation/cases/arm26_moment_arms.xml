<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="arm26 lengths and moment arms without wrapping against OpenSim 4.6"
    description="OpenSim's arm26 (six muscles: TRIlong, TRIlat, TRImed, BIClong, BICshort, BRA) built from the geometry OpenSim 4.6 exported, with every wrap removed: musculotendon lengths and elbow and shoulder moment arms (-dl/dq, analytic muscle Jacobian) for elbow 0 to 130 deg at shoulder elevation 0, 45, 90 deg.">
  <computation kind="moment_arms" model="arm26_nowrap" bodies_joints="../shared/data/published/opensim46_reference_outputs/arm26_bodies_joints.csv"
      muscles="../shared/data/published/opensim46_reference_outputs/arm26_muscles_and_paths.csv" joint_style="custom"/>
  <reference label="OpenSim 4.6" file="../shared/data/published/opensim46_reference_outputs/opensim46_arm26_nowrap_moment_arms.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): arm26.osim (github.com/mitkof6/task-space data/arm26) with every PathWrap removed, GeometryPath length and computeMomentArm (SOURCE.txt of opensim46_reference_outputs)"
      details="9 decimals (m)"/>
  <metric kind="max_abs" columns="mt_length_m moment_arm_elbow_m moment_arm_shoulder_m" tolerance="1e-6"
      reason="straight-line paths through the same points: exact up to the reference's printed 9 decimals and OpenSim's numerical moment arm; 1e-6 m (a micrometre) is the skeleton step's acceptance level"/>
</validation_case>
