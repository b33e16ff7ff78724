<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's ThoracoscapularShoulderModel (thorax rotations free; its translations, the
     elbow and pro_sup locked, as in the file) with every muscle excited at 0.3 for 0.3 s
     from OpenSim's default state. Lenient: the file's radius inertia fails Simbody's own
     inertia test and becomes OpenSim's fallback sphere (the reference run gives OpenSim the
     same sphere: OpenSim 4.6 would simulate the file's as it is); the clavicle's and
     scapula's, not physical but passing that test, are used as given. The validation case
     also removes the second wrap of each two-wrap path and the three latissimus dorsi, as
     validation/reference/generate_osim_forward.py thoracoscapular_exact does: there OpenSim
     4.6 is not exact (see that script). -->
<scenario name="thoracoscapular_exact" version="1">
  <model file="../../../shared/models/opensim/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim" lenient="true"/>
  <time start="0" end="0.3"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.3"/>
</scenario>
