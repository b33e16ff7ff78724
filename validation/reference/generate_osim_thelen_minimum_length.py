#!/usr/bin/env python3
"""OpenSim 4.6 Thelen2003Muscle at and below an unpennated fibre's minimum length.

The reference values of tests/muscle/contraction_dynamics_test.cpp ("An unpennated Thelen
fibre ..."): gait2392's gem_r parameters on a straight path from ground to a body on a
slider joint (path length = the coordinate), activation state 0.5, speed 0, the fibre-length
state set directly; printed to 17 digits after realizeDynamics.

Usage: python3 validation/reference/generate_osim_thelen_minimum_length.py (opensim==4.6)
"""
import opensim as osim

def build():
    model = osim.Model()
    model.setGravity(osim.Vec3(0))
    body = osim.Body("b", 1.0, osim.Vec3(0), osim.Inertia(1))
    model.addBody(body)
    joint = osim.SliderJoint("s", model.getGround(), body)
    model.addJoint(joint)
    m = osim.Thelen2003Muscle("gem", 164, 0.024, 0.039, 0.0)  # gait2392 gem_r
    m.set_FmaxTendonStrain(0.033); m.set_KshapeActive(0.5); m.set_KshapePassive(4)
    m.set_Af(0.3); m.set_Flen(1.8); m.setMaxContractionVelocity(10)
    m.addNewPathPoint("p0", model.getGround(), osim.Vec3(0))
    m.addNewPathPoint("p1", body, osim.Vec3(0))
    model.addForce(m)
    s = model.initSystem()
    return model, joint, m, s

model, joint, m, s = build()
print("minimum_fiber_length %.17g" % m.getMinimumFiberLength())
for l_mt, l_m in [(0.03978, 0.0), (0.03978, -1e-4), (0.038, 0.0), (0.038, 1e-4), (0.03978, 1e-4)]:
    joint.getCoordinate().setValue(s, l_mt)
    joint.getCoordinate().setSpeedValue(s, 0.0)
    m.setActivation(s, 0.5)
    m.setFiberLength(s, l_m)
    model.realizeDynamics(s)
    print("l_mt %.17g state %.17g -> length %.17g fiber_velocity %.17g tendon_force %.17g fiber_force %.17g fal %.17g tendon_length %.17g"
          % (m.getLength(s), l_m, m.getFiberLength(s), m.getFiberVelocity(s), m.getTendonForce(s),
             m.getFiberForce(s), m.getActiveForceLengthMultiplier(s), m.getTendonLength(s)))
