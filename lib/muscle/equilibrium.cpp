#include "muscle/equilibrium.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "muscle/stiff_tendon.h"

namespace myospace {

namespace {

struct Residual {
  double value = 0;           // fibre force along tendon - tendon force, N
  double tendon_force = 0;    // N
  double fiber_velocity = 0;  // m/s
};

class EquilibriumProblem {
 public:
  EquilibriumProblem(const Musculotendon& muscle, double a, double l, double l_dot,
                     EquilibriumVelocity velocity)
      : m_muscle(muscle), m_p(muscle.getParameters()), m_a(a), m_l(l), m_l_dot(l_dot),
        m_shared(velocity == EquilibriumVelocity::StiffnessShared && l_dot != 0.0) {}

  Residual evaluate(double l_m) const {
    const double f_iso = m_p.max_isometric_force;
    const Pennation pen = m_muscle.getPennation().calcPennation(l_m);
    const double l_norm = l_m / m_p.optimal_fiber_length;
    const double l_tendon = m_l - l_m * pen.cos;
    const CurveValue fal = m_muscle.calcActiveForceLength(l_norm);
    const CurveValue fpe = m_muscle.calcPassiveForceLength(l_norm);
    const CurveValue fse = m_muscle.calcTendonForceLength(l_tendon / m_p.tendon_slack_length);
    double fv = 1, v_norm = 0;
    if (m_shared) {
      // series stiffnesses (static fibre force) share the path speed
      const double fiber_force = f_iso * (m_a * fal.value + fpe.value);
      const double fiber_stiffness = f_iso * (m_a * fal.slope + fpe.slope) / m_p.optimal_fiber_length;
      // d(cos alpha)/d(l_M); 0 when unpennated (also at l_M = 0, the Thelen minimum)
      const double dcos_dl = pen.sin > 0 ? pen.sin * pen.sin / (pen.cos * l_m) : 0.0;
      const double k_fiber = (fiber_stiffness * pen.cos + fiber_force * dcos_dl) * pen.cos;
      const double k_tendon = fse.slope * f_iso / m_p.tendon_slack_length;
      double tendon_speed = m_l_dot;
      if (std::abs(k_fiber + k_tendon) > 1e-12 * f_iso / m_p.tendon_slack_length &&
          l_tendon > m_p.tendon_slack_length)
        tendon_speed = k_fiber / (k_fiber + k_tendon) * m_l_dot;
      v_norm = (m_l_dot - tendon_speed) * pen.cos / m_muscle.getMaxFiberVelocity();
      fv = m_muscle.calcForceVelocity(v_norm, m_a).value;
    }
    const double fiber = f_iso * (m_a * fal.value * fv + fpe.value + m_muscle.getFiberDamping() * v_norm);
    return {fiber * pen.cos - f_iso * fse.value, f_iso * fse.value,
            v_norm * m_muscle.getMaxFiberVelocity()};
  }

 private:
  const Musculotendon& m_muscle;
  const MuscleParameters& m_p;
  double m_a, m_l, m_l_dot;
  bool m_shared;
};

std::string describe(const Musculotendon& muscle, double a, double l, double l_dot) {
  return "muscle \"" + muscle.getName() + "\": activation = " + detail::formatNumber(a) +
         ", musculotendon length = " + detail::formatNumber(l) +
         " m, musculotendon speed = " + detail::formatNumber(l_dot) + " m/s";
}

// Brent's method for f(x) = 0 on [a, b] with f(a) < 0 <= f(b); false if 200 steps do not
// reach the x tolerance (then *root is the last iterate)
template <class Function>
bool solveBrent(const Function& f, double a_x, double b_x, double fa, double fb, double x_tol,
                double* root, int* evaluations) {
  double c_x = a_x, fc = fa, d = b_x - a_x, e = d;
  for (int it = 0; it < 200; ++it) {
    if ((fb > 0 && fc > 0) || (fb < 0 && fc < 0)) {
      c_x = a_x, fc = fa, d = b_x - a_x, e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a_x = b_x, b_x = c_x, c_x = a_x;
      fa = fb, fb = fc, fc = fa;
    }
    const double tol = 2 * 4e-16 * std::abs(b_x) + 0.5 * x_tol;
    const double m = 0.5 * (c_x - b_x);
    if (std::abs(m) <= tol || fb == 0) {
      *root = b_x;
      return true;
    }
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // inverse quadratic interpolation or secant
      const double s = fb / fa;
      double pq, q;
      if (a_x == c_x) {
        pq = 2 * m * s;
        q = 1 - s;
      } else {
        const double qa = fa / fc, rb = fb / fc;
        pq = s * (2 * m * qa * (qa - rb) - (b_x - a_x) * (rb - 1));
        q = (qa - 1) * (rb - 1) * (s - 1);
      }
      if (pq > 0) q = -q; else pq = -pq;
      if (2 * pq < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = pq / q;
      } else {
        d = m, e = m;
      }
    } else {
      d = m, e = m;
    }
    a_x = b_x, fa = fb;
    b_x += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b_x);
    ++*evaluations;
  }
  *root = b_x;
  return false;
}

}  // namespace

EquilibriumResult calcEquilibriumFiberLength(const Musculotendon& muscle, double activation,
                                             double l, double l_dot, EquilibriumVelocity velocity) {
  if (!std::isfinite(activation) || !std::isfinite(l) || !std::isfinite(l_dot))
    throw SimulationError("fibre equilibrium: non-finite input for " +
                          describe(muscle, activation, l, l_dot));
  const MuscleParameters& p = muscle.getParameters();
  const double a = muscle.getActivationDynamics().clampActivation(activation);
  EquilibriumResult result;
  // a family's own equilibrium (Schutte1993: OpenSim's computeIsometricForce)
  if (muscle.getCurves().calcOwnEquilibrium(muscle, activation, l, &result)) return result;
  // rigid tendon: the fibre length follows from the path
  if (p.tendon == TendonModel::Stiff) {
    const ContractionInfo info = calcStiffTendonContraction(muscle, a, l, l_dot);
    result.fiber_length = info.fiber_length;
    result.tendon_force = info.tendon_force;
    result.fiber_velocity = info.fiber_velocity;
    result.at_lower_bound = info.fiber_length <= muscle.getMinimumFiberLength();
    return result;
  }
  const EquilibriumProblem problem(muscle, a, l, l_dot, velocity);
  const double lower = muscle.getMinimumFiberLength();
  // upper end of the bracket: the tendon at its slack length (no tendon force)
  const double upper = muscle.getPennation().calcFiberLength(l, p.tendon_slack_length);
  auto atLowerBound = [&]() {
    const Residual r = problem.evaluate(lower);
    result.fiber_length = lower;
    result.tendon_force = r.tendon_force;
    result.fiber_velocity = 0;
    result.at_lower_bound = true;
    return result;
  };
  if (!(upper > lower)) return atLowerBound();
  // find a bracket [lo, hi] with r(lo) < 0 <= r(hi): scan upward from the lower bound,
  // so that the shortest stable balance (force rising through zero) is taken
  constexpr int kScan = 64;
  double lo = lower, hi = upper;
  Residual r_lo = problem.evaluate(lo), r_hi = problem.evaluate(hi);
  int evaluations = 2;
  if (r_lo.value >= 0) {
    bool found = false;
    double prev = lo;
    Residual r_prev = r_lo;
    for (int k = 1; k <= kScan && !found; ++k) {
      const double x = lower + (upper - lower) * k / kScan;
      const Residual r = k == kScan ? r_hi : problem.evaluate(x);
      ++evaluations;
      if (r_prev.value < 0 && r.value >= 0) {
        lo = prev, r_lo = r_prev, hi = x, r_hi = r;
        found = true;
      }
      prev = x, r_prev = r;
    }
    if (!found) return atLowerBound();
  } else if (r_hi.value < 0) {
    // a tendon at its slack length carries (almost) nothing: balance at the slack length
    if (r_hi.value > -1e-9 * p.max_isometric_force) {
      result.fiber_length = hi;
      result.tendon_force = r_hi.tendon_force;
      result.fiber_velocity = r_hi.fiber_velocity;
      result.iterations = evaluations;
      return result;
    }
    throw SimulationError("fibre equilibrium: no force balance (fibre force below tendon force "
                          "with a slack tendon) for " + describe(muscle, activation, l, l_dot));
  }
  // Brent's method on the bracket
  const double x_tol = 1e-15 * p.optimal_fiber_length + 4e-16 * hi;
  double root = 0;
  if (!solveBrent([&](double x) { return problem.evaluate(x).value; }, lo, hi, r_lo.value,
                  r_hi.value, x_tol, &root, &evaluations))
    throw SimulationError("fibre equilibrium did not converge in 200 iterations for " +
                          describe(muscle, activation, l, l_dot) + "; last fibre length " +
                          detail::formatNumber(root) + " m, force residual " +
                          detail::formatNumber(problem.evaluate(root).value) + " N");
  const Residual r = problem.evaluate(root);
  result.fiber_length = root;
  result.tendon_force = r.tendon_force;
  result.fiber_velocity = r.fiber_velocity;
  result.iterations = evaluations;
  return result;
}

}  // namespace myospace
