#!/usr/bin/env python3
"""OpenSim 4.6 references for ExpressionBasedCoordinateForce, ExpressionBasedPointToPointForce
and SmoothSphereHalfSpaceForce (tests/skeleton/passive_forces_test.cpp,
tests/convert/osim_forces_test.cpp).

1. data/models/opensim/opensim46_expression_forces.osim: a small model built here. A block on a FreeJoint
   ("free": rx ry rz tx ty tz) and a link on a PinJoint ("pin", 2 m above the origin), with
   - pin_law: ExpressionBasedCoordinateForce on pin_angle using +, -, *, /, ^, unary minus,
     sin, square, step, max and whitespace (OpenSim strips it before parsing);
   - height_law: ExpressionBasedCoordinateForce on ty (a translation) with exp and cos;
   - tether: ExpressionBasedPointToPointForce from a point on the link to a point on the
     block, F = 50 (d - 0.8) + 3 ddot + 0.1 d^3 + tanh(ddot);
   - ball_contact: SmoothSphereHalfSpaceForce between a ContactSphere on the block and a
     ContactHalfSpace on ground (the floor y = 0, rotated -90 deg about z), every friction
     coefficient and the dissipation nonzero.
2. opensim46_expression_forces.csv: for each force alone (the others appliesForce = false),
   gravity zero, at 12 sampled states (q, u) the accelerations are realized and the
   generalized force is f = M u_dot + b (calcResidualForceIgnoringConstraints at the
   realized u_dot, as generate_osim_forces.py). For ball_contact the block is moved so that
   the sphere penetrates the floor by -1 mm (above it: the smooth force is small but not 0)
   to 4 mm, and the speeds are in [-0.3, 0.3] (not [-2, 2]) so that the sphere mostly does
   not leave the floor faster than 2 / (3 dissipation), where the smooth force vanishes. Columns: force, rx ry rz (body-fixed X-Y-Z angles), tx ty tz, pin, u0..u6
   (the block's angular velocity and velocity in ground, the pin's rate), f0..f6 (N m or N),
   17 significant digits.
3. opensim46_forward_expression_forces.csv: the model with all four forces and gravity,
   FORWARD_END s forward from its default state (the sphere 1 cm above the floor, the block
   moving at 0.5 m/s along x and -0.2 m/s along z, the pin at 0.3 rad) with the Manager's
   default integrator (Runge-Kutta-Merson) at accuracy 1e-8; time and every coordinate at
   100 Hz, 10 significant digits.
4. Printed: the sign of ExpressionBasedPointToPointForce (expression "1": the force on body1
   points toward point2, i.e. a positive value pulls the points together).

Usage (from the repository root):
    /opt/osimvenv/bin/python validation/reference/generate_osim_expression_forces.py
"""
import math
import os
import random

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "..", "..", "data", "models", "opensim", "opensim46_expression_forces.osim")
SAMPLES = 12
RADIUS = 0.05
SPHERE_CENTRE = (0.02, -0.1, 0.03)  # in the block
FORWARD_END = 0.5
ACCURACY = 1e-8
RATE = 100


def build_model():
    model = osim.Model()
    model.setName("expression_forces")
    block = osim.Body("block", 2.0, osim.Vec3(0.01, 0.02, -0.01), osim.Inertia(0.2, 0.25, 0.3, 0.01, -0.02, 0.005))
    link = osim.Body("link", 1.0, osim.Vec3(0, -0.5, 0), osim.Inertia(0.05, 0.01, 0.05))
    model.addBody(block)
    model.addBody(link)
    free = osim.FreeJoint("free", model.getGround(), block)
    names = ["rx", "ry", "rz", "tx", "ty", "tz"]
    for i, n in enumerate(names):
        free.upd_coordinates(i).setName(n)
    # the forward run's start: the sphere 1 cm above the floor, sliding along x at 0.5 m/s
    free.upd_coordinates(4).setDefaultValue(0.16)
    free.upd_coordinates(3).setDefaultSpeedValue(0.5)
    free.upd_coordinates(5).setDefaultSpeedValue(-0.2)
    model.addJoint(free)
    pin = osim.PinJoint("pin", model.getGround(), osim.Vec3(0, 2, 0), osim.Vec3(0), link, osim.Vec3(0), osim.Vec3(0))
    pin.upd_coordinates(0).setName("pin_angle")
    pin.upd_coordinates(0).setDefaultValue(0.3)
    model.addJoint(pin)

    pin_law = osim.ExpressionBasedCoordinateForce(
        "pin_angle", "-10*q - 0.5*qdot + 2*sin(3*q)^2 - step(q)*qdot^3 + max(q, -0.2)/(1 + square(qdot))")
    pin_law.setName("pin_law")
    model.addForce(pin_law)
    height_law = osim.ExpressionBasedCoordinateForce("ty", "-100*(q-0.1)-2*qdot+exp(-q)*cos(qdot)")
    height_law.setName("height_law")
    model.addForce(height_law)
    tether = osim.ExpressionBasedPointToPointForce("link", osim.Vec3(0.1, -1.0, 0.05), "block",
                                                   osim.Vec3(0.05, 0.1, -0.1), "50*(d-0.8)+3*ddot+0.1*d^3+tanh(ddot)")
    tether.setName("tether")
    model.addForce(tether)

    ball = osim.ContactSphere(RADIUS, osim.Vec3(*SPHERE_CENTRE), block, "ball")
    floor = osim.ContactHalfSpace(osim.Vec3(0, 0, 0), osim.Vec3(0, 0, -0.5 * math.pi), model.getGround(), "floor")
    model.addContactGeometry(ball)
    model.addContactGeometry(floor)
    contact = osim.SmoothSphereHalfSpaceForce("ball_contact", ball, floor)
    contact.set_stiffness(1e7)
    contact.set_dissipation(2.0)
    contact.set_static_friction(0.8)
    contact.set_dynamic_friction(0.6)
    contact.set_viscous_friction(0.4)
    contact.set_transition_velocity(0.1)
    contact.set_hertz_smoothing(300.0)
    contact.set_hunt_crossley_smoothing(50.0)
    model.addForce(contact)
    model.finalizeConnections()
    model.printToXML(MODEL)


def sample_state(rng, model, state, contact):
    """Random q, u; FreeJoint q: X-Y-Z angles, translation, one unused slot, then the pin."""
    values = [rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 1.2),
              rng.uniform(-0.3, 0.3), rng.uniform(0.5, 1.5), rng.uniform(-0.3, 0.3), 0.0,
              rng.uniform(-1.0, 1.0)]
    q = state.updQ()
    for i, v in enumerate(values):
        q.set(i, v)
    u = state.updU()
    speed = 0.3 if contact else 2.0  # contact: mostly not separating faster than 2 / (3 c)
    for i in range(state.getNU()):
        u.set(i, rng.uniform(-speed, speed))
    if contact:
        model.realizePosition(state)
        centre = model.getBodySet().get("block").findStationLocationInGround(state, osim.Vec3(*SPHERE_CENTRE))
        depth = rng.uniform(-1e-3, 4e-3)
        q = state.updQ()
        q.set(4, q.get(4) + (RADIUS - depth) - centre.get(1))


def generalized_forces(model, state):
    model.realizeAcceleration(state)
    nu = state.getNU()
    residual = osim.Vector(nu, 0.0)
    model.getMatterSubsystem().calcResidualForceIgnoringConstraints(
        state, osim.Vector(nu, 0.0), osim.VectorOfSpatialVec(), state.getUDot(), residual)
    return [residual.get(i) for i in range(nu)]


def write_samples():
    names = ["pin_law", "height_law", "tether", "ball_contact"]
    rng = random.Random(20261221)
    rows = []
    for name in names:
        model = osim.Model(MODEL)
        model.setGravity(osim.Vec3(0, 0, 0))
        for i in range(model.getForceSet().getSize()):
            force = model.getForceSet().get(i)
            force.set_appliesForce(force.getName() == name)
        state = model.initSystem()
        assert state.getNQ() == 8 and state.getNU() == 7, (state.getNQ(), state.getNU())
        for _ in range(SAMPLES):
            sample_state(rng, model, state, name == "ball_contact")
            f = generalized_forces(model, state)
            q = [state.getQ().get(i) for i in (0, 1, 2, 3, 4, 5, 7)]
            u = [state.getU().get(i) for i in range(7)]
            rows.append([name] + q + u + f)
    out = os.path.join(HERE, "opensim46_expression_forces.csv")
    with open(out, "w") as f:
        f.write(",".join(["force", "rx", "ry", "rz", "tx", "ty", "tz", "pin"] + ["u%d" % i for i in range(7)] +
                         ["f%d" % i for i in range(7)]) + "\n")
        for r in rows:
            f.write(",".join([r[0]] + ["%.17g" % v for v in r[1:]]) + "\n")
    print("wrote", out, len(rows), "rows;", osim.GetVersionAndDate())


def forward():
    model = osim.Model(MODEL)
    state = model.initSystem()
    coordinates = [model.getCoordinateSet().get(i) for i in range(model.getCoordinateSet().getSize())]
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    state.setTime(0.0)
    manager.initialize(state)
    rows = [[state.getTime()] + [c.getValue(state) for c in coordinates]]
    for k in range(1, int(round(FORWARD_END * RATE)) + 1):
        state = manager.integrate(k / RATE)
        rows.append([state.getTime()] + [c.getValue(state) for c in coordinates])
    out = os.path.join(HERE, "opensim46_forward_expression_forces.csv")
    with open(out, "w") as f:
        f.write(",".join(["time"] + [c.getName() + ".q" for c in coordinates]) + "\n")
        for r in rows:
            f.write(",".join("%.10g" % v for v in r) + "\n")
    print("wrote", out, len(rows), "rows")


def point_force_sign():
    """Two free bodies 1 m apart on x, expression "1": the force OpenSim puts on body1."""
    model = osim.Model()
    a = osim.Body("a", 1.0, osim.Vec3(0), osim.Inertia(1, 1, 1))
    b = osim.Body("b", 1.0, osim.Vec3(0), osim.Inertia(1, 1, 1))
    model.addBody(a)
    model.addBody(b)
    model.addJoint(osim.SliderJoint("ja", model.getGround(), osim.Vec3(0), osim.Vec3(0), a, osim.Vec3(0), osim.Vec3(0)))
    model.addJoint(osim.SliderJoint("jb", model.getGround(), osim.Vec3(1, 0, 0), osim.Vec3(0), b, osim.Vec3(0),
                                    osim.Vec3(0)))
    force = osim.ExpressionBasedPointToPointForce("a", osim.Vec3(0), "b", osim.Vec3(0), "1")
    model.addForce(force)
    model.setGravity(osim.Vec3(0, 0, 0))
    state = model.initSystem()
    model.realizeAcceleration(state)
    print("ExpressionBasedPointToPointForce \"1\", body1 at x = 0, body2 at x = 1: udot =",
          [state.getUDot().get(i) for i in range(2)], "(body1 +x, body2 -x: pulls together)")


def main():
    build_model()
    print("wrote", MODEL, os.path.getsize(MODEL), "bytes")
    write_samples()
    forward()
    point_force_sign()


if __name__ == "__main__":
    main()
