#pragma once
/// @file fixed_width_pennation.h
/// Constant-width (constant-thickness) pennation: the fibre of length l_M at pennation
/// angle alpha keeps the height h = l_M^o sin(alpha_o) of its parallelogram, so
///   sin(alpha) = h / l_M,   l = l_M cos(alpha) + l_T                      (paper Eq 6)
/// and, differentiating with h constant, v_M = (l_dot - l_T_dot) cos(alpha).
///
/// The fibre may not become shorter than the length at which alpha reaches the maximum
/// pennation angle (OpenSim MuscleFixedWidthPennationModel). Below that length the angle
/// is held at its maximum, so cos(alpha) >= cos(alpha_max) > 0 and nothing divides by 0.
///
/// Reference: OpenSim 4.x OpenSim/Actuators/MuscleFixedWidthPennationModel.cpp.
/// The caller may add a floor to the minimum length (Millard, De Groote: their curves' lower
/// domain end). With floor 0 (Thelen, as OpenSim) an unpennated fibre's minimum is
/// h / sin(alpha_max) = 0.

namespace myospace {

/// Pennation angle with its sine and cosine.
struct Pennation {
  double angle = 0.0;  ///< alpha, rad, in [0, alpha_max]
  double sin = 0.0;    ///< sin(alpha)
  double cos = 1.0;    ///< cos(alpha), >= cos(alpha_max) > 0
};

/// Fixed-width pennation geometry of one muscle.
class FixedWidthPennation {
 public:
  /// @param optimal_fiber_length l_M^o, m, > 0.
  /// @param pennation_at_optimal alpha_o, rad, in [0, pi/2).
  /// @param max_pennation_angle alpha_max, rad, in (alpha_o, pi/2).
  /// @param minimum_fiber_length_floor a lower bound of the minimum fibre length, m, >= 0.
  FixedWidthPennation(double optimal_fiber_length, double pennation_at_optimal,
                      double max_pennation_angle, double minimum_fiber_length_floor);

  /// h = l_M^o sin(alpha_o), m.
  double getHeight() const { return m_height; }
  /// Shortest admissible fibre, m: max(h / sin(alpha_max), floor).
  double getMinimumFiberLength() const { return m_min_length; }
  /// Its projection on the tendon line, m.
  double getMinimumFiberLengthAlongTendon() const { return m_min_length_along_tendon; }
  /// max(l_M, minimum fibre length), m.
  double clampFiberLength(double fiber_length) const {
    return fiber_length > m_min_length ? fiber_length : m_min_length;
  }
  /// Pennation at fibre length l_M (held at alpha_max for l_M at or below the minimum).
  Pennation calcPennation(double fiber_length) const;
  /// Fibre length whose projection on the tendon line is l - l_T (stiff tendon: l_T = l_T^s);
  /// the minimum fibre length if that projection is shorter than its minimum.
  double calcFiberLength(double musculotendon_length, double tendon_length) const;
  /// d(alpha)/d(l_M), rad/m, at fibre length l_M (0 when the angle is held at its maximum).
  double calcPennationSlope(double fiber_length, const Pennation& pennation) const;

 private:
  double m_height, m_max_angle, m_sin_max, m_cos_max, m_min_length, m_min_length_along_tendon;
};

}  // namespace myospace
