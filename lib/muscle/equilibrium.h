#pragma once
/// @file equilibrium.h
/// Fibre-tendon equilibrium initialisation: the fibre length l_M at which the fibre force
/// along the tendon balances the tendon force, given activation a and path length l.
///
/// Velocity (as OpenSim's Model::equilibrateMuscles, the default): static equilibrium. The
/// path speed is taken as zero and the fibre does not move: f_V = 1, no damping force,
///   (a f_L(l~) + f_PE(l~)) cos(alpha) = f_T((l - l_M cos(alpha)) / l_T^s).
/// EquilibriumVelocity::StiffnessShared instead lets l_dot split between tendon and fibre in
/// proportion to their compliances (OpenSim's velocity-sharing heuristic used when a
/// non-static solution is requested): v_T = k_M / (k_M + k_T) l_dot with k_M the fibre
/// stiffness along the tendon and k_T the tendon stiffness, and evaluates f_V and the
/// damping at the resulting fibre velocity.
///
/// Solve: a bracketed Brent iteration on the force residual over
/// [minimum fibre length, fibre length at which the tendon is slack]; if the tendon is
/// slack even at the minimum fibre length, or the fibre outpulls the tendon everywhere,
/// the fibre sits at its lower bound (flagged, as OpenSim's Warning_FiberAtLowerBound).
/// Rigid-tendon muscles need no solve: l_M follows from l.

#include "muscle/musculotendon.h"

namespace myospace {

/// How the path speed enters the equilibrium (see file doc).
enum class EquilibriumVelocity {
  Static,           ///< zero velocity, f_V = 1 (OpenSim equilibrateMuscles)
  StiffnessShared,  ///< l_dot split by the tendon/fibre stiffness ratio
};

/// Result of an equilibrium solve.
struct EquilibriumResult {
  double fiber_length = 0;    ///< l_M, m
  double tendon_force = 0;    ///< f_T at that l_M, N
  double fiber_velocity = 0;  ///< v_M assumed, m/s (0 for Static)
  bool at_lower_bound = false;  ///< fibre at its minimum length (no interior balance)
  int iterations = 0;         ///< residual evaluations of the root solve
};

/// Equilibrium fibre length for activation a (clamped to [a_min, 1]) and path length l, m.
/// @param musculotendon_speed l_dot, m/s; used only with StiffnessShared.
/// @throws SimulationError (naming the muscle and the values) for non-finite input or
///         if the root solve does not converge.
EquilibriumResult calcEquilibriumFiberLength(const Musculotendon& muscle, double activation,
                                             double musculotendon_length,
                                             double musculotendon_speed = 0.0,
                                             EquilibriumVelocity velocity = EquilibriumVelocity::Static);

}  // namespace myospace
