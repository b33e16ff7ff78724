<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Arnold2010 lengths and moment arms with wrapping (4 cylinders, 30 ellipsoids) against OpenSim 4.6"
    description="OpenSim's Arnold2010 lower limb (pelvis fixed; massless walker-knee bodies; 96 muscles), converted strictly: every wrapped muscle over each coordinate it crosses (9 values over the range), at OpenSim's assembled poses, where at most one of the path's surfaces is in contact; moment arms along the constrained motion (the knee couplers). Rows where OpenSim's moment arm is NaN (two coincident path points) are skipped and counted in the notes.">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim"
      states="validation/reference/opensim46_moment_arms_arnold2010_states.csv" max_wrapping_surfaces="1"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_arnold2010.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length and Muscle.computeMomentArm at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length moment_arm" tolerance="1e-5"
      reason="the issue's bound where an ellipsoid is involved (1e-5 m): both codes run OpenSim's ellipsoid construction, whose tangent-point search stops at a residual; where that stop falls differs between the two (the inputs differ by rounding, e.g. Arnold's massless femur frames merged into the femurs), lengths differ by 4e-8 m typically and by up to 1e-5 m on the elongated femoral-shaft ellipsoids"/>
</validation_case>
