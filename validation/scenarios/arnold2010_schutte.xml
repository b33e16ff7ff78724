<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's Arnold2010_pelvisFixed (pelvis fixed; subtalar and mtp locked, as in the
     file) with its own 90 Schutte1993Muscles (the schutte1993 family, exact) and every
     muscle excited at 0.3 for 0.25 s from OpenSim's default state, both knees held at their
     default angles (locked in OpenSim, a constant prescribed motion here; the patellae
     follow through their couplers). Strict: the six Thelen2003Muscles' Vmax0 and damping
     are ignored, as OpenSim 4.6 ignores them, and the toes' non-physical inertias are used
     as given, as OpenSim uses them (on their locked mtp joints). The validation case also
     removes the gastrocnemii's condyle ellipsoids and addmagMid's femoral-shaft
     ellipsoids, as validation/reference/generate_osim_forward.py arnold2010_schutte does. -->
<scenario name="arnold2010_schutte" version="1">
  <model file="../../../shared/models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim"/>
  <time start="0" end="0.25"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <prescribed_motion>
    <constant coordinate="knee_angle_r" value="0.0174521"/>
    <constant coordinate="knee_angle_l" value="0.07473536"/>
  </prescribed_motion>
  <excitations default="0.3"/>
</scenario>
