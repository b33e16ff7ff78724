// Tests of common/function.h: values against closed forms, derivatives against finite
// differences, SimmSpline's defining properties, construction errors.

#include "common/function.h"

#include <cmath>
#include <vector>

#include "support/test_support.h"

using Catch::Matchers::Contains;
using myospace::Function;
using myospace::FunctionKind;
using myospace::InputError;
using myospace::SourceLocation;

namespace {

// Closed-form comparisons: a few ulps of values of order 1, after a handful of
// floating-point operations (spline coefficient solves with condition number ~10).
constexpr double kRoundOff = 1e-12;
// Central differences with step kStep have truncation error ~ kStep^2 f''' / 6 ~ 1e-11 and
// round-off ~ eps |f| / kStep ~ 1e-11 for the functions below (|f|, |f'''| < 100).
constexpr double kStep = 1e-5;
constexpr double kFiniteDifference = 1e-7;
// Spline derivatives carry the coefficient solve's round-off divided by the knot spacing
// (>= 0.5 here) once per derivative order.
constexpr double kRoundOffD1 = 1e-11;
constexpr double kRoundOffD2 = 1e-10;
// Linear extrapolation up to 0.7 beyond the knots with an end slope that carries
// kRoundOffD1: the value error is below 0.7 kRoundOffD1; checked with margin.
constexpr double kExtrapolation = 1e-10;
// One-sided limits 1e-9 either side of a knot differ by ~1e-9 |f''| (first derivative) and
// ~1e-9 |f'''| (second); |f''| < 100 and |f'''| < 1e3 for the data below.
constexpr double kKnotContinuityD1 = 1e-6;
constexpr double kKnotContinuityD2 = 1e-5;

double cubic(double x) { return x * x * x - 2 * x * x + 0.5 * x + 1; }
double cubicD1(double x) { return 3 * x * x - 4 * x + 0.5; }
double cubicD2(double x) { return 6 * x - 4; }

const std::vector<double> kKnots = {-1.0, -0.3, 0.2, 0.9, 1.5, 2.6};

std::vector<double> sample(double (*f)(double), const std::vector<double>& x) {
  std::vector<double> y;
  for (double v : x) y.push_back(f(v));
  return y;
}

void requireDerivativesMatchFiniteDifferences(const Function& f, const std::vector<double>& points) {
  for (double x : points) {
    const auto exact = f.calcDerivatives(x);
    const double d1 = (f.calcValue(x + kStep) - f.calcValue(x - kStep)) / (2 * kStep);
    const double d2 = (f.calcDerivatives(x + kStep).d1 - f.calcDerivatives(x - kStep).d1) / (2 * kStep);
    INFO(functionKindName(f.kind()) << " at x = " << x);
    CHECK(exact.value == Approx(f.calcValue(x)).margin(0));
    CHECK(exact.d1 == Approx(d1).margin(kFiniteDifference));
    CHECK(exact.d2 == Approx(d2).margin(kFiniteDifference));
  }
}

}  // namespace

TEST_CASE("constant, linear and polynomial functions give their closed forms and derivatives") {
  const auto c = Function::constant(2.5).calcDerivatives(7.0);
  CHECK(c.value == 2.5);
  CHECK(c.d1 == 0.0);
  CHECK(c.d2 == 0.0);

  const auto l = Function::linear(-3.0, 0.5).calcDerivatives(2.0);
  CHECK(l.value == -5.5);
  CHECK(l.d1 == -3.0);
  CHECK(l.d2 == 0.0);

  // 2 x^3 - 3 x^2 + x - 4 at x = 1.5: 6.75 - 6.75 + 1.5 - 4 = -2.5; f' = 6x^2 - 6x + 1 = 5.5; f'' = 12x - 6 = 12
  const auto p = Function::polynomial({2.0, -3.0, 1.0, -4.0}).calcDerivatives(1.5);
  CHECK(p.value == Approx(-2.5).margin(kRoundOff));
  CHECK(p.d1 == Approx(5.5).margin(kRoundOff));
  CHECK(p.d2 == Approx(12.0).margin(kRoundOff));
  CHECK(Function().calcValue(3.0) == 0.0);
}

TEST_CASE("a piecewise linear function interpolates between knots and extrapolates with the end slopes") {
  const Function f = Function::piecewiseLinear({0.0, 1.0, 3.0}, {1.0, 3.0, 2.0});
  CHECK(f.calcValue(0.5) == Approx(2.0).margin(kRoundOff));
  CHECK(f.calcValue(2.0) == Approx(2.5).margin(kRoundOff));
  CHECK(f.calcDerivatives(2.0).d1 == Approx(-0.5).margin(kRoundOff));
  CHECK(f.calcValue(-1.0) == Approx(-1.0).margin(kRoundOff));  // slope 2 below
  CHECK(f.calcValue(5.0) == Approx(1.0).margin(kRoundOff));    // slope -0.5 above
  CHECK(f.calcDerivatives(5.0).d2 == 0.0);
}

TEST_CASE("a natural cubic spline through three points is the hand-computed spline") {
  // knots (0,0), (1,1), (2,0): M1 = 6 (-1 - 1) / (2 (1 + 1)) = -3, so on [0, 1]
  // S(x) = 1.5 x - 0.5 x^3 and, by symmetry, S(2 - x) = S(x).
  const Function f = Function::naturalCubicSpline({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  CHECK(f.calcValue(0.5) == Approx(0.6875).margin(kRoundOff));
  CHECK(f.calcValue(1.5) == Approx(0.6875).margin(kRoundOff));
  CHECK(f.calcDerivatives(0.5).d1 == Approx(1.5 - 1.5 * 0.25).margin(kRoundOff));
  CHECK(f.calcDerivatives(0.0).d2 == Approx(0.0).margin(kRoundOff));
  CHECK(f.calcDerivatives(2.0).d2 == Approx(0.0).margin(kRoundOff));
  CHECK(f.calcDerivatives(1.0).d2 == Approx(-3.0).margin(kRoundOff));
  // beyond the knots it continues the end segment's cubic: S(-1) = -1.5 + 0.5
  CHECK(f.calcValue(-1.0) == Approx(-1.0).margin(kRoundOff));
}

TEST_CASE("a natural cubic spline reproduces linear data exactly") {
  const Function f = Function::naturalCubicSpline(kKnots, sample([](double x) { return 2 * x - 1; }, kKnots));
  for (double x : {-2.0, -0.65, 0.0, 1.2, 2.6, 4.0}) {
    CHECK(f.calcValue(x) == Approx(2 * x - 1).margin(kRoundOff));
    CHECK(f.calcDerivatives(x).d1 == Approx(2.0).margin(kRoundOff));
  }
}

TEST_CASE("a SIMM spline reproduces a cubic exactly between its first and last knots") {
  // Forsythe-Malcolm-Moler end conditions match the third derivative of the cubics through
  // the first and last four points, so any cubic is reproduced (with >= 4 knots).
  const Function f = Function::simmSpline(kKnots, sample(cubic, kKnots));
  for (double x : {-1.0, -0.8, -0.3, 0.0, 0.55, 1.2, 2.0, 2.6}) {
    const auto v = f.calcDerivatives(x);
    INFO("x = " << x);
    CHECK(v.value == Approx(cubic(x)).margin(kRoundOff));
    CHECK(v.d1 == Approx(cubicD1(x)).margin(kRoundOffD1));
    CHECK(v.d2 == Approx(cubicD2(x)).margin(kRoundOffD2));
  }
}

TEST_CASE("a SIMM spline extrapolates linearly with the end slopes and zero curvature") {
  const Function f = Function::simmSpline(kKnots, sample(cubic, kKnots));
  const double below = -1.7, above = 3.3;
  CHECK(f.calcValue(below) == Approx(cubic(-1.0) + (below + 1.0) * cubicD1(-1.0)).margin(kExtrapolation));
  CHECK(f.calcValue(above) == Approx(cubic(2.6) + (above - 2.6) * cubicD1(2.6)).margin(kExtrapolation));
  CHECK(f.calcDerivatives(below).d1 == Approx(cubicD1(-1.0)).margin(kExtrapolation));
  CHECK(f.calcDerivatives(above).d2 == 0.0);
}

TEST_CASE("a SIMM spline through three points is the interpolating parabola") {
  // with n = 3 SIMM's end rows force equal second derivatives: one parabola.
  const Function f = Function::simmSpline({0.0, 1.0, 3.0}, {1.0, 0.0, 4.0});
  // parabola through the points: p(x) = x^2 - 2x + 1 = (x - 1)^2
  for (double x : {0.25, 1.0, 2.0, 2.9}) {
    CHECK(f.calcValue(x) == Approx((x - 1) * (x - 1)).margin(kRoundOff));
    CHECK(f.calcDerivatives(x).d2 == Approx(2.0).margin(kRoundOffD2));
  }
}

TEST_CASE("a SIMM spline through two points is the straight line") {
  const Function f = Function::simmSpline({1.0, 3.0}, {2.0, 6.0});
  CHECK(f.calcValue(2.0) == Approx(4.0).margin(kRoundOff));
  CHECK(f.calcValue(5.0) == Approx(10.0).margin(kRoundOff));
  CHECK(f.calcDerivatives(2.0).d2 == 0.0);
}

TEST_CASE("analytic first and second derivatives of every function kind match finite differences") {
  const std::vector<double> y = {0.3, -0.1, 0.8, 0.2, -0.4, 0.5};
  // points away from knots (where the piecewise kinds are not smooth)
  const std::vector<double> points = {-1.5, -0.61, 0.01, 0.47, 1.13, 2.0, 3.1};
  requireDerivativesMatchFiniteDifferences(Function::naturalCubicSpline(kKnots, y), points);
  requireDerivativesMatchFiniteDifferences(Function::simmSpline(kKnots, y), points);
  requireDerivativesMatchFiniteDifferences(Function::piecewiseLinear(kKnots, y), points);
  requireDerivativesMatchFiniteDifferences(Function::polynomial({0.5, -1.0, 2.0, 0.3, -0.7}), points);
  requireDerivativesMatchFiniteDifferences(Function::linear(1.7, -0.2), points);
}

TEST_CASE("a natural cubic spline has continuous first and second derivatives at its knots") {
  const Function f = Function::naturalCubicSpline(kKnots, {0.3, -0.1, 0.8, 0.2, -0.4, 0.5});
  for (size_t i = 1; i + 1 < kKnots.size(); ++i) {
    const auto left = f.calcDerivatives(kKnots[i] - 1e-9), right = f.calcDerivatives(kKnots[i] + 1e-9);
    CHECK(left.d1 == Approx(right.d1).margin(kKnotContinuityD1));
    CHECK(left.d2 == Approx(right.d2).margin(kKnotContinuityD2));
  }
}

TEST_CASE("a scaled function is the factor times the function") {
  const std::vector<double> y = {0.3, -0.1, 0.8, 0.2, -0.4, 0.5};
  for (const Function& f : {Function::naturalCubicSpline(kKnots, y), Function::simmSpline(kKnots, y),
                            Function::piecewiseLinear(kKnots, y), Function::polynomial({1.0, -2.0, 0.5}),
                            Function::linear(2.0, 1.0), Function::constant(3.0)}) {
    const Function g = f.scaled(-2.5);
    CHECK(g.kind() == f.kind());
    for (double x : {-1.4, 0.1, 0.95, 2.2, 3.0}) {
      CHECK(g.calcValue(x) == Approx(-2.5 * f.calcValue(x)).margin(kRoundOff));
      CHECK(g.calcDerivatives(x).d2 == Approx(-2.5 * f.calcDerivatives(x).d2).margin(kRoundOffD2));
    }
  }
}

TEST_CASE("functions compare equal exactly when kind and parameters are equal") {
  CHECK(Function::simmSpline({0, 1}, {1, 2}) == Function::simmSpline({0, 1}, {1, 2}));
  CHECK(Function::simmSpline({0, 1}, {1, 2}) != Function::naturalCubicSpline({0, 1}, {1, 2}));
  CHECK(Function::linear(1, 0) != Function::linear(1, 1e-300));
  CHECK(Function::constant(0) == Function());
}

TEST_CASE("spline construction rejects bad knots naming the file, line and bad value") {
  const SourceLocation where{"knee.xml", 42};
  REQUIRE_THROWS_AS(Function::simmSpline({0, 1, 1}, {0, 1, 2}, where), InputError);
  REQUIRE_THROWS_WITH(Function::simmSpline({0, 1, 0.5}, {0, 1, 2}, where),
                      Contains("knee.xml:42: <simm_spline>: x[2] = 0.5 after x[1] = 1") &&
                          Contains("strictly increasing"));
  REQUIRE_THROWS_WITH(Function::naturalCubicSpline({0, 1, 2}, {0, 1}, where),
                      Contains("knee.xml:42: <natural_cubic_spline>: x has 3 values but y has 2"));
  REQUIRE_THROWS_WITH(Function::piecewiseLinear({0}, {1}, where),
                      Contains("knee.xml:42: <piecewise_linear>: has 1 point(s); needs at least 2"));
  REQUIRE_THROWS_WITH(Function::piecewiseLinear({0, 1}, {1, NAN}, where),
                      Contains("knee.xml:42: <piecewise_linear>: y[1] = nan: must be finite"));
}
