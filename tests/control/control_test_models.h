#pragma once
// Test helper: small models built in code for the control tests.

#include <random>

#include "model/model.h"
#include "skeleton/skeleton.h"

namespace myospace::test {

/// Planar chain of `links` pin joints about z in the x-y plane (gravity -y): link i has
/// length 0.5 - 0.05 i m, mass 3 - 0.5 i kg, centre of mass at mid-length, and a
/// station "tip" at the end of the last link, "mid" at the end of the first.
Model buildControlPlanarChain(int links);

/// A spatial arm: ground -ball-> upper arm -pin-> forearm -universal-> hand (6 u, 7 q),
/// with a station "hand_tip" on the hand. Gravity -y.
Model buildControlSpatialArm();

/// A random state near the defaults (quaternions normalised), speeds in [-1, 1].
void setRandomState(Skeleton& skeleton, std::mt19937& rng);

}  // namespace myospace::test
