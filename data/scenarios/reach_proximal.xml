<?xml version="1.0" encoding="UTF-8"?>
<!-- Task-level control of the muscle-driven planar arm (De Sapio et al. 2005, Fig 7a):
     the hand moves from its start (0.113, 0.595) m to the target (0.172, 0.540) m by a
     minimum-jerk move; the posture lowers the muscle effort of Eq 33 in the task's null
     space. Proximal-strong arm with the gains of the paper's Fig 7b caption. -->
<scenario name="reach_proximal" version="1">
  <model file="../models/planar_arm_proximal_strong.xml"/>
  <time start="0" end="3"/>
  <integrator relative_tolerance="1e-5" absolute_tolerance="1e-5" max_step="0.01"/>
  <output file="reach_proximal.csv" rate="100"/>
  <controller actuation="muscles" rate="200">
    <task name="hand" kind="station" station="hand" axes="x y" kx="100" kv="20">
      <target value="0.172 0.5399" start="0" duration="1"/>
    </task>
    <posture potential="gravity_effort" kp="0.4" kd="4"/>
  </controller>
</scenario>
