#pragma once
/// @file muscle_torques.h
/// Generalized forces of the muscles from the muscle Jacobian L(q) (muscle_path.h):
/// joint torques Gamma = -L^T f_T (Eq 3), the torque-activation gain K_Gamma = -L^T K_f
/// (Eq 15), passive torques Gamma_P = -L^T f_P (Eq 17), and the muscle-induced torque
/// bounds Gamma_B that the joint-level effort measure of Eq 32 divides by.
///
/// The forces are inputs (vectors over muscles, Model::muscles() order), so this file
/// does not depend on how lib/muscle computes them. Units: f_T, f_P, K_f in N (tension
/// positive: a muscle only pulls); L in m/rad or m/m (muscle_path.h); torques in N m
/// (rotational u) or N (translational u), positive when they accelerate the coordinate
/// positively. All functions write into caller-sized outputs and allocate nothing when
/// the outputs already have the right size.
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion: a methodology and framework for implementation. The Visual
/// Computer 21(5):289-302. doi:10.1007/s00371-005-0284-4. Deviation: the paper does not
/// define Gamma_B beyond "the upper or lower muscle induced torque boundary about a
/// joint"; calcMuscleTorqueBounds() states our definition.

#include "common/math.h"

namespace myospace {

/// Gamma = -L^T f_T (Eq 3): the generalized forces of tendon forces `tendon_forces` (N,
/// size r) through muscle Jacobian `muscle_jacobian` (r x nu). `torques` gets size nu.
void calcMuscleTorques(const MatrixX& muscle_jacobian, const VectorX& tendon_forces,
                       VectorX& torques);

/// Gamma_P = -L^T f_P (Eq 17), with f_P (N, size r) the passive muscle forces along the
/// tendon (Eq 14: f_P cos alpha). Same operation as calcMuscleTorques().
void calcPassiveTorques(const MatrixX& muscle_jacobian, const VectorX& passive_forces,
                        VectorX& passive_torques);

/// K_Gamma = -L^T K_f (Eq 15), nu x r, with K_f = diag(`force_activation_gains`) (Eq 12:
/// f_S cos alpha, N per unit activation, size r) from the stiff-tendon model.
void calcTorqueActivationGain(const MatrixX& muscle_jacobian, const VectorX& force_activation_gains,
                              MatrixX& torque_activation_gain);

/// Muscle-induced torque bounds per generalized speed (N m or N).
struct MuscleTorqueBounds {
  VectorX lower;  ///< nu: least torque the muscles can produce about each coordinate.
  VectorX upper;  ///< nu: greatest torque.
};

/// Gamma_B for Eq 32: with Gamma = Gamma_P + K_Gamma a (Eq 16) and each activation
/// a_i in [a_min_i, 1] chosen independently for each coordinate j (the decoupled,
/// joint-level projection that Eq 32 makes; Eq 33 is the coupled alternative),
///   upper_j = Gamma_P_j + sum_i max(K_Gamma_ji a_min_i, K_Gamma_ji),
///   lower_j = Gamma_P_j + sum_i min(K_Gamma_ji a_min_i, K_Gamma_ji).
/// So lower_j <= Gamma_P_j + K_Gamma a <= upper_j for every admissible a, and both bounds
/// are attained. @pre K_Gamma is nu x r, passive_torques has nu and minimum_activations
/// r entries (each in [0, 1)).
void calcMuscleTorqueBounds(const MatrixX& torque_activation_gain, const VectorX& passive_torques,
                            const VectorX& minimum_activations, MuscleTorqueBounds& bounds);

}  // namespace myospace
