/// @file function.cpp
/// Scalar functions of one variable: value, first and second derivatives.
///
/// References:
/// - G. E. Forsythe, M. A. Malcolm, C. B. Moler (1977), Computer Methods for Mathematical
///   Computations, Prentice-Hall, section 4.4 (routine SPLINE): the cubic spline whose end
///   conditions match the third derivatives of the cubics through the first and last four
///   points. SimmSpline follows OpenSim 4's SimmSpline.cpp (P. Loan) arithmetic step by
///   step, including its TINY_NUMBER floor on knot spacing, its end-point tolerance and its
///   linear extrapolation with the end slopes (second derivative 0 outside the knots).
/// - The natural cubic spline (second derivative zero at both ends) is the textbook one
///   (e.g. Burden & Faires, Numerical Analysis, Algorithm 3.4). Beyond the knots it
///   continues the end segments' cubics.
/// Deviation: OpenSim's own class NaturalCubicSpline (Common/NaturalCubicSpline.cpp) is,
/// despite its name, a copy of the SIMM algorithm; a converter that must reproduce an
/// OpenSim NaturalCubicSpline exactly maps it to Function::simmSpline.

#include "common/function.h"

#include <algorithm>
#include <cmath>

namespace myospace {
namespace {

// OpenSim SimmMacros.h: knot spacings are floored at this, and |x - x_end| below
// kSimmRoundoff counts as "at the end point".
constexpr double kSimmTinyNumber = 0.0000001;
constexpr double kSimmRoundoff = 0.0000000000002;

std::string kindElement(FunctionKind kind) { return std::string("<") + functionKindName(kind) + ">"; }

void checkKnots(FunctionKind kind, const std::vector<double>& x, const std::vector<double>& y,
                const SourceLocation& where) {
  const std::string element = kindElement(kind);
  if (x.size() != y.size())
    throw InputError(where, element,
                     "x has " + std::to_string(x.size()) + " values but y has " +
                         std::to_string(y.size()) + "; they must have the same number");
  if (x.size() < 2)
    throw InputError(where, element,
                     "has " + std::to_string(x.size()) + " point(s); needs at least 2");
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw InputError(where, element,
                       "x[" + std::to_string(i) + "] = " + detail::formatNumber(x[i]) +
                           ": must be finite");
    if (!std::isfinite(y[i]))
      throw InputError(where, element,
                       "y[" + std::to_string(i) + "] = " + detail::formatNumber(y[i]) +
                           ": must be finite");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw InputError(where, element,
                       "x[" + std::to_string(i) + "] = " + detail::formatNumber(x[i]) +
                           " after x[" + std::to_string(i - 1) + "] = " +
                           detail::formatNumber(x[i - 1]) + ": x must be strictly increasing");
  }
}

// index k of the segment [x_k, x_{k+1}] holding xv, clamped to the end segments
size_t findSegment(const std::vector<double>& x, double xv) {
  const auto it = std::upper_bound(x.begin(), x.end(), xv);
  const size_t k = it == x.begin() ? 0 : static_cast<size_t>(it - x.begin()) - 1;
  return std::min(k, x.size() - 2);
}

// SIMM's binary search (OpenSim SimmSpline::calcValue), for x strictly inside the knots
size_t findSimmSegment(const std::vector<double>& x, double xv) {
  const size_t n = x.size();
  if (n < 3) return 0;
  size_t i = 0, j = n, k = 0;
  while (true) {
    k = (i + j) / 2;
    if (xv < x[k])
      j = k;
    else if (xv > x[k + 1])
      i = k;
    else
      break;
  }
  return k;
}

}  // namespace

const char* functionKindName(FunctionKind kind) {
  switch (kind) {
    case FunctionKind::Constant: return "constant";
    case FunctionKind::Linear: return "linear";
    case FunctionKind::PiecewiseLinear: return "piecewise_linear";
    case FunctionKind::NaturalCubicSpline: return "natural_cubic_spline";
    case FunctionKind::SimmSpline: return "simm_spline";
    case FunctionKind::Polynomial: return "polynomial";
  }
  return "unknown";
}

Function Function::constant(double value) {
  Function f;
  f.m_kind = FunctionKind::Constant;
  f.m_coefficients = {value};
  return f;
}

Function Function::linear(double slope, double intercept) {
  Function f;
  f.m_kind = FunctionKind::Linear;
  f.m_coefficients = {slope, intercept};
  return f;
}

Function Function::piecewiseLinear(std::vector<double> x, std::vector<double> y,
                                   const SourceLocation& where) {
  checkKnots(FunctionKind::PiecewiseLinear, x, y, where);
  Function f;
  f.m_kind = FunctionKind::PiecewiseLinear;
  f.m_x = std::move(x);
  f.m_y = std::move(y);
  f.m_coefficients.clear();
  return f;
}

Function Function::naturalCubicSpline(std::vector<double> x, std::vector<double> y,
                                      const SourceLocation& where) {
  checkKnots(FunctionKind::NaturalCubicSpline, x, y, where);
  Function f;
  f.m_kind = FunctionKind::NaturalCubicSpline;
  f.m_x = std::move(x);
  f.m_y = std::move(y);
  f.m_coefficients.clear();
  f.buildSpline(true);
  return f;
}

Function Function::simmSpline(std::vector<double> x, std::vector<double> y,
                              const SourceLocation& where) {
  checkKnots(FunctionKind::SimmSpline, x, y, where);
  Function f;
  f.m_kind = FunctionKind::SimmSpline;
  f.m_x = std::move(x);
  f.m_y = std::move(y);
  f.m_coefficients.clear();
  f.buildSpline(false);
  return f;
}

Function Function::polynomial(std::vector<double> coefficients_highest_first) {
  Function f;
  f.m_kind = FunctionKind::Polynomial;
  f.m_coefficients = std::move(coefficients_highest_first);
  return f;
}

void Function::buildSpline(bool natural_end_conditions) {
  const std::vector<double>& x = m_x;
  const std::vector<double>& y = m_y;
  const size_t n = x.size();
  std::vector<double>& b = m_b;
  std::vector<double>& c = m_c;
  std::vector<double>& d = m_d;
  b.assign(n, 0.0);
  c.assign(n, 0.0);
  d.assign(n, 0.0);

  if (natural_end_conditions) {
    // two points: the straight line
    if (n == 2) {
      b[0] = b[1] = (y[1] - y[0]) / (x[1] - x[0]);
      return;
    }
    // tridiagonal system for the knot second derivatives M_i, M_0 = M_{n-1} = 0
    std::vector<double> h(n - 1), m(n, 0.0), diag(n, 0.0), rhs(n, 0.0);
    for (size_t i = 0; i + 1 < n; ++i) h[i] = x[i + 1] - x[i];
    for (size_t i = 1; i + 1 < n; ++i) {
      diag[i] = 2.0 * (h[i - 1] + h[i]);
      rhs[i] = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
    }
    // forward elimination (Thomas algorithm on rows 1..n-2; off-diagonals are h)
    for (size_t i = 2; i + 1 < n; ++i) {
      const double factor = h[i - 1] / diag[i - 1];
      diag[i] -= factor * h[i - 1];
      rhs[i] -= factor * rhs[i - 1];
    }
    // back substitution
    for (size_t i = n - 2; i >= 1; --i) {
      const double next = (i + 2 < n) ? m[i + 1] : 0.0;
      m[i] = (rhs[i] - h[i] * next) / diag[i];
      if (i == 1) break;
    }
    // segment polynomials y_i + b t + c t^2 + d t^3
    for (size_t i = 0; i + 1 < n; ++i) {
      b[i] = (y[i + 1] - y[i]) / h[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0;
      c[i] = 0.5 * m[i];
      d[i] = (m[i + 1] - m[i]) / (6.0 * h[i]);
    }
    // derivative data at the last knot (value there comes from the last segment)
    const double hl = h[n - 2];
    b[n - 1] = b[n - 2] + 2.0 * c[n - 2] * hl + 3.0 * d[n - 2] * hl * hl;
    c[n - 1] = 0.5 * m[n - 1];
    d[n - 1] = d[n - 2];
    return;
  }

  // SIMM / Forsythe-Malcolm-Moler spline, step for step as OpenSim SimmSpline::calcCoefficients
  if (n == 2) {
    const double t = std::max(kSimmTinyNumber, x[1] - x[0]);
    b[0] = b[1] = (y[1] - y[0]) / t;
    return;
  }
  const size_t nm1 = n - 1, nm2 = n - 2;
  // tridiagonal system: b diagonal, d off-diagonal, c right-hand side
  d[0] = std::max(kSimmTinyNumber, x[1] - x[0]);
  c[1] = (y[1] - y[0]) / d[0];
  for (size_t i = 1; i < nm1; ++i) {
    d[i] = std::max(kSimmTinyNumber, x[i + 1] - x[i]);
    b[i] = 2.0 * (d[i - 1] + d[i]);
    c[i + 1] = (y[i + 1] - y[i]) / d[i];
    c[i] = c[i + 1] - c[i];
  }
  // end conditions: third derivatives at the ends from divided differences
  b[0] = -d[0];
  b[nm1] = -d[nm2];
  c[0] = 0.0;
  c[nm1] = 0.0;
  if (n > 3) {
    const double d31 = std::max(kSimmTinyNumber, x[3] - x[1]);
    const double d20 = std::max(kSimmTinyNumber, x[2] - x[0]);
    const double d1 = std::max(kSimmTinyNumber, x[nm1] - x[n - 3]);
    const double d2 = std::max(kSimmTinyNumber, x[nm2] - x[n - 4]);
    const double d30 = std::max(kSimmTinyNumber, x[3] - x[0]);
    const double d3 = std::max(kSimmTinyNumber, x[nm1] - x[n - 4]);
    c[0] = c[2] / d31 - c[1] / d20;
    c[nm1] = c[nm2] / d1 - c[n - 3] / d2;
    c[0] = c[0] * d[0] * d[0] / d30;
    c[nm1] = -c[nm1] * d[nm2] * d[nm2] / d3;
  }
  // forward elimination
  for (size_t i = 1; i < n; ++i) {
    const double t = d[i - 1] / b[i - 1];
    b[i] -= t * d[i - 1];
    c[i] -= t * c[i - 1];
  }
  // back substitution
  c[nm1] /= b[nm1];
  for (size_t j = 0; j < nm1; ++j) {
    const size_t i = nm2 - j;
    c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
  }
  // polynomial coefficients
  b[nm1] = (y[nm1] - y[nm2]) / d[nm2] + d[nm2] * (c[nm2] + 2.0 * c[nm1]);
  for (size_t i = 0; i < nm1; ++i) {
    b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] *= 3.0;
  }
  c[nm1] *= 3.0;
  d[nm1] = d[nm2];
}

double Function::calcValue(double x) const { return calcDerivatives(x).value; }

FunctionValue Function::calcDerivatives(double x) const {
  // a clamped argument (clampedArgument): the value at the bound, the derivatives at x
  if (x < m_argument_min || x > m_argument_max) {
    FunctionValue out = calcUnclampedDerivatives(x);
    out.value = calcUnclampedDerivatives(x < m_argument_min ? m_argument_min : m_argument_max).value;
    return out;
  }
  return calcUnclampedDerivatives(x);
}

FunctionValue Function::calcUnclampedDerivatives(double x) const {
  FunctionValue out;
  switch (m_kind) {
    case FunctionKind::Constant:
      out.value = m_coefficients[0];
      return out;
    case FunctionKind::Linear:
      out.value = m_coefficients[0] * x + m_coefficients[1];
      out.d1 = m_coefficients[0];
      return out;
    case FunctionKind::Polynomial: {
      // Horner's rule carried for value, first and second derivative
      for (double coefficient : m_coefficients) {
        out.d2 = out.d2 * x + 2.0 * out.d1;
        out.d1 = out.d1 * x + out.value;
        out.value = out.value * x + coefficient;
      }
      return out;
    }
    case FunctionKind::PiecewiseLinear: {
      // the segment holding x (end segments extend beyond the knots)
      const size_t k = findSegment(m_x, x);
      const double slope = (m_y[k + 1] - m_y[k]) / (m_x[k + 1] - m_x[k]);
      out.value = m_y[k] + slope * (x - m_x[k]);
      out.d1 = slope;
      return out;
    }
    case FunctionKind::NaturalCubicSpline: {
      // the cubic of the segment holding x (end segments' cubics beyond the knots)
      const size_t k = findSegment(m_x, x);
      const double t = x - m_x[k];
      out.value = m_y[k] + t * (m_b[k] + t * (m_c[k] + t * m_d[k]));
      out.d1 = m_b[k] + t * (2.0 * m_c[k] + 3.0 * t * m_d[k]);
      out.d2 = 2.0 * m_c[k] + 6.0 * t * m_d[k];
      return out;
    }
    case FunctionKind::SimmSpline: {
      const size_t n = m_x.size();
      // outside the knots: straight lines with the end slopes
      if (x < m_x[0]) {
        out.value = m_y[0] + (x - m_x[0]) * m_b[0];
        out.d1 = m_b[0];
        return out;
      }
      if (x > m_x[n - 1]) {
        out.value = m_y[n - 1] + (x - m_x[n - 1]) * m_b[n - 1];
        out.d1 = m_b[n - 1];
        return out;
      }
      // at an end knot (within SIMM's round-off tolerance)
      if (std::fabs(x - m_x[0]) <= kSimmRoundoff) {
        out.value = m_y[0];
        out.d1 = m_b[0];
        out.d2 = 2.0 * m_c[0];
        return out;
      }
      if (std::fabs(x - m_x[n - 1]) <= kSimmRoundoff) {
        out.value = m_y[n - 1];
        out.d1 = m_b[n - 1];
        out.d2 = 2.0 * m_c[n - 1];
        return out;
      }
      // inside: the segment's cubic
      const size_t k = findSimmSegment(m_x, x);
      const double t = x - m_x[k];
      out.value = m_y[k] + t * (m_b[k] + t * (m_c[k] + t * m_d[k]));
      out.d1 = m_b[k] + t * (2.0 * m_c[k] + 3.0 * t * m_d[k]);
      out.d2 = 2.0 * m_c[k] + 6.0 * t * m_d[k];
      return out;
    }
  }
  return out;
}

Function Function::scaled(double factor) const {
  switch (m_kind) {
    case FunctionKind::Constant:
    case FunctionKind::Linear:
    case FunctionKind::Polynomial: {
      Function f = *this;
      for (double& coefficient : f.m_coefficients) coefficient *= factor;
      return f;
    }
    case FunctionKind::PiecewiseLinear:
    case FunctionKind::NaturalCubicSpline:
    case FunctionKind::SimmSpline: {
      Function f = *this;
      for (double& value : f.m_y) value *= factor;
      if (m_kind != FunctionKind::PiecewiseLinear)
        f.buildSpline(m_kind == FunctionKind::NaturalCubicSpline);
      return f;
    }
  }
  return *this;
}

Function Function::clampedArgument(double lo, double hi) const {
  MYO_DEMAND(lo <= hi, "clampedArgument needs lo <= hi");
  Function f = *this;
  f.m_argument_min = lo;
  f.m_argument_max = hi;
  return f;
}

bool Function::operator==(const Function& other) const {
  return m_kind == other.m_kind && m_x == other.m_x && m_y == other.m_y &&
         m_coefficients == other.m_coefficients && m_argument_min == other.m_argument_min &&
         m_argument_max == other.m_argument_max;
}

}  // namespace myospace
