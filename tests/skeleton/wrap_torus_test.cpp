// Torus wrapping (lib/skeleton/wrap_torus.cpp): OpenSim 4.6 WrapTorus semantics (the ring
// point nearest the segment, then the local cylinder of the tube's radius tangent to the
// ring there). Closed forms where the local cylinder is exact (segments in a plane
// through the torus axis), and OpenSim 4.6 rows (validation/reference/
// opensim46_wrap_segments.csv).

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "skeleton/wrap_cylinder.h"
#include "skeleton/wrap_geometry.h"
#include "support/csv_table.h"
#include "support/test_support.h"

namespace {

using myospace::kPi;
using myospace::Vec3;
using myospace::WrapGeometry;
using myospace::WrapStatus;
using myospace::WrapSurface;

// Lengths of ~0.1 m computed two ways in double precision agree to ~1e-16 m; a margin of
// 1e-12 m leaves room for the trigonometry.
constexpr double kRoundoff = 1e-12;
constexpr double kTube = 0.01;  // m, d0: OpenSim's inner_radius, the tube's radius
constexpr double kRing = 0.05;  // m, d1: OpenSim's outer_radius, the tube centre line's radius

WrapSurface torus(int axis = -1, int sign = 0) {
  WrapSurface s;
  s.kind = WrapSurface::Kind::Torus;
  s.dimensions = Vec3(kTube, kRing, 0.0);
  s.quadrant_axis = axis;
  s.quadrant_sign = sign;
  return s;
}

double pathLength(const Vec3& p1, const Vec3& p2, const WrapGeometry& g) {
  return g.wraps() ? (g.t1 - p1).norm() + g.arc_length + (p2 - g.t2).norm() : (p2 - p1).norm();
}

/// (x, 0, z) in the meridian plane at azimuth phi.
Vec3 meridian(double phi, double x, double z) { return Vec3(x * std::cos(phi), x * std::sin(phi), z); }

/// The shortest 2-D wrap of a -> b round the circle of radius r centred at the origin
/// (points as (u, v)): tangent points at polar angle phi +- acos(r / rho), straight parts
/// sqrt(rho^2 - r^2), arc r times the angle between the tangent points.
struct CircleWrap {
  double t1u, t1v, t2u, t2v, length;
};

CircleWrap circleWrap(double au, double av, double bu, double bv, double r, bool inner_only) {
  CircleWrap best{};
  best.length = 1e300;
  for (double s : {1.0, -1.0}) {
    const double ra = std::hypot(au, av), rb = std::hypot(bu, bv);
    const double a1 = std::atan2(av, au) + s * std::acos(r / ra);
    const double a2 = std::atan2(bv, bu) - s * std::acos(r / rb);
    double swept = std::fmod(s * (a2 - a1), 2.0 * kPi);
    if (swept < 0) swept += 2.0 * kPi;
    const double length = std::sqrt(ra * ra - r * r) + r * swept + std::sqrt(rb * rb - r * r);
    const bool inner = std::cos(a1 + s * 0.5 * swept) < 0;  // the arc's middle at u < 0
    if (length < best.length && (inner || !inner_only))
      best = {r * std::cos(a1), r * std::sin(a1), r * std::cos(a2), r * std::sin(a2), length};
  }
  return best;
}

/// The 2-D wrap round the tube's cross-section in the meridian plane at phi: the circle
/// of radius kTube about (kRing, 0) in (x, z), the shorter way or the shorter way over
/// the side facing the axis (inner_only). Where the local cylinder is exact.
struct MeridianWrap {
  Vec3 t1, t2;
  double length;
};

MeridianWrap meridianWrap(double phi, double x1, double z1, double x2, double z2,
                          bool inner_only = false) {
  const CircleWrap w = circleWrap(x1 - kRing, z1, x2 - kRing, z2, kTube, inner_only);
  return {meridian(phi, kRing + w.t1u, w.t1v), meridian(phi, kRing + w.t2u, w.t2v), w.length};
}

}  // namespace

TEST_CASE("torus: a segment in a plane through the axis wraps round the tube's section",
          "[wrap][torus]") {
  // Crosses z = 0 at x = 0.045, 5 mm inside the tube's centre line: presses on the tube's
  // side facing the axis. In a meridian plane the nearest ring point is in that plane and
  // the local cylinder (axis tangent to the ring, perpendicular to the plane) is exact.
  for (double phi : {0.0, 1.1, -2.5}) {
    const Vec3 p1 = meridian(phi, 0.03, -0.05), p2 = meridian(phi, 0.06, 0.05);
    const WrapGeometry g = myospace::wrapTorus(p1, p2, torus());
    INFO("phi " << phi);
    REQUIRE(g.status == WrapStatus::Wrapped);  // OpenSim's torus never says "mandatory"
    const MeridianWrap w = meridianWrap(phi, 0.03, -0.05, 0.06, 0.05);
    CHECK((g.t1 - w.t1).norm() < kRoundoff);
    CHECK((g.t2 - w.t2).norm() < kRoundoff);
    CHECK(pathLength(p1, p2, g) == Approx(w.length).margin(kRoundoff));
    // d0 is the tube's radius, d1 the ring's: the tangent points are on the torus.
    const Vec3 centre = meridian(phi, kRing, 0.0);
    CHECK((g.t1 - centre).norm() == Approx(kTube).margin(kRoundoff));
    CHECK((g.t2 - centre).norm() == Approx(kTube).margin(kRoundoff));
    CHECK(g.t1.head<2>().norm() < kRing);  // on the side facing the axis
    // e1, e2: unit, along the straight parts, tangent to the tube's section.
    CHECK(g.e1.norm() == Approx(1.0).margin(kRoundoff));
    CHECK(g.e2.norm() == Approx(1.0).margin(kRoundoff));
    CHECK((g.e1 - (g.t1 - p1).normalized()).norm() < kRoundoff);
    CHECK(std::abs(g.e1.dot(g.t1 - centre)) < kRoundoff);
    CHECK(std::abs(g.e2.dot(g.t2 - centre)) < kRoundoff);
  }
}

TEST_CASE("torus: a segment parallel to the axis through the hole, across contact onset",
          "[wrap][torus]") {
  // Vertical line at distance rho0 from the axis: nearest ring point (kRing, 0, 0) in its
  // meridian plane; it touches the tube when rho0 = kRing - kTube.
  const auto segment = [](double eps, Vec3& p1, Vec3& p2) {
    const double rho0 = kRing - kTube * (1.0 + eps);
    p1 = Vec3(rho0, 0, -0.08);
    p2 = Vec3(rho0, 0, 0.12);
  };
  for (double eps : {-1e-2, -1e-4, -1e-6, -1e-8}) {
    Vec3 p1, p2;
    segment(eps, p1, p2);
    const WrapGeometry g = myospace::wrapTorus(p1, p2, torus());
    INFO("eps " << eps);
    REQUIRE(g.wraps());
    const MeridianWrap w = meridianWrap(0.0, p1.x(), p1.z(), p2.x(), p2.z());
    CHECK(pathLength(p1, p2, g) == Approx(w.length).margin(kRoundoff));
  }
  // Continuity at onset: the excess over the straight 0.2 m vanishes (~ eps^(3/2)) ...
  Vec3 p1, p2;
  segment(-1e-8, p1, p2);
  CHECK(pathLength(p1, p2, myospace::wrapTorus(p1, p2, torus())) - 0.2 < 1e-12);
  // ... and just clear of the tube there is no wrap.
  segment(1e-8, p1, p2);
  CHECK(myospace::wrapTorus(p1, p2, torus()).status == WrapStatus::NoWrap);
}

TEST_CASE("torus: no contact, quadrant, end point inside", "[wrap][torus]") {
  SECTION("through the middle of the hole") {
    CHECK(myospace::wrapTorus(Vec3(0.01, 0.005, -0.1), Vec3(0.01, 0.005, 0.1), torus()).status ==
          WrapStatus::NoWrap);
  }
  SECTION("outside the torus: OpenSim sends the path round the tube's inner side") {
    // Both ends lie on the local cylinder's forbidden (outer) side, so its quadrant rule
    // wraps the path over the allowed side facing the axis (OpenSim's rows agree).
    const Vec3 p1(0.08, 0, -0.1), p2(0.08, 0, 0.1);
    const WrapGeometry g = myospace::wrapTorus(p1, p2, torus());
    REQUIRE(g.status == WrapStatus::Wrapped);
    const MeridianWrap w = meridianWrap(0.0, 0.08, -0.1, 0.08, 0.1, true);
    CHECK((g.t1 - w.t1).norm() < kRoundoff);
    CHECK(pathLength(p1, p2, g) == Approx(w.length).margin(kRoundoff));
  }
  SECTION("the ring point must lie on the allowed side") {
    const Vec3 p1 = meridian(kPi, 0.03, -0.05), p2 = meridian(kPi, 0.06, 0.05);  // at x < 0
    CHECK(myospace::wrapTorus(p1, p2, torus(0, +1)).status == WrapStatus::NoWrap);
    CHECK(myospace::wrapTorus(p1, p2, torus(0, -1)).wraps());
    CHECK(myospace::wrapTorus(p1, p2, torus()).wraps());
    const MeridianWrap w = meridianWrap(kPi, 0.03, -0.05, 0.06, 0.05);
    CHECK(pathLength(p1, p2, myospace::wrapTorus(p1, p2, torus(0, -1))) ==
          Approx(w.length).margin(kRoundoff));
  }
  SECTION("an end point inside the tube: OpenSim's torus leaves the path straight") {
    // (its local cylinder says insideRadius; WrapTorus reports a wrap with no points)
    const WrapGeometry g = myospace::wrapTorus(Vec3(0.052, 0, 0.003), Vec3(0.01, 0, -0.1), torus());
    CHECK(g.status == WrapStatus::NoWrap);
  }
}

TEST_CASE("torus: the result turns with the segment about the axis", "[wrap][torus]") {
  // The ring-point problem depends only on invariants of rotation about z, so a general
  // (skew) segment and its rotated copy give the same length and rotated tangent points.
  const Vec3 p1(0.03, 0.01, -0.05), p2(0.05, -0.02, 0.05);
  const WrapGeometry g = myospace::wrapTorus(p1, p2, torus());
  REQUIRE(g.wraps());
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix();
  const WrapGeometry h = myospace::wrapTorus(rot * p1, rot * p2, torus());
  REQUIRE(h.wraps());
  CHECK(pathLength(rot * p1, rot * p2, h) == Approx(pathLength(p1, p2, g)).margin(kRoundoff));
  CHECK((h.t1 - rot * g.t1).norm() < kRoundoff);
  CHECK((h.t2 - rot * g.t2).norm() < kRoundoff);
}

TEST_CASE("torus: OpenSim 4.6 reference segments", "[wrap][torus]") {
  const std::string path = myospace::test::repoPath("validation/reference/opensim46_wrap_segments.csv");
  if (!myospace::test::fileExists(path)) {
    WARN("skipped: " << path << " absent");
    return;
  }
  const myospace::test::CsvTable table = myospace::test::readCsv(path);
  const auto col = [&](const char* name) { return table.column(name); };
  int rows = 0, wrapped = 0;
  double worst_length = 0, worst_tangent = 0;
  for (const auto& row : table.rows) {
    if (row[col("kind")] != "torus") continue;
    const auto num = [&](const char* name) { return std::stod(row[col(name)]); };
    const std::string quadrant = row[col("quadrant")];
    WrapSurface s;
    s.kind = WrapSurface::Kind::Torus;
    s.dimensions = Vec3(num("d0"), num("d1"), num("d2"));
    if (quadrant != "all") {
      s.quadrant_axis = quadrant[1] - 'x';
      s.quadrant_sign = quadrant[0] == '-' ? -1 : 1;
    }
    const Vec3 p1(num("p1x"), num("p1y"), num("p1z")), p2(num("p2x"), num("p2y"), num("p2z"));
    const WrapGeometry g = myospace::calcWrap(p1, p2, s);
    INFO("row " << rows << " quadrant " << quadrant);
    ++rows;
    REQUIRE(g.wraps() == (row[col("wrapped")] == "1"));
    worst_length = std::max(worst_length, std::abs(pathLength(p1, p2, g) - num("length")));
    if (g.wraps()) {
      ++wrapped;
      const Vec3 t1(num("t1x"), num("t1y"), num("t1z")), t2(num("t2x"), num("t2y"), num("t2z"));
      worst_tangent = std::max({worst_tangent, (g.t1 - t1).norm(), (g.t2 - t2).norm()});
    }
  }
  INFO("rows " << rows << " wrapped " << wrapped << " worst length error " << worst_length
               << " m, worst tangent point error " << worst_tangent << " m");
  CHECK(rows == 150);
  CHECK(wrapped > 0);
  // The file has 10 significant digits (<= 5e-11 m here). OpenSim's ring-point solver
  // stops at a relative step of 1e-4 (MINPACK xtol); ours repeats its trust-region steps,
  // so it stops on the same iterate and only the file's rounding remains.
  CHECK(worst_length < 1e-9);
  CHECK(worst_tangent < 1e-9);
}
