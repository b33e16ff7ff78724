#include "muscle/millard2012_curves.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace {

namespace {

// the four corner segments of the force-velocity curve (concentric 2, eccentric 2)
std::vector<QuinticBezierControlPoints> forceVelocitySegments(
    double fmax_ecc, double dydx_conc, double dydx_near_conc, double dydx_iso, double dydx_ecc,
    double dydx_near_ecc, double conc_curviness, double ecc_curviness) {
  const double cc = scaleCurviness(conc_curviness);
  const double ce = scaleCurviness(ecc_curviness);
  // key points: -v_max, near -v_max, isometric, near +v_max, +v_max
  const double x_conc = -1, y_conc = 0;
  const double x_near_conc = -0.9;
  const double y_near_conc =
      y_conc + 0.5 * dydx_near_conc * (x_near_conc - x_conc) + 0.5 * dydx_conc * (x_near_conc - x_conc);
  const double x_iso = 0, y_iso = 1;
  const double x_ecc = 1, y_ecc = fmax_ecc;
  const double x_near_ecc = 0.9;
  const double y_near_ecc =
      y_ecc + 0.5 * dydx_near_ecc * (x_near_ecc - x_ecc) + 0.5 * dydx_ecc * (x_near_ecc - x_ecc);
  return {
      calcCornerControlPoints(x_conc, y_conc, dydx_conc, x_near_conc, y_near_conc, dydx_near_conc, cc),
      calcCornerControlPoints(x_near_conc, y_near_conc, dydx_near_conc, x_iso, y_iso, dydx_iso, cc),
      calcCornerControlPoints(x_iso, y_iso, dydx_iso, x_near_ecc, y_near_ecc, dydx_near_ecc, ce),
      calcCornerControlPoints(x_near_ecc, y_near_ecc, dydx_near_ecc, x_ecc, y_ecc, dydx_ecc, ce)};
}

}  // namespace

QuinticBezierCurve Millard2012Curves::makeActiveForceLengthCurve(double x0, double x1, double x2,
                                                                 double x3, double ylow,
                                                                 double dydx, double curviness) {
  const double c = scaleCurviness(curviness);
  // shoulder of the plateau (Winters' data: a wider shoulder than the sarcomere's 0.0259)
  const double x_delta = 0.05 * x2;
  const double xs = x2 - x_delta;
  // ascending limb
  const double y0 = 0, dydx0 = 0;
  const double y1 = 1 - dydx * (xs - x1);
  const double dydx01 = 1.25 * (y1 - y0) / (x1 - x0);
  const double x01 = x0 + 0.5 * (x1 - x0);
  const double y01 = y0 + 0.5 * (y1 - y0);
  // shallow ascending plateau
  const double x1s = x1 + 0.5 * (xs - x1);
  const double y1s = y1 + 0.5 * (1 - y1);
  const double dydx1s = dydx;
  // optimum and descending limb
  const double y2 = 1, dydx2 = 0;
  const double y3 = 0, dydx3 = 0;
  const double x23 = (x2 + x_delta) + 0.5 * (x3 - (x2 + x_delta));
  const double y23 = y2 + 0.5 * (y3 - y2);
  const double dydx23 = (y3 - y2) / ((x3 - x_delta) - (x2 + x_delta));
  return QuinticBezierCurve(
      {calcCornerControlPoints(x0, ylow, dydx0, x01, y01, dydx01, c),
       calcCornerControlPoints(x01, y01, dydx01, x1s, y1s, dydx1s, c),
       calcCornerControlPoints(x1s, y1s, dydx1s, x2, y2, dydx2, c),
       calcCornerControlPoints(x2, y2, dydx2, x23, y23, dydx23, c),
       calcCornerControlPoints(x23, y23, dydx23, x3, ylow, dydx3, c)},
      0.0, 0.0);
}

QuinticBezierCurve Millard2012Curves::makeFiberForceLengthCurve(double e_zero, double e_iso,
                                                                double k_low, double k_iso,
                                                                double curviness) {
  const double c = scaleCurviness(curviness);
  const double x_zero = 1 + e_zero, y_zero = 0;
  const double x_iso = 1 + e_iso, y_iso = 1;
  // low-force knee a short way past the slack length
  const double delta_x = std::min(0.1 * (1.0 / k_iso), 0.1 * (x_iso - x_zero));
  const double x_low = x_zero + delta_x;
  const double x_foot = x_zero + 0.5 * (x_low - x_zero);
  const double y_foot = 0;
  const double y_low = y_foot + k_low * (x_low - x_foot);
  return QuinticBezierCurve({calcCornerControlPoints(x_zero, y_zero, 0, x_low, y_low, k_low, c),
                             calcCornerControlPoints(x_low, y_low, k_low, x_iso, y_iso, k_iso, c)},
                            0.0, k_iso);
}

QuinticBezierCurve Millard2012Curves::makeForceVelocityCurve(double fmax_ecc, double dydx_conc,
                                                             double dydx_near_conc, double dydx_iso,
                                                             double dydx_ecc, double dydx_near_ecc,
                                                             double conc_curviness,
                                                             double ecc_curviness) {
  return QuinticBezierCurve(forceVelocitySegments(fmax_ecc, dydx_conc, dydx_near_conc, dydx_iso,
                                                  dydx_ecc, dydx_near_ecc, conc_curviness,
                                                  ecc_curviness),
                            dydx_conc, dydx_ecc);
}

QuinticBezierCurve Millard2012Curves::makeForceVelocityInverseCurve(
    double fmax_ecc, double dydx_conc, double dydx_near_conc, double dydx_iso, double dydx_ecc,
    double dydx_near_ecc, double conc_curviness, double ecc_curviness) {
  MYO_DEMAND(dydx_conc > 0 && dydx_ecc > 0, "the inverse force-velocity curve needs end slopes > 0");
  std::vector<QuinticBezierControlPoints> segments =
      forceVelocitySegments(fmax_ecc, dydx_conc, dydx_near_conc, dydx_iso, dydx_ecc, dydx_near_ecc,
                            conc_curviness, ecc_curviness);
  for (QuinticBezierControlPoints& points : segments) std::swap(points.x, points.y);
  return QuinticBezierCurve(segments, 1.0 / dydx_conc, 1.0 / dydx_ecc);
}

QuinticBezierCurve Millard2012Curves::makeTendonForceLengthCurve(double e_iso, double k_iso,
                                                                 double f_toe, double curviness) {
  const double c = scaleCurviness(curviness);
  const double x0 = 1.0, y0 = 0, dydx0 = 0;
  const double x_iso = 1.0 + e_iso, y_iso = 1;
  // end of the toe region: where the curve becomes the line through (x_iso, 1) of slope k_iso
  const double y_toe = f_toe;
  const double x_toe = (y_toe - 1) / k_iso + x_iso;
  // the toe's asymptote meets the x axis right of x0, to limit the toe's curvature
  const double x_foot = 1.0 + (x_toe - 1.0) / 10.0;
  const double y_foot = 0;
  // corner between the average toe slope and the linear section
  const double y_toe_mid = y_toe * 0.5;
  const double x_toe_mid = (y_toe_mid - y_iso) / k_iso + x_iso;
  const double dydx_toe_mid = (y_toe_mid - y_foot) / (x_toe_mid - x_foot);
  const double x_toe_ctrl = x_foot + 0.5 * (x_toe_mid - x_foot);
  const double y_toe_ctrl = y_foot + dydx_toe_mid * (x_toe_ctrl - x_foot);
  return QuinticBezierCurve(
      {calcCornerControlPoints(x0, y0, dydx0, x_toe_ctrl, y_toe_ctrl, dydx_toe_mid, c),
       calcCornerControlPoints(x_toe_ctrl, y_toe_ctrl, dydx_toe_mid, x_toe, y_toe, k_iso, c)},
      dydx0, k_iso);
}

Millard2012Curves::Millard2012Curves(const MillardCurveParameters& p, MillardFormulation formulation)
    : m_formulation(formulation), m_min_active_norm_fiber_length(p.active_min_norm_fiber_length) {
  // Millard2012EquilibriumMuscle's per-formulation parameter updates
  double min_value = p.active_minimum_value;
  double conc_slope_at_vmax = p.fv_concentric_slope_at_vmax;
  double ecc_slope_at_vmax = p.fv_eccentric_slope_at_vmax;
  if (formulation == MillardFormulation::ClassicHill) {
    min_value = std::max(min_value, 0.1);
    conc_slope_at_vmax = std::max(conc_slope_at_vmax, 0.5 * p.fv_concentric_slope_near_vmax);
    ecc_slope_at_vmax = std::max(ecc_slope_at_vmax, 0.5 * p.fv_eccentric_slope_near_vmax);
  } else {
    min_value = 0.0;
    conc_slope_at_vmax = 0.0;
    ecc_slope_at_vmax = 0.0;
  }
  m_active_force_length = makeActiveForceLengthCurve(
      p.active_min_norm_fiber_length, p.active_transition_norm_fiber_length, 1.0,
      p.active_max_norm_fiber_length, min_value, p.active_shallow_ascending_slope, 1.0);
  // a zero low-force stiffness selects OpenSim's default rule (0.2)
  const double k_low = p.passive_stiffness_at_low_force > 0 ? p.passive_stiffness_at_low_force : 0.2;
  m_fiber_force_length = makeFiberForceLengthCurve(
      p.passive_strain_at_zero_force, p.passive_strain_at_one_norm_force, k_low,
      p.passive_stiffness_at_one_norm_force, p.passive_curviness);
  m_force_velocity = makeForceVelocityCurve(
      p.fv_max_eccentric_force, conc_slope_at_vmax, p.fv_concentric_slope_near_vmax,
      p.fv_isometric_slope, ecc_slope_at_vmax, p.fv_eccentric_slope_near_vmax,
      p.fv_concentric_curviness, p.fv_eccentric_curviness);
  if (formulation == MillardFormulation::ClassicHill)
    m_force_velocity_inverse = makeForceVelocityInverseCurve(
        p.fv_max_eccentric_force, 0.5 * p.fv_concentric_slope_near_vmax,
        p.fv_concentric_slope_near_vmax, p.fv_isometric_slope, 0.5 * p.fv_eccentric_slope_near_vmax,
        p.fv_eccentric_slope_near_vmax, p.fv_concentric_curviness, p.fv_eccentric_curviness);
  m_tendon_force_length =
      makeTendonForceLengthCurve(p.tendon_strain_at_one_norm_force, p.tendon_stiffness_at_one_norm_force,
                                 p.tendon_norm_force_at_toe_end, p.tendon_curviness);
}

}  // namespace myospace
