#pragma once
/// @file activation_solver.h
/// Muscle activations that realise a desired joint torque: the torque-to-activation
/// step of the task-level controller (De Sapio et al. 2005, Sect. 3.4.1 and 5).
///
/// With the stiff-tendon model the muscle generalized forces are affine in the
/// activations, Gamma = Gamma_P + K_Gamma a (Eq 16). Given a torque the controller wants,
/// the activations are the solution of the lexicographic problem
///
///   phase 1:  y* = argmin  |K a - t|^2      over  lower <= a <= upper
///   phase 2:  a  = argmin  sum_i w_i a_i^2  over  lower <= a <= upper,  K a = y*
///
/// with K = K_Gamma (n x r) and t = Gamma_desired - Gamma_P (n). When t is reachable,
/// y* = t and phase 2 is the weighted minimum-effort activation pattern; when it is not,
/// y* is the reachable torque nearest to t in the least-squares sense (unique, because the
/// objective is strictly convex in K a) and the shortfall |K a - t| is reported.
///
/// Algorithms (all written here; docs/architecture.md: no Debian QP package fits):
/// - Phase 1 is Stark & Parker's bounded-variable least squares (BVLS), an active-set
///   method that keeps the free columns linearly independent. The free columns' QR
///   factorisation K_F = Q R is updated by Givens rotations as columns enter and leave.
///   Columns that are (numerically) dependent on the free ones are never freed.
/// - Phase 2 is a primal active-set QP in the scaled variables z_i = sqrt(w_i) a_i,
///   started from the phase-1 point (feasible by construction). K may be row-rank
///   deficient (e.g. dofs no muscle crosses give zero rows): Gram-Schmidt over the
///   scaled columns gives an orthonormal basis U of range(K) (rank rho), and the
///   constraint is imposed as U^T K a = U^T y*, which loses nothing because y* lies in
///   range(K). The columns that build U become the initial free set. The working set is chosen so that the free
///   columns span R^rho, and the active-set steps keep it so (a blocking bound is always
///   independent of the working set), so the multipliers are unique. The Cholesky factor
///   of B_F B_F^T (B = scaled, row-selected K) is kept by rank-one updates and downdates
///   and refactored from scratch when a downdate is ill-conditioned.
///
/// Warm start: in a control loop consecutive problems differ little, so solve() first
/// tries the previous solution's active set with a few primal-dual active-set
/// iterations (Hintermueller, Ito & Kunisch 2002), and keeps the result only if it
/// carries the complete optimality certificate; otherwise (and always when the previous
/// target was out of reach) it runs the two phases above, phase 1 started from the last
/// converged solution's free set (its free variables at their values clamped to the box,
/// freed as far as their columns stay independent; the others at their bounds), which is
/// a valid BVLS start with the same convergence test. Measured on the 30-dof, 144-muscle
/// chain at 1 kHz (torque out of reach, muscles saturated: the full warm start never
/// applies): ~120 active-set changes per solve -> ~2, the solve 0.26 -> 0.04 s per 2 s.
///
/// Sizes are fixed at construction; solve() allocates nothing (a test proves it).
///
/// References:
/// - De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level control of
///   human motion: a methodology and framework for implementation. The Visual Computer
///   21(5):289-302. doi:10.1007/s00371-005-0297-6
/// - Stark PB, Parker RL (1995) Bounded-variable least-squares: an algorithm and
///   applications. Computational Statistics 10:129-141.
/// - Lawson CL, Hanson RJ (1974) Solving Least Squares Problems. Prentice-Hall, ch. 23.
/// - Nocedal J, Wright SJ (2006) Numerical Optimization, 2nd ed., Sect. 16.5 (primal
///   active-set method for convex QP).
/// - Hintermueller M, Ito K, Kunisch K (2002) The primal-dual active set strategy as a
///   semismooth Newton method. SIAM J Optim 13(3):865-888.
/// - Golub GH, Van Loan CF (2013) Matrix Computations, 4th ed., Sect. 6.5 (updating QR and
///   Cholesky factorisations).
///
/// Deviations: none from the problem statement above; the paper does not say how it
/// resolves torques into activations.

#include <vector>

#include "common/math.h"

namespace myospace {

/// Tolerances and limits of ActivationSolver. All are relative (dimensionless).
struct ActivationSolverOptions {
  /// A phase-1 gradient component counts as zero below this times |k_j| times the torque
  /// scale (|t| + sum_j |k_j| max(|lower_j|, |upper_j|)). Roundoff in the residual is
  /// ~1e-16 of that scale; 1e-11 leaves room for the accumulated QR updates.
  double gradient_tolerance = 1e-11;
  /// A column is dependent on the free columns when the part of it outside their span
  /// is below this times its norm (an angle of 1e-9 rad).
  double rank_tolerance = 1e-9;
  /// A phase-2 multiplier counts as zero below this times the scale of z.
  double multiplier_tolerance = 1e-11;
  /// Each phase stops (converged = false) after this many iterations times (r + n).
  int max_iterations_factor = 6;
  /// Start from the previous solve's active set (when it reached its target): a few
  /// primal-dual active-set iterations, accepted only with the full optimality
  /// certificate, else the cold solve runs. For control loops, where consecutive
  /// problems differ little.
  bool warm_start = true;
  /// Primal-dual iterations the warm start may take before giving up.
  int warm_start_iterations = 6;
};

/// What one ActivationSolver::solve() did.
struct ActivationSolverReport {
  bool converged = false;      ///< both phases met their optimality conditions.
  double shortfall = 0;        ///< |K a - t|, in t's units (N·m for joint torques).
  int rank = 0;                ///< numerical row rank rho of K used in phase 2.
  int phase1_iterations = 0;   ///< active-set changes in phase 1.
  int phase2_iterations = 0;   ///< active-set changes in phase 2 (or warm-start iterations).
  bool warm_started = false;   ///< solved from the previous active set (phase 1 skipped).
  /// Phase 1 ran from the previous solution's free set (the full warm start did not apply).
  bool phase1_warm_started = false;
  int num_at_lower = 0;        ///< activations at their lower bound at the solution.
  int num_at_upper = 0;        ///< activations at their upper bound at the solution.
};

/// Solves the lexicographic bounded least-squares / minimum-effort problem above for a
/// fixed size (n rows, r columns). One solver per simulation; not thread-safe.
class ActivationSolver {
 public:
  /// @param num_rows n, the number of torque components (generalized speeds), >= 1.
  /// @param num_columns r, the number of muscles, >= 1.
  ActivationSolver(int num_rows, int num_columns, ActivationSolverOptions options = {});

  int numRows() const { return m_n; }
  int numColumns() const { return m_r; }
  const ActivationSolverOptions& getOptions() const { return m_options; }

  /// Solves for the activations.
  /// @param K       n x r torque-activation gains K_Gamma (Eq 15), N·m per unit activation.
  /// @param target  n, torque t to realise, N·m (Gamma_desired - Gamma_P, Eq 16).
  /// @param weights r, effort weights w_i > 0 (dimensionless).
  /// @param lower   r, lower bounds (a_min), dimensionless.
  /// @param upper   r, upper bounds (1), dimensionless, upper >= lower.
  /// @param activations r, output a.
  /// @pre sizes as above, all finite, weights > 0, lower <= upper (MYO_DEMAND).
  /// @return the report (valid until the next solve()).
  const ActivationSolverReport& solve(const MatrixX& K, const VectorX& target,
                                      const VectorX& weights, const VectorX& lower,
                                      const VectorX& upper, VectorX& activations);

  const ActivationSolverReport& getReport() const { return m_report; }
  /// Multipliers lambda (n) of the phase-2 constraint K a = y* at the last solution: the
  /// optimality certificate W a - K^T lambda = nu with nu >= 0 where a = lower, nu <= 0
  /// where a = upper and nu = 0 elsewhere (units: w a^2 per unit of t). When t is out of
  /// reach this lambda includes a multiple of the residual t - K a (see the .cpp).
  const VectorX& getMultipliers() const { return m_multipliers; }

 private:
  enum class Bound : signed char { Free, Lower, Upper, Fixed };

  // phase 1: bounded-variable least squares on K
  void solveBoundedLeastSquares(const MatrixX& K, const VectorX& target, const VectorX& lower,
                                const VectorX& upper, VectorX& a, bool warm);
  bool addColumnToQr(const MatrixX& K, int column);
  void removeColumnFromQr(int position);
  void solveFreeLeastSquares();
  // phase 2: minimum weighted effort on the fibre of y* = K a
  void solveMinimumEffort(const MatrixX& K, const VectorX& weights, const VectorX& lower,
                          const VectorX& upper, VectorX& a);
  bool tryWarmStart(const MatrixX& K, const VectorX& target, const VectorX& weights,
                    const VectorX& lower, const VectorX& upper, VectorX& a);
  void finishMinimumEffort(const MatrixX& K, const VectorX& weights, const VectorX& lower, const VectorX& upper,
                           VectorX& a);
  void selectIndependentRows(const MatrixX& K, const VectorX& weights);
  bool factorFreeGram();
  void updateFreeGram(int column);
  bool downdateFreeGram(int column);
  void solveFreeGram(Eigen::Ref<VectorX> rhs_and_solution) const;

  int m_n, m_r;
  ActivationSolverOptions m_options;
  ActivationSolverReport m_report;

  std::vector<Bound> m_bound;     // r, where each variable is
  std::vector<int> m_free;        // free variables, in factorisation order
  std::vector<char> m_rejected;   // r, phase 1: not to be freed in this round
  VectorX m_column_norm;          // r, |k_j|
  // phase 1 workspace
  MatrixX m_Q;                    // n x n orthogonal, K_F = Q R
  MatrixX m_R;                    // n x n, leading m x m upper triangle in use
  VectorX m_gradient;             // r, K^T (t - K a)
  VectorX m_residual;             // n, t - K a
  VectorX m_bound_rhs;            // n, t - K_B a_B (B: the variables on bounds)
  VectorX m_column;               // n
  VectorX m_qtb;                  // n
  VectorX m_z;                    // n, least-squares solution on the free set
  // phase 2 workspace
  MatrixX m_B;                    // n x r, U^T K W^-1/2 in the leading rho rows
  VectorX m_y;                    // rho, B z at the phase-1 point
  VectorX m_scaled;               // r, z = sqrt(w) a
  VectorX m_scaled_lower, m_scaled_upper;  // r
  VectorX m_target_z;             // r, B^T lambda: the EQP solution on the free entries
  VectorX m_masked;               // r, a or z with the free (or bound) entries zeroed
  MatrixX m_L;                    // n x n, lower Cholesky factor of B_F B_F^T
  MatrixX m_gathered;             // n x r, the free columns of B side by side
  VectorX m_lambda, m_rhs, m_work, m_work2;  // n
  VectorX m_multipliers;          // n, lambda of K a = y*
  VectorX m_phase1_residual;      // n, t - K a after phase 1
  std::vector<char> m_pinned;     // r, fixed in phase 2 by a nonzero phase-1 gradient
  MatrixX m_basis;                // n x n, orthonormal basis U of range(K) (rho columns)
  int m_updates_since_factor = 0;
  double m_torque_scale = 0;      // |t| + sum_j |k_j| max(|lower_j|, |upper_j|)
  bool m_have_warm_start = false;
  bool m_factor_valid = false;    // selectIndependentRows() factored B_F B_F^T already
  std::vector<Bound> m_previous_bound;  // r, the active set of the last reached target
  // the last converged solution as a phase-1 start: its free variables (in order), the
  // bounds of the others (Lower or Upper) and its activations
  bool m_have_phase1_start = false;
  std::vector<Bound> m_phase1_bound;
  std::vector<int> m_phase1_free;
  VectorX m_phase1_activations;
};

}  // namespace myospace
