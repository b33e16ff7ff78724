#pragma once
/// @file stiff_tendon.h
/// Rigid (stiff) tendon contraction (paper Sect. 3.4.1, Eq 11-14): the tendon keeps its
/// slack length, so the fibre length follows from the path,
///   l_M cos(alpha) = l - l_T^s,  l_M sin(alpha) = h,  v_M = l_dot cos(alpha),
/// and the musculotendon force is affine in activation:
///   f_S = f_A(q, q_dot, a = 1) = F_iso f_L f_V                  (paper's saturation force)
///   K_f = f_S cos(alpha)                                         paper Eq 11
///   f_P = (F_iso f_PE + F_iso beta v~) cos(alpha)                 paper Eq 14
///   f_T = f_P + K_f a                                            paper Eq 13
///
/// Family details:
/// - Millard2012 (OpenSim Millard2012EquilibriumMuscle with ignore_tendon_compliance) and
///   DeGrooteFregly2016: the damping term beta v~ belongs to f_P. For every family f_T is
///   clamped at >= 0 as OpenSim's Millard muscle does (the fibre cannot push), so in that
///   corner Eq 13 gives a negative value that is not applied; the reported gains are the
///   unclamped f_P and K_f.
/// - Thelen2003: OpenSim has no rigid-tendon Thelen muscle. Thelen's f_V depends on
///   activation; to keep Eq 13 exact we use the a = 1 curve for f_V (exact in isometric
///   conditions, where f_V = 1 for every a). Documented deviation.
/// - The tendon "buckles" (goes slack, l - l_M cos(alpha) < l_T^s) only when the fibre is
///   held at its minimum length; then v_M = 0 and, as in OpenSim, the fibre is clamped and
///   produces no force.

#include "muscle/contraction_dynamics.h"

namespace myospace {

/// Stiff-tendon contraction at activation a, path length l and speed l_dot (paper Eq 11-14).
/// Works for every muscle regardless of its own tendon model (the controller uses the
/// stiff-tendon model for every muscle). Finite for any finite input; allocates nothing.
/// @param activation a (clamped to [a_min, 1] inside). @param musculotendon_length l, m.
/// @param musculotendon_speed l_dot, m/s (lengthening > 0).
ContractionInfo calcStiffTendonContraction(const Musculotendon& muscle, double activation,
                                           double musculotendon_length, double musculotendon_speed);

}  // namespace myospace
