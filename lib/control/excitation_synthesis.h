#pragma once
/// @file excitation_synthesis.h
/// Neural excitations that bring muscle activations to desired values over one control
/// period, by inverting activation dynamics (De Sapio et al. 2005, Eq 4-5; Thelen 2003).
///
/// Activation dynamics, a_dot = (u - a) / tau(u, a), with u in [0, 1] the excitation:
/// - Paper2005 (Eq 5): tau = (tau_a - tau_d) u + tau_d if u >= a, else tau_d.
/// - Schutte1993 (OpenSim): tau = 1 / (u / tau_a + (1 - u) / tau_d) if u >= a, else tau_d,
///   with tau_a = time_scale / (activation1 + activation2), tau_d = time_scale / activation2;
///   like Paper2005, tau depends on u only, so the same closed forms apply.
/// - Thelen2003 (as OpenSim's Thelen2003Muscle): tau = tau_a (0.5 + 1.5 a) if u > a, else
///   tau_d / (0.5 + 1.5 a).
///
/// The controller holds u constant over a control period T. Under constant u the
/// activation moves monotonically towards u and never crosses it, so one branch of tau
/// holds for the whole period, and:
/// - Paper2005, u < a (falling): a(T) = u + (a0 - u) exp(-T / tau_d), inverted in closed
///   form: u = (a_d - a0 E) / (1 - E), E = exp(-T / tau_d).
/// - Paper2005, u >= a (rising): a(T) = u + (a0 - u) exp(-T / tau(u)) with tau(u) as above;
///   a(T) rises with u; the root in u in [a_d, 1] is found by Brent's method.
/// - Thelen2003, rising: the time to go from a0 to a_d is
///   tau_a [(0.5 + 1.5 u) ln((u - a0) / (u - a_d)) - 1.5 (a_d - a0)], decreasing in u;
///   written as psi(u) = (u - a_d) exp(C / (0.5 + 1.5 u)) - (u - a0) = 0 with
///   C = T / tau_a + 1.5 (a_d - a0), which is smooth on [a_d, 1] (no log singularity).
/// - Thelen2003, falling: the time is tau_d / (0.5 + 1.5 u) ln[(a0 - u)(0.5 + 1.5 a_d) /
///   ((a_d - u)(0.5 + 1.5 a0))], increasing in u; solved on [0, a_d] in the same
///   exponentiated form.
/// If a_d cannot be reached in T even with u = 1 (rising) or u = a_min (falling), the
/// excitation saturates at that bound and the result says so.
///
/// Minimum activation a_min, as lib/muscle/activation_dynamics.h (the plant) treats it:
/// the plant clamps u and a to [a_min, 1] before using them, so any u below a_min acts
/// as a_min; the synthesised excitation is therefore in [a_min, 1] (within the required
/// [0, 1]), and a falling target below what u = a_min reaches saturates at a_min.
///
/// References:
/// - De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level control of
///   human motion. The Visual Computer 21(5):289-302. doi:10.1007/s00371-005-0297-6
/// - Thelen DG (2003) Adjustment of muscle mechanics model parameters to simulate dynamic
///   contractions in older adults. J Biomech Eng 125(1):70-77. doi:10.1115/1.1531112
/// - Brent RP (1973) Algorithms for Minimization without Derivatives, ch. 4.
///
/// Deviations: none; a state a0 below a_min (which the plant never produces from a state
/// inside [a_min, 1]) is treated as if it were a_min.

#include <vector>

#include "common/math.h"
#include "muscle/muscle_parameters.h"

namespace myospace {

/// The activation dynamics of one muscle as plain numbers: law, time constants, a_min.
struct ActivationModel {
  ActivationLaw law = ActivationLaw::Thelen2003;
  double activation_time_constant = 0.01;    ///< tau_a, s, > 0.
  double deactivation_time_constant = 0.04;  ///< tau_d, s, > 0.
  double minimum_activation = 0.0;           ///< a_min, dimensionless, in [0, 1).

  /// The law, time constants and a_min of a muscle's parameters.
  static ActivationModel of(const MuscleParameters& parameters);
};

/// a_dot (1/s) at excitation u and activation a (both dimensionless, clamped to [a_min, 1]
/// first), Eq 4-5 or Thelen.
double calcActivationRate(const ActivationModel& dynamics, double excitation, double activation);

/// Activation after `period` seconds of constant excitation from `activation`, in closed
/// form for Paper2005 and by solving the time equation above (Brent) for Thelen2003.
double calcActivationAfter(const ActivationModel& dynamics, double excitation,
                           double activation, double period);

/// The constant excitation over one period and whether it had to saturate.
struct ExcitationResult {
  double excitation = 0;   ///< u in [a_min, 1].
  bool saturated = false;  ///< a_d is out of reach within the period; u is a_min or 1.
};

/// The constant excitation u in [0, 1] that takes the activation from `activation` to
/// `desired_activation` in `period` seconds.
/// @pre activation and desired_activation in [0, 1], period > 0 (MYO_DEMAND). A desired
/// activation below a_min is out of reach (saturates at u = a_min).
ExcitationResult calcExcitation(const ActivationModel& dynamics, double activation,
                                double desired_activation, double period);

/// calcExcitation() for every muscle; returns the number of saturated excitations.
/// @pre all sizes equal dynamics.size().
int calcExcitations(const std::vector<ActivationModel>& dynamics, const VectorX& activation,
                    const VectorX& desired_activation, double period, VectorX& excitation);

}  // namespace myospace
