<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Gait2392 with Thelen2003 muscles forward simulation against OpenSim 4.6: joint angles"
    description="OpenSim's gait2392_thelen2003muscle.osim: 23 coordinates, 92 Thelen2003Muscles (free pelvis, no ground contact: it falls) converted from its .osim file, every muscle excited at 0.5 for 1 s from OpenSim's default state, integrated by CVODE at rtol 1e-8; the rotational coordinates against OpenSim 4.6's run.">
  <computation kind="forward_simulation" scenario="validation/scenarios/gait2392_thelen_constant_excitation.xml"
      columns="pelvis_tilt.q pelvis_list.q pelvis_rotation.q hip_flexion_r.q hip_adduction_r.q hip_rotation_r.q knee_angle_r.q ankle_angle_r.q subtalar_angle_r.q mtp_angle_r.q hip_flexion_l.q hip_adduction_l.q hip_rotation_l.q knee_angle_l.q ankle_angle_l.q subtalar_angle_l.q mtp_angle_l.q lumbar_extension.q lumbar_bending.q lumbar_rotation.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_gait2392_thelen.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py gait2392_thelen, PrescribedController with constant excitation 0.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits; coordinate values only"/>
  <metric kind="max_abs" tolerance="1e-4"
      reason="the issue's bound for rotations of the full-body models (1e-4 rad): both integrators run at 1e-8, so what remains is the difference between the two implementations of the same model"/>
</validation_case>
