<?xml version="1.0" encoding="UTF-8"?>
<!-- Feed-forward: the planar arm starts at rest at 45/45/45 deg under gravity; the elbow
     flexor and the shoulder flexors step on at 0.2 s while the others keep a low tone. -->
<scenario name="arm_feedforward" version="1">
  <model file="../models/planar_arm.xml"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-6" absolute_tolerance="1e-6" max_step="0.01"/>
  <output file="arm_feedforward.csv" rate="200"/>
  <excitations default="0.05">
    <step muscle="m1_shoulder_flexor" time="0.2" before="0.3" after="0.8"/>
    <step muscle="m5_biarticular_flexor" time="0.2" before="0.3" after="0.6"/>
    <step muscle="m3_elbow_flexor" time="0.2" before="0.1" after="0.7"/>
    <sine muscle="m7_wrist_flexor" offset="0.3" amplitude="0.2" frequency="2"/>
  </excitations>
</scenario>
