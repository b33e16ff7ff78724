<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Gait2354 forward simulation against OpenSim 4.6: joint angles"
    description="OpenSim's gait2354_simbody.osim: 23 coordinates, 54 Thelen2003Muscles (free pelvis, no ground contact: it falls) converted from its .osim file, every muscle excited at 0.5 for 1 s from OpenSim's default state, integrated by CVODE at rtol 1e-8; the rotational coordinates except the toes against OpenSim 4.6's run (no muscle crosses gait2354's mtp joints: the falling body spins its toes to -64 rad in 1 s, compared relatively in forward_gait2354_toes).">
  <computation kind="forward_simulation" scenario="validation/scenarios/gait2354_constant_excitation.xml"
      columns="pelvis_tilt.q pelvis_list.q pelvis_rotation.q hip_flexion_r.q hip_adduction_r.q hip_rotation_r.q knee_angle_r.q ankle_angle_r.q subtalar_angle_r.q hip_flexion_l.q hip_adduction_l.q hip_rotation_l.q knee_angle_l.q ankle_angle_l.q subtalar_angle_l.q lumbar_extension.q lumbar_bending.q lumbar_rotation.q"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_forward_gait2354.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_forward.py gait2354, PrescribedController with constant excitation 0.5, Manager with Runge-Kutta-Merson at accuracy 1e-8, 100 Hz output"
      details="10 significant digits; coordinate values only"/>
  <metric kind="max_abs" tolerance="1e-4"
      reason="the issue's bound for rotations of the full-body models (1e-4 rad): both integrators run at 1e-8, so what remains is the difference between the two implementations of the same model"/>
</validation_case>
