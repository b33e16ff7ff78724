// Excitation synthesis: the inverse of activation dynamics over one control period,
// checked against forward integration of the activation ODE (Eq 4-5, Thelen 2003).

#include "control/excitation_synthesis.h"

#include "muscle/activation_dynamics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace myospace {
namespace {

// RK4 with 4000 steps over at most 20 ms (h <= 5 us, h / tau <= 1e-3): local error
// ~(h/tau)^5 ~ 1e-15, global ~1e-12, well inside kIntegrationTolerance.
constexpr int kSteps = 4000;
constexpr double kIntegrationTolerance = 1e-10;

// Independent reference: integrates a_dot = (u - a) / tau(u, a) written out here.
double integrate(ActivationLaw law, double tau_a, double tau_d, double u, double a, double T) {
  auto rate = [&](double x) {
    double tau;
    if (law == ActivationLaw::Paper2005)
      tau = u >= x ? (tau_a - tau_d) * u + tau_d : tau_d;
    else
      tau = u > x ? tau_a * (0.5 + 1.5 * x) : tau_d / (0.5 + 1.5 * x);
    return (u - x) / tau;
  };
  const double h = T / kSteps;
  for (int i = 0; i < kSteps; ++i) {
    const double k1 = rate(a), k2 = rate(a + 0.5 * h * k1), k3 = rate(a + 0.5 * h * k2),
                 k4 = rate(a + h * k3);
    a += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return a;
}

}  // namespace

TEST_CASE("activation rates match Eq 4-5 and Thelen's law at hand-computed points") {
  const ActivationModel paper{ActivationLaw::Paper2005, 0.01, 0.04};
  const ActivationModel thelen{ActivationLaw::Thelen2003, 0.01, 0.04};
  // full excitation from rest: Eq 5 gives tau = tau_a; Thelen tau_a (0.5 + 0) = 5 ms
  CHECK(calcActivationRate(paper, 1.0, 0.0) == Approx(100.0));
  CHECK(calcActivationRate(thelen, 1.0, 0.0) == Approx(200.0));
  // switching off when fully active: tau_d; Thelen tau_d / (0.5 + 1.5) = 20 ms
  CHECK(calcActivationRate(paper, 0.0, 1.0) == Approx(-25.0));
  CHECK(calcActivationRate(thelen, 0.0, 1.0) == Approx(-50.0));
  // Eq 5 at u = 0.5 >= a = 0.2: tau = (0.01 - 0.04) 0.5 + 0.04 = 0.025 s
  CHECK(calcActivationRate(paper, 0.5, 0.2) == Approx(0.3 / 0.025));
}

TEST_CASE("activation after a constant excitation agrees with integrating the ODE") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (ActivationLaw law : {ActivationLaw::Paper2005, ActivationLaw::Thelen2003}) {
    for (int trial = 0; trial < 40; ++trial) {
      const ActivationModel dyn{law, 0.005 + 0.02 * unit(rng), 0.02 + 0.04 * unit(rng)};
      const double u = unit(rng), a0 = unit(rng), T = 0.001 + 0.019 * unit(rng);
      INFO("law " << int(law) << " u " << u << " a0 " << a0 << " T " << T);
      CHECK(calcActivationAfter(dyn, u, a0, T) ==
            Approx(integrate(law, dyn.activation_time_constant, dyn.deactivation_time_constant,
                             u, a0, T))
                .margin(kIntegrationTolerance));
    }
  }
}

TEST_CASE("the synthesised excitation reaches the desired activation at the period's end") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int reached = 0, saturated = 0;
  for (ActivationLaw law : {ActivationLaw::Paper2005, ActivationLaw::Thelen2003}) {
    for (double T : {0.001, 0.005, 0.01, 0.02}) {
      for (int trial = 0; trial < 40; ++trial) {
        const ActivationModel dyn{law, 0.01, 0.04};
        const double a0 = 0.01 + 0.98 * unit(rng);
        const double a_d = 0.01 + 0.98 * unit(rng);
        INFO("law " << int(law) << " T " << T << " a0 " << a0 << " a_d " << a_d);
        const ExcitationResult result = calcExcitation(dyn, a0, a_d, T);
        REQUIRE(result.excitation >= 0.0);
        REQUIRE(result.excitation <= 1.0);
        const double a_T = integrate(law, 0.01, 0.04, result.excitation, a0, T);
        if (!result.saturated) {
          ++reached;
          CHECK(a_T == Approx(a_d).margin(kIntegrationTolerance));
        } else {
          // saturated: the bound excitation falls short, on the side of a0
          ++saturated;
          CHECK(result.excitation == (a_d > a0 ? 1.0 : 0.0));
          if (a_d > a0) CHECK(a_T < a_d);
          if (a_d < a0) CHECK(a_T > a_d);
        }
      }
    }
  }
  // both outcomes occur with these periods (short periods cannot reach far targets)
  CHECK(reached > 0);
  CHECK(saturated > 0);
}

TEST_CASE("holding the activation needs an excitation equal to it") {
  for (ActivationLaw law : {ActivationLaw::Paper2005, ActivationLaw::Thelen2003}) {
    const ExcitationResult result = calcExcitation({law, 0.01, 0.04}, 0.3, 0.3, 0.01);
    CHECK(result.excitation == 0.3);
    CHECK_FALSE(result.saturated);
  }
}

TEST_CASE("Paper2005 deactivation inverts in closed form") {
  // a(T) = u + (a0 - u) e^{-T/tau_d}: a0 = 0.5 -> a_d = 0.4 in T = 10 ms, tau_d = 40 ms
  const double E = std::exp(-0.25);
  const ExcitationResult result = calcExcitation({ActivationLaw::Paper2005, 0.01, 0.04}, 0.5, 0.4, 0.01);
  CHECK(result.excitation == Approx((0.4 - 0.5 * E) / (1 - E)).epsilon(1e-14));
}

TEST_CASE("excitations for many muscles count the saturated ones") {
  const std::vector<ActivationModel> dyn(3, ActivationModel{ActivationLaw::Thelen2003, 0.01, 0.04});
  VectorX a(3), a_d(3), u;
  a << 0.1, 0.5, 0.9;
  a_d << 0.2, 0.5, 0.0;  // the last cannot reach 0 in finite time: saturates at u = 0
  const int saturated = calcExcitations(dyn, a, a_d, 0.01, u);
  CHECK(saturated == 1);
  CHECK(u(1) == 0.5);
  CHECK(u(2) == 0.0);
  CHECK(integrate(ActivationLaw::Thelen2003, 0.01, 0.04, u(0), 0.1, 0.01) ==
        Approx(0.2).margin(kIntegrationTolerance));
}

}  // namespace myospace

namespace myospace {

TEST_CASE("the activation rate is the plant's (lib/muscle ActivationDynamics), a_min included") {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> unit(-0.05, 1.05);  // also outside [a_min, 1]
  for (ActivationLaw law : {ActivationLaw::Paper2005, ActivationLaw::Thelen2003}) {
    const ActivationDynamics plant(law, 0.012, 0.045, 0.02);
    const ActivationModel model{law, 0.012, 0.045, 0.02};
    for (int trial = 0; trial < 200; ++trial) {
      const double u = unit(rng), a = unit(rng);
      CHECK(calcActivationRate(model, u, a) ==
            Approx(plant.calcActivationRate(a, u)).epsilon(1e-14).margin(1e-12));
    }
  }
}

TEST_CASE("excitations stay in [a_min, 1]; targets below a_min saturate there") {
  const ActivationModel model{ActivationLaw::Thelen2003, 0.01, 0.04, 0.05};
  const ExcitationResult below = calcExcitation(model, 0.3, 0.02, 0.01);
  CHECK(below.saturated);
  CHECK(below.excitation == 0.05);
  // a reachable fall ends where it should, and its excitation is >= a_min
  const ExcitationResult fall = calcExcitation(model, 0.3, 0.25, 0.01);
  CHECK_FALSE(fall.saturated);
  CHECK(fall.excitation >= 0.05);
  CHECK(calcActivationAfter(model, fall.excitation, 0.3, 0.01) == Approx(0.25).margin(1e-12));
}

}  // namespace myospace
