#!/usr/bin/env python3
"""Writes data/models/whole_body.xml: a whole human, muscle-driven everywhere (myospace issue 14).

Sources (read from ../shared/models/opensim/, which the licences forbid copying into the repo;
so neither they nor this model derived from their numbers are in git: the build runs this
script when ../shared is present, CMakeLists.txt `whole_body_model`):
  - Rajagopal2016/Rajagopal2016.osim: Rajagopal A, Dembia CL, DeMers MS, Delp DD, Hicks JL,
    Delp SL (2016) Full-body musculoskeletal model for muscle-driven simulation of human gait.
    IEEE Trans Biomed Eng 63(10):2068-2079. Pelvis, torso and both legs with their 80 muscles
    (Millard 2012 muscles, wrapping surfaces kept).
  - ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim (opensim-core's test copy): Seth A,
    Dong M, Matias R, Delp SL (2019) Muscle contributions to upper-extremity movement and work
    from a musculoskeletal model of the human shoulder. Front Neurorobot 13:90 (the model's
    credits; parameters from van der Helm 1994 and Klein Breteler et al.); scapulothoracic
    joint of Seth A, Matias R, Veloso AP, Delp SL (2016) PLoS ONE 11(1):e0141028. Issue 14
    cites it as Seth et al. 2019 PLoS ONE 14(1):e0210808, which the model file does not name.
    Clavicle, scapula, humerus, ulna, radius and hand with its 33 muscles, for both sides.
  - Arnold2010/Arnold2010_pelvisFixed.osim: Arnold EM, Ward SR, Lieber RL, Delp SL (2010) A
    model of the lower limb for analysis of human movement. Ann Biomed Eng 38(2):269-279
    (trunk muscles of Delp's gait2392 family: Anderson & Pandy 1999). The six trunk
    muscles ercspn, intobl, extobl (r and l) spanning pelvis -> torso.
  - Arm26/arm26.osim: Holzbaur KRS, Murray WM, Delp SL (2005) A model of the upper extremity
    for simulating musculoskeletal surgery and analyzing neuromuscular control. Ann Biomed Eng
    33:829-840 (OpenSim's arm26, CC BY 3.0). Its single-joint elbow muscles TRIlat, TRImed
    and BRA with the wrap cylinder TRI: the shoulder model's triceps (TRIlong, a straight line
    scapula -> ulna) extends the elbow only below 0.6 rad of flexion and flexes it beyond.

Modelling choices (also written into the model's header comment):
  - The .osim files are converted with `myospace convert` (--myospace, $MYOSPACE, or
    ./build/tools/myospace) into a temporary directory; this script edits the native XML.
  - Rajagopal2016: the arm bodies (humerus, ulna, radius, hand, both sides), their joints,
    coordinates, stations and all 17 CoordinateActuators (arms and lumbar) are dropped: no
    torque drive anywhere. The left leg is rebuilt as the exact mirror image of the right leg
    (Rajagopal's own left leg differs from the mirror of its right by round-off in a few
    numbers and in one wrap quadrant: BF_at_gastroc_l is "all" where _r is "+y"), so that the
    model is exactly symmetric.
  - Trunk: the six Arnold2010 trunk muscles. Arnold2010's pelvis is gait2392's scaled by
    0.98932 (its back joint sits at 0.98932 x gait2392's = Rajagopal's (-0.1007, 0.0815, 0));
    its torso by 1.09105 (mass centre). Pelvis points are scaled by 0.1007/0.09962403 and
    torso points by 0.32/0.34913648 onto Rajagopal's frames (same axes, same origins: the
    pelvis at the sacrum, the torso at the back joint). Optimal fibre and tendon slack
    lengths are scaled by the ratio of path lengths at the zero pose; forces are kept. The
    left muscles are the mirror of the right ones (Arnold2010's intobl_l/extobl_l tendon
    slack lengths differ from the right ones; the right ones are used).
  - Shoulders: the shoulder model's thorax is replaced by Rajagopal's torso. Its axes are
    taken as aligned with the torso's (both OpenSim thorax frames: x forward, y up, z
    right; the C7-to-jugular-notch direction of the two agrees within ~4 deg), and the
    transform is p_torso = t + s p_thorax, with s the ratio of the humerus + forearm lengths
    (elbow centre in the humerus, plus wrist centre from the elbow centre) of Rajagopal over
    the shoulder model, and t such that the glenohumeral centre at the shoulder model's
    default scapula pose lands on Rajagopal's acromial joint centre (0.003155, 0.3715, 0.17)
    in x and y, with the thorax midline kept on the torso midline (t_z = 0; the z
    difference is reported). Every length is scaled by s, masses by s^3, inertias by s^5,
    optimal fibre and tendon slack lengths by s, maximum isometric forces by s^2.
  - The shoulder model's elbow is unlocked (its TRIlong, BIC_long and BIC_brevis cross it, and
    arm26's TRIlat, TRImed and BRA are added: arm26's humerus and forearm frames are the
    shoulder model's, the elbow centre within 1.2e-6 m and the same elbow axis; their points
    are scaled by s like the rest of the arm); the forearm rotation (pro_sup) stays locked as
    in the source (no pronator in the model); the hand is welded to the radius as in the source.
  - Left arm: the mirror image in the sagittal plane, M = diag(1, 1, -1): points p -> M p,
    frame rotations R -> M R M (body-fixed XYZ angles (a, b, c) -> (-a, -b, c)), rotation
    axes of custom joints a -> -M a with the coordinate's sign kept (Rajagopal's own left
    leg convention), translation axes t -> M t, inertias I -> M I M, wrap frames as frames
    and quadrants +z <-> -z, moving points' z functions negated. The scapulothoracic joint
    has fixed axes, so it cannot keep all its coordinates' signs: its left frames are
    R -> M R N with N = diag(-1, 1, 1) (local mirror N in the ellipsoid frame), which keeps
    elevation and winging and turns abduction and upward rotation: the left
    scapula_abduction_l and scapula_upward_rot_l are the negatives of the right ones in a
    mirrored pose (MIRROR_NEGATED below); winging axis origin (ox, oy) -> (-ox, oy),
    direction d -> pi - d.
  - Feet: calcn_r and calcn_l are welded to the ground at the default pose (pelvis free
    joint kept: the legs close a loop through the ground). Default pose: every leg and back
    coordinate 0 (straight legs, which keeps the weld frames exact closed forms), pelvis at
    the height that puts the calcaneus origins on the floor y = 0; subtalar and mtp joints
    locked (as in Rajagopal2016). Arms hanging: plane_elv 0, shoulder_elv 0.2, elbow 0.2 rad,
    axial_rot 1.028832 (the source's); clavicle and scapula at the shoulder model's defaults.
  - Joint limits: a coordinate limit force on every unlocked rotational coordinate with a
    range, except the pelvis's six (not an anatomical joint) and the patella's coupled
    knee_angle_*_beta: stiffness 20 N m/deg, damping 1 N m s/deg, transition 5 deg (the
    CoordinateLimitForce knee_limit of OpenSim's BouncingBlock/bouncing_block.osim, also
    docs/model-format.md's example), limits at the coordinate's range.
  - Stations: hand_r and hand_l at the hand's mass centre (palm), Rajagopal's foot markers
    kept; the shoulder model's other stations get _r / _l suffixes.

Run from the repository root: python3 data/models/generate_whole_body.py [--myospace CLI] [-o FILE]
"""
import argparse
import copy
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

SHARED = os.path.join("..", "shared", "models", "opensim")
RAJAGOPAL = os.path.join(SHARED, "Rajagopal2016", "Rajagopal2016.osim")
SHOULDER = os.path.join(SHARED, "ThoracoscapularShoulder", "ThoracoscapularShoulderModel.osim")
ARNOLD = os.path.join(SHARED, "Arnold2010", "Arnold2010_pelvisFixed.osim")
ARM26 = os.path.join(SHARED, "Arm26", "arm26.osim")
# single-joint elbow muscles of arm26 (humerus -> ulna) and the wrap cylinder they use
ARM26_MUSCLES = ["TRIlat", "TRImed", "BRA"]
ARM26_BODIES = {"r_humerus": "humerus", "r_ulna_radius_hand": "ulna"}

ARM_BODIES = {"humerus", "ulna", "radius", "hand"}
TRUNK_MUSCLES = ["ercspn", "intobl", "extobl"]
# left coordinates that are the negatives of the right ones in a mirrored pose
MIRROR_NEGATED = ["scapula_abduction", "scapula_upward_rot"]
# CoordinateLimitForce knee_limit of BouncingBlock/bouncing_block.osim: 20 N m/deg, 1 N m s/deg, 5 deg
DEG = math.pi / 180
LIMIT_STIFFNESS = 20 / DEG
LIMIT_DAMPING = 1 / DEG
LIMIT_TRANSITION = 5 * DEG
ARM_POSE = {"plane_elv": 0.0, "shoulder_elv": 0.2, "elbow_flexion": 0.2}  # axial_rot: the source default
DIGITS = 7


# ---------------------------------------------------------------- small math
def vec(s):
    return [float(x) for x in s.split()]


def fmt(x):
    if x == 0 or abs(x) < 1e-15:
        return "0"
    t = "%.*g" % (DIGITS, x)
    if "e" in t:
        m, e = t.split("e")
        t = m + "e" + str(int(e))
    return t


def fv(v):
    return " ".join(fmt(x) for x in v)


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def rot(axis, angle):
    """Rotation by angle about a unit axis (Rodrigues)."""
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    C = 1 - c
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def euler_xyz(a):
    return matmul(matmul(rot([1, 0, 0], a[0]), rot([0, 1, 0], a[1])), rot([0, 0, 1], a[2]))


def to_euler_xyz(R):
    """Body-fixed X-Y-Z angles of R = Rx(a) Ry(b) Rz(c)."""
    b = math.asin(max(-1.0, min(1.0, R[0][2])))
    a = math.atan2(-R[1][2], R[2][2])
    c = math.atan2(-R[0][1], R[0][0])
    return [a, b, c]


MIR = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]
NX = [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]


def mp(p):
    return [p[0], p[1], -p[2]]


# ---------------------------------------------------------------- XML helpers
def convert(cli, osim, tmpdir):
    out = os.path.join(tmpdir, os.path.basename(osim).replace(".osim", ".xml"))
    subprocess.run([cli, "convert", osim, "-o", out], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return ET.parse(out).getroot()


def by_name(sec, name):
    for e in sec:
        if e.get("name") == name:
            return e
    raise KeyError(name)


def frame_of(e):
    """(position, orientation) of a frame element or the default frame."""
    if e is None:
        return [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    return vec(e.get("position", "0 0 0")), vec(e.get("orientation", "0 0 0"))


def set_frame(e, pos, ori):
    e.set("position", fv(pos))
    e.set("orientation", fv(ori))


def path_points(muscle):
    return [e for e in muscle.find("path") if e.tag in ("fixed_point", "via_point", "moving_point")]


FULL_PRECISION = set()  # elements whose numbers are written at full precision


def round_numbers(root):
    """Every numeric attribute to DIGITS significant digits (idempotent)."""
    for e in root.iter():
        if e in FULL_PRECISION:
            continue
        for k, v in list(e.attrib.items()):
            if k in TEXT_ATTRS:
                continue
            try:
                e.set(k, fv([float(x) for x in v.split()]))
            except ValueError:
                pass


TEXT_ATTRS = {"name", "body", "body1", "body2", "parent", "child", "kind", "coordinate", "object",
              "dependent", "independent", "motion", "family", "activation_law", "tendon", "quadrant",
              "method", "version", "clamped", "locked", "active", "interpolation", "allow_nonphysical_inertia"}


def compact(root):
    """Rewrites every numeric attribute with DIGITS significant digits and drops defaults the
    reader supplies (so the file stays small)."""
    drop = {("coordinate", "default_speed", "0"), ("coordinate", "clamped", "false"),
            ("coordinate", "locked", "false"), ("wrap_object", "active", "true"),
            ("wrap_object", "quadrant", "all"), ("wrap", "method", "hybrid"), ("wrap", "range", "-1 -1"),
            ("linear", "intercept", "0"), ("body", "inertia_products", "0 0 0"),
            ("frame_in_parent", "orientation", "0 0 0"), ("frame_in_child", "orientation", "0 0 0"),
            ("frame_in_parent", "position", "0 0 0"), ("frame_in_child", "position", "0 0 0"),
            ("frame", "orientation", "0 0 0"), ("frame", "position", "0 0 0"),
            ("muscle", "pennation_angle_at_optimal", "0"), ("muscle", "max_contraction_velocity", "10"),
            ("muscle", "activation_time_constant", "0.01"), ("muscle", "deactivation_time_constant", "0.04"),
            ("muscle", "minimum_activation", "0.01"), ("muscle", "max_pennation_angle", "1.470629"),
            ("muscle", "activation_law", "thelen2003"), ("muscle", "tendon", "elastic"),
            ("path", "interpolation", "straight")}
    round_numbers(root)
    for e in root.iter():
        for k, v in list(e.attrib.items()):
            if (e.tag, k, v) in drop:
                del e.attrib[k]
        # a custom joint's unused axis: the reader's default (unit x, y, z, amount 0)
    for j in root.iter("joint"):
        for k, ax in zip(range(1, 7), ["1 0 0", "0 1 0", "0 0 1"] * 2):
            tag = ("rotation%d" % k) if k <= 3 else ("translation%d" % (k - 3))
            e = j.find(tag)
            if e is not None and e.get("coordinate") is None:
                f = list(e)
                if not f or (f[0].tag == "constant" and float(f[0].get("value")) == 0):
                    j.remove(e)
        for tag in ["rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"]:
            e = j.find(tag)
            if e is not None and e.get("coordinate") is not None:
                f = list(e)
                if len(f) == 1 and f[0].tag == "linear" and f[0].get("slope") == "1" and f[0].get("intercept") is None:
                    e.remove(f[0])
    for p in root.iter():
        if p.tag in ("fixed_point", "moving_point", "via_point") and "name" in p.attrib:
            del p.attrib["name"]


# ---------------------------------------------------------------- renaming and mirroring
def to_left(name):
    return re.sub(r"_r(?=$|_)", "_l", name)


REF_ATTRS = ["name", "body", "body1", "body2", "parent", "child", "coordinate", "object", "dependent",
             "independent"]


def rename(e, f):
    for x in e.iter():
        for k in REF_ATTRS:
            if k in x.attrib and x.get(k) != "ground":
                x.set(k, f(x.get(k)))


def mirror_frame(e, scap=False):
    if e is None:
        return
    pos, ori = frame_of(e)
    if not scap:
        set_frame(e, mp(pos), [-ori[0], -ori[1], ori[2]])  # M R M, exactly
        return
    # M R N = (M R M) Ry(pi): no closed form in XYZ angles; written at full precision (from the
    # rounded right-side angles) so that the mirror stays exact to round-off
    R2 = matmul(matmul(MIR, euler_xyz(ori)), NX)
    e.set("position", fv(mp(pos)))
    e.set("orientation", " ".join(repr(x) for x in to_euler_xyz(R2)))
    FULL_PRECISION.add(e)


def mirror_body(b):
    b.set("mass_center", fv(mp(vec(b.get("mass_center", "0 0 0")))))
    ixy, ixz, iyz = vec(b.get("inertia_products", "0 0 0"))
    b.set("inertia_products", fv([ixy, -ixz, -iyz]))


def mirror_joint(j):
    scap = j.get("kind") == "scapulothoracic"
    for t in ("frame_in_parent", "frame_in_child"):
        mirror_frame(j.find(t), scap)
    for k in (1, 2, 3):
        e = j.find("rotation%d" % k)
        if e is not None:
            a = vec(e.get("axis"))
            e.set("axis", fv([-a[0], -a[1], a[2]]))
        e = j.find("translation%d" % k)
        if e is not None:
            e.set("axis", fv(mp(vec(e.get("axis")))))
    if scap:
        st = j.find("scapulothoracic")
        ox, oy = vec(st.get("winging_axis_origin", "0 0"))
        st.set("winging_axis_origin", fv([-ox, oy]))
        st.set("winging_axis_direction", repr(math.pi - float(st.get("winging_axis_direction", "0"))))
        FULL_PRECISION.add(st)
        for c in j.findall("coordinate"):
            if any(c.get("name").startswith(n) for n in MIRROR_NEGATED):
                c.set("default_value", fmt(-float(c.get("default_value", "0"))))
                lo, hi = vec(c.get("range"))
                c.set("range", fv([-hi, -lo]))


def mirror_wrap_object(w):
    mirror_frame(w.find("frame"))
    q = w.get("quadrant", "all")
    w.set("quadrant", {"+z": "-z", "-z": "+z"}.get(q, q))


def mirror_muscle(m):
    for p in path_points(m):
        p.set("location", fv(mp(vec(p.get("location", "0 0 0")))))
        if p.tag == "moving_point":
            z = p.find("z")
            if z is not None:
                for f in z:
                    negate_function(f)
        # via points' conditions on coordinate ranges stay: the coordinates keep their sign


def negate_function(f):
    if f.tag in ("simm_spline", "natural_cubic_spline", "piecewise_linear"):
        f.set("y", fv([-y for y in vec(f.get("y"))]))
    elif f.tag == "constant":
        f.set("value", fmt(-float(f.get("value"))))
    elif f.tag == "linear":
        f.set("slope", fmt(-float(f.get("slope"))))
        f.set("intercept", fmt(-float(f.get("intercept", "0"))))
    elif f.tag == "polynomial":
        f.set("coefficients", fv([-c for c in vec(f.get("coefficients"))]))
    else:
        raise ValueError("cannot negate " + f.tag)


def affine_function(f, a, b):
    """f -> a f + b (the knot functions are linear in their y values and reproduce constants)."""
    if f.tag in ("simm_spline", "natural_cubic_spline", "piecewise_linear"):
        f.set("y", fv([a * y + b for y in vec(f.get("y"))]))
    elif f.tag == "constant":
        f.set("value", fmt(a * float(f.get("value")) + b))
    elif f.tag == "linear":
        f.set("slope", fmt(a * float(f.get("slope"))))
        f.set("intercept", fmt(a * float(f.get("intercept", "0")) + b))
    else:
        raise ValueError("cannot transform " + f.tag)


# ---------------------------------------------------------------- the shoulder's kinematics
def scapulothoracic_transform(q, radii, origin, d):
    a, e, r, w = q
    R_ae = matmul(rot([0, 1, 0], a), rot([1, 0, 0], -e))
    R_FS = matmul(R_ae, rot([0, 0, 1], r))
    axis = [-math.sin(d), math.cos(d), 0]
    R_FM = matmul(R_FS, rot(axis, w))
    n = matvec(R_FS, [0, 0, 1])
    o = [origin[0], origin[1], 0]
    p = add(sub([radii[i] * n[i] for i in range(3)], matvec(R_FM, o)), matvec(R_FS, o))
    return R_FM, p


def glenohumeral_centre(shoulder):
    """The humerus origin in the thorax frame at the shoulder model's default scapula pose."""
    joints = shoulder.find("joints")
    st = by_name(joints, "scapulothoracic")
    pF, oF = frame_of(st.find("frame_in_parent"))
    pM, oM = frame_of(st.find("frame_in_child"))
    coords = {c.get("name"): float(c.get("default_value", "0")) for c in st.findall("coordinate")}
    q = [coords["scapula_abduction"], coords["scapula_elevation"], coords["scapula_upward_rot"],
         coords["scapula_winging"]]
    p = st.find("scapulothoracic")
    R_FM, p_FM = scapulothoracic_transform(q, vec(p.get("ellipsoid_radii")),
                                           vec(p.get("winging_axis_origin", "0 0")),
                                           float(p.get("winging_axis_direction", "0")))
    R_TF = euler_xyz(oF)
    R_TM = matmul(R_TF, R_FM)
    p_TM = add(pF, matvec(R_TF, p_FM))
    R_SM = euler_xyz(oM)  # M in the scapula frame
    R_TS = matmul(R_TM, transpose(R_SM))
    p_TS = sub(p_TM, matvec(R_TS, pM))
    gh = frame_of(by_name(joints, "GlenoHumeral").find("frame_in_parent"))[0]
    return add(p_TS, matvec(R_TS, gh))


def arm_length(model, elbow, forearm_joints):
    """|elbow centre in the humerus| + |wrist centre - elbow centre| (in the forearm's zero pose)."""
    joints = model.find("joints")
    e = frame_of(by_name(joints, elbow).find("frame_in_parent"))[0]
    w = [0.0, 0.0, 0.0]
    for jn in forearm_joints:
        w = add(w, frame_of(by_name(joints, jn).find("frame_in_parent"))[0])
    return norm(e) + norm(w)


# ---------------------------------------------------------------- building
def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--myospace", default=os.environ.get("MYOSPACE", os.path.join(".", "build", "tools", "myospace")))
    ap.add_argument("-o", "--output", default=os.path.join("data", "models", "whole_body.xml"))
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    log = (lambda *a: print(*a, file=sys.stderr)) if args.verbose else (lambda *a: None)

    with tempfile.TemporaryDirectory(prefix="myospace_whole_body_") as tmp:
        raj = convert(args.myospace, RAJAGOPAL, tmp)
        sh = convert(args.myospace, SHOULDER, tmp)
        arn = convert(args.myospace, ARNOLD, tmp)
        a26 = convert(args.myospace, ARM26, tmp)

    out = ET.Element("myospace_model", {"version": "1", "name": "whole_body"})
    ET.SubElement(out, "gravity", {"value": raj.find("gravity").get("value")})
    bodies = ET.SubElement(out, "bodies")
    joints = ET.SubElement(out, "joints")
    constraints = ET.SubElement(out, "constraints")
    stations = ET.SubElement(out, "stations")
    wraps = ET.SubElement(out, "wrap_objects")
    muscles = ET.SubElement(out, "muscles")
    forces = ET.SubElement(out, "forces")
    right = {"bodies": [], "joints": [], "constraints": [], "wraps": [], "muscles": []}

    def is_left(name):
        return re.search(r"_l(?=$|_)", name) is not None

    def arm(name):
        return re.sub(r"_[rl]$", "", name) in ARM_BODIES

    # ---- Rajagopal2016: pelvis, torso, right leg (the left leg is mirrored from it)
    dropped_bodies = {b.get("name") for b in raj.find("bodies") if arm(b.get("name"))}
    for b in raj.find("bodies"):
        n = b.get("name")
        if n in dropped_bodies or is_left(n):
            continue
        if n.endswith("_r"):
            right["bodies"].append(b)
        else:
            bodies.append(b)
    for j in raj.find("joints"):
        if j.get("child") in dropped_bodies or is_left(j.get("name")):
            continue
        if j.get("name").endswith("_r"):
            right["joints"].append(j)
        else:
            joints.append(j)
    for c in raj.find("constraints"):
        if not is_left(c.get("name")):
            right["constraints"].append(c)
    for s in raj.find("stations"):
        if s.get("body") not in dropped_bodies:
            stations.append(s)
    for w in raj.find("wrap_objects"):
        if w.get("body") in dropped_bodies or is_left(w.get("name")):
            continue
        right["wraps"].append(w)
    for m in raj.find("muscles"):
        assert not any(p.get("body") in dropped_bodies for p in path_points(m))
        if not is_left(m.get("name")):
            right["muscles"].append(m)

    # the default pose: straight legs, pelvis at the height that puts the calcanei on y = 0
    jmap = {j.get("name"): j for j in raj.find("joints")}
    calcn = [0.0, 0.0, 0.0]
    for jn in ["hip_r", "walker_knee_r", "ankle_r", "subtalar_r"]:
        j = jmap[jn]
        calcn = add(calcn, sub(frame_of(j.find("frame_in_parent"))[0], frame_of(j.find("frame_in_child"))[0]))
    for jn in ["walker_knee_r", "ankle_r", "subtalar_r"]:  # frames equal orientations: identity at q = 0
        j = jmap[jn]
        assert frame_of(j.find("frame_in_parent"))[1] == frame_of(j.find("frame_in_child"))[1]
    pelvis_ty = -calcn[1]
    for c in jmap["ground_pelvis"].findall("coordinate"):
        c.set("default_value", fmt(pelvis_ty) if c.get("name") == "pelvis_ty" else "0")
    for j in list(joints) + right["joints"]:
        for c in j.findall("coordinate"):
            if j.get("name") != "ground_pelvis":
                c.set("default_value", "0")
    log("pelvis_ty", pelvis_ty, "calcn_r", calcn)

    # ---- Arnold2010 trunk muscles onto Rajagopal's pelvis and torso
    back_raj = frame_of(jmap["back"].find("frame_in_parent"))[0]
    back_arn = frame_of(by_name(arn.find("joints"), "back").find("frame_in_parent"))[0]
    k_pelvis = back_raj[0] / back_arn[0]
    com_raj = vec(by_name(raj.find("bodies"), "torso").get("mass_center"))
    com_arn = vec(by_name(arn.find("bodies"), "torso").get("mass_center"))
    k_torso = com_raj[1] / com_arn[1]
    log("trunk scales: pelvis", k_pelvis, back_raj[1] / back_arn[1], "torso", k_torso, com_raj[0] / com_arn[0])
    for base in TRUNK_MUSCLES:
        m = copy.deepcopy(by_name(arn.find("muscles"), base + "_r"))
        pts = path_points(m)
        assert [p.tag for p in pts] == ["fixed_point", "fixed_point"]
        assert [p.get("body") for p in pts] == ["pelvis", "torso"]
        pa, ta = vec(pts[0].get("location")), vec(pts[1].get("location"))
        l_arn = norm(sub(add(back_arn, ta), pa))
        pr, tr = [k_pelvis * x for x in pa], [k_torso * x for x in ta]
        l_raj = norm(sub(add(back_raj, tr), pr))
        pts[0].set("location", fv(pr))
        pts[1].set("location", fv(tr))
        k = l_raj / l_arn
        for a in ("optimal_fiber_length", "tendon_slack_length"):
            m.set(a, fmt(k * float(m.get(a))))
        right["muscles"].append(m)
        log("trunk", base, "length ratio", k)

    # ---- the thoracoscapular shoulder, right side, grafted onto the torso
    sj = sh.find("joints")
    l_raj = arm_length(raj, "elbow_r", ["radioulnar_r", "radius_hand_r"])
    l_sh = arm_length(sh, "elbow", ["radioulnar", "rc"])
    s = l_raj / l_sh
    gh = glenohumeral_centre(sh)
    acromial = frame_of(by_name(raj.find("joints"), "acromial_r").find("frame_in_parent"))[0]
    t = [acromial[0] - s * gh[0], acromial[1] - s * gh[1], 0.0]
    z_miss = s * gh[2] - acromial[2]
    log("scale", s, "arm lengths", l_raj, l_sh, "gh", gh, "t", t, "gh z - acromial z", z_miss)

    def sfx(n):
        return n + "_r"

    def thorax_point(p):
        return add(t, [s * x for x in p])

    def sc(v):
        return [s * x for x in v]

    shoulder_names = set()
    for sec in ("bodies", "joints", "stations", "wrap_objects", "muscles", "constraints"):
        for e in sh.find(sec):
            shoulder_names.add(e.get("name"))
            for c in e.findall("coordinate"):
                shoulder_names.add(c.get("name"))
    shoulder_names.discard("thorax")

    def ren(n):
        if n == "thorax":
            return "torso"
        return sfx(n) if n in shoulder_names else n

    for b in sh.find("bodies"):
        if b.get("name") == "thorax":
            continue
        b = copy.deepcopy(b)
        b.set("mass", fmt(s ** 3 * float(b.get("mass"))))
        b.set("mass_center", fv(sc(vec(b.get("mass_center")))))
        b.set("inertia", fv([s ** 5 * x for x in vec(b.get("inertia"))]))
        b.set("inertia_products", fv([s ** 5 * x for x in vec(b.get("inertia_products", "0 0 0"))]))
        rename(b, ren)
        right["bodies"].append(b)
    for j in sj:
        if j.get("name") == "ground_thorax":
            continue
        j = copy.deepcopy(j)
        for tag in ("frame_in_parent", "frame_in_child"):
            f = j.find(tag)
            if f is not None:
                pos, ori = frame_of(f)
                if tag == "frame_in_parent" and j.get("parent") == "thorax":
                    set_frame(f, thorax_point(pos), ori)
                else:
                    set_frame(f, sc(pos), ori)
        for k in (1, 2, 3):
            e = j.find("translation%d" % k)
            if e is not None:
                for f in e:
                    affine_function(f, s, 0.0)
        st = j.find("scapulothoracic")
        if st is not None:
            st.set("ellipsoid_radii", fv(sc(vec(st.get("ellipsoid_radii")))))
            st.set("winging_axis_origin", fv(sc(vec(st.get("winging_axis_origin", "0 0")))))
        for c in j.findall("coordinate"):
            c.set("default_speed", "0")
            n = c.get("name")
            if n in ARM_POSE:
                c.set("default_value", fmt(ARM_POSE[n]))
            if n == "elbow_flexion":
                c.set("locked", "false")
        rename(j, ren)
        right["joints"].append(j)
    for c in sh.find("constraints"):
        c = copy.deepcopy(c)
        assert c.tag == "point" and "thorax" not in (c.get("body1"), c.get("body2"))
        c.set("point1", fv(sc(vec(c.get("point1")))))
        c.set("point2", fv(sc(vec(c.get("point2")))))
        rename(c, ren)
        right["constraints"].append(c)
    for st in sh.find("stations"):
        if st.get("body") == "thorax":
            continue
        st = copy.deepcopy(st)
        st.set("location", fv(sc(vec(st.get("location")))))
        rename(st, ren)
        stations.append(st)
        m = copy.deepcopy(st)
        m.set("location", fv(mp(vec(m.get("location")))))
        rename(m, to_left)
        stations.append(m)
    hand = by_name(sh.find("bodies"), "hand")
    for side, f in (("r", lambda p: p), ("l", mp)):
        ET.SubElement(stations, "station", {"name": "hand_" + side, "body": "hand_" + side,
                                            "location": fv(f(sc(vec(hand.get("mass_center")))))})
    for w in sh.find("wrap_objects"):
        w = copy.deepcopy(w)
        w.set("dimensions", fv(sc(vec(w.get("dimensions")))))
        f = w.find("frame")
        pos, ori = frame_of(f)
        set_frame(f, thorax_point(pos) if w.get("body") == "thorax" else sc(pos), ori)
        rename(w, ren)
        right["wraps"].append(w)
    for m in sh.find("muscles"):
        m = copy.deepcopy(m)
        for a in ("optimal_fiber_length", "tendon_slack_length"):
            m.set(a, fmt(s * float(m.get(a))))
        m.set("max_isometric_force", fmt(s * s * float(m.get("max_isometric_force"))))
        for p in path_points(m):
            on_thorax = p.get("body") == "thorax"
            loc = vec(p.get("location", "0 0 0"))
            p.set("location", fv(thorax_point(loc) if on_thorax else sc(loc)))
            if p.tag == "moving_point":
                for i, axis in enumerate("xyz"):
                    e = p.find(axis)
                    if e is not None:
                        for f in e:
                            affine_function(f, s, t[i] if on_thorax else 0.0)
                if on_thorax:  # t went into the functions: the constant location must be 0
                    assert loc == [0, 0, 0]
                    p.set("location", "0 0 0")
            assert p.tag != "via_point"
        rename(m, ren)
        right["muscles"].append(m)

    # ---- arm26's elbow muscles: its humerus and forearm frames are the shoulder model's (the
    # elbow centre (0.0061, -0.2904, -0.0123) in the humerus and the elbow axis agree)
    e26 = frame_of(by_name(a26.find("joints"), "r_elbow").find("frame_in_parent"))[0]
    esh = frame_of(by_name(sj, "elbow").find("frame_in_parent"))[0]
    assert norm(sub(e26, esh)) < 2e-6, (e26, esh)  # 1.2e-6 m apart
    assert by_name(a26.find("joints"), "r_elbow").find("frame_in_child") is None
    used = set()
    for name in ARM26_MUSCLES:
        m = copy.deepcopy(by_name(a26.find("muscles"), name))
        for a in ("optimal_fiber_length", "tendon_slack_length"):
            m.set(a, fmt(s * float(m.get(a))))
        m.set("max_isometric_force", fmt(s * s * float(m.get("max_isometric_force"))))
        for p in path_points(m):
            assert p.tag == "fixed_point" and p.get("body") in ARM26_BODIES
            p.set("body", ARM26_BODIES[p.get("body")] + "_r")
            p.set("location", fv(sc(vec(p.get("location")))))
        for w in m.find("path").findall("wrap"):
            used.add(w.get("object"))
            w.set("object", w.get("object") + "_r")
        m.set("name", name + "_r")
        right["muscles"].append(m)
    for name in sorted(used):
        w = copy.deepcopy(by_name(a26.find("wrap_objects"), name))
        w.set("name", name + "_r")
        w.set("body", ARM26_BODIES[w.get("body")] + "_r")
        w.set("dimensions", fv(sc(vec(w.get("dimensions")))))
        pos, ori = frame_of(w.find("frame"))
        set_frame(w.find("frame"), sc(pos), ori)
        right["wraps"].append(w)

    # ---- the left side: the mirror image of every right-side element (rounded first, so that
    # the left numbers are the exact mirror of the right ones as written)
    for group in right.values():
        for e in group:
            round_numbers(e)
    def mirror_constraint(m):
        if m.tag == "point":
            m.set("point1", fv(mp(vec(m.get("point1")))))
            m.set("point2", fv(mp(vec(m.get("point2")))))
        else:
            assert m.tag == "coupler"

    def append_sides(target, elements, mirror, interleaved=False):
        """The right elements as they are, and their left mirror images (renamed): all the
        right ones first, or each right one followed by its left twin."""
        lefts = []
        for e in elements:
            m = copy.deepcopy(e)
            mirror(m)
            rename(m, to_left)
            lefts.append(m)
        order = [x for pair in zip(elements, lefts) for x in pair] if interleaved else list(elements) + lefts
        for e in order:
            target.append(e)

    append_sides(bodies, right["bodies"], mirror_body)
    append_sides(joints, right["joints"], mirror_joint)
    append_sides(constraints, right["constraints"], mirror_constraint, interleaved=True)
    append_sides(wraps, right["wraps"], mirror_wrap_object)
    append_sides(muscles, right["muscles"], mirror_muscle)

    # ---- the feet welded to the ground at the default pose
    for side in "rl":
        ET.SubElement(ET.SubElement(constraints, "weld", {"name": "foot_weld_" + side, "body1": "calcn_" + side,
                                                          "body2": "ground"}), "frame2",
                      {"position": fv([calcn[0], 0.0, calcn[2] if side == "r" else -calcn[2]])})

    # ---- joint limits
    for j in joints:
        if j.get("name") == "ground_pelvis":
            continue
        for c in j.findall("coordinate"):
            if c.get("locked") == "true" or c.get("name").endswith("_beta"):
                continue
            if c.get("motion", "rotational") == "translational":
                continue
            lo, hi = vec(c.get("range", "-3.141592653589793 3.141592653589793"))
            ET.SubElement(forces, "coordinate_limit", {
                "name": c.get("name") + "_limit", "coordinate": c.get("name"), "lower_limit": fmt(lo),
                "upper_limit": fmt(hi), "lower_stiffness": fmt(LIMIT_STIFFNESS),
                "upper_stiffness": fmt(LIMIT_STIFFNESS), "damping": fmt(LIMIT_DAMPING),
                "transition": fmt(LIMIT_TRANSITION)})

    compact(out)
    header = HEADER.format(scale=fmt(s), t=", ".join(fmt(x) for x in t), z_miss=fmt(z_miss), pelvis_ty=fmt(pelvis_ty),
                           kp=fmt(k_pelvis), kt=fmt(k_torso))
    ET.indent(out, space=" ")
    text = '<?xml version="1.0" encoding="UTF-8"?>\n<!--' + header + '-->\n' + ET.tostring(out, encoding="unicode") + "\n"
    tmp_out = args.output + ".tmp"
    with open(tmp_out, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp_out, args.output)
    log("wrote", args.output, len(text), "bytes")


HEADER = """
  whole_body.xml: a whole human, 158 muscles, muscle-driven everywhere (myospace issue 14). GENERATED by
  data/models/generate_whole_body.py from the OpenSim models in ../shared/models/opensim/
  (do not edit; the sources themselves are not shipped):
  - Rajagopal2016/Rajagopal2016.osim (Rajagopal et al. 2016, IEEE Trans Biomed Eng
    63(10):2068-2079): pelvis, torso, legs, 80 leg muscles with their wrapping surfaces.
    Dropped: the arm bodies (humerus, ulna, radius, hand), their joints, coordinates and
    stations, and all CoordinateActuators (no torque drives). The left leg is the exact mirror
    of the right leg.
  - ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim (Seth et al. 2019, Front
    Neurorobot 13:90, as the model credits it; cited by issue 14 as PLoS ONE 14(1):e0210808;
    scapulothoracic joint: Seth et al. 2016, PLoS ONE 11(1):e0141028): clavicle, scapula,
    humerus, ulna, radius, hand and 33 muscles per side, on Rajagopal's torso:
    p_torso = t + s p_thorax with axes aligned, s = {scale} (humerus + forearm length ratio,
    Rajagopal over the shoulder model), t = ({t}) m (glenohumeral centre on Rajagopal's
    acromial joint centre in x, y; midlines kept: the glenohumeral centre is {z_miss} m off
    Rajagopal's in z). Lengths x s, masses x s^3, inertias x s^5, optimal
    fibre and tendon slack lengths x s, maximum isometric forces x s^2. Elbow unlocked,
    pro_sup locked (as the source), hand welded to the radius (as the source).
  - Arm26/arm26.osim (Holzbaur et al. 2005, Ann Biomed Eng 33:829-840; CC BY 3.0): the elbow
    muscles TRIlat, TRImed, BRA and the wrap cylinder TRI (arm26's humerus and forearm frames
    are the shoulder model's), scaled by s as the arm; the shoulder model's TRIlong extends the
    elbow only below 0.6 rad.
  - Arnold2010/Arnold2010_pelvisFixed.osim (Arnold et al. 2010, Ann Biomed Eng 38(2):269-279):
    the trunk muscles ercspn, intobl, extobl, pelvis points x {kp}, torso points x {kt} (its
    pelvis and torso are gait2392's scaled), fibre and tendon lengths x the path length ratio.
  Left side: the mirror image in the sagittal plane (M = diag(1,1,-1)): points M p, frames
  M R M, custom rotation axes -M a (coordinates keep their sign), inertias M I M, wrap
  quadrants +z <-> -z. Scapulothoracic joints: frames M R N, N = diag(-1,1,1), so
  scapula_abduction_l and scapula_upward_rot_l are the NEGATIVES of the right ones in a
  mirrored pose (elevation and winging keep their sign); winging direction pi - d.
  Feet: calcn_r and calcn_l welded to the ground at the default pose (straight legs, pelvis_ty
  {pelvis_ty} m puts the calcaneus origins on y = 0); subtalar and mtp locked.
  Joint limits: coordinate_limit on every unlocked rotational coordinate with a range (not the
  pelvis's, not knee_angle_*_beta): 20 N m/deg, 1 N m s/deg, transition 5 deg (OpenSim's
  BouncingBlock knee_limit CoordinateLimitForce). Stations hand_r, hand_l at the hand's mass
  centre. Numbers rounded to 7 significant digits (the left scapulothoracic frames and winging
  directions at full precision, to keep the mirror exact).
"""

if __name__ == "__main__":
    main()
