#pragma once
/// @file schutte1993.h
/// Schutte (1993) muscle exactly as OpenSim 4.6 computes it
/// (OpenSim/Actuators/Schutte1993Muscle_Deprecated.cpp, computeActuation, calcTendonForce,
/// calcNonzeroPassiveForce, calcFiberVelocity; base
/// OpenSim/Simulation/Model/ActivationFiberLengthMuscle_Deprecated.cpp, calcPennation).
///
/// Normalisation (OpenSim's): lengths by l_M^o, forces by F_iso, time by time_scale T, so a
/// normalised fibre velocity v~ is v_M T / l_M^o (Musculotendon::getMaxFiberVelocity() is
/// l_M^o / T for this family). With l~ = l_M / l_M^o, L~ = l / l_M^o:
///
///   alpha = asin(sin(alpha_o) / l~), pi/2 when that is >= 1        (calcPennation)
///   l~_T = L~ - l~ cos(alpha),   e_T = (l~_T - l_T^s/l_M^o) / (l_T^s/l_M^o)
///   f_T = tendon_force_length(e_T) for e_T >= 0, else 0              (calcTendonForce)
///   f_PE = passive_force_length(l~) (or exp(8 (l~ - 1)) / exp(4))   (calcNonzeroPassiveForce)
///   f_L = max(active_force_length(l~), 0)
///   F = max(f_T / cos(alpha) - f_PE, 0), the velocity-dependent force, and with A = a f_L,
///   kv = 0.15, slope_k = 0.13, fmax = 1.4, d = damping, v~ solves     (calcFiberVelocity)
///     F < -d:      v~ = F / d
///     F < A:       v~ = (-b - sqrt(b^2 - 4c)) / 2, c = kv (F - A) / d, b = -kv (F/kv + A + d) / d
///     otherwise:   v~ = (-b + sqrt(b^2 - 4c)) / 2, c = -(slope_k kv / (d (kv + 1))) (F - A),
///                  b = -(F/d - fmax A / d - slope_k kv / (kv + 1))
///   i.e. F = A f_V(v~) + d v~ with f_V = kv (1 + v~) / (kv - v~) for v~ <= 0 and
///   f_V = (fmax v~ + s) / (v~ + s), s = slope_k kv / (kv + 1), for v~ > 0.
///   When cos(alpha) = 0 (within 2e-13): v~ = 0 if f_T = 0, else the stiff-tendon rate
///   v~ = l_dot T / l_M^o cos(alpha'), alpha' the pennation at sqrt(h^2 + w^2) / l_M^o with
///   h = L~ - l_T^s (OpenSim mixes normalised and metres here; kept) and w = l_M^o sin(alpha_o).
///   dl_M/dt = v~ l_M^o / T (m/s); the musculotendon force is F_iso f_T (N).
/// No fibre-length clamp and no minimum activation (OpenSim has neither for this class).

#include "muscle/contraction_dynamics.h"

namespace myospace {

/// OpenSim's Schutte1993Muscle_Deprecated::calcFiberVelocity constants.
struct Schutte1993Constants {
  static constexpr double kv = 0.15;       ///< shortening curvature, dimensionless
  static constexpr double slope_k = 0.13;  ///< lengthening slope factor, dimensionless
  static constexpr double fmax = 1.4;      ///< eccentric force limit, normalised
};

/// Normalised fibre velocity v~ (l_M^o / time_scale) from the velocity-dependent force F and
/// the active force A = a f_L (OpenSim calcFiberVelocity).
double calcSchutte1993NormFiberVelocity(double damping, double activation, double active_force,
                                        double velocity_dependent_force);

/// f_V(v~) that calcSchutte1993NormFiberVelocity inverts (file doc), and its slope.
CurveValue calcSchutte1993ForceVelocity(double norm_fiber_velocity);

/// The whole muscle at one instant (computeActuation). @pre muscle is Schutte1993.
ContractionInfo calcSchutte1993Contraction(const Musculotendon& muscle, double activation,
                                           double musculotendon_length, double musculotendon_speed,
                                           double fiber_length);

}  // namespace myospace

namespace myospace {

/// Fibre length and tendon force of OpenSim's Schutte1993Muscle_Deprecated::
/// computeIsometricForce (its equilibrateMuscles): the iteration on l_M, m, from l_M^o until
/// |f_T - (a f_L + f_PE) F_iso cos(alpha)| <= 0.01 N (ERROR_LIMIT) or 100 iterations, with
/// its secant step on a sign change and its stiffness-estimate step otherwise (tendon
/// stiffness at least (a f_L + f_PE) 1200 F_iso / (32 l_T^s)), the step at most l_M^o / 2,
/// and the tendon held at its slack length when the fibre would make it shorter.
/// @param activation a (as the state), @param musculotendon_length l, m.
struct Schutte1993Isometric {
  double fiber_length = 0;  ///< m
  double tendon_force = 0;  ///< N
  int iterations = 0;
};
Schutte1993Isometric calcSchutte1993IsometricForce(const Musculotendon& muscle, double activation,
                                                   double musculotendon_length);

}  // namespace myospace
