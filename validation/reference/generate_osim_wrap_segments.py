#!/usr/bin/env python3
"""OpenSim 4.6 reference for single straight segments wrapping one surface (tests/skeleton).

Every row is one tiny model built afresh (so no wrap history, i.e. PathWrap's cached
"previous wrap", carries from one row to the next): the wrap object sits on ground with
identity transform (surface frame = ground frame); two 1 kg bodies hang from ground on
FreeJoints whose rotations stay 0 and whose translations put the body origins at p1 and
p2; a Thelen2003Muscle has exactly two path points, p1 on the first body and p2 on the
second, both at the body origin, and one PathWrap over the surface with the given method.
The translations are set as the coordinates' default values, the system is initialised
and realised to Position, and OpenSim's own results are read back:

    length    GeometryPath.getLength (straight p1-t1 + surface arc t1-t2 + straight t2-p2,
              or |p2 - p1| when there is no wrap)
    wrapped   1 when GeometryPath.getCurrentPath has 4 points (p1, t1, t2, p2), else 0
    t1, t2    ground (= surface frame) locations of the two PathWrapPoints; empty when
              not wrapped

Kinds and dimensions (d0,d1,d2; m): cylinder (radius, length, 0) with axis z; sphere
(radius, 0, 0); ellipsoid (semi-axes a, b, c along x, y, z); torus (inner_radius,
outer_radius, 0) with OpenSim's meaning: the tube's circular centre line has radius
outer_radius in the z = 0 plane and the tube has radius inner_radius. method is the
PathWrap method (hybrid, midpoint, axial); it only matters for the ellipsoid, the other
kinds are run with the default "hybrid". quadrant is WrapObject's quadrant string.

Each (kind, method) group draws its rows from numpy.random.default_rng(seed) with a fixed
seed, cycling through the quadrants listed in GROUPS and through these cases:
    clear    p1 and p2 on roughly opposite sides of the surface (a definite wrap unless
             the quadrant forbids it); cylinder endpoints at different heights
    near     the straight segment passes the surface at (1 + eps) times its size,
             eps in {-1e-2, -1e-3, 1e-4, 1e-3, 1e-2} (contact onset)
    miss     the segment passes well clear of the surface (no contact)
    inside   p1 inside the surface, p2 outside
    random   both points drawn freely around the surface
Inputs are rounded (dimensions to 0.1 mm, points to 0.1 micrometre) before they are given
to OpenSim, so the written inputs are exactly what OpenSim used. Outputs: 10 significant
digits.

Usage (from the repository root):
    pip install opensim==4.6
    python3 validation/reference/generate_osim_wrap_segments.py
writes validation/reference/opensim46_wrap_segments.csv.
"""
import os

import numpy as np
import opensim as osim

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "opensim46_wrap_segments.csv")

# (kind, method, quadrants, rows, seed)
GROUPS = [
    ("cylinder", "hybrid", ["all", "+x", "-x", "+y", "-y"], 160, 101),
    ("sphere", "hybrid", ["all", "+x", "-x", "+y", "-y", "+z", "-z"], 154, 202),
    ("ellipsoid", "hybrid", ["all", "+x", "-x", "+y", "-y", "+z", "-z"], 154, 303),
    ("ellipsoid", "midpoint", ["all", "+x", "-y", "+z", "-z"], 150, 304),
    ("ellipsoid", "axial", ["all", "+x", "-y", "+z", "-z"], 150, 305),
    ("torus", "hybrid", ["all", "+x", "-y"], 150, 404),
]
CASES = ["clear", "clear", "near", "miss", "clear", "inside", "random", "near", "clear", "random"]
NEAR_EPS = [-1e-2, -1e-3, 1e-4, 1e-3, 1e-2]
POINT_DECIMALS = 7  # 0.1 micrometre
DIM_DECIMALS = 4  # 0.1 mm
HEADER = ("kind,method,quadrant,d0,d1,d2,p1x,p1y,p1z,p2x,p2y,p2z,wrapped,length,"
          "t1x,t1y,t1z,t2x,t2y,t2z")


def unit(v):
    return v / np.linalg.norm(v)


def random_unit(rng, dim):
    return unit(rng.normal(size=dim))


def perpendicular(rng, u):
    """A random unit vector perpendicular to unit vector u (2-D or 3-D)."""
    if u.size == 2:
        return np.array([-u[1], u[0]]) * rng.choice([-1.0, 1.0])
    return unit(np.cross(u, random_unit(rng, 3)))


def line_at_distance(rng, dim, dist, reach):
    """Two points on a line whose closest approach to the origin is dist (unit space)."""
    u = random_unit(rng, dim)
    n = perpendicular(rng, u)
    c = dist * n
    return c - rng.uniform(*reach) * u, c + rng.uniform(*reach) * u


def unit_space_pair(rng, case, dim):
    """p1, p2 around a unit circle (dim 2) or unit sphere (dim 3), by case."""
    if case == "clear":
        d1 = random_unit(rng, dim)
        d2 = unit(-d1 + 0.9 * rng.uniform(-1, 1, size=dim))
        return d1 * rng.uniform(1.3, 6.0), d2 * rng.uniform(1.3, 6.0)
    if case == "near":
        eps = NEAR_EPS[rng.integers(len(NEAR_EPS))]
        return line_at_distance(rng, dim, 1.0 + eps, (1.0, 5.0))
    if case == "miss":
        return line_at_distance(rng, dim, rng.uniform(1.2, 3.0), (0.5, 5.0))
    if case == "inside":
        return (random_unit(rng, dim) * rng.uniform(0.1, 0.9),
                random_unit(rng, dim) * rng.uniform(1.5, 6.0))
    return random_unit(rng, dim) * rng.uniform(1.1, 6.0), random_unit(rng, dim) * rng.uniform(1.1, 6.0)


def sample(rng, kind, case):
    """(dims, p1, p2) in metres for one row."""
    if kind == "cylinder":
        r, length = rng.uniform(0.01, 0.05), rng.uniform(0.1, 0.3)
        a, b = unit_space_pair(rng, case, 2)
        z1, z2 = rng.uniform(-0.1, 0.1, size=2)
        return (r, length, 0.0), np.r_[a * r, z1], np.r_[b * r, z2]
    if kind == "sphere":
        r = rng.uniform(0.01, 0.05)
        a, b = unit_space_pair(rng, case, 3)
        return (r, 0.0, 0.0), a * r, b * r
    if kind == "ellipsoid":
        dims = rng.uniform(0.01, 0.05, size=3)
        a, b = unit_space_pair(rng, case, 3)
        return tuple(dims), a * dims, b * dims
    return sample_torus(rng, case)


def sample_torus(rng, case):
    """Segments through (or past) the torus hole: the tube radius ri, centre circle ro."""
    ri, ro = rng.uniform(0.005, 0.015), rng.uniform(0.03, 0.05)
    phi = rng.uniform(0, 2 * np.pi)
    radial = np.array([np.cos(phi), np.sin(phi), 0.0])
    hole = ro - ri  # radius of the hole in the z = 0 plane
    if case == "clear":  # crosses z = 0 inside the hole, tilted outwards so it presses on the tube
        rho0 = rng.uniform(0.3, 0.95) * hole
        tilt = rng.uniform(0.2, 1.5)
    elif case == "near":  # crosses vertically at the hole's rim (1 + eps) times ri from the tube
        eps = NEAR_EPS[rng.integers(len(NEAR_EPS))]
        rho0, tilt = ro - ri * (1.0 + eps), 0.0
    elif case == "miss":  # vertical through the middle of the hole, or well outside the torus
        rho0 = rng.choice([rng.uniform(0.0, 0.5) * hole, ro + ri + rng.uniform(0.01, 0.05)])
        tilt = 0.0
    elif case == "inside":  # p1 inside the tube
        q = rng.uniform(0.1, 0.9) * ri
        a = rng.uniform(0, 2 * np.pi)
        p1 = (ro + q * np.cos(a)) * radial + np.array([0, 0, q * np.sin(a)])
        p2 = rng.uniform(-0.5, 0.5) * hole * radial + np.array([0, 0, -rng.uniform(0.02, 0.2)])
        return (ri, ro, 0.0), p1, p2
    else:
        p1 = rng.uniform(-1, 1, size=3) * np.array([ro + 0.05, ro + 0.05, 0.2])
        p2 = rng.uniform(-1, 1, size=3) * np.array([ro + 0.05, ro + 0.05, 0.2])
        p1[2], p2[2] = abs(p1[2]) + 0.02, -abs(p2[2]) - 0.02
        return (ri, ro, 0.0), p1, p2
    side = np.cross([0.0, 0.0, 1.0], radial) * rng.uniform(-0.3, 0.3)  # a little off-plane skew
    direction = unit(np.array([0.0, 0.0, 1.0]) - tilt * radial + side * (tilt > 0))
    crossing = rho0 * radial
    p1 = crossing + direction * rng.uniform(0.03, 0.25)
    p2 = crossing - direction * rng.uniform(0.03, 0.25)
    if case == "clear" and rng.uniform() < 0.5:
        p1, p2 = p2, p1
    return (ri, ro, 0.0), p1, p2


def build(kind, dims, quadrant, method, p1, p2):
    model = osim.Model()
    model.setName("wrap_segment")
    ground = model.getGround()
    bodies = []
    for k, p in ((1, p1), (2, p2)):
        body = osim.Body("b%d" % k, 1.0, osim.Vec3(0), osim.Inertia(1e-3, 1e-3, 1e-3))
        joint = osim.FreeJoint("j%d" % k, ground, osim.Vec3(0), osim.Vec3(0), body,
                               osim.Vec3(0), osim.Vec3(0))
        model.addBody(body)
        model.addJoint(joint)
        for axis in range(3):  # FreeJoint coordinates: 3 rotations, then x, y, z translations
            joint.upd_coordinates(3 + axis).setDefaultValue(float(p[axis]))
        bodies.append(body)
    if kind == "cylinder":
        surface = osim.WrapCylinder()
        surface.set_radius(dims[0])
        surface.set_length(dims[1])
    elif kind == "sphere":
        surface = osim.WrapSphere()
        surface.set_radius(dims[0])
    elif kind == "ellipsoid":
        surface = osim.WrapEllipsoid()
        surface.set_dimensions(osim.Vec3(*dims))
    else:
        surface = osim.WrapTorus()
        surface.set_inner_radius(dims[0])
        surface.set_outer_radius(dims[1])
    surface.setName("surface")
    surface.set_quadrant(quadrant)
    ground.addWrapObject(surface)
    muscle = osim.Thelen2003Muscle("segment", 100.0, 0.1, 0.1, 0.0)
    muscle.addNewPathPoint("p1", bodies[0], osim.Vec3(0))
    muscle.addNewPathPoint("p2", bodies[1], osim.Vec3(0))
    model.addForce(muscle)
    muscle.updGeometryPath().addPathWrap(surface)
    muscle.updGeometryPath().updWrapSet().get(0).set_method(method)
    return model


def evaluate(kind, dims, quadrant, method, p1, p2):
    model = build(kind, dims, quadrant, method, p1, p2)
    state = model.initSystem()
    model.realizePosition(state)
    path = model.getMuscles().get(0).getGeometryPath()
    current = path.getCurrentPath(state)
    n = current.getSize()
    if n not in (2, 4):
        raise RuntimeError("unexpected current path of %d points" % n)
    ends = [current.get(0).getLocationInGround(state), current.get(n - 1).getLocationInGround(state)]
    for v, p in zip(ends, (p1, p2)):
        assert max(abs(v[i] - p[i]) for i in range(3)) < 1e-12
    tangents = []
    if n == 4:
        for i in (1, 2):
            assert current.get(i).getConcreteClassName() == "PathWrapPoint"
            v = current.get(i).getLocationInGround(state)
            tangents += [v[0], v[1], v[2]]
    return int(n == 4), path.getLength(state), tangents


def fmt(v):
    return "%.10g" % v


def main():
    lines = [HEADER]
    counts = {}
    for kind, method, quadrants, rows, seed in GROUPS:
        rng = np.random.default_rng(seed)
        for k in range(rows):
            quadrant = quadrants[k % len(quadrants)]
            case = CASES[(k // len(quadrants)) % len(CASES)]
            dims, p1, p2 = sample(rng, kind, case)
            dims = tuple(round(float(d), DIM_DECIMALS) for d in dims)
            p1 = [round(float(x), POINT_DECIMALS) + 0.0 for x in p1]  # + 0.0 drops -0
            p2 = [round(float(x), POINT_DECIMALS) + 0.0 for x in p2]
            wrapped, length, tangents = evaluate(kind, dims, quadrant, method, p1, p2)
            fields = [kind, method, quadrant] + [fmt(d) for d in dims] + [fmt(x) for x in p1 + p2]
            fields += [str(wrapped), fmt(length)]
            fields += [fmt(x) for x in tangents] if wrapped else [""] * 6
            lines.append(",".join(fields))
            key = (kind, method)
            counts[key] = [counts.get(key, [0, 0])[0] + 1, counts.get(key, [0, 0])[1] + wrapped]
    with open(OUT, "w") as f:
        f.write("\n".join(lines) + "\n")
    for (kind, method), (n, w) in counts.items():
        print("%-9s %-8s rows %3d wrapped %3d" % (kind, method, n, w))
    print("wrote", OUT, len(lines) - 1, "rows;", osim.GetVersionAndDate())


if __name__ == "__main__":
    main()
