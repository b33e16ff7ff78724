#include "muscle/quintic_bezier.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace {

namespace {

// power-basis coefficients of a quintic Bernstein polynomial with control values p
std::array<double, 6> toPowerBasis(const std::array<double, 6>& p) {
  return {p[0],
          5 * (p[1] - p[0]),
          10 * (p[2] - 2 * p[1] + p[0]),
          10 * (p[3] - 3 * p[2] + 3 * p[1] - p[0]),
          5 * (p[4] - 4 * p[3] + 6 * p[2] - 4 * p[1] + p[0]),
          p[5] - 5 * p[4] + 10 * p[3] - 10 * p[2] + 5 * p[1] - p[0]};
}

}  // namespace

double scaleCurviness(double curviness) { return 0.1 + 0.8 * curviness; }

QuinticBezierControlPoints calcCornerControlPoints(double x0, double y0, double dydx0, double x1,
                                                   double y1, double dydx1, double c) {
  MYO_DEMAND(c >= 0 && c <= 1, "scaled curviness must be in [0, 1]");
  // intersection of the two tangent lines (midpoint if they are parallel)
  const double root_eps = 1.4901161193847656e-08;  // sqrt(machine epsilon), as OpenSim
  const double xc = std::abs(dydx0 - dydx1) > root_eps
                        ? (y1 - y0 - x1 * dydx1 + x0 * dydx0) / (dydx0 - dydx1)
                        : 0.5 * (x1 + x0);
  const double yc = (xc - x1) * dydx1 + y1;
  // a C-shaped corner: the chord is longer than either leg of the tangent triangle
  const double leg0 = (xc - x0) * (xc - x0) + (yc - y0) * (yc - y0);
  const double leg1 = (xc - x1) * (xc - x1) + (yc - y1) * (yc - y1);
  const double chord = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
  MYO_DEMAND(chord > leg0 && chord > leg1, "corner control points describe an S-shaped curve");
  // two double control points on each tangent, a fraction c of the way to the corner
  const double x0_mid = x0 + c * (xc - x0), y0_mid = y0 + c * (yc - y0);
  const double x1_mid = x1 + c * (xc - x1), y1_mid = y1 + c * (yc - y1);
  QuinticBezierControlPoints points;
  points.x = {x0, x0_mid, x0_mid, x1_mid, x1_mid, x1};
  points.y = {y0, y0_mid, y0_mid, y1_mid, y1_mid, y1};
  return points;
}

QuinticBezierSegment::QuinticBezierSegment(const QuinticBezierControlPoints& points)
    : m_cx(toPowerBasis(points.x)),
      m_cy(toPowerBasis(points.y)),
      m_x_begin(points.x[0]),
      m_x_end(points.x[5]),
      m_y_begin(points.y[0]),
      m_y_end(points.y[5]) {
  MYO_DEMAND(m_x_end > m_x_begin, "a Bezier segment must span a positive x interval");
  for (int i = 0; i < 5; ++i)
    MYO_DEMAND(points.x[i + 1] >= points.x[i], "Bezier x control points must be non-decreasing");
  // inversion table: u at evenly spaced x, by bisection (x(u) is monotone), and du/dx
  const double dx = (m_x_end - m_x_begin) / kTableIntervals;
  m_table_inv_dx = 1.0 / dx;
  for (int k = 0; k <= kTableIntervals; ++k) {
    const double xk = k == kTableIntervals ? m_x_end : m_x_begin + k * dx;
    double lo = 0, hi = 1;
    for (int it = 0; it < 80 && hi - lo > 1e-17; ++it) {
      const double mid = 0.5 * (lo + hi);
      (calcX(mid) < xk ? lo : hi) = mid;
    }
    m_table_u[k] = k == 0 ? 0.0 : (k == kTableIntervals ? 1.0 : 0.5 * (lo + hi));
  }
  for (int k = 0; k <= kTableIntervals; ++k) {
    const double dxdu = calcDxDu(m_table_u[k]);
    // where x'(u) vanishes the Hermite guess falls back to the chord slope of the cell
    const int k0 = std::min(k, kTableIntervals - 1);
    const double chord = (m_table_u[k0 + 1] - m_table_u[k0]) * m_table_inv_dx;
    m_table_dudx[k] = dxdu > 1e-9 * (m_x_end - m_x_begin) ? 1.0 / dxdu : chord;
  }
}

double QuinticBezierSegment::calcU(double x) const {
  // table cell and cubic Hermite guess of u(x)
  const double s = (x - m_x_begin) * m_table_inv_dx;
  int k = static_cast<int>(s);
  k = std::max(0, std::min(k, kTableIntervals - 1));
  const double t = std::max(0.0, std::min(1.0, s - k));
  const double h = 1.0 / m_table_inv_dx;
  const double t2 = t * t, t3 = t2 * t;
  double lo = m_table_u[k], hi = m_table_u[k + 1];
  double u = (2 * t3 - 3 * t2 + 1) * lo + (t3 - 2 * t2 + t) * h * m_table_dudx[k] +
             (-2 * t3 + 3 * t2) * hi + (t3 - t2) * h * m_table_dudx[k + 1];
  u = std::max(lo, std::min(hi, u));
  // Halley's method on x(u) - x (cubic convergence): from a guess within ~1e-5 one step
  // lands at ~1e-15; a step below 1e-5 is therefore final. Steps leaving the bracket
  // [lo, hi] become bisections.
  for (int it = 0; it < 60; ++it) {
    double dxdu, d2xdu2;
    const double f = calcXAndDerivatives(u, &dxdu, &d2xdu2) - x;
    if (f == 0) break;
    (f < 0 ? lo : hi) = u;
    const double den = 2 * dxdu * dxdu - f * d2xdu2;
    double next = dxdu > 0 && den > 0 ? u - 2 * f * dxdu / den : 0.5 * (lo + hi);
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
    const double step = next - u;
    u = next;
    if (std::abs(step) < 1e-5 || hi - lo < 1e-15) break;
  }
  return u;
}

CurveValue QuinticBezierSegment::calcValueAtU(double u) const {
  const double dxdu = calcDxDu(u);
  double dydu;
  const double y = calcYAndDyDu(u, &dydu);
  return {y, dxdu > 0 ? dydu / dxdu : 0.0};
}

QuinticBezierCurve::QuinticBezierCurve(const std::vector<QuinticBezierControlPoints>& segments,
                                       double left_slope, double right_slope)
    : m_left_slope(left_slope), m_right_slope(right_slope) {
  MYO_DEMAND(!segments.empty(), "a Bezier curve needs at least one segment");
  m_segments.reserve(segments.size());
  for (const QuinticBezierControlPoints& points : segments) m_segments.emplace_back(points);
  for (size_t i = 1; i < m_segments.size(); ++i)
    MYO_DEMAND(std::abs(m_segments[i].getXBegin() - m_segments[i - 1].getXEnd()) <=
                   1e-12 * (1 + std::abs(m_segments[i].getXBegin())),
               "Bezier segments must be consecutive");
}

double QuinticBezierCurve::calcValue(double x) const {
  const QuinticBezierSegment& first = m_segments.front();
  if (x < first.getXBegin()) return first.getYBegin() + m_left_slope * (x - first.getXBegin());
  const QuinticBezierSegment& last = m_segments.back();
  if (x > last.getXEnd()) return last.getYEnd() + m_right_slope * (x - last.getXEnd());
  int i = 0;
  const int n = static_cast<int>(m_segments.size());
  while (i + 1 < n && x >= m_segments[i + 1].getXBegin()) ++i;
  const QuinticBezierSegment& segment = m_segments[i];
  return segment.calcY(segment.calcU(x));
}

CurveValue QuinticBezierCurve::calcValueAndSlope(double x) const {
  // linear extension outside the Bezier domain
  const QuinticBezierSegment& first = m_segments.front();
  if (x < first.getXBegin())
    return {first.getYBegin() + m_left_slope * (x - first.getXBegin()), m_left_slope};
  const QuinticBezierSegment& last = m_segments.back();
  if (x > last.getXEnd())
    return {last.getYEnd() + m_right_slope * (x - last.getXEnd()), m_right_slope};
  // the segment holding x (few segments: a linear scan is cheapest)
  int i = 0;
  const int n = static_cast<int>(m_segments.size());
  while (i + 1 < n && x >= m_segments[i + 1].getXBegin()) ++i;
  const QuinticBezierSegment& segment = m_segments[i];
  return segment.calcValueAtU(segment.calcU(x));
}

}  // namespace myospace
