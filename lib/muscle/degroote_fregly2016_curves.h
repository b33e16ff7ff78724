#pragma once
/// @file degroote_fregly2016_curves.h
/// The De Groote et al. (2016) muscle curves: smooth closed forms (every curve is C-infinity
/// on its domain), as OpenSim 4.x's DeGrooteFregly2016Muscle evaluates them.
///
/// Notation as in thelen2003_curves.h (l~, l~_T, v~ in [-1, 1] for |v_M| <= v_max):
///   f_L(l~)  = sum_i b1i exp(-0.5 (x - b2i)^2 / (b3i + b4i x)^2),
///              x = (l~ - 1) / active_force_width_scale + 1           De Groote (2016) Eq S2
///   f_PE(l~) = (exp(k_PE (l~ - 1) / e0) - o) / (exp(k_PE) - o),
///              o = exp(k_PE (0.2 - 1) / e0), k_PE = 4 (zero at l~ = 0.2)   S3 (OpenSim form)
///   f_T(l~_T)= c1 exp(k_T (l~_T - c2)) - c3, c1 = 0.2, c2 = 1, c3 = 0.2,
///              k_T = ln((1 + c3) / c1) / (1 + e0_T - c2)              S1 (OpenSim form)
///   f_V(v~)  = d1 ln(d2 v~ + d3 + sqrt((d2 v~ + d3)^2 + 1)) + d4         S4
///   f_V^-1   = (sinh((f_V - d4) / d1) - d3) / d2
/// Constants are OpenSim's (b11, d1 and d4 adjusted there so that f_L(1) = 1,
/// f_V(-1) = 0 and f_V(0) = 1).
///
/// References:
/// - De Groote F, Kinney AL, Rao AV, Fregly BJ (2016) Evaluation of direct collocation
///   optimal control problem formulations for solving the muscle redundancy problem. Ann
///   Biomed Eng 44(10):2922-2936. doi:10.1007/s10439-016-1591-9
/// - OpenSim 4.x OpenSim/Actuators/DeGrooteFregly2016Muscle.h (read; code written here).
/// Deviations: f_T is clamped at 0 for a slack tendon (l~_T < 1; OpenSim lets it reach
/// -0.2, a pushing tendon); the argument of sinh in f_V^-1 is limited to +-100 so the
/// inverse stays finite for any multiplier; f_PE and f_T continue along their tangents once
/// their exponent exceeds 50 (forces ~1e21 F_iso, far beyond any physical stretch).

#include "muscle/curve_value.h"
#include "muscle/muscle_parameters.h"

namespace myospace {

/// The De Groote-Fregly (2016) curve set of one muscle.
class DeGrooteFregly2016Curves {
 public:
  /// Normalised fibre length at which f_PE = 0 and below which the curves are not defined.
  static constexpr double kMinNormFiberLength = 0.2;

  explicit DeGrooteFregly2016Curves(const DeGrooteFreglyCurveParameters& parameters);

  CurveValue calcActiveForceLength(double norm_fiber_length) const;
  CurveValue calcPassiveForceLength(double norm_fiber_length) const;
  CurveValue calcTendonForceLength(double norm_tendon_length) const;
  /// f_V(v~) and df_V/dv~ (increasing, defined for every v~).
  CurveValue calcForceVelocity(double norm_fiber_velocity) const;
  /// v~ = f_V^-1(f_V) and dv~/df_V.
  CurveValue calcForceVelocityInverse(double force_velocity_multiplier) const;
  double getTendonStiffnessExponent() const { return m_k_tendon; }  ///< k_T

 private:
  double m_inv_width, m_passive_rate, m_passive_offset, m_inv_passive_scale, m_k_tendon;
};

}  // namespace myospace
