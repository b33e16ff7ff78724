/// @file metabolics.cpp
/// Umberger2010 and Bhargava2004 muscle metabolic rates, transcribed from OpenSim 4.6's
/// Umberger2010MuscleMetabolicsProbe::computeProbeInputs and
/// Bhargava2004MuscleMetabolicsProbe::computeProbeInputs (opensim-core,
/// OpenSim/Simulation/Model/). The order of the steps and the conditions under which a
/// term is computed (a term is computed when it is on *or* forbid_negative_total_power is
/// set, since the clamp needs it) are OpenSim's.

#include "muscle/metabolics.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"

namespace myospace {

double calcMetabolicMuscleMass(const MetabolicMuscleParameters& p, double max_isometric_force,
                               double optimal_fiber_length) {
  if (p.provided_muscle_mass) return *p.provided_muscle_mass;
  return max_isometric_force / p.specific_tension * p.density * optimal_fiber_length;
}

double calcBasalMetabolicRate(const MetabolicsProbe& probe, double body_mass) {
  return probe.basal_rate_on ? probe.basal_coefficient * std::pow(body_mass, probe.basal_exponent) : 0.0;
}

double evaluatePiecewiseLinear(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const size_t n = xs.size();
  MYO_DEMAND(n >= 2 && ys.size() == n, "piecewise-linear function needs >= 2 points");
  auto slope = [&](size_t i) { return (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]); };
  if (x <= xs[0]) return ys[0] + (x - xs[0]) * slope(0);
  if (x >= xs[n - 1]) return ys[n - 1] + (x - xs[n - 1]) * slope(n - 2);
  const size_t i = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  return ys[i] + (x - xs[i]) * slope(i);
}

MetabolicMuscleRate calcUmberger2010MetabolicRate(const MetabolicsProbe& probe, const MetabolicMuscleParameters& p,
                                                  double muscle_mass, const MetabolicMuscleInput& in) {
  const double s = probe.muscle_effort_scaling_factor;
  const double activation = s * in.activation;
  const double excitation = s * in.excitation;
  double fiber_force_active = s * in.active_fiber_force;
  const double l = in.norm_fiber_length;
  const double v = in.fiber_velocity;
  // Umberger's normalised velocity is v / l_M^o (not v / v_max)
  const double v_norm = v / in.optimal_fiber_length;
  const double f_l = in.active_force_length;  // OpenSim's "F_iso"
  const double A = excitation > activation ? excitation : (excitation + activation) / 2;

  double slow_twitch_ratio = p.ratio_slow_twitch_fibers;
  if (probe.use_Bhargava_recruitment_model) {
    const double u_slow = slow_twitch_ratio * std::sin(0.5 * kPi * excitation);
    const double u_fast = (1 - slow_twitch_ratio) * (1 - std::cos(0.5 * kPi * excitation));
    slow_twitch_ratio = excitation == 0 ? 1.0 : u_slow / (u_slow + u_fast);
  }

  double AMdot = 0, Sdot = 0, Wdot = 0;
  const double S = probe.aerobic_factor;
  // activation and maintenance heat, W/kg
  if (probe.forbid_negative_total_power || probe.activation_maintenance_rate_on) {
    const double unscaled = 128 * (1 - slow_twitch_ratio) + 25;
    AMdot = l <= 1.0 ? S * std::pow(A, 0.6) * unscaled
                     : S * std::pow(A, 0.6) * (0.4 * unscaled + 0.6 * unscaled * f_l);
  }
  // shortening heat, W/kg
  if (probe.forbid_negative_total_power || probe.shortening_rate_on) {
    const double vmax_fast = in.max_contraction_velocity;
    const double vmax_slow = in.max_contraction_velocity / 2.5;
    const double alpha_fast = 153 / vmax_fast;
    const double alpha_slow = 100 / vmax_slow;
    if (v_norm <= 0) {  // concentric
      const double max_shortening_rate = 100.0;  // W/kg
      const double tmp_slow = std::min(-alpha_slow * v_norm, max_shortening_rate);
      const double tmp_fast = alpha_fast * v_norm * (1 - slow_twitch_ratio);
      Sdot = S * A * A * (tmp_slow * slow_twitch_ratio - tmp_fast);
    } else {  // eccentric
      Sdot = S * A * ((probe.include_negative_mechanical_work ? 4.0 : 0.3) * alpha_slow * v_norm);
    }
    if (l > 1.0) Sdot *= f_l;
  }
  if (fiber_force_active < 0) fiber_force_active = 0.0;
  // mechanical work of the contractile element, W/kg
  if (probe.forbid_negative_total_power || probe.mechanical_work_rate_on) {
    Wdot = probe.include_negative_mechanical_work || v <= 0 ? -fiber_force_active * v : 0.0;
    Wdot /= muscle_mass;
  }
  if (probe.forbid_negative_total_power) {
    const double before = AMdot + Sdot + Wdot;
    if (before < 0) Sdot -= before;
  }
  double total_heat = AMdot + Sdot;
  if (probe.enforce_minimum_heat_rate_per_muscle && total_heat < 1.0 && probe.activation_maintenance_rate_on &&
      probe.shortening_rate_on)
    total_heat = 1.0;
  double Edot = 0;
  if (probe.activation_maintenance_rate_on && probe.shortening_rate_on) {
    Edot += total_heat;
  } else {
    if (probe.activation_maintenance_rate_on) Edot += AMdot;
    if (probe.shortening_rate_on) Edot += Sdot;
  }
  if (probe.mechanical_work_rate_on) Edot += Wdot;

  MetabolicMuscleRate r;
  r.activation_heat = AMdot * muscle_mass;
  r.shortening_heat = Sdot * muscle_mass;
  r.mechanical_work = Wdot * muscle_mass;
  r.total = Edot * muscle_mass;
  return r;
}

MetabolicMuscleRate calcBhargava2004MetabolicRate(const MetabolicsProbe& probe, const MetabolicMuscleParameters& p,
                                                  double muscle_mass, const MetabolicMuscleInput& in) {
  const double s = probe.muscle_effort_scaling_factor;
  const double activation = s * in.activation;
  const double excitation = s * in.excitation;
  const double fiber_force_passive = in.passive_fiber_force;
  const double fiber_force_active = s * in.active_fiber_force;
  const double fiber_force_total = fiber_force_active + fiber_force_passive;
  const double l = in.norm_fiber_length;
  const double v = in.fiber_velocity;
  const double r_slow = p.ratio_slow_twitch_fibers;
  const double slow_twitch_excitation = r_slow * std::sin(kPi / 2 * excitation);
  const double fast_twitch_excitation = (1 - r_slow) * (1 - std::cos(kPi / 2 * excitation));
  // the isometric active force at this activation and length, N
  const double F_iso = activation * in.active_force_length * in.max_isometric_force;

  double Adot = 0, Mdot = 0, Sdot = 0, Wdot = 0;
  if (probe.forbid_negative_total_power || probe.activation_rate_on) {
    const double decay_function_value = 1.0;  // OpenSim (Anderson & Pandy 1999)
    Adot = muscle_mass * decay_function_value *
           (p.activation_constant_slow_twitch * slow_twitch_excitation +
            p.activation_constant_fast_twitch * fast_twitch_excitation);
  }
  if (probe.forbid_negative_total_power || probe.maintenance_rate_on) {
    const double dependence =
        evaluatePiecewiseLinear(probe.maintenance_fiber_length_x, probe.maintenance_fiber_length_y, l);
    Mdot = muscle_mass * dependence *
           (p.maintenance_constant_slow_twitch * slow_twitch_excitation +
            p.maintenance_constant_fast_twitch * fast_twitch_excitation);
  }
  if (probe.forbid_negative_total_power || probe.shortening_rate_on) {
    double alpha = 0;
    if (probe.use_force_dependent_shortening_prop_constant)
      alpha = v <= 0 ? 0.16 * F_iso + 0.18 * fiber_force_total : 0.157 * fiber_force_total;
    else
      alpha = v <= 0 ? 0.25 * fiber_force_total : 0.0;
    Sdot = -alpha * v;
  }
  if (probe.forbid_negative_total_power || probe.mechanical_work_rate_on)
    Wdot = probe.include_negative_mechanical_work || v <= 0 ? -fiber_force_active * v : 0.0;
  if (probe.forbid_negative_total_power) {
    const double before = Adot + Mdot + Sdot + Wdot;
    if (before < 0) Sdot -= before;
  }
  double total_heat = Adot + Mdot + Sdot;
  if (probe.enforce_minimum_heat_rate_per_muscle && total_heat < 1.0 * muscle_mass && probe.activation_rate_on &&
      probe.maintenance_rate_on && probe.shortening_rate_on)
    total_heat = 1.0 * muscle_mass;
  double Edot = 0;
  if (probe.activation_rate_on && probe.maintenance_rate_on && probe.shortening_rate_on) {
    Edot += total_heat;
  } else {
    if (probe.activation_rate_on) Edot += Adot;
    if (probe.maintenance_rate_on) Edot += Mdot;
    if (probe.shortening_rate_on) Edot += Sdot;
  }
  if (probe.mechanical_work_rate_on) Edot += Wdot;

  MetabolicMuscleRate r;
  r.activation_heat = Adot;
  r.maintenance_heat = Mdot;
  r.shortening_heat = Sdot;
  r.mechanical_work = Wdot;
  r.total = Edot;
  return r;
}

MetabolicMuscleRate calcMuscleMetabolicRate(const MetabolicsProbe& probe, const MetabolicMuscleParameters& p,
                                            double muscle_mass, const MetabolicMuscleInput& in) {
  return probe.kind == MetabolicsModelKind::Umberger2010 ? calcUmberger2010MetabolicRate(probe, p, muscle_mass, in)
                                                         : calcBhargava2004MetabolicRate(probe, p, muscle_mass, in);
}

const char* metabolicsModelWord(MetabolicsModelKind kind) {
  return kind == MetabolicsModelKind::Umberger2010 ? "umberger2010" : "bhargava2004";
}

}  // namespace myospace
