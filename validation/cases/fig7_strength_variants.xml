<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Paper Fig 7: stronger distal or proximal muscles settle on opposite sides of the nominal posture"
    description="The planar arm reaches the target of data/scenarios/reach.xml (0.172, 0.5399) m for 5 s in three strength variants: nominal (K_p = 30, K_d = 3), distal-strong (wrist and elbow muscles stronger; K_p = 30, K_d = 3) and proximal-strong (shoulder muscles stronger; K_p = 240, K_d = 4, the gains of the slower descent of its flatter U_p). Each settled posture is compared with the minimum of that variant's U_p (Eq 33) along its self-motion manifold; and, as in the paper's Fig 7, the distal-strong arm must settle with the shoulder raised, the proximal-strong arm with it lowered, relative to the nominal arm.">
  <computation kind="reach_effort_minimum" scenario="data/scenarios/reach.xml"
      models="data/models/planar_arm.xml data/models/planar_arm_distal_strong.xml data/models/planar_arm_proximal_strong.xml"
      names="nominal distal_strong proximal_strong" posture_kp="30 30 240" posture_kd="3 3 4" end_time="5"
      sweep_coordinate="shoulder" step="0.05" effort_x="angle" raised="distal_strong" lowered="proximal_strong"
      relative_to="nominal" side_margin="2"/>
  <reference source="De Sapio et al. (2005) Fig 7 (distal-strong vs proximal-strong arm reaching one target: different postures) and Eq 33-35; the minima are brute-force traces of each variant's U_p (stiff-tendon K_Gamma) along its manifold, independent of the controller"/>
  <metric kind="max_abs" columns="posture_deg side_shortfall_deg" tolerance="1"
      reason="deg. posture_deg: settled minus minimum per joint, as in fig5_effort_manifold (observed 0.03 deg at most; 1 deg is below the 1.5 to 3 deg shifts between variants). side_shortfall_deg = max(0, side_margin - s) with s the shoulder shift toward the expected side (distal: distal - nominal; proximal: nominal - proximal) and side_margin 2 deg, so with the tolerance of 1 deg the case passes only if each variant is at least 1 deg on its own side of the nominal shoulder angle: more than the settling tolerance, so the sides are not an artefact of incomplete settling"/>
</validation_case>
