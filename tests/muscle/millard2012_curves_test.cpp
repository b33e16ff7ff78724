// Tests of the Millard (2012) curves against OpenSim 4.6 (lib/muscle/millard2012_curves.h).

#include "muscle/millard2012_curves.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "support/csv_table.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// the brief's acceptance level against OpenSim; both evaluate the same Bezier curves, the
// OpenSim inversion stops at 100 eps in x, so agreement is expected far below this
constexpr double kOpenSimTolerance = 1e-6;

// OpenSim 4.6 default curve objects (standalone: ActiveForceLengthCurve min value 0.1)
QuinticBezierCurve defaultActiveForceLength() {
  return Millard2012Curves::makeActiveForceLengthCurve(0.47 - 0.0259, 0.73, 1.0, 1.8123, 0.1, 0.8616, 1.0);
}
QuinticBezierCurve defaultFiberForceLength() {
  return Millard2012Curves::makeFiberForceLengthCurve(0.0, 0.7, 0.2, 2.0 / 0.7, 0.75);
}
QuinticBezierCurve defaultForceVelocity() {
  return Millard2012Curves::makeForceVelocityCurve(1.4, 0.0, 0.25, 5.0, 0.0, 0.15, 0.6, 0.9);
}
QuinticBezierCurve defaultTendonForceLength() {
  return Millard2012Curves::makeTendonForceLengthCurve(0.049, 1.375 / 0.049, 2.0 / 3.0, 0.5);
}

// central-difference check of the analytic slope over [x0, x1]
void checkSlopeByFiniteDifferences(const QuinticBezierCurve& curve, double x0, double x1) {
  // h = 1e-6: truncation error h^2 f'''/6 < 1e-9 for these curves (|f'''| < 1e3),
  // rounding error eps/h ~ 2e-10; knots are skipped where f'' jumps
  const double h = 1e-6;
  for (int k = 0; k <= 400; ++k) {
    const double x = x0 + (x1 - x0) * k / 400.0;
    const double fd = (curve.calcValue(x + h) - curve.calcValue(x - h)) / (2 * h);
    INFO("x = " << x);
    CHECK(curve.calcDerivative(x) == Approx(fd).margin(1e-6));
  }
}

}  // namespace

TEST_CASE("Millard default curves match OpenSim 4.6 values and slopes to 1e-6") {
  const std::string file = "data/published/opensim46_reference_outputs/opensim46_millard_default_curves.csv";
  MYO_REQUIRE_SHARED(file);
  const test::CsvTable table = test::readCsv(test::sharedPath(file));
  REQUIRE(table.rows.size() == 84);
  const QuinticBezierCurve fal = defaultActiveForceLength(), fpe = defaultFiberForceLength(),
                           fv = defaultForceVelocity(), fse = defaultTendonForceLength();
  int checked = 0;
  for (const auto& row : table.rows) {
    const std::string& name = row[0];
    const double x = std::stod(row[1]), y = std::stod(row[2]), dydx = std::stod(row[3]);
    const QuinticBezierCurve* curve = nullptr;
    if (name == "active_force_length") curve = &fal;
    else if (name == "fiber_passive_force_length") curve = &fpe;
    else if (name.rfind("force_velocity", 0) == 0) curve = &fv;
    else if (name.rfind("tendon_force_length", 0) == 0) curve = &fse;
    REQUIRE(curve != nullptr);
    INFO(name << " at x = " << x);
    CHECK(curve->calcValue(x) == Approx(y).margin(kOpenSimTolerance));
    CHECK(curve->calcDerivative(x) == Approx(dydx).margin(kOpenSimTolerance));
    ++checked;
  }
  CHECK(checked == 84);
}

TEST_CASE("Millard curves pass through their defining points") {
  const QuinticBezierCurve fal = defaultActiveForceLength();
  CHECK(fal.calcValue(1.0) == Approx(1.0).margin(1e-14));   // optimum
  CHECK(fal.calcDerivative(1.0) == Approx(0.0).margin(1e-12));
  CHECK(fal.calcValue(0.4441) == Approx(0.1).margin(1e-14));  // minimum_value at the ends
  const QuinticBezierCurve fpe = defaultFiberForceLength();
  CHECK(fpe.calcValue(1.7) == Approx(1.0).margin(1e-14));   // 1 + strain_at_one_norm_force
  CHECK(fpe.calcDerivative(1.7) == Approx(2.0 / 0.7).epsilon(1e-12));
  const QuinticBezierCurve fv = defaultForceVelocity();
  CHECK(fv.calcValue(0.0) == Approx(1.0).margin(1e-14));    // isometric
  CHECK(fv.calcDerivative(0.0) == Approx(5.0).epsilon(1e-12));
  CHECK(fv.calcValue(1.0) == Approx(1.4).margin(1e-14));    // max eccentric multiplier
  const QuinticBezierCurve fse = defaultTendonForceLength();
  CHECK(fse.calcValue(1.049) == Approx(1.0).margin(1e-12)); // 1 + strain_at_one_norm_force
  CHECK(fse.calcDerivative(1.049) == Approx(1.375 / 0.049).epsilon(1e-12));
}

TEST_CASE("Millard curve slopes agree with finite differences") {
  checkSlopeByFiniteDifferences(defaultActiveForceLength(), 0.3, 2.0);
  checkSlopeByFiniteDifferences(defaultFiberForceLength(), 0.9, 1.9);
  checkSlopeByFiniteDifferences(defaultForceVelocity(), -1.2, 1.2);
  checkSlopeByFiniteDifferences(defaultTendonForceLength(), 0.99, 1.07);
  const Millard2012Curves classic(MillardCurveParameters{}, MillardFormulation::ClassicHill);
  checkSlopeByFiniteDifferences(classic.getForceVelocityInverse(), -0.1, 1.5);
}

TEST_CASE("The inverse force-velocity curve inverts the classic force-velocity curve") {
  const Millard2012Curves classic(MillardCurveParameters{}, MillardFormulation::ClassicHill);
  // between the "near v_max" knots both curves share control points (x and y swapped)
  for (double v = -0.89; v <= 0.89; v += 0.01) {
    const double f = classic.getForceVelocity().calcValue(v);
    CHECK(classic.getForceVelocityInverse().calcValue(f) == Approx(v).margin(1e-12));
  }
}

TEST_CASE("The damped formulation zeroes the active curve's minimum and the velocity end slopes") {
  const Millard2012Curves damped(MillardCurveParameters{}, MillardFormulation::Damped);
  CHECK(damped.getActiveForceLength().calcValue(0.3) == 0.0);
  CHECK(damped.getActiveForceLength().calcValue(2.0) == 0.0);
  CHECK(damped.getForceVelocity().getLeftSlope() == 0.0);
  CHECK(damped.getForceVelocity().getRightSlope() == 0.0);
  const Millard2012Curves classic(MillardCurveParameters{}, MillardFormulation::ClassicHill);
  CHECK(classic.getActiveForceLength().calcValue(0.3) == Approx(0.1));
  CHECK(classic.getForceVelocity().getLeftSlope() == Approx(0.125));   // 0.5 * 0.25
  CHECK(classic.getForceVelocity().getRightSlope() == Approx(0.075));  // 0.5 * 0.15
}
