#!/usr/bin/env python3
"""OpenSim 4.6 reference for the ellipsoid joint (tests/convert/osim_ellipsoid_joint_test.cpp).

Model (written to data/models/opensim/ellipsoid_joint_test_model.osim): ground and one body
"link" (1.3 kg, its COM and inertia off the axes) on an EllipsoidJoint "ellipsoid" with
radii_x_y_z = (0.07, 0.15, 0.1) m, whose parent frame on ground and child frame on the link
are offset and turned, so that every term of F, M and the ellipsoid matters. Gravity
(0, -9.80665, 0) m/s^2. OpenSim builds Simbody's MobilizedBody::Ellipsoid with Euler angles:
its q are the coordinates rx, ry, rz (body-fixed X-Y-Z angles of M in F) and its u the
angular velocity of M in F, expressed in F, which are the coordinates' speeds.

opensim46_ellipsoid_joint.csv: at SAMPLES states, the coordinates set (rx, ry, rz uniform in
[-1, 1] rad; the first state all zero) and the speeds (uniform in [-3, 3] rad/s; the first
two states zero), the accelerations realized with no applied force but gravity. Columns:
rx ry rz (rad), u0 u1 u2 (rad/s, the coordinates' speeds), udot0..2 (rad/s^2), p_x p_y p_z
(m, the link's origin in ground), R00..R22 (the link's rotation in ground, row major),
qdot0..2 (rad/s, the Euler-angle rates, for the record), 17 significant digits (exact
doubles).

Usage (from the repository root):
    pip install opensim==4.6
    python3 validation/reference/generate_osim_ellipsoid_joint.py
"""
import os
import random

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLES = 12
RADII = (0.07, 0.15, 0.1)  # m


def build_model():
    model = osim.Model()
    model.setName("ellipsoid_joint_test")
    model.setGravity(osim.Vec3(0, -9.80665, 0))
    link = osim.Body("link", 1.3, osim.Vec3(0.02, -0.05, 0.01),
                     osim.Inertia(0.012, 0.02, 0.015, 0.001, -0.002, 0.0005))
    model.addBody(link)
    joint = osim.EllipsoidJoint("ellipsoid",
                                model.getGround(), osim.Vec3(0.1, 0.5, -0.2), osim.Vec3(0.3, -0.2, 0.1),
                                link, osim.Vec3(0.03, -0.1, 0.02), osim.Vec3(0.1, 0.2, -0.3),
                                osim.Vec3(*RADII))
    for i, name in enumerate(("rx", "ry", "rz")):
        joint.upd_coordinates(i).setName(name)
    model.addJoint(joint)
    model.finalizeConnections()
    return model


def main():
    model = build_model()
    osim_path = os.path.join(HERE, "..", "..", "data", "models", "opensim", "ellipsoid_joint_test_model.osim")
    model.printToXML(osim_path)
    model = osim.Model(osim_path)  # the file, as the test reads it
    state = model.initSystem()
    coordinates = [model.getCoordinateSet().get(name) for name in ("rx", "ry", "rz")]
    link = model.getBodySet().get("link")
    rng = random.Random(20261220)
    rows = []
    for k in range(SAMPLES):
        angles = [0.0, 0.0, 0.0] if k == 0 else [rng.uniform(-1.0, 1.0) for _ in range(3)]
        speeds = [0.0, 0.0, 0.0] if k < 2 else [rng.uniform(-3.0, 3.0) for _ in range(3)]
        for c, a, w in zip(coordinates, angles, speeds):
            c.setValue(state, a, False)
            c.setSpeedValue(state, w)
        model.realizeAcceleration(state)
        u = [state.getU().get(i) for i in range(3)]
        assert all(abs(u[i] - speeds[i]) == 0 for i in range(3)), "coordinate speeds are not the mobilizer's u"
        udot = [state.getUDot().get(i) for i in range(3)]
        qdot = [state.getQDot().get(i) for i in range(3)]
        p = link.getPositionInGround(state)
        R = link.getTransformInGround(state).R()
        rows.append(angles + u + udot + [p.get(i) for i in range(3)] +
                    [R.get(i, j) for i in range(3) for j in range(3)] + qdot)
    out = os.path.join(HERE, "opensim46_ellipsoid_joint.csv")
    with open(out, "w") as f:
        f.write(",".join(["rx", "ry", "rz", "u0", "u1", "u2", "udot0", "udot1", "udot2", "p_x", "p_y", "p_z"] +
                         ["R%d%d" % (i, j) for i in range(3) for j in range(3)] +
                         ["qdot0", "qdot1", "qdot2"]) + "\n")
        for r in rows:
            f.write(",".join("%.17g" % v for v in r) + "\n")
    print("wrote", osim_path, "and", out, len(rows), "rows;", osim.GetVersionAndDate())


if __name__ == "__main__":
    main()
