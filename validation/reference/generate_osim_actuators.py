#!/usr/bin/env python3
"""OpenSim 4.6 reference for the actuators' generalized forces (tests/sim/actuator_forces_test.cpp).

Builds a small spatial model (data/models/opensim/actuators_test_model.osim, written by this
script): a thigh on a PinJoint to ground, a shank on a UniversalJoint, a foot on a
SliderJoint, no muscles; and one of each actuator class the importer maps:
    knee_y_motor   CoordinateActuator on knee_y, optimal_force 7
    knee_torque    TorqueActuator shank/thigh, axis (0.3 0.5 0.8) in the shank frame, 11
    hip_torque     TorqueActuator thigh/ground, axis (0 0.6 0.8) in ground, 5
    foot_push      PointActuator on the foot, point and direction in the foot frame, 13
    foot_pull      PointActuator on the foot, point and direction in ground, 3
    hamstring_pa   PathActuator thigh -> shank -> foot (3 points), optimal_force 17
    spring         PathSpring ground -> shank, resting 0.3 m, stiffness 500 N/m, dissipation 0.2 s/m

At 4 sampled states (q, u seeded random) and a control per sample (beyond max_control for
one sample: OpenSim does not clamp) it writes, per actuator and sample, the generalized force
of that actuator alone,
    tau = M (udot_with - udot_without),
udot from realizeAcceleration with only that actuator applying force (Force.setAppliesForce
on the state) and with none, M from SimbodyMatterSubsystem.calcM; and the actuator's own
force (getActuation; PathSpring: getTension) and, for path elements, length and lengthening
speed. Coordinates are in CoordinateSet order, which is the mobility order for these joints.
10 significant digits.

Usage (from the repository root): /opt/osimvenv/bin/python validation/reference/generate_osim_actuators.py
writes data/models/opensim/actuators_test_model.osim and opensim46_actuator_forces.csv.
"""
import os
import random

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
V = osim.Vec3


def build():
    m = osim.Model()
    m.setName("actuators_test")
    thigh = osim.Body("thigh", 2.0, V(0, -0.2, 0), osim.Inertia(0.03, 0.01, 0.03))
    shank = osim.Body("shank", 1.5, V(0, -0.2, 0), osim.Inertia(0.02, 0.005, 0.02))
    foot = osim.Body("foot", 0.8, V(0.05, -0.02, 0), osim.Inertia(0.002, 0.003, 0.004))
    hip = osim.PinJoint("hip", m.getGround(), V(0, 1, 0), V(0, 0, 0), thigh, V(0, 0, 0), V(0, 0, 0))
    knee = osim.UniversalJoint("knee", thigh, V(0, -0.4, 0), V(0.1, 0.2, 0), shank, V(0, 0, 0), V(0, 0, 0))
    ankle = osim.SliderJoint("ankle", shank, V(0, -0.4, 0), V(0, 0, 0.3), foot, V(0, 0, 0), V(0, 0, 0))
    hip.upd_coordinates(0).setName("hip_flex")
    knee.upd_coordinates(0).setName("knee_x")
    knee.upd_coordinates(1).setName("knee_y")
    ankle.upd_coordinates(0).setName("ankle_slide")
    for b in (thigh, shank, foot):
        m.addBody(b)
    for j in (hip, knee, ankle):
        m.addJoint(j)

    ca = osim.CoordinateActuator("knee_y")
    ca.setName("knee_y_motor")
    ca.setOptimalForce(7)
    ca.setMinControl(-1)
    ca.setMaxControl(1)
    m.addForce(ca)
    kt = osim.TorqueActuator(shank, thigh, V(0.3, 0.5, 0.8), False)
    kt.setName("knee_torque")
    kt.setOptimalForce(11)
    m.addForce(kt)
    ht = osim.TorqueActuator(thigh, m.getGround(), V(0, 0.6, 0.8), True)
    ht.setName("hip_torque")
    ht.setOptimalForce(5)
    m.addForce(ht)
    fp = osim.PointActuator("foot")
    fp.setName("foot_push")
    fp.set_point(V(0.1, -0.05, 0.02))
    fp.set_direction(V(1, 2, -0.5))
    fp.set_point_is_global(False)
    fp.set_force_is_global(False)
    fp.setOptimalForce(13)
    m.addForce(fp)
    fg = osim.PointActuator("foot")
    fg.setName("foot_pull")
    fg.set_point(V(0.2, 0.1, 0.05))
    fg.set_direction(V(0, -1, 0.2))
    fg.set_point_is_global(True)
    fg.set_force_is_global(True)
    fg.setOptimalForce(3)
    m.addForce(fg)
    pa = osim.PathActuator()
    pa.setName("hamstring_pa")
    pa.addNewPathPoint("p1", thigh, V(0.05, -0.1, 0.02))
    pa.addNewPathPoint("p2", shank, V(0.03, -0.2, 0.0))
    pa.addNewPathPoint("p3", foot, V(0.0, 0.02, 0.01))
    pa.setOptimalForce(17)
    m.addForce(pa)
    ps = osim.PathSpring("spring", 0.3, 500, 0.2)
    ps.updGeometryPath().appendNewPathPoint("s1", m.getGround(), V(0.1, 0.9, 0.05))
    ps.updGeometryPath().appendNewPathPoint("s2", shank, V(0.02, -0.3, 0.01))
    m.addForce(ps)
    m.finalizeConnections()
    return m


def main():
    model = build()
    model_file = os.path.join(HERE, "..", "..", "data", "models", "opensim", "actuators_test_model.osim")
    model.printToXML(model_file)
    model = osim.Model(model_file)  # what the importer reads
    state = model.initSystem()
    coordinates = [model.getCoordinateSet().get(i) for i in range(model.getCoordinateSet().getSize())]
    forces = [model.getForceSet().get(i) for i in range(model.getForceSet().getSize())]
    actuators = model.getActuators()
    matter = model.getMatterSubsystem()
    rng = random.Random(20261220)
    controls_per_sample = [0.7, -1.3, 2.5, 0.35]
    header = ["sample", "actuator", "control"] + [c.getName() + ".q" for c in coordinates]
    header += [c.getName() + ".u" for c in coordinates] + [c.getName() + ".tau" for c in coordinates]
    header += ["force", "length", "lengthening_speed"]
    rows = []
    for sample, control in enumerate(controls_per_sample):
        q = [rng.uniform(-0.8, 0.8) for _ in coordinates]
        u = [rng.uniform(-2.0, 2.0) for _ in coordinates]
        for c, qi, ui in zip(coordinates, q, u):
            c.setValue(state, qi, False)
            c.setSpeedValue(state, ui)

        def udot(active):
            for f in forces:
                f.setAppliesForce(state, f.getName() == active)
            model.realizeVelocity(state)
            controls = model.updControls(state)
            controls.setToZero()
            for i in range(actuators.getSize()):
                a = actuators.get(i)
                if a.getName() == active:
                    a.addInControls(osim.Vector(1, control), controls)
            model.setControls(state, controls)
            model.realizeAcceleration(state)
            return [c.getAccelerationValue(state) for c in coordinates]

        base = udot(None)
        M = osim.Matrix()
        matter.calcM(state, M)
        for f in forces:
            with_it = udot(f.getName())
            d = [a - b for a, b in zip(with_it, base)]
            tau = [sum(M.get(i, j) * d[j] for j in range(len(d))) for i in range(len(d))]
            length = speed = 0.0
            if f.getConcreteClassName() == "PathSpring":
                spring = osim.PathSpring.safeDownCast(f)
                value = spring.getTension(state)
                length, speed = spring.getLength(state), spring.getLengtheningSpeed(state)
            else:
                value = osim.ScalarActuator.safeDownCast(f).getActuation(state)
                if f.getConcreteClassName() == "PathActuator":
                    p = osim.PathActuator.safeDownCast(f)
                    length, speed = p.getLength(state), p.getLengtheningSpeed(state)
            rows.append([sample, f.getName(), control] + q + u + tau + [value, length, speed])
    out = os.path.join(HERE, "opensim46_actuator_forces.csv")
    with open(out, "w") as fh:
        fh.write(",".join(header) + "\n")
        for r in rows:
            fh.write(",".join(x if isinstance(x, str) else ("%d" % x if isinstance(x, int) else "%.10g" % x)
                              for x in r) + "\n")
    print("wrote", out, len(rows), "rows;", osim.GetVersionAndDate())


if __name__ == "__main__":
    main()
