<?xml version="1.0" encoding="UTF-8"?>
<!-- Which muscle parameters move the Fig 7 posture most (De Sapio et al. 2005; the
     reach of data/scenarios/reach.xml, the distal-strong planar arm): one at a time, each
     muscle's F_iso, l_opt and l_ts at 0.9 and 1.1 times nominal, and its pennation angle
     at optimal fibre length at +10 deg (the arm's muscles are unpennate: a
     percentage of 0 would be 0). 1 baseline + 9 x (2 + 2 + 2 + 1) = 64 runs.
     Metrics: the final posture (joint angles at t = 3 s), the hand's RMS task error.
       ./myospace sweep data/sweeps/reach_sensitivity.xml -j 2
     writes data/sweeps/reach_sensitivity_results/ (summary.csv, report.html). -->
<sweep name="reach_sensitivity" version="1">
  <scenario file="../scenarios/reach.xml"/>
  <design kind="one_at_a_time"/>
  <parameters>
    <parameter path="muscle[*].max_isometric_force" name="F_iso" mode="scale" each="true" values="0.9 1.1"/>
    <parameter path="muscle[*].optimal_fiber_length" name="l_opt" mode="scale" each="true" values="0.9 1.1"/>
    <parameter path="muscle[*].tendon_slack_length" name="l_ts" mode="scale" each="true" values="0.9 1.1"/>
    <parameter path="muscle[*].pennation_angle_at_optimal" name="pennation" mode="add" each="true" values="0.17453292519943"/>
  </parameters>
  <metrics>
    <metric kind="final" column="shoulder.q"/>
    <metric kind="final" column="elbow.q"/>
    <metric kind="final" column="wrist.q"/>
    <metric kind="rms_task_error" task="hand"/>
    <metric kind="steps"/>
  </metrics>
</sweep>
