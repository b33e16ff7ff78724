#include "muscle/activation_dynamics.h"

namespace myospace {

ActivationDynamics::ActivationDynamics(ActivationLaw law, double activation_time_constant,
                                       double deactivation_time_constant,
                                       double minimum_activation)
    : m_law(law),
      m_tau_a(activation_time_constant),
      m_tau_d(deactivation_time_constant),
      m_min(minimum_activation) {}

ActivationDynamics::ActivationDynamics(const MuscleParameters& p)
    : ActivationDynamics(p.activation_law, p.activation_time_constant,
                         p.deactivation_time_constant, p.minimum_activation) {
  if (p.activation_law == ActivationLaw::Schutte1993) {
    m_activation1 = p.schutte.activation1;
    m_activation2 = p.schutte.activation2;
    m_time_scale = p.schutte.time_scale;
  }
}

double ActivationDynamics::calcTimeConstant(double activation, double excitation) const {
  const double a = clampActivation(activation);
  const double u = clampActivation(excitation);
  switch (m_law) {
    case ActivationLaw::Paper2005:  // paper Eq 5
      return u >= a ? (m_tau_a - m_tau_d) * u + m_tau_d : m_tau_d;
    case ActivationLaw::Thelen2003:  // Thelen (2003) Eq 4, OpenSim 4.x
      return u > a ? m_tau_a * (0.5 + 1.5 * a) : m_tau_d / (0.5 + 1.5 * a);
    case ActivationLaw::Schutte1993:  // OpenSim Schutte1993Muscle_Deprecated::computeActuation
      return u >= a ? m_time_scale / (m_activation1 * u + m_activation2) : m_time_scale / m_activation2;
  }
  return m_tau_d;
}

double ActivationDynamics::calcActivationRate(double activation, double excitation) const {
  const double a = clampActivation(activation);
  const double u = clampActivation(excitation);
  if (m_law == ActivationLaw::Schutte1993) {
    // OpenSim Schutte1993Muscle_Deprecated::computeActuation, 1/s: the normalised rate
    // over time_scale, in OpenSim's order of operations
    const double normalised = u >= a ? (u - a) * (m_activation1 * u + m_activation2) : (u - a) * m_activation2;
    return normalised / m_time_scale;
  }
  return (u - a) / calcTimeConstant(a, u);  // paper Eq 4
}

}  // namespace myospace
