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

Further runs, same settings unless said:
    arm26              Arm26 (two coordinates, six muscles, wrapping), every muscle 0.5 for 1 s.
    arm26_flex_extend  Arm26 with the shoulder locked at 0, for 1 s with piecewise-linear
                       excitations: the elbow flexors BIClong, BICshort, BRA at 0.3 and the
                       triceps TRIlong, TRIlat, TRImed at 0.05 for 0-0.5 s, then flexors
                       0.05 and triceps 0.15 (each switch a linear ramp over [0.5, 0.51] s).
                       The elbow flexes from 0 to about 2.25 rad (its range is 0-2.27 rad)
                       and extends back to about 0.27 rad at 1 s. The shoulder is locked
                       because, free, the flexors swing it to -0.3 rad, where OpenSim's
                       TRIlongglen cylinder (quadrant +x) wraps TRIlong's humeral segment
                       for a fraction of a millisecond with an 8.6 mm jump in length
                       (t = 0.2725 s), which two integrators step across differently.
    rajagopal2016_exact  the same with both knees locked at 0 and the gastrocnemii wrapping
                       only their shank cylinders (Gastroc_at_condyles_r/l removed), where
                       OpenSim 4.6 is exact: with two wraps in contact at once it measures
                       the gastrocnemii with stale tangent points (docs/model-format.md),
                       and its walker_knee (one coordinate driving three rotations and
                       translations, Simbody's FunctionBased mobilizer) has wrong
                       velocity-dependent accelerations (measured: knee acceleration
                       -0.512 rad/s^2 in OpenSim against +0.515 in ours at -6 rad/s with the
                       muscles made negligible; OpenSim's energy drifts by 5e-3 J in 0.05 s,
                       ours by 8e-7 J).
    rajagopal2016      Rajagopal2016 (39 coordinates, 80 muscles, free pelvis, no ground
                       contact) for 0.5 s, every muscle 0.5; its CoordinateActuators get no
                       controller, so their control is 0.
    gait2392_thelen    Gait2392 (23 coordinates, 92 Thelen2003Muscles, free pelvis, no ground
                       contact), every muscle 0.5 for 1 s; coordinate values only (with the
                       muscle states the file would be ~350 KB).
    gait2392_millard   the same model with Millard2012EquilibriumMuscles; coordinates only.
    gait2354           Gait2354 (23 coordinates, 54 Thelen2003Muscles), every muscle 0.5 for
                       1 s; coordinates only.
    double_pendulum    DoublePendulum (two pins, no muscles) with its two CoordinateActuators
                       at constant controls (Torq1 3, Torq2 -1.5; optimal_force 1, so 3 and
                       -1.5 N m) for 1 s from the file's default pose; coordinates only.
The wall time of each run's integration (manager.integrate calls only) is printed.

After each reference, when the myospace command is built (build/tools/myospace), the run's
scenario (validation/scenarios/<model>[_constant_excitation].xml) is simulated with
`--format sto` and check_opensim_states.py confirms that OpenSim's
StatesTrajectory.createFromStatesStorage accepts the states file and that the tendon forces
of the outputs file are the ones OpenSim computes from those states.

Usage (from the repository root, with ../shared/ present):
    pip install opensim==4.6
    python3 validation/reference/generate_osim_forward.py [MODEL ...]
writes validation/reference/opensim46_forward_<model>.csv for every model (or the named
ones: tug_of_war, leg6dof9musc, gait10dof18musc, arm26, arm26_flex_extend, rajagopal2016,
rajagopal2016_exact, gait2392_thelen, gait2392_millard, gait2354, double_pendulum).
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "models", "opensim"))
# name: (model file under ../shared/models/opensim, whether muscle states are written)
MODELS = {
    "tug_of_war": ("Tug_of_War/Tug_of_War.osim", True),
    "leg6dof9musc": ("Leg6Dof9Musc/leg6dof9musc.osim", True),
    "gait10dof18musc": ("Gait10dof18musc/gait10dof18musc.osim", False),
    "arm26": ("Arm26/arm26.osim", True),
    "arm26_flex_extend": ("Arm26/arm26.osim", True),
    "rajagopal2016": ("Rajagopal2016/Rajagopal2016.osim", True),
    "rajagopal2016_exact": ("Rajagopal2016/Rajagopal2016.osim", True),
    "gait2392_thelen": ("Gait2392_Simbody/gait2392_thelen2003muscle.osim", False),
    "gait2392_millard": ("Gait2392_Simbody/gait2392_millard2012muscle.osim", False),
    "gait2354": ("Gait2354_Simbody/gait2354_simbody.osim", False),
    "double_pendulum": ("DoublePendulum/double_pendulum.osim", False),
}
# name: {actuator: constant control} for the actuators other than muscles
CONTROLS = {"double_pendulum": {"Torq1": 3.0, "Torq2": -1.5}}
# rajagopal2016_exact: the wrap objects removed (with the PathWraps that use them) and the
# coordinates locked, so that OpenSim 4.6's run is exact (see the docstring)
DROPPED_WRAP_OBJECTS = {"rajagopal2016_exact": ("Gastroc_at_condyles_r", "Gastroc_at_condyles_l")}
LOCKED = {"rajagopal2016_exact": ("knee_angle_r", "knee_angle_l")}
EXCITATION = 0.5
END_TIME = 1.0
# name: end time (s), where it is not END_TIME
END_TIMES = {"rajagopal2016": 0.5, "rajagopal2016_exact": 0.5}
# arm26_flex_extend: (first-phase level, second-phase level) per muscle; switch and ramp (s)
FLEX_EXTEND = {
    "BIClong": (0.3, 0.05), "BICshort": (0.3, 0.05), "BRA": (0.3, 0.05),
    "TRIlong": (0.05, 0.15), "TRIlat": (0.05, 0.15), "TRImed": (0.05, 0.15),
}
SWITCH_TIME = 0.5
RAMP = 0.01
RATE = 100  # Hz
ACCURACY = 1e-8


def excitation(name, muscle_name):
    """The excitation function of one muscle in run `name`."""
    if name != "arm26_flex_extend":
        return osim.Constant(EXCITATION)
    first, second = FLEX_EXTEND[muscle_name]
    f = osim.PiecewiseLinearFunction()
    f.addPoint(0.0, first)
    f.addPoint(SWITCH_TIME, first)
    f.addPoint(SWITCH_TIME + RAMP, second)
    f.addPoint(END_TIME, second)
    return f


def run(name, relative, with_muscles):
    model = osim.Model(os.path.join(SHARED, relative))
    controller = osim.PrescribedController()
    controller.setName("constant_excitation" if name != "arm26_flex_extend" else "flex_extend")
    muscles = model.getMuscles()
    for i in range(muscles.getSize()):
        muscle = muscles.get(i)
        controller.addActuator(muscle)
        controller.prescribeControlForActuator(muscle.getName(), excitation(name, muscle.getName()))
    for actuator, control in CONTROLS.get(name, {}).items():
        controller.addActuator(model.getActuators().get(actuator))
        controller.prescribeControlForActuator(actuator, osim.Constant(control))
    model.addController(controller)
    for wrap_object in DROPPED_WRAP_OBJECTS.get(name, ()):
        for i in range(muscles.getSize()):
            wraps = muscles.get(i).updGeometryPath().updWrapSet()
            for k in reversed(range(wraps.getSize())):
                if wraps.get(k).get_wrap_object() == wrap_object:
                    wraps.remove(k)
    for coordinate in LOCKED.get(name, ()):
        model.updCoordinateSet().get(coordinate).setDefaultLocked(True)
    if name == "arm26_flex_extend":
        # the shoulder held at its default 0 (a locked coordinate): with it free, the flexors
        # swing it to -0.3 rad, where OpenSim's TRIlongglen cylinder (quadrant +x) wraps
        # TRIlong's humeral segment in a sub-millisecond window with an 8.6 mm length jump
        # (t = 0.2725 s), which the two integrators step across differently
        model.updCoordinateSet().get("r_shoulder_elev").setDefaultLocked(True)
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
    end_time = END_TIMES.get(name, END_TIME)
    wall = 0.0
    for k in range(1, int(round(end_time * RATE)) + 1):
        start = time.perf_counter()
        state = manager.integrate(k / RATE)
        wall += time.perf_counter() - start
        rows.append(row(state))

    out = os.path.join(HERE, "opensim46_forward_%s.csv" % name)
    with open(out, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("%.10g" % v for v in r) + "\n")
    print("wrote", out, len(rows), "rows; integration %.2f s wall;" % wall, osim.GetVersionAndDate())


def check_sto(name):
    """Our .sto of run `name` is accepted by OpenSim (check_opensim_states.py); None if not built."""
    cli = os.path.join(HERE, "..", "..", "build", "tools", "myospace")
    scenarios = [os.path.join(HERE, "..", "scenarios", n + ".xml") for n in (name + "_constant_excitation", name)]
    scenario = next((s for s in scenarios if os.path.exists(s)), None)
    if not os.path.exists(cli) or scenario is None:
        print("not checked: the .sto of %s (no build/tools/myospace or no scenario)" % name)
        return True
    sys.path.insert(0, HERE)
    import check_opensim_states
    scratch = tempfile.mkdtemp(prefix="myospace-sto-")
    try:
        states = os.path.join(scratch, name + ".sto")
        subprocess.check_call([cli, "run", scenario, "-o", states, "--quiet"])
        problems = check_opensim_states.check(os.path.join(SHARED, MODELS[name][0]), states)
    finally:
        shutil.rmtree(scratch)
    for p in problems[:10]:
        print("FAILED (%s .sto):" % name, p)
    return not problems


def main():
    if not os.path.isdir(SHARED):
        sys.exit("shared models not found: " + SHARED)
    names = sys.argv[1:] or list(MODELS)
    failed = []
    for name in names:
        if name not in MODELS:
            sys.exit("unknown model %s; known: %s" % (name, ", ".join(MODELS)))
        relative, with_muscles = MODELS[name]
        run(name, relative, with_muscles)
        if name not in DROPPED_WRAP_OBJECTS and name not in LOCKED and not check_sto(name):
            failed.append(name)
    if failed:
        sys.exit("OpenSim refuses the .sto of: " + ", ".join(failed))


if __name__ == "__main__":
    main()
