#!/usr/bin/env python3
"""OpenSim 4.6 reference values of metabolics probes for tests/metabolics.

Model: ../shared/models/opensim/Gait10dof18musc/subject01_metabolics.osim (ten coordinates,
eighteen Millard2012EquilibriumMuscles with compliant tendons) with its own
Umberger2010MuscleMetabolicsProbe "metabolics" (basal rate off, every muscle reported) and
the three probes of opensim46_metabolics_extra_probes.xml inserted into its ProbeSet
(an Umberger2010 probe with non-default options, a Bhargava2004 probe with OpenSim's
defaults and one with non-default options and its own maintenance curve).

At each of SAMPLES sampled states (seeded, reproducible):
  - every coordinate uniform in the middle 60 % of its range (the pelvis translations
    in [-0.2, 0.2] m and [0.8, 1.0] m), every speed uniform in [-3, 3] rad/s
    ([-1, 1] m/s for translations), set without enforcing constraints (the model has none);
  - every muscle's activation uniform in [0.02, 1] and its excitation (control) uniform in
    [0.01, 1] (both orders of u and a occur, as the probes branch on them); the controls
    are set with Model.setControls after realizeVelocity (the model has no controller) and
    read back to check;
  - every fibre length from Model.equilibrateMuscles at that state, then scaled by a
    uniform factor in [0.9, 1.1] so that fibres shorten and lengthen at a range of speeds;
then the model is realized to Acceleration and each probe's getProbeOutputs() is
recorded (OpenSim's order: TOTAL, BASAL, one per muscle; TOTAL only when
report_total_metabolics_only is true).

Written: validation/reference/opensim46_metabolics_gait10dof18musc.csv, one row per
sample: the coordinate values (<coordinate>.q, rad or m) and speeds (.u), each muscle's
activation, excitation and fibre length (m), then every probe output
(<probe>.total_rate, <probe>.basal_rate, <probe>.<muscle>.rate, W), 12 significant digits.

Usage (from the repository root, with ../shared/ present):
    /opt/osimvenv/bin/python validation/reference/generate_osim_metabolics.py
"""
import os
import random
import sys
import tempfile

import opensim as osim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODEL = os.path.join(ROOT, "..", "shared", "models", "opensim", "Gait10dof18musc", "subject01_metabolics.osim")
EXTRA = os.path.join(ROOT, "validation", "reference", "opensim46_metabolics_extra_probes.xml")
OUT = os.path.join(ROOT, "validation", "reference", "opensim46_metabolics_gait10dof18musc.csv")
SAMPLES = 30
SEED = 20261220


def model_with_extra_probes():
    text = open(MODEL).read()
    extra = open(EXTRA).read()
    anchor = '<ProbeSet name="probeset">'
    at = text.index(anchor)
    objects = text.index("<objects>", at) + len("<objects>")
    text = text[:objects] + "\n" + extra + text[objects:]
    fd, path = tempfile.mkstemp(suffix=".osim")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    return path


def main():
    osim.Logger.setLevelString("error")
    path = model_with_extra_probes()
    model = osim.Model(path)
    os.remove(path)
    state = model.initSystem()
    rng = random.Random(SEED)
    coords = [model.getCoordinateSet().get(i) for i in range(model.getCoordinateSet().getSize())]
    muscles = [osim.Millard2012EquilibriumMuscle.safeDownCast(model.getMuscles().get(i))
               for i in range(model.getMuscles().getSize())]
    actuators = [model.getActuators().get(i).getName() for i in range(model.getActuators().getSize())]
    probes = [model.getProbeSet().get(i) for i in range(model.getProbeSet().getSize())]

    header = []
    for c in coords:
        header += [c.getName() + ".q", c.getName() + ".u"]
    for m in muscles:
        header += [m.getName() + ".activation", m.getName() + ".excitation", m.getName() + ".fiber_length"]
    for p in probes:
        concrete = getattr(osim, p.getConcreteClassName()).safeDownCast(p)
        record = concrete.getProbeOutputLabels()
        labels = [record.get(i) for i in range(record.getSize())]
        for label in labels:
            suffix = label[len(p.getName()) + 1:]
            if suffix == "TOTAL":
                header.append(p.getName() + ".total_rate")
            elif suffix == "BASAL":
                header.append(p.getName() + ".basal_rate")
            else:
                header.append(p.getName() + "." + suffix + ".rate")

    rows = []
    for _ in range(SAMPLES):
        row = []
        for c in coords:
            lo, hi = c.getRangeMin(), c.getRangeMax()
            name = c.getName()
            if name == "pelvis_tx":
                lo, hi = -0.2, 0.2
            elif name == "pelvis_ty":
                lo, hi = 0.8, 1.0
            else:
                mid, half = 0.5 * (lo + hi), 0.3 * (hi - lo)
                lo, hi = mid - half, mid + half
            q = rng.uniform(lo, hi)
            speed = 1.0 if c.getMotionType() == 2 else 3.0  # 2: translational
            u = rng.uniform(-speed, speed)
            c.setValue(state, q, False)
            c.setSpeedValue(state, u)
            row += [q, u]
        activations = [rng.uniform(0.02, 1.0) for _ in muscles]
        excitations = [rng.uniform(0.01, 1.0) for _ in muscles]
        scales = [rng.uniform(0.9, 1.1) for _ in muscles]
        for m, a in zip(muscles, activations):
            m.setActivation(state, a)
        model.equilibrateMuscles(state)
        lengths = []
        for m, s in zip(muscles, scales):
            lm = m.getFiberLength(state) * s
            m.setFiberLength(state, lm)
            lengths.append(lm)
        model.realizeVelocity(state)
        controls = model.updControls(state)
        for m, u in zip(muscles, excitations):
            controls.set(actuators.index(m.getName()), u)
        model.setControls(state, controls)
        model.realizeAcceleration(state)
        for m, u in zip(muscles, excitations):
            if abs(m.getControl(state) - u) > 1e-15:
                sys.exit("control of %s not set: %g vs %g" % (m.getName(), m.getControl(state), u))
        for m, a, u, lm in zip(muscles, activations, excitations, lengths):
            row += [a, u, lm]
        for p in probes:
            out = p.getProbeOutputs(state)
            row += [out.get(i) for i in range(out.size())]
        rows.append(row)

    with open(OUT, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join("%.12g" % v for v in row) + "\n")
    print("wrote %s (%d samples, %d columns, %d bytes)" % (OUT, len(rows), len(header), os.path.getsize(OUT)))


if __name__ == "__main__":
    main()
