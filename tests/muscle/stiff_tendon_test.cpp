// Tests of the stiff-tendon model (lib/muscle/stiff_tendon.h).

#include "muscle/stiff_tendon.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace myospace;

namespace {

MuscleParameters stiffMuscle(MuscleFamily family) {
  MuscleParameters p;
  p.family = family;
  p.tendon = TendonModel::Stiff;
  p.max_isometric_force = 800;
  p.optimal_fiber_length = 0.12;
  p.tendon_slack_length = 0.25;
  p.pennation_angle_at_optimal = 0.25;
  return p;
}

}  // namespace

TEST_CASE("Stiff-tendon force is affine in activation: f_T = f_P + K_f a (paper Eq 11-14)") {
  for (MuscleFamily family : {MuscleFamily::Thelen2003, MuscleFamily::Millard2012, MuscleFamily::DeGrooteFregly2016}) {
    const Musculotendon m(stiffMuscle(family), "m");
    for (double l : {0.32, 0.36, 0.40})
      for (double l_dot : {-0.3, 0.0, 0.4}) {
        const ContractionInfo at0 = calcStiffTendonContraction(m, 0.0, l, l_dot);
        for (double a : {0.1, 0.6, 1.0}) {
          const ContractionInfo c = calcStiffTendonContraction(m, a, l, l_dot);
          if (c.fiber_force <= 0) continue;  // the tension clamp, documented
          INFO("a = " << a << " l = " << l << " l_dot = " << l_dot);
          CHECK(c.tendon_force == Approx(c.passive_force_along_tendon + c.force_activation_gain * a).epsilon(1e-14));
          CHECK(c.force_activation_gain == Approx(c.saturation_force * c.cos_pennation).epsilon(1e-15));
          // gains do not depend on activation (same state at a = 0)
          CHECK(c.force_activation_gain == Approx(at0.force_activation_gain).epsilon(1e-15));
        }
      }
  }
}

TEST_CASE("Stiff-tendon fibre kinematics follow the path: l_M cos(alpha) = l - l_T^s, v_M = l_dot cos(alpha)") {
  const Musculotendon m(stiffMuscle(MuscleFamily::Millard2012), "m");
  const double h = m.getPennation().getHeight();
  for (double l = 0.30; l < 0.45; l += 0.01) {
    const ContractionInfo c = calcStiffTendonContraction(m, 0.5, l, 0.2);
    CHECK(c.fiber_length * c.cos_pennation == Approx(l - 0.25).epsilon(1e-14));
    CHECK(c.fiber_length * std::sin(c.pennation_angle) == Approx(h).epsilon(1e-14));
    CHECK(c.tendon_length == Approx(0.25).epsilon(1e-14));
    // independent: v_M = d l_M(l)/dl * l_dot by central differences of the kinematics
    const double dl = 1e-7;
    const double dlm = (calcStiffTendonContraction(m, 0.5, l + dl, 0).fiber_length -
                        calcStiffTendonContraction(m, 0.5, l - dl, 0).fiber_length) / (2 * dl);
    CHECK(c.fiber_velocity == Approx(dlm * 0.2).epsilon(1e-7));
  }
}

TEST_CASE("Stiff-tendon Millard force carries the fibre damping in f_P") {
  const Musculotendon m(stiffMuscle(MuscleFamily::Millard2012), "m");
  const ContractionInfo c = calcStiffTendonContraction(m, 0.3, 0.37, 0.5);
  CHECK(c.damping_force == Approx(800 * 0.1 * c.norm_fiber_velocity).epsilon(1e-15));
  CHECK(c.passive_force_along_tendon ==
        Approx((c.passive_fiber_force + c.damping_force) * c.cos_pennation).epsilon(1e-15));
}

TEST_CASE("Stiff-tendon Thelen uses the full-activation force-velocity curve") {
  const Musculotendon m(stiffMuscle(MuscleFamily::Thelen2003), "t");
  const ContractionInfo c = calcStiffTendonContraction(m, 0.2, 0.37, -0.3);
  CHECK(c.force_velocity == Approx(m.getThelenCurves().calcForceVelocity(c.norm_fiber_velocity, 1.0).value));
  // isometric: f_V = 1
  CHECK(calcStiffTendonContraction(m, 0.2, 0.37, 0.0).force_velocity == 1.0);
}

TEST_CASE("A path too short for the fibre leaves it at its minimum length, slack and force-free") {
  for (MuscleFamily family : {MuscleFamily::Thelen2003, MuscleFamily::Millard2012, MuscleFamily::DeGrooteFregly2016}) {
    const Musculotendon m(stiffMuscle(family), "m");
    for (double l_dot : {-1.0, 0.0, 1.0}) {
      const ContractionInfo c = calcStiffTendonContraction(m, 1.0, 0.2, l_dot);
      CHECK(c.fiber_length == m.getMinimumFiberLength());
      CHECK(c.fiber_clamped);
      CHECK(c.tendon_force == 0.0);
      CHECK(c.fiber_velocity == 0.0);
      CHECK(std::isfinite(c.force_activation_gain));
    }
  }
}

TEST_CASE("Fast shortening cannot make a stiff-tendon Millard muscle push") {
  const Musculotendon m(stiffMuscle(MuscleFamily::Millard2012), "m");
  // shortening beyond v_max: f_V = 0 and the damping force is negative
  const ContractionInfo c = calcStiffTendonContraction(m, 0.01, 0.36, -5.0);
  CHECK(c.tendon_force == 0.0);
  CHECK(c.fiber_force == 0.0);
  CHECK(c.active_fiber_force + c.passive_fiber_force + c.damping_force == Approx(0.0).margin(1e-12));
}
