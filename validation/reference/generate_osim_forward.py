#!/usr/bin/env python3
"""OpenSim 4.6 reference trajectories for the .osim importer's test (tests/convert).

For each model: every muscle's excitation is held at 0.5 by a PrescribedController with
Constant functions; the simulation starts from OpenSim's default state (coordinate
default values, assembled; muscles at their default_activation; fibre lengths from
Model.equilibrateMuscles) and runs 1 s with the Manager's default integrator
(Runge-Kutta-Merson) at accuracy 1e-8. Written at 100 Hz: time, every coordinate's value
(rad or m), and each muscle's activation and fibre length (m), 10 significant digits.
Gait10dof18musc (ten coordinates, eighteen muscles) keeps only the coordinate values, so
its file stays a few tens of KB.

Usage (from the repository root, with ../shared/ present):
    pip install opensim==4.6
    python3 validation/reference/generate_osim_forward.py [MODEL ...]
writes validation/reference/opensim46_forward_<model>.csv for every model (or the named
ones: tug_of_war, leg6dof9musc, gait10dof18musc).
"""
import os
import sys

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "models", "opensim"))
# name: (model file under ../shared/models/opensim, whether muscle states are written)
MODELS = {
    "tug_of_war": ("Tug_of_War/Tug_of_War.osim", True),
    "leg6dof9musc": ("Leg6Dof9Musc/leg6dof9musc.osim", True),
    "gait10dof18musc": ("Gait10dof18musc/gait10dof18musc.osim", False),
}
EXCITATION = 0.5
END_TIME = 1.0
RATE = 100  # Hz
ACCURACY = 1e-8


def run(name, relative, with_muscles):
    model = osim.Model(os.path.join(SHARED, relative))
    controller = osim.PrescribedController()
    controller.setName("constant_excitation")
    muscles = model.getMuscles()
    for i in range(muscles.getSize()):
        muscle = muscles.get(i)
        controller.addActuator(muscle)
        controller.prescribeControlForActuator(muscle.getName(), osim.Constant(EXCITATION))
    model.addController(controller)
    state = model.initSystem()
    model.equilibrateMuscles(state)

    coordinates = [model.getCoordinateSet().get(i) for i in range(model.getCoordinateSet().getSize())]
    muscle_list = [muscles.get(i) for i in range(muscles.getSize())] if with_muscles else []
    header = ["time"] + [c.getName() + ".q" for c in coordinates]
    header += [m.getName() + ".activation" for m in muscle_list]
    header += [m.getName() + ".fiber_length" for m in muscle_list]

    def row(s):
        model.realizeDynamics(s)
        values = [s.getTime()] + [c.getValue(s) for c in coordinates]
        values += [m.getActivation(s) for m in muscle_list]
        values += [m.getFiberLength(s) for m in muscle_list]
        return values

    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    state.setTime(0.0)
    manager.initialize(state)
    rows = [row(state)]
    for k in range(1, int(round(END_TIME * RATE)) + 1):
        state = manager.integrate(k / RATE)
        rows.append(row(state))

    out = os.path.join(HERE, "opensim46_forward_%s.csv" % name)
    with open(out, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("%.10g" % v for v in r) + "\n")
    print("wrote", out, len(rows), "rows;", osim.GetVersionAndDate())


def main():
    if not os.path.isdir(SHARED):
        sys.exit("shared models not found: " + SHARED)
    names = sys.argv[1:] or list(MODELS)
    for name in names:
        if name not in MODELS:
            sys.exit("unknown model %s; known: %s" % (name, ", ".join(MODELS)))
        relative, with_muscles = MODELS[name]
        run(name, relative, with_muscles)


if __name__ == "__main__":
    main()
