/// @file muscle_torques.cpp
/// Muscle generalized forces from the muscle Jacobian (see muscle_torques.h).
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion. The Visual Computer 21(5):289-302.
/// doi:10.1007/s00371-005-0284-4 (Eq 3, 12, 15-17, 32).

#include "skeleton/muscle_torques.h"

#include <algorithm>

#include "common/error.h"

namespace myospace {

void calcMuscleTorques(const MatrixX& muscle_jacobian, const VectorX& tendon_forces,
                       VectorX& torques) {
  MYO_DEMAND(tendon_forces.size() == muscle_jacobian.rows(), "one force per muscle");
  const Eigen::Index nu = muscle_jacobian.cols();
  torques.resize(nu);
  // Gamma_j = -sum_i L_ij f_i (Eq 3); column j of L is contiguous
  for (Eigen::Index j = 0; j < nu; ++j) torques[j] = -muscle_jacobian.col(j).dot(tendon_forces);
}

void calcPassiveTorques(const MatrixX& muscle_jacobian, const VectorX& passive_forces,
                        VectorX& passive_torques) {
  calcMuscleTorques(muscle_jacobian, passive_forces, passive_torques);  // Eq 17
}

void calcTorqueActivationGain(const MatrixX& muscle_jacobian, const VectorX& force_activation_gains,
                              MatrixX& torque_activation_gain) {
  const Eigen::Index r = muscle_jacobian.rows(), nu = muscle_jacobian.cols();
  MYO_DEMAND(force_activation_gains.size() == r, "one gain per muscle");
  torque_activation_gain.resize(nu, r);
  // K_Gamma_ji = -L_ij K_f_i (Eq 15), K_f diagonal (Eq 12)
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < nu; ++j)
      torque_activation_gain(j, i) = -muscle_jacobian(i, j) * force_activation_gains[i];
}

void calcMuscleTorqueBounds(const MatrixX& torque_activation_gain, const VectorX& passive_torques,
                            const VectorX& minimum_activations, MuscleTorqueBounds& bounds) {
  const Eigen::Index nu = torque_activation_gain.rows(), r = torque_activation_gain.cols();
  MYO_DEMAND(passive_torques.size() == nu, "one passive torque per generalized speed");
  MYO_DEMAND(minimum_activations.size() == r, "one minimum activation per muscle");
  bounds.lower.resize(nu);
  bounds.upper.resize(nu);
  // each muscle at a_min or 1, whichever extends the bound (Eq 16 per coordinate)
  for (Eigen::Index j = 0; j < nu; ++j) {
    double lower = passive_torques[j], upper = passive_torques[j];
    for (Eigen::Index i = 0; i < r; ++i) {
      const double at_full = torque_activation_gain(j, i);
      const double at_min = at_full * minimum_activations[i];
      lower += std::min(at_min, at_full);
      upper += std::max(at_min, at_full);
    }
    bounds.lower[j] = lower;
    bounds.upper[j] = upper;
  }
}

}  // namespace myospace
