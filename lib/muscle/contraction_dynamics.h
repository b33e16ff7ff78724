#pragma once
/// @file contraction_dynamics.h
/// Elastic-tendon contraction dynamics: from activation a, musculotendon length l and
/// lengthening speed l_dot, and the fibre-length state l_M, everything the muscle does,
/// including the state derivative dl_M/dt (paper Eq 6-8, 10).
///
///   l = l_M cos(alpha) + l_T,   sin(alpha) = h / l_M                    paper Eq 6
///   f_T = F_iso f_T(l_T / l_T^s) = (f_A + f_P) cos(alpha)                   paper Eq 7
///   dl_M/dt = v_M solves Eq 7 for the fibre velocity                        paper Eq 8
/// How v_M is found for each family is documented in musculotendon.h; the family's
/// MuscleCurves::solveNormFiberVelocity finds it (muscle_family.h), and a family may compute
/// the whole contraction itself (MuscleCurves::calcOwnElasticTendonContraction: Schutte1993).
///
/// Fibre-length clamp (as OpenSim): l_M below the minimum fibre length is evaluated at the
/// minimum; if the fibre is there and would shorten, dl_M/dt = 0, f_V = 1 and the fibre
/// forces are zero (the tendon force still follows the tendon length). The clamp does not
/// change the state; it makes the right-hand side finite everywhere.
///
/// Sign conventions: forces >= 0 in tension (fibre damping force may be negative);
/// velocities > 0 lengthening.

#include "muscle/musculotendon.h"

namespace myospace {

/// Everything computed for one muscle at one instant. Units: m, m/s, N, rad.
struct ContractionInfo {
  double activation = 0;             ///< clamp(a, a_min, 1), the activation producing force
  double fiber_length = 0;           ///< l_M after the minimum-length clamp, m
  double norm_fiber_length = 0;      ///< l_M / l_M^o
  double fiber_velocity = 0;         ///< v_M = dl_M/dt, m/s (lengthening > 0)
  double norm_fiber_velocity = 0;    ///< v_M / (v_max l_M^o)
  double pennation_angle = 0;        ///< alpha, rad
  double cos_pennation = 1;          ///< cos(alpha)
  double tendon_length = 0;          ///< l_T = l - l_M cos(alpha), m
  double tendon_strain = 0;          ///< l_T / l_T^s - 1
  double tendon_velocity = 0;        ///< dl_T/dt = l_dot - v_M / cos(alpha), m/s
  double active_force_length = 0;    ///< f_L(l~)
  double passive_force_length = 0;   ///< f_PE(l~)
  double force_velocity = 1;         ///< f_V
  double active_fiber_force = 0;     ///< f_A = a F_iso f_L f_V, N
  double passive_fiber_force = 0;    ///< F_iso f_PE, N (elastic part of the passive element)
  double damping_force = 0;          ///< F_iso beta v~, N (Millard damping; 0 otherwise)
  double fiber_force = 0;            ///< active + passive + damping, N
  double fiber_force_along_tendon = 0;  ///< fiber_force cos(alpha), N
  double tendon_force = 0;           ///< f_T, N: the musculotendon force on the skeleton
  double norm_tendon_force = 0;      ///< f_T / F_iso
  /// f_S = F_iso f_L f_V at a = 1 (paper's saturation force), N.
  double saturation_force = 0;
  /// K_f = f_S cos(alpha) (paper Eq 11), N per unit activation.
  double force_activation_gain = 0;
  /// f_P = (passive + damping force) cos(alpha) (paper Eq 14), N.
  double passive_force_along_tendon = 0;
  /// True when the fibre sits at its minimum length and would shorten (see file doc).
  bool fiber_clamped = false;
};

/// Elastic-tendon contraction (paper Eq 6-8): state derivative dl_M/dt and forces.
/// @param activation a (clamped to [a_min, 1] inside), dimensionless.
/// @param musculotendon_length l, m.
/// @param musculotendon_speed l_dot, m/s (lengthening > 0).
/// @param fiber_length the state l_M, m (any finite value; see the clamp in the file doc).
/// Finite output for any finite input; allocates nothing.
ContractionInfo calcElasticTendonContraction(const Musculotendon& muscle, double activation,
                                             double musculotendon_length,
                                             double musculotendon_speed, double fiber_length);

/// Millard damped fibre velocity: solves a_fL f_V(v~) + beta v~ = target for v~ (Millard
/// 2013 Eq 8 divided by F_iso cos(alpha)), directly in each Bezier segment's parameter so no
/// curve inversion is needed. target = f_T / cos(alpha) - f_PE.
/// @param active_force_length_scale a f_L >= 0. @param damping beta > 0.
DampedVelocity solveDampedNormFiberVelocity(const QuinticBezierCurve& force_velocity,
                                        double active_force_length_scale, double damping,
                                        double target);

}  // namespace myospace
