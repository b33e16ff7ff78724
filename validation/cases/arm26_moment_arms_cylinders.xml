<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="arm26 lengths and moment arms with cylinder wrapping against OpenSim 4.6"
    description="OpenSim's arm26 converted from its .osim file with its wrap objects: the muscles whose paths wrap only cylinders (TRIlat, TRImed and BRA over the TRI cylinder on the humerus) and BICshort (no wrap): musculotendon lengths and elbow and shoulder moment arms (analytic muscle Jacobian with the tangent points fixed on the cylinder's body) for elbow 0 to 130 deg at shoulder elevation 0, 45, 90 deg.">
  <computation kind="moment_arms" model_file="../shared/models/opensim/Arm26/arm26.osim"
      names="TRIlat TRImed BRA BICshort"/>
  <reference label="OpenSim 4.6" file="../shared/data/published/opensim46_reference_outputs/opensim46_arm26_moment_arms.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): arm26.osim with its wrapping, GeometryPath length and computeMomentArm (SOURCE.txt of opensim46_reference_outputs)"
      details="9 decimals (m)"/>
  <metric kind="max_abs" columns="mt_length_m moment_arm_elbow_m moment_arm_shoulder_m" tolerance="1e-6"
      reason="the issue's bound for cylinder-only paths: the cylinder's wrap is computed in closed form by both codes, so only rounding, the reference's 9 printed decimals and OpenSim's numerical moment-arm solve remain"/>
</validation_case>
