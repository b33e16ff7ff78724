#pragma once
/// @file quintic_bezier.h
/// Piecewise quintic Bezier curves y(x) with C2 joins and linear extrapolation: the curve
/// machinery behind the Millard (2012) muscle model, as OpenSim's SmoothSegmentedFunction.
///
/// A segment is a planar quintic Bezier curve (x(u), y(u)), u in [0, 1]. To evaluate y at
/// a given x the parameter u must first be found from x(u) = x (x(u) is monotone for every
/// corner segment built here, because the control polygon is). We invert with a cubic
/// Hermite guess of u(x) from a small table precomputed per segment, refined by Halley
/// iterations safeguarded by the table bracket; this reaches |x(u) - x| at the rounding
/// level in one step (two where x'(u) nearly vanishes). Each segment stores its power-basis coefficients,
/// so x(u), y(u) and their u-derivatives are Horner evaluations.
///
/// References:
/// - Millard M, Uchida T, Seth A, Delp SL (2013) Flexing computational muscle: modeling and
///   simulation of musculotendon dynamics. J Biomech Eng 135(2):021005. doi:10.1115/1.4023390
/// - OpenSim 4.x, OpenSim/Common/SegmentedQuinticBezierToolkit.cpp and
///   SmoothSegmentedFunction.cpp (algorithm read, code written here).
/// Deviations from OpenSim: none in value; OpenSim inverts x(u) with a spline guess plus
/// Newton to 100 eps; we use the table guess plus safeguarded Halley steps to the same level.

#include <array>
#include <vector>

#include "muscle/curve_value.h"

namespace myospace {

/// The six control points of one quintic Bezier segment (dimensionless curve units).
struct QuinticBezierControlPoints {
  std::array<double, 6> x{};
  std::array<double, 6> y{};
};

/// OpenSim's curviness scaling: the control-point fraction c = 0.1 + 0.8 * curviness.
/// @param curviness in [0, 1] (0: sharp corner, 1: smooth).
double scaleCurviness(double curviness);

/// Control points of a C-shaped corner from (x0, y0) with slope dydx0 to (x1, y1) with
/// slope dydx1, as OpenSim's SegmentedQuinticBezierToolkit::calcQuinticBezierCornerControlPoints.
/// @param c scaled curviness (see scaleCurviness), in [0, 1].
/// @pre the two tangent lines meet between the end points (a C-shaped corner, not an S);
///      checked with MYO_DEMAND since the curve factories guarantee it for valid parameters.
QuinticBezierControlPoints calcCornerControlPoints(double x0, double y0, double dydx0, double x1,
                                                   double y1, double dydx1, double c);

/// One quintic segment in power basis: x(u) = sum cx[k] u^k, y(u) = sum cy[k] u^k.
class QuinticBezierSegment {
 public:
  /// Number of intervals of the u(x) inversion table.
  static constexpr int kTableIntervals = 32;

  QuinticBezierSegment() = default;
  /// @pre x(u) is non-decreasing on [0, 1] (a monotone control polygon in x).
  explicit QuinticBezierSegment(const QuinticBezierControlPoints& points);

  double getXBegin() const { return m_x_begin; }  ///< x(0)
  double getXEnd() const { return m_x_end; }      ///< x(1)
  double getYBegin() const { return m_y_begin; }  ///< y(0)
  double getYEnd() const { return m_y_end; }      ///< y(1)

  double calcX(double u) const {
    return ((((m_cx[5] * u + m_cx[4]) * u + m_cx[3]) * u + m_cx[2]) * u + m_cx[1]) * u + m_cx[0];
  }
  double calcY(double u) const {
    return ((((m_cy[5] * u + m_cy[4]) * u + m_cy[3]) * u + m_cy[2]) * u + m_cy[1]) * u + m_cy[0];
  }
  double calcDxDu(double u) const {
    return (((5 * m_cx[5] * u + 4 * m_cx[4]) * u + 3 * m_cx[3]) * u + 2 * m_cx[2]) * u + m_cx[1];
  }
  double calcDyDu(double u) const {
    return (((5 * m_cy[5] * u + 4 * m_cy[4]) * u + 3 * m_cy[3]) * u + 2 * m_cy[2]) * u + m_cy[1];
  }

  /// x(u) and, in *dxdu, x'(u) (one fused Horner pass).
  double calcXAndDxDu(double u, double* dxdu) const { return horner(m_cx, u, dxdu); }
  /// x(u), x'(u) and x''(u) in one fused Horner pass.
  double calcXAndDerivatives(double u, double* dxdu, double* d2xdu2) const {
    double value = m_cx[5], slope = 0.0, curvature = 0.0;
    for (int k = 4; k >= 0; --k) {
      curvature = curvature * u + slope;
      slope = slope * u + value;
      value = value * u + m_cx[k];
    }
    *dxdu = slope;
    *d2xdu2 = 2.0 * curvature;
    return value;
  }
  /// y(u) and, in *dydu, y'(u).
  double calcYAndDyDu(double u, double* dydu) const { return horner(m_cy, u, dydu); }

  /// The parameter u in [0, 1] with x(u) = x.
  /// @pre getXBegin() <= x <= getXEnd().
  double calcU(double x) const;

  /// y and dy/dx at parameter u (dy/dx = y'(u) / x'(u); 0 where x'(u) vanishes).
  CurveValue calcValueAtU(double u) const;

 private:
  static double horner(const std::array<double, 6>& c, double u, double* derivative) {
    double value = c[5], slope = 0.0;
    for (int k = 4; k >= 0; --k) {
      slope = slope * u + value;
      value = value * u + c[k];
    }
    *derivative = slope;
    return value;
  }

  std::array<double, 6> m_cx{}, m_cy{};
  double m_x_begin = 0, m_x_end = 0, m_y_begin = 0, m_y_end = 0;
  double m_table_inv_dx = 0;  // 1 / table spacing in x
  std::array<double, kTableIntervals + 1> m_table_u{}, m_table_dudx{};
};

/// A curve made of consecutive quintic Bezier segments on [x_begin, x_end], continued
/// linearly outside with the given end slopes (OpenSim SmoothSegmentedFunction).
class QuinticBezierCurve {
 public:
  QuinticBezierCurve() = default;
  /// @param segments consecutive segments, each ending where the next begins.
  /// @param left_slope dy/dx of the linear extension for x < first segment's x(0).
  /// @param right_slope dy/dx of the linear extension for x > last segment's x(1).
  QuinticBezierCurve(const std::vector<QuinticBezierControlPoints>& segments, double left_slope,
                     double right_slope);

  /// y(x) and dy/dx(x) for any finite x.
  CurveValue calcValueAndSlope(double x) const;
  /// y(x) alone (skips the slope: one polynomial and a division fewer).
  double calcValue(double x) const;
  double calcDerivative(double x) const { return calcValueAndSlope(x).slope; }

  double getXBegin() const { return m_segments.front().getXBegin(); }
  double getXEnd() const { return m_segments.back().getXEnd(); }
  double getLeftSlope() const { return m_left_slope; }
  double getRightSlope() const { return m_right_slope; }
  int getNumSegments() const { return static_cast<int>(m_segments.size()); }
  const QuinticBezierSegment& getSegment(int i) const { return m_segments[i]; }

 private:
  std::vector<QuinticBezierSegment> m_segments;
  double m_left_slope = 0, m_right_slope = 0;
};

}  // namespace myospace
