#pragma once
// Test helper: a MuscleActuation with configuration-dependent gains written in closed
// form, so controller and posture tests do not depend on muscle paths.

#include <cmath>
#include <random>

#include "control/muscle_actuation.h"

namespace myospace::test {

/// r muscles on the scalar coordinates q_j = q(j) (u index j) of a chain: muscle i
/// crosses dofs i mod n and, for odd i, also (i + 1) mod n, with gain
/// K(j, i) = s_ij F_i (1 + 0.3 cos q_j) (s_ij = +-1 alternating: flexors and extensors) and
/// passive torque Gamma_P = -c q (a stiffness of c N m/rad). Speeds do not enter.
class SyntheticMuscles : public MuscleActuation {
 public:
  SyntheticMuscles(int num_dofs, int num_muscles, double strength, double passive_stiffness = 0.5,
                   double minimum_activation = 0.01)
      : m_n(num_dofs), m_r(num_muscles), m_strength(strength), m_passive(passive_stiffness),
        m_min(VectorX::Constant(num_muscles, minimum_activation)) {}
  int getNumMuscles() const override { return m_r; }
  const VectorX& getMinimumActivations() const override { return m_min; }
  void calcActivationGains(const Skeleton& skeleton, MatrixX& K, VectorX& passive) override {
    const VectorX& q = skeleton.q();
    K.setZero(m_n, m_r);
    for (int i = 0; i < m_r; ++i) {
      const double F = m_strength * (1.0 + 0.1 * (i % 5));
      const double sign = (i / m_n) % 2 == 0 ? 1.0 : -1.0;
      const int j = i % m_n;
      K(j, i) = sign * F * (1.0 + 0.3 * std::cos(q(j)));
      if (i % 2 == 1) {
        const int k = (i + 1) % m_n;
        K(k, i) = 0.5 * sign * F * (1.0 + 0.3 * std::cos(q(k)));
      }
    }
    passive = -m_passive * q.head(m_n);
  }

 private:
  int m_n, m_r;
  double m_strength, m_passive;
  VectorX m_min;
};

}  // namespace myospace::test
