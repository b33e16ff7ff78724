<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's Fig 10 (De Sapio et al. 2005, Sect. 6): disturbances during the whole-body reach
     of fig9_reach_balance.xml (same model, tasks and gains; a straighter stance, knees 0.09 rad
     after the projection onto the welds, with which both pushes are rejected: from fig9's
     deeper stance the trunk push drives the knees into their limit). A 60 N forward push on the
     trunk (0.35 m above the lumbar joint, t = 1.6-1.8 s) moves the centre of mass by ~6 mm; a
     15 N lateral push on the right hand (t = 2.6-2.75 s) moves the hand by ~12 cm. The
     feedback controller returns both to their targets (validation case fig10_push:
     recovery below 5 mm within 0.8 s of each push's end). -->
<scenario name="fig10_push" version="1">
  <model file="../models/whole_body.xml"/>
  <time start="0" end="4"/>
  <integrator relative_tolerance="1e-4" absolute_tolerance="1e-4" max_step="0.01"/>
  <output file="fig10_push.csv" rate="100"/>
  <initial_state>
    <!-- a relaxed stance, knees flexed 0.15 rad (the knee's range starts at 0, straight) with
         the hips and ankles flexed half as much, so that the feet stay flat where the welds
         hold them (the start is projected onto the welds) -->
    <coordinate name="knee_angle_r" value="0.15"/>
    <coordinate name="knee_angle_l" value="0.15"/>
    <coordinate name="hip_flexion_r" value="0.075"/>
    <coordinate name="hip_flexion_l" value="0.075"/>
    <coordinate name="ankle_angle_r" value="0.075"/>
    <coordinate name="ankle_angle_l" value="0.075"/>
    <coordinate name="pelvis_ty" value="0.92256"/>
  </initial_state>
  <forces>
    <force name="trunk_push" body="torso" point="0 0.35 0" value="60 0 0" start="1.6" end="1.8"/>
    <force name="hand_push" station="hand_r" value="0 0 15" start="2.6" end="2.75"/>
  </forces>
  <controller actuation="muscles" rate="100" settle="true">
    <task name="balance" kind="center_of_mass" axes="x y z" kx="100" kv="20" priority="0"/>
    <task name="hand_r" kind="station" station="hand_r" kx="100" kv="20" priority="1">
      <target value="0.30 1.05 0.25" start="0.2" duration="1.2"/>
    </task>
    <task name="hand_l" kind="station" station="hand_l" kx="100" kv="20" priority="1">
      <target value="0.25 0.95 -0.12" start="0.2" duration="1.2"/>
    </task>
    <posture potential="gravity_effort" kp="0.1" kd="3" damping="inertial" gradient_rate="20"/>
  </controller>
</scenario>
