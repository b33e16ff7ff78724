<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Operational-space quantities: J J-bar = I and Lambda (J A^-1 J^T) = I"
    description="The states of opspace_task_acceleration: the dynamically consistent inverse (Eq 20) and the task-space inertia (Eq 22) of lib/control against Simbody's A^-1 operator.">
  <computation kind="opspace_identities" model="data/models/planar_arm.xml" station="hand" axes="0 1"
      coordinate="elbow" from="0.0872664626" to="2.967059728" points="34" speeds="0.5 -0.8 1.0"
      posture_torque="3 -2 1.5" task_acceleration="1.5 -0.7"/>
  <reference source="exact identities: De Sapio et al. (2005) Eq 20 and 22; A^-1 by Simbody 3.7's O(n) operator, independent of the controller's Cholesky factor"/>
  <metric kind="max_abs" columns="jacobian_identity inertia_identity" tolerance="1e-12"
      reason="dimensionless identities: rounding times the condition number of J A^-1 J^T (at most 11 here) is ~1e-15 (observed 2e-15); 1e-12 leaves room for other rounding orders"/>
</validation_case>
