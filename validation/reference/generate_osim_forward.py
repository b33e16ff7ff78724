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
    thoracoscapular_exact  ThoracoscapularShoulderModel (thorax rotations free, its
                       translations, the elbow and pro_sup locked as in the file; the
                       ScapulothoracicJoint, a PointConstraint, 33 Millard2012 muscles) for
                       0.3 s with every muscle at 0.3, where OpenSim 4.6 is exact and runs
                       the model the importer builds: the clavicle, scapula and radius
                       inertias are not physical (principal moments fail the triangle
                       inequality; the radius's smallest is -4.5e-6 kg m^2) and OpenSim 4.6
                       uses them as they are; so does the importer (the clavicle's and the
                       scapula's pass Simbody's own inertia test; the radius's, which Debian's
                       Simbody refuses, sits on locked joints, so the skeleton carries what
                       Simbody refuses on the parent, exactly); the second
                       wrap of each two-wrap path removed (wrap objects Tmajscapula,
                       hheadInfra, hhead, hheadsupraTminor: TeresMajor, Infraspinatus_I/S,
                       Subscapularis_S/M/I, Supraspinatus_A keep one wrap, so no path has two
                       wraps in contact at once) and the three latissimus dorsi removed (their
                       consecutive moving points on the thorax, whose share of the force
                       OpenSim 4.6's GeometryPath::produceForces drops; docs/model-format.md).
    arnold2010_exact   Arnold2010_pelvisFixed (pelvis fixed, 23 coordinates, 96 muscles, 34
                       wrap objects) for 0.25 s with every muscle at 0.3 (OpenSim's run turns
                       NaN between 0.2718 and 0.2720 s, every coordinate at once: its
                       WrapEllipsoid Gmax_at_pelvis_r gives glmax1_r NaN force directions,
                       with a finite length, 0.168384 m, at the state 1e-5 s on from 0.2718 s
                       along the state derivative, where every other muscle is finite; ours
                       continues), with both knees
                       locked at their defaults (the walker knee is the FunctionBased
                       mobilizer with wrong velocity-dependent accelerations, as in
                       rajagopal2016_exact; the patellae follow the knees through their
                       couplers), the gastrocnemii's condyle ellipsoids removed
                       (Gastroc_at_condyles_r/l: no two wraps at once), the femoral-shaft
                       ellipsoids of addmagMid removed (AMmid_at_femshaft_r/l: at the default
                       pose OpenSim 4.6's WrapEllipsoid gives addmagMid_r/l a finite length,
                       0.151233 m and 0.153872 m, but NaN force directions, so every leg
                       acceleration is NaN from the first step), and each of the 90
                       Schutte1993Muscle(_Deprecated) replaced by a Thelen2003Muscle with the
                       file's forces, lengths, pennation and max_contraction_velocity and
                       Thelen2003Muscle's defaults for the rest (its Schutte-only properties
                       removed from the file text): the muscles the importer builds from
                       them, so that both runs are of one model (the importer reads the
                       rewritten file as the same native model as the original, but for the
                       muscles). Coordinates only.
    arnold2010_schutte as arnold2010_exact, but with the file's own 90 Schutte1993Muscles
                       (OpenSim 4.6's Schutte1993Muscle_Deprecated; the importer's exact
                       schutte1993 family): coordinates, activations and fibre lengths.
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
rajagopal2016_exact, gait2392_thelen, gait2392_millard, gait2354, double_pendulum,
thoracoscapular_exact, arnold2010_exact, arnold2010_schutte). MYOSPACE_KEEP_MODIFIED=<file> keeps a copy of
arnold2010_exact's modified .osim (to check that the importer reads it strictly as the
same model it builds from the original with --lenient).
"""
import math
import os
import re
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
    "thoracoscapular_exact": ("ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim", True),
    "arnold2010_exact": ("Arnold2010/Arnold2010_pelvisFixed.osim", False),
    "arnold2010_schutte": ("Arnold2010/Arnold2010_pelvisFixed.osim", True),
}
# name: {actuator: constant control} for the actuators other than muscles
CONTROLS = {"double_pendulum": {"Torq1": 3.0, "Torq2": -1.5}}
# rajagopal2016_exact: the wrap objects removed (with the PathWraps that use them) and the
# coordinates locked, so that OpenSim 4.6's run is exact (see the docstring)
DROPPED_WRAP_OBJECTS = {"rajagopal2016_exact": ("Gastroc_at_condyles_r", "Gastroc_at_condyles_l"),
                        "thoracoscapular_exact": ("Tmajscapula", "hheadInfra", "hhead", "hheadsupraTminor"),
                        "arnold2010_exact": ("Gastroc_at_condyles_r", "Gastroc_at_condyles_l",
                                             "AMmid_at_femshaft_r", "AMmid_at_femshaft_l"),
                        "arnold2010_schutte": ("Gastroc_at_condyles_r", "Gastroc_at_condyles_l",
                                               "AMmid_at_femshaft_r", "AMmid_at_femshaft_l")}
LOCKED = {"rajagopal2016_exact": ("knee_angle_r", "knee_angle_l"),
          "arnold2010_exact": ("knee_angle_r", "knee_angle_l"),
          "arnold2010_schutte": ("knee_angle_r", "knee_angle_l")}
# muscles removed from the model (with their paths)
DROPPED_MUSCLES = {"thoracoscapular_exact": ("LatissimusDorsi_S", "LatissimusDorsi_M", "LatissimusDorsi_I")}
# Bodies whose inertia in the file is not physical (principal moments that fail the
# triangle inequality, or negative) are simulated as they are by OpenSim 4.6 (the PyPI
# build: Body::getInertia returns the file's values, e.g. Arnold2010's toes_r (8.849e-5,
# 1.7698e-4, 8.8488e-4) kg m^2) and by the importer (allow_nonphysical_inertia; where
# Simbody's own test refuses one, the body is on locked joints and the skeleton carries the
# refused part on the parent), so these runs leave them as they are.
# runs whose Schutte1993Muscles become Thelen2003Muscles (see the docstring)
SCHUTTE_AS_THELEN = ("arnold2010_exact",)
EXCITATION = 0.5
# name: excitation, where it is not EXCITATION
EXCITATIONS = {"thoracoscapular_exact": 0.3, "arnold2010_exact": 0.3, "arnold2010_schutte": 0.3}
END_TIME = 1.0
# name: end time (s), where it is not END_TIME
# (OpenSim's arnold2010_exact run turns NaN between 0.2718 and 0.2720 s: see the docstring)
END_TIMES = {"rajagopal2016": 0.5, "rajagopal2016_exact": 0.5, "thoracoscapular_exact": 0.3, "arnold2010_exact": 0.25,
             "arnold2010_schutte": 0.25}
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
        return osim.Constant(EXCITATIONS.get(name, EXCITATION))
    first, second = FLEX_EXTEND[muscle_name]
    f = osim.PiecewiseLinearFunction()
    f.addPoint(0.0, first)
    f.addPoint(SWITCH_TIME, first)
    f.addPoint(SWITCH_TIME + RAMP, second)
    f.addPoint(END_TIME, second)
    return f


# Schutte1993Muscle properties that Thelen2003Muscle does not have
SCHUTTE_ONLY = ("time_scale", "activation1", "activation2", "damping", "tendon_force_length_curve",
                "active_force_length_curve", "passive_force_length_curve", "force_velocity_curve")


def schutte_as_thelen(text):
    """The .osim text with every Schutte1993Muscle(_Deprecated) element a Thelen2003Muscle
    that keeps the common muscle properties (forces, lengths, pennation, velocity, path);
    returns the text and the number of muscles changed."""
    def thelen(match):
        body = match.group(2)
        for tag in SCHUTTE_ONLY:
            body = re.sub(r"<%s>.*?</%s>|<%s\s*/>" % (tag, tag, tag), "", body, flags=re.S)
        return "<Thelen2003Muscle" + body + "</Thelen2003Muscle>"
    return re.subn(r"<(Schutte1993Muscle(?:_Deprecated)?)(\b.*?)</\1>", thelen, text, flags=re.S)


def load_model(name, relative):
    path = os.path.join(SHARED, relative)
    if name not in SCHUTTE_AS_THELEN:
        return osim.Model(path)
    with open(path) as f:
        text, count = schutte_as_thelen(f.read())
    print("%s: %d Schutte1993Muscles written as Thelen2003Muscles" % (name, count))
    scratch = tempfile.mkdtemp(prefix="myospace-osim-")
    try:
        modified = os.path.join(scratch, os.path.basename(path))
        with open(modified, "w") as f:
            f.write(text)
        if os.environ.get("MYOSPACE_KEEP_MODIFIED"):
            shutil.copy(modified, os.environ["MYOSPACE_KEEP_MODIFIED"])
        return osim.Model(modified)
    finally:
        shutil.rmtree(scratch)


def run(name, relative, with_muscles):
    model = load_model(name, relative)
    for muscle_name in DROPPED_MUSCLES.get(name, ()):
        forces = model.updForceSet()
        forces.remove(forces.getIndex(muscle_name))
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
        modified = name in DROPPED_WRAP_OBJECTS or name in LOCKED or name in DROPPED_MUSCLES
        if not modified and not check_sto(name):
            failed.append(name)
    if failed:
        sys.exit("OpenSim refuses the .sto of: " + ", ".join(failed))


if __name__ == "__main__":
    main()
