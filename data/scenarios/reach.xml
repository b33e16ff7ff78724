<?xml version="1.0" encoding="UTF-8"?>
<!-- Task-level control of the muscle-driven planar arm (De Sapio et al. 2005, Fig 7a):
     the hand moves from its start (0.113, 0.595) m to the target (0.172, 0.540) m by a
     minimum-jerk move; the posture lowers the muscle effort of Eq 33 in the task's null
     space. Gains of the paper's Fig 7 caption (distal-strong case). -->
<scenario name="reach" version="1">
  <model file="../models/planar_arm_distal_strong.xml"/>
  <time start="0" end="3"/>
  <integrator relative_tolerance="1e-5" absolute_tolerance="1e-5" max_step="0.01"/>
  <output file="reach.csv" rate="100"/>
  <controller actuation="muscles" rate="200">
    <task name="hand" kind="station" station="hand" axes="x y" kx="100" kv="20">
      <target value="0.172 0.5399" start="0" duration="1"/>
    </task>
    <posture potential="gravity_effort" kp="0.3" kd="3"/>
  </controller>
</scenario>
