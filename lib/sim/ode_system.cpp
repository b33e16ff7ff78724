#include "sim/ode_system.h"

#include <algorithm>
#include <numeric>

#include "common/error.h"

namespace myospace {

JacobianPattern::JacobianPattern(int n) : m_n(n), m_rows_of_column(static_cast<size_t>(n)) {
  MYO_DEMAND(n >= 0, "JacobianPattern size must be >= 0");
}

JacobianPattern JacobianPattern::dense(int n) {
  JacobianPattern pattern(n);
  pattern.addBlock(0, n, 0, n);
  return pattern;
}

void JacobianPattern::add(int row, int column) {
  MYO_DEMAND(row >= 0 && row < m_n && column >= 0 && column < m_n,
             "JacobianPattern::add: index out of range");
  m_rows_of_column[static_cast<size_t>(column)].push_back(row);
  m_normalized = false;
}

void JacobianPattern::addBlock(int row_begin, int rows, int column_begin, int columns) {
  MYO_DEMAND(row_begin >= 0 && rows >= 0 && row_begin + rows <= m_n && column_begin >= 0 &&
                 columns >= 0 && column_begin + columns <= m_n,
             "JacobianPattern::addBlock: block out of range");
  for (int c = column_begin; c < column_begin + columns; ++c) {
    auto& rows_of_c = m_rows_of_column[static_cast<size_t>(c)];
    for (int r = row_begin; r < row_begin + rows; ++r) rows_of_c.push_back(r);
  }
  m_normalized = false;
}

void JacobianPattern::addDiagonal() {
  for (int i = 0; i < m_n; ++i) m_rows_of_column[static_cast<size_t>(i)].push_back(i);
  m_normalized = false;
}

void JacobianPattern::normalize() const {
  if (m_normalized) return;
  for (auto& rows : m_rows_of_column) {
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  }
  m_normalized = true;
}

int JacobianPattern::countNonzeros() const {
  normalize();
  size_t count = 0;
  for (const auto& rows : m_rows_of_column) count += rows.size();
  return static_cast<int>(count);
}

const std::vector<int>& JacobianPattern::getRowsOfColumn(int column) const {
  MYO_DEMAND(column >= 0 && column < m_n, "JacobianPattern: column out of range");
  normalize();
  return m_rows_of_column[static_cast<size_t>(column)];
}

std::vector<std::vector<int>> JacobianPattern::calcColumnGroups() const {
  normalize();
  const size_t n = static_cast<size_t>(m_n);

  // columns of each row (the transpose), for the intersection graph
  std::vector<std::vector<int>> columns_of_row(n);
  for (size_t c = 0; c < n; ++c)
    for (int r : m_rows_of_column[c]) columns_of_row[static_cast<size_t>(r)].push_back(static_cast<int>(c));

  // largest-first order: columns with more nonzeros are coloured first (Coleman & More
  // 1983 report it close to the best of the cheap orderings); ties by index, so the
  // grouping is deterministic
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return m_rows_of_column[static_cast<size_t>(a)].size() >
           m_rows_of_column[static_cast<size_t>(b)].size();
  });

  // greedy colouring: each column takes the smallest colour not used by a column that
  // shares a row with it
  std::vector<int> colour(n, -1);
  std::vector<int> forbidden_by(n + 1, -1);  // colour -> last column that forbade it
  int colours = 0;
  for (int c : order) {
    for (int r : m_rows_of_column[static_cast<size_t>(c)])
      for (int other : columns_of_row[static_cast<size_t>(r)]) {
        const int k = colour[static_cast<size_t>(other)];
        if (k >= 0) forbidden_by[static_cast<size_t>(k)] = c;
      }
    int k = 0;
    while (forbidden_by[static_cast<size_t>(k)] == c) ++k;
    colour[static_cast<size_t>(c)] = k;
    colours = std::max(colours, k + 1);
  }

  std::vector<std::vector<int>> groups(static_cast<size_t>(colours));
  for (size_t c = 0; c < n; ++c) groups[static_cast<size_t>(colour[c])].push_back(static_cast<int>(c));
  return groups;
}

std::string OdeSystem::getComponentName(int i) const { return "y[" + std::to_string(i) + "]"; }

OdeStatus OdeSystem::project(double, const ConstVectorRef&, VectorRef, double, VectorRef) {
  MYO_DEMAND(false, "OdeSystem::project called but hasProjection() is false");
  return OdeStatus::Unrecoverable;
}

JacobianPattern OdeSystem::getJacobianPattern() const { return JacobianPattern::dense(size()); }

OdeStatus OdeSystem::calcJacobian(double, const ConstVectorRef&, const ConstVectorRef&, MatrixRef) {
  MYO_DEMAND(false, "OdeSystem::calcJacobian called but hasJacobian() is false");
  return OdeStatus::Unrecoverable;
}

std::string checkSizeAndTolerances(const OdeSystem& system, double relative_tolerance, double absolute_tolerance,
                                   const VectorX& absolute_tolerances) {
  const int n = system.size();
  if (n <= 0) return "system size = " + std::to_string(n) + "; must be > 0";
  if (!(relative_tolerance > 0)) return "relative_tolerance = " + detail::formatNumber(relative_tolerance) + "; must be > 0";
  if (absolute_tolerances.size() != 0) {
    if (absolute_tolerances.size() != n)
      return "absolute_tolerances has " + std::to_string(absolute_tolerances.size()) + " entries; the system has " +
             std::to_string(n) + " states";
    for (int i = 0; i < n; ++i)
      if (!(absolute_tolerances[i] >= 0))
        return "absolute_tolerances[" + system.getComponentName(i) + "] = " + detail::formatNumber(absolute_tolerances[i]) +
               "; must be >= 0";
  } else if (!(absolute_tolerance >= 0)) {
    return "absolute_tolerance = " + detail::formatNumber(absolute_tolerance) + "; must be >= 0";
  }
  return std::string();
}

}  // namespace myospace
