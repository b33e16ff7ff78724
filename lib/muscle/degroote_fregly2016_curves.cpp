#include "muscle/degroote_fregly2016_curves.h"

#include <algorithm>
#include <cmath>

namespace myospace {

namespace {

// active force-length: three Gaussian-like terms (b1, b2, b3, b4), OpenSim's values
constexpr double kB[3][4] = {{0.8150671134243542, 1.055033428970575, 0.162384573599574, 0.063303448465465},
                             {0.433004984392647, 0.716775413397760, -0.029947116970696, 0.200356847296188},
                             {0.1, 1.0, 0.353553390593274, 0.0}};
constexpr double kPassiveShape = 4.0;  // k_PE
constexpr double kC1 = 0.2, kC2 = 1.0, kC3 = 0.2;
constexpr double kD1 = -0.3211346127989808, kD2 = -8.149, kD3 = -0.374, kD4 = 0.8825327733249912;
constexpr double kMaxSinhArgument = 100.0;
// exponent beyond which f_PE and f_T continue along their tangents (overflow guard)
constexpr double kMaxExponent = 50.0;

}  // namespace

DeGrooteFregly2016Curves::DeGrooteFregly2016Curves(const DeGrooteFreglyCurveParameters& p)
    : m_inv_width(1.0 / p.active_force_width_scale),
      m_passive_rate(kPassiveShape / p.passive_fiber_strain_at_one_norm_force),
      m_passive_offset(std::exp(kPassiveShape * (kMinNormFiberLength - 1.0) /
                                p.passive_fiber_strain_at_one_norm_force)),
      m_inv_passive_scale(1.0 / (std::exp(kPassiveShape) - m_passive_offset)),
      m_k_tendon(std::log((1.0 + kC3) / kC1) / (1.0 + p.tendon_strain_at_one_norm_force - kC2)) {}

CurveValue DeGrooteFregly2016Curves::calcActiveForceLength(double l) const {
  const double x = (l - 1.0) * m_inv_width + 1.0;
  double value = 0, slope = 0;
  for (const auto& b : kB) {
    // b1 exp(-0.5 (x - b2)^2 / (b3 + b4 x)^2), De Groote (2016) Eq S2
    const double width = b[2] + b[3] * x;
    const double d = x - b[1];
    const double g = b[0] * std::exp(-0.5 * d * d / (width * width));
    value += g;
    slope += g * (-d * (b[2] + b[1] * b[3])) / (width * width * width);
  }
  return {value, slope * m_inv_width};
}

CurveValue DeGrooteFregly2016Curves::calcPassiveForceLength(double l) const {
  // overflow guard: past exponent kMaxExponent (f ~ 1e21) continue along the tangent
  const double exponent = m_passive_rate * (l - 1.0);
  const double e = std::exp(std::min(exponent, kMaxExponent));  // Eq S3
  const CurveValue at = {(e - m_passive_offset) * m_inv_passive_scale, m_passive_rate * e * m_inv_passive_scale};
  if (exponent <= kMaxExponent) return at;
  return {at.value + at.slope * (exponent - kMaxExponent) / m_passive_rate, at.slope};
}

CurveValue DeGrooteFregly2016Curves::calcTendonForceLength(double l_tendon) const {
  if (!(l_tendon > kC2)) return {0.0, 0.0};  // slack: clamped at zero (file doc)
  const double exponent = m_k_tendon * (l_tendon - kC2);
  const double e = kC1 * std::exp(std::min(exponent, kMaxExponent));  // Eq S1
  const CurveValue at = {e - kC3, m_k_tendon * e};
  if (exponent <= kMaxExponent) return at;
  return {at.value + at.slope * (exponent - kMaxExponent) / m_k_tendon, at.slope};
}

CurveValue DeGrooteFregly2016Curves::calcForceVelocity(double v) const {
  const double w = kD2 * v + kD3;
  const double root = std::sqrt(w * w + 1.0);
  return {kD1 * std::asinh(w) + kD4, kD1 * kD2 / root};  // Eq S4, asinh(w) = ln(w + root)
}

CurveValue DeGrooteFregly2016Curves::calcForceVelocityInverse(double fv) const {
  const double z = std::max(-kMaxSinhArgument, std::min(kMaxSinhArgument, (fv - kD4) / kD1));
  const double slope = std::abs((fv - kD4) / kD1) < kMaxSinhArgument ? std::cosh(z) / (kD1 * kD2) : 0.0;
  return {(std::sinh(z) - kD3) / kD2, slope};
}

}  // namespace myospace
