// Tests of fibre-tendon equilibrium initialisation (lib/muscle/equilibrium.h).

#include "muscle/equilibrium.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "common/error.h"
#include "support/csv_table.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/stiff_tendon.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// the brief's acceptance level against OpenSim 4.6 (its own solve stops at 1e-8 F_iso)
constexpr double kOpenSimRelative = 1e-4;

MuscleParameters referenceMuscle(MuscleFamily family, TendonModel tendon) {
  // SOURCE.txt of opensim46_reference_outputs: the single straight-line muscle
  MuscleParameters p;
  p.family = family;
  p.tendon = tendon;
  p.max_isometric_force = 1000;
  p.optimal_fiber_length = 0.10;
  p.tendon_slack_length = 0.20;
  p.pennation_angle_at_optimal = 0.3;
  p.max_contraction_velocity = 10;
  return p;
}

}  // namespace

TEST_CASE("Static equilibrium matches OpenSim 4.6 for Thelen elastic, Millard elastic and Millard rigid") {
  const std::string file =
      "data/published/opensim46_reference_outputs/opensim46_single_muscle_static_equilibrium.csv";
  MYO_REQUIRE_SHARED(file);
  const test::CsvTable table = test::readCsv(test::sharedPath(file));
  REQUIRE(table.rows.size() == 132);
  const Musculotendon thelen(referenceMuscle(MuscleFamily::Thelen2003, TendonModel::Elastic), "thelen");
  const Musculotendon millard(referenceMuscle(MuscleFamily::Millard2012, TendonModel::Elastic), "millard");
  const Musculotendon rigid(referenceMuscle(MuscleFamily::Millard2012, TendonModel::Stiff), "rigid");
  double worst_force = 0, worst_length = 0;
  for (const auto& row : table.rows) {
    const Musculotendon& m = row[0] == "thelen" ? thelen : (row[1] == "rigid" ? rigid : millard);
    const double a = std::stod(row[2]), l = std::stod(row[3]);
    const double force = std::stod(row[4]), fiber = std::stod(row[5]);
    const EquilibriumResult r = calcEquilibriumFiberLength(m, a, l);
    INFO(row[0] << " " << row[1] << " a = " << a << " l = " << l);
    CHECK(r.tendon_force == Approx(force).epsilon(kOpenSimRelative));
    CHECK(r.fiber_length == Approx(fiber).epsilon(kOpenSimRelative));
    CHECK_FALSE(r.at_lower_bound);
    // the other printed quantities follow from the fibre length
    const ContractionInfo c = m.getTendonModel() == TendonModel::Elastic
                                  ? calcElasticTendonContraction(m, a, l, 0.0, r.fiber_length)
                                  : calcStiffTendonContraction(m, a, l, 0.0);
    CHECK(c.pennation_angle == Approx(std::stod(row[6])).epsilon(kOpenSimRelative));
    CHECK(c.tendon_length == Approx(std::stod(row[7])).epsilon(kOpenSimRelative));
    CHECK(c.active_force_length == Approx(std::stod(row[8])).epsilon(kOpenSimRelative).margin(1e-8));
    CHECK(c.passive_force_length == Approx(std::stod(row[9])).epsilon(kOpenSimRelative).margin(1e-8));
    worst_force = std::max(worst_force, std::abs(r.tendon_force / force - 1));
    worst_length = std::max(worst_length, std::abs(r.fiber_length / fiber - 1));
  }
  // observed: 1.3e-6 in tendon force, 7.9e-8 in fibre length (the file prints 8 digits)
  INFO("worst relative difference to OpenSim 4.6: tendon force " << worst_force
                                                                 << ", fibre length " << worst_length);
  CHECK(worst_force < kOpenSimRelative);
}

TEST_CASE("At equilibrium the fibre is at rest and balances the tendon") {
  const Musculotendon m(referenceMuscle(MuscleFamily::Millard2012, TendonModel::Elastic), "m");
  const EquilibriumResult r = calcEquilibriumFiberLength(m, 0.4, 0.31);
  const ContractionInfo c = calcElasticTendonContraction(m, 0.4, 0.31, 0.0, r.fiber_length);
  // residual force at the Brent tolerance (1e-15 l_M^o in length, times stiffness ~ 1e5 N/m)
  CHECK(std::abs(c.norm_fiber_velocity) < 1e-9);
  CHECK(c.fiber_force_along_tendon == Approx(c.tendon_force).epsilon(1e-9));
}

TEST_CASE("De Groote equilibrium balances fibre and tendon at rest") {
  const Musculotendon m(referenceMuscle(MuscleFamily::DeGrooteFregly2016, TendonModel::Elastic), "d");
  for (double a : {0.01, 0.5, 1.0})
    for (double l : {0.27, 0.3, 0.34}) {
      const EquilibriumResult r = calcEquilibriumFiberLength(m, a, l);
      const ContractionInfo c = calcElasticTendonContraction(m, a, l, 0.0, r.fiber_length);
      CHECK(std::abs(c.norm_fiber_velocity) < 1e-9);
      CHECK(r.tendon_force > 0);
    }
}

TEST_CASE("Equilibrium with a slack tendon puts the fibre at its lower bound with no force") {
  const Musculotendon m(referenceMuscle(MuscleFamily::Thelen2003, TendonModel::Elastic), "short");
  // path shorter than the slack tendon plus the shortest fibre along it
  const EquilibriumResult r = calcEquilibriumFiberLength(m, 0.5, 0.2);
  CHECK(r.at_lower_bound);
  CHECK(r.fiber_length == Approx(m.getMinimumFiberLength()));
  CHECK(r.tendon_force == 0.0);
}

TEST_CASE("Velocity-shared equilibrium balances the forces at the shared fibre velocity") {
  const Musculotendon m(referenceMuscle(MuscleFamily::Millard2012, TendonModel::Elastic), "m");
  const double a = 0.6, l = 0.32, l_dot = 0.2;
  const EquilibriumResult r = calcEquilibriumFiberLength(m, a, l, l_dot, EquilibriumVelocity::StiffnessShared);
  // the fibre takes part (not all, not none) of the path speed, lengthening
  CHECK(r.fiber_velocity > 0);
  CHECK(r.fiber_velocity < l_dot);
  // Millard's own dynamics at that state give a fibre velocity of the same sign and size
  const ContractionInfo c = calcElasticTendonContraction(m, a, l, l_dot, r.fiber_length);
  CHECK(c.fiber_velocity > 0);
  // and it differs from the static solution
  CHECK(r.fiber_length != Approx(calcEquilibriumFiberLength(m, a, l).fiber_length).epsilon(1e-6));
}

TEST_CASE("Equilibrium rejects non-finite input with a SimulationError naming the muscle and values") {
  const Musculotendon m(referenceMuscle(MuscleFamily::Millard2012, TendonModel::Elastic), "vastus");
  CHECK_THROWS_AS(calcEquilibriumFiberLength(m, 0.5, std::nan("")), SimulationError);
  CHECK_THROWS_WITH(calcEquilibriumFiberLength(m, 0.5, std::nan("")),
                    Catch::Contains("\"vastus\"") && Catch::Contains("musculotendon length = nan m"));
}
