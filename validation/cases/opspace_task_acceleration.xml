<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Operational-space control: the task gets the commanded acceleration"
    description="The planar arm's hand as a 2-D position task over an elbow sweep (5 to 170 deg), arm moving (u = 0.5, -0.8, 1.0 rad/s), with an arbitrary posture torque: the controller's torque Gamma = J^T (Lambda a* + mu + p) + N^T Gamma_o (Eq 21, 26, 31) applied in Simbody's forward dynamics must give the task acceleration a*, and the posture torque alone must not accelerate the hand (Eq 27).">
  <computation kind="opspace_identities" model="data/models/planar_arm.xml" station="hand" axes="0 1"
      coordinate="elbow" from="0.0872664626" to="2.967059728" points="34" speeds="0.5 -0.8 1.0"
      posture_torque="3 -2 1.5" task_acceleration="1.5 -0.7"/>
  <reference source="exact identities of the operational-space formulation: De Sapio et al. (2005) Eq 20-27 (Khatib 1987); the plant side is Simbody 3.7's forward dynamics with gravity and Coriolis terms"/>
  <metric kind="max_abs" columns="task_acceleration_x task_acceleration_y posture_task_acceleration" tolerance="1e-10"
      reason="the identities are exact: what remains is rounding (~1e-16 relative) amplified by the condition number of J A^-1 J^T (at most 11 on this sweep, see the note) and the accelerations (~10 m/s^2), about 1e-14 (observed 6e-14); 1e-10 leaves room for other rounding orders and still catches any error of a term (mu, p, N)"/>
</validation_case>
