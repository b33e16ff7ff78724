/// @file wrap_sphere_test.cpp
/// wrapSphere (OpenSim 4.6 WrapSphere semantics): closed-form great-circle geodesics and
/// tangent points, the quadrant rule (including far-side routes and a wrap plane
/// perpendicular to the quadrant axis), NoWrap / InsideRadius, contact-onset continuity,
/// collinear end points, and the OpenSim 4.6 single-segment reference rows.

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "skeleton/wrap_geometry.h"
#include "support/csv_table.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

/// Sums of a few products of O(0.1 m) values: rounding stays near 1e-16 m; 1e-12 m
/// leaves room for the square roots and atan2 without hiding a wrong formula.
constexpr double kClosedFormTol = 1e-12;  // m

WrapSurface sphere(double r, int axis = -1, int sign = 0) {
  WrapSurface s;
  s.kind = WrapSurface::Kind::Sphere;
  s.dimensions = Vec3(r, 0, 0);
  s.quadrant_axis = axis;
  s.quadrant_sign = sign;
  return s;
}

/// Whole path length p1 -> t1 -> arc -> t2 -> p2 (or the straight segment).
double pathLength(const Vec3& p1, const Vec3& p2, const WrapGeometry& g) {
  if (!g.wraps()) return (p2 - p1).norm();
  return (g.t1 - p1).norm() + g.arc_length + (p2 - g.t2).norm();
}

/// A point at polar angle phi and distance R in the plane spanned by orthonormal u, v.
Vec3 inPlane(const Vec3& u, const Vec3& v, double R, double phi) {
  return R * (std::cos(phi) * u + std::sin(phi) * v);
}

/// Closed form of one great-circle wrap: p1 at angle 0, p2 at angle delta (distances R1,
/// R2), the route going round by +1 (side toward p2 first) or -1. Tangent points are at
/// +-alpha_i from their end point with cos(alpha_i) = r / R_i.
struct Expected {
  Vec3 t1, t2;
  double arc, length;
};
Expected closedForm(const Vec3& u, const Vec3& v, double r, double R1, double R2, double delta,
                    int route) {
  const double a1 = std::acos(r / R1), a2 = std::acos(r / R2);
  Expected e;
  if (route > 0) {
    e.t1 = inPlane(u, v, r, a1);
    e.t2 = inPlane(u, v, r, delta - a2);
    e.arc = r * (delta - a1 - a2);
  } else {
    e.t1 = inPlane(u, v, r, -a1);
    e.t2 = inPlane(u, v, r, delta + a2);
    e.arc = r * (2 * kPi - delta - a1 - a2);
  }
  // |p - t| = sqrt(|p|^2 - r^2) for a tangent from p.
  e.length = std::sqrt(R1 * R1 - r * r) + e.arc + std::sqrt(R2 * R2 - r * r);
  return e;
}

void requireMatches(const WrapGeometry& g, const Expected& e) {
  REQUIRE(g.wraps());
  CHECK((g.t1 - e.t1).norm() < kClosedFormTol);
  CHECK((g.t2 - e.t2).norm() < kClosedFormTol);
  CHECK(g.arc_length == Approx(e.arc).margin(kClosedFormTol));
}

/// A fixed tilted orthonormal plane basis, so no test relies on coordinate alignment.
void tiltedPlane(Vec3& u, Vec3& v) {
  u = Vec3(0.6, 0.48, 0.64).normalized();
  v = u.cross(Vec3(0.1, -0.7, 0.3)).normalized();
}

}  // namespace

TEST_CASE("sphere: shortest great-circle wrap matches the closed form", "[wrap][sphere]") {
  Vec3 u, v;
  tiltedPlane(u, v);
  const double r = 0.04, R1 = 0.13, R2 = 0.09;
  // alpha1 + alpha2 = 2.37 rad: every delta below exceeds it, so the segment crosses.
  for (double delta : {2.45, 2.8, 3.1}) {  // rad
    const Vec3 p1 = inPlane(u, v, R1, 0), p2 = inPlane(u, v, R2, delta);
    const WrapGeometry g = wrapSphere(p1, p2, sphere(r));
    // OpenSim reports "wrapped" (not "mandatory") for quadrant "all" although it crosses.
    CHECK(g.status == WrapStatus::Wrapped);
    const Expected e = closedForm(u, v, r, R1, R2, delta, +1);
    requireMatches(g, e);
    CHECK(pathLength(p1, p2, g) == Approx(e.length).margin(kClosedFormTol));
    // Swapping the end points gives the same route reversed.
    const WrapGeometry h = wrapSphere(p2, p1, sphere(r));
    CHECK((h.t1 - g.t2).norm() < kClosedFormTol);
    CHECK(h.arc_length == Approx(g.arc_length).margin(kClosedFormTol));
  }
}

TEST_CASE("sphere: tangent points on the sphere, e1 and e2 unit and tangent there",
          "[wrap][sphere]") {
  const double r = 0.03;
  int wrapped = 0;
  for (int i = 0; i < 200; ++i) {
    // Deterministic spread of end points around the sphere, 1.1 r to 4 r from the centre.
    const double a = 0.37 * i, b = 1.13 * i + 0.5, c = 0.71 * i + 1.0;
    const Vec3 p1 = (1.1 + 0.9 * (1 + std::sin(a))) * r *
                    Vec3(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)).normalized();
    const Vec3 p2 = -(1.2 + 0.8 * (1 + std::cos(c))) * r *
                    Vec3(std::cos(c), std::sin(c + 0.3), 0.4 * std::sin(b)).normalized();
    const int axis = i % 3, sign = (i % 7) - 3;  // a mix of quadrants and "all"
    const WrapGeometry g = wrapSphere(p1, p2, sphere(r, sign == 0 ? -1 : axis, sign > 0 ? 1 : (sign < 0 ? -1 : 0)));
    if (!g.wraps()) continue;
    ++wrapped;
    CHECK(g.t1.norm() == Approx(r).margin(kClosedFormTol));
    CHECK(g.t2.norm() == Approx(r).margin(kClosedFormTol));
    CHECK(g.e1.norm() == Approx(1.0).margin(1e-14));  // normalised vectors: a few ulp
    CHECK(g.e2.norm() == Approx(1.0).margin(1e-14));
    // (t - centre) . e = 0: the straight parts touch the sphere (unit-free, ~ulp / r).
    CHECK(std::fabs(g.t1.dot(g.e1)) / r < 1e-12);
    CHECK(std::fabs(g.t2.dot(g.e2)) / r < 1e-12);
    // The whole path lies in the plane through the centre, p1 and p2.
    const Vec3 n = p1.cross(p2).normalized();
    CHECK(std::fabs(n.dot(g.t1)) < kClosedFormTol);
    CHECK(std::fabs(n.dot(g.t2)) < kClosedFormTol);
  }
  CHECK(wrapped > 50);  // the sample really exercises wrapping
}

TEST_CASE("sphere: quadrant picks the allowed side, going the long way if it must",
          "[wrap][sphere]") {
  // Wrap plane z = 0; both ends below the centre (y < 0) and the segment crossing the
  // sphere below the centre, so the short route is over -y.
  const double r = 0.05;
  const Vec3 u(1, 0, 0), v(0, 1, 0);
  const double R = 0.1;
  const double phi1 = -kPi / 2 - 1.2, delta = 2.4;  // p1, p2 at -y -+ 1.2 rad
  const Vec3 p1 = inPlane(u, v, R, phi1), p2 = inPlane(u, v, R, phi1 + delta);
  // Express the expected points in a basis rotated so that p1 sits at angle 0.
  const Vec3 u1 = inPlane(u, v, 1, phi1), v1 = inPlane(u, v, 1, phi1 + kPi / 2);

  SECTION("-y allowed: both ends on the allowed side, short route, mandatory") {
    const WrapGeometry g = wrapSphere(p1, p2, sphere(r, 1, -1));
    CHECK(g.status == WrapStatus::MandatoryWrap);
    requireMatches(g, closedForm(u1, v1, r, R, R, delta, +1));
    CHECK(g.t1.y() < 0);
  }
  SECTION("+y allowed: both ends excluded, the route goes over +y") {
    const WrapGeometry g = wrapSphere(p1, p2, sphere(r, 1, +1));
    CHECK(g.status == WrapStatus::Wrapped);
    requireMatches(g, closedForm(u1, v1, r, R, R, delta, -1));
    CHECK(g.t1.y() > 0);
    CHECK(g.t2.y() > 0);
  }
  SECTION("+y allowed, ends close to the sphere: the route exceeds half a circle") {
    // alpha = acos(r / R) = 0.3 rad, delta = 1.5 rad: the +y route is 2 pi - 2.1 rad.
    // OpenSim 4.6 stores this arc with a negative sign; the arc here is positive.
    const double Rn = r / std::cos(0.3), dn = 1.5, phin = -kPi / 2 - dn / 2;
    const Vec3 q1 = inPlane(u, v, Rn, phin), q2 = inPlane(u, v, Rn, phin + dn);
    const WrapGeometry g = wrapSphere(q1, q2, sphere(r, 1, +1));
    const Vec3 un = inPlane(u, v, 1, phin), vn = inPlane(u, v, 1, phin + kPi / 2);
    const Expected e = closedForm(un, vn, r, Rn, Rn, dn, -1);
    requireMatches(g, e);
    CHECK(g.arc_length > kPi * r);
    CHECK(pathLength(q1, q2, g) == Approx(e.length).margin(kClosedFormTol));
  }
  SECTION("one end on each side: mandatory, and the route is over the allowed side") {
    const Vec3 a = inPlane(u, v, R, -0.3), b = inPlane(u, v, R, -0.3 + 2.6);  // a: y<0, b: y>0
    const Vec3 ua = inPlane(u, v, 1, -0.3), va = inPlane(u, v, 1, -0.3 + kPi / 2);
    const WrapGeometry plus = wrapSphere(a, b, sphere(r, 0, +1));   // short route is over +x
    CHECK(plus.status == WrapStatus::MandatoryWrap);
    requireMatches(plus, closedForm(ua, va, r, R, R, 2.6, +1));
    const WrapGeometry minus = wrapSphere(a, b, sphere(r, 0, -1));  // long route over -x
    CHECK(minus.status == WrapStatus::MandatoryWrap);
    requireMatches(minus, closedForm(ua, va, r, R, R, 2.6, -1));
    CHECK(minus.t1.x() + minus.t2.x() < 0);
  }
}

TEST_CASE("sphere: wrap plane perpendicular to the quadrant axis", "[wrap][sphere]") {
  // Ends in z = 0 exactly: OpenSim's sign of 0 is +1, so for +z both ends are on the
  // allowed side (shortest route, mandatory) and for -z both are excluded; the summed
  // tangent directions then have no z component and OpenSim keeps the route that faces
  // away from p1 + p2 (the longer one).
  const double r = 0.05, R1 = 0.12, R2 = 0.08, delta = 2.2;
  const Vec3 u(1, 0, 0), v(0, 1, 0);
  const Vec3 p1 = inPlane(u, v, R1, 0), p2 = inPlane(u, v, R2, delta);
  const WrapGeometry plus = wrapSphere(p1, p2, sphere(r, 2, +1));
  CHECK(plus.status == WrapStatus::MandatoryWrap);
  requireMatches(plus, closedForm(u, v, r, R1, R2, delta, +1));
  const WrapGeometry minus = wrapSphere(p1, p2, sphere(r, 2, -1));
  CHECK(minus.status == WrapStatus::Wrapped);
  requireMatches(minus, closedForm(u, v, r, R1, R2, delta, -1));
}

TEST_CASE("sphere: OpenSim's 1 m foot-distance quirk rejects long constrained segments",
          "[wrap][sphere]") {
  // OpenSim tests "0 < tt < 1" with tt the distance in metres from p1 to the foot of the
  // centre on the line. Both ends on the allowed side (+y) and tt = 1.5 m: no wrap;
  // swapped ends (tt = 0.5 m): mandatory wrap.
  const double r = 0.05;
  const Vec3 far(-1.5, 0.01, 0), near(0.5, 0.01, 0);
  CHECK(wrapSphere(far, near, sphere(r, 1, +1)).status == WrapStatus::NoWrap);
  CHECK(wrapSphere(near, far, sphere(r, 1, +1)).status == WrapStatus::MandatoryWrap);
  CHECK(wrapSphere(far, near, sphere(r)).status == WrapStatus::Wrapped);  // no quadrant
}

TEST_CASE("sphere: no contact, and end points inside", "[wrap][sphere]") {
  const double r = 0.05;
  // The line passes at 1.01 r from the centre: NoWrap.
  CHECK(wrapSphere(Vec3(-0.2, 1.01 * r, 0), Vec3(0.2, 1.01 * r, 0), sphere(r)).status ==
        WrapStatus::NoWrap);
  // The line crosses the sphere but the segment stops before it: NoWrap.
  CHECK(wrapSphere(Vec3(-0.3, 0.01, 0), Vec3(-0.1, 0.01, 0), sphere(r)).status ==
        WrapStatus::NoWrap);
  // Both ends outside the sphere on the same side, segment clear.
  CHECK(wrapSphere(Vec3(0.1, 0.1, 0), Vec3(0.1, -0.1, 0.02), sphere(r, 0, -1)).status ==
        WrapStatus::NoWrap);
  // An end inside the sphere, either end, any quadrant.
  CHECK(wrapSphere(Vec3(0.01, 0.02, 0), Vec3(0.2, 0, 0), sphere(r)).status ==
        WrapStatus::InsideRadius);
  CHECK(wrapSphere(Vec3(-0.2, 0, 0), Vec3(0, 0.049, 0), sphere(r, 1, -1)).status ==
        WrapStatus::InsideRadius);
}

TEST_CASE("sphere: length is continuous and C1 across contact onset", "[wrap][sphere]") {
  // Segment y = h from x = -a to x = a; contact begins at h = r. Closed form of the
  // wrapped length (R^2 = a^2 + h^2, polar angle between the ends pi - 2 atan(h / a)):
  //   L(h) = 2 sqrt(R^2 - r^2) + r (pi - 2 atan(h / a) - 2 acos(r / R)).
  // At h = r, L = 2a (the straight length, independent of h) and
  //   dL/dh = 2r/a - 2ar/(a^2 + r^2) - 2r^3/(a (a^2 + r^2)) = 0,
  // so the length is C1 at onset: the excess over 2a and the slope vanish like
  // delta^2 and delta (delta = r - h).
  const double r = 0.05, a = 0.15;
  auto length = [&](double h) {
    const Vec3 p1(-a, h, 0), p2(a, h, 0);
    return pathLength(p1, p2, wrapSphere(p1, p2, sphere(r)));
  };
  auto closed = [&](double h) {
    const double R = std::sqrt(a * a + h * h);
    return 2 * std::sqrt(R * R - r * r) + r * (kPi - 2 * std::atan(h / a) - 2 * std::acos(r / R));
  };
  CHECK(wrapSphere(Vec3(-a, r * (1 + 1e-9), 0), Vec3(a, r * (1 + 1e-9), 0), sphere(r)).status ==
        WrapStatus::NoWrap);
  for (double delta : {1e-2, 1e-3, 1e-5, 1e-7}) {  // m below contact
    CHECK(length(r - delta) == Approx(closed(r - delta)).margin(kClosedFormTol));
    CHECK(length(r - delta) - 2 * a >= -1e-15);  // never shorter than straight (rounding only)
  }
  // Value at the onset: 1e-9 m inside contact the excess is ~ 7 delta^2 / m ~ 1e-17 m.
  CHECK(std::fabs(length(r - 1e-9) - 2 * a) < 1e-14);
  // Slope by central differences (step 1% of delta; truncation is O(step^2) relative):
  // it must vanish linearly, slope(1e-5) / slope(1e-3) = 1e-2 to within the O(delta)
  // curvature of the slope itself (1e-3 m / 0.05 m ~ 2%; 10% is generous).
  auto slope = [&](double delta) {
    const double step = delta * 1e-2;
    return (length(r - delta + step) - length(r - delta - step)) / (2 * step);
  };
  const double s3 = slope(1e-3), s5 = slope(1e-5);
  CHECK(s3 != 0.0);
  CHECK(s5 / s3 == Approx(1e-2).epsilon(0.1));
}

TEST_CASE("sphere: p1, centre and p2 collinear", "[wrap][sphere]") {
  // OpenSim reuses the previous call's tangent points here; a pure function picks a
  // plane through the line (containing the quadrant axis when there is one). Whatever
  // the plane, the route is half a circle minus the two tangent angles.
  const double r = 0.05, R1 = 0.2, R2 = 0.15;
  const double expected_arc = r * (kPi - std::acos(r / R1) - std::acos(r / R2));
  const double expected_length =
      std::sqrt(R1 * R1 - r * r) + expected_arc + std::sqrt(R2 * R2 - r * r);
  const Vec3 p1(-R1, 0, 0), p2(R2, 0, 0);
  for (int sign : {0, 1, -1}) {
    const WrapGeometry g = wrapSphere(p1, p2, sphere(r, sign == 0 ? -1 : 1, sign));
    CHECK(g.status == WrapStatus::Wrapped);
    CHECK(g.arc_length == Approx(expected_arc).margin(kClosedFormTol));
    CHECK(pathLength(p1, p2, g) == Approx(expected_length).margin(kClosedFormTol));
    CHECK(std::fabs(g.t1.dot(g.e1)) / r < 1e-12);
    CHECK(std::fabs(g.t2.dot(g.e2)) / r < 1e-12);
    if (sign != 0) CHECK(g.t1.y() * sign > 0);  // over the allowed side
  }
  // Nearly collinear (sine 1e-7, below OpenSim's 1e-5 threshold) and just above it: the
  // length moves by O(sine * r) only.
  for (double off : {1e-8, 1e-5}) {  // m, p2 lifted off the line; sine ~ off / R2
    const Vec3 q2(R2, off, 0);
    const double len = pathLength(p1, q2, wrapSphere(p1, q2, sphere(r)));
    CHECK(len == Approx(expected_length).margin(off));
  }
}

TEST_CASE("sphere: matches OpenSim 4.6 single-segment references", "[wrap][sphere]") {
  const std::string path = test::repoPath("validation/reference/opensim46_wrap_segments.csv");
  if (!test::fileExists(path)) {
    WARN("SKIPPED: OpenSim reference not found: " << path);
    return;
  }
  const test::CsvTable table = test::readCsv(path);
  auto col = [&](const char* name) {
    const int c = table.column(name);
    REQUIRE(c >= 0);
    return c;
  };
  const int c_kind = col("kind"), c_quad = col("quadrant"), c_d0 = col("d0"), c_p1 = col("p1x"),
            c_p2 = col("p2x"), c_wrapped = col("wrapped"), c_len = col("length"),
            c_t1 = col("t1x"), c_t2 = col("t2x");
  auto vec = [](const std::vector<std::string>& row, int c) {
    return Vec3(std::stod(row[c]), std::stod(row[c + 1]), std::stod(row[c + 2]));
  };
  // The file's values have 10 significant digits of quantities below 1 m (<= 5e-11 m);
  // the inputs are exact. 1e-9 m is the brief's target for exact kinds.
  constexpr double kOsimTol = 1e-9;  // m
  int rows = 0, wrapped = 0, far_side = 0;
  double worst_length = 0, worst_tangent = 0;
  for (const auto& row : table.rows) {
    if (row[c_kind] != "sphere") continue;
    ++rows;
    const std::string q = row[c_quad];
    WrapSurface s = sphere(std::stod(row[c_d0]));
    if (q != "all") {
      s.quadrant_axis = q.back() - 'x';
      s.quadrant_sign = q.front() == '-' ? -1 : 1;
    }
    const Vec3 p1 = vec(row, c_p1), p2 = vec(row, c_p2);
    const WrapGeometry g = wrapSphere(p1, p2, s);
    INFO("quadrant " << q << " p1 " << p1.transpose() << " p2 " << p2.transpose());
    REQUIRE(g.wraps() == (row[c_wrapped] == "1"));
    double length = pathLength(p1, p2, g);
    if (g.wraps()) {
      ++wrapped;
      worst_tangent = std::max({worst_tangent, (g.t1 - vec(row, c_t1)).norm(),
                                (g.t2 - vec(row, c_t2)).norm()});
      // OpenSim 4.6 stores a route longer than half a circle with a negative arc.
      if (g.arc_length > kPi * s.dimensions[0]) {
        ++far_side;
        length -= 2 * g.arc_length;
      }
    }
    worst_length = std::max(worst_length, std::fabs(length - std::stod(row[c_len])));
  }
  REQUIRE(rows > 0);
  WARN("sphere vs OpenSim 4.6: " << rows << " rows, " << wrapped << " wrapped ("
                                 << far_side << " far-side, compared with OpenSim's negative arc); "
                                 << "worst |dlength| " << worst_length << " m, worst |dt| "
                                 << worst_tangent << " m");
  CHECK(worst_length < kOsimTol);
  CHECK(worst_tangent < kOsimTol);
}
