<?xml version="1.0" encoding="UTF-8"?>
<!-- Superseded by arnold2010_schutte.xml (validation case forward_arnold2010_rotations):
     the importer now builds the file's Schutte1993Muscles exactly (schutte1993 family), not
     the Thelen2003 muscles this scenario and its reference (opensim46_forward_arnold2010_exact.csv)
     were made for; kept for the record. Original description:
     OpenSim's Arnold2010_pelvisFixed (pelvis fixed; subtalar and mtp locked, as in the
     file) with every muscle excited at 0.3 for 0.25 s from OpenSim's default state, both
     knees held at their default angles (locked in OpenSim, a constant prescribed motion
     here; the patellae follow through their couplers). Lenient: its 90 Schutte1993Muscles
     become Thelen2003 muscles with their forces, lengths, pennation and maximum velocity
     (the reference run makes the same replacement in OpenSim), and the toes' non-physical
     inertias spheres (the reference run gives OpenSim the same; it would use the file's). The validation case also removes the
     gastrocnemii's condyle ellipsoids (no path has two wraps in contact at once) and
     addmagMid's femoral-shaft ellipsoids (NaN force directions in OpenSim 4.6), as
     validation/reference/generate_osim_forward.py arnold2010_exact does. -->
<scenario name="arnold2010_exact" version="1">
  <model file="../../../shared/models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim" lenient="true"/>
  <time start="0" end="0.25"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <prescribed_motion>
    <constant coordinate="knee_angle_r" value="0.0174521"/>
    <constant coordinate="knee_angle_l" value="0.07473536"/>
  </prescribed_motion>
  <excitations default="0.3"/>
</scenario>
