// Tests of activation dynamics (lib/muscle/activation_dynamics.h).

#include "muscle/activation_dynamics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "support/csv_table.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// the reference file prints 6 decimals: half a unit in the last place
constexpr double kPrinted6 = 5e-7;
// RK4 with 1e-5 s steps on 15-50 ms time constants: global error ~ (h/tau)^4 ~ 1e-15
constexpr double kRk4Error = 1e-10;

double rk4(const ActivationDynamics& d, double a, double u, double t_end) {
  const int steps = static_cast<int>(std::lround(t_end / 1e-5));
  const double h = t_end / steps;
  for (int i = 0; i < steps; ++i) {
    const double k1 = d.calcActivationRate(a, u);
    const double k2 = d.calcActivationRate(a + 0.5 * h * k1, u);
    const double k3 = d.calcActivationRate(a + 0.5 * h * k2, u);
    const double k4 = d.calcActivationRate(a + h * k3, u);
    a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return a;
}

}  // namespace

TEST_CASE("Activation rates match the published reference values for both laws") {
  const std::string file = "data/published/muscle_model_defaults/muscle_curve_reference_values.csv";
  MYO_REQUIRE_SHARED(file);
  const test::CsvTable table = test::readCsv(test::sharedPath(file));
  // the reference values use no minimum activation (a = 0 appears)
  const ActivationDynamics thelen(ActivationLaw::Thelen2003, 0.015, 0.05, 0.0);
  const ActivationDynamics paper(ActivationLaw::Paper2005, 0.015, 0.05, 0.0);
  int checked = 0;
  for (const auto& row : table.rows) {
    const std::string& q = row[0];
    if (q.rfind("activation_dadt", 0) != 0) continue;
    const double a = std::stod(q.substr(q.find("a=") + 2));
    const double u = std::stod(q.substr(q.find("u=") + 2));
    const double expected = std::stod(row[2]);
    INFO(q);
    if (q.find("thelen/opensim46") != std::string::npos) {
      CHECK(thelen.calcActivationRate(a, u) == Approx(expected).margin(kPrinted6));
      ++checked;
    } else if (q.find("seed(He1991") != std::string::npos) {
      CHECK(paper.calcActivationRate(a, u) == Approx(expected).margin(kPrinted6));
      ++checked;
    }
  }
  CHECK(checked == 12);
}

TEST_CASE("Paper Eq 4-5 step responses are exponentials with the law's constant time constant") {
  const double tau_a = 0.015, tau_d = 0.05;
  const ActivationDynamics d(ActivationLaw::Paper2005, tau_a, tau_d, 0.0);
  // rising: u >= a all along, tau = (tau_a - tau_d) u + tau_d
  const double u_up = 0.8, a0_up = 0.1, tau_up = (tau_a - tau_d) * u_up + tau_d;
  // falling: u < a all along, tau = tau_d
  const double u_down = 0.05, a0_down = 0.9;
  for (double t : {0.005, 0.02, 0.1}) {
    CHECK(rk4(d, a0_up, u_up, t) == Approx(u_up + (a0_up - u_up) * std::exp(-t / tau_up)).margin(kRk4Error));
    CHECK(rk4(d, a0_down, u_down, t) == Approx(u_down + (a0_down - u_down) * std::exp(-t / tau_d)).margin(kRk4Error));
  }
}

TEST_CASE("Thelen activation follows its separable closed-form solution") {
  const double tau_a = 0.015, tau_d = 0.05;
  const ActivationDynamics d(ActivationLaw::Thelen2003, tau_a, tau_d, 0.0);
  // activation (u > a): tau_a (0.5 + 1.5 a) da / (u - a) = dt integrates to
  //   t(a) = tau_a [ -1.5 (a - a0) - (0.5 + 1.5 u) ln((u - a) / (u - a0)) ]; invert by bisection
  const double u = 0.9, a0 = 0.05;
  auto timeToReach = [&](double a) {
    return tau_a * (-1.5 * (a - a0) - (0.5 + 1.5 * u) * std::log((u - a) / (u - a0)));
  };
  for (double t : {0.004, 0.02, 0.06}) {
    double lo = a0, hi = u;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (timeToReach(mid) < t ? lo : hi) = mid;
    }
    CHECK(rk4(d, a0, u, t) == Approx(0.5 * (lo + hi)).margin(kRk4Error));
  }
  // deactivation (u < a): dt = tau_d da / ((u - a)(0.5 + 1.5 a)) integrates to
  //   r(a) = (0.5 + 1.5 a) / (a - u) = r0 exp(t (3u + 1) / (2 tau_d)), a = (0.5 + r u) / (r - 1.5)
  const double u_off = 0.1, a_on = 0.95;
  const double r0 = (0.5 + 1.5 * a_on) / (a_on - u_off);
  for (double t : {0.005, 0.03, 0.2}) {
    const double r = r0 * std::exp(t * (3 * u_off + 1) / (2 * tau_d));
    CHECK(rk4(d, a_on, u_off, t) == Approx((0.5 + r * u_off) / (r - 1.5)).margin(kRk4Error));
  }
}

TEST_CASE("Minimum activation bounds the activation that is used and the excitation") {
  const ActivationDynamics d(ActivationLaw::Thelen2003, 0.01, 0.04, 0.02);
  CHECK(d.clampActivation(-0.5) == 0.02);
  CHECK(d.clampActivation(1.7) == 1.0);
  // below a_min the rate is the rate at a_min; zero excitation acts as u = a_min
  CHECK(d.calcActivationRate(0.0, 0.5) == d.calcActivationRate(0.02, 0.5));
  CHECK(d.calcActivationRate(0.02, 0.0) == 0.0);
  CHECK(d.calcActivationRate(0.3, -1.0) == d.calcActivationRate(0.3, 0.02));
  // from any state in [a_min, 1] with any excitation, the state stays in [a_min, 1]
  for (double u : {-1.0, 0.0, 0.5, 2.0}) {
    double a = 0.5;
    for (int i = 0; i < 2000; ++i) a += 1e-4 * d.calcActivationRate(a, u);
    CHECK(a >= 0.02 - 1e-12);
    CHECK(a <= 1.0 + 1e-12);
  }
}

TEST_CASE("Activation rate is finite and zero at u = a for every law") {
  for (ActivationLaw law : {ActivationLaw::Paper2005, ActivationLaw::Thelen2003}) {
    const ActivationDynamics d(law, 0.01, 0.04, 0.0);
    for (double a = 0; a <= 1.0; a += 0.125) {
      CHECK(d.calcActivationRate(a, a) == 0.0);
      CHECK(std::isfinite(d.calcActivationRate(a, 1.0)));
      CHECK(std::isfinite(d.calcActivationRate(a, 0.0)));
    }
  }
}
