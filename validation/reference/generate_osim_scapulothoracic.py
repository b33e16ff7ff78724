#!/usr/bin/env python3
"""OpenSim 4.6 scapula poses of the thoracoscapular shoulder model, for the importer's
ScapulothoracicJoint test (tests/convert/osim_scapulothoracic_test.cpp).

The model is ThoracoscapularShoulderModel.osim (../shared/models/opensim/
ThoracoscapularShoulder/). Two variants of its ScapulothoracicJoint "scapulothoracic":
    file    the file as it is (ellipsoid radii 0.0829975 0.199991 0.083001 m, winging axis
            origin 0 0, direction 0);
    winged  the same with scapula_winging_axis_origin = WINGED_ORIGIN (m) and
            scapula_winging_axis_direction = WINGED_DIRECTION (rad), so that the winging
            axis is off S's origin and turned.
For each variant and each coordinate set below, the thorax's six coordinates and the
scapulothoracic joint's four are set with Coordinate.setValue(state, value, False) (no
assembly: the acromioclavicular point constraint is left violated, as the test sets q the
same way); the other coordinates stay at their defaults, which do not move the scapula. The thorax
translations are locked in the file, so setValue keeps them at their defaults (the CSV has
the values in effect).
After realizePosition, the scapula body's transform in ground is written: the position of
its origin (m) and its rotation matrix R_GB row by row. Coordinate values are chosen with
at most 6 significant digits, so the CSV (10 significant digits) holds them exactly.

Usage (from the repository root, with ../shared/ present):
    pip install opensim==4.6
    python3 validation/reference/generate_osim_scapulothoracic.py
writes validation/reference/opensim46_scapulothoracic_poses.csv.
"""
import os
import sys

import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "models", "opensim",
                                      "ThoracoscapularShoulder", "ThoracoscapularShoulderModel.osim"))
JOINT = "scapulothoracic"
BODY = "scapula"
WINGED_ORIGIN = (0.012, -0.025)
WINGED_DIRECTION = 0.4
SCAPULA = ["scapula_abduction", "scapula_elevation", "scapula_upward_rot", "scapula_winging"]
# thorax (3 rotations rad, 3 translations m), then abduction, elevation, upward rotation,
# winging (rad); None: the model's default values
SETS = [
    None,
    [0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
    [0, 0, 0, 0, 0, 0, -0.45, 0.12, 0.3, 0.15],
    [0.1, -0.2, 0.3, 0.05, 0.9, -0.1, -0.2, -0.15, 0.45, -0.3],
    [-0.25, 0.15, -0.4, -0.02, 1.1, 0.03, 0.35, 0.4, -0.6, 0.5],
    [0.05, 0.3, 0.2, 0, 1, 0, -0.8, -0.5, 1.2, 0.9],
]


def thorax_names(model):
    """The thorax joint's coordinate names (the model's own, in joint order)."""
    joint = model.getBodySet().get("thorax").getName()
    for i in range(model.getJointSet().getSize()):
        j = model.getJointSet().get(i)
        if j.getChildFrame().findBaseFrame().getName() == joint:
            return [j.get_coordinates(k).getName() for k in range(j.numCoordinates())]
    sys.exit("no joint moves the thorax")


def main():
    if not os.path.isfile(MODEL):
        sys.exit("shared model not found: " + MODEL)
    rows = []
    header = None
    for variant in ("file", "winged"):
        model = osim.Model(MODEL)
        joint = osim.ScapulothoracicJoint.safeDownCast(model.updJointSet().get(JOINT))
        if variant == "winged":
            joint.set_scapula_winging_axis_origin(0, WINGED_ORIGIN[0])
            joint.set_scapula_winging_axis_origin(1, WINGED_ORIGIN[1])
            joint.set_scapula_winging_axis_direction(WINGED_DIRECTION)
        thorax = thorax_names(model)
        names = thorax + SCAPULA
        if header is None:
            header = ["variant", "winging_origin_x", "winging_origin_y", "winging_direction"] + names
            header += ["p_x", "p_y", "p_z"] + ["R_%d%d" % (i, k) for i in range(3) for k in range(3)]
        state = model.initSystem()
        coordinates = model.getCoordinateSet()
        defaults = [coordinates.get(n).getDefaultValue() for n in names]
        for values in SETS:
            values = defaults if values is None else values
            for name, value in zip(names, values):
                coordinates.get(name).setValue(state, value, False)
            model.realizePosition(state)
            X = model.getBodySet().get(BODY).getTransformInGround(state)
            p, R = X.p(), X.R()
            row = [variant, joint.get_scapula_winging_axis_origin(0), joint.get_scapula_winging_axis_origin(1),
                   joint.get_scapula_winging_axis_direction()]
            row += [coordinates.get(n).getValue(state) for n in names]
            row += [p[k] for k in range(3)] + [R.get(i, k) for i in range(3) for k in range(3)]
            rows.append(row)
    out = os.path.join(HERE, "opensim46_scapulothoracic_poses.csv")
    with open(out, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join([r[0]] + ["%.10g" % v for v in r[1:]]) + "\n")
    print("wrote", out, len(rows), "rows;", osim.GetVersionAndDate())


if __name__ == "__main__":
    main()
