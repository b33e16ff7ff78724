#pragma once
/// @file skeleton_impl.h
/// Private to lib/skeleton: the pimpl of Skeleton (the Simbody system, the working state,
/// the coordinate map and allocation-free scratch space).

#include <Simbody.h>

#include <memory>
#include <vector>

#include "common/error.h"
#include "skeleton/skeleton.h"

namespace myospace {

/// Where a model coordinate lives in Simbody's q and u.
struct CoordinateSlot {
  int joint = -1;                  ///< model joint index
  int index_in_joint = -1;         ///< index within Joint::coordinates
  SimTK::MobilizedBodyIndex mobod;
  int mobilizer_q = -1;            ///< q index within the mobilizer (-1: quaternion rotation)
  int mobilizer_u = -1;            ///< u index within the mobilizer
  int q_index = -1;                ///< in the system q (-1: quaternion rotation)
  int u_index = -1;                ///< in the system u
  int quaternion_q_index = -1;     ///< ball/free rotations: first q of the quaternion
  int rotation_axis = -1;          ///< ball/free rotations: 0, 1, 2 = x, y, z of F
};

/// The Simbody system of a Model: built once (skeleton_build.cpp) and never changed
/// afterwards, so that every Skeleton made from it (Skeleton::newWorkspace()) shares it,
/// each with a working state of its own (Simbody's System and State; Pinocchio's Model
/// and Data). Nothing here is written after construction.
struct SkeletonSystem {
  SkeletonSystem(const Model& model, const std::vector<CoordinatePrescription>& prescriptions);
  SkeletonSystem(const SkeletonSystem&) = delete;
  SkeletonSystem& operator=(const SkeletonSystem&) = delete;

  // construction steps (skeleton_build.cpp), in this order
  void addMobilizers();
  SimTK::MobilizedBodyIndex addMobilizer(const Joint& joint, SimTK::MobilizedBodyIndex parent,
                                         const Body& body);
  void addCoordinateSlots();
  void addConstraints();
  void addForceElements();  // passive_forces.cpp: the model's <forces> as Simbody forces
  void addPrescriptions(const std::vector<CoordinatePrescription>& prescriptions);
  void realizeAndIndex();
  void computeDefaults();
  void carryRefusedInertias();
  void setUpMass();

  Model model;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::DiscreteForces applied_forces;
  /// Hunt-Crossley contact (passive_forces.cpp): the handle Simbody's HuntCrossleyForce
  /// keeps a reference to, so it lives as long as the system; null without contact.
  std::unique_ptr<SimTK::GeneralContactSubsystem> contacts;
  /// Handles of the passive force elements other than contact (limits, springs, bushings,
  /// expression laws),
  /// for Skeleton::calcPassiveElementLoad().
  std::vector<SimTK::Force> passive_elements;

  std::vector<SimTK::MobilizedBodyIndex> body_mobods;  ///< model body index -> mobod
  /// Bodies whose inertia Simbody refuses (allow_nonphysical_inertia on a rigid joint), by
  /// model body index: built with the fallback sphere, then carryRefusedInertias().
  std::vector<int> carried_bodies;
  std::vector<CoordinateSlot> coordinates;             ///< model coordinate order
  std::vector<SimTK::Constraint> constraints;          ///< all position-level constraints
  int num_q = 0, num_u = 0, num_constraint_equations = 0;
  VectorX default_q, default_u;

  // bodies with mass: mobod, mass (kg), mass centre (m, in the body frame)
  SimTK::Array_<SimTK::MobilizedBodyIndex> mass_bodies;
  SimTK::Array_<SimTK::Vec3> mass_centers;
  std::vector<double> body_masses;
  double total_mass = 0;

  /// The system's default state, realized to Stage::Instance: each workspace starts from a copy.
  SimTK::State state;
};

/// A Skeleton: the shared system and this skeleton's own working state and scratch.
struct Skeleton::Impl {
  explicit Impl(std::shared_ptr<const SkeletonSystem> system);

  /// The mobilized body of a model body (0 = ground).
  const SimTK::MobilizedBody& mobilizedBody(int body) const {
    MYO_DEMAND(body >= 0 && body < static_cast<int>(body_mobods.size()),
               "body index out of range");
    return matter.getMobilizedBody(body_mobods[body]);
  }

  std::shared_ptr<const SkeletonSystem> shared;
  // the shared system's parts, read-only (the names the queries use)
  const Model& model;
  const SimTK::MultibodySystem& system;
  const SimTK::SimbodyMatterSubsystem& matter;
  const SimTK::Force::DiscreteForces& applied_forces;
  const std::vector<SimTK::Force>& passive_elements;
  const std::vector<SimTK::MobilizedBodyIndex>& body_mobods;
  const std::vector<CoordinateSlot>& coordinates;
  const int num_q, num_u, num_constraint_equations;
  const VectorX& default_q;
  const VectorX& default_u;
  const SimTK::Array_<SimTK::MobilizedBodyIndex>& mass_bodies;
  const SimTK::Array_<SimTK::Vec3>& mass_centers;
  const std::vector<double>& body_masses;
  const double total_mass;

  // the working state; its q and u mirrored in Eigen for q() and u()
  mutable SimTK::State state;
  VectorX q, u;

  // scratch, sized once so that repeated queries do not allocate
  mutable SimTK::Vector mobility_scratch, u_scratch;
  SimTK::Vector zero_u;
  SimTK::Vector_<SimTK::SpatialVec> zero_body_forces;
  mutable SimTK::Vector_<SimTK::SpatialVec> body_scratch;
  mutable SimTK::Matrix matrix_scratch;
  mutable SimTK::Vector_<SimTK::Vec3> mass_center_bias, one_vec3;
  mutable SimTK::Vector_<SimTK::SpatialVec> one_spatial;
  mutable SimTK::Array_<SimTK::MobilizedBodyIndex> one_body;
  mutable SimTK::Array_<SimTK::Vec3> one_station;

  /// Realizes the working state to `stage` (a no-op when it already is) and returns it.
  const SimTK::State& realize(SimTK::Stage stage) const {
    if (state.getSystemStage() < stage) system.realize(state, stage);
    return state;
  }

  /// body_scratch = the point forces as spatial forces at the body origins, in ground.
  /// @pre Stage::Position.
  void accumulatePointForces(const std::vector<PointForce>& forces) const {
    body_scratch.setToZero();
    for (const PointForce& force : forces) {
      const SimTK::MobilizedBody& mobod = mobilizedBody(force.body);
      const SimTK::Vec3 f(force.force_in_ground[0], force.force_in_ground[1],
                          force.force_in_ground[2]);
      const SimTK::Vec3 p_B(force.point_in_body[0], force.point_in_body[1],
                            force.point_in_body[2]);
      const SimTK::Vec3 r_G = mobod.getBodyRotation(state) * p_B;
      body_scratch[mobod.getMobilizedBodyIndex()] += SimTK::SpatialVec(r_G % f, f);
    }
  }

  /// Copies a u-sized Simbody vector into an Eigen vector (resized only when needed).
  void copyU(const SimTK::Vector& from, VectorX& to) const {
    to.resize(num_u);
    for (int i = 0; i < num_u; ++i) to[i] = from[i];
  }
};

/// The InputError of a mass matrix that is singular at the default pose: at the first
/// body responsible (else the first coordinate), with the singularity's description
/// (mass_matrix_check.cpp).
InputError massMatrixInputError(const Model& model, const MassMatrixSingularity& singularity);

}  // namespace myospace
