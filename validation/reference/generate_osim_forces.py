#!/usr/bin/env python3
"""OpenSim 4.6 references for the passive force elements and the point-on-line constraint
(tests/skeleton/passive_forces_test.cpp, validation/cases/forward_bouncing_block*.xml).

Model: OpenSim's BouncingBlock (../shared/models/opensim/BouncingBlock/bouncing_block.osim):
a block on a free joint held on ground's y axis by a PointOnLineConstraint, a two-link leg
(pin1, pin2; the foot held on the y axis too), a HuntCrossleyForce between the heel
ContactSphere and the ground ContactHalfSpace, a PointToPointSpring from the block to the
foot, a CoordinateLimitForce on pin2 and a BushingForce at the hip.

1. opensim46_forces_bouncing_block.csv: the generalized forces of each force element alone.
   For each of the model's five forces, a model where only that force applies, gravity is
   zero and the constraints are not enforced; at 12 sampled states (q, u; the block's
   rotation as body-fixed X-Y-Z angles) the accelerations are realized and the generalized force is
   f = M u_dot + b, OpenSim's calcResidualForceIgnoringConstraints at the realized u_dot
   with no applied forces. Samples: rotations and translations of the block, pin angles
   across the knee limit's transitions (pin2 in [-150, 10] deg), speeds in [-2, 2]; for the
   contact force the block is moved vertically so that the heel penetrates the half space
   by 0 to 3 mm; for the knee limit pin2 takes KNEE_ANGLES (both limits and their
   transitions); for the bushing its frame on link1 is moved and turned and all its
   stiffnesses and dampings are nonzero (BUSHING_FRAME2, BUSHING_PARAMETERS). Columns: force, rx ry rz (the block's body-fixed X-Y-Z angles: OpenSim's
   FreeJoint uses Euler angles), tx ty tz, pin1, pin2, u0..u7 (Simbody's u: the block's
   angular velocity and velocity in ground, pin1, pin2), f0..f7 (N m or N), 15
   significant digits.
2. opensim46_forward_bouncing_block.csv and opensim46_forward_bouncing_block_weak_spring.csv:
   1 s forward from the default state (assembled by initSystem) with the Manager's default
   integrator (Runge-Kutta-Merson) at accuracy 1e-8; time and every coordinate's value at
   100 Hz (the free joint's rotations as OpenSim's Coordinate::getValue reports them),
   10 significant digits. The weak-spring file's spring is 20 N/m instead of 2000.

Usage (from the repository root, with ../shared/ present):
    pip install opensim==4.6
    python3 validation/reference/generate_osim_forces.py
"""
import math
import os
import random
import sys
import time

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "models", "opensim", "BouncingBlock"))
SAMPLES = 12
# knee_limit samples: pin2 (deg) across both limits (-140, 0) and their 5 deg transitions
KNEE_ANGLES = [-150.0, -146.0, -143.0, -141.0, -139.5, -70.0, -0.5, 1.0, 2.5, 4.0, 6.0, 10.0]
# hip_bushing samples: frame2 moved off the pin axis and turned, every stiffness and damping
# nonzero, so that all six deflections act (in the file only the pin1 rotation does)
BUSHING_FRAME2 = ((0.1, 0.45, -0.05), (0.3, -0.2, 0.5))  # translation m, orientation rad
BUSHING_PARAMETERS = {"rotational_stiffness": (10.0, 20.0, 30.0), "translational_stiffness": (100.0, 200.0, 300.0),
                      "rotational_damping": (0.1, 0.2, 0.3), "translational_damping": (1.0, 2.0, 3.0)}
ACCURACY = 1e-8
RATE = 100
END_TIME = 1.0
HEEL_RADIUS = 0.05


def sample_state(rng, model, state, contact, knee_angle=None):
    """A random (q, u); with contact, the block shifted so the heel penetrates the floor.

    OpenSim's FreeJoint uses Euler angles here: its mobilizer's q are the body-fixed X-Y-Z
    angles, then the translation, then one unused slot (Simbody allocates a quaternion's 7),
    followed by pin1 and pin2; its u are the angular velocity and velocity in the parent."""
    q = state.updQ()
    values = [rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 1.2),
              rng.uniform(-0.1, 0.1), rng.uniform(0.5, 1.5), rng.uniform(-0.1, 0.1), 0.0,
              rng.uniform(-1.0, 1.0), math.radians(rng.uniform(-150.0, 10.0))]
    if knee_angle is not None:
        values[8] = math.radians(knee_angle)
    for i, v in enumerate(values):
        q.set(i, v)
    u = state.updU()
    for i in range(state.getNU()):
        u.set(i, rng.uniform(-2.0, 2.0))
    if contact:
        model.realizePosition(state)
        heel = model.getBodySet().get("link2").getPositionInGround(state)
        depth = rng.uniform(0.0, 3e-3)
        q = state.updQ()
        q.set(4, q.get(4) + (HEEL_RADIUS - depth) - heel.get(1))


def generalized_forces(model, state):
    """f = M u_dot + b with the model's (only) force applied: the residual at u_dot."""
    model.realizeAcceleration(state)
    matter = model.getMatterSubsystem()
    nu = state.getNU()
    residual = osim.Vector(nu, 0.0)
    matter.calcResidualForceIgnoringConstraints(state, osim.Vector(nu, 0.0), osim.VectorOfSpatialVec(),
                                                state.getUDot(), residual)
    return [residual.get(i) for i in range(nu)]


def force_samples(rows):
    path = os.path.join(SHARED, "bouncing_block.osim")
    original = osim.Model(path)
    names = [original.getForceSet().get(i).getName() for i in range(original.getForceSet().getSize())]
    rng = random.Random(20261220)
    for name in names:
        model = osim.Model(path)
        model.setGravity(osim.Vec3(0, 0, 0))
        for i in range(model.getForceSet().getSize()):
            force = model.getForceSet().get(i)
            force.set_appliesForce(force.getName() == name)
        for i in range(model.getConstraintSet().getSize()):
            model.getConstraintSet().get(i).set_isEnforced(False)
        if name == "hip_bushing":
            bushing = osim.BushingForce.safeDownCast(model.getForceSet().get(name))
            frame = osim.PhysicalOffsetFrame.safeDownCast(bushing.upd_frames(0))
            frame.set_translation(osim.Vec3(*BUSHING_FRAME2[0]))
            frame.set_orientation(osim.Vec3(*BUSHING_FRAME2[1]))
            for prop, value in BUSHING_PARAMETERS.items():
                getattr(bushing, "set_" + prop)(osim.Vec3(*value))
        state = model.initSystem()
        for k in range(SAMPLES):
            sample_state(rng, model, state, name == "foot_contact_force",
                         KNEE_ANGLES[k] if name == "knee_limit" else None)
            f = generalized_forces(model, state)
            q = [state.getQ().get(i) for i in (0, 1, 2, 3, 4, 5, 7, 8)]
            u = [state.getU().get(i) for i in range(state.getNU())]
            rows.append([name] + q + u + f)


def write_force_samples():
    rows = []
    force_samples(rows)
    out = os.path.join(HERE, "opensim46_forces_bouncing_block.csv")
    with open(out, "w") as f:
        f.write(",".join(["force"] + ["rx", "ry", "rz", "tx", "ty", "tz", "pin1", "pin2"] + ["u%d" % i for i in range(8)] +
                         ["f%d" % i for i in range(8)]) + "\n")
        for r in rows:
            f.write(",".join([r[0]] + ["%.15g" % v for v in r[1:]]) + "\n")
    print("wrote", out, len(rows), "rows;", osim.GetVersionAndDate())


def forward(file_name, out_name):
    model = osim.Model(os.path.join(SHARED, file_name))
    state = model.initSystem()
    coordinates = [model.getCoordinateSet().get(i) for i in range(model.getCoordinateSet().getSize())]
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    state.setTime(0.0)
    manager.initialize(state)

    def row(s):
        return [s.getTime()] + [c.getValue(s) for c in coordinates]

    rows = [row(state)]
    wall = 0.0
    for k in range(1, int(round(END_TIME * RATE)) + 1):
        start = time.perf_counter()
        state = manager.integrate(k / RATE)
        wall += time.perf_counter() - start
        rows.append(row(state))
    out = os.path.join(HERE, out_name)
    with open(out, "w") as f:
        f.write(",".join(["time"] + [c.getName() + ".q" for c in coordinates]) + "\n")
        for r in rows:
            f.write(",".join("%.10g" % v for v in r) + "\n")
    print("wrote", out, len(rows), "rows; integration %.2f s wall" % wall)


def main():
    if not os.path.isdir(SHARED):
        sys.exit("shared models not found: " + SHARED)
    write_force_samples()
    forward("bouncing_block.osim", "opensim46_forward_bouncing_block.csv")
    forward("bouncing_block_weak_spring.osim", "opensim46_forward_bouncing_block_weak_spring.csv")


if __name__ == "__main__":
    main()
