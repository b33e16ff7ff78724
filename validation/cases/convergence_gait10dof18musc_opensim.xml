<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Honest tolerances: error against OpenSim 4.6 (accuracy 1e-8) as rtol goes from 1e-3 to 1e-8 (gait10dof18musc)"
    description="OpenSim's Gait10dof18musc (two legs and a torso, eighteen muscles, pelvis free in the sagittal plane, falling), every muscle excited at 0.5 for 1 s from OpenSim's default state (the conditions of forward_gait10dof18musc_rotations), run by CVODE at rtol = atol = 1e-3, 1e-4, ..., 1e-8: the largest rotational-coordinate error against OpenSim's run at accuracy 1e-8 over the 1 s. The error must shrink as the tolerance tightens until it reaches the floor where the two implementations differ; the compared column is each tolerance's error over the error at the previous, tenfold looser one (the growth).">
  <computation kind="convergence" against="reference" scenario="validation/scenarios/gait10dof18musc_constant_excitation.xml"
      relative_tolerances="1e-3 1e-4 1e-5 1e-6 1e-7 1e-8" error_scale="1"
      columns="pelvis_tilt.q hip_flexion_r.q knee_angle_r.q ankle_angle_r.q hip_flexion_l.q knee_angle_l.q ankle_angle_l.q lumbar_extension.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_gait10dof18musc.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py, PrescribedController with constant excitation 0.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits; coordinate values only"/>
  <metric kind="max_ratio" columns="error_growth" tolerance="1.5"
      reason="monotone within a factor: tightening the tolerance tenfold must not make the error grow; once both runs sit at the floor (the implementations' difference, below 1e-5 rad, and OpenSim's own error at 1e-8) the measured error may move by round-off and interpolation between the 100 Hz rows, which 1.5 allows"/>
</validation_case>
