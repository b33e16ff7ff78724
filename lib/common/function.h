#pragma once
/// @file function.h
/// Scalar functions of one variable y = f(x), used by custom joints (a spatial axis as a
/// function of a coordinate), coupler constraints and moving path points. Immutable once
/// built; evaluation gives the value and the first and second derivatives, which
/// Simbody's function-based mobilizers and the analytic muscle Jacobian need.
///
/// Kinds:
/// - Constant:           f(x) = c.
/// - Linear:             f(x) = slope x + intercept.
/// - PiecewiseLinear:    linear interpolation through (x_i, y_i), linear extrapolation
///                       with the end segments' slopes.
/// - NaturalCubicSpline: C2 cubic spline with zero second derivative at both ends, cubic
///                       of the end segment beyond the ends (OpenSim NaturalCubicSpline).
/// - SimmSpline:         cubic spline with SIMM's end conditions (third derivatives from
///                       divided differences, Forsythe-Malcolm-Moler), extrapolated
///                       linearly with the end slopes (OpenSim SimmSpline).
/// - Polynomial:         f(x) = sum_k c_k x^(n-k), coefficients highest order first
///                       (OpenSim PolynomialFunction order).

#include <limits>
#include <string>
#include <vector>

#include "common/error.h"

namespace myospace {

enum class FunctionKind { Constant, Linear, PiecewiseLinear, NaturalCubicSpline, SimmSpline, Polynomial };

/// Name used in the native XML (<constant>, <linear>, ...).
const char* functionKindName(FunctionKind kind);

/// Value and derivatives of a function at one point.
struct FunctionValue {
  double value = 0;
  double d1 = 0;  ///< df/dx
  double d2 = 0;  ///< d2f/dx2
};

class Function {
 public:
  /// f(x) = 0.
  Function() = default;

  static Function constant(double value);
  static Function linear(double slope, double intercept);
  /// @throws InputError if the x are not strictly increasing or sizes differ/too few points.
  static Function piecewiseLinear(std::vector<double> x, std::vector<double> y,
                                  const SourceLocation& where = {});
  static Function naturalCubicSpline(std::vector<double> x, std::vector<double> y,
                                     const SourceLocation& where = {});
  static Function simmSpline(std::vector<double> x, std::vector<double> y,
                             const SourceLocation& where = {});
  static Function polynomial(std::vector<double> coefficients_highest_first);

  FunctionKind kind() const { return m_kind; }
  /// Knots (piecewise linear and splines).
  const std::vector<double>& x() const { return m_x; }
  const std::vector<double>& y() const { return m_y; }
  /// Constant: {c}; linear: {slope, intercept}; polynomial: coefficients highest first.
  const std::vector<double>& coefficients() const { return m_coefficients; }

  double calcValue(double x) const;
  FunctionValue calcDerivatives(double x) const;

  /// The same function scaled: g(x) = factor * f(x) (OpenSim MultiplierFunction).
  Function scaled(double factor) const;

  /// OpenSim 4's MovingPathPoint convention: the value is taken at the argument clamped to
  /// [lo, hi], g(x) = f(min(max(x, lo), hi)), while the derivatives stay those of f at x
  /// (OpenSim's getLocation clamps the coordinate to its range; getVelocity and
  /// getdPointdQ, hence path speeds and muscle forces, do not). Inside [lo, hi] g = f.
  /// @pre lo <= hi.
  Function clampedArgument(double lo, double hi) const;
  /// Whether the value's argument is clamped, and the bounds (-inf, +inf when not).
  bool hasClampedArgument() const { return m_argument_min > -kInfinity || m_argument_max < kInfinity; }
  double argumentMin() const { return m_argument_min; }
  double argumentMax() const { return m_argument_max; }

  /// Same kind and parameters (exact comparison: a written-then-read model compares equal).
  bool operator==(const Function& other) const;
  bool operator!=(const Function& other) const { return !(*this == other); }

 private:
  void buildSpline(bool natural_end_conditions);
  FunctionValue calcUnclampedDerivatives(double x) const;
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  FunctionKind m_kind = FunctionKind::Constant;
  std::vector<double> m_x, m_y;
  std::vector<double> m_coefficients{0.0};
  // cubic segment coefficients: on [x_i, x_{i+1}], f = y_i + b_i t + c_i t^2 + d_i t^3, t = x - x_i
  std::vector<double> m_b, m_c, m_d;
  // argument clamp (clampedArgument); infinite: none
  double m_argument_min = -kInfinity, m_argument_max = kInfinity;
};

}  // namespace myospace
