<?xml version="1.0" encoding="UTF-8"?>
<!--
  elbow_wrap.xml: a forearm on a pin elbow below a fixed humerus, with three muscles whose
  paths wrap: the triceps over a cylinder about the elbow axis (posterior side, quadrant
  -x; it wraps as the elbow flexes), the brachialis over an ellipsoid on the front of the
  distal humerus (quadrant +x; it wraps near full extension and lifts off as the elbow
  flexes), and the biceps over a sphere at the elbow's front (it touches near full
  extension). Made for myospace (not derived from a published model): round, plausible
  values for an adult arm. Frames: x anterior, y up, z lateral; flexion is positive about z.
  docs/model-format.md describes every element.
-->
<myospace_model version="1" name="elbow_wrap">
  <gravity value="0 -9.80665 0"/>

  <bodies>
    <body name="humerus" mass="2"   mass_center="0 -0.15 0" inertia="0.015 0.0015 0.015"/>
    <body name="forearm" mass="1.2" mass_center="0 -0.12 0" inertia="0.0063 0.0006 0.0063"/>
  </bodies>

  <joints>
    <joint name="shoulder" kind="weld" parent="ground" child="humerus"/>
    <joint name="elbow" kind="pin" parent="humerus" child="forearm">
      <frame_in_parent position="0 -0.3 0"/>
      <coordinate name="elbow_flexion" default_value="0.3" range="0 2.4"/>
    </joint>
  </joints>

  <wrap_objects>
    <!-- the elbow's posterior surface: radius 2 cm about the elbow axis -->
    <wrap_object name="olecranon" body="humerus" kind="cylinder" dimensions="0.02 0.08 0" quadrant="-x">
      <frame position="0 -0.3 0"/>
    </wrap_object>
    <!-- the front of the distal humerus -->
    <wrap_object name="distal_humerus" body="humerus" kind="ellipsoid" dimensions="0.015 0.03 0.02" quadrant="+x">
      <frame position="0.008 -0.26 0"/>
    </wrap_object>
    <!-- the front of the elbow joint capsule -->
    <wrap_object name="capsule" body="humerus" kind="sphere" dimensions="0.018 0 0" quadrant="+x">
      <frame position="0.012 -0.3 0"/>
    </wrap_object>
  </wrap_objects>

  <muscles>
    <muscle name="biceps" family="millard2012" tendon="elastic"
            max_isometric_force="600" optimal_fiber_length="0.12" tendon_slack_length="0.16">
      <path>
        <fixed_point name="origin"    body="humerus" location="0.025 -0.05 0"/>
        <fixed_point name="insertion" body="forearm" location="0.02 -0.05 0"/>
        <wrap object="capsule"/>
      </path>
    </muscle>
    <muscle name="brachialis" family="millard2012" tendon="elastic"
            max_isometric_force="700" optimal_fiber_length="0.09" tendon_slack_length="0.05">
      <path>
        <fixed_point name="origin"    body="humerus" location="0.018 -0.17 0"/>
        <fixed_point name="insertion" body="forearm" location="0.012 -0.035 0"/>
        <wrap object="distal_humerus" method="hybrid"/>
      </path>
    </muscle>
    <muscle name="triceps" family="millard2012" tendon="elastic"
            max_isometric_force="800" optimal_fiber_length="0.1" tendon_slack_length="0.13">
      <path>
        <fixed_point name="origin"    body="humerus" location="-0.03 -0.1 0"/>
        <fixed_point name="insertion" body="forearm" location="-0.025 -0.025 0"/>
        <wrap object="olecranon"/>
      </path>
    </muscle>
  </muscles>

  <stations>
    <station name="hand" body="forearm" location="0 -0.27 0"/>
  </stations>
</myospace_model>
