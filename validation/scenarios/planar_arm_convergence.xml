<?xml version="1.0" encoding="UTF-8"?>
<!-- Convergence study: the planar arm (nine Millard muscles, elastic tendons) from rest at
     45/45/45 deg under gravity; flexors step on at 0.2 s while the others keep a low tone,
     the wrist flexor follows a 2 Hz sine. The validation case runs it at several integrator
     tolerances and compares each run with a run at a far tighter tolerance. -->
<scenario name="planar_arm_convergence" version="1">
  <model file="../../data/models/planar_arm.xml"/>
  <time start="0" end="0.6"/>
  <integrator relative_tolerance="1e-6" absolute_tolerance="1e-6" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.05">
    <step muscle="m1_shoulder_flexor" time="0.2" before="0.3" after="0.8"/>
    <step muscle="m5_biarticular_flexor" time="0.2" before="0.3" after="0.6"/>
    <step muscle="m3_elbow_flexor" time="0.2" before="0.1" after="0.7"/>
    <sine muscle="m7_wrist_flexor" offset="0.3" amplitude="0.2" frequency="2"/>
  </excitations>
</scenario>
