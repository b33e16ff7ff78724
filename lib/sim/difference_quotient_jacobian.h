#pragma once
/// @file difference_quotient_jacobian.h
/// Forward difference-quotient Jacobian of an OdeSystem with column grouping (Curtis,
/// Powell & Reid 1974), the engine of JacobianMethod::ColoredDifferenceQuotient. Also
/// usable ungrouped (one column per group), which reproduces CVODE's own dense
/// difference quotient (cvLsDenseDQJac): same increments, same formula.
///
/// Increment of column j (CVODE's choice, Hindmarsh et al. 2005 sec. 6 of the CVODE
/// guide): inc_j = max(sqrt(uround) |y_j|, minInc / w_j) with
/// minInc = 1000 |h| uround n ||f||_WRMS (1 when f = 0), w the error weights.

#include <vector>

#include "sim/ode_system.h"

namespace myospace {

class DifferenceQuotientJacobian {
 public:
  /// Grouped by pattern.calcColumnGroups(); the pattern is augmented with the diagonal
  /// (the Newton matrix I - gamma J needs it stored).
  static DifferenceQuotientJacobian makeColored(const JacobianPattern& pattern);
  /// Dense: every column its own group (n evaluations), full pattern.
  static DifferenceQuotientJacobian makeDense(int n);

  int size() const { return m_n; }
  int getGroupCount() const { return static_cast<int>(m_groups.size()); }
  /// Compressed-column structure of the stored entries (sorted rows per column).
  const std::vector<int>& getColumnStarts() const { return m_column_starts; }
  const std::vector<int>& getRowIndices() const { return m_row_indices; }
  int countNonzeros() const { return static_cast<int>(m_row_indices.size()); }

  /// Estimates J at (t, y) into values (size countNonzeros(), compressed-column order).
  /// @param fy f(t, y).
  /// @param weights CVODE's error weights (1 / (rtol |y| + atol)).
  /// @param step current step size h, s (scales the minimum increment).
  /// @return the status of the first failing f evaluation, or Ok.
  /// Allocation-free after construction. Each call costs getGroupCount() evaluations.
  OdeStatus calc(OdeSystem& system, double t, const ConstVectorRef& y, const ConstVectorRef& fy,
                 const ConstVectorRef& weights, double step, double* values);

  /// As calc(), into a dense n x n matrix (entries outside the structure set to 0).
  OdeStatus calcDense(OdeSystem& system, double t, const ConstVectorRef& y,
                      const ConstVectorRef& fy, const ConstVectorRef& weights, double step,
                      MatrixRef jacobian);

 private:
  DifferenceQuotientJacobian(const JacobianPattern& pattern, std::vector<std::vector<int>> groups);

  int m_n = 0;
  std::vector<std::vector<int>> m_groups;
  std::vector<int> m_column_starts;
  std::vector<int> m_row_indices;
  VectorX m_y_perturbed;
  VectorX m_f_perturbed;
  VectorX m_increments;
  std::vector<double> m_dense_values;
};

}  // namespace myospace
