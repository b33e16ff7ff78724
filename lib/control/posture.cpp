#include "control/posture.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <memory>

#include "common/error.h"
#include "skeleton/muscle_path.h"

namespace myospace {

namespace {

// q-space direction of each generalized speed at the working q: d_i = N(q) e_i
MatrixX speedDirections(Skeleton& skeleton) {
  MatrixX directions;
  skeleton.calcSpeedMatrix(directions);
  return directions;
}

}  // namespace

void calcPotentialGradient(const PosturePotential& potential, Skeleton& skeleton, double step,
                           VectorX& gradient) {
  MYO_DEMAND(step > 0, "calcPotentialGradient: step must be > 0");
  const VectorX q0 = skeleton.q(), u0 = skeleton.u();
  const int nu = skeleton.nu();
  const MatrixX directions = speedDirections(skeleton);
  // central differences along each direction
  gradient.resize(nu);
  for (int i = 0; i < nu; ++i) {
    const double plus = potential(q0 + step * directions.col(i));
    const double minus = potential(q0 - step * directions.col(i));
    gradient(i) = (plus - minus) / (2 * step);
  }
  skeleton.setState(q0, u0);
}

// ---- joint centering

bool JointCenteringPotential::centers(const Skeleton& skeleton, int c) {
  const Coordinate& coordinate = skeleton.model().coordinate(c);
  const double half_range = 0.5 * (coordinate.range_max - coordinate.range_min);
  return skeleton.coordinateQIndex(c) >= 0 && !coordinate.locked && half_range > 0 && std::isfinite(half_range);
}

JointCenteringPotential::JointCenteringPotential(const Skeleton& skeleton, double weight)
    : JointCenteringPotential(skeleton, std::vector<double>(skeleton.model().numCoordinates(), weight)) {}

JointCenteringPotential::JointCenteringPotential(const Skeleton& skeleton, const std::vector<double>& weights)
    : m_nu(skeleton.nu()) {
  const Model& model = skeleton.model();
  MYO_DEMAND(static_cast<int>(weights.size()) == model.numCoordinates(),
             "JointCenteringPotential: one weight per coordinate");
  for (int c = 0; c < model.numCoordinates(); ++c) {
    if (!centers(skeleton, c)) continue;
    const Coordinate& coordinate = model.coordinate(c);
    m_terms.push_back({skeleton.coordinateQIndex(c), skeleton.coordinateUIndex(c),
                       0.5 * (coordinate.range_max + coordinate.range_min),
                       0.5 * (coordinate.range_max - coordinate.range_min), weights[c]});
  }
}

double JointCenteringPotential::calcValue(const VectorX& q) const {
  double value = 0;
  for (const Term& t : m_terms) {
    const double x = (q(t.q_index) - t.center) / t.half_range;
    value += 0.5 * t.weight * x * x;
  }
  return value;
}

void JointCenteringPotential::calcGradient(const VectorX& q, VectorX& gradient) const {
  // scalar coordinates have q_dot = u: d/du_i is d/dq_i
  gradient.setZero(m_nu);
  for (const Term& t : m_terms)
    gradient(t.u_index) += t.weight * (q(t.q_index) - t.center) / (t.half_range * t.half_range);
}

PosturePotential JointCenteringPotential::asPotential() const {
  return [self = *this](const VectorX& q) { return self.calcValue(q); };
}

// ---- Eq 32 and Eq 33

double calcJointStrengthEffort(const VectorX& g, const MuscleTorqueBounds& bounds,
                               const VectorX& weights) {
  MYO_DEMAND(bounds.lower.size() == g.size() && bounds.upper.size() == g.size() &&
                 weights.size() == g.size(),
             "calcJointStrengthEffort: sizes differ");
  double value = 0;
  for (int i = 0; i < g.size(); ++i) {
    if (weights(i) == 0 || g(i) == 0) continue;
    const double bound = g(i) >= 0 ? bounds.upper(i) : bounds.lower(i);  // Eq 32
    if (!(bound * g(i) > 0))
      throw SimulationError("joint strength effort (Eq 32): the muscles cannot hold gravity "
                            "about generalized speed " + std::to_string(i) + ": g = " +
                            detail::formatNumber(g(i)) + ", torque bound = " +
                            detail::formatNumber(bound));
    const double ratio = g(i) / bound;
    value += weights(i) * ratio * ratio;
  }
  return value;
}

double calcMuscleEffort(const VectorX& g, const MatrixX& K, const std::vector<int>& dofs) {
  MYO_DEMAND(K.rows() == g.size(), "calcMuscleEffort: K_Gamma and g sizes differ");
  const int n = dofs.empty() ? static_cast<int>(g.size()) : static_cast<int>(dofs.size());
  MatrixX KS(n, K.cols());
  VectorX gS(n);
  for (int i = 0; i < n; ++i) {
    const int row = dofs.empty() ? i : dofs[i];
    KS.row(i) = K.row(row);
    gS(i) = g(row);
  }
  // g^T (K K^T)^-1 g = |L^-1 g|^2 with K K^T = L L^T  (Eq 33)
  const Eigen::LLT<MatrixX> llt(KS * KS.transpose());
  if (llt.info() != Eigen::Success)
    throw SimulationError("muscle effort (Eq 33): K_Gamma K_Gamma^T is singular on the " +
                          std::to_string(n) + " dofs used (a dof no muscle acts on?)");
  return llt.matrixL().solve(gS).squaredNorm();
}

std::vector<int> findActuatedDofs(Skeleton& skeleton, MuscleActuation& muscles) {
  MatrixX K;
  VectorX passive;
  muscles.calcActivationGains(skeleton, K, passive);
  std::vector<int> dofs;
  for (int i = 0; i < skeleton.nu(); ++i)
    if (K.row(i).cwiseAbs().maxCoeff() > 0) dofs.push_back(i);
  return dofs;
}

namespace {

// What the muscle-effort potential and its gradient share: the actuated dofs (from the gains
// at the working state), Eq 32's w_i on them, and the scratch of an evaluation.
struct EffortScratch {
  MatrixX K;
  VectorX passive, gravity, weights, zero_u;
  MuscleTorqueBounds bounds;
  std::vector<int> dofs;

  EffortScratch(Skeleton& skeleton, MuscleActuation& muscles, const VectorX& dof_weights) {
    const int nu = skeleton.nu();
    MYO_DEMAND(dof_weights.size() == 0 || dof_weights.size() == nu, "makeMuscleEffortPotential: one weight per dof");
    dofs = findActuatedDofs(skeleton, muscles);
    weights = VectorX::Zero(nu);
    for (int i : dofs) weights(i) = dof_weights.size() == 0 ? 1.0 : dof_weights(i);
    if (dof_weights.size() != 0)
      for (int i = 0; i < nu; ++i)
        MYO_DEMAND(dof_weights(i) >= 0 && (dof_weights(i) == 0 || weights(i) == dof_weights(i)),
                   "makeMuscleEffortPotential: a weight < 0, or > 0 on a dof no muscle acts on");
    zero_u = VectorX::Zero(nu);
  }

  // U_p at the skeleton's working q from the gains in K and passive (Eq 32 or 33)
  double value(const Skeleton& skeleton, const MuscleActuation& muscles, MuscleEffortMeasure measure) {
    skeleton.calcGravity(gravity);
    if (measure == MuscleEffortMeasure::MuscleEffort) return calcMuscleEffort(gravity, K, dofs);
    calcMuscleTorqueBounds(K, passive, muscles.getMinimumActivations(), bounds);
    return calcJointStrengthEffort(gravity, bounds, weights);
  }
};

}  // namespace

PosturePotential makeMuscleEffortPotential(Skeleton& skeleton, MuscleActuation& muscles,
                                           MuscleEffortMeasure measure, const VectorX& dof_weights) {
  auto scratch = std::make_shared<EffortScratch>(skeleton, muscles, dof_weights);
  Skeleton* skel = &skeleton;
  MuscleActuation* act = &muscles;
  return [scratch, skel, act, measure](const VectorX& q) {
    skel->setState(q, scratch->zero_u);
    act->calcActivationGains(*skel, scratch->K, scratch->passive);
    return scratch->value(*skel, *act, measure);
  };
}

PostureGradient makeMuscleEffortGradient(Skeleton& skeleton, StiffTendonActuation& muscles,
                                         MuscleEffortMeasure measure, const VectorX& dof_weights) {
  struct Scratch : EffortScratch {
    using EffortScratch::EffortScratch;
    std::vector<std::vector<int>> crossing;  // per u index: the muscles its coordinates move
    // L, K_f, f_P, K_Gamma and Gamma_P at the posture (0) and at the perturbed posture
    MatrixX L0, L, K0;
    VectorX force_gains0, force_gains, passive_forces0, passive_forces, passive0;
    VectorX q0, u0, q;
    MatrixX directions;
  };
  const int nu = skeleton.nu();
  auto scratch = std::make_shared<Scratch>(skeleton, muscles, dof_weights);
  scratch->crossing.resize(nu);
  const Model& model = skeleton.model();
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const int u = skeleton.coordinateUIndex(c);
    if (u < 0) continue;
    for (int m : muscles.paths().findMusclesCrossing(c)) scratch->crossing[u].push_back(m);
  }
  for (std::vector<int>& list : scratch->crossing) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  Skeleton* skel = &skeleton;
  StiffTendonActuation* act = &muscles;
  return [scratch, skel, act, measure](Skeleton& s, double step, VectorX& gradient) {
    MYO_DEMAND(&s == skel, "makeMuscleEffortGradient: a different skeleton");
    MYO_DEMAND(step > 0, "makeMuscleEffortGradient: step must be > 0");
    Scratch& w = *scratch;
    w.q0 = skel->q();
    w.u0 = skel->u();
    const VectorX &q0 = w.q0, &u0 = w.u0;
    const int n = skel->nu();
    skel->calcSpeedMatrix(w.directions);  // no allocation once sized
    // every muscle at the posture, kept; then per dof only the muscles the perturbation
    // moves get new paths and gains (their L rows, K_f, f_P and K_Gamma columns), and are
    // put back by copying the posture's values. K_Gamma and Gamma_P are then exactly those
    // of a full evaluation: K_Gamma column by column, Gamma_P as the same sum L^T f_P.
    skel->setState(q0, w.zero_u);
    act->calcActivationGains(*skel, w.K, w.passive);
    w.L0 = act->paths().getMuscleJacobian();
    w.force_gains0 = act->getForceGains();
    w.passive_forces0 = act->getPassiveForces();
    w.K0 = w.K;
    w.passive0 = w.passive;
    w.L = w.L0;
    w.force_gains = w.force_gains0;
    w.passive_forces = w.passive_forces0;
    gradient.resize(n);
    for (int i = 0; i < n; ++i) {
      const std::vector<int>& moved = w.crossing[static_cast<size_t>(i)];
      double sides[2];
      for (int side = 0; side < 2; ++side) {
        w.q = q0;
        w.q.noalias() += (side == 0 ? step : -step) * w.directions.col(i);
        skel->setState(w.q, w.zero_u);
        if (!moved.empty()) {
          act->calcMuscleGains(*skel, moved, w.L, w.force_gains, w.passive_forces);
          for (int m : moved)  // Eq 15, as calcTorqueActivationGain
            for (int j = 0; j < n; ++j) w.K(j, m) = -w.L(m, j) * w.force_gains[m];
          if (measure == MuscleEffortMeasure::JointStrength) calcPassiveTorques(w.L, w.passive_forces, w.passive);
        }
        sides[side] = w.value(*skel, *act, measure);
      }
      gradient(i) = (sides[0] - sides[1]) / (2 * step);
      for (int m : moved) {  // those muscles back at the posture for the next dof
        w.L.row(m) = w.L0.row(m);
        w.force_gains[m] = w.force_gains0[m];
        w.passive_forces[m] = w.passive_forces0[m];
        w.K.col(m) = w.K0.col(m);
      }
      if (!moved.empty()) w.passive = w.passive0;
    }
    skel->setState(q0, u0);
  };
}

void calcPostureTorque(const PostureGains& gains, const VectorX& gradient, const VectorX& u,
                       VectorX& posture_torque) {
  MYO_DEMAND(gradient.size() == u.size(), "calcPostureTorque: sizes differ");
  posture_torque = -gains.stiffness * gradient - gains.damping * u;  // Eq 35/39
}

}  // namespace myospace
