<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Thoracoscapular shoulder: -dl/dq about the clavicle and scapula coordinates against OpenSim 4.6's lengths"
    description="The thoracoscapular shoulder (converted strictly (the radius's inertia, which fails Simbody's own inertia test, used as given on its locked joint, as OpenSim does); the clavicle and scapula keep theirs, as in OpenSim): about the six coordinates of the AC loop, -dl/dq with the other coordinates held (our analytic muscle Jacobian) against a central difference of OpenSim's own length (neg_dl_dq), where no surface is in contact (the difference quotient of OpenSim's ellipsoid length is not its virtual-power moment arm). Within the loop OpenSim's computeMomentArm is the moment arm along the motion that its projection of a unit speed onto the AC constraint produces; that projection is a least-squares solve in the mobilizers' speeds, which for the ScapulothoracicJoint are angular velocities in OpenSim and angle rates here (docs/convert-osim.md), so the two projections, and the constrained moment arms, differ by construction.">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim"
      states="validation/reference/opensim46_moment_arms_thoracoscapular_states.csv"
      coordinates="clav_prot clav_elev scapula_abduction scapula_elevation scapula_upward_rot scapula_winging" moment_arm="unconstrained" reference_moment_arm="neg_dl_dq" max_wrapping_surfaces="0"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_thoracoscapular.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length, Muscle.computeMomentArm and a central difference of the length (neg_dl_dq, h = 1e-6) at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length moment_arm" tolerance="1e-6"
      reason="straight segments and moving points: exact up to the difference quotient's error (h = 1e-6: ~1e-12 truncation, ~1e-10 rounding) and the 10 printed digits"/>
</validation_case>
