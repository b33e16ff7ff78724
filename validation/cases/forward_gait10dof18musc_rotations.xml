<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Gait10dof18musc forward simulation against OpenSim 4.6: joint angles"
    description="OpenSim's Gait10dof18musc (two legs and a torso, eighteen muscles; pelvis free in the sagittal plane, no ground contact, so the model falls) converted from its .osim file, every muscle excited at 0.5 for 1 s from OpenSim's default state, integrated by CVODE at rtol 1e-8; the rotational coordinates against OpenSim 4.6's run.">
  <computation kind="forward_simulation" scenario="validation/scenarios/gait10dof18musc_constant_excitation.xml"
      columns="pelvis_tilt.q hip_flexion_r.q knee_angle_r.q ankle_angle_r.q hip_flexion_l.q knee_angle_l.q ankle_angle_l.q lumbar_extension.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_gait10dof18musc.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py, PrescribedController with constant excitation 0.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits; coordinate values only"/>
  <metric kind="max_abs" tolerance="1e-3"
      reason="the issue's bound for rotations (1e-3 rad): both integrators run at 1e-8, so what remains is the difference between the two implementations of the same models"/>
</validation_case>
