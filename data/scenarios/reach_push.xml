<?xml version="1.0" encoding="UTF-8"?>
<!-- Disturbance rejection (De Sapio et al. 2005, Fig 10): the arm reaches as in reach.xml,
     then a 5 N push on the hand (along +x, 0.1 s at t = 1.5 s) knocks it off the target;
     the feedback controller brings it back. -->
<scenario name="reach_push" version="1">
  <model file="../models/planar_arm_distal_strong.xml"/>
  <time start="0" end="3"/>
  <integrator relative_tolerance="1e-5" absolute_tolerance="1e-5" max_step="0.01"/>
  <output file="reach_push.csv" rate="100"/>
  <forces>
    <force name="push" station="hand" value="5 0 0" start="1.5" end="1.6"/>
  </forces>
  <controller actuation="muscles" rate="200">
    <task name="hand" kind="station" station="hand" axes="x y" kx="100" kv="20">
      <target value="0.172 0.5399" start="0" duration="1"/>
    </task>
    <posture potential="gravity_effort" kp="0.3" kd="3"/>
  </controller>
</scenario>
