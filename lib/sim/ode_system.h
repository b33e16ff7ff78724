#pragma once
/// @file ode_system.h
/// What the CVODE integrator (cvode_integrator.h) integrates: an ODE system y' = f(t, y)
/// of fixed size, with optional constraint projection, per-component absolute
/// tolerances, a Jacobian sparsity pattern and an analytic Jacobian.
///
/// The plant (y = [q | u | a | l_M], docs/architecture.md) implements OdeSystem; the integrator
/// knows nothing of muscles or Simbody. No SUNDIALS type appears here.
///
/// References:
/// - Curtis, Powell, Reid (1974), "On the estimation of sparse Jacobian matrices",
///   J. Inst. Maths Applics 13:117-119, doi:10.1093/imamat/13.1.117 (column grouping).
/// - Coleman, More (1983), "Estimation of sparse Jacobian matrices and graph coloring
///   problems", SIAM J. Numer. Anal. 20(1):187-209, doi:10.1137/0720013 (the grouping as
///   a colouring of the column intersection graph; largest-first greedy ordering).

#include <string>
#include <vector>

#include "common/math.h"

namespace myospace {

/// Mutable and read-only views of a state-sized vector (no copies, no allocation).
using VectorRef = Eigen::Ref<VectorX>;
using ConstVectorRef = Eigen::Ref<const VectorX>;
using MatrixRef = Eigen::Ref<MatrixX>;

/// Result of a right-hand side or projection evaluation.
enum class OdeStatus {
  Ok,            ///< success.
  Recoverable,   ///< failed at this y (e.g. a state out of a curve's domain): CVODE retries
                 ///< with a smaller step.
  Unrecoverable  ///< failed for good: integration stops with a SimulationError.
};

/// Structural nonzeros of the Jacobian df/dy (n x n), compressed by column.
///
/// Entry (i, j) present means "f_i may depend on y_j". An entry that is absent must be
/// exactly zero for every t and y: the coloured difference quotient relies on it (a
/// missing entry silently corrupts the Jacobian and slows Newton convergence).
class JacobianPattern {
 public:
  /// An empty pattern of an n x n matrix.
  explicit JacobianPattern(int n = 0);
  /// A full (dense) pattern.
  static JacobianPattern dense(int n);

  /// Declares that f_row depends on y_column. Duplicates are allowed.
  /// @pre 0 <= row, column < size().
  void add(int row, int column);
  /// Declares that f_r depends on y_c for every r in [row_begin, row_begin + rows) and c
  /// in [column_begin, column_begin + columns).
  void addBlock(int row_begin, int rows, int column_begin, int columns);
  /// Declares the diagonal (f_i depends on y_i for all i).
  void addDiagonal();

  int size() const { return m_n; }
  /// Number of structural nonzeros (after removing duplicates).
  int countNonzeros() const;
  /// Sorted, unique row indices of column j.
  const std::vector<int>& getRowsOfColumn(int column) const;

  /// Groups of structurally orthogonal columns (no two columns of a group share a row),
  /// by a largest-first greedy colouring of the column intersection graph (Coleman &
  /// More 1983). One right-hand side evaluation per group gives the whole Jacobian
  /// (Curtis, Powell & Reid 1974). The number of groups is at least the largest number
  /// of nonzeros in a row.
  std::vector<std::vector<int>> calcColumnGroups() const;

 private:
  void normalize() const;
  int m_n = 0;
  mutable std::vector<std::vector<int>> m_rows_of_column;
  mutable bool m_normalized = true;
};

/// An ODE system y' = f(t, y) of fixed size, as CVODE integrates it.
///
/// Implementations must make calcDerivative() allocation-free (it runs thousands of
/// times per simulated second) and deterministic (the same t, y give the same f). The
/// integrator never calls two methods concurrently.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  /// Number of states n (> 0, constant).
  virtual int size() const = 0;

  /// The right-hand side ydot = f(t, y).
  /// @param t time, s.
  /// @param y state, size n.
  /// @param ydot output, size n (already sized; write every entry).
  /// @return Ok, or Recoverable/Unrecoverable on failure. May instead throw
  ///   SimulationError (the integrator catches it, stops CVODE cleanly and rethrows with
  ///   the time prepended).
  virtual OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) = 0;

  /// Human-readable name of state component i for error messages and outputs, e.g.
  /// "r_elbow_flex.q" or "BIClong.fiber_length". Default "y[i]".
  virtual std::string getComponentName(int i) const;
  /// What the system finds wrong at (t, y) or at the evaluations that failed (e.g. a
  /// singular mass matrix, naming the bodies), for the integrator's failure message;
  /// empty (default) when it knows nothing. Called once, when the integration fails.
  virtual std::string diagnoseFailure(double /*t*/, const ConstVectorRef& /*y*/) { return std::string(); }

  /// Per-component absolute tolerances the system prefers (size n, units of each
  /// component), or an empty vector (default) to use the integrator's scalar one. The
  /// integrator settings can still override it.
  virtual VectorX getAbsoluteTolerances() const { return VectorX(); }

  /// True if project() is implemented; then CVODE projects every step's solution onto the
  /// constraint manifold g(t, y) = 0 (CVodeSetProjFn).
  virtual bool hasProjection() const { return false; }
  /// Projection onto the constraint manifold (CVODE's CVProjFn contract).
  /// @param t time, s.
  /// @param y the corrected solution of the step, size n (not on the manifold).
  /// @param correction output, size n: delta with g(t, y + delta) = 0, chosen to be
  ///   (close to) the smallest in CVODE's weighted RMS norm.
  /// @param tolerance accuracy asked of the projection's nonlinear solve, in the weighted
  ///   RMS norm of correction.
  /// @param error in/out, the step's local error estimate (size n), to be replaced by
  ///   its projection onto the manifold's tangent space; size 0 when CVODE does not ask
  ///   for it.
  virtual OdeStatus project(double t, const ConstVectorRef& y, VectorRef correction,
                            double tolerance, VectorRef error);

  /// True if getJacobianPattern() declares a pattern (needed by the coloured difference
  /// quotient and by the sparse linear solver).
  virtual bool hasJacobianPattern() const { return false; }
  /// Structural nonzeros of df/dy. Called once, at integrator construction.
  virtual JacobianPattern getJacobianPattern() const;

  /// True if calcJacobian() is implemented.
  virtual bool hasJacobian() const { return false; }
  /// The Jacobian J = df/dy at (t, y), given fy = f(t, y). J arrives zeroed; write the
  /// entries of the pattern (or all entries when no pattern is declared). Must not
  /// allocate.
  virtual OdeStatus calcJacobian(double t, const ConstVectorRef& y, const ConstVectorRef& fy,
                                 MatrixRef jacobian);
};

/// The checks both integrators make of their system and tolerances: a size > 0, a relative
/// tolerance > 0, and either a per-component absolute tolerance (size n, every entry >= 0,
/// named by the system's component names) or a scalar one >= 0. Returns what is wrong
/// first ("relative_tolerance = 0; must be > 0"), or an empty string.
std::string checkSizeAndTolerances(const OdeSystem& system, double relative_tolerance, double absolute_tolerance,
                                   const VectorX& absolute_tolerances);

}  // namespace myospace
