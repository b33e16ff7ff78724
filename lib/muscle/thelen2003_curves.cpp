#include "muscle/thelen2003_curves.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace {

namespace {
constexpr double kToeShape = 3.0;   // k_toe, Thelen (2003) Eq 1
constexpr double kToeForce = 0.33;  // F_toe, Thelen (2003) Eq 1
// f_PE's exponent beyond which the exponential is continued linearly (overflow guard)
constexpr double kMaxPassiveExponent = 100.0;
}  // namespace

Thelen2003Curves::Thelen2003Curves(const ThelenCurveParameters& p) : m_p(p) {
  MYO_DEMAND(p.max_lengthening_force > 1 && p.fv_linear_extrapolation_threshold < 1 &&
                 p.fv_linear_extrapolation_threshold * p.max_lengthening_force > 1,
             "Thelen force-velocity parameters must be validated before use");
  m_inv_width = 1.0 / p.active_force_length_width;
  m_passive_rate = p.passive_force_length_shape / p.fiber_strain_at_max_passive;
  m_inv_passive_scale = 1.0 / std::expm1(p.passive_force_length_shape);
  const double e3 = std::exp(3.0);
  const double e0 = p.tendon_strain_at_max_force;
  m_toe_strain = 99.0 * e0 * e3 / (166.0 * e3 - 67.0);
  m_linear_stiffness = 0.67 / (e0 - m_toe_strain);
  m_toe_scale = kToeForce / std::expm1(kToeShape);
  m_toe_rate = kToeShape / m_toe_strain;
  m_eccentric_factor = (2.0 + 2.0 / p.force_velocity_shape) / (p.max_lengthening_force - 1.0);
  m_extrapolation_fv = p.fv_linear_extrapolation_threshold * p.max_lengthening_force;
}

CurveValue Thelen2003Curves::calcActiveForceLength(double l) const {
  const double d = l - 1.0;
  const double f = std::exp(-d * d * m_inv_width);  // Thelen (2003) Eq 3
  return {f, -2.0 * d * m_inv_width * f};
}

CurveValue Thelen2003Curves::calcPassiveForceLength(double l) const {
  if (!(l > 1.0)) return {0.0, 0.0};
  // overflow guard: past exponent kMaxPassiveExponent (f_PE ~ 1e43) continue along the tangent
  const double exponent = m_passive_rate * (l - 1.0);
  const double e = std::exp(std::min(exponent, kMaxPassiveExponent));  // Thelen (2003) Eq 2
  const double slope = m_passive_rate * e * m_inv_passive_scale;
  const double value = (e - 1.0) * m_inv_passive_scale;
  if (exponent <= kMaxPassiveExponent) return {value, slope};
  return {value + slope * (exponent - kMaxPassiveExponent) / m_passive_rate, slope};
}

CurveValue Thelen2003Curves::calcTendonForceLength(double l_tendon) const {
  const double strain = l_tendon - 1.0;
  if (strain > m_toe_strain)  // linear region, Thelen (2003) Eq 1
    return {m_linear_stiffness * (strain - m_toe_strain) + kToeForce, m_linear_stiffness};
  if (!(strain > 0.0)) return {0.0, 0.0};
  const double e = std::exp(m_toe_rate * strain);  // toe region, Thelen (2003) Eq 1
  return {m_toe_scale * (e - 1.0), m_toe_scale * m_toe_rate * e};
}

CurveValue Thelen2003Curves::calcNormFiberVelocity(double fv, double a) const {
  const double c = 0.25 + 0.75 * a;  // Thelen (2003) Eq 6 velocity scale
  const double inv_af = 1.0 / m_p.force_velocity_shape;
  const double flen = m_p.max_lengthening_force;
  // concentric asymptote (f_V = 0): linear continuation with the slope there
  if (fv <= 0.0) {
    const double slope = c * (1.0 + inv_af);
    return {-c + slope * fv, slope};
  }
  // concentric branch, Thelen (2003) Eq 6-7
  if (fv <= 1.0) {
    const double b = 1.0 + fv * inv_af;
    return {c * (fv - 1.0) / b, c * (1.0 + inv_af) / (b * b)};
  }
  // eccentric branch up to the extrapolation threshold, then its tangent line
  const double f = fv < m_extrapolation_fv ? fv : m_extrapolation_fv;
  const double gap = flen - f;
  const double value = c * (f - 1.0) / (m_eccentric_factor * gap);
  const double slope = c * (flen - 1.0) / (m_eccentric_factor * gap * gap);
  if (fv < m_extrapolation_fv) return {value, slope};
  return {value + slope * (fv - m_extrapolation_fv), slope};
}

CurveValue Thelen2003Curves::calcForceVelocity(double v, double a) const {
  const double c = 0.25 + 0.75 * a;
  const double inv_af = 1.0 / m_p.force_velocity_shape;
  const double flen = m_p.max_lengthening_force;
  // beyond the concentric asymptote f_V would be negative: clamped at 0 (OpenSim)
  if (v <= -c) return {0.0, 0.0};
  // inverse of the concentric branch
  if (v <= 0.0) {
    const double den = c - v * inv_af;
    return {(c + v) / den, c * (1.0 + inv_af) / (den * den)};
  }
  // inverse of the eccentric branch, then of its tangent line
  const CurveValue at_threshold = calcNormFiberVelocity(m_extrapolation_fv, a);
  if (v < at_threshold.value) {
    const double den = c + v * m_eccentric_factor;
    return {(c + v * m_eccentric_factor * flen) / den,
            m_eccentric_factor * c * (flen - 1.0) / (den * den)};
  }
  return {m_extrapolation_fv + (v - at_threshold.value) / at_threshold.slope,
          1.0 / at_threshold.slope};
}

}  // namespace myospace
