// Tests of the De Groote-Fregly (2016) curves (lib/muscle/degroote_fregly2016_curves.h).

#include "muscle/degroote_fregly2016_curves.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

using namespace myospace;

namespace {
// OpenSim's constants are printed to ~16 digits; the defining points hold to ~1e-15
constexpr double kDefiningPoint = 1e-13;

void checkSlope(const std::function<CurveValue(double)>& f, double x0, double x1) {
  // h = 1e-6: truncation h^2 f'''/6 < 1e-8 (|f'''| < 1e4 on these domains), rounding ~1e-10
  const double h = 1e-6;
  for (int k = 0; k <= 300; ++k) {
    const double x = x0 + (x1 - x0) * k / 300.0;
    const double fd = (f(x + h).value - f(x - h).value) / (2 * h);
    INFO("x = " << x);
    CHECK(f(x).slope == Approx(fd).margin(1e-6 * (1 + std::abs(fd))));
  }
}
}  // namespace

TEST_CASE("De Groote curves pass through their defining points") {
  const DeGrooteFregly2016Curves c{DeGrooteFreglyCurveParameters{}};
  CHECK(c.calcActiveForceLength(1.0).value == Approx(1.0).margin(kDefiningPoint));
  CHECK(c.calcForceVelocity(-1.0).value == Approx(0.0).margin(kDefiningPoint));
  CHECK(c.calcForceVelocity(0.0).value == Approx(1.0).margin(kDefiningPoint));
  CHECK(c.calcPassiveForceLength(0.2).value == Approx(0.0).margin(kDefiningPoint));
  CHECK(c.calcPassiveForceLength(1.6).value == Approx(1.0).margin(kDefiningPoint));   // 1 + e0
  CHECK(c.calcTendonForceLength(1.049).value == Approx(1.0).margin(kDefiningPoint));  // 1 + e0_T
  CHECK(c.calcTendonForceLength(1.0).value == 0.0);
  CHECK(c.calcTendonForceLength(0.9).value == 0.0);  // slack: clamped (documented deviation)
}

TEST_CASE("De Groote force-velocity inverse inverts the force-velocity curve") {
  const DeGrooteFregly2016Curves c{DeGrooteFreglyCurveParameters{}};
  for (double v = -1.5; v <= 1.5; v += 0.01) {
    const CurveValue fv = c.calcForceVelocity(v);
    CHECK(c.calcForceVelocityInverse(fv.value).value == Approx(v).margin(1e-12));
    CHECK(c.calcForceVelocityInverse(fv.value).slope == Approx(1.0 / fv.slope).epsilon(1e-10));
  }
  CHECK(std::isfinite(c.calcForceVelocityInverse(1e6).value));
}

TEST_CASE("De Groote's width scale stretches the active curve about the optimum") {
  DeGrooteFreglyCurveParameters wide;
  wide.active_force_width_scale = 1.5;
  const DeGrooteFregly2016Curves c{DeGrooteFreglyCurveParameters{}}, w{wide};
  for (double l = 0.5; l < 1.6; l += 0.05)
    CHECK(w.calcActiveForceLength(1 + 1.5 * (l - 1)).value == Approx(c.calcActiveForceLength(l).value).margin(1e-14));
}

TEST_CASE("De Groote curve slopes agree with finite differences") {
  const DeGrooteFregly2016Curves c{DeGrooteFreglyCurveParameters{}};
  checkSlope([&](double x) { return c.calcActiveForceLength(x); }, 0.3, 1.8);
  checkSlope([&](double x) { return c.calcPassiveForceLength(x); }, 0.2, 1.8);
  checkSlope([&](double x) { return c.calcTendonForceLength(x); }, 1.001, 1.08);
  checkSlope([&](double x) { return c.calcForceVelocity(x); }, -1.5, 1.5);
  checkSlope([&](double x) { return c.calcForceVelocityInverse(x); }, 0.01, 1.7);
}
