<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="arm26 lengths and moment arms with ellipsoid wrapping against OpenSim 4.6"
    description="OpenSim's arm26 converted from its .osim file with its wrap objects: the muscles whose paths wrap an ellipsoid (TRIlong over the TRI cylinder, the TRIlonghh ellipsoid and the TRIlongglen cylinder; BIClong over the BIClonghh ellipsoid, both by the hybrid method): musculotendon lengths and elbow and shoulder moment arms for elbow 0 to 130 deg at shoulder elevation 0, 45, 90 deg, at the poses where at most one of the path's surfaces is in contact (where OpenSim 4.6 is exact: with two in contact its length and force directions use stale tangent points, see docs/model-format.md; those poses are case arm26_moment_arms_multiple_wraps).">
  <computation kind="moment_arms" model_file="../shared/models/opensim/Arm26/arm26.osim"
      names="TRIlong BIClong" max_wrapping_surfaces="1"/>
  <reference label="OpenSim 4.6" file="../shared/data/published/opensim46_reference_outputs/opensim46_arm26_moment_arms.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): arm26.osim with its wrapping, GeometryPath length and computeMomentArm (SOURCE.txt of opensim46_reference_outputs)"
      details="9 decimals (m)"/>
  <metric kind="max_abs" columns="mt_length_m moment_arm_elbow_m moment_arm_shoulder_m" tolerance="1e-5"
      reason="the issue's bound where an ellipsoid is involved: OpenSim's ellipsoid path is an iterative approximation of a surface path (its tangent-point search stops at a tolerance), which both codes reproduce only to that search's convergence"/>
</validation_case>
