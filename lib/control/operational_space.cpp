#include "control/operational_space.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace myospace {

OperationalSpace::OperationalSpace(const TaskStack& stack, const Skeleton& skeleton,
                                   OperationalSpaceOptions options)
    : m_stack(stack), m_nu(skeleton.nu()), m_options(options) {
  const int nu = m_nu;
  m_A.setZero(nu, nu);
  m_N.setIdentity(nu, nu);
  m_NT.setIdentity(nu, nu);
  m_b.setZero(nu);
  m_g.setZero(nu);
  m_Ainv_b.setZero(nu);
  m_Ainv_g.setZero(nu);
  m_scratch_nu.setZero(nu);
  m_scratch_nu2.setZero(nu);
  m_G.resize(0, nu);
  m_constraint_acceleration.setZero(nu);
  m_levels.resize(stack.getNumLevels());
  for (int k = 0; k < stack.getNumLevels(); ++k) {
    TaskLevel& level = m_levels[k];
    const int m = stack.getLevelDimension(k);
    level.dimension = m;
    level.kin.resize(m, nu);
    level.J_projected.setZero(m, nu);
    level.Lambda.setZero(m, m);
    level.Jbar.setZero(nu, m);
    level.mu.setZero(m);
    level.p.setZero(m);
    level.Ainv_Jpt.setZero(nu, m);
    level.Ainv_Jt.setZero(nu, m);
    level.Phi.setZero(m, m);
    level.Lambda_truncated.setZero(m, m);
    level.eigen = Eigen::SelfAdjointEigenSolver<MatrixX>(m);
    for (const auto& task : stack.getLevelTasks(k)) {
      m_task_kin.emplace_back();
      m_task_kin.back().resize(task->getDimension(), nu);
    }
  }
}

const MatrixX& OperationalSpace::getMassMatrix() const {
  MYO_DEMAND(m_skeleton != nullptr, "OperationalSpace::getMassMatrix before update()");
  if (!m_A_valid) {
    m_skeleton->calcMassMatrix(m_A);
    m_A_valid = true;
  }
  return m_A;
}

void OperationalSpace::solveMassMatrix(const VectorX& v, VectorX& x) const {
  MYO_DEMAND(m_skeleton != nullptr, "OperationalSpace::solveMassMatrix before update()");
  m_skeleton->multiplyByMassMatrixInverse(v, x);
}

void OperationalSpace::multiplyByMassMatrix(const VectorX& v, VectorX& x) const {
  MYO_DEMAND(m_skeleton != nullptr, "OperationalSpace::multiplyByMassMatrix before update()");
  m_skeleton->multiplyByMassMatrix(v, x);
}

template <class M>
void OperationalSpace::applyConstrainedInverseInPlace(M& X) const {
  // A^-1 column by column with Simbody's O(n) operator (no explicit A)
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    m_scratch_nu = X.col(j);
    m_skeleton->multiplyByMassMatrixInverse(m_scratch_nu, m_scratch_nu2);
    X.col(j) = m_scratch_nu2;
  }
  if (m_G.rows() > 0) X -= m_Ainv_Gt * (m_Sinv * (m_G * X)).eval();
}

void OperationalSpace::applyConstrainedInverse(const VectorX& v, VectorX& x) const {
  x = v;
  applyConstrainedInverseInPlace(x);
}

void OperationalSpace::updateConstraints(const Skeleton& skeleton) {
  if (skeleton.numConstraintEquations() == 0) {
    m_G.resize(0, m_nu);
    m_c.resize(0);
    m_constraint_rank = 0;
    m_constraint_acceleration.setZero(m_nu);
    return;
  }
  skeleton.calcConstraintAccelerationEquations(m_G, m_c);
  const int m = static_cast<int>(m_G.rows());
  m_Ainv_Gt = m_G.transpose();
  for (int j = 0; j < m; ++j) {
    m_scratch_nu = m_Ainv_Gt.col(j);
    skeleton.multiplyByMassMatrixInverse(m_scratch_nu, m_scratch_nu2);
    m_Ainv_Gt.col(j) = m_scratch_nu2;
  }
  // S = G A^-1 G^T, scaled to unit diagonal (the equations mix m and rad) for a scale-free
  // truncated inverse
  m_S.noalias() = m_G * m_Ainv_Gt;
  m_constraint_scale.resize(m);
  for (int i = 0; i < m; ++i) m_constraint_scale[i] = m_S(i, i) > 0 ? 1.0 / std::sqrt(m_S(i, i)) : 0.0;
  m_S = m_constraint_scale.asDiagonal() * (0.5 * (m_S + m_S.transpose())) * m_constraint_scale.asDiagonal();
  m_constraint_eigen.compute(m_S);
  const VectorX& s = m_constraint_eigen.eigenvalues();
  const MatrixX& V = m_constraint_eigen.eigenvectors();
  // eigenvalues of a unit-diagonal matrix are O(1); a redundant equation gives roundoff
  constexpr double kRedundantConstraint = 1e-10;
  m_Sinv.setZero(m, m);
  m_constraint_rank = 0;
  for (int i = 0; i < m; ++i)
    if (s[i] > kRedundantConstraint) {
      ++m_constraint_rank;
      m_Sinv.noalias() += (1.0 / s[i]) * V.col(i) * V.col(i).transpose();
    }
  m_Sinv = m_constraint_scale.asDiagonal() * m_Sinv * m_constraint_scale.asDiagonal();
  m_constraint_acceleration.noalias() = m_Ainv_Gt * (m_Sinv * m_c);
}

void OperationalSpace::update(const Skeleton& skeleton) {
  MYO_DEMAND(skeleton.nu() == m_nu, "OperationalSpace: skeleton size changed");
  // b, g and their images under A^-1 (Simbody's O(n) operator: the explicit A, O(n^2) to
  // form, is made only when asked for)
  m_skeleton = &skeleton;
  m_A_valid = false;
  skeleton.calcCoriolis(m_b);
  skeleton.calcGravity(m_g);
  // the skeleton's own passive elements (joint limits, springs, bushings) load it like
  // gravity does: compensated with it (zero in a model without them)
  skeleton.calcPassiveElementLoad(m_passive_load);
  m_g += m_passive_load;
  updateConstraints(skeleton);
  // P b and P g (A^-1 b, A^-1 g without constraints)
  applyConstrainedInverse(m_b, m_Ainv_b);
  applyConstrainedInverse(m_g, m_Ainv_g);
  // a singular A (a massless chain) makes the articulated-body inverse non-finite
  if (!m_Ainv_b.allFinite() || !m_Ainv_g.allFinite())
    throw SimulationError("operational space: the mass matrix is not positive definite");

  m_N.setIdentity();
  int task_index = 0;
  for (int k = 0; k < getNumLevels(); ++k) {
    TaskLevel& level = m_levels[k];
    // stack the level's tasks
    const auto& tasks = m_stack.getLevelTasks(k);
    for (size_t t = 0; t < tasks.size(); ++t) {
      TaskKinematics& kin = m_task_kin[task_index++];
      tasks[t]->calcKinematics(skeleton, kin);
      const int offset = m_stack.getTaskOffset(k, static_cast<int>(t));
      const int m = tasks[t]->getDimension();
      level.kin.x.segment(offset, m) = kin.x;
      level.kin.xdot.segment(offset, m) = kin.xdot;
      level.kin.J.middleRows(offset, m) = kin.J;
      level.kin.bias.segment(offset, m) = kin.bias;
    }
    updateLevel(level, k);
  }
  m_NT = m_N.transpose();
}

void OperationalSpace::updateLevel(TaskLevel& level, int k) {
  const MatrixX& J = level.kin.J;
  // J_{k|prec} = J_k N_k
  if (k == 0)
    level.J_projected = J;
  else
    level.J_projected.noalias() = J * m_N;
  // A^-1 J_{k|prec}^T and Phi = J_{k|prec} A^-1 J_{k|prec}^T (symmetrised)
  level.Ainv_Jpt = level.J_projected.transpose();
  applyConstrainedInverseInPlace(level.Ainv_Jpt);
  level.Phi.noalias() = level.J_projected * level.Ainv_Jpt;
  level.Phi = 0.5 * (level.Phi + level.Phi.transpose()).eval();
  // truncated (and optionally damped) inverse from the eigendecomposition
  level.eigen.compute(level.Phi);
  const VectorX& s = level.eigen.eigenvalues();  // ascending
  const MatrixX& V = level.eigen.eigenvectors();
  const int m = level.dimension;
  const double largest = m > 0 ? s(m - 1) : 0.0;
  // Relative to the unprojected J_k A^-1 J_k^T (whose largest eigenvalue bounds the
  // projected one's and is at least its largest diagonal): a level that higher levels
  // leave no room for has a projected matrix of pure roundoff, ~1e-32 of that scale.
  if (k == 0) {
    level.Ainv_Jt = level.Ainv_Jpt;  // J_{0|prec} = J_0
  } else {
    level.Ainv_Jt = J.transpose();
    applyConstrainedInverseInPlace(level.Ainv_Jt);
  }
  double reference = largest;
  for (int i = 0; i < m; ++i) reference = std::max(reference, J.row(i).dot(level.Ainv_Jt.col(i)));
  const double threshold = m_options.singular_value_threshold * reference;
  level.rank = 0;
  level.Lambda.setZero();
  level.Lambda_truncated.setZero();
  const double damping2 = m_options.damping * m_options.damping;
  for (int i = 0; i < m; ++i) {
    if (!(s(i) > threshold) || reference <= 0) continue;
    ++level.rank;
    const auto v = V.col(i);
    level.Lambda_truncated.noalias() += (1.0 / s(i)) * v * v.transpose();
    level.Lambda.noalias() += (s(i) / (s(i) * s(i) + damping2)) * v * v.transpose();
  }
  level.condition_number = (m > 0 && s(0) > 0) ? largest / s(0)
                                               : std::numeric_limits<double>::infinity();
  // J-bar (Eq 20) with the exact pseudo-inverse; mu (Eq 23) and p (Eq 24)
  level.Jbar.noalias() = level.Ainv_Jpt * level.Lambda_truncated;
  level.mu.noalias() = level.Lambda * (J * (m_Ainv_b - m_constraint_acceleration) - level.kin.bias);
  level.p.noalias() = level.Lambda * (J * m_Ainv_g);
  // N_{k+1} = N_k - J-bar_{k|prec} J_{k|prec}
  m_N.noalias() -= level.Jbar * level.J_projected;
}

void OperationalSpace::calcTaskTorque(const std::vector<VectorX>& desired_accelerations,
                                      std::vector<VectorX>& forces, VectorX& task_torque) const {
  MYO_DEMAND(static_cast<int>(desired_accelerations.size()) == getNumLevels(),
             "calcTaskTorque: one desired acceleration per level");
  forces.resize(getNumLevels());
  task_torque.setZero(m_nu);
  for (int k = 0; k < getNumLevels(); ++k) {
    const TaskLevel& level = m_levels[k];
    MYO_DEMAND(desired_accelerations[k].size() == level.dimension,
               "calcTaskTorque: desired acceleration of the wrong size");
    // f_k = Lambda_k (a*_k - J_k A^-1 Gamma_{<k}) + mu_k + p_k
    VectorX& f = forces[k];
    f = desired_accelerations[k];
    if (k > 0) f.noalias() -= level.Ainv_Jt.transpose() * task_torque;
    f = (level.Lambda * f + level.mu + level.p).eval();
    task_torque.noalias() += level.J_projected.transpose() * f;
  }
}

void OperationalSpace::projectPostureTorque(const VectorX& posture_torque, VectorX& projected) const {
  MYO_DEMAND(posture_torque.size() == m_nu, "projectPostureTorque: wrong size");
  projected.noalias() = m_NT * posture_torque;
}

}  // namespace myospace
