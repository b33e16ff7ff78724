#include "control/muscle_actuation.h"

#include "common/error.h"
#include "muscle/musculotendon.h"
#include "muscle/stiff_tendon.h"
#include "skeleton/muscle_path.h"
#include "skeleton/muscle_torques.h"

namespace myospace {

StiffTendonActuation::StiffTendonActuation(const Skeleton& skeleton)
    : m_paths(std::make_unique<MusclePaths>(skeleton)) {
  const auto& muscles = skeleton.model().muscles();
  const int r = static_cast<int>(muscles.size());
  m_muscles.reserve(r);
  m_minimum_activations.resize(r);
  for (int i = 0; i < r; ++i) {
    m_muscles.emplace_back(muscles[i].parameters, muscles[i].name);
    m_minimum_activations(i) = muscles[i].parameters.minimum_activation;
  }
  m_force_gains.setZero(r);
  m_passive_forces.setZero(r);
}

StiffTendonActuation::~StiffTendonActuation() = default;

int StiffTendonActuation::getNumMuscles() const { return static_cast<int>(m_muscles.size()); }

void StiffTendonActuation::calcActivationGains(const Skeleton& skeleton, MatrixX& K, VectorX& passive) {
  MYO_DEMAND(&skeleton == &m_paths->skeleton(), "StiffTendonActuation: a different skeleton");
  // l(q), l_dot and L(q), then K_f and f_P of the stiff tendon (Eq 11-14)
  m_paths->update();
  calcActivationGainsFromPaths(*m_paths, K, passive);
}

void StiffTendonActuation::calcActivationGainsFromPaths(const MusclePaths& paths, MatrixX& K, VectorX& passive) {
  MYO_DEMAND(paths.numMuscles() == getNumMuscles() && paths.nu() == m_paths->nu(),
             "StiffTendonActuation: paths of another model");
  for (int i = 0; i < getNumMuscles(); ++i) updateGains(paths, i);
  calcTorqueActivationGain(paths.getMuscleJacobian(), m_force_gains, K);  // Eq 15
  calcPassiveTorques(paths.getMuscleJacobian(), m_passive_forces, passive);  // Eq 17
}

void StiffTendonActuation::updateActivationGains(const Skeleton& skeleton, const std::vector<int>& muscles, MatrixX& K,
                                                 VectorX& passive) {
  MYO_DEMAND(&skeleton == &m_paths->skeleton(), "StiffTendonActuation: a different skeleton");
  m_paths->updatePositions(muscles);
  m_paths->updateSpeeds();
  for (int i : muscles) updateGains(*m_paths, i);
  calcTorqueActivationGain(m_paths->getMuscleJacobian(), m_force_gains, K);
  calcPassiveTorques(m_paths->getMuscleJacobian(), m_passive_forces, passive);
}

void StiffTendonActuation::calcMuscleGains(const Skeleton& skeleton, const std::vector<int>& muscles,
                                           MatrixX& jacobian, VectorX& force_gains, VectorX& passive_forces) {
  MYO_DEMAND(&skeleton == &m_paths->skeleton(), "StiffTendonActuation: a different skeleton");
  MYO_DEMAND(jacobian.rows() == getNumMuscles() && jacobian.cols() == m_paths->nu() &&
                 force_gains.size() == getNumMuscles() && passive_forces.size() == getNumMuscles(),
             "StiffTendonActuation::calcMuscleGains: wrong sizes");
  m_paths->updatePositions(muscles);
  m_paths->updateSpeeds();
  for (int i : muscles) {
    updateGains(*m_paths, i);
    jacobian.row(i) = m_paths->getMuscleJacobian().row(i);
    force_gains(i) = m_force_gains(i);
    passive_forces(i) = m_passive_forces(i);
  }
}

void StiffTendonActuation::updateGains(const MusclePaths& paths, int i) {
  // K_f and f_P do not depend on a (the Thelen f_V is taken at a = 1, stiff_tendon.h)
  const ContractionInfo info = calcStiffTendonContraction(m_muscles[i], 1.0, paths.getLengths()(i),
                                                          paths.getLengtheningSpeeds()(i));
  m_force_gains(i) = info.force_activation_gain;
  m_passive_forces(i) = info.passive_force_along_tendon;
}

}  // namespace myospace
