#pragma once
/// @file metabolics.h
/// Muscle metabolic energy rate models as OpenSim 4.6's probes compute them:
/// Umberger2010MuscleMetabolicsProbe (Umberger et al. 2003, Umberger 2010) and
/// Bhargava2004MuscleMetabolicsProbe (Bhargava, Pandy & Anderson 2004). The parameters,
/// their defaults, the options and every branch of the formulas are those of
/// opensim-core's Umberger2010MuscleMetabolicsProbe.cpp and
/// Bhargava2004MuscleMetabolicsProbe.cpp (computeProbeInputs), including their quirks:
///   - Umberger: the fibre-length factor above l~ = 1 is the active force-length
///     multiplier f_L (OpenSim's variable "F_iso"); with use_Bhargava_recruitment_model the
///     slow-twitch ratio is replaced by u_slow / (u_slow + u_fast), 1 at zero excitation;
///     the minimum heat rate is 1 W/kg of the (activation-maintenance + shortening) heat.
///   - both: a term is computed when it is on or forbid_negative_total_power is set; the
///     negative-power clamp (raising S-dot) comes before the minimum heat rate, which
///     applies only when all the model's heat terms are on.
///   - the options apply_tension_convention and use_Umberger2010_activation_heat belong
///     to Moco's Bhargava2004SmoothedMuscleMetabolics, not to these probes.
/// Plain data and pure functions: no model, no Simbody (docs/model-format.md, "Probes").
///
/// Units: W (rates), kg, m, m/s, N, Pa, kg/m^3; velocities lengthening > 0.

#include <optional>
#include <string>
#include <vector>

#include "common/error.h"

namespace myospace {

enum class MetabolicsModelKind {
  Umberger2010,  ///< Umberger2010MuscleMetabolicsProbe
  Bhargava2004,  ///< Bhargava2004MuscleMetabolicsProbe
};

/// One muscle's parameters in a metabolics probe (OpenSim's
/// *_MetabolicMuscleParameter; property names as OpenSim's).
struct MetabolicMuscleParameters {
  std::string muscle;                   ///< the muscle's name
  double specific_tension = 0.25e6;     ///< Pa (N/m^2), > 0
  double density = 1059.7;              ///< kg/m^3, > 0
  double ratio_slow_twitch_fibers = 0.5;  ///< [0, 1]
  /// kg, > 0: OpenSim's provided_muscle_mass with use_provided_muscle_mass = true; absent:
  /// the mass is F_iso / specific_tension * density * l_M^o.
  std::optional<double> provided_muscle_mass;
  // Bhargava2004 only (W/kg)
  double activation_constant_slow_twitch = 40.0;
  double activation_constant_fast_twitch = 133.0;
  double maintenance_constant_slow_twitch = 74.0;
  double maintenance_constant_fast_twitch = 111.0;
  SourceLocation source;
};

/// A metabolics probe: the options of OpenSim's probe class and its muscles. Fields that
/// belong to one model only are ignored by the other (the readers refuse them there).
struct MetabolicsProbe {
  std::string name;
  MetabolicsModelKind kind = MetabolicsModelKind::Umberger2010;
  // --- both models
  bool shortening_rate_on = true;
  bool basal_rate_on = true;
  bool mechanical_work_rate_on = true;
  bool enforce_minimum_heat_rate_per_muscle = true;
  double basal_coefficient = 1.2;  ///< W/kg^basal_exponent
  double basal_exponent = 1.0;
  /// scales excitation, activation and active fibre force (not the passive force)
  double muscle_effort_scaling_factor = 1.0;
  bool include_negative_mechanical_work = true;
  bool forbid_negative_total_power = true;
  /// OpenSim's default: only the total; false: total, basal and every muscle.
  bool report_total_metabolics_only = true;
  double gain = 1.0;  ///< Probe gain: every output is multiplied by it
  // --- Umberger2010 only
  bool activation_maintenance_rate_on = true;
  double aerobic_factor = 1.5;
  bool use_Bhargava_recruitment_model = true;
  // --- Bhargava2004 only
  bool activation_rate_on = true;
  bool maintenance_rate_on = true;
  bool use_force_dependent_shortening_prop_constant = false;
  /// normalized_fiber_length_dependence_on_maintenance_rate: a piecewise-linear function
  /// of l~ (OpenSim PiecewiseLinearFunction: linear between the points, the end
  /// segments' lines beyond them).
  std::vector<double> maintenance_fiber_length_x{0.0, 0.5, 1.0, 1.5, 2.0};
  std::vector<double> maintenance_fiber_length_y{0.5, 0.5, 1.0, 0.0, 0.0};

  std::vector<MetabolicMuscleParameters> muscles;
  SourceLocation source;
};

/// What a probe reads from one muscle at one instant (OpenSim's Muscle getters).
struct MetabolicMuscleInput {
  double excitation = 0;            ///< u (getControl)
  double activation = 0;            ///< a (getActivation: clamped to [a_min, 1])
  double norm_fiber_length = 1;     ///< l_M / l_M^o
  double fiber_velocity = 0;        ///< v_M, m/s, lengthening > 0
  double active_force_length = 1;   ///< f_L (getActiveForceLengthMultiplier)
  double active_fiber_force = 0;    ///< a F_iso f_L f_V, N (getActiveFiberForce)
  double passive_fiber_force = 0;   ///< elastic + damping, N (getPassiveFiberForce)
  double max_isometric_force = 0;   ///< F_iso, N
  double optimal_fiber_length = 0;  ///< l_M^o, m
  double max_contraction_velocity = 10;  ///< v_max, l_M^o / s
};

/// One muscle's rates, W (before the probe gain).
struct MetabolicMuscleRate {
  double activation_heat = 0;   ///< Bhargava A-dot; Umberger: activation + maintenance AM-dot
  double maintenance_heat = 0;  ///< Bhargava M-dot (Umberger: 0)
  double shortening_heat = 0;   ///< S-dot, after the negative-power clamp
  double mechanical_work = 0;   ///< W-dot
  double total = 0;             ///< E-dot: what the probe reports for the muscle
};

/// The muscle mass the probe uses, kg (provided, or F_iso / sigma * rho * l_M^o).
double calcMetabolicMuscleMass(const MetabolicMuscleParameters& p, double max_isometric_force,
                               double optimal_fiber_length);

/// Basal rate, W: basal_coefficient * body_mass^basal_exponent when basal_rate_on, else 0.
double calcBasalMetabolicRate(const MetabolicsProbe& probe, double body_mass);

/// One muscle's metabolic rate by the probe's model (dispatches on probe.kind).
/// @param muscle_mass from calcMetabolicMuscleMass().
MetabolicMuscleRate calcMuscleMetabolicRate(const MetabolicsProbe& probe, const MetabolicMuscleParameters& p,
                                            double muscle_mass, const MetabolicMuscleInput& in);

MetabolicMuscleRate calcUmberger2010MetabolicRate(const MetabolicsProbe& probe, const MetabolicMuscleParameters& p,
                                                  double muscle_mass, const MetabolicMuscleInput& in);
MetabolicMuscleRate calcBhargava2004MetabolicRate(const MetabolicsProbe& probe, const MetabolicMuscleParameters& p,
                                                  double muscle_mass, const MetabolicMuscleInput& in);

/// OpenSim PiecewiseLinearFunction::calcValue at x (linear extrapolation with the end
/// segments' slopes). @pre x strictly increasing, same size as y, at least 2 points.
double evaluatePiecewiseLinear(const std::vector<double>& xs, const std::vector<double>& ys, double x);

/// Word of a model kind in the native format: "umberger2010", "bhargava2004".
const char* metabolicsModelWord(MetabolicsModelKind kind);

}  // namespace myospace
