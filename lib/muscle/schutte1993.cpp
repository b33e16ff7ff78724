/// @file schutte1993.cpp
/// Schutte (1993) muscle as OpenSim 4.6's Schutte1993Muscle_Deprecated (see schutte1993.h);
/// every formula below names the OpenSim function it is taken from.

#include "muscle/schutte1993.h"

#include <cmath>

namespace myospace {

namespace {

// OpenSim/Common/SimmMacros.h: ROUNDOFF_ERROR and EQUAL_WITHIN_ERROR(a, b)
constexpr double kRoundoffError = 0.0000000000002;
bool equalWithinError(double a, double b) { return std::abs(a - b) <= kRoundoffError; }

// ActivationFiberLengthMuscle_Deprecated::calcPennation, rad: constant-thickness rule
double calcPennation(double fiber_length, double optimal_fiber_length, double pennation_at_optimal) {
  constexpr double kSimTKEps = 2.220446049250313e-16;  // SimTK::Eps
  if (fiber_length < kSimTKEps) return 0.0;
  const double value = optimal_fiber_length * std::sin(pennation_at_optimal) / fiber_length;
  if (std::isnan(value) || value <= 0.0) return 0.0;
  if (value >= 1.0) return M_PI / 2.0;
  return std::asin(value);
}

}  // namespace

Function Schutte1993Parameters::defaultTendonForceLength() {
  static const Function curve = [] {
    // Schutte1993Muscle_Deprecated::constructProperties, tendonForceLengthCurveX/Y (17 points)
    return Function::simmSpline(
        {-10.0, -0.002, -0.001, 0.0, 0.00131, 0.00281, 0.00431, 0.00581, 0.00731, 0.00881, 0.0103, 0.0118, 0.0123,
         9.2, 9.201, 9.202, 20.0},
        {0.0, 0.0, 0.0, 0.0, 0.0108, 0.0257, 0.0435, 0.0652, 0.0915, 0.123, 0.161, 0.208, 0.227, 345.0, 345.0, 345.0,
         345.0});
  }();
  return curve;
}

Function Schutte1993Parameters::defaultActiveForceLength() {
  static const Function curve = [] {
    // constructProperties, activeForceLengthCurveX/Y (21 points)
    return Function::simmSpline(
        {-5.307692, -4.307692, -1.923077, -0.884615, -0.269231, 0.230769, 0.461538, 0.52725, 0.62875, 0.71875,
         0.86125, 1.045, 1.2175, 1.43875, 1.5, 1.615385, 2.0, 2.961538, 3.692308, 5.461538, 9.901902},
        {0.012188, 0.021899, 0.036466, 0.052493, 0.075312, 0.114158, 0.157859, 0.226667, 0.636667, 0.856667, 0.95,
         0.993333, 0.77, 0.246667, 0.193821, 0.133252, 0.072683, 0.044417, 0.036341, 0.021899, 0.007332});
  }();
  return curve;
}

Function Schutte1993Parameters::defaultPassiveForceLength() {
  static const Function curve = [] {
    // constructProperties, passiveForceLengthCurveX/Y (13 points)
    return Function::simmSpline({-5.0, 0.998, 0.999, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.601, 1.602, 5.0},
                                {0.0, 0.0, 0.0, 0.0, 0.035, 0.12, 0.26, 0.55, 1.17, 2.0, 2.0, 2.0, 2.0});
  }();
  return curve;
}

double calcSchutte1993NormFiberVelocity(double damping, double activation, double active_force, double force) {
  // Schutte1993Muscle_Deprecated::calcFiberVelocity (Raasch and Schutte), v~ in l_M^o / time_scale
  const double kv = Schutte1993Constants::kv, slope_k = Schutte1993Constants::slope_k,
               fmax = Schutte1993Constants::fmax;
  const double A = activation * active_force;
  if (force < -damping) return force / damping;
  if (force < A) {  // shortening
    const double c = kv * (force - A) / damping;
    const double b = -kv * (force / kv + A + damping) / damping;
    return (-b - std::sqrt(b * b - 4 * c)) / 2.0;
  }
  // lengthening
  const double c = -(slope_k * kv / (damping * (kv + 1))) * (force - A);
  const double b = -(force / damping - fmax * A / damping - slope_k * kv / (kv + 1));
  return (-b + std::sqrt(b * b - 4 * c)) / 2.0;
}

CurveValue calcSchutte1993ForceVelocity(double v) {
  // the f_V that calcFiberVelocity's quadratics invert: F = A f_V(v~) + d v~ (schutte1993.h)
  const double kv = Schutte1993Constants::kv, fmax = Schutte1993Constants::fmax;
  const double s = Schutte1993Constants::slope_k * kv / (kv + 1);
  if (v <= 0) {
    const double den = kv - v;
    return {kv * (1 + v) / den, kv * (kv + 1) / (den * den)};
  }
  const double den = v + s;
  return {(fmax * v + s) / den, s * (fmax - 1) / (den * den)};
}

ContractionInfo calcSchutte1993Contraction(const Musculotendon& muscle, double activation,
                                           double musculotendon_length, double musculotendon_speed,
                                           double fiber_length) {
  const MuscleParameters& p = muscle.getParameters();
  const Schutte1993Parameters& s = p.schutte;
  const double l_opt = p.optimal_fiber_length, l_slack = p.tendon_slack_length, f_iso = p.max_isometric_force;
  const double alpha_o = p.pennation_angle_at_optimal;
  ContractionInfo out;
  // OpenSim uses the activation state as it is; clampActivation with a_min = 0 only bounds
  // it to [0, 1] (schutte1993.h)
  const double a = muscle.getActivationDynamics().clampActivation(activation);
  // computeActuation: normalised fibre length, pennation, normalised tendon length
  const double norm_fiber_length = fiber_length / l_opt;               // l~, dimensionless
  const double alpha = calcPennation(norm_fiber_length, 1.0, alpha_o);  // rad
  const double ca = std::cos(alpha);
  const double norm_mt_length = musculotendon_length / l_opt;          // L~
  const double norm_tendon_length = norm_mt_length - norm_fiber_length * ca;  // l~_T
  // calcTendonForce: strain of the tendon, f_T from the tabulated curve (normalised by F_iso)
  const double norm_resting_length = l_slack / l_opt;
  const double tendon_strain = (norm_tendon_length - norm_resting_length) / norm_resting_length;
  const double tendon_force = tendon_strain < 0.0 ? 0.0 : s.tendon_force_length.calcValue(tendon_strain);
  // calcNonzeroPassiveForce(l~, 0): f_PE
  const double passive_force = s.passive_curve_given ? s.passive_force_length.calcValue(norm_fiber_length)
                                                     : std::exp(8.0 * (norm_fiber_length - 1.0)) / std::exp(4.0);
  // active force-length, clamped at 0
  double active_force = s.active_force_length.calcValue(norm_fiber_length);
  if (active_force < 0.0) active_force = 0.0;

  double norm_velocity = 0.0;  // v~, l_M^o / time_scale
  double velocity_dependent_force = 0.0;
  if (equalWithinError(ca, 0.0)) {
    // pennation at 90 degrees: fibre length = muscle width; stiff-tendon velocity once the tendon pulls
    if (!equalWithinError(tendon_force, 0.0)) {
      const double h = norm_mt_length - l_slack;  // as OpenSim: normalised minus metres
      const double w = l_opt * std::sin(alpha_o);
      const double new_fiber_length = std::sqrt(h * h + w * w) / l_opt;
      const double new_ca = std::cos(calcPennation(new_fiber_length, 1.0, alpha_o));
      norm_velocity = musculotendon_speed * s.time_scale / l_opt * new_ca;
    }
  } else {
    velocity_dependent_force = tendon_force / ca - passive_force;
    if (velocity_dependent_force < 0.0) velocity_dependent_force = 0.0;
    norm_velocity = calcSchutte1993NormFiberVelocity(s.damping, a, active_force, velocity_dependent_force);
  }

  out.activation = a;
  out.fiber_length = fiber_length;
  out.norm_fiber_length = norm_fiber_length;
  out.fiber_velocity = norm_velocity * l_opt / s.time_scale;  // m/s (computeActuation's un-normalisation)
  out.norm_fiber_velocity = norm_velocity;
  out.pennation_angle = alpha;
  out.cos_pennation = ca;
  out.tendon_length = musculotendon_length - fiber_length * ca;
  out.tendon_strain = tendon_strain;
  out.tendon_velocity = ca > 0 ? musculotendon_speed - out.fiber_velocity / ca : 0.0;
  out.active_force_length = active_force;
  out.passive_force_length = passive_force;
  out.force_velocity = calcSchutte1993ForceVelocity(norm_velocity).value;
  out.tendon_force = tendon_force * f_iso;  // N
  out.norm_tendon_force = tendon_force;
  out.saturation_force = f_iso * active_force * out.force_velocity;
  out.force_activation_gain = out.saturation_force * ca;
  out.passive_fiber_force = f_iso * passive_force;
  // OpenSim's calcMuscleDynamicsInfo: active fibre force = f_T / cos(alpha) - passive; the
  // damping force is the rest of the velocity-dependent force
  out.damping_force = f_iso * s.damping * norm_velocity;
  out.active_fiber_force = f_iso * velocity_dependent_force - out.damping_force;
  out.fiber_force = out.active_fiber_force + out.passive_fiber_force + out.damping_force;
  out.fiber_force_along_tendon = out.fiber_force * ca;
  out.passive_force_along_tendon = (out.passive_fiber_force + out.damping_force) * ca;
  return out;
}

}  // namespace myospace
