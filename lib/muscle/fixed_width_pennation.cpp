#include "muscle/fixed_width_pennation.h"

#include <algorithm>
#include <cmath>

namespace myospace {

FixedWidthPennation::FixedWidthPennation(double optimal_fiber_length, double pennation_at_optimal,
                                         double max_pennation_angle,
                                         double minimum_fiber_length_floor)
    : m_height(optimal_fiber_length * std::sin(pennation_at_optimal)),
      m_max_angle(max_pennation_angle),
      m_sin_max(std::sin(max_pennation_angle)),
      m_cos_max(std::cos(max_pennation_angle)) {
  m_min_length = std::max(m_height / m_sin_max, minimum_fiber_length_floor);
  // (an unpennated fibre without a floor has minimum length 0: no angle to evaluate there)
  const double sin_at_min = m_min_length > 0 ? std::min(m_height / m_min_length, m_sin_max) : 0.0;
  m_min_length_along_tendon = m_min_length * std::sqrt(1.0 - sin_at_min * sin_at_min);
}

Pennation FixedWidthPennation::calcPennation(double fiber_length) const {
  if (m_height == 0.0) return {0.0, 0.0, 1.0};
  // sin(alpha) = h / l_M, held at the maximum angle for short fibres
  if (!(fiber_length > m_height)) return {m_max_angle, m_sin_max, m_cos_max};
  const double s = m_height / fiber_length;
  if (s >= m_sin_max) return {m_max_angle, m_sin_max, m_cos_max};
  return {std::asin(s), s, std::sqrt((1.0 - s) * (1.0 + s))};
}

double FixedWidthPennation::calcFiberLength(double musculotendon_length, double tendon_length) const {
  const double along_tendon = musculotendon_length - tendon_length;
  if (along_tendon < m_min_length_along_tendon) return m_min_length;
  return std::sqrt(m_height * m_height + along_tendon * along_tendon);
}

double FixedWidthPennation::calcPennationSlope(double fiber_length, const Pennation& p) const {
  if (m_height == 0.0 || p.sin >= m_sin_max) return 0.0;
  // alpha = asin(h / l_M): d(alpha)/d(l_M) = -tan(alpha) / l_M
  return -p.sin / (p.cos * fiber_length);
}

}  // namespace myospace
