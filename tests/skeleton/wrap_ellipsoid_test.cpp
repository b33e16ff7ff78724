/// @file wrap_ellipsoid_test.cpp
/// Tests of wrapEllipsoid (wrap_ellipsoid.cpp, OpenSim 4.6 WrapEllipsoid semantics):
/// the sphere as a degenerate ellipsoid against the great-circle closed form, the
/// discretised arc against its chord-sum closed form, tangency and surface residuals
/// bounded by OpenSim's solver tolerance, the quadrant, no contact, an end point inside,
/// continuity at contact onset, and the OpenSim 4.6 reference rows when present.

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "skeleton/wrap_geometry.h"
#include "support/csv_table.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// OpenSim's stopping rule for the tangent points: sum of squared residuals (plane, surface,
// tangent plane through t, tangent plane through p) < 1e-8 in coordinates scaled by
// k = 3 / (a + b + c); so each residual is below 1e-4 and any two sum to <= sqrt(2) 1e-4.
constexpr double kResidual = 1e-4;
constexpr double kSegment = 0.001;  // m, OpenSim's desired arc chord length

WrapSurface ellipsoid(double a, double b, double c, WrapMethod method = WrapMethod::Hybrid,
                      int axis = -1, int sign = 0) {
  WrapSurface s;
  s.kind = WrapSurface::Kind::Ellipsoid;
  s.dimensions = Vec3(a, b, c);
  s.method = method;
  s.quadrant_axis = axis;
  s.quadrant_sign = sign;
  return s;
}

double pathLength(const Vec3& p1, const Vec3& p2, const WrapGeometry& g) {
  return (g.t1 - p1).norm() + g.arc_length + (p2 - g.t2).norm();
}

/// Great-circle wrap of a sphere of radius r about the origin, on the side the segment
/// passes (the plane of the centre, p1 and p2): tangent points and arc angle.
struct SphereWrap {
  Vec3 t1, t2;
  double angle = 0;  // rad, arc t1 -> t2
  double length = 0;
};

SphereWrap sphereWrap(const Vec3& p1, const Vec3& p2, double r) {
  const Vec3 n = p1.cross(p2).normalized();
  const Vec3 u = p1.normalized(), v = n.cross(u);
  const double ang_p2 = std::atan2(p2.dot(v), p2.dot(u));  // angle of p2 from p1, (0, pi)
  const double a1 = std::acos(r / p1.norm());              // tangent point angle from p1
  const double a2 = ang_p2 - std::acos(r / p2.norm());     // ... and from p2
  SphereWrap w;
  w.t1 = r * (std::cos(a1) * u + std::sin(a1) * v);
  w.t2 = r * (std::cos(a2) * u + std::sin(a2) * v);
  w.angle = a2 - a1;
  w.length = (w.t1 - p1).norm() + r * w.angle + (p2 - w.t2).norm();
  return w;
}

/// OpenSim's arc polyline on a circle of radius r through the centre: N = floor(chord /
/// 1 mm) equal-angle chords of the angle `angle`: 2 N r sin(angle / 2N).  Below 1 mm the chord.
double chordSum(double r, double angle, double chord) {
  if (chord < kSegment) return chord;
  const int n = std::min(static_cast<int>(chord / kSegment), 499);
  return 2.0 * n * r * std::sin(angle / (2.0 * n));
}

/// Bound on the tangent-point error of a sphere from the residual bound (see kResidual),
/// m: along the circle r * |d angle| with |d angle| <= sqrt(2) 1e-4 r / (2 |p - t|) (the
/// two tangent-plane residuals differ by grad . (p - t), whose angle derivative is
/// 2 |p - t| / r in scaled units); across, the surface residual (r / 2) 1e-4 and the plane
/// residual 1e-4 / k = 1e-4 r.
double sphereTangentBound(double r, double dist_p_t) {
  return r * kResidual * (std::sqrt(2.0) / 2.0 * r / dist_p_t + 0.5 + 1.0);
}

Vec3 ellipsoidNormal(const Vec3& x, const Vec3& radii) {
  return x.cwiseQuotient(radii.cwiseProduct(radii));
}

}  // namespace

TEST_CASE("wrapEllipsoid: a sphere wraps on the great circle, all methods", "[wrap][ellipsoid]") {
  const double r = 0.03;
  const Vec3 p1s[] = {Vec3(-0.05, 0.01, 0.002), Vec3(-0.045, -0.02, 0.015), Vec3(0.01, 0.06, -0.02)};
  const Vec3 p2s[] = {Vec3(0.05, 0.012, -0.003), Vec3(0.05, 0.004, -0.01), Vec3(-0.01, -0.055, 0.01)};
  for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
    for (int i = 0; i < 3; ++i) {
      const Vec3 p1 = p1s[i], p2 = p2s[i];
      const WrapGeometry g = wrapEllipsoid(p1, p2, ellipsoid(r, r, r, method));
      const SphereWrap exact = sphereWrap(p1, p2, r);
      INFO("method " << int(method) << " case " << i);
      REQUIRE(g.status == WrapStatus::MandatoryWrap);  // the segment crosses the sphere
      CHECK((g.t1 - exact.t1).norm() < sphereTangentBound(r, (p1 - exact.t1).norm()));
      CHECK((g.t2 - exact.t2).norm() < sphereTangentBound(r, (p2 - exact.t2).norm()));
      // Length: the exact geodesic minus the discretisation's deficit
      //   r theta - 2 N r sin(theta / 2N), in [0, r theta^3 / (24 N^2)] (sin x >= x - x^3/6).
      // The tangent-point errors enter only at second order (the length is stationary
      // in them) plus the radial residual times the chord angle: <= 1e-8 m here.
      const double chord = (exact.t1 - exact.t2).norm();
      const int n = static_cast<int>(chord / kSegment);
      const double deficit = r * exact.angle - chordSum(r, exact.angle, chord);
      CHECK(deficit >= 0.0);
      CHECK(deficit <= r * std::pow(exact.angle, 3) / (24.0 * n * n));
      CHECK(pathLength(p1, p2, g) == Approx(exact.length - deficit).margin(1e-8));
      // Given its own tangent points, the arc is exactly the chord sum over their angle
      // (plane through the centre: equal angle steps on the circle); rounding only.
      const double angle = std::acos(g.t1.normalized().dot(g.t2.normalized()));
      CHECK(g.arc_length == Approx(chordSum(r, angle, (g.t1 - g.t2).norm())).margin(1e-12));
    }
  }
}

TEST_CASE("wrapEllipsoid: tangent points lie on the surface with tangent straight parts",
          "[wrap][ellipsoid]") {
  const Vec3 radii(0.03, 0.02, 0.045);
  const double k = 3.0 / radii.sum();  // OpenSim's scaling
  const Vec3 p1s[] = {Vec3(-0.06, 0.005, 0.01), Vec3(0.01, -0.05, 0.03), Vec3(-0.04, 0.03, -0.05)};
  const Vec3 p2s[] = {Vec3(0.05, 0.01, -0.02), Vec3(-0.005, 0.045, -0.02), Vec3(0.035, -0.01, 0.06)};
  for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
    for (int i = 0; i < 3; ++i) {
      const Vec3 p1 = p1s[i], p2 = p2s[i];
      const WrapGeometry g = wrapEllipsoid(p1, p2, ellipsoid(radii[0], radii[1], radii[2], method));
      INFO("method " << int(method) << " case " << i);
      REQUIRE(g.wraps());
      CHECK(g.e1.norm() == Approx(1.0).margin(1e-15));
      CHECK(g.e2.norm() == Approx(1.0).margin(1e-15));
      // on the surface: the surface residual |(t/a)^2 + ... - 1| < 1e-4
      CHECK(std::fabs(g.t1.cwiseQuotient(radii).squaredNorm() - 1.0) < kResidual);
      CHECK(std::fabs(g.t2.cwiseQuotient(radii).squaredNorm() - 1.0) < kResidual);
      // tangent: in scaled units grad . (p - t) is the difference of the two tangent-
      // plane residuals (<= sqrt(2) 1e-4), grad = 2 t / a^2; so for the unit normal
      //   |n . e| <= sqrt(2) 1e-4 / (|grad| |p - t|)   (scaled |grad| = 2|t/a^2| / k,
      //   scaled |p - t| = k |p - t|: the k cancel).
      const Vec3 n1 = ellipsoidNormal(g.t1, radii), n2 = ellipsoidNormal(g.t2, radii);
      const double bound1 = std::sqrt(2.0) * kResidual / (2.0 * n1.norm() * (p1 - g.t1).norm());
      const double bound2 = std::sqrt(2.0) * kResidual / (2.0 * n2.norm() * (p2 - g.t2).norm());
      CHECK(std::fabs(n1.normalized().dot(g.e1)) < bound1);
      CHECK(std::fabs(n2.normalized().dot(g.e2)) < bound2);
      // p1, p2, t1, t2 coplanar (the wrap plane) to the plane residual 1e-4 / k each
      const Vec3 normal = (p2 - p1).cross(g.t1 - p1).normalized();
      CHECK(std::fabs(normal.dot(g.t2 - p1)) < 2.0 * kResidual / k);
      // the arc is at least the chord between the tangent points
      CHECK(g.arc_length >= (g.t1 - g.t2).norm());
    }
  }
}

TEST_CASE("wrapEllipsoid: arc of a general ellipsoid matches an independent fine arc",
          "[wrap][ellipsoid]") {
  // The exact arc on the wrap plane's ellipse between the tangent points, integrated
  // with 200000 chords (error ~ 1e-12 m), bounds OpenSim's coarse chord sum from above:
  //   0 <= exact - coarse <= sum of kappa^2 l^3 / 24 <= kappa_max^2 l_max^2 arc / 24,
  // kappa_max = a_max / b_min^2 (curvature bound of an ellipsoid's plane sections),
  // l_max <= 2 mm (N = floor(chord / 1 mm) rays for an arc a few times the chord).
  const Vec3 radii(0.03, 0.02, 0.045);
  const Vec3 p1(-0.06, 0.005, 0.01), p2(0.05, 0.01, -0.02);
  const WrapGeometry g = wrapEllipsoid(p1, p2, ellipsoid(radii[0], radii[1], radii[2]));
  REQUIRE(g.wraps());
  // the plane through p1, p2 and t1; the arc: the section from t1 to t2 the short way
  const Vec3 normal = (p2 - p1).cross(g.t1 - p1).normalized();
  const Vec3 origin = normal.dot(g.t1) * normal;  // foot of the centre on the plane
  const Vec3 e_u = (g.t1 - origin).normalized();  // in-plane axes, e_u toward t1
  const Vec3 e_v = normal.cross(e_u);
  auto sectionPoint = [&](double phi) {
    // ray from the foot in direction phi, meeting the ellipsoid
    const Vec3 dir = std::cos(phi) * e_u + std::sin(phi) * e_v;
    const Vec3 f1 = dir.cwiseQuotient(radii), f2 = origin.cwiseQuotient(radii);
    const double qa = f1.squaredNorm(), qb = 2 * f1.dot(f2), qc = f2.squaredNorm() - 1;
    return Vec3(origin + (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa) * dir);
  };
  auto angleOf = [&](const Vec3& x) {
    const Vec3 d = x - origin;
    return std::atan2(d.dot(e_v), d.dot(e_u));
  };
  const double phi1 = angleOf(g.t1);
  double phi2 = angleOf(g.t2);
  if (phi2 - phi1 > kPi) phi2 -= 2 * kPi;
  if (phi2 - phi1 < -kPi) phi2 += 2 * kPi;
  const int fine = 200000;
  double exact = 0;
  Vec3 prev = g.t1;
  for (int i = 1; i <= fine; ++i) {
    const Vec3 x = i == fine ? g.t2 : sectionPoint(phi1 + (phi2 - phi1) * i / fine);
    exact += (x - prev).norm();
    prev = x;
  }
  const double kappa = radii.maxCoeff() / (radii.minCoeff() * radii.minCoeff());
  const double l_max = 2.0 * kSegment;
  CHECK(exact - g.arc_length >= -1e-9);  // tangent-point offsets from the section: < 1e-9
  CHECK(exact - g.arc_length <= kappa * kappa * l_max * l_max * exact / 24.0);
}

TEST_CASE("wrapEllipsoid: the quadrant chooses the side, never whether to wrap",
          "[wrap][ellipsoid]") {
  // OpenSim wraps an ellipsoid exactly when the segment crosses it; a quadrant mirrors the
  // side the path goes over.  Segment crossing below the centre (y < 0), in z = 0.
  const double a = 0.03, b = 0.02, c = 0.04;
  const Vec3 p1(-0.06, -0.008, 0.0), p2(0.06, -0.006, 0.0);
  for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
    INFO("method " << int(method));
    const WrapGeometry all = wrapEllipsoid(p1, p2, ellipsoid(a, b, c, method));
    const WrapGeometry minus = wrapEllipsoid(p1, p2, ellipsoid(a, b, c, method, 1, -1));
    const WrapGeometry plus = wrapEllipsoid(p1, p2, ellipsoid(a, b, c, method, 1, +1));
    REQUIRE(all.wraps());
    REQUIRE(minus.wraps());
    REQUIRE(plus.wraps());
    // free: the short way, under the centre; -y allowed: the same path (no mirroring)
    CHECK(all.t1.y() < 0.0);
    CHECK(all.t2.y() < 0.0);
    CHECK((minus.t1 - all.t1).norm() == 0.0);
    CHECK(minus.arc_length == all.arc_length);
    // +y: over the top; the tangent points from points just below the centre plane to
    // the upper half lie above it, and the path is longer
    CHECK(plus.t1.y() > 0.0);
    CHECK(plus.t2.y() > 0.0);
    CHECK(pathLength(p1, p2, plus) > pathLength(p1, p2, all));
    // mirror symmetry y -> -y: the mirrored segment with the mirrored quadrant gives the
    // mirrored path (the algorithm has no y-preference); equal to rounding
    const Vec3 flip(1, -1, 1);
    const Vec3 q1 = p1.cwiseProduct(flip), q2 = p2.cwiseProduct(flip);
    const WrapGeometry mirrored = wrapEllipsoid(q1, q2, ellipsoid(a, b, c, method, 1, -1));
    REQUIRE(mirrored.wraps());
    CHECK((mirrored.t1.cwiseProduct(flip) - plus.t1).norm() < 1e-12);
    CHECK(mirrored.arc_length == Approx(plus.arc_length).margin(1e-12));
  }
}

TEST_CASE("wrapEllipsoid: far-side arc of a quadrant is the chord sum of 2 pi - angle",
          "[wrap][ellipsoid]") {
  // A segment nearly through the centre with a +y quadrant: the near arc between the
  // tangent points would turn back, so OpenSim goes the far way round.  In z = 0 on a
  // sphere the plane holds the centre: the arc is 2 N r sin((2 pi - angle) / 2N).
  const double r = 0.03;
  const Vec3 p1(-0.0365, -0.0101, 0.0), p2(0.0150, -0.0401, 0.0);
  const WrapGeometry g = wrapEllipsoid(p1, p2, ellipsoid(r, r, r, WrapMethod::Midpoint, 1, +1));
  REQUIRE(g.wraps());
  const double angle = std::acos(g.t1.normalized().dot(g.t2.normalized()));
  const double chord = (g.t1 - g.t2).norm();
  CHECK(g.arc_length > kPi * r);  // more than half the great circle
  CHECK(g.arc_length == Approx(chordSum(r, 2 * kPi - angle, chord)).margin(1e-12));
}

TEST_CASE("wrapEllipsoid: a segment that misses does not wrap", "[wrap][ellipsoid]") {
  const WrapSurface s = ellipsoid(0.03, 0.02, 0.04);
  // passes above the ellipsoid (y = 0.025 > b)
  CHECK(wrapEllipsoid(Vec3(-0.06, 0.025, 0), Vec3(0.06, 0.025, 0), s).status == WrapStatus::NoWrap);
  // the line crosses it but the segment stops before it
  CHECK(wrapEllipsoid(Vec3(-0.09, 0.0, 0.001), Vec3(-0.04, 0.0, 0.001), s).status ==
        WrapStatus::NoWrap);
  // end points seen from the centre in the same direction (OpenSim's collinear test)
  CHECK(wrapEllipsoid(Vec3(0.05, 0.0, 0.0), Vec3(0.08, 0.0, 0.0), s).status == WrapStatus::NoWrap);
  // a quadrant does not create a wrap
  CHECK(wrapEllipsoid(Vec3(-0.06, 0.025, 0), Vec3(0.06, 0.025, 0), ellipsoid(0.03, 0.02, 0.04,
                      WrapMethod::Hybrid, 1, -1)).status == WrapStatus::NoWrap);
}

TEST_CASE("wrapEllipsoid: an end point inside is InsideRadius", "[wrap][ellipsoid]") {
  const WrapSurface s = ellipsoid(0.03, 0.02, 0.04);
  CHECK(wrapEllipsoid(Vec3(0.01, 0.005, 0.0), Vec3(0.06, 0.0, 0.0), s).status ==
        WrapStatus::InsideRadius);
  CHECK(wrapEllipsoid(Vec3(-0.06, 0.0, 0.0), Vec3(0.0, 0.0, 0.039), s).status ==
        WrapStatus::InsideRadius);
  // OpenSim's tolerance: (x/a)^2 + ... - 1 >= -1e-4 counts as outside.  A point at
  // 0.99999 of the radius (function -2e-5) is outside: the segment to a point across wraps.
  const Vec3 near_surface(0.0, 0.0, 0.04 * 0.99999);
  CHECK(wrapEllipsoid(near_surface, Vec3(0.0, 0.0, -0.06), s).status != WrapStatus::InsideRadius);
  CHECK(wrapEllipsoid(Vec3(0, 0, 0.04 * 0.9999), Vec3(0.0, 0.001, -0.06), s).status ==
        WrapStatus::InsideRadius);  // function -2e-4
}

TEST_CASE("wrapEllipsoid: the length is continuous at contact onset", "[wrap][ellipsoid]") {
  // Lower a segment (in z ~ 0, along x) onto the top of the ellipsoid (y = b) to depth h.
  // Above the top: NoWrap, the straight length.  At depth h the wrapped path rises at most
  // h above the straight line, so the ideal excess is <= h^2 (1/l1 + 1/l2) (l1, l2 the
  // distances to the ends, >= 0.05 m).  OpenSim's tangent points carry its solver residual
  // delta = 1e-4 / k (k = 3 / (a + b + c)), which enters the length through the surface's
  // slope across the cut chord, <= sqrt(2 h / rho) (rho = a^2 / b the top's radius of
  // curvature), at both ends: excess <= h^2 (1/l1 + 1/l2) + 2 delta sqrt(2 h / rho).
  // So the excess -> 0 as h -> 0: the length is continuous at onset.
  const double a = 0.03, b = 0.02, c = 0.04;
  const double delta = 1e-4 * (a + b + c) / 3.0, rho = a * a / b;
  for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
    INFO("method " << int(method));
    const WrapSurface s = ellipsoid(a, b, c, method);
    // z offsets of +-1e-4 m lower the section's top by b (1e-4/c)^2 / 2 < 1e-7 m at the
    // ends and ~1e-9 m near x = 0, below every depth used
    auto segment = [&](double h, Vec3& p1, Vec3& p2) {
      p1 = Vec3(-0.06, b - h, 1e-4);
      p2 = Vec3(0.05, b - h, -1e-4);
    };
    Vec3 p1, p2;
    segment(-1e-6, p1, p2);  // 1 micrometre above the top
    CHECK(wrapEllipsoid(p1, p2, s).status == WrapStatus::NoWrap);
    for (double h : {1e-4, 1e-5, 1e-6}) {
      segment(h, p1, p2);
      const WrapGeometry g = wrapEllipsoid(p1, p2, s);
      INFO("depth " << h);
      REQUIRE(g.wraps());
      const double excess = pathLength(p1, p2, g) - (p2 - p1).norm();
      const double bound = h * h * (1.0 / 0.05 + 1.0 / 0.05) + 2.0 * delta * std::sqrt(2.0 * h / rho);
      CHECK(excess > -bound);
      CHECK(excess < bound);
    }
  }
}

TEST_CASE("wrapEllipsoid: matches the OpenSim 4.6 reference rows", "[wrap][ellipsoid]") {
  const std::string path = test::repoPath("validation/reference/opensim46_wrap_segments.csv");
  if (!test::fileExists(path)) {
    WARN("SKIPPED: OpenSim reference not found: " << path);
    return;
  }
  const test::CsvTable table = test::readCsv(path);
  auto col = [&](const char* name) { return table.column(name); };
  const int kind = col("kind"), method = col("method"), quadrant = col("quadrant");
  REQUIRE(kind >= 0);
  int compared = 0, osim_nan = 0;
  double worst_length = 0, worst_point = 0;
  for (const auto& row : table.rows) {
    if (row[kind] != "ellipsoid") continue;
    auto num = [&](const char* name) { return std::stod(row[col(name)]); };
    WrapSurface s = ellipsoid(num("d0"), num("d1"), num("d2"));
    const std::string m = row[method];
    s.method = m == "midpoint" ? WrapMethod::Midpoint : m == "axial" ? WrapMethod::Axial
                                                                     : WrapMethod::Hybrid;
    const std::string q = row[quadrant];
    if (q.size() == 2 && (q[0] == '+' || q[0] == '-') && q[1] >= 'x' && q[1] <= 'z') {
      s.quadrant_sign = q[0] == '+' ? 1 : -1;
      s.quadrant_axis = q[1] - 'x';
    }
    const Vec3 p1(num("p1x"), num("p1y"), num("p1z")), p2(num("p2x"), num("p2y"), num("p2z"));
    const WrapGeometry g = wrapEllipsoid(p1, p2, s);
    INFO("row " << compared << " method " << m << " quadrant " << q);
    const bool wrapped = num("wrapped") != 0.0;
    CHECK(g.wraps() == wrapped);
    const double length = g.wraps() ? pathLength(p1, p2, g) : (p2 - p1).norm();
    const double osim_length = num("length");
    if (wrapped && g.wraps()) {
      // Same algorithm and iterates: rounding differences only; 1e-9 m
      const Vec3 t1(num("t1x"), num("t1y"), num("t1z")), t2(num("t2x"), num("t2y"), num("t2z"));
      CHECK((g.t1 - t1).norm() < 1e-9);
      CHECK((g.t2 - t2).norm() < 1e-9);
      worst_point = std::fmax(worst_point, std::fmax((g.t1 - t1).norm(), (g.t2 - t2).norm()));
    }
    if (std::isnan(osim_length)) {
      // OpenSim's far-side arc casts rays from a point outside the ellipsoid that miss
      // it (sqrt of a negative): NaN.  We clamp that discriminant to 0 and stay finite.
      CHECK(std::isfinite(length));
      ++osim_nan;
      ++compared;
      continue;
    }
    // 10 significant digits in the file (<= 5e-11 m here) plus rounding: 1e-9 m
    CHECK(length == Approx(osim_length).margin(1e-9));
    worst_length = std::fmax(worst_length, std::fabs(length - osim_length));
    ++compared;
  }
  CHECK(compared == 454);  // the file's ellipsoid rows (hybrid 154, midpoint 150, axial 150)
  WARN("ellipsoid rows compared: " << compared << " (" << osim_nan << " with OpenSim length NaN)"
                                   << ", worst length error " << worst_length
                                   << " m, worst tangent point error " << worst_point << " m");
}
