<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Rajagopal2016 lengths and moment arms with cylinder wrapping against OpenSim 4.6"
    description="OpenSim's Rajagopal2016 (80 muscles, 40 wrap cylinders) converted from its .osim file (strictly: its CoordinateActuators are kept; moment arms do not use them): every muscle with a wrap, swept over each coordinate it crosses (9 values over the coordinate's range, the others at OpenSim's assembled default pose), at the poses where at most one of the path's surfaces is in contact. Moment arms along the constrained motion (the knee's coupled coordinates follow), as OpenSim's MomentArmSolver.">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/Rajagopal2016/Rajagopal2016.osim"
      states="validation/reference/opensim46_moment_arms_rajagopal2016_states.csv" max_wrapping_surfaces="1"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_rajagopal2016.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length and Muscle.computeMomentArm at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length moment_arm" tolerance="1e-6"
      reason="the issue's bound for cylinder-only paths: both codes compute the cylinder wrap in closed form, so rounding and the reference's 10 printed digits remain"/>
</validation_case>
