<?xml version="1.0" encoding="UTF-8"?>
<!-- A controller-gain study of the Fig 7 reach (data/scenarios/reach.xml): a Latin
     hypercube of 32 runs over the posture gains K_p, K_d (Eq 35, 39) and the hand task's
     K_x, K_v (Eq 30) around the paper's values (0.3, 3, 100, 20).
       ./myospace sweep data/sweeps/reach_gains.xml -j 2 -->
<sweep name="reach_gains" version="1">
  <scenario file="../scenarios/reach.xml"/>
  <design kind="latin_hypercube" samples="32" seed="2005"/>
  <parameters>
    <parameter path="posture.kp" name="K_p" distribution="uniform" low="0.1" high="1"/>
    <parameter path="posture.kd" name="K_d" distribution="uniform" low="1" high="6"/>
    <parameter path="task[hand].kx" name="K_x" distribution="lognormal" median="100" log_sd="0.3"/>
    <parameter path="task[hand].kv" name="K_v" distribution="normal" mean="20" sd="3"/>
  </parameters>
  <metrics>
    <metric kind="rms_task_error" task="hand"/>
    <metric kind="peak" column="hand.error"/>
    <metric kind="final" column="shoulder.q"/>
    <metric kind="final" column="elbow.q"/>
    <metric kind="final" column="wrist.q"/>
    <metric kind="final" column="posture.effort"/>
    <metric kind="steps"/>
  </metrics>
</sweep>
