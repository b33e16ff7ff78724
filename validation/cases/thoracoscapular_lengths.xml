<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Thoracoscapular shoulder musculotendon lengths with wrapping (cylinders, ellipsoids, spheres) against OpenSim 4.6"
    description="OpenSim's thoracoscapular shoulder (ScapulothoracicJoint, the AC point constraint, 33 muscles over 4 cylinders, 4 ellipsoids and 2 spheres), converted strictly (the radius's inertia, which fails Simbody's own inertia test, used as given on its locked joint, as OpenSim does); the clavicle and scapula keep theirs, as in OpenSim: every wrapped muscle's length over sweeps of the shoulder-girdle and humerus coordinates it crosses, at OpenSim's assembled poses, where at most one of the path's surfaces is in contact.">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim"
      states="validation/reference/opensim46_moment_arms_thoracoscapular_states.csv"
      coordinates="clav_prot clav_elev scapula_abduction scapula_elevation scapula_upward_rot scapula_winging plane_elv shoulder_elv axial_rot" max_wrapping_surfaces="1"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_thoracoscapular.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length, Muscle.computeMomentArm and a central difference of the length (neg_dl_dq, h = 1e-6) at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length" tolerance="1e-5"
      reason="the issue's bound where an ellipsoid is involved (1e-5 m): both codes run OpenSim's ellipsoid construction, whose tangent-point search stops at a residual, not at the exact point"/>
</validation_case>
