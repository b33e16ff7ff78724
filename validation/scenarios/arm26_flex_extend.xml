<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's Arm26 flexing then extending the elbow with the shoulder held at 0 (locked in
     OpenSim, a constant prescribed motion here): the flexors (BIClong, BICshort, BRA) at
     0.3 and the triceps at 0.05 for 0-0.5 s, then flexors 0.05 and triceps 0.15, each
     switch a 10 ms linear ramp over [0.5, 0.51] s; from OpenSim's default state for 1 s.
     The elbow flexes from 0 to about 2.25 rad and extends back to about 0.27 rad: the
     conditions of validation/reference/generate_osim_forward.py arm26_flex_extend.
     Initial activations are the .osim file's default_activation (the validation case takes
     them from the converted file). -->
<scenario name="arm26_flex_extend" version="1">
  <model file="../../../shared/models/opensim/Arm26/arm26.osim"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
  <prescribed_motion>
    <constant coordinate="r_shoulder_elev" value="0"/>
  </prescribed_motion>
  <excitations>
    <piecewise_linear muscle="BIClong" times="0 0.5 0.51 1" values="0.3 0.3 0.05 0.05"/>
    <piecewise_linear muscle="BICshort" times="0 0.5 0.51 1" values="0.3 0.3 0.05 0.05"/>
    <piecewise_linear muscle="BRA" times="0 0.5 0.51 1" values="0.3 0.3 0.05 0.05"/>
    <piecewise_linear muscle="TRIlong" times="0 0.5 0.51 1" values="0.05 0.05 0.15 0.15"/>
    <piecewise_linear muscle="TRIlat" times="0 0.5 0.51 1" values="0.05 0.05 0.15 0.15"/>
    <piecewise_linear muscle="TRImed" times="0 0.5 0.51 1" values="0.05 0.05 0.15 0.15"/>
  </excitations>
</scenario>
