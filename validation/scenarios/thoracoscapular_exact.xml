<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's ThoracoscapularShoulderModel (thorax rotations free; its translations, the
     elbow and pro_sup locked, as in the file) with every muscle excited at 0.3 for 0.3 s
     from OpenSim's default state. Strict: the clavicle's, scapula's and radius's inertias
     are not physical and are used as given, as OpenSim 4.6 uses them (the radius's fails
     Simbody's own test too; on its locked joint the skeleton carries the refused part on
     the parent). The validation case also removes the second wrap of each two-wrap path
     and the three latissimus dorsi, as validation/reference/generate_osim_forward.py
     thoracoscapular_exact does: there OpenSim 4.6 is not exact (see that script). -->
<scenario name="thoracoscapular_exact" version="1">
  <model file="../../../shared/models/opensim/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim"/>
  <time start="0" end="0.3"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <excitations default="0.3"/>
</scenario>
