<?xml version="1.0" encoding="UTF-8"?>
<!--
  showcase.xml: a right arm and right leg hanging from a fixed trunk, a hand-held tool and a
  puck on a table. Made for myospace (not derived from any published model); masses and
  inertias are round, plausible values for a 75 kg adult. It uses every joint kind, every
  constraint kind, every function kind, stations, and muscles with straight and
  Catmull-Rom paths, conditional via points and moving points. docs/model-format.md
  describes every element. Frames: x anterior, y up, z to the right; SI units, radians.
-->
<myospace_model version="1" name="showcase">
  <gravity value="0 -9.80665 0"/>

  <bodies>
    <body name="torso"     mass="30"   mass_center="0 0.05 0"    inertia="1.2 0.35 1.1"/>
    <body name="humerus_r" mass="2"    mass_center="0 -0.15 0"   inertia="0.015 0.0015 0.015"/>
    <body name="forearm_r" mass="1.2"  mass_center="0 -0.12 0"   inertia="0.0063 0.0006 0.0063"/>
    <body name="hand_r"    mass="0.45" mass_center="0 -0.06 0"   inertia="0.0009 0.0003 0.0011"/>
    <body name="femur_r"   mass="8.5"  mass_center="0 -0.18 0"   inertia="0.11 0.03 0.12"
          inertia_products="0.004 0 0"/>
    <body name="tibia_r"   mass="3.5"  mass_center="0 -0.18 0"   inertia="0.042 0.0045 0.042"/>
    <body name="patella_r" mass="0.08" mass_center="0 0 0"       inertia="1e-05 1e-05 1e-05"/>
    <body name="foot_r"    mass="1.2"  mass_center="0.06 -0.02 0" inertia="0.0012 0.004 0.0045"/>
    <body name="tool"      mass="0.5"  mass_center="0 -0.1 0"    inertia="0.0038 0.0002 0.0038"/>
    <body name="puck"      mass="0.3"  mass_center="0 0 0"       inertia="0.0002 0.0002 0.000375"/>
    <body name="bead"      mass="0.05" mass_center="0 0 0"       inertia="1e-05 1e-05 1e-05"/>
    <body name="scapula_r" mass="0.7"  mass_center="0 0 0"       inertia="0.001 0.001 0.001"/>
    <body name="sled"      mass="0.1"  mass_center="0 0 0.01"    inertia="2e-05 2e-05 3e-05"/>
  </bodies>

  <joints>
    <!-- the trunk is fixed 1.2 m above the ground origin -->
    <joint name="ground_torso" kind="weld" parent="ground" child="torso">
      <frame_in_parent position="0 1.2 0"/>
    </joint>

    <!-- arm: ball shoulder, pin elbow (flexion about z), universal wrist -->
    <joint name="shoulder_r" kind="ball" parent="torso" child="humerus_r">
      <frame_in_parent position="0 0.25 0.17"/>
      <coordinate name="shoulder_rx_r"/>
      <coordinate name="shoulder_ry_r"/>
      <coordinate name="shoulder_rz_r"/>
    </joint>
    <joint name="elbow_r" kind="pin" parent="humerus_r" child="forearm_r">
      <frame_in_parent position="0 -0.3 0"/>
      <coordinate name="elbow_flex_r" range="0 2.4" clamped="true"/>
    </joint>
    <joint name="wrist_r" kind="universal" parent="forearm_r" child="hand_r">
      <frame_in_parent position="0 -0.25 0"/>
      <coordinate name="wrist_dev_r" range="-0.4 0.4"/>
      <coordinate name="wrist_flex_r" range="-1.2 1.2" locked="true"/>
    </joint>

    <!-- leg: pin hip (flexion about z), knee-like custom joint, patella on a slider, pin ankle -->
    <joint name="hip_r" kind="pin" parent="torso" child="femur_r">
      <frame_in_parent position="0 -0.3 0.09"/>
      <coordinate name="hip_flex_r" default_value="0.3" range="-0.5 2.0" clamped="true"/>
    </joint>
    <joint name="knee_r" kind="custom" parent="femur_r" child="tibia_r">
      <frame_in_parent position="0 -0.4 0"/>
      <!-- knee flexion is negative, as in OpenSim's gait models -->
      <coordinate name="knee_angle_r" motion="rotational" default_value="-0.6" range="-2 0.1" clamped="true"/>
      <rotation1 axis="0 0 1" coordinate="knee_angle_r"><linear slope="1" intercept="0"/></rotation1>
      <rotation2 axis="1 0 0"><constant value="0"/></rotation2>
      <rotation3 axis="0 1 0"><constant value="0"/></rotation3>
      <!-- the tibia rolls and glides on the femoral condyles: anterior and vertical
           translation of the tibia frame as splines of the flexion angle (m) -->
      <translation1 axis="1 0 0" coordinate="knee_angle_r">
        <simm_spline x="-2 -1.5 -1 -0.5 0 0.1" y="-0.002 0.003 0.004 0.001 -0.003 -0.0036"/>
      </translation1>
      <translation2 axis="0 1 0" coordinate="knee_angle_r">
        <natural_cubic_spline x="-2 -1.2 -0.6 0 0.1" y="-0.024 -0.015 -0.007 0 0.001"/>
      </translation2>
      <translation3 axis="0 0 1"><constant value="0"/></translation3>
    </joint>
    <joint name="patellofemoral_r" kind="slider" parent="femur_r" child="patella_r">
      <!-- slides distally along the femur: F's x axis points down (Rz(-pi/2)) -->
      <frame_in_parent position="0.05 -0.36 0" orientation="0 0 -1.5707963267948966"/>
      <!-- default = patella_tracking_r(knee_angle_r default -0.6), so the defaults satisfy the coupler -->
      <coordinate name="patella_slide_r" default_value="0.019004703517587939" range="-0.01 0.06"/>
    </joint>
    <joint name="ankle_r" kind="pin" parent="tibia_r" child="foot_r">
      <frame_in_parent position="0 -0.38 0"/>
      <coordinate name="ankle_flex_r" default_value="0.1" range="-0.9 0.6" clamped="true"/>
    </joint>

    <!-- a tool held in the hand: a free body closed to the hand by the weld constraint
         "grip"; its default pose is the palm's pose at the default coordinates -->
    <joint name="tool_free" kind="free" parent="ground" child="tool">
      <coordinate name="tool_rx"/>
      <coordinate name="tool_ry"/>
      <coordinate name="tool_rz"/>
      <coordinate name="tool_tx" default_value="0" range="-5 5"/>
      <coordinate name="tool_ty" default_value="0.82" range="-5 5"/>
      <coordinate name="tool_tz" default_value="0.17" range="-5 5"/>
    </joint>

    <!-- a puck gliding on a frictionless table 0.8 m high: F is turned (Rx(-pi/2)) so
         that its z axis points up and the joint's plane is horizontal -->
    <joint name="puck_planar" kind="planar" parent="ground" child="puck">
      <frame_in_parent position="0.5 0.8 0.5" orientation="-1.5707963267948966 0 0"/>
      <coordinate name="puck_rz" default_speed="2"/>
      <coordinate name="puck_tx" range="-1 1" default_speed="0.1"/>
      <coordinate name="puck_ty" range="-1 1" default_speed="-0.05"/>
    </joint>

    <joint name="bead_free" kind="free" parent="ground" child="bead">
      <coordinate name="bead_rx"/>
      <coordinate name="bead_ry"/>
      <coordinate name="bead_rz" default_speed="1"/>
      <coordinate name="bead_tx" default_value="1"/>
      <coordinate name="bead_ty" default_value="1"/>
      <coordinate name="bead_tz"/>
    </joint>

    <!-- a scapula gliding on the back of the thorax (an ellipsoid centred in the trunk,
         turned so that its z axis points backwards), winging about its own axis -->
    <joint name="scapulothoracic_r" kind="scapulothoracic" parent="torso" child="scapula_r">
      <frame_in_parent position="0 0.1 0.05" orientation="0 -1.5707963267948966 0"/>
      <coordinate name="scapula_abduction_r" default_value="0.1"/>
      <coordinate name="scapula_elevation_r" default_value="-0.05"/>
      <coordinate name="scapula_upward_rot_r"/>
      <coordinate name="scapula_winging_r" range="-1 1"/>
      <scapulothoracic ellipsoid_radii="0.08 0.18 0.09" winging_axis_origin="-0.05 -0.03"
                       winging_axis_direction="0.2"/>
    </joint>

    <!-- a sled riding on an ellipsoidal shell in front of the trunk: any rotation of the
         sled, its origin at D n on the shell (n the sled's z, D = diag(radii)) -->
    <joint name="shell" kind="ellipsoid" parent="torso" child="sled" radii="0.12 0.2 0.1">
      <frame_in_parent position="0.1 0 0"/>
      <coordinate name="sled_rx" default_value="0.2"/>
      <coordinate name="sled_ry" default_value="-0.3" default_speed="0.5"/>
      <coordinate name="sled_rz"/>
    </joint>
  </joints>

  <constraints>
    <!-- the patella slides distally as the knee flexes (m as a function of rad) -->
    <coupler name="patella_tracking_r" dependent="patella_slide_r" independent="knee_angle_r">
      <natural_cubic_spline x="-2 -1.5 -1 -0.5 0 0.1" y="0.05 0.042 0.03 0.016 0 -0.003"/>
    </coupler>
    <weld name="grip" body1="hand_r" body2="tool">
      <frame1 position="0 -0.08 0"/>
    </weld>
    <!-- a bead on a free joint, held on the vertical line x = 1, z = 0 (unnamed, as OpenSim
         allows) and 0.5 m from a point of that line: its position is fixed, it may spin -->
    <point_on_line follower_body="bead" line_body="ground" line_direction="0 1 0" point_on_line="1 0 0"/>
    <constant_distance name="bead_tether" body1="ground" point1="1 0.5 0" body2="bead" distance="0.5"/>
  </constraints>

  <!-- passive forces: an elbow range limit, a spring on the hip, a spring from the torso to
       the tool, a bushing between torso and humerus, heel contact with the floor -->
  <forces>
    <coordinate_limit name="elbow_r_limit" coordinate="elbow_flex_r" lower_limit="0" upper_limit="2.4"
        lower_stiffness="200" upper_stiffness="200" damping="2" transition="0.1"/>
    <coordinate_spring name="hip_r_spring" coordinate="hip_flex_r" stiffness="5" rest_value="0.1" viscosity="0.5"/>
    <point_spring name="tool_tether" body1="torso" point1="0.2 0.3 0" body2="tool" point2="0 -0.25 0"
        stiffness="20" rest_length="0.5"/>
    <bushing name="shoulder_r_bushing" body1="torso" body2="humerus_r" rotational_stiffness="1 1 1"
        rotational_damping="0.05 0.05 0.05">
      <frame1 position="0 0.25 0.17"/>
    </bushing>
    <contact name="heel_r_contact" transition_velocity="0.1">
      <half_space name="floor" body="ground" stiffness="1e7" dissipation="1" static_friction="0.9"
          dynamic_friction="0.8" viscous_friction="0.5">
        <frame orientation="0 0 -1.5707963267948966"/>
      </half_space>
      <sphere name="heel_r" body="foot_r" radius="0.03" stiffness="1e7" dissipation="1"
          static_friction="0.9" dynamic_friction="0.8" viscous_friction="0.5">
        <frame position="-0.05 -0.03 0"/>
      </sphere>
    </contact>
  </forces>

  <stations>
    <station name="hand_r_palm" body="hand_r"  location="0 -0.08 0"/>
    <station name="tool_tip"    body="tool"    location="0 -0.25 0"/>
    <station name="toe_r"       body="foot_r"  location="0.2 -0.03 0"/>
    <station name="heel_r"      body="foot_r"  location="-0.05 -0.03 0"/>
    <station name="puck_center" body="puck"    location="0 0 0"/>
  </stations>

  <muscles>
    <!-- elbow flexor; the humeral via point is on the path while the elbow is extended -->
    <muscle name="biceps_r" family="thelen2003" activation_law="thelen2003" tendon="elastic"
            max_isometric_force="600" optimal_fiber_length="0.13" tendon_slack_length="0.22">
      <path interpolation="straight">
        <fixed_point name="origin"   body="torso"     location="0.03 0.27 0.17"/>
        <fixed_point name="groove"   body="humerus_r" location="0.03 -0.05 0"/>
        <via_point   name="distal"   body="humerus_r" location="0.035 -0.25 0"
                     coordinate="elbow_flex_r" range="0 0.8"/>
        <fixed_point name="insertion" body="forearm_r" location="0.02 -0.04 0"/>
      </path>
    </muscle>
    <!-- elbow extensor around the back of the elbow, a Catmull-Rom path -->
    <muscle name="triceps_r" family="millard2012" tendon="elastic"
            max_isometric_force="800" optimal_fiber_length="0.11" tendon_slack_length="0.12"
            pennation_angle_at_optimal="0.15">
      <millard fiber_damping="0.05"/>
      <path interpolation="catmull_rom">
        <fixed_point name="origin"    body="humerus_r" location="-0.03 -0.05 0"/>
        <fixed_point name="olecranon" body="humerus_r" location="-0.03 -0.27 0"/>
        <fixed_point name="insertion" body="forearm_r" location="-0.025 0.02 0"/>
      </path>
    </muscle>
    <!-- shoulder abductor across the ball joint -->
    <muscle name="deltoid_r" max_isometric_force="1100" optimal_fiber_length="0.1"
            tendon_slack_length="0.06" pennation_angle_at_optimal="0.3">
      <thelen tendon_strain_at_max_force="0.033" force_velocity_shape="0.3"/>
      <path>
        <fixed_point name="origin"    body="torso"     location="0 0.29 0.2"/>
        <fixed_point name="insertion" body="humerus_r" location="0.005 -0.12 0.025"/>
      </path>
    </muscle>
    <!-- knee extensor over the patella, with an insertion that moves with knee flexion -->
    <muscle name="rect_fem_r" family="thelen2003" max_isometric_force="1200"
            optimal_fiber_length="0.11" tendon_slack_length="0.38" pennation_angle_at_optimal="0.087">
      <path interpolation="straight">
        <fixed_point  name="origin"  body="torso"     location="0.04 -0.27 0.09"/>
        <fixed_point  name="patella" body="patella_r" location="0.01 0 0"/>
        <moving_point name="tuberosity" body="tibia_r" location="0.04 -0.07 0">
          <x coordinate="knee_angle_r"><simm_spline x="-2 -1.2 -0.6 0 0.1" y="0.02 0.032 0.04 0.043 0.043"/></x>
          <y coordinate="knee_angle_r"><natural_cubic_spline x="-2 -1 0 0.1" y="-0.02 -0.045 -0.065 -0.066"/></y>
        </moving_point>
      </path>
    </muscle>
    <!-- a vastus over the patella on a Catmull-Rom path -->
    <muscle name="vasti_r" family="millard2012" max_isometric_force="2000" optimal_fiber_length="0.09"
            tendon_slack_length="0.2" pennation_angle_at_optimal="0.05">
      <path interpolation="catmull_rom">
        <fixed_point name="origin"    body="femur_r"   location="0.03 -0.18 0.02"/>
        <fixed_point name="patella"   body="patella_r" location="0.01 0 0"/>
        <fixed_point name="insertion" body="tibia_r"   location="0.04 -0.07 0"/>
      </path>
    </muscle>
    <!-- ankle plantarflexor: De Groote-Fregly curves, stiff tendon, the paper's activation law -->
    <muscle name="gastroc_r" family="degroote_fregly2016" activation_law="paper2005" tendon="stiff"
            max_isometric_force="1500" optimal_fiber_length="0.06" tendon_slack_length="0.32"
            pennation_angle_at_optimal="0.3" activation_time_constant="0.015"
            deactivation_time_constant="0.06" minimum_activation="0">
      <path>
        <fixed_point name="origin"    body="femur_r" location="-0.02 -0.38 0"/>
        <fixed_point name="insertion" body="foot_r"  location="-0.05 0.02 0"/>
      </path>
    </muscle>
    <!-- ankle dorsiflexor, with a retinaculum via point active in plantarflexion -->
    <muscle name="tib_ant_r" family="millard2012" tendon="stiff" max_isometric_force="900"
            optimal_fiber_length="0.09" tendon_slack_length="0.2" pennation_angle_at_optimal="0.09">
      <path interpolation="straight">
        <fixed_point name="origin"      body="tibia_r" location="0.02 -0.12 0"/>
        <via_point   name="retinaculum" body="tibia_r" location="0.035 -0.34 0"
                     coordinate="ankle_flex_r" range="-0.9 0.2"/>
        <fixed_point name="insertion"   body="foot_r"  location="0.08 0.01 0"/>
      </path>
    </muscle>
  </muscles>
  <probes>
    <umberger2010_metabolics name="metabolics" basal_rate_on="false" report_total_metabolics_only="false">
      <muscle name="rect_fem_r" ratio_slow_twitch_fibers="0.39"/>
      <muscle name="vasti_r"/>
      <muscle name="gastroc_r" ratio_slow_twitch_fibers="0.54" muscle_mass="0.3"/>
    </umberger2010_metabolics>
    <bhargava2004_metabolics name="bhargava" use_force_dependent_shortening_prop_constant="true">
      <normalized_fiber_length_dependence_on_maintenance_rate x="0 0.5 1 1.5 2" y="0.5 0.5 1 0 0"/>
      <muscle name="tib_ant_r" ratio_slow_twitch_fibers="0.7" specific_tension="300000" density="1060"
              activation_constant_slow_twitch="40" activation_constant_fast_twitch="133"
              maintenance_constant_slow_twitch="74" maintenance_constant_fast_twitch="111"/>
    </bhargava2004_metabolics>
  </probes>
</myospace_model>
