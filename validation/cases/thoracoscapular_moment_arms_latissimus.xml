<?xml version="1.0" encoding="UTF-8"?>
<validation_case version="1" title="Thoracoscapular shoulder latissimus dorsi moment arms about shoulder_elv against OpenSim 4.6's lengths"
    description="The latissimus dorsi paths have two consecutive moving points on the thorax whose locations are functions of shoulder_elv. OpenSim 4.6's GeometryPath::produceForces adds a moving point's work only on segments between two bodies, so its computeMomentArm leaves out these points' motion: at shoulder_elv 0.875 rad OpenSim's computeMomentArm gives -0.01330 m for LatissimusDorsi_S while its own lengthening speed at unit shoulder_elv speed gives -0.01670 m (ours, -dl/dq: -0.01670 m). Here: ours against a central difference of OpenSim's length, at the interior sweep points (at the ends of the range the moving points' functions are clamped, so the difference quotient straddles the clamp).">
  <computation kind="moment_arm_sweep" model_file="../shared/models/opensim/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim"
      states="validation/reference/opensim46_moment_arms_thoracoscapular_states.csv"
      coordinates="shoulder_elv" names="LatissimusDorsi_S LatissimusDorsi_M LatissimusDorsi_I" moment_arm="unconstrained" reference_moment_arm="neg_dl_dq" max_wrapping_surfaces="0"/>
  <reference label="OpenSim 4.6" file="validation/reference/opensim46_moment_arms_thoracoscapular.csv"
      source="OpenSim 4.6 (PyPI opensim==4.6): validation/reference/generate_osim_moment_arms.py, GeometryPath length, Muscle.computeMomentArm and a central difference of the length (neg_dl_dq, h = 1e-6) at assembled poses"
      details="10 significant digits"/>
  <metric kind="max_abs" columns="length moment_arm" tolerance="1e-6" x_min="-0.5" x_max="2.3"
      reason="straight segments and moving points: exact up to the difference quotient's error (~1e-10) and the 10 printed digits"/>
</validation_case>
