// Tests of the compiled single muscle (lib/muscle/musculotendon.h).

#include "muscle/musculotendon.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace myospace;

namespace {
MuscleParameters base(MuscleFamily family) {
  MuscleParameters p;
  p.family = family;
  p.optimal_fiber_length = 0.1;
  p.pennation_angle_at_optimal = 0.3;
  return p;
}
}  // namespace

TEST_CASE("The minimum fibre length follows OpenSim's rule for each family") {
  const double pennation_minimum = 0.1 * std::sin(0.3) / std::sin(std::acos(0.1));
  CHECK(Musculotendon(base(MuscleFamily::Thelen2003)).getMinimumFiberLength() ==
        Approx(pennation_minimum).epsilon(1e-15));
  // Millard: also no shorter than min_norm_active_fiber_length l_M^o (0.4441 l_M^o here)
  CHECK(Musculotendon(base(MuscleFamily::Millard2012)).getMinimumFiberLength() ==
        Approx(0.04441).epsilon(1e-15));
  // unpennated Thelen: 0, as OpenSim 4.6 (h / sin(alpha_max) with h = 0)
  MuscleParameters straight = base(MuscleFamily::Thelen2003);
  straight.pennation_angle_at_optimal = 0;
  CHECK(Musculotendon(straight).getMinimumFiberLength() == 0.0);
}

TEST_CASE("Millard's formulation and damping follow OpenSim's 0.001 threshold") {
  MuscleParameters p = base(MuscleFamily::Millard2012);
  CHECK(Musculotendon::selectMillardFormulation(p) == MillardFormulation::Damped);
  CHECK(Musculotendon(p).getFiberDamping() == 0.1);
  p.millard.fiber_damping = 0.0005;  // below the threshold: classic Hill, no damping
  CHECK(Musculotendon::selectMillardFormulation(p) == MillardFormulation::ClassicHill);
  CHECK(Musculotendon(p).getFiberDamping() == 0.0);
  p.tendon = TendonModel::Stiff;  // a rigid tendon always uses the damped curve set
  CHECK(Musculotendon::selectMillardFormulation(p) == MillardFormulation::Damped);
  CHECK(Musculotendon(p).getFiberDamping() == 0.0);
}

TEST_CASE("Curve evaluation dispatches to the muscle's family") {
  const Musculotendon thelen(base(MuscleFamily::Thelen2003));
  CHECK(thelen.calcActiveForceLength(1.2).value == Approx(std::exp(-0.04 / 0.45)).epsilon(1e-14));
  CHECK(thelen.getFiberDamping() == 0.0);
  const Musculotendon millard(base(MuscleFamily::Millard2012));
  CHECK(millard.calcActiveForceLength(1.2).value ==
        millard.getMillardCurves().getActiveForceLength().calcValue(1.2));
  CHECK(millard.calcForceVelocity(0.3, 0.2).value ==
        millard.getMillardCurves().getForceVelocity().calcValue(0.3));
  CHECK(millard.getMaxFiberVelocity() == Approx(1.0));  // 10 l_M^o/s * 0.1 m
}

TEST_CASE("A De Groote muscle's minimum fibre length is the curves' lower domain end") {
  const MuscleParameters p = base(MuscleFamily::DeGrooteFregly2016);
  CHECK_NOTHROW(Musculotendon(p, "gastroc"));
  MuscleParameters straight = p;
  straight.pennation_angle_at_optimal = 0;
  CHECK(Musculotendon(straight).getMinimumFiberLength() == Approx(0.02).epsilon(1e-15));  // 0.2 l_M^o
  // parameters the numerics cannot use are the Model's to reject, with file:line
  // (tests/model/model_test.cpp); the constructor only demands what the Model guarantees
}
