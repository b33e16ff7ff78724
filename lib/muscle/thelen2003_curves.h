#pragma once
/// @file thelen2003_curves.h
/// The Thelen (2003) muscle curves in closed form, as OpenSim 4.x's Thelen2003Muscle.
///
/// Notation (all dimensionless): l~ = l_M / l_M^o normalised fibre length; l~_T = l_T / l_T^s
/// normalised tendon length; v~ = v_M / (v_max l_M^o) normalised fibre velocity,
/// lengthening positive; f_V the force-velocity multiplier F_active / (a f_L F_iso).
///   f_L(l~)  = exp(-(l~ - 1)^2 / gamma)                                  Thelen (2003) Eq 3
///   f_PE(l~) = (exp(k_PE (l~ - 1) / e0_M) - 1) / (exp(k_PE) - 1), l~ > 1    Thelen (2003) Eq 2
///   f_T(e)   = F_toe / (exp(k_toe) - 1) (exp(k_toe e / e_toe) - 1), 0 < e <= e_toe
///            = k_lin (e - e_toe) + F_toe,                           e > e_toe  Thelen Eq 1
///     with e = l~_T - 1, k_toe = 3, F_toe = 0.33, e_toe = 99 e0_T e^3 / (166 e^3 - 67),
///     k_lin = 0.67 / (e0_T - e_toe) (OpenSim's exact values of Thelen's 0.609 e0_T, 1.712/e0_T).
///   v~(f_V)  = (0.25 + 0.75 a) (f_V - 1) / b,                           Thelen (2003) Eq 6
///     b = 1 + f_V / A_f for f_V <= 1, b = (2 + 2/A_f)(F_len - f_V)/(F_len - 1) otherwise
///     (Eq 7 divided by a f_L, which cancels), continued linearly (OpenSim) for f_V <= 0 and
///     for f_V >= fv_linear_extrap_threshold * F_len.
///
/// References:
/// - Thelen DG (2003) Adjustment of muscle mechanics model parameters to simulate dynamic
///   contractions in older adults. J Biomech Eng 125(1):70-77. doi:10.1115/1.1531112
/// - OpenSim 4.x OpenSim/Actuators/Thelen2003Muscle.cpp (calcfse, calcfal, calcfpe,
///   calcdlceN, calcfvInv; read, code written here).
/// Deviations: f_PE continues along its tangent once its exponent exceeds 100 (f_PE ~ 1e43,
/// far beyond any physical stretch), so that it never overflows. The force-velocity multiplier from v~ (OpenSim's calcfvInv, a Newton solve)
/// is computed here in closed form by inverting each branch of Eq 6; same function.

#include "muscle/curve_value.h"
#include "muscle/muscle_parameters.h"

namespace myospace {

/// The Thelen (2003) curve set of one muscle, with its constants precomputed.
class Thelen2003Curves {
 public:
  /// @pre parameters validated (positive shapes, F_len > 1, 1/F_len < threshold < 1).
  explicit Thelen2003Curves(const ThelenCurveParameters& parameters);

  /// f_L and df_L/dl~ at normalised fibre length l~ (Thelen Eq 3).
  CurveValue calcActiveForceLength(double norm_fiber_length) const;
  /// f_PE and df_PE/dl~ (Thelen Eq 2; zero for l~ <= 1).
  CurveValue calcPassiveForceLength(double norm_fiber_length) const;
  /// f_T and df_T/dl~_T at normalised tendon length (Thelen Eq 1; zero for l~_T <= 1).
  CurveValue calcTendonForceLength(double norm_tendon_length) const;
  /// v~ and dv~/df_V from the force-velocity multiplier f_V at activation a (Eq 6-7 with
  /// OpenSim's linear extrapolation), any finite f_V.
  CurveValue calcNormFiberVelocity(double force_velocity_multiplier, double activation) const;
  /// f_V and df_V/dv~ from v~ at activation a: the inverse of calcNormFiberVelocity,
  /// clamped at f_V >= 0 like OpenSim's calcfvInv (slope 0 there).
  CurveValue calcForceVelocity(double norm_fiber_velocity, double activation) const;

  double getToeStrain() const { return m_toe_strain; }          ///< e_toe
  double getLinearStiffness() const { return m_linear_stiffness; }  ///< k_lin

 private:
  ThelenCurveParameters m_p;
  double m_inv_width;            // 1 / gamma
  double m_passive_rate;         // k_PE / e0_M
  double m_inv_passive_scale;    // 1 / (exp(k_PE) - 1)
  double m_toe_strain;           // e_toe
  double m_linear_stiffness;     // k_lin
  double m_toe_scale;            // F_toe / (exp(k_toe) - 1)
  double m_toe_rate;             // k_toe / e_toe
  double m_eccentric_factor;     // (2 + 2/A_f) / (F_len - 1)
  double m_extrapolation_fv;     // threshold * F_len
};

}  // namespace myospace
