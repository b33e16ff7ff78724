#pragma once
/// @file self_motion.h
/// The self-motion manifold of a station position task and the minimum of a posture
/// potential along it (De Sapio et al. 2005, Fig 5 and 7): with the station held at a
/// target, a redundant arm keeps nu - m degrees of freedom; for a planar 3-coordinate arm
/// and a 2-D hand task that is a curve, parameterised here by one coordinate.

#include <vector>

#include "common/math.h"
#include "control/posture.h"
#include "skeleton/skeleton.h"

namespace myospace::validate {

/// Postures along the manifold, ascending in the swept coordinate, and the potential's
/// minimum on it.
struct SelfMotionManifold {
  std::vector<VectorX> postures;   ///< q at each step (size nq), station at the target
  std::vector<double> potentials;  ///< U_p(q) at each posture (the potential's unit)
  VectorX minimum_q;               ///< the refined minimum (golden section around the best step)
  double minimum_potential = 0;
};

/// Where to trace: the station, its target (m, ground x and y), the coordinate that
/// parameterises the curve and the step (rad). The other coordinates (exactly 2) are
/// solved by Newton so the station's x and y equal the target.
struct SelfMotionSpec {
  int body = -1;                   ///< the station's body index in the skeleton
  Vec3 point = Vec3::Zero();       ///< the station, m in `body`
  double target_x = 0, target_y = 0;
  int coordinate = 0;              ///< model coordinate swept (a rotational one, q index = u index)
  double step = 0.05 * kPi / 180;  ///< rad
};

/// Traces the branch of the manifold through `start` (a posture with the station within a
/// few mm of the target) in both directions until a coordinate leaves its range or the
/// Newton solve fails (a singular, fully stretched arm), evaluating `potential` at every
/// posture, and refines the minimum to ~1e-7 rad. The skeleton's working state is
/// changed. @throws SimulationError if `start` cannot be projected onto the manifold.
/// @pre the skeleton has nq == nu == 3 (a planar 3-coordinate arm).
SelfMotionManifold traceSelfMotionManifold(Skeleton& skeleton, const SelfMotionSpec& spec, const VectorX& start,
                                           const PosturePotential& potential);

}  // namespace myospace::validate
