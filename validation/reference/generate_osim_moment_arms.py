#!/usr/bin/env python3
"""OpenSim 4.6 muscle lengths and moment arms of wrapping muscles (tests/convert, wrapping).

For each model, every muscle whose GeometryPath has at least one PathWrap is swept over
each coordinate it crosses. A coordinate is "crossed" when it is free (neither locked by
default nor dependent on a constraint) and either its joint lies on the kinematic-tree
path between the bodies of the muscle's path points (below their lowest common ancestor)
or Muscle.computeMomentArm is nonzero (|r| > 1e-9 m) for it in the default state.

Each sweep point starts from OpenSim's default state (initSystem: every coordinate at its
default value), sets the swept coordinate to the value, and then
    arm26 (no constraints):  realizePosition only;
    models with constraints: Model.assemble(state) (OpenSim's AssemblySolver: all
             coordinates are soft goals at their current values, constraints hard), then
             realizePosition.
`value` is the swept coordinate's value after that (rad or m); it can differ from the
requested value where the assembler had to move it (only for coordinates tied into the
thoracoscapular AC loop). length is GeometryPath.getLength (m); moment_arm is
Muscle.computeMomentArm (m), i.e. OpenSim's MomentArmSolver: the path's generalized forces
for unit tension projected on the coupling vector obtained by giving the coordinate unit
speed and projecting the speeds onto the constraints (for unconstrained models this is
-dL/dq; with coupler constraints it includes the dependent coordinate's motion; with the
thoracoscapular AC point constraint it includes the least-squares motion of the other
shoulder-girdle coordinates).

neg_dl_dq is -(L(q + h) - L(q - h)) / 2h with h = 1e-6, perturbing only the swept
coordinate from the written pose, with coordinates that a CoordinateCouplerConstraint
makes dependent following their coupler functions exactly, and everything else fixed (the
thoracoscapular AC point constraint is NOT maintained in this derivative, so there it is
the plain partial derivative). OpenSim's moment_arm (force-based: tension applied along
the straight segments at the tangent points) equals neg_dl_dq only where the wrapped
path is stationary in its tangent points: with one cylinder wrap active the two agree to
~1e-10 m (e.g. arm26 BIClong over r_elbow_flex). They differ (measured at generation: up
to 0.014 m in arm26, 0.018 m in rajagopal2016/arnold2010, 0.3 m in thoracoscapular, the
last also because of the AC loop) in many poses with several wraps on one path (not all
causes analysed; one identified: two wraps active in sequence, where OpenSim computes
each wrap from the previous wrap's tangent points, e.g. rajagopal2016 gasmed_r: femur then tibia
cylinders; there moment_arm is even nonzero, constant, for coordinates the path does not
span, e.g. pelvis_tilt, while the length does not change). Both columns are kept
so a comparison can choose.

Sweep values: 9 points, range_min to range_max, except for the thoracoscapular model,
whose clavicle and scapula coordinates have placeholder ranges of +-pi and are tied
together by the AC point constraint; those six are swept over default +- 0.2 rad (9
points) instead, the humerus coordinates (plane_elv, shoulder_elv, axial_rot) over their
full ranges. Thorax-to-ground coordinates are never crossed by a muscle path.

Outputs (10 significant digits) in validation/reference/:
    opensim46_moment_arms_<model>.csv         muscle,coordinate,value,length,moment_arm,
                                              neg_dl_dq
    opensim46_moment_arms_<model>_states.csv  coordinate,value then every coordinate's
        value at that sweep point (the full assembled configuration; rows independent of
        the muscle), so a comparison can reproduce the exact pose for constrained models.

Usage (from the repository root, with ../shared/ present):
    pip install opensim==4.6
    python3 validation/reference/generate_osim_moment_arms.py [MODEL ...]
models: arm26, rajagopal2016, arnold2010, thoracoscapular.
"""
import os
import sys

import numpy as np
import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "models", "opensim"))
MODELS = {
    "arm26": "Arm26/arm26.osim",
    "rajagopal2016": "Rajagopal2016/Rajagopal2016.osim",
    "arnold2010": "Arnold2010/Arnold2010_pelvisFixed.osim",
    "thoracoscapular": "ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim",
}
POINTS = 9
FD_STEP = 1e-6  # rad or m: central difference step for neg_dl_dq
NONZERO_MOMENT_ARM = 1e-9  # m
# thoracoscapular: shoulder-girdle coordinates swept about their default by this much (rad)
GIRDLE = ["clav_prot", "clav_elev", "scapula_abduction", "scapula_elevation",
          "scapula_upward_rot", "scapula_winging"]
GIRDLE_HALF_SPAN = 0.2


def fmt(v):
    return "%.10g" % v


def body_chains(model):
    """child body name -> (joint, parent body name) for every joint."""
    parent_of = {}
    joints = model.getJointSet()
    for i in range(joints.getSize()):
        joint = joints.get(i)
        child = joint.getChildFrame().findBaseFrame().getName()
        parent_of[child] = (joint, joint.getParentFrame().findBaseFrame().getName())
    return parent_of


def ancestors(parent_of, body):
    """Joints from body up to ground, as a list of (body, joint) pairs."""
    chain = []
    while body in parent_of:
        joint, parent = parent_of[body]
        chain.append((body, joint))
        body = parent
    return chain


def crossed_joint_names(parent_of, path):
    """Joints on the tree path between all path-point bodies, below their common ancestor."""
    points = path.getPathPointSet()
    bodies = {points.get(i).getParentFrame().findBaseFrame().getName() for i in range(points.getSize())}
    chains = [ancestors(parent_of, b) for b in bodies]
    joint_sets = [{j.getName() for _, j in c} for c in chains]
    common = set.intersection(*joint_sets)
    return set.union(*joint_sets) - common


def sweep_values(model_name, coordinate, default):
    if model_name == "thoracoscapular" and coordinate.getName() in GIRDLE:
        return np.linspace(default - GIRDLE_HALF_SPAN, default + GIRDLE_HALF_SPAN, POINTS)
    return np.linspace(coordinate.getRangeMin(), coordinate.getRangeMax(), POINTS)


def coupler_functions(model):
    """(dependent coordinate, [independent coordinates], function) per CoordinateCouplerConstraint."""
    out = []
    constraints = model.getConstraintSet()
    coords = model.getCoordinateSet()
    for i in range(constraints.getSize()):
        coupler = osim.CoordinateCouplerConstraint.safeDownCast(constraints.get(i))
        if coupler is None:
            continue
        names = coupler.getIndependentCoordinateNames()
        independent = [coords.get(names.get(k)) for k in range(names.getSize())]
        out.append((coords.get(coupler.getDependentCoordinateName()), independent, coupler.getFunction()))
    return out


def perturbed(model, state, coordinate, couplers, step):
    """A copy of state with coordinate moved by step and the coupled coordinates following
    their coupler functions exactly; every other coordinate (and any other constraint,
    i.e. the thoracoscapular AC point constraint) is left alone."""
    s = osim.State(state)
    coordinate.setValue(s, coordinate.getValue(s) + step, False)
    for dependent, independent, function in couplers:
        x = osim.Vector(len(independent), 0.0)
        for k, c in enumerate(independent):
            x.set(k, c.getValue(s))
        dependent.setValue(s, function.calcValue(x), False)
    model.realizePosition(s)
    return s


def run(name, relative):
    model = osim.Model(os.path.join(SHARED, relative))
    default_state = model.initSystem()
    constrained = model.getConstraintSet().getSize() > 0
    coords = model.getCoordinateSet()
    all_coords = [coords.get(i) for i in range(coords.getSize())]
    free = [c for c in all_coords if not c.getDefaultLocked() and not c.isDependent(default_state)]
    model.realizePosition(default_state)
    parent_of = body_chains(model)
    muscles = [model.getMuscles().get(i) for i in range(model.getMuscles().getSize())]
    wrapping = [m for m in muscles if m.getGeometryPath().getWrapSet().getSize() > 0]

    crossed = {}
    for muscle in wrapping:
        joints = crossed_joint_names(parent_of, muscle.getGeometryPath())
        crossed[muscle.getName()] = [
            c for c in free
            if c.getJoint().getName() in joints
            or abs(muscle.computeMomentArm(default_state, c)) > NONZERO_MOMENT_ARM]
    swept = [c for c in free if any(c in cs for cs in crossed.values())]

    couplers = coupler_functions(model)
    ma_rows, state_rows, max_shift = [], [], 0.0
    for coordinate in swept:
        default = coordinate.getValue(default_state)
        for requested in sweep_values(name, coordinate, default):
            state = osim.State(default_state)
            coordinate.setValue(state, float(requested), False)
            if constrained:
                model.assemble(state)
            model.realizePosition(state)
            value = coordinate.getValue(state)
            max_shift = max(max_shift, abs(value - requested))
            state_rows.append([coordinate.getName(), fmt(value)] + [fmt(c.getValue(state)) for c in all_coords])
            plus, minus = perturbed(model, state, coordinate, couplers, FD_STEP), \
                perturbed(model, state, coordinate, couplers, -FD_STEP)
            for muscle in wrapping:
                if coordinate not in crossed[muscle.getName()]:
                    continue
                path = muscle.getGeometryPath()
                length = path.getLength(state)
                arm = muscle.computeMomentArm(state, coordinate)
                slope = -(path.getLength(plus) - path.getLength(minus)) / (2 * FD_STEP)
                ma_rows.append([muscle.getName(), coordinate.getName(), fmt(value), fmt(length), fmt(arm),
                                fmt(slope)])

    out = os.path.join(HERE, "opensim46_moment_arms_%s.csv" % name)
    with open(out, "w") as f:
        f.write("muscle,coordinate,value,length,moment_arm,neg_dl_dq\n")
        for r in sorted(ma_rows, key=lambda r: (r[0], r[1])):  # stable: sweep order kept
            f.write(",".join(r) + "\n")
    out_states = os.path.join(HERE, "opensim46_moment_arms_%s_states.csv" % name)
    with open(out_states, "w") as f:
        f.write(",".join(["coordinate", "value"] + [c.getName() for c in all_coords]) + "\n")
        for r in state_rows:
            f.write(",".join(r) + "\n")
    print("wrote %s: %d rows, %d wrapping muscles, %d swept coordinates (%s), max |value - requested| %.3g;"
          % (out, len(ma_rows), len(wrapping), len(swept), " ".join(c.getName() for c in swept), max_shift),
          osim.GetVersionAndDate())


def main():
    if not os.path.isdir(SHARED):
        sys.exit("shared models not found: " + SHARED)
    names = sys.argv[1:] or list(MODELS)
    for name in names:
        if name not in MODELS:
            sys.exit("unknown model %s; known: %s" % (name, ", ".join(MODELS)))
        run(name, MODELS[name])


if __name__ == "__main__":
    main()
