// Cylinder wrapping (lib/skeleton/wrap_cylinder.cpp) against closed forms (2-D circle
// tangents, the unrolled helix) and against OpenSim 4.6 (validation/reference/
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

// Quantities of order 1 computed two ways in double precision agree to a few ulps.
constexpr double kRoundoff = 1e-12;

WrapSurface cylinder(double radius, double length, int axis = -1, int sign = 0) {
  WrapSurface s;
  s.kind = WrapSurface::Kind::Cylinder;
  s.dimensions = Vec3(radius, length, 0.0);
  s.quadrant_axis = axis;
  s.quadrant_sign = sign;
  return s;
}

double pathLength(const Vec3& p1, const Vec3& p2, const WrapGeometry& g) {
  return g.wraps() ? (g.t1 - p1).norm() + g.arc_length + (p2 - g.t2).norm() : (p2 - p1).norm();
}

/// The 2-D wrap of p1 -> p2 (projected on z = 0) round a circle of radius r centred at the
/// origin, going round counter-clockwise from p1 (ccw) or clockwise: the tangent point of
/// p at polar angle phi and distance rho lies at phi +- acos(r / rho); the straight parts
/// have length sqrt(rho^2 - r^2) and the arc r times the angle swept between them.
struct CircleWrap {
  Vec3 t1, t2;  // z = 0
  double angle, length;
};

CircleWrap circleWrap(const Vec3& p1, const Vec3& p2, double r, bool ccw) {
  const double rho1 = std::hypot(p1.x(), p1.y()), rho2 = std::hypot(p2.x(), p2.y());
  const double phi1 = std::atan2(p1.y(), p1.x()), phi2 = std::atan2(p2.y(), p2.x());
  const double s = ccw ? 1.0 : -1.0;
  const double a1 = phi1 + s * std::acos(r / rho1), a2 = phi2 - s * std::acos(r / rho2);
  double swept = std::fmod(s * (a2 - a1), 2.0 * kPi);
  if (swept < 0) swept += 2.0 * kPi;
  CircleWrap w;
  w.t1 = Vec3(r * std::cos(a1), r * std::sin(a1), 0.0);
  w.t2 = Vec3(r * std::cos(a2), r * std::sin(a2), 0.0);
  w.angle = swept;
  w.length = std::sqrt(rho1 * rho1 - r * r) + r * swept + std::sqrt(rho2 * rho2 - r * r);
  return w;
}

/// The shorter of the two ways round.
CircleWrap shortCircleWrap(const Vec3& p1, const Vec3& p2, double r) {
  const CircleWrap a = circleWrap(p1, p2, r, true), b = circleWrap(p1, p2, r, false);
  return a.length < b.length ? a : b;
}

Vec3 horizontal(const Vec3& v) { return Vec3(v.x(), v.y(), 0.0); }

/// Polar angle (from +z) of a direction.
double polar(const Vec3& v) { return std::acos(v.z() / v.norm()); }

void checkEndDirections(const Vec3& p1, const Vec3& p2, const WrapGeometry& g) {
  CHECK(g.e1.norm() == Approx(1.0).margin(kRoundoff));
  CHECK(g.e2.norm() == Approx(1.0).margin(kRoundoff));
  CHECK((g.e1 - (g.t1 - p1).normalized()).norm() < kRoundoff);
  CHECK((g.e2 - (p2 - g.t2).normalized()).norm() < kRoundoff);
  // A line tangent to the cylinder is perpendicular to the radius at its tangent point.
  CHECK(std::abs(horizontal(g.t1).dot(g.e1)) < kRoundoff);
  CHECK(std::abs(horizontal(g.t2).dot(g.e2)) < kRoundoff);
}

}  // namespace

TEST_CASE("cylinder: points in a plane normal to the axis wrap as 2-D circle tangents",
          "[wrap][cylinder]") {
  const double r = 1.0;
  const WrapSurface surface = cylinder(r, 10.0);
  struct Case { Vec3 p1, p2; };
  const Case cases[] = {{Vec3(-2, 0.5, 0.3), Vec3(2, 0.5, 0.3)},
                        {Vec3(-1.7, -0.4, 0.1), Vec3(1.3, 0.9, 0.1)},
                        {Vec3(0.2, -3.0, -2.0), Vec3(-0.9, 2.5, -2.0)}};
  for (const Case& c : cases) {
    const WrapGeometry g = myospace::wrapCylinder(c.p1, c.p2, surface);
    REQUIRE(g.status == WrapStatus::MandatoryWrap);  // the segments cross the cylinder
    const CircleWrap w = shortCircleWrap(c.p1, c.p2, r);
    const Vec3 lift(0, 0, c.p1.z());
    CHECK((g.t1 - (w.t1 + lift)).norm() < kRoundoff);
    CHECK((g.t2 - (w.t2 + lift)).norm() < kRoundoff);
    CHECK(g.arc_length == Approx(r * w.angle).margin(kRoundoff));  // arc = r * angle
    // |p - t| = sqrt(|p|^2 - r^2) (|p| measured from the axis).
    CHECK((g.t1 - c.p1).norm() == Approx(std::sqrt(horizontal(c.p1).squaredNorm() - r * r)).margin(kRoundoff));
    CHECK(pathLength(c.p1, c.p2, g) == Approx(w.length).margin(kRoundoff));
    checkEndDirections(c.p1, c.p2, g);
  }
}

TEST_CASE("cylinder: points at different heights follow OpenSim's helix", "[wrap][cylinder]") {
  const double r = 1.0;
  const WrapSurface surface = cylinder(r, 10.0);
  // Symmetric about the y axis: OpenSim's apex (the cylinder point at the height of the
  // segment point dividing it in the ratio of the end points' distances from the axis, on
  // the segment's side) is (0, r, 0).
  const Vec3 p1(-2, 0.5, -1), p2(2, 0.5, 1), apex(0, r, 0);
  const WrapGeometry g = myospace::wrapCylinder(p1, p2, surface);
  REQUIRE(g.status == WrapStatus::MandatoryWrap);
  const CircleWrap w = shortCircleWrap(p1, p2, r);
  // The tangent points slide only along the generators: same x, y as in 2-D.
  CHECK((horizontal(g.t1) - w.t1).norm() < kRoundoff);
  CHECK((horizontal(g.t2) - w.t2).norm() < kRoundoff);
  // ... onto the plane through p1, p2 and the apex.
  const Vec3 n = (p1 - apex).cross(p2 - apex).normalized();
  CHECK(std::abs(n.dot(g.t1 - p1)) < kRoundoff);
  CHECK(std::abs(n.dot(g.t2 - p1)) < kRoundoff);
  CHECK(g.t1.z() == Approx(-g.t2.z()).margin(kRoundoff));  // the symmetry
  // The arc is the unrolled helix: hypotenuse of r * angle and the rise.
  const double rise = g.t2.z() - g.t1.z();
  CHECK(g.arc_length == Approx(std::hypot(r * w.angle, rise)).margin(kRoundoff));
  checkEndDirections(p1, p2, g);
  // OpenSim's path is not the geodesic (a straight line on the unrolled cylinder, length
  // hypot(2-D length, total rise)) but is close to it: measured excess 2.1e-5 m here.
  const double geodesic = std::hypot(w.length, p2.z() - p1.z());
  CHECK(pathLength(p1, p2, g) >= geodesic - kRoundoff);
  CHECK(pathLength(p1, p2, g) - geodesic < 1e-4);
}

TEST_CASE("cylinder: OpenSim's tangent refinement makes the straight parts meet the helix",
          "[wrap][cylinder]") {
  const double r = 0.02;
  const WrapSurface surface = cylinder(r, 0.2);
  const Vec3 p1(-0.04, 0.01, -0.02), p2(0.03, 0.005, 0.03);
  const WrapGeometry plain = myospace::wrapCylinderRefined(p1, p2, surface, false);
  const WrapGeometry refined = myospace::wrapCylinderRefined(p1, p2, surface, true);
  REQUIRE(plain.wraps());
  REQUIRE(refined.wraps());
  // Refinement moves the tangent points along their generators only.
  CHECK((horizontal(refined.t1) - horizontal(plain.t1)).norm() < kRoundoff);
  CHECK((horizontal(refined.t2) - horizontal(plain.t2)).norm() < kRoundoff);
  // Helix tangent's polar angle: atan2(horizontal run, rise) of the unrolled helix.
  const auto helixPolar = [r](const WrapGeometry& g) {
    const double turn = std::sqrt(g.arc_length * g.arc_length - std::pow(g.t2.z() - g.t1.z(), 2));
    return std::atan2(turn, g.t2.z() - g.t1.z());
  };
  // OpenSim stops when p -> t and t -> (first helix sample, 2 mm on) differ by at most
  // 0.1 degree in polar angle; the chord of a 2 mm helix step differs from its tangent by
  // (step / r)^2 / 24 relative, < 1e-3 degree here.
  const double stop = 0.1 * kPi / 180.0, chord = 1e-3 * kPi / 180.0;
  CHECK(std::abs(polar(refined.e1) - helixPolar(refined)) < stop + chord);
  CHECK(std::abs(polar(refined.e2) - helixPolar(refined)) < stop + chord);
  // Without it (OpenSim's single-wrap-object path), the straight parts kink against the helix.
  CHECK(std::abs(polar(plain.e1) - helixPolar(plain)) > stop);
  // Both lie above the geodesic; refinement shortens the path towards it.
  const CircleWrap w = shortCircleWrap(p1, p2, r);
  const double geodesic = std::hypot(w.length, p2.z() - p1.z());
  CHECK(pathLength(p1, p2, refined) < pathLength(p1, p2, plain));
  CHECK(pathLength(p1, p2, refined) >= geodesic - kRoundoff);
}

TEST_CASE("cylinder: quadrant rules", "[wrap][cylinder]") {
  const double r = 1.0;
  const Vec3 p1(-2, 0.5, 0), p2(2, 0.5, 0);  // crosses the cylinder on its +y side
  SECTION("allowed side: the wrap of the unconstrained cylinder, mandatory") {
    const WrapGeometry g = myospace::wrapCylinder(p1, p2, cylinder(r, 10, 1, +1));
    REQUIRE(g.status == WrapStatus::MandatoryWrap);
    const CircleWrap w = circleWrap(p1, p2, r, false);  // clockwise from p1: over +y
    CHECK((g.t1 - w.t1).norm() < kRoundoff);
    CHECK(pathLength(p1, p2, g) == Approx(w.length).margin(kRoundoff));
  }
  SECTION("-y with both ends on +y: OpenSim sends the path round the -y side") {
    const WrapGeometry g = myospace::wrapCylinder(p1, p2, cylinder(r, 10, 1, -1));
    REQUIRE(g.status == WrapStatus::Wrapped);
    const CircleWrap w = circleWrap(p1, p2, r, true);  // counter-clockwise: under -y
    CHECK(g.t1.y() < 0);
    CHECK((g.t1 - w.t1).norm() < kRoundoff);
    CHECK((g.t2 - w.t2).norm() < kRoundoff);
    CHECK(pathLength(p1, p2, g) == Approx(w.length).margin(kRoundoff));
    checkEndDirections(p1, p2, g);
  }
  SECTION("a segment clear of the cylinder on the allowed side does not wrap") {
    const Vec3 a(2, 2, 0), b(2, -2, 0);
    CHECK(myospace::wrapCylinder(a, b, cylinder(r, 10, 0, +1)).status == WrapStatus::NoWrap);
    CHECK(myospace::wrapCylinder(a, b, cylinder(r, 10)).status == WrapStatus::NoWrap);
  }
  SECTION("ends on both sides, segment clear on the forbidden side: round the allowed side") {
    const Vec3 a(0.5, 1.8, 0), b(-2.5, -0.2, 0);  // passes the axis at x = -0.68, 1.22 away
    const WrapGeometry g = myospace::wrapCylinder(a, b, cylinder(r, 10, 0, +1));
    REQUIRE(g.status == WrapStatus::Wrapped);
    const CircleWrap w = circleWrap(a, b, r, false);  // clockwise from a: round +x
    CHECK((g.t1 - w.t1).norm() < kRoundoff);
    CHECK((g.t2 - w.t2).norm() < kRoundoff);
    CHECK(pathLength(a, b, g) == Approx(w.length).margin(kRoundoff));
    // The same segment with -x allowed: it already passes on the allowed side, clear.
    CHECK(myospace::wrapCylinder(a, b, cylinder(r, 10, 0, -1)).status == WrapStatus::NoWrap);
  }
  SECTION("long wrap (more than half round): OpenSim's 2 pi - angle, in both directions") {
    // Ends just off the forbidden -x side, wrapped round +x: 4.53 rad of arc.
    const Vec3 a(-1.2, 0.3, 0), b(-1.2, -0.3, 0);
    const WrapGeometry g = myospace::wrapCylinder(a, b, cylinder(r, 10, 0, +1));
    REQUIRE(g.status == WrapStatus::Wrapped);
    const CircleWrap w = circleWrap(a, b, r, false);  // clockwise from a, round +x
    CHECK(g.arc_length == Approx(r * w.angle).margin(kRoundoff));
    // Reversed, OpenSim's signed helix angle theta is negative and it takes 2 pi - theta =
    // 2 pi + |theta| rather than 2 pi - |theta| (WrapCylinder::_make_spiral_path);
    // reproduced as read from its source (no OpenSim row exercises it).
    const WrapGeometry back = myospace::wrapCylinder(b, a, cylinder(r, 10, 0, +1));
    REQUIRE(back.status == WrapStatus::Wrapped);
    CHECK(back.arc_length == Approx(r * (4.0 * kPi - w.angle)).margin(kRoundoff));
  }
}

TEST_CASE("cylinder: no contact, end point inside, finite length", "[wrap][cylinder]") {
  const double r = 1.0;
  SECTION("a segment that misses") {
    CHECK(myospace::wrapCylinder(Vec3(-2, 1.5, 0), Vec3(2, 1.2, 0.4), cylinder(r, 10)).status ==
          WrapStatus::NoWrap);
    // The line would cross but the segment stops short of the cylinder.
    CHECK(myospace::wrapCylinder(Vec3(-4, 0.2, 0), Vec3(-2, 0.2, 0), cylinder(r, 10)).status ==
          WrapStatus::NoWrap);
  }
  SECTION("an end point within the radius of the (unbounded) axis") {
    CHECK(myospace::wrapCylinder(Vec3(0.5, 0, 0), Vec3(3, 0, 0), cylinder(r, 10)).status ==
          WrapStatus::InsideRadius);
    CHECK(myospace::wrapCylinder(Vec3(3, 0, 0), Vec3(0, 0.9, 50), cylinder(r, 10)).status ==
          WrapStatus::InsideRadius);
  }
  SECTION("beyond the ends of the finite cylinder") {
    const WrapSurface short_cylinder = cylinder(r, 1.0);  // z in [-0.5, 0.5]
    CHECK(myospace::wrapCylinder(Vec3(-2, 0.5, 0.6), Vec3(2, 0.5, 0.6), short_cylinder).status ==
          WrapStatus::NoWrap);
    CHECK(myospace::wrapCylinder(Vec3(-2, 0.5, 0.4), Vec3(2, 0.5, 0.4), short_cylinder).wraps());
    // One tangent point over an end is still a wrap (OpenSim needs both beyond).
    // (tangent point heights 0.48 and 0.72 here)
    CHECK(myospace::wrapCylinder(Vec3(-2, 0.5, -0.3), Vec3(2, 0.5, 1.5), short_cylinder).wraps());
  }
  SECTION("OpenSim's slide quirk: an end point at z = 0 freezes the other tangent point") {
    // OpenSim projects the slid point on the line through one end's axis foot along the
    // other end's foot *as a direction*; when that foot is the origin the direction is
    // zero and the slide is refused, so t2 keeps p2's height.
    const WrapGeometry g = myospace::wrapCylinder(Vec3(-2, 0.5, 0.0), Vec3(2, 0.5, 1.5), cylinder(r, 100));
    REQUIRE(g.wraps());
    CHECK(g.t2.z() == 1.5);
    CHECK(g.t1.z() > 0.0);  // t1 slides as usual
  }
}

TEST_CASE("cylinder: length is continuous and C1 across contact onset", "[wrap][cylinder]") {
  const double r = 1.0;
  const WrapSurface surface = cylinder(r, 10.0);
  const auto length = [&](double b) {
    const Vec3 p1(-2, b, 0), p2(2, b, 0);
    return pathLength(p1, p2, myospace::wrapCylinder(p1, p2, surface));
  };
  // Straight length 4 for every offset b; the excess vanishes at contact (b = r).
  for (double eps : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const double b = r * (1 - eps);
    const CircleWrap w = shortCircleWrap(Vec3(-2, b, 0), Vec3(2, b, 0), r);
    CHECK(length(b) == Approx(w.length).margin(kRoundoff));
  }
  CHECK(length(r * (1 - 1e-8)) - 4.0 < 1e-10);  // excess ~ eps^(3/2)
  CHECK(myospace::wrapCylinder(Vec3(-2, r * (1 + 1e-8), 0), Vec3(2, r * (1 + 1e-8), 0), surface).status ==
        WrapStatus::NoWrap);
  // C1: the slope dL/db (0 for the straight segment) tends to 0 at contact, ~ eps^(1/2).
  const double h = 1e-9, b = r * (1 - 1e-6);
  const double slope = (length(b + h) - length(b - h)) / (2 * h);
  CHECK(std::abs(slope) < 1e-2);
}

TEST_CASE("cylinder: OpenSim 4.6 reference segments", "[wrap][cylinder]") {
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
    if (row[col("kind")] != "cylinder") continue;
    const auto num = [&](const char* name) { return std::stod(row[col(name)]); };
    const std::string quadrant = row[col("quadrant")];
    WrapSurface s = cylinder(num("d0"), num("d1"));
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
  CHECK(rows == 160);
  // The file has 10 significant digits (<= 5e-11 m on these sub-metre values); the
  // algorithm is closed-form, so only that rounding separates the results.
  CHECK(worst_length < 1e-9);
  CHECK(worst_tangent < 1e-9);
}
