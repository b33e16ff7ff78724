#pragma once
/// @file skeleton_simbody.h
/// The Simbody objects behind a Skeleton, for code that must talk to Simbody directly:
/// lib/sim (what it needs of the Simbody state) and tests that integrate with Simbody's
/// own integrators as an independent reference. Not part of the Simbody-free public API;
/// include it only from .cpp files.

#include <Simbody.h>

#include "skeleton/skeleton.h"

namespace myospace {

/// Read access to a Skeleton's Simbody system and working state.
class SkeletonSimbodyAccess {
 public:
  static const SimTK::MultibodySystem& getSystem(const Skeleton& skeleton);
  static const SimTK::SimbodyMatterSubsystem& getMatter(const Skeleton& skeleton);
  /// The working state (its q and u are Skeleton::q() and u(); the applied forces of the
  /// last calcAccelerations() call are stored in it, in a Force::DiscreteForces element).
  /// Realized to whatever stage the last query needed.
  static const SimTK::State& getState(const Skeleton& skeleton);
  /// The force element that carries calcAccelerations()' applied forces.
  static const SimTK::Force::DiscreteForces& getAppliedForces(const Skeleton& skeleton);
  /// Simbody's mobilized body of a model body (0 = ground, i+1 = Model::bodies()[i]).
  static SimTK::MobilizedBodyIndex getMobilizedBodyIndex(const Skeleton& skeleton, int body);
};

}  // namespace myospace
