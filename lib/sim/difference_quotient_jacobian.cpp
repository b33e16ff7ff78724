#include "sim/difference_quotient_jacobian.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "common/error.h"

namespace myospace {

namespace {
// CVODE's MIN_INC_MULT (cvode_ls.c)
constexpr double kMinIncrementMultiplier = 1000.0;
}  // namespace

DifferenceQuotientJacobian::DifferenceQuotientJacobian(const JacobianPattern& pattern,
                                                       std::vector<std::vector<int>> groups)
    : m_n(pattern.size()), m_groups(std::move(groups)) {
  m_column_starts.reserve(static_cast<size_t>(m_n) + 1);
  m_column_starts.push_back(0);
  for (int j = 0; j < m_n; ++j) {
    const auto& rows = pattern.getRowsOfColumn(j);
    m_row_indices.insert(m_row_indices.end(), rows.begin(), rows.end());
    m_column_starts.push_back(static_cast<int>(m_row_indices.size()));
  }
  m_y_perturbed.resize(m_n);
  m_f_perturbed.resize(m_n);
  m_increments.resize(m_n);
  m_dense_values.resize(m_row_indices.size());
}

DifferenceQuotientJacobian DifferenceQuotientJacobian::makeColored(const JacobianPattern& pattern) {
  JacobianPattern with_diagonal = pattern;
  with_diagonal.addDiagonal();
  auto groups = with_diagonal.calcColumnGroups();
  return DifferenceQuotientJacobian(with_diagonal, std::move(groups));
}

DifferenceQuotientJacobian DifferenceQuotientJacobian::makeDense(int n) {
  std::vector<std::vector<int>> groups(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) groups[static_cast<size_t>(j)] = {j};
  return DifferenceQuotientJacobian(JacobianPattern::dense(n), std::move(groups));
}

OdeStatus DifferenceQuotientJacobian::calc(OdeSystem& system, double t, const ConstVectorRef& y,
                                           const ConstVectorRef& fy, const ConstVectorRef& weights,
                                           double step, double* values) {
  MYO_DEMAND(y.size() == m_n && fy.size() == m_n && weights.size() == m_n,
             "DifferenceQuotientJacobian: vector sizes differ from the pattern's");
  const double uround = std::numeric_limits<double>::epsilon();
  const double sqrt_uround = std::sqrt(uround);

  // minimum increment from the weighted RMS norm of f, as CVODE's dense DQ
  const double f_norm = std::sqrt((fy.array() * weights.array()).square().sum() / m_n);
  const double min_increment =
      f_norm != 0 ? kMinIncrementMultiplier * std::abs(step) * uround * m_n * f_norm : 1.0;

  m_y_perturbed = y;
  for (const auto& group : m_groups) {
    // perturb every column of the group at once
    for (int j : group) {
      const double increment =
          std::max(sqrt_uround * std::abs(y[j]), min_increment / weights[j]);
      // the increment actually represented in floating point
      m_y_perturbed[j] = y[j] + increment;
      m_increments[j] = m_y_perturbed[j] - y[j];
    }
    const OdeStatus status = system.calcDerivative(t, m_y_perturbed, m_f_perturbed);
    for (int j : group) m_y_perturbed[j] = y[j];
    if (status != OdeStatus::Ok) return status;

    // the columns of a group share no row: each row's change belongs to one column
    for (int j : group) {
      const double inverse = 1.0 / m_increments[j];
      for (int k = m_column_starts[static_cast<size_t>(j)];
           k < m_column_starts[static_cast<size_t>(j) + 1]; ++k) {
        const int i = m_row_indices[static_cast<size_t>(k)];
        values[k] = (m_f_perturbed[i] - fy[i]) * inverse;
      }
    }
  }
  return OdeStatus::Ok;
}

OdeStatus DifferenceQuotientJacobian::calcDense(OdeSystem& system, double t,
                                                const ConstVectorRef& y, const ConstVectorRef& fy,
                                                const ConstVectorRef& weights, double step,
                                                MatrixRef jacobian) {
  MYO_DEMAND(jacobian.rows() == m_n && jacobian.cols() == m_n,
             "DifferenceQuotientJacobian::calcDense: matrix size differs from the pattern's");
  const OdeStatus status = calc(system, t, y, fy, weights, step, m_dense_values.data());
  if (status != OdeStatus::Ok) return status;
  jacobian.setZero();
  for (int j = 0; j < m_n; ++j)
    for (int k = m_column_starts[static_cast<size_t>(j)];
         k < m_column_starts[static_cast<size_t>(j) + 1]; ++k)
      jacobian(m_row_indices[static_cast<size_t>(k)], j) = m_dense_values[static_cast<size_t>(k)];
  return OdeStatus::Ok;
}

}  // namespace myospace
