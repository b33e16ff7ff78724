// The OpenSim 4.6 constant-activation sinusoidal stretch benchmark, integrated here with the
// single-muscle ODE of lib/muscle (an accuracy test of the contraction dynamics).

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/math.h"
#include "support/csv_table.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/equilibrium.h"
#include "muscle/stiff_tendon.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// RMS tendon-force difference over t in [1, 2], fraction of F_iso. The brief accepts 1%;
// we hold 1e-5: OpenSim integrated at accuracy 1e-8 and printed 8 decimals, our RK4 error is
// ~1e-9, so anything above ~1e-6 means different dynamics (observed: 2e-8 to 1.1e-6)
constexpr double kRmsTolerance = 1e-5;

// SOURCE.txt: Fiso = 1 N, lopt = 0.02 m, alpha0 = 30 deg, lts = 0.20 m, vmax = 10 lopt/s
MuscleParameters benchmarkMuscle(MuscleFamily family, TendonModel tendon) {
  MuscleParameters p;
  p.family = family;
  p.tendon = tendon;
  p.max_isometric_force = 1.0;
  p.optimal_fiber_length = 0.02;
  p.tendon_slack_length = 0.20;
  p.pennation_angle_at_optimal = 30.0 * kPi / 180.0;
  p.max_contraction_velocity = 10.0;
  return p;
}

// l(t) = lp0 + 0.5 lopt sin(2 pi t), lp0 = lopt cos(alpha0) + lts
double pathLength(double t) { return 0.02 * std::cos(kPi / 6) + 0.2 + 0.01 * std::sin(2 * kPi * t); }
double pathSpeed(double t) { return 0.01 * 2 * kPi * std::cos(2 * kPi * t); }

// tendon force at the output times 0, 0.01, ..., 2: RK4 on dl_M/dt (elastic) or the
// algebraic stiff-tendon force (rigid), activation held constant
std::vector<double> simulate(const Musculotendon& m, double a) {
  std::vector<double> force;
  if (m.getTendonModel() == TendonModel::Stiff) {
    for (int k = 0; k <= 200; ++k)
      force.push_back(calcStiffTendonContraction(m, a, pathLength(k * 0.01), pathSpeed(k * 0.01)).tendon_force);
    return force;
  }
  // initial fibre length: static equilibrium at t = 0, as OpenSim's equilibrateMuscles
  double l_m = calcEquilibriumFiberLength(m, a, pathLength(0)).fiber_length;
  auto rate = [&](double t, double x) {
    return calcElasticTendonContraction(m, a, pathLength(t), pathSpeed(t), x).fiber_velocity;
  };
  // RK4, h = 1e-4 s: fastest fibre mode ~ -300/s, h*|lambda| = 0.03 (error ~ 1e-8 relative)
  const int steps_per_output = 100;
  const double h = 0.01 / steps_per_output;
  double t = 0;
  force.push_back(calcElasticTendonContraction(m, a, pathLength(0), pathSpeed(0), l_m).tendon_force);
  for (int k = 1; k <= 200; ++k) {
    for (int s = 0; s < steps_per_output; ++s) {
      const double k1 = rate(t, l_m);
      const double k2 = rate(t + 0.5 * h, l_m + 0.5 * h * k1);
      const double k3 = rate(t + 0.5 * h, l_m + 0.5 * h * k2);
      const double k4 = rate(t + h, l_m + h * k3);
      l_m += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += h;
    }
    t = k * 0.01;
    force.push_back(calcElasticTendonContraction(m, a, pathLength(t), pathSpeed(t), l_m).tendon_force);
  }
  return force;
}

}  // namespace

TEST_CASE("Sinusoidal stretch tendon force matches OpenSim 4.6 to 1e-5 F_iso RMS over t in [1, 2]") {
  const std::string file = "data/published/opensim46_reference_outputs/opensim46_sinusoidal_stretch_benchmark.csv";
  MYO_REQUIRE_SHARED(file);
  const test::CsvTable table = test::readCsv(test::sharedPath(file));
  REQUIRE(table.rows.size() == 9 * 201);
  // reference tendon force per (model, tendon, activation), in time order
  std::map<std::string, std::vector<double>> reference;
  for (const auto& row : table.rows) reference[row[0] + " " + row[1] + " " + row[2]].push_back(std::stod(row[5]));
  struct Case {
    MuscleFamily family;
    TendonModel tendon;
    std::string key;
  };
  const std::vector<Case> cases = {{MuscleFamily::Millard2012, TendonModel::Elastic, "millard elastic"},
                                   {MuscleFamily::Millard2012, TendonModel::Stiff, "millard rigid"},
                                   {MuscleFamily::Thelen2003, TendonModel::Elastic, "thelen elastic"}};
  for (const Case& c : cases) {
    const Musculotendon m(benchmarkMuscle(c.family, c.tendon), c.key);
    for (const std::string activation : {"0.1", "0.5", "1.0"}) {
      const std::vector<double>& expected = reference.at(c.key + " " + activation);
      REQUIRE(expected.size() == 201);
      const std::vector<double> force = simulate(m, std::stod(activation));
      double sum = 0;
      for (int k = 100; k <= 200; ++k) sum += (force[k] - expected[k]) * (force[k] - expected[k]);
      const double rms = std::sqrt(sum / 101);
      INFO(c.key << " a = " << activation << ": RMS tendon-force difference " << rms << " F_iso");
      CHECK(rms < kRmsTolerance);
    }
  }
}
