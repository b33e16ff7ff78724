<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Thoracoscapular shoulder moment arms about the humerus coordinates against OpenSim 4.6"
    description="The thoracoscapular shoulder (converted strictly (the radius's inertia, which fails Simbody's own inertia test, used as given on its locked joint, as OpenSim does); the clavicle and scapula keep theirs, as in OpenSim): moment arms of the wrapped muscles about plane_elv, shoulder_elv and axial_rot (outside the AC loop, so the constrained and unconstrained moment arms agree), at most one surface in contact, against OpenSim's computeMomentArm (virtual power with the tangent points fixed on the surface's body, as ours). The latissimus dorsi muscles are in case thoracoscapular_moment_arms_latissimus: OpenSim 4.6 drops their moving points' work (see there).">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim"
      states="validation/reference/opensim46_moment_arms_thoracoscapular_states.csv"
      coordinates="plane_elv shoulder_elv axial_rot" skip_names="LatissimusDorsi_S LatissimusDorsi_M LatissimusDorsi_I" max_wrapping_surfaces="1"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_thoracoscapular.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length, Muscle.computeMomentArm and a central difference of the length (neg_dl_dq, h = 1e-6) at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length moment_arm" tolerance="1e-5"
      reason="the issue's bound where an ellipsoid is involved (1e-5 m)"/>
</validation_case>
