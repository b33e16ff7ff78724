#pragma once
/// @file skeleton.h
/// The rigid multibody skeleton of a Model, built in Simbody, and the quantities that
/// operational-space control and muscle paths need. Simbody types stay behind the pimpl:
/// this header exposes only Eigen and myospace types.
///
/// Generalized coordinates. Simbody's q (positions) and u (speeds) can differ in size:
/// a ball joint has 4 q (a unit quaternion, scalar first, of the child joint frame M in
/// the parent joint frame F) and 3 u (angular velocity of M in F, expressed in F), and so
/// has an ellipsoid joint (its translation follows from the rotation); a free
/// joint has 7 q (quaternion, then the translation of M's origin in F) and 6 u (angular
/// velocity as for ball, then the linear velocity of M's origin in F, expressed in F).
/// Every other joint's coordinates are scalar and have q_dot = u. Everything here that is
/// "per generalized coordinate" (A, b, g, Jacobians, torques) is in u space (size nu).
/// The map from model coordinate names to q and u indices is explicit:
/// coordinateQIndex(), coordinateUIndex().
///
/// Signs: generalized forces tau are applied forces (positive tau accelerates the
/// coordinate positively). The equations of motion are A(q) u_dot + b(q,u) + g(q) = tau
/// (+ constraint forces), Eq 1 of the paper, with g the generalized gravity *load*
/// (so that g = -J^T m*gravity).
///
/// Passive force elements (Model::data().forces: coordinate limits, coordinate springs,
/// point springs, bushings, coordinate and point expressions, Hunt-Crossley and smooth
/// contact) are Simbody force elements of the
/// system, as OpenSim adds them: calcAccelerations() includes them, calcEnergy() their
/// potential energy; b(q,u) and g(q) do not (they are muscle-free, force-free terms).
///
/// Constraints: coordinate couplers (dependent - f(independent) = 0), welds (6 equations),
/// points (3), points on lines (2), constant distances (1) and locks: a locked scalar coordinate is held at its default value (1
/// equation, Simbody PrescribedMotion, as OpenSim locks); a locked ball, ellipsoid or free rotation,
/// all three coordinates together, keeps its default orientation (3 equations). A
/// coordinate's `clamped` range is not enforced by the dynamics (as in OpenSim, where it
/// limits what a user or an assembly sets): it is information for the caller.
///
/// Custom joints follow OpenSim's CustomJoint (rotation1..3 body-fixed, translations in
/// F), with exact bias terms for any assignment of coordinates to axes (see
/// spatial_transform_mobilizer.h).
///
/// Evaluation is lazy: each query realizes the working state to the Simbody stage it
/// needs (Position: poses, A, g, Jacobians, constraint errors; Velocity: b, velocities,
/// bias accelerations, q_dot; Dynamics: energy; Acceleration: calcAccelerations) and
/// later queries at the same state reuse it; setState() invalidates Position and above,
/// setSpeeds() Velocity and above. Our code allocates nothing per query once the output
/// vectors have their size; Simbody's operators allocate a few internal temporaries
/// (realizing the stages themselves does not).
///
/// One Skeleton holds one working Simbody state: a Skeleton is per-simulation and not
/// thread-safe; two Skeletons never affect each other.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/math.h"
#include "model/model.h"

namespace myospace {

/// Position and orientation of a body frame B in ground G.
struct BodyPose {
  Eigen::Matrix3d R_GB = Eigen::Matrix3d::Identity();  ///< rotation, B's axes in G.
  Vec3 p_GB = Vec3::Zero();                            ///< m, B's origin in G.
};

/// A point force for calcGeneralizedForces(): force (N, in ground) at a point (m, in the
/// body frame) of a body (model body index: 0 = ground, i+1 = Model::bodies()[i]).
struct PointForce {
  int body = 0;
  Vec3 point_in_body = Vec3::Zero();
  Vec3 force_in_ground = Vec3::Zero();
};

/// A coordinate driven as a function of time, q(t) = offset + amplitude sin(2 pi
/// frequency t + phase) (rad or m; frequency in Hz), by a prescribed-motion constraint:
/// the rest of the system responds to it as to any constraint. amplitude 0 holds the
/// coordinate at `offset`.
struct CoordinatePrescription {
  int coordinate = -1;  ///< model coordinate index (a scalar coordinate)
  double offset = 0, amplitude = 0, frequency = 0, phase = 0;
  SourceLocation source;  ///< where it was asked for (messages)
};

/// Why the mass matrix A(q) is singular (Skeleton::findMassMatrixSingularity()).
struct MassMatrixSingularity {
  /// Bodies (model body indices, parent before child) that a motion of no kinetic energy
  /// moves: massless bodies with no body of mass further out, or whose joint has freedom
  /// that no body of mass further out takes up; bodies of mass but no inertia that spin
  /// about their centre of mass. Empty when the singular motion moves no body at all (a
  /// custom joint whose spatial functions have zero slope at this pose).
  std::vector<int> bodies;
  /// Model coordinate indices that such motions move.
  std::vector<int> coordinates;
  /// Smallest eigenvalue of the Jacobi-scaled A (unit diagonal; 0 for a zero diagonal).
  double smallest_scaled_eigenvalue = 0;
  /// The explanation naming the bodies, their joints and the coordinates, for messages.
  std::string description;
};

/// A is taken as singular when the smallest eigenvalue of D^-1/2 A D^-1/2 (D = diag A)
/// is at most this (or a diagonal entry is 0): the coordinates are dependent to
/// round-off, whatever their units.
constexpr double kMassMatrixSingularityTolerance = 1e-10;

class Skeleton {
 public:
  /// Builds the Simbody system: bodies, mobilizers (custom joints as function-based
  /// mobilizers), constraints (couplers, welds, points), coordinate locks and gravity.
  /// @throws InputError for what Simbody cannot represent (naming the element).
  /// `prescriptions` drive coordinates as functions of time (see CoordinatePrescription).
  /// @throws InputError also for a prescription on a locked, coupled-dependent or
  ///   non-scalar coordinate.
  /// @throws InputError also when the mass matrix at the default pose is not positive
  ///   definite (massless bodies at the end of a chain, or whose joint's freedom no body
  ///   of mass further out takes up): the message names the bodies (at the file:line of
  ///   the first) and coordinates; see findMassMatrixSingularity().
  explicit Skeleton(const Model& model, const std::vector<CoordinatePrescription>& prescriptions = {});
  ~Skeleton();
  /// Another skeleton on this one's Simbody system (built once, shared, never changed) with
  /// a working state of its own, set to this one's time, q and u: for a component that
  /// computes at states of its own (the controller, its gradients) without writing anyone
  /// else's working state, or for one thread each (Simbody's System and State, Pinocchio's
  /// Model and Data). Cheap: no system is built.
  std::unique_ptr<Skeleton> newWorkspace() const;
  Skeleton(const Skeleton&) = delete;
  Skeleton& operator=(const Skeleton&) = delete;

  const Model& model() const;
  int nq() const;
  int nu() const;
  /// Index in q / u of a model coordinate (Model::coordinateNames() order). For ball and
  /// free joints' rotational coordinates the q index is -1 (quaternion); the u index is
  /// the angular velocity component about the F axis x, y or z.
  int coordinateQIndex(int coordinate) const;
  int coordinateUIndex(int coordinate) const;
  /// Number of constraint equations (position level; locks included).
  int numConstraintEquations() const;

  /// q and u from the coordinates' default values and speeds (ball/free: the X-Y-Z
  /// body-fixed angles of the defaults turned into a quaternion).
  VectorX defaultQ() const;
  VectorX defaultU() const;

  /// Sets the working state. Invalidates everything computed at the previous state.
  /// @pre q.size() == nq(), u.size() == nu().
  void setState(const VectorX& q, const VectorX& u);
  /// Sets the time of the working state, s (prescribed motions depend on it; 0 at
  /// construction). Invalidates everything that depends on time.
  void setTime(double t);
  double time() const;
  /// Sets only u (positions kept; position-level results stay valid).
  void setSpeeds(const VectorX& u);
  const VectorX& q() const;
  const VectorX& u() const;
  /// Value of a model coordinate at the working state (rad or m). For a ball, ellipsoid or free
  /// rotation: that component of the body-fixed X-Y-Z angles of the quaternion.
  double coordinateValue(int coordinate) const;
  /// Speed of a model coordinate (rad/s or m/s): u[coordinateUIndex(coordinate)]; for a
  /// ball, ellipsoid or free rotation the angular velocity component (not an angle rate).
  double coordinateSpeed(int coordinate) const;

  // ---- dynamics at the working state (all in u space) ----
  /// A(q), nu x nu, symmetric positive definite.
  void calcMassMatrix(MatrixX& A) const;
  /// Checks that A(q) at the working state is positive definite (see
  /// kMassMatrixSingularityTolerance); if not, returns the bodies and coordinates of
  /// the motions with no kinetic energy. Simbody's forward dynamics inverts A's
  /// per-joint blocks and returns non-finite (or meaningless) accelerations when A is
  /// singular. Allocates: for checks and failure messages, not per step.
  std::optional<MassMatrixSingularity> findMassMatrixSingularity() const;
  /// b(q, u): Coriolis and centrifugal generalized forces.
  void calcCoriolis(VectorX& b) const;
  /// g(q): generalized gravity load.
  void calcGravity(VectorX& g) const;
  /// The generalized load (minus the generalized force) of the model's passive force
  /// elements other than contact at the current state: coordinate limits, coordinate and
  /// point springs, bushings (model/force_elements.h). Zero without them. A controller adds
  /// it to g to compensate what the skeleton itself pushes with.
  void calcPassiveElementLoad(VectorX& load) const;
  /// x = A^-1 v by Simbody's O(n) operator (no explicit matrix).
  void multiplyByMassMatrixInverse(const VectorX& v, VectorX& x) const;
  /// x = A v by Simbody's O(n) operator.
  void multiplyByMassMatrix(const VectorX& v, VectorX& x) const;
  /// Forward dynamics: u_dot under applied generalized forces tau (size nu) and point
  /// forces, with gravity, Coriolis, and constraint forces (couplers, welds, points,
  /// locks). The applied forces are kept in the working Simbody state (a
  /// Force::DiscreteForces element) until the next call.
  /// @throws SimulationError if Simbody cannot solve for the constraint forces.
  void calcAccelerations(const VectorX& tau, const std::vector<PointForce>& forces,
                         VectorX& udot) const;
  /// q_dot from u at the working state (size nq).
  void calcQDot(VectorX& qdot) const;
  /// N(q) with q_dot = N(q) u (nq x nu) at the working q, a column per generalized speed by
  /// Simbody's O(n) operator (Position stage only; the working u is not used or changed).
  void calcSpeedMatrix(MatrixX& N) const;
  /// Generalized forces (size nu) equivalent to point forces: sum J_i^T F_i.
  void calcGeneralizedForces(const std::vector<PointForce>& forces, VectorX& tau) const;
  /// Kinetic plus gravitational potential energy, J.
  double calcEnergy() const;

  // ---- kinematics ----
  BodyPose bodyPose(int body) const;
  /// Station position (m, in G), velocity (m/s, in G).
  Vec3 calcStationPosition(int body, const Vec3& point_in_body) const;
  Vec3 calcStationVelocity(int body, const Vec3& point_in_body) const;
  /// 3 x nu station Jacobian: v = J u.
  void calcStationJacobian(int body, const Vec3& point_in_body, MatrixX& J) const;
  /// Jdot * u for a station (m/s^2, in G): the acceleration at u_dot = 0.
  Vec3 calcStationBiasAcceleration(int body, const Vec3& point_in_body) const;
  /// Angular velocity of a body in G, and its 3 x nu Jacobian and bias (Jdot u).
  Vec3 calcBodyAngularVelocity(int body) const;
  void calcBodyAngularJacobian(int body, MatrixX& J) const;
  Vec3 calcBodyAngularBiasAcceleration(int body) const;
  /// Whole-body centre of mass (m, in G), its 3 x nu Jacobian and bias acceleration.
  Vec3 calcCenterOfMass() const;
  void calcCenterOfMassJacobian(MatrixX& J) const;
  Vec3 calcCenterOfMassBiasAcceleration() const;
  double totalMass() const;

  // ---- constraints ----
  /// Position constraint errors (size numConstraintEquations()), in the order couplers,
  /// welds, points, points on lines, constant distances, then locks (model coordinate
  /// order); units of each equation's own (m, rad, or the coupler's dependent coordinate).
  VectorX calcConstraintErrors() const;
  /// The acceleration-level constraint equations G u_dot = c at the working state, of
  /// every constraint equation (couplers, welds, points, ..., locks and prescribed
  /// motions): G (m x nu, Simbody's [P; V; A]) and c (m, minus Simbody's acceleration
  /// bias). m = 0 (empty G, c) without constraints. Allocates: once per control update.
  void calcConstraintAccelerationEquations(MatrixX& G, VectorX& c) const;
  /// Projects the working q, then u, onto the constraint manifold (also normalises
  /// quaternions). Returns true if anything changed. @throws SimulationError on failure.
  bool project(double tolerance);

 private:
  friend class SkeletonSimbodyAccess;  // skeleton_simbody.h: Simbody access for sim/, tests
  struct Impl;
  explicit Skeleton(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myospace
