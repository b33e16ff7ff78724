#pragma once
/// @file activation_dynamics.h
/// First-order activation dynamics: excitation u (neural input) to activation a.
///
///   da/dt = (u - a) / tau(u, a)                                       paper Eq 4
///   Paper2005:  tau = (tau_a - tau_d) u + tau_d  if u >= a, else tau_d      paper Eq 5
///   Thelen2003: tau = tau_a (0.5 + 1.5 a)        if u > a,  else tau_d / (0.5 + 1.5 a)
///               (Thelen 2003 Eq 4; OpenSim 4.x MuscleFirstOrderActivationDynamicModel)
///   Schutte1993: da/dt = (u - a)(activation1 u + activation2) / T if u >= a,
///                else (u - a) activation2 / T, T = time_scale
///                (OpenSim Schutte1993Muscle_Deprecated::computeActuation); as a time
///                constant tau = T / (activation1 u + activation2), resp. T / activation2.
///                a_min is 0 for this law (OpenSim's class has none).
///
/// Minimum activation a_min (what we do, exactly):
/// - The activation used everywhere (in tau, in the rate and in every force) is
///   clamp(a, a_min, 1), as OpenSim's clampActivation. The stored state is never changed.
/// - The excitation is clamped to [a_min, 1] before use. OpenSim bounds it through the
///   muscle's min_control = minimum_activation instead; clamping here has the same effect
///   and guarantees that a state starting in [a_min, 1] never leaves it.
/// Consequently da/dt at a state below a_min is the rate at a_min (>= 0), and above 1 the
/// rate at 1 (<= 0): the interval is attracting, and the rate is finite for any input.
///
/// References:
/// - De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level control of
///   human motion: a methodology and framework for implementation. Vis Comput 21:289-302.
/// - Thelen DG (2003) J Biomech Eng 125(1):70-77. doi:10.1115/1.1531112
/// - OpenSim 4.x OpenSim/Actuators/MuscleFirstOrderActivationDynamicModel.cpp

#include "muscle/muscle_parameters.h"

namespace myospace {

/// Activation dynamics of one muscle (plain parameters, no state).
class ActivationDynamics {
 public:
  /// @param activation_time_constant tau_a, s, > 0.
  /// @param deactivation_time_constant tau_d, s, > 0.
  /// @param minimum_activation a_min, dimensionless, in [0, 1).
  ActivationDynamics(ActivationLaw law, double activation_time_constant,
                     double deactivation_time_constant, double minimum_activation);
  /// From a muscle's parameters.
  explicit ActivationDynamics(const MuscleParameters& parameters);

  /// clamp(a, a_min, 1): the activation that produces force.
  double clampActivation(double activation) const {
    return activation < m_min ? m_min : (activation > 1.0 ? 1.0 : activation);
  }
  /// Time constant tau(u, a), s, after clamping u and a (see file doc).
  double calcTimeConstant(double activation, double excitation) const;
  /// da/dt, 1/s (paper Eq 4), after clamping u and a (see file doc).
  double calcActivationRate(double activation, double excitation) const;

  ActivationLaw getLaw() const { return m_law; }
  double getMinimumActivation() const { return m_min; }

 private:
  ActivationLaw m_law;
  double m_tau_a, m_tau_d, m_min;
  // Schutte1993 only: activation1, activation2 (dimensionless), time_scale (s)
  double m_activation1 = 0, m_activation2 = 0, m_time_scale = 1;
};

}  // namespace myospace
