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

Schutte1993Isometric calcSchutte1993IsometricForce(const Musculotendon& muscle, double activation, double length) {
  // OpenSim Schutte1993Muscle_Deprecated::computeIsometricForce, step for step (MAX_ITERATIONS
  // 100, ERROR_LIMIT 0.01 N); lengths in m, forces in N
  const MuscleParameters& p = muscle.getParameters();
  const Schutte1993Parameters& s = p.schutte;
  const double l_opt = p.optimal_fiber_length, l_slack = p.tendon_slack_length, f_iso = p.max_isometric_force;
  const double alpha_o = p.pennation_angle_at_optimal;
  constexpr int kMaxIterations = 100;
  constexpr double kErrorLimit = 0.01;  // N
  auto active = [&](double l_m) {
    double f = s.active_force_length.calcValue(l_m / l_opt);
    return f;
  };
  auto passive = [&](double l_m) {  // calcNonzeroPassiveForce(l~, 0)
    const double x = l_m / l_opt;
    return s.passive_curve_given ? s.passive_force_length.calcValue(x) : std::exp(8.0 * (x - 1.0)) / std::exp(4.0);
  };
  Schutte1993Isometric out;
  if (l_opt < kRoundoffError) return out;
  const double muscle_width = l_opt * std::sin(alpha_o);  // m
  double fiber_length, tendon_length, cos_factor;
  if (l_slack < kRoundoffError) {
    cos_factor = std::cos(std::atan(muscle_width / length));
    fiber_length = length / cos_factor;
    double active_force = active(fiber_length) * activation * f_iso;
    if (active_force < 0.0) active_force = 0.0;
    const double passive_force = passive(fiber_length) * f_iso;
    out.fiber_length = fiber_length;
    out.tendon_force = (active_force + passive_force) * cos_factor;
    return out;
  }
  if (length < l_slack) {
    out.fiber_length = muscle_width;
    return out;
  }
  fiber_length = l_opt;
  cos_factor = std::cos(calcPennation(fiber_length, l_opt, alpha_o));
  tendon_length = length - fiber_length * cos_factor;
  if (tendon_length < l_slack) {
    tendon_length = l_slack;
    cos_factor = std::cos(std::atan(muscle_width / (length - tendon_length)));
    fiber_length = (length - tendon_length) / cos_factor;
    if (fiber_length < muscle_width) fiber_length = muscle_width;
  }
  auto sign = [](double v) { return v >= 0.0 ? 1 : -1; };  // SimmMacros DSIGN
  double old_fiber_length = std::nan(""), error_force = 0.0, tendon_force = 0.0;
  int i = 0;
  for (i = 0; i < kMaxIterations; i++) {
    double active_force = active(fiber_length) * activation;
    if (active_force < 0.0) active_force = 0.0;
    double passive_force = passive(fiber_length);
    if (passive_force < 0.0) passive_force = 0.0;
    const double fiber_force = (active_force + passive_force) * f_iso * cos_factor;
    const double tendon_strain = tendon_length / l_slack - 1.0;
    tendon_force = tendon_strain < 0.0 ? 0.0 : s.tendon_force_length.calcValue(tendon_strain) * f_iso;
    double old_error_force = error_force;
    error_force = tendon_force - fiber_force;
    if (std::abs(error_force) <= kErrorLimit) break;  // muscle-tendon force found
    if (i == 0) old_error_force = error_force;
    if (sign(error_force) != sign(old_error_force)) {
      // secant step between the last two fibre lengths
      const double percent = std::abs(error_force) / (std::abs(error_force) + std::abs(old_error_force));
      const double tmp_fiber_length = old_fiber_length;
      old_fiber_length = fiber_length;
      fiber_length += percent * (tmp_fiber_length - fiber_length);
    } else {
      // stiffness estimates: tendon (raised to (a f_L + f_PE) E F_iso / (sigma l_T^s),
      // E = 1200, sigma = 32) and fibre, N/m
      const double tendon_elastic_modulus = 1200.0, tendon_max_stress = 32.0;
      double tendon_stiffness = s.tendon_force_length.calcValue(tendon_strain) * f_iso / l_slack;
      const double min_tendon_stiffness =
          (active_force + passive_force) * tendon_elastic_modulus * f_iso / (tendon_max_stress * l_slack);
      if (tendon_stiffness < min_tendon_stiffness) tendon_stiffness = min_tendon_stiffness;
      const double fiber_stiffness = f_iso / l_opt * (active(fiber_length) + passive(fiber_length));
      double length_change = std::fabs(error_force / (fiber_stiffness / cos_factor + tendon_stiffness));
      if (std::fabs(length_change / l_opt) > 0.5) length_change = 0.5 * l_opt;
      old_fiber_length = fiber_length;
      if (error_force > 0.0)
        fiber_length += length_change;
      else
        fiber_length -= length_change;
    }
    cos_factor = std::cos(calcPennation(fiber_length, l_opt, alpha_o));
    tendon_length = length - fiber_length * cos_factor;
    if (tendon_length < l_slack) {
      tendon_length = l_slack;
      cos_factor = std::cos(std::atan(muscle_width / (length - tendon_length)));
      fiber_length = (length - tendon_length) / cos_factor;
    }
  }
  out.fiber_length = fiber_length;
  out.tendon_force = tendon_force;
  out.iterations = i;
  return out;
}

}  // namespace myospace
