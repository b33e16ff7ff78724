<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenSim's BouncingBlock (a block on a free joint and a two-link leg, each held on ground's
     y axis by a PointOnLineConstraint; HuntCrossleyForce heel contact, PointToPointSpring,
     CoordinateLimitForce at the knee, BushingForce at the hip; no muscles) falling for 1 s
     from OpenSim's default state: the conditions of validation/reference/generate_osim_forces.py. -->
<scenario name="bouncing_block_weak_spring" version="1">
  <model file="../../../shared/models/opensim/BouncingBlock/bouncing_block_weak_spring.osim"/>
  <time start="0" end="1"/>
  <integrator relative_tolerance="1e-8" absolute_tolerance="1e-8" max_step="0.01"/>
  <output rate="100"/>
</scenario>
