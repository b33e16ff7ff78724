#!/usr/bin/env python3
"""OpenSim 4.6 references for the Schutte1993 muscle family (tests/muscle/schutte1993_test.cpp).

Model: ../shared/models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim (90
Schutte1993Muscles, which OpenSim 4.6 reads as Schutte1993Muscle_Deprecated), read at
generation time only (its licence forbids copying it into this repository).

At each of SAMPLES sampled states (seeded, reproducible):
  - every coordinate uniform in the middle 80 % of its range, every speed uniform in
    [-3, 3] rad/s ([-0.3, 0.3] m/s for translations), set without enforcing constraints;
  - every muscle's activation uniform in [0, 1] and excitation (control) uniform in [0, 1]
    (both orders of u and a occur: the activation law branches on them); the controls are
    set with Model.setControls after realizeVelocity (the model has no controller) and read
    back to check;
  - every fibre length from a tendon strain uniform in [-0.01, 0.04] (so slack and taut
    tendons, shortening and lengthening fibres all occur) at constant muscle width:
    l_M = sqrt((l - l_T)^2 + (l_M^o sin(alpha_o))^2), l_T = l_T^s (1 + strain), at least the
    width times 1.0001; one muscle in ten instead gets l_M = width (pennation at 90 degrees,
    OpenSim's stiff-tendon branch);
then the model is realized to Acceleration and per muscle is recorded: musculotendon length
getLength (m) and lengthening speed getLengtheningSpeed (m/s), activation, excitation,
fibre length (m), and OpenSim's results: fibre velocity getFiberVelocity (m/s), tendon
force getTendonForce (N), activation derivative and fibre-length derivative
(getStateVariableDerivativeValue "activation", "fiber_length"; 1/s, m/s).

Written: validation/reference/opensim46_schutte1993_arnold2010.csv, one row per muscle and
sample (sample, muscle, l, l_dot, a, u, l_M, v_M, f_T, a_dot, l_M_dot), 17 significant
digits (the test compares within 1e-9 relative).

Usage (from the repository root, with ../shared/ present):
    /opt/osimvenv/bin/python validation/reference/generate_osim_schutte1993.py
"""
import math
import os
import random

import opensim as osim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODEL = os.path.join(ROOT, "..", "shared", "models", "opensim", "Arnold2010", "Arnold2010_pelvisFixed.osim")
if not os.path.exists(MODEL):
    MODEL = "/work/shared/models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim"
OUT = os.path.join(ROOT, "validation", "reference", "opensim46_schutte1993_arnold2010.csv")
SAMPLES = 4
SEED = 19930101


def main():
    osim.Logger.setLevelString("error")
    model = osim.Model(MODEL)
    state = model.initSystem()
    rng = random.Random(SEED)
    coords = [model.getCoordinateSet().get(i) for i in range(model.getCoordinateSet().getSize())]
    # the Python bindings do not wrap Schutte1993Muscle_Deprecated: the Muscle interface and
    # the state variables "activation" and "fiber_length" by name
    # (the model's six Thelen2003Muscles are left at their defaults)
    muscles = [model.getMuscles().get(i) for i in range(model.getMuscles().getSize())]
    muscles = [m for m in muscles if m.getConcreteClassName() == "Schutte1993Muscle_Deprecated"]
    assert len(muscles) == 90
    rows = []
    for sample in range(SAMPLES):
        for c in coords:
            if c.getLocked(state):
                continue
            lo, hi = c.getRangeMin(), c.getRangeMax()
            mid, half = 0.5 * (lo + hi), 0.4 * (hi - lo)
            c.setValue(state, rng.uniform(mid - half, mid + half), False)
            speed = 0.3 if c.getMotionType() == 2 else 3.0  # 2: translational
            c.setSpeedValue(state, rng.uniform(-speed, speed))
        model.realizeVelocity(state)
        controls = model.getControls(state)
        excitations = []
        for m in muscles:
            a = rng.uniform(0.0, 1.0)
            u = rng.uniform(0.0, 1.0)
            excitations.append(u)
            m.setStateVariableValue(state, "activation", a)
            l = m.getLength(state)
            width = m.getOptimalFiberLength() * math.sin(m.getPennationAngleAtOptimalFiberLength())
            if rng.random() < 0.1 and width > 0:
                lm = width
            else:
                strain = rng.uniform(-0.01, 0.04)
                lt = m.getTendonSlackLength() * (1.0 + strain)
                lm = max(math.sqrt(max(l - lt, 0.0) ** 2 + width * width), width * 1.0001,
                         0.05 * m.getOptimalFiberLength())
            m.setStateVariableValue(state, "fiber_length", lm)
        for i, m in enumerate(muscles):
            m.setControls(osim.Vector(1, excitations[i]), controls)
        model.realizeVelocity(state)
        model.setControls(state, controls)
        model.realizeAcceleration(state)
        for i, m in enumerate(muscles):
            assert abs(m.getExcitation(state) - excitations[i]) < 1e-15, m.getName()
            rows.append([sample, m.getName(), m.getLength(state), m.getLengtheningSpeed(state),
                         m.getStateVariableValue(state, "activation"), m.getExcitation(state),
                         m.getStateVariableValue(state, "fiber_length"),
                         m.getFiberVelocity(state), m.getTendonForce(state),
                         m.getStateVariableDerivativeValue(state, "activation"),
                         m.getStateVariableDerivativeValue(state, "fiber_length")])
    with open(OUT, "w") as f:
        f.write("sample,muscle,length,lengthening_speed,activation,excitation,fiber_length,"
                "fiber_velocity,tendon_force,activation_rate,fiber_length_rate\n")
        for r in rows:
            f.write(",".join([str(r[0]), r[1]] + ["%.17g" % x for x in r[2:]]) + "\n")
    print("wrote", OUT, len(rows), "rows")


if __name__ == "__main__":
    main()
