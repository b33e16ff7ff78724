#include "muscle/stiff_tendon.h"

#include <algorithm>

namespace myospace {

ContractionInfo calcStiffTendonContraction(const Musculotendon& muscle, double activation,
                                           double musculotendon_length, double musculotendon_speed) {
  const MuscleParameters& p = muscle.getParameters();
  const double f_iso = p.max_isometric_force;
  ContractionInfo out;
  const double a = muscle.getActivationDynamics().clampActivation(activation);
  out.activation = a;
  // fibre length from the path with the tendon at its slack length, clamped at the minimum
  const FixedWidthPennation& pennation_model = muscle.getPennation();
  const double l_m = std::max(
      pennation_model.calcFiberLength(musculotendon_length, p.tendon_slack_length),
      muscle.getMinimumFiberLength());
  const Pennation pen = pennation_model.calcPennation(l_m);
  out.fiber_length = l_m;
  out.norm_fiber_length = l_m / p.optimal_fiber_length;
  out.pennation_angle = pen.angle;
  out.cos_pennation = pen.cos;
  out.tendon_length = musculotendon_length - l_m * pen.cos;
  // a zero-length stiff tendon (no tendon) has no strain
  out.tendon_strain = p.tendon_slack_length > 0 ? out.tendon_length / p.tendon_slack_length - 1.0 : 0.0;
  // fibre velocity v_M = l_dot cos(alpha); zero while the tendon is slack
  const bool buckled = out.tendon_length < p.tendon_slack_length * (1.0 - 1e-12);
  double v_norm = buckled ? 0.0 : musculotendon_speed * pen.cos / muscle.getMaxFiberVelocity();
  out.fiber_clamped = l_m <= muscle.getMinimumFiberLength() && v_norm <= 0;
  if (out.fiber_clamped) v_norm = 0.0;
  // multipliers (Thelen's f_V at a = 1, see file doc)
  const double fal = muscle.calcActiveForceLengthValue(out.norm_fiber_length);
  const double fpe = muscle.calcPassiveForceLengthValue(out.norm_fiber_length);
  const double fv = out.fiber_clamped ? 1.0 : muscle.calcForceVelocity(v_norm, 1.0).value;
  out.active_force_length = fal;
  out.passive_force_length = fpe;
  out.force_velocity = fv;
  out.norm_fiber_velocity = v_norm;
  out.fiber_velocity = v_norm * muscle.getMaxFiberVelocity();
  out.tendon_velocity = musculotendon_speed - out.fiber_velocity / pen.cos;
  // gains (paper Eq 11-14) and forces
  out.saturation_force = f_iso * fal * fv;
  out.force_activation_gain = out.saturation_force * pen.cos;  // paper Eq 11
  if (!out.fiber_clamped) {
    out.active_fiber_force = a * out.saturation_force;
    out.passive_fiber_force = f_iso * fpe;
    out.damping_force = f_iso * muscle.getFiberDamping() * v_norm;
    out.passive_force_along_tendon = (out.passive_fiber_force + out.damping_force) * pen.cos;  // Eq 14
    out.fiber_force = out.active_fiber_force + out.passive_fiber_force + out.damping_force;
    // the fibre only pulls: the damping force saturates (OpenSim's rigid-tendon rule)
    if (out.fiber_force < 0) {
      out.damping_force = -(out.active_fiber_force + out.passive_fiber_force);
      out.fiber_force = 0;
    }
    out.fiber_force_along_tendon = out.fiber_force * pen.cos;
  }
  out.tendon_force = out.fiber_force_along_tendon;  // f_T = f_P + K_f a (paper Eq 13)
  out.norm_tendon_force = out.tendon_force / f_iso;
  return out;
}

}  // namespace myospace
