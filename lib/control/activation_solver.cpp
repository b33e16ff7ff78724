#include "control/activation_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace {
namespace {

// Givens rotation [c s; -s c] with [c s; -s c] [x; y] = [hypot(x, y); 0].
struct Givens {
  double c = 1, s = 0, r = 0;
};

Givens makeGivens(double x, double y) {
  Givens g;
  if (y == 0) {
    g.r = x;
    return g;
  }
  g.r = std::hypot(x, y);
  g.c = x / g.r;
  g.s = y / g.r;
  return g;
}

// Overshoot of a bound, relative to the bounds' magnitude, that counts as roundoff in
// the ratio tests (about 100 ulp).
constexpr double kBoundSlack = 1e-14;
// A shortfall below this times the torque scale counts as "t reached" (roundoff of the
// solves is ~1e-15 of it).
constexpr double kReachedTolerance = 1e-11;

// Q <- Q G^T on columns (i, j): keeps K_F = Q R when G is applied to rows (i, j) of R.
void rotateColumns(MatrixX& Q, int i, int j, const Givens& g) {
  const int n = static_cast<int>(Q.rows());
  for (int k = 0; k < n; ++k) {
    const double qi = Q(k, i), qj = Q(k, j);
    Q(k, i) = g.c * qi + g.s * qj;
    Q(k, j) = -g.s * qi + g.c * qj;
  }
}

}  // namespace

ActivationSolver::ActivationSolver(int num_rows, int num_columns, ActivationSolverOptions options)
    : m_n(num_rows), m_r(num_columns), m_options(options) {
  MYO_DEMAND(num_rows >= 1 && num_columns >= 1, "ActivationSolver needs n >= 1 and r >= 1");
  const int n = m_n, r = m_r;
  m_bound.assign(r, Bound::Lower);
  m_free.reserve(r);
  m_rejected.assign(r, 0);
  m_column_norm.setZero(r);
  m_Q.setZero(n, n);
  m_R.setZero(n, n);
  m_gradient.setZero(r);
  m_residual.setZero(n);
  m_bound_rhs.setZero(n);
  m_column.setZero(n);
  m_qtb.setZero(n);
  m_z.setZero(n);
  m_B.setZero(n, r);
  m_y.setZero(n);
  m_scaled.setZero(r);
  m_scaled_lower.setZero(r);
  m_scaled_upper.setZero(r);
  m_target_z.setZero(r);
  m_masked.setZero(r);
  m_L.setZero(n, n);
  m_lambda.setZero(n);
  m_rhs.setZero(n);
  m_work.setZero(n);
  m_work2.setZero(n);
  m_basis.setZero(n, n);
  m_gathered.setZero(n, r);
  m_multipliers.setZero(n);
  m_phase1_residual.setZero(n);
  m_pinned.assign(r, 0);
  m_previous_bound.assign(r, Bound::Lower);
  m_phase1_bound.assign(r, Bound::Lower);
  m_phase1_free.reserve(r);
  m_phase1_activations.setZero(r);
}

const ActivationSolverReport& ActivationSolver::solve(const MatrixX& K, const VectorX& target,
                                                      const VectorX& weights, const VectorX& lower,
                                                      const VectorX& upper, VectorX& activations) {
  MYO_DEMAND(K.rows() == m_n && K.cols() == m_r, "ActivationSolver: K has the wrong size");
  MYO_DEMAND(target.size() == m_n, "ActivationSolver: target has the wrong size");
  MYO_DEMAND(weights.size() == m_r && lower.size() == m_r && upper.size() == m_r,
             "ActivationSolver: weights or bounds have the wrong size");
  MYO_DEMAND(K.allFinite() && target.allFinite(), "ActivationSolver: K or target not finite");
  for (int j = 0; j < m_r; ++j) {
    MYO_DEMAND(weights(j) > 0 && std::isfinite(weights(j)), "ActivationSolver: weight <= 0");
    MYO_DEMAND(std::isfinite(lower(j)) && std::isfinite(upper(j)) && lower(j) <= upper(j),
               "ActivationSolver: bounds not finite or lower > upper");
  }
  if (activations.size() != m_r) activations.resize(m_r);  // the only allocation, caller's

  m_report = ActivationSolverReport{};
  m_lambda.setZero();
  m_torque_scale = target.norm();
  for (int j = 0; j < m_r; ++j) {
    m_column_norm(j) = K.col(j).norm();
    m_torque_scale += m_column_norm(j) * std::max(std::abs(lower(j)), std::abs(upper(j)));
  }

  m_report.warm_started =
      m_options.warm_start && m_have_warm_start && tryWarmStart(K, target, weights, lower, upper, activations);
  if (!m_report.warm_started) {
    m_report = ActivationSolverReport{};
    m_report.phase1_warm_started = m_options.warm_start && m_have_phase1_start;
    solveBoundedLeastSquares(K, target, lower, upper, activations, m_report.phase1_warm_started);
    const bool phase1_converged = m_report.converged;
    solveMinimumEffort(K, weights, lower, upper, activations);
    m_report.converged = m_report.converged && phase1_converged;
  }

  // report the result as it is
  m_residual.noalias() = K * activations;
  m_residual -= target;
  m_report.shortfall = m_residual.norm();
  // the next solve may start from this active set if t was reached
  m_have_warm_start = m_report.converged &&
                      m_report.shortfall <= kReachedTolerance * std::max(m_torque_scale, 1e-300);
  if (m_have_warm_start) m_previous_bound = m_bound;
  // any converged solution is a phase-1 optimum (the same K a = y*): the next phase 1 may
  // start from its free set (also when t is out of reach, where the full warm start does
  // not apply)
  m_have_phase1_start = m_report.converged;
  if (m_have_phase1_start) {
    m_phase1_free = m_free;  // capacity r reserved: no allocation
    for (int j = 0; j < m_r; ++j)
      m_phase1_bound[j] = m_bound[j] == Bound::Free ? Bound::Free
                          : activations(j) == upper(j) && lower(j) != upper(j) ? Bound::Upper
                                                                              : Bound::Lower;
    m_phase1_activations = activations;
  }
  for (int j = 0; j < m_r; ++j) {
    if (activations(j) == lower(j))
      ++m_report.num_at_lower;
    else if (activations(j) == upper(j))
      ++m_report.num_at_upper;
  }
  return m_report;
}

// ---------------------------------------------------------------------------------------
// phase 1: bounded-variable least squares (Stark & Parker 1995)

bool ActivationSolver::addColumnToQr(const MatrixX& K, int column) {
  const int m = static_cast<int>(m_free.size());
  if (m >= m_n) return false;
  // the new column in Q's coordinates
  m_column.noalias() = m_Q.transpose() * K.col(column);
  // rotate its entries m+1.. into entry m (rows >= m of R are zero, so R is unchanged)
  for (int i = m_n - 1; i > m; --i) {
    const Givens g = makeGivens(m_column(i - 1), m_column(i));
    m_column(i - 1) = g.r;
    m_column(i) = 0;
    rotateColumns(m_Q, i - 1, i, g);
  }
  // a column (numerically) in the span of the free ones is not freed; Q stays valid
  if (std::abs(m_column(m)) <= m_options.rank_tolerance * m_column_norm(column)) return false;
  m_R.col(m).head(m + 1) = m_column.head(m + 1);
  m_R.col(m).tail(m_n - m - 1).setZero();
  return true;
}

void ActivationSolver::removeColumnFromQr(int position) {
  const int m = static_cast<int>(m_free.size());
  // drop the column: R becomes upper Hessenberg from `position` on
  for (int c = position; c < m - 1; ++c) m_R.col(c).head(c + 2) = m_R.col(c + 1).head(c + 2);
  m_R.col(m - 1).setZero();
  // restore the triangle with Givens rotations on rows (c, c+1)
  for (int c = position; c < m - 1; ++c) {
    const Givens g = makeGivens(m_R(c, c), m_R(c + 1, c));
    m_R(c, c) = g.r;
    m_R(c + 1, c) = 0;
    for (int k = c + 1; k < m - 1; ++k) {
      const double x = m_R(c, k), y = m_R(c + 1, k);
      m_R(c, k) = g.c * x + g.s * y;
      m_R(c + 1, k) = -g.s * x + g.c * y;
    }
    rotateColumns(m_Q, c, c + 1, g);
  }
  m_free.erase(m_free.begin() + position);
}

void ActivationSolver::solveFreeLeastSquares() {
  // z = R^-1 (Q^T b)_head, b = t - K_B a_B kept in m_bound_rhs
  const int m = static_cast<int>(m_free.size());
  m_z.head(m).noalias() = m_Q.leftCols(m).transpose() * m_bound_rhs;
  m_R.topLeftCorner(m, m).triangularView<Eigen::Upper>().solveInPlace(m_z.head(m));
}

void ActivationSolver::solveBoundedLeastSquares(const MatrixX& K, const VectorX& target,
                                                const VectorX& lower, const VectorX& upper,
                                                VectorX& a, bool warm) {
  // start at the lower bounds with nothing free, or (warm) from the last phase-1 solution:
  // its free variables at their values (clamped to the new box) and freed in the same
  // order as far as their columns stay independent, the others at their bounds. Any
  // feasible start with independent free columns is a valid BVLS start (Stark & Parker
  // 1995, Sect. 3); the convergence test below is the same either way.
  m_free.clear();
  m_Q.setIdentity();
  for (int j = 0; j < m_r; ++j) {
    m_bound[j] = lower(j) == upper(j) ? Bound::Fixed : Bound::Lower;
    a(j) = lower(j);
    m_rejected[j] = 0;
    if (warm && m_bound[j] != Bound::Fixed && m_phase1_bound[j] == Bound::Upper) {
      m_bound[j] = Bound::Upper;
      a(j) = upper(j);
    }
  }
  if (warm)
    for (int j : m_phase1_free) {
      if (m_bound[j] == Bound::Fixed || m_column_norm(j) == 0 || !addColumnToQr(K, j)) continue;
      m_bound[j] = Bound::Free;
      m_free.push_back(j);
      a(j) = std::clamp(m_phase1_activations(j), lower(j), upper(j));
    }
  const double scale = m_torque_scale;
  const int max_iterations = m_options.max_iterations_factor * (m_r + m_n);
  // b = t - K_B a_B, updated as variables enter and leave the free set and recomputed
  // before convergence is declared
  auto recomputeBoundRhs = [&]() {
    for (int j = 0; j < m_r; ++j) m_masked(j) = m_bound[j] == Bound::Free ? 0.0 : a(j);
    m_bound_rhs = target;
    m_bound_rhs.noalias() -= K * m_masked;
  };
  recomputeBoundRhs();
  bool recompute_gradient = true, fresh = true;
  // a warm start first moves to the least-squares point of its free set (as far as the box
  // allows), with no entering variable
  bool pending = warm && !m_free.empty();

  while (m_report.phase1_iterations < max_iterations) {
    // negative gradient of |K a - t|^2 / 2 at r = b - K_F a_F
    if (recompute_gradient) {
      m_residual = m_bound_rhs;
      for (int j : m_free) m_residual -= a(j) * K.col(j);
      m_gradient.noalias() = K.transpose() * m_residual;
      recompute_gradient = false;
    }
    // the bound variable whose release lowers the residual fastest
    int entering = -1;
    double best = 0;
    for (int j = 0; j < m_r && !pending; ++j) {
      if (m_rejected[j] || m_bound[j] == Bound::Free || m_bound[j] == Bound::Fixed) continue;
      if (m_column_norm(j) == 0) continue;
      const double descent = m_bound[j] == Bound::Lower ? m_gradient(j) : -m_gradient(j);
      const double threshold = m_options.gradient_tolerance * m_column_norm(j) * scale;
      if (descent > threshold && descent / m_column_norm(j) > best) {
        best = descent / m_column_norm(j);
        entering = j;
      }
    }
    if (entering < 0 && !pending) {
      if (fresh) {
        m_report.converged = true;
        return;
      }
      // confirm on a residual free of accumulated updates
      recomputeBoundRhs();
      recompute_gradient = fresh = true;
      continue;
    }
    Bound entered_from = Bound::Free;
    if (!pending) {
      if (!addColumnToQr(K, entering)) {
        m_rejected[entering] = 1;
        continue;
      }
      entered_from = m_bound[entering];
      m_bound[entering] = Bound::Free;
      m_free.push_back(entering);
      m_bound_rhs += a(entering) * K.col(entering);
    }
    ++m_report.phase1_iterations;

    // least squares on the free set, stepping back to the box where it leaves it
    bool first = !pending;
    pending = false;
    while (true) {
      solveFreeLeastSquares();
      const int m = static_cast<int>(m_free.size());
      if (first) {
        first = false;
        // Stark & Parker's safeguard: the freed variable must move into the box
        const double z = m_z(m - 1);
        if ((entered_from == Bound::Lower && z <= lower(entering)) ||
            (entered_from == Bound::Upper && z >= upper(entering))) {
          removeColumnFromQr(m - 1);
          m_bound[entering] = entered_from;
          m_bound_rhs -= a(entering) * K.col(entering);
          m_rejected[entering] = 1;
          break;
        }
      }
      double alpha = 1;
      int blocking = -1;
      for (int p = 0; p < m; ++p) {
        const int j = m_free[p];
        const double z = m_z(p), x = a(j);
        const double slack = kBoundSlack * (std::abs(lower(j)) + std::abs(upper(j)));
        double step = 1;
        if (z < lower(j) - slack)
          step = (x - lower(j)) / (x - z);
        else if (z > upper(j) + slack)
          step = (upper(j) - x) / (z - x);
        else
          continue;
        step = std::max(0.0, step);
        if (step < alpha) {
          alpha = step;
          blocking = p;
        }
      }
      for (int p = 0; p < m; ++p) {
        const int j = m_free[p];
        a(j) = std::clamp(blocking < 0 ? m_z(p) : a(j) + alpha * (m_z(p) - a(j)), lower(j),
                          upper(j));
      }
      std::fill(m_rejected.begin(), m_rejected.end(), 0);
      recompute_gradient = true;
      fresh = false;
      if (blocking < 0) break;
      // variables that reached a bound leave the free set (from the back: positions shift)
      a(m_free[blocking]) = m_z(blocking) < lower(m_free[blocking]) ? lower(m_free[blocking])
                                                                     : upper(m_free[blocking]);
      for (int p = m - 1; p >= 0; --p) {
        const int j = m_free[p];
        if (a(j) <= lower(j)) {
          a(j) = lower(j);
          m_bound[j] = Bound::Lower;
        } else if (a(j) >= upper(j)) {
          a(j) = upper(j);
          m_bound[j] = Bound::Upper;
        } else {
          continue;
        }
        m_bound_rhs -= a(j) * K.col(j);
        removeColumnFromQr(p);
      }
      ++m_report.phase1_iterations;
      if (m_free.empty() || m_report.phase1_iterations >= max_iterations) break;
    }
  }
  m_report.converged = false;
}

// ---------------------------------------------------------------------------------------
// phase 2: minimum weighted effort on {a in box : K a = y*} (primal active set)

void ActivationSolver::selectIndependentRows(const MatrixX& K, const VectorX& weights) {
  // Orthonormal basis U of range(K W^-1/2) by Gram-Schmidt (twice) over the columns,
  // the free columns first: the columns that extend the basis become the initial free
  // set, so B_F spans R^rho. B = U^T K W^-1/2 has full row rank rho.
  // fast path: when the free columns alone span R^n (K of full row rank, the common
  // case), U = I and B = K W^-1/2 with no projection; B_F B_F^T is factored here
  m_factor_valid = false;
  if (static_cast<int>(m_free.size()) >= m_n) {
    m_report.rank = m_n;
    m_basis.setIdentity();
    for (int j = 0; j < m_r; ++j) m_B.col(j) = K.col(j) / std::sqrt(weights(j));
    if (factorFreeGram()) {
      m_factor_valid = true;
      return;
    }
  }
  int rho = 0;
  auto tryExtend = [&](int j) {
    if (rho >= m_n || m_column_norm(j) == 0) return false;
    m_work = K.col(j) / std::sqrt(weights(j));
    const double norm0 = m_work.norm();
    for (int pass = 0; pass < 2; ++pass) {
      m_work2.head(rho).noalias() = m_basis.leftCols(rho).transpose() * m_work;
      m_work.noalias() -= m_basis.leftCols(rho) * m_work2.head(rho);
    }
    const double norm = m_work.norm();
    if (norm <= m_options.rank_tolerance * norm0) return false;
    m_basis.col(rho) = m_work / norm;
    ++rho;
    return true;
  };
  // (a phase-1 free column that does not extend U, possible only at the tolerance's
  // edge, stays free: B_F B_F^T is nonsingular either way)
  for (int j : m_free) tryExtend(j);
  for (int j = 0; j < m_r && rho < m_n; ++j) {
    if (m_bound[j] != Bound::Lower && m_bound[j] != Bound::Upper) continue;
    if (tryExtend(j)) {
      m_bound[j] = Bound::Free;  // stays at its bound value, but in the free set
      m_free.push_back(j);
    }
  }
  m_report.rank = rho;
  m_B.topRows(rho).noalias() = m_basis.leftCols(rho).transpose() * K;
  for (int j = 0; j < m_r; ++j) m_B.col(j).head(rho) /= std::sqrt(weights(j));
}

bool ActivationSolver::factorFreeGram() {
  const int rho = m_report.rank;
  auto L = m_L.topLeftCorner(rho, rho);
  // B_F B_F^T as one product of the gathered free columns
  const int m = static_cast<int>(m_free.size());
  for (int k = 0; k < m; ++k) m_gathered.col(k).head(rho) = m_B.col(m_free[k]).head(rho);
  L.noalias() = m_gathered.topLeftCorner(rho, m) * m_gathered.topLeftCorner(rho, m).transpose();
  // in-place lower Cholesky (Eigen's blocked LLT on the block); a pivot lost to
  // roundoff means B_F does not span R^rho
  double largest = 0;
  for (int c = 0; c < rho; ++c) largest = std::max(largest, L(c, c));
  Eigen::LLT<Eigen::Ref<MatrixX>> llt(L);
  bool regular = llt.info() == Eigen::Success;
  for (int c = 0; c < rho && regular; ++c) regular = L(c, c) * L(c, c) > 1e-14 * largest;
  m_updates_since_factor = 0;
  return regular;
}

void ActivationSolver::updateFreeGram(int column) {
  // L L^T + b b^T: Givens rotations of [L^T; b^T] back to triangular (Golub & Van Loan
  // 6.5.4), which also works where L has zero pivots
  const int rho = m_report.rank;
  m_work.head(rho) = m_B.col(column).head(rho);
  for (int k = 0; k < rho; ++k) {
    if (m_work(k) == 0) continue;
    const Givens g = makeGivens(m_L(k, k), m_work(k));
    m_L(k, k) = g.r;
    for (int i = k + 1; i < rho; ++i) {
      const double l = m_L(i, k), x = m_work(i);
      m_L(i, k) = g.c * l + g.s * x;
      m_work(i) = -g.s * l + g.c * x;
    }
  }
  ++m_updates_since_factor;
}

bool ActivationSolver::downdateFreeGram(int column) {
  // L L^T - b b^T; refuses (and the caller refactors) when it would lose > 4 digits
  const int rho = m_report.rank;
  m_work.head(rho) = m_B.col(column).head(rho);
  for (int k = 0; k < rho; ++k) {
    const double lkk = m_L(k, k), xk = m_work(k);
    const double r2 = lkk * lkk - xk * xk;
    if (!(r2 > 1e-8 * lkk * lkk)) return false;
    const double r = std::sqrt(r2);
    const double c = r / lkk, s = xk / lkk;
    m_L(k, k) = r;
    for (int i = k + 1; i < rho; ++i) {
      m_L(i, k) = (m_L(i, k) - s * m_work(i)) / c;
      m_work(i) = c * m_work(i) - s * m_L(i, k);
    }
  }
  ++m_updates_since_factor;
  return true;
}

void ActivationSolver::solveFreeGram(Eigen::Ref<VectorX> v) const {
  const int rho = m_report.rank;
  m_L.topLeftCorner(rho, rho).triangularView<Eigen::Lower>().solveInPlace(v);
  m_L.topLeftCorner(rho, rho).transpose().triangularView<Eigen::Upper>().solveInPlace(v);
}

void ActivationSolver::solveMinimumEffort(const MatrixX& K, const VectorX& weights,
                                          const VectorX& lower, const VectorX& upper,
                                          VectorX& a) {
  m_report.converged = false;
  m_phase1_residual = m_residual;  // t - K a at the phase-1 solution
  std::fill(m_pinned.begin(), m_pinned.end(), 0);
  // Variables with a nonzero phase-1 gradient cannot move on the fibre {K a = y*}: for
  // a fibre direction d, g^T d = r^T K d = 0, while the phase-1 optimality conditions
  // make every term g_j d_j <= 0. They are pinned at their bounds (only when t is out
  // of reach: otherwise g = 0).
  for (int j = 0; j < m_r; ++j) {
    if (m_bound[j] != Bound::Lower && m_bound[j] != Bound::Upper) continue;
    if (std::abs(m_gradient(j)) > m_options.gradient_tolerance * m_column_norm(j) * m_torque_scale) {
      m_bound[j] = Bound::Fixed;
      m_pinned[j] = 1;
    }
  }
  selectIndependentRows(K, weights);
  const int rho = m_report.rank;
  for (int j = 0; j < m_r; ++j) {
    const double s = std::sqrt(weights(j));
    m_scaled(j) = s * a(j);
    m_scaled_lower(j) = s * lower(j);
    m_scaled_upper(j) = s * upper(j);
  }
  // the constraint B z = y through the phase-1 point
  m_y.head(rho).noalias() = m_B.topRows(rho) * m_scaled;
  if (!m_factor_valid && !factorFreeGram()) return finishMinimumEffort(K, weights, lower, upper, a);

  const int max_iterations = m_options.max_iterations_factor * (m_r + m_n);
  auto rhs = m_rhs.head(rho);
  auto lambda = m_lambda.head(rho);
  const auto B = m_B.topRows(rho);
  // rhs = y - B_W z_W changes only when the working set does; it is updated then, and
  // recomputed (with a refined solve) before optimality is declared
  auto recomputeRhs = [&]() {
    for (int j = 0; j < m_r; ++j) m_masked(j) = m_bound[j] == Bound::Free ? 0.0 : m_scaled(j);
    rhs = m_y.head(rho);
    rhs.noalias() -= B * m_masked;
  };
  recomputeRhs();
  bool fresh = true;
  while (m_report.phase2_iterations < max_iterations) {
    // equality-constrained minimiser on the free set: z_F = B_F^T lambda with
    // (B_F B_F^T) lambda = y - B_W z_W
    lambda = rhs;
    solveFreeGram(lambda);
    if (fresh) {
      // one step of iterative refinement
      m_target_z.noalias() = B.transpose() * lambda;
      for (int j = 0; j < m_r; ++j) m_masked(j) = m_bound[j] == Bound::Free ? m_target_z(j) : 0.0;
      m_work2.head(rho) = rhs;
      m_work2.head(rho).noalias() -= B * m_masked;
      solveFreeGram(m_work2.head(rho));
      lambda += m_work2.head(rho);
    }
    m_target_z.noalias() = B.transpose() * lambda;  // B^T lambda: z* on F, and for nu on W

    // ratio test: how far towards it before a bound blocks
    double alpha = 1;
    int blocking = -1;
    for (int j : m_free) {
      // overshoots at roundoff level do not block (they would block a zero step along
      // a direction that is only noise); the overshoot is clamped below
      const double z = m_target_z(j), x = m_scaled(j);
      const double slack =
          kBoundSlack * (std::abs(m_scaled_lower(j)) + std::abs(m_scaled_upper(j)));
      double step;
      if (z < m_scaled_lower(j) - slack)
        step = (x - m_scaled_lower(j)) / (x - z);
      else if (z > m_scaled_upper(j) + slack)
        step = (m_scaled_upper(j) - x) / (z - x);
      else
        continue;
      step = std::max(0.0, step);
      if (step < alpha) {
        alpha = step;
        blocking = j;
      }
    }
    for (int j : m_free) {
      const double z = blocking < 0 ? m_target_z(j) : m_scaled(j) + alpha * (m_target_z(j) - m_scaled(j));
      m_scaled(j) = std::clamp(z, m_scaled_lower(j), m_scaled_upper(j));
    }
    if (blocking >= 0) {
      // the blocking bound joins the working set
      const bool at_lower = m_target_z(blocking) < m_scaled_lower(blocking);
      m_scaled(blocking) = at_lower ? m_scaled_lower(blocking) : m_scaled_upper(blocking);
      ++m_report.phase2_iterations;
      bool removed = false;
      if (static_cast<int>(m_free.size()) > rho) {
        m_bound[blocking] = at_lower ? Bound::Lower : Bound::Upper;
        m_free.erase(std::find(m_free.begin(), m_free.end(), blocking));
        rhs -= m_scaled(blocking) * B.col(blocking);
        removed = m_updates_since_factor <= 2 * rho + 8 && downdateFreeGram(blocking);
        if (!removed) removed = factorFreeGram();
        if (!removed) {
          m_bound[blocking] = Bound::Free;
          m_free.push_back(blocking);
          rhs += m_scaled(blocking) * B.col(blocking);
          factorFreeGram();
        }
      }
      if (removed) {
        fresh = false;
        continue;
      }
      // A blocking bound is independent of the working set in exact arithmetic (Nocedal
      // & Wright 16.5), so one whose removal would leave B_F rank deficient was blocked
      // by a step that is only roundoff: stay here and let the multipliers decide.
    }

    // at the minimiser of the working set: the bound multipliers decide
    // (stationarity z - B^T lambda - nu = 0; nu >= 0 at lower, <= 0 at upper)
    const double tolerance = m_options.multiplier_tolerance *
                             std::max(m_scaled.lpNorm<Eigen::Infinity>(), 1e-300);
    int leaving = -1;
    double worst = tolerance;
    for (int j = 0; j < m_r; ++j) {
      if (m_bound[j] != Bound::Lower && m_bound[j] != Bound::Upper) continue;
      const double nu = m_scaled(j) - m_target_z(j);
      const double violation = m_bound[j] == Bound::Lower ? -nu : nu;
      if (violation > worst) {
        worst = violation;
        leaving = j;
      }
    }
    if (leaving < 0) {
      if (fresh) {
        m_report.converged = true;
        break;
      }
      recomputeRhs();
      fresh = true;
      continue;
    }
    m_bound[leaving] = Bound::Free;
    m_free.push_back(leaving);
    rhs += m_scaled(leaving) * B.col(leaving);
    fresh = false;
    if (m_updates_since_factor > 2 * rho + 8)
      factorFreeGram();
    else
      updateFreeGram(leaving);
    ++m_report.phase2_iterations;
  }
  finishMinimumEffort(K, weights, lower, upper, a);
}

bool ActivationSolver::tryWarmStart(const MatrixX& K, const VectorX& target, const VectorX& weights,
                                    const VectorX& lower, const VectorX& upper, VectorX& a) {
  // Primal-dual active-set iterations (Hintermueller, Ito & Kunisch 2002) on
  // min |z|^2 s.t. B z = t, box, from the previous solution's active set. Accepted only
  // with the full optimality certificate (t reached, z in the box, multiplier signs);
  // otherwise the cold two-phase solve runs.
  m_free.clear();
  std::fill(m_pinned.begin(), m_pinned.end(), 0);
  for (int j = 0; j < m_r; ++j) {
    const double s = std::sqrt(weights(j));
    m_scaled_lower(j) = s * lower(j);
    m_scaled_upper(j) = s * upper(j);
    Bound bound = m_previous_bound[j];
    if (lower(j) == upper(j)) bound = Bound::Fixed;
    else if (bound == Bound::Fixed) bound = Bound::Lower;
    m_bound[j] = bound;
    a(j) = bound == Bound::Upper ? upper(j) : lower(j);
    m_scaled(j) = s * a(j);
    if (bound == Bound::Free) m_free.push_back(j);
  }
  selectIndependentRows(K, weights);
  const int rho = m_report.rank;
  // t - K_fixed a_fixed must lie in range(U) (else t is out of reach in some direction)
  m_work = target;
  for (int j = 0; j < m_r; ++j)
    if (m_bound[j] == Bound::Fixed) m_work -= a(j) * K.col(j);
  m_y.head(rho).noalias() = m_basis.leftCols(rho).transpose() * m_work;
  m_work.noalias() -= m_basis.leftCols(rho) * m_y.head(rho);
  if (m_work.norm() > kReachedTolerance * std::max(m_torque_scale, 1e-300)) return false;

  const auto B = m_B.topRows(rho);
  auto rhs = m_rhs.head(rho);
  auto lambda = m_lambda.head(rho);
  for (int iteration = 0; iteration < m_options.warm_start_iterations; ++iteration) {
    ++m_report.phase2_iterations;
    if (!(iteration == 0 && m_factor_valid) && !factorFreeGram()) return false;
    // the equality-constrained minimiser for this active set (refined once)
    for (int j = 0; j < m_r; ++j) m_masked(j) = m_bound[j] == Bound::Free ? 0.0 : m_scaled(j);
    for (int j = 0; j < m_r; ++j)
      if (m_bound[j] == Bound::Fixed) m_masked(j) = 0.0;  // already in y
    rhs = m_y.head(rho);
    rhs.noalias() -= B * m_masked;
    lambda = rhs;
    solveFreeGram(lambda);
    m_target_z.noalias() = B.transpose() * lambda;
    for (int j = 0; j < m_r; ++j) m_masked(j) = m_bound[j] == Bound::Free ? m_target_z(j) : 0.0;
    m_work2.head(rho) = rhs;
    m_work2.head(rho).noalias() -= B * m_masked;
    solveFreeGram(m_work2.head(rho));
    lambda += m_work2.head(rho);
    m_target_z.noalias() = B.transpose() * lambda;
    // primal violations leave the free set, dual violations join it
    const double tolerance = m_options.multiplier_tolerance *
                             std::max(m_target_z.lpNorm<Eigen::Infinity>(), 1e-300);
    int changes = 0;
    for (int j = 0; j < m_r; ++j) {
      const double slack = kBoundSlack * (std::abs(m_scaled_lower(j)) + std::abs(m_scaled_upper(j)));
      const double z = m_target_z(j);
      switch (m_bound[j]) {
        case Bound::Free:
          if (z < m_scaled_lower(j) - slack) {
            m_bound[j] = Bound::Lower;
            m_scaled(j) = m_scaled_lower(j);
            ++changes;
          } else if (z > m_scaled_upper(j) + slack) {
            m_bound[j] = Bound::Upper;
            m_scaled(j) = m_scaled_upper(j);
            ++changes;
          }
          break;
        case Bound::Lower:
          if (m_scaled(j) - z < -tolerance) {
            m_bound[j] = Bound::Free;
            ++changes;
          }
          break;
        case Bound::Upper:
          if (m_scaled(j) - z > tolerance) {
            m_bound[j] = Bound::Free;
            ++changes;
          }
          break;
        case Bound::Fixed: break;
      }
    }
    if (changes == 0) {
      for (int j : m_free) m_scaled(j) = std::clamp(m_target_z(j), m_scaled_lower(j), m_scaled_upper(j));
      finishMinimumEffort(K, weights, lower, upper, a);
      m_report.converged = true;
      return true;
    }
    m_free.clear();
    for (int j = 0; j < m_r; ++j)
      if (m_bound[j] == Bound::Free) m_free.push_back(j);
  }
  return false;
}

void ActivationSolver::finishMinimumEffort(const MatrixX& K, const VectorX& weights,
                                           const VectorX& lower, const VectorX& upper,
                                           VectorX& a) {
  // back to activations; variables on a bound take its exact value
  for (int j = 0; j < m_r; ++j) {
    switch (m_bound[j]) {
      case Bound::Lower: a(j) = lower(j); break;
      case Bound::Upper: a(j) = upper(j); break;
      case Bound::Fixed: break;  // equal bounds, or pinned at the phase-1 value
      case Bound::Free: {
        // a free variable within roundoff of a bound is reported on it
        const double slack = kBoundSlack * (std::abs(lower(j)) + std::abs(upper(j)));
        a(j) = std::clamp(m_scaled(j) / std::sqrt(weights(j)), lower(j), upper(j));
        if (a(j) <= lower(j) + slack) a(j) = lower(j);
        if (a(j) >= upper(j) - slack) a(j) = upper(j);
        break;
      }
    }
  }
  // the multipliers of K a = y* in the unscaled problem: lambda = U lambda'
  const int rho = m_report.rank;
  m_multipliers.noalias() = m_basis.leftCols(rho) * m_lambda.head(rho);
  // Pinned variables carry no sign condition in the reduced problem. Adding c r (r the
  // phase-1 residual, K^T r = g) changes nu by -c g, which has the right sign on every
  // pinned variable and leaves the others (g = 0) alone: the smallest such c completes
  // the certificate of the lexicographic problem.
  double c = 0;
  for (int j = 0; j < m_r; ++j) {
    if (!m_pinned[j]) continue;
    const double nu = weights(j) * a(j) - K.col(j).dot(m_multipliers);
    const double violation = a(j) == lower(j) ? -nu : nu;
    if (violation > 0) c = std::max(c, violation / std::abs(m_gradient(j)));
  }
  if (c > 0) m_multipliers += c * m_phase1_residual;
}

}  // namespace myospace
