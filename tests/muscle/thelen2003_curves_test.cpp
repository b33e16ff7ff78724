// Tests of the Thelen (2003) closed-form curves (lib/muscle/thelen2003_curves.h).

#include "muscle/thelen2003_curves.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "support/csv_table.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// the reference file prints 8 decimals: half a unit in the last place
constexpr double kPrinted8 = 5e-9;
// closed forms against independently written formulas: a few ulps of O(1) values
constexpr double kClosedForm = 1e-12;

ThelenCurveParameters withTendonStrain(double e0) {
  ThelenCurveParameters p;
  p.tendon_strain_at_max_force = e0;
  return p;
}

double valueAfter(const std::string& field, const std::string& key) {
  return std::stod(field.substr(field.find(key) + key.size()));
}

}  // namespace

TEST_CASE("Thelen curves reproduce the published reference values at the printed precision") {
  const std::string file = "data/published/muscle_model_defaults/muscle_curve_reference_values.csv";
  MYO_REQUIRE_SHARED(file);
  const test::CsvTable table = test::readCsv(test::sharedPath(file));
  const Thelen2003Curves young(ThelenCurveParameters{});
  ThelenCurveParameters old_parameters;
  old_parameters.fiber_strain_at_max_passive = 0.5;
  const Thelen2003Curves old(old_parameters);
  const Thelen2003Curves tendon04(withTendonStrain(0.04)), tendon033(withTendonStrain(0.033));
  int checked = 0;
  for (const auto& row : table.rows) {
    const std::string& q = row[0];
    INFO(q << " " << row[1]);
    if (q == "thelen_fal(gamma=0.45)") {
      CHECK(young.calcActiveForceLength(std::stod(row[1])).value == Approx(std::stod(row[2])).margin(kPrinted8));
    } else if (q == "thelen_fpe(e0M=0.6,kPE=5)") {
      CHECK(young.calcPassiveForceLength(std::stod(row[1])).value == Approx(std::stod(row[2])).margin(kPrinted8));
    } else if (q == "thelen_fpe(e0M=0.5,kPE=5)") {
      CHECK(old.calcPassiveForceLength(std::stod(row[1])).value == Approx(std::stod(row[2])).margin(kPrinted8));
    } else if (q == "thelen_fse(e0T=0.04)") {
      CHECK(tendon04.calcTendonForceLength(std::stod(row[1])).value == Approx(std::stod(row[2])).margin(kPrinted8));
    } else if (q == "thelen_fse(e0T=0.033)") {
      CHECK(tendon033.calcTendonForceLength(std::stod(row[1])).value == Approx(std::stod(row[2])).margin(kPrinted8));
    } else if (q.rfind("thelen_tendon_params", 0) == 0) {
      const Thelen2003Curves& c = q.find("0.033") != std::string::npos ? tendon033 : tendon04;
      CHECK(c.getToeStrain() == Approx(valueAfter(row[1], "eToe=")).margin(kPrinted8));
      CHECK(c.getLinearStiffness() == Approx(valueAfter(row[2], "klin=")).margin(5e-7));  // 6 decimals
    } else if (q.rfind("thelen_fv_inverse", 0) == 0) {
      const double a = q.find("a=0.5") != std::string::npos ? 0.5 : 1.0;
      const double force = std::stod(row[1]);  // F / F_iso with f_L = 1: f_V = F / a
      CHECK(young.calcNormFiberVelocity(force / a, a).value == Approx(std::stod(row[2])).margin(kPrinted8));
    } else {
      continue;
    }
    ++checked;
  }
  CHECK(checked == 13 + 7 + 6 + 11 + 11 + 2 + 16);
}

TEST_CASE("Thelen curves equal their closed forms") {
  const ThelenCurveParameters p;
  const Thelen2003Curves c(p);
  for (double l = 0.2; l <= 2.0; l += 0.05) {
    CHECK(c.calcActiveForceLength(l).value == Approx(std::exp(-(l - 1) * (l - 1) / 0.45)).margin(kClosedForm));
    const double fpe = l > 1 ? (std::exp(5.0 * (l - 1) / 0.6) - 1) / (std::exp(5.0) - 1) : 0.0;
    CHECK(c.calcPassiveForceLength(l).value == Approx(fpe).margin(kClosedForm));
  }
  const double e0 = 0.04, e_toe = 99 * e0 * std::exp(3.0) / (166 * std::exp(3.0) - 67);
  const double k_lin = 0.67 / (e0 - e_toe);
  for (double strain = -0.01; strain <= 0.08; strain += 0.0025) {
    double f = 0;
    if (strain > e_toe) f = k_lin * (strain - e_toe) + 0.33;
    else if (strain > 0) f = 0.33 / (std::exp(3.0) - 1) * (std::exp(3 * strain / e_toe) - 1);
    CHECK(c.calcTendonForceLength(1 + strain).value == Approx(f).margin(kClosedForm));
  }
  // Thelen Eq 6-7 written with a f_L = 0.6 (f_L = 1.2 a) : a f_L cancels
  const double a = 0.5, afl = 0.6, af = 0.25, flen = 1.4;
  for (double fv = 0.05; fv < 1.3; fv += 0.05) {
    const double force = afl * fv;
    const double b = force <= afl ? afl + force / af : (2 + 2 / af) * (afl * flen - force) / (flen - 1);
    CHECK(c.calcNormFiberVelocity(fv, a).value == Approx((0.25 + 0.75 * a) * (force - afl) / b).margin(kClosedForm));
  }
}

TEST_CASE("Thelen force-velocity is continuous in value and slope at its branch points") {
  const Thelen2003Curves c(ThelenCurveParameters{});
  const double h = 1e-9;
  for (double a : {0.01, 0.3, 1.0}) {
    for (double knot : {0.0, 1.0, 0.95 * 1.4}) {
      INFO("a = " << a << ", f_V knot = " << knot);
      const CurveValue left = c.calcNormFiberVelocity(knot - h, a), right = c.calcNormFiberVelocity(knot + h, a);
      CHECK(left.value == Approx(right.value).margin(1e-7));
      if (knot != 1.0) CHECK(left.slope == Approx(right.slope).epsilon(1e-6));  // C1 except at isometric
    }
  }
}

TEST_CASE("Thelen's force-velocity multiplier inverts the fibre-velocity relation") {
  const Thelen2003Curves c(ThelenCurveParameters{});
  for (double a : {0.01, 0.25, 0.5, 1.0})
    for (double fv = 0.001; fv < 1.8; fv += 0.01) {
      const double v = c.calcNormFiberVelocity(fv, a).value;
      INFO("a = " << a << ", f_V = " << fv);
      CHECK(c.calcForceVelocity(v, a).value == Approx(fv).epsilon(1e-12));
      CHECK(c.calcForceVelocity(v, a).slope ==
            Approx(1.0 / c.calcNormFiberVelocity(fv, a).slope).epsilon(1e-10));
    }
  // beyond the concentric asymptote the multiplier is clamped at zero (OpenSim's calcfvInv)
  CHECK(c.calcForceVelocity(-2.0, 1.0).value == 0.0);
}

TEST_CASE("Thelen curve slopes agree with finite differences") {
  ThelenCurveParameters legacy;
  legacy.tendon_strain_at_max_force = 0.033;  // arm26's FmaxTendonStrain
  for (const ThelenCurveParameters& p : {ThelenCurveParameters{}, legacy}) {
    const Thelen2003Curves c(p);
    // h = 1e-6: truncation h^2 f'''/6 < 1e-8 for these curves, rounding ~1e-10
    const double h = 1e-6;
    for (double l = 0.3; l < 2.0; l += 0.0137) {
      const double fd_l = (c.calcActiveForceLength(l + h).value - c.calcActiveForceLength(l - h).value) / (2 * h);
      CHECK(c.calcActiveForceLength(l).slope == Approx(fd_l).margin(1e-7));
      const double fd_p = (c.calcPassiveForceLength(l + h).value - c.calcPassiveForceLength(l - h).value) / (2 * h);
      if (std::abs(l - 1) > h) CHECK(c.calcPassiveForceLength(l).slope == Approx(fd_p).margin(1e-6));
    }
    for (double lt = 0.995; lt < 1.08; lt += 0.00173) {
      const double fd = (c.calcTendonForceLength(lt + h).value - c.calcTendonForceLength(lt - h).value) / (2 * h);
      CHECK(c.calcTendonForceLength(lt).slope == Approx(fd).margin(1e-5 * (1 + std::abs(fd))));
    }
    for (double fv = -0.3; fv < 1.6; fv += 0.0211) {
      const double fd = (c.calcNormFiberVelocity(fv + h, 0.4).value - c.calcNormFiberVelocity(fv - h, 0.4).value) / (2 * h);
      if (std::abs(fv - 1) > h) CHECK(c.calcNormFiberVelocity(fv, 0.4).slope == Approx(fd).margin(1e-6));
    }
  }
}
