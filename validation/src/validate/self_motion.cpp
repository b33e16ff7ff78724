/// @file self_motion.cpp
/// Tracing a self-motion manifold by continuation and Newton (see self_motion.h).

#include "validate/self_motion.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace::validate {
namespace {

constexpr double kPositionTolerance = 1e-12;  // m: Newton stops here (rounding ~1e-16 m)
constexpr int kNewtonIterations = 30;

struct Solver {
  Skeleton& skeleton;
  const SelfMotionSpec& spec;
  int swept_q = 0;
  int other[2] = {0, 0};  // q (= u) indices of the solved coordinates
  MatrixX J;

  // q[other] so that the station is at the target with q[swept] fixed; false if Newton
  // does not converge or the 2 x 2 Jacobian is singular
  bool project(VectorX& q) {
    const VectorX u = VectorX::Zero(skeleton.nu());
    for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
      skeleton.setState(q, u);
      const Vec3 p = skeleton.calcStationPosition(spec.body, spec.point);
      const Eigen::Vector2d error(p.x() - spec.target_x, p.y() - spec.target_y);
      if (error.norm() < kPositionTolerance) return true;
      skeleton.calcStationJacobian(spec.body, spec.point, J);
      Eigen::Matrix2d Jr;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) Jr(i, j) = J(i, other[j]);
      const double det = Jr(0, 0) * Jr(1, 1) - Jr(0, 1) * Jr(1, 0);
      if (std::fabs(det) < 1e-9) return false;  // m^2: the arm is stretched out
      const Eigen::Vector2d dq(-(Jr(1, 1) * error[0] - Jr(0, 1) * error[1]) / det,
                               -(-Jr(1, 0) * error[0] + Jr(0, 0) * error[1]) / det);
      if (dq.norm() > 0.5) return false;  // rad: jumping branches, not converging
      q[other[0]] += dq[0];
      q[other[1]] += dq[1];
    }
    return false;
  }

  bool inRange(const VectorX& q) const {
    const Model& model = skeleton.model();
    for (int c = 0; c < model.numCoordinates(); ++c) {
      const double value = q[skeleton.coordinateQIndex(c)];
      if (value < model.coordinate(c).range_min || value > model.coordinate(c).range_max) return false;
    }
    return true;
  }

  // the posture at swept value `value`, by Newton from `guess`
  bool postureAt(double value, const VectorX& guess, VectorX& q) {
    q = guess;
    q[swept_q] = value;
    return project(q) && inRange(q);
  }
};

}  // namespace

SelfMotionManifold traceSelfMotionManifold(Skeleton& skeleton, const SelfMotionSpec& spec, const VectorX& start,
                                           const PosturePotential& potential) {
  MYO_DEMAND(skeleton.nq() == 3 && skeleton.nu() == 3, "traceSelfMotionManifold: a planar 3-coordinate arm");
  MYO_DEMAND(spec.step > 0, "traceSelfMotionManifold: step > 0");
  Solver solver{skeleton, spec, 0, {0, 0}, MatrixX()};
  solver.swept_q = skeleton.coordinateQIndex(spec.coordinate);
  for (int i = 0, k = 0; i < 3; ++i)
    if (i != solver.swept_q) solver.other[k++] = i;

  VectorX q0 = start;
  if (!solver.project(q0))
    throw SimulationError("self-motion manifold: the start posture cannot be brought to the target (" +
                          detail::formatNumber(spec.target_x) + ", " + detail::formatNumber(spec.target_y) + ") m");
  // continuation both ways from the start; each step starts Newton at its neighbour
  std::vector<VectorX> down, up;
  for (int direction : {-1, 1}) {
    std::vector<VectorX>& out = direction < 0 ? down : up;
    VectorX previous = q0, q;
    while (solver.postureAt(previous[solver.swept_q] + direction * spec.step, previous, q)) {
      out.push_back(q);
      previous = q;
    }
  }
  SelfMotionManifold m;
  m.postures.assign(down.rbegin(), down.rend());
  m.postures.push_back(q0);
  m.postures.insert(m.postures.end(), up.begin(), up.end());
  for (const VectorX& q : m.postures) m.potentials.push_back(potential(q));
  const size_t best = static_cast<size_t>(std::min_element(m.potentials.begin(), m.potentials.end()) - m.potentials.begin());

  // golden section on [best - 1, best + 1] (the ends of the trace stay as they are)
  const size_t lo_index = best == 0 ? 0 : best - 1, hi_index = std::min(best + 1, m.postures.size() - 1);
  double lo = m.postures[lo_index][solver.swept_q], hi = m.postures[hi_index][solver.swept_q];
  const VectorX guess = m.postures[best];
  auto evaluate = [&](double value, VectorX& q) {
    if (!solver.postureAt(value, guess, q)) return 1e300;
    return potential(q);
  };
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  VectorX qa, qb;
  double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
  double fa = evaluate(a, qa), fb = evaluate(b, qb);
  while (hi - lo > 1e-7) {  // rad
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      qb = qa;
      a = hi - ratio * (hi - lo);
      fa = evaluate(a, qa);
    } else {
      lo = a;
      a = b;
      fa = fb;
      qa = qb;
      b = lo + ratio * (hi - lo);
      fb = evaluate(b, qb);
    }
  }
  m.minimum_q = guess;
  m.minimum_potential = m.potentials[best];
  if (fa < m.minimum_potential) {
    m.minimum_q = qa;
    m.minimum_potential = fa;
  }
  if (fb < m.minimum_potential) {
    m.minimum_q = qb;
    m.minimum_potential = fb;
  }
  return m;
}

}  // namespace myospace::validate
