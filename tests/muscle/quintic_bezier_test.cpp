// Tests of the quintic Bezier machinery (lib/muscle/quintic_bezier.h).

#include "muscle/quintic_bezier.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace myospace;

namespace {
// rounding level of O(1) quantities after a handful of floating-point operations
constexpr double kRounding = 1e-14;
}  // namespace

TEST_CASE("Corner control points sit on the two tangent lines, a curviness fraction from the ends") {
  // tangents y = 0 (through (0,0)) and y = 1 + 2 (x - 1) meet at (0.5, 0)
  const QuinticBezierControlPoints p = calcCornerControlPoints(0, 0, 0, 1, 1, 2, 0.5);
  const std::array<double, 6> x = {0, 0.25, 0.25, 0.75, 0.75, 1};
  const std::array<double, 6> y = {0, 0, 0, 0.5, 0.5, 1};
  for (int i = 0; i < 6; ++i) {
    CHECK(p.x[i] == Approx(x[i]).margin(kRounding));
    CHECK(p.y[i] == Approx(y[i]).margin(kRounding));
  }
}

TEST_CASE("OpenSim's curviness scaling maps [0, 1] onto [0.1, 0.9]") {
  CHECK(scaleCurviness(0) == Approx(0.1));
  CHECK(scaleCurviness(1) == Approx(0.9));
  CHECK(scaleCurviness(0.5) == Approx(0.5));
}

TEST_CASE("A Bezier segment meets its end points with the corner's end slopes") {
  const QuinticBezierSegment s(calcCornerControlPoints(0, 0, 0, 1, 1, 2, 0.7));
  CHECK(s.calcX(0) == Approx(0).margin(kRounding));
  CHECK(s.calcY(1) == Approx(1).margin(kRounding));
  CHECK(s.calcValueAtU(0).slope == Approx(0).margin(kRounding));
  CHECK(s.calcValueAtU(1).slope == Approx(2).epsilon(kRounding));
}

TEST_CASE("Inverting x(u) recovers u to the rounding level across the segment") {
  const QuinticBezierSegment s(calcCornerControlPoints(0.3, 0.1, 0.2, 1.7, 2.0, 5.0, 0.9));
  for (int k = 0; k <= 1000; ++k) {
    const double u = k / 1000.0;
    const double x = s.calcX(u);
    // |du| = |dx| / x'(u): compare in x, where the solve's tolerance is stated
    CHECK(s.calcX(s.calcU(x)) == Approx(x).margin(1e-15 * 4));
  }
}

TEST_CASE("A Bezier curve extends linearly with its end slopes outside its domain") {
  const QuinticBezierCurve c({calcCornerControlPoints(0, 0, 0, 1, 1, 2, 0.5)}, 0.0, 2.0);
  CHECK(c.calcValue(-3.0) == Approx(0.0).margin(kRounding));
  CHECK(c.calcDerivative(-3.0) == 0.0);
  CHECK(c.calcValue(1.5) == Approx(2.0).epsilon(kRounding));  // 1 + 2 * 0.5
  CHECK(c.calcDerivative(1.5) == 2.0);
}

TEST_CASE("Consecutive corner segments join with equal value and slope") {
  const QuinticBezierCurve c({calcCornerControlPoints(0, 0, 0, 1, 0.5, 1.0, 0.6),
                              calcCornerControlPoints(1, 0.5, 1.0, 2, 2.0, 3.0, 0.6)},
                             0.0, 3.0);
  const double h = 1e-9;  // one-sided probes straddling the knot at x = 1
  const CurveValue left = c.calcValueAndSlope(1 - h), right = c.calcValueAndSlope(1 + h);
  CHECK(left.value == Approx(right.value).margin(1e-8));
  CHECK(left.slope == Approx(right.slope).margin(1e-7));
  CHECK(c.calcValue(1.0) == Approx(0.5).margin(kRounding));
}
