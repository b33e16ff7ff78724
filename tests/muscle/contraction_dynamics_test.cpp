// Tests of elastic-tendon contraction dynamics (lib/muscle/contraction_dynamics.h).

#include "muscle/contraction_dynamics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "common/error.h"

using namespace myospace;

namespace {

MuscleParameters muscle(MuscleFamily family, double damping = 0.1) {
  MuscleParameters p;
  p.family = family;
  p.max_isometric_force = 1000;
  p.optimal_fiber_length = 0.1;
  p.tendon_slack_length = 0.2;
  p.pennation_angle_at_optimal = 0.3;
  p.millard.fiber_damping = damping;
  return p;
}

bool allFinite(const ContractionInfo& c) {
  for (double v : {c.activation, c.fiber_length, c.norm_fiber_length, c.fiber_velocity,
                   c.norm_fiber_velocity, c.pennation_angle, c.cos_pennation, c.tendon_length,
                   c.tendon_strain, c.tendon_velocity, c.active_force_length, c.passive_force_length,
                   c.force_velocity, c.active_fiber_force, c.passive_fiber_force, c.damping_force,
                   c.fiber_force, c.fiber_force_along_tendon, c.tendon_force, c.norm_tendon_force,
                   c.saturation_force, c.force_activation_gain, c.passive_force_along_tendon})
    if (!std::isfinite(v)) return false;
  return true;
}

// the elastic formulations
std::vector<Musculotendon> elasticMuscles() {
  MuscleParameters degroote_damped = muscle(MuscleFamily::DeGrooteFregly2016);
  degroote_damped.degroote.fiber_damping = 0.01;
  return {Musculotendon(muscle(MuscleFamily::Thelen2003), "thelen"),
          Musculotendon(muscle(MuscleFamily::Millard2012), "millard damped"),
          Musculotendon(muscle(MuscleFamily::Millard2012, 0.0), "millard classic"),
          Musculotendon(muscle(MuscleFamily::DeGrooteFregly2016), "degroote"),
          Musculotendon(degroote_damped, "degroote damped")};
}

}  // namespace

TEST_CASE("Elastic contraction balances fibre and tendon force along the tendon (paper Eq 7)") {
  for (const Musculotendon& m : elasticMuscles())
    for (double a : {0.05, 0.5, 1.0})
      for (double l_m : {0.07, 0.1, 0.13})
        for (double l : {0.28, 0.3, 0.32}) {
          const ContractionInfo c = calcElasticTendonContraction(m, a, l, 0.0, l_m);
          INFO(m.getName() << " a = " << a << " l_M = " << l_m << " l = " << l);
          REQUIRE_FALSE(c.fiber_clamped);
          // solves are converged to ~1e-15 relative; 1e-9 N on forces of ~1e2-1e3 N
          CHECK(c.fiber_force_along_tendon == Approx(c.tendon_force).margin(1e-9));
          CHECK(c.tendon_length == Approx(l - l_m * std::cos(c.pennation_angle)).margin(1e-15));
          CHECK(c.fiber_velocity == Approx(c.norm_fiber_velocity * 10 * 0.1).epsilon(1e-15));
        }
}

TEST_CASE("Millard's damped fibre velocity equals an independent bisection on the velocity") {
  const Musculotendon m(muscle(MuscleFamily::Millard2012), "m");
  const QuinticBezierCurve& fv = m.getMillardCurves().getForceVelocity();
  const double beta = 0.1;
  for (double afl : {0.0, 0.01, 0.3, 1.0})
    for (double target : {-0.5, 0.0, 0.2, 0.7, 1.0, 1.3, 1.6, 3.0}) {
      // bisection on g(v) = afl fV(v) + beta v - target over a bracket wide enough for every case
      double lo = -100, hi = 100;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (afl * fv.calcValue(mid) + beta * mid - target < 0 ? lo : hi) = mid;
      }
      const DampedVelocity s = solveDampedNormFiberVelocity(fv, afl, beta, target);
      INFO("a f_L = " << afl << ", target = " << target);
      CHECK(s.norm_fiber_velocity == Approx(0.5 * (lo + hi)).margin(1e-12));
      CHECK(s.force_velocity == Approx(fv.calcValue(s.norm_fiber_velocity)).margin(1e-12));
    }
}

TEST_CASE("Thelen's fibre velocity is Thelen Eq 6-7 at the force-balance multiplier") {
  const Musculotendon m(muscle(MuscleFamily::Thelen2003), "t");
  const double a = 0.3, l = 0.305, l_m = 0.095;
  const ContractionInfo c = calcElasticTendonContraction(m, a, l, 0.0, l_m);
  const double fv = (c.tendon_force / 1000 / c.cos_pennation - c.passive_force_length) /
                    (a * c.active_force_length);
  CHECK(c.force_velocity == Approx(fv).epsilon(1e-13));
  CHECK(c.norm_fiber_velocity ==
        Approx(m.getThelenCurves().calcNormFiberVelocity(fv, a).value).epsilon(1e-13));
}

TEST_CASE("De Groote's damped fibre velocity satisfies the damped force balance") {
  MuscleParameters p = muscle(MuscleFamily::DeGrooteFregly2016);
  p.degroote.fiber_damping = 0.02;
  const Musculotendon m(p, "d");
  for (double l : {0.3, 0.31, 0.33}) {
    const ContractionInfo c = calcElasticTendonContraction(m, 0.4, l, 0.0, 0.1);
    REQUIRE(c.norm_tendon_force > 0);
    const double f_v = m.getDeGrooteCurves().calcForceVelocity(c.norm_fiber_velocity).value;
    CHECK(c.force_velocity == Approx(f_v).epsilon(1e-14));
    CHECK((0.4 * c.active_force_length * f_v + c.passive_force_length + 0.02 * c.norm_fiber_velocity) *
              c.cos_pennation == Approx(c.norm_tendon_force).epsilon(1e-12).margin(1e-14));
  }
}

TEST_CASE("Classic Millard's fibre velocity inverts the force-velocity curve") {
  const Musculotendon m(muscle(MuscleFamily::Millard2012, 0.0), "classic");
  REQUIRE(m.getMillardFormulation() == MillardFormulation::ClassicHill);
  const ContractionInfo c = calcElasticTendonContraction(m, 0.5, 0.3, 0.0, 0.1);
  REQUIRE(std::abs(c.norm_fiber_velocity) < 0.9);  // where the two curves are exact inverses
  CHECK(m.getMillardCurves().getForceVelocity().calcValue(c.norm_fiber_velocity) ==
        Approx(c.force_velocity).epsilon(1e-12));
}

TEST_CASE("Elastic contraction stays finite at zero activation, tiny fibres and extreme paths") {
  std::vector<Musculotendon> muscles = elasticMuscles();
  MuscleParameters steep = muscle(MuscleFamily::Millard2012);
  steep.pennation_angle_at_optimal = 1.5;  // near 90 degrees
  steep.max_pennation_angle = 1.55;
  muscles.emplace_back(steep, "steep millard");
  steep.family = MuscleFamily::Thelen2003;
  muscles.emplace_back(steep, "steep thelen");
  MuscleParameters zero_min = muscle(MuscleFamily::Millard2012);
  zero_min.minimum_activation = 0.0;  // allowed for the damped model
  muscles.emplace_back(zero_min, "millard a_min 0");
  steep.family = MuscleFamily::DeGrooteFregly2016;
  muscles.emplace_back(steep, "steep degroote");
  for (const Musculotendon& m : muscles)
    for (double a : {-1.0, 0.0, 1e-9, 0.5, 1.0, 3.0})
      for (double l : {0.0, 0.1, 0.2, 0.3, 0.5, 5.0})
        for (double l_dot : {-100.0, 0.0, 100.0})
          for (double l_m : {-1.0, 0.0, 1e-12, 0.01, 0.1, 0.3, 10.0}) {
            const ContractionInfo c = calcElasticTendonContraction(m, a, l, l_dot, l_m);
            INFO(m.getName() << " a = " << a << " l = " << l << " l_dot = " << l_dot << " l_M = " << l_m);
            CHECK(allFinite(c));
            CHECK(c.cos_pennation > 0.0);
            CHECK(c.tendon_force >= 0.0);
          }
}

TEST_CASE("A fibre at its minimum length that would shorten is held with no fibre force") {
  const Musculotendon m(muscle(MuscleFamily::Millard2012), "m");
  // very long path: the tendon pulls hard, yet the fibre sits at its minimum length
  const double l_min = m.getMinimumFiberLength();
  const ContractionInfo stretched = calcElasticTendonContraction(m, 1.0, 0.35, 0.0, l_min);
  CHECK_FALSE(stretched.fiber_clamped);  // the tendon pulls it longer
  CHECK(stretched.fiber_velocity > 0);
  const ContractionInfo slack = calcElasticTendonContraction(m, 1.0, 0.21, 0.0, l_min);
  CHECK(slack.fiber_clamped);  // a taut-enough fibre would shorten further: held
  CHECK(slack.fiber_velocity == 0.0);
  CHECK(slack.fiber_force == 0.0);
  CHECK(slack.force_velocity == 1.0);
}

TEST_CASE("An unpennated Thelen fibre shortens to zero length and is held there as in OpenSim 4.6") {
  // gait2392's gem_r; reference: OpenSim 4.6 Thelen2003Muscle, activation 0.5, path speed 0
  // (validation/reference/generate_osim_thelen_minimum_length.py)
  MuscleParameters p;
  p.family = MuscleFamily::Thelen2003;
  p.max_isometric_force = 164;
  p.optimal_fiber_length = 0.024;
  p.tendon_slack_length = 0.039;
  p.pennation_angle_at_optimal = 0;
  p.max_contraction_velocity = 10;
  p.thelen.tendon_strain_at_max_force = 0.033;
  p.thelen.active_force_length_width = 0.5;
  p.thelen.passive_force_length_shape = 4;
  p.thelen.force_velocity_shape = 0.3;
  p.thelen.max_lengthening_force = 1.8;
  const Musculotendon m(p, "gem_r");
  REQUIRE(m.getMinimumFiberLength() == 0.0);  // OpenSim: 0
  constexpr double kRel = 1e-12;
  struct Row {
    double l, l_m, length, velocity, tendon_force, fiber_force, fal, tendon_length;
  };
  const Row rows[] = {
      // taut tendon at zero length (and below it: evaluated at 0): the tendon pulls it longer
      {0.03978, 0.0, 0, 4.3520301745208219, 53.407208452080432, 53.407208452080432,
       0.1353352832366127, 0.03978},
      {0.03978, -1e-4, 0, 4.3520301745208219, 53.407208452080432, 53.407208452080432,
       0.1353352832366127, 0.03978},
      // slack tendon at zero length: held, no force
      {0.038, 0.0, 0, 0, 0, 0, 0.1353352832366127, 0.038},
      // 1e-4 m (below the former 0.01 l_M^o floor, 2.4e-4 m): still free, shortening at
      // (0.25 + 0.75 a) v_max l_M^o
      {0.038, 1e-4, 1e-4, -0.14999999999999999, 0, 0, 0.13760499468544957, 0.0379},
      {0.03978, 1e-4, 1e-4, 2.0745898625389354, 35.511424389139336, 35.511424389139336,
       0.13760499468544957, 0.03968},
  };
  for (const Row& r : rows) {
    INFO("l = " << r.l << " l_M state = " << r.l_m);
    const ContractionInfo c = calcElasticTendonContraction(m, 0.5, r.l, 0.0, r.l_m);
    CHECK(c.fiber_length == Approx(r.length).margin(1e-18));
    CHECK(c.fiber_velocity == Approx(r.velocity).epsilon(kRel).margin(1e-15));
    CHECK(c.tendon_force == Approx(r.tendon_force).epsilon(kRel).margin(1e-12));
    CHECK(c.fiber_force == Approx(r.fiber_force).epsilon(kRel).margin(1e-12));
    CHECK(c.active_force_length == Approx(r.fal).epsilon(kRel));
    CHECK(c.tendon_length == Approx(r.tendon_length).epsilon(kRel));
    CHECK(c.fiber_clamped == (r.velocity == 0));
  }
}

TEST_CASE("Zero-activation Millard fibres move at the damping-limited speed") {
  MuscleParameters p = muscle(MuscleFamily::Millard2012);
  p.minimum_activation = 0.0;
  const Musculotendon m(p, "m");
  // no active force and no passive force below optimal length: beta v~ = f_T / cos(alpha)
  const ContractionInfo c = calcElasticTendonContraction(m, 0.0, 0.3, 0.0, 0.09);
  REQUIRE(c.passive_force_length == 0.0);
  CHECK(c.norm_fiber_velocity * 0.1 == Approx(c.norm_tendon_force / c.cos_pennation).epsilon(1e-12));
}

TEST_CASE("The muscles that invert f_V (and so need a_min >= 0.01) are the undamped elastic ones") {
  // musculotendon.h: Thelen2003 always; Millard2012 below fiber_damping 0.001 (classic
  // Hill); De Groote at fiber_damping 0; never with a stiff tendon (v comes from l(q)).
  // The Model rejects a_min < 0.01 for exactly these (tests/model/model_test.cpp).
  CHECK(invertsForceVelocity(muscle(MuscleFamily::Thelen2003)));
  CHECK(invertsForceVelocity(muscle(MuscleFamily::Millard2012, 0.0)));
  CHECK(invertsForceVelocity(muscle(MuscleFamily::Millard2012, 0.0009)));
  CHECK_FALSE(invertsForceVelocity(muscle(MuscleFamily::Millard2012, 0.001)));
  MuscleParameters degroote = muscle(MuscleFamily::DeGrooteFregly2016);
  CHECK(invertsForceVelocity(degroote));  // De Groote fiber_damping defaults to 0 (OpenSim)
  degroote.degroote.fiber_damping = 0.01;
  CHECK_FALSE(invertsForceVelocity(degroote));
  MuscleParameters stiff = muscle(MuscleFamily::Thelen2003);
  stiff.tendon = TendonModel::Stiff;
  CHECK_FALSE(invertsForceVelocity(stiff));
  // a stiff-tendon Thelen muscle may have zero minimum activation
  stiff.minimum_activation = 0.0;
  CHECK_NOTHROW(Musculotendon(stiff, "z"));
}
