/// @file skeleton.cpp
/// The Simbody multibody system of a Model and the dynamics and kinematics queries of
/// Skeleton. The system is built in skeleton_build.cpp; this file holds the working state
/// and the queries.
///
/// References:
/// - De Sapio V, Warren J, Khatib O, Delp S (2005). Simulating the task-level control of
///   human motion: a methodology and framework for implementation. The Visual Computer
///   21(5):289-302. doi:10.1007/s00371-005-0297-x. Eq 1: A(q) u_dot + b(q,u) + g(q) = tau.
/// - Sherman MA, Seth A, Delp SL (2011). Simbody: multibody dynamics for biomedical
///   research. Procedia IUTAM 2:241-261. doi:10.1016/j.piutam.2011.04.023.

#include "skeleton/skeleton.h"

#include <cmath>
#include <exception>
#include <string>

#include "common/error.h"
#include "skeleton/skeleton_impl.h"
#include "skeleton/skeleton_simbody.h"

namespace myospace {

namespace {

Vec3 toEigen(const SimTK::Vec3& v) { return Vec3(v[0], v[1], v[2]); }
SimTK::Vec3 toSimTK(const Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

}  // namespace

// ---- construction and state ----

Skeleton::Skeleton(const Model& model, const std::vector<CoordinatePrescription>& prescriptions)
    : m_impl(std::make_unique<Impl>(std::make_shared<const SkeletonSystem>(model, prescriptions))) {
  // massless bodies are allowed where A stays positive definite; refuse the model before
  // any integration when it is not (Simbody would return non-finite accelerations)
  if (const std::optional<MassMatrixSingularity> singular = findMassMatrixSingularity())
    throw massMatrixInputError(m_impl->model, *singular);
}
Skeleton::Skeleton(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
Skeleton::~Skeleton() = default;

std::unique_ptr<Skeleton> Skeleton::newWorkspace() const {
  std::unique_ptr<Skeleton> copy(new Skeleton(std::make_unique<Impl>(m_impl->shared)));
  copy->setTime(time());
  copy->setState(m_impl->q, m_impl->u);
  return copy;
}

const Model& Skeleton::model() const { return m_impl->model; }
int Skeleton::nq() const { return m_impl->num_q; }
int Skeleton::nu() const { return m_impl->num_u; }

int Skeleton::coordinateQIndex(int coordinate) const {
  MYO_DEMAND(coordinate >= 0 && coordinate < static_cast<int>(m_impl->coordinates.size()),
             "coordinate index out of range");
  return m_impl->coordinates[coordinate].q_index;
}

int Skeleton::coordinateUIndex(int coordinate) const {
  MYO_DEMAND(coordinate >= 0 && coordinate < static_cast<int>(m_impl->coordinates.size()),
             "coordinate index out of range");
  return m_impl->coordinates[coordinate].u_index;
}

int Skeleton::numConstraintEquations() const { return m_impl->num_constraint_equations; }

VectorX Skeleton::defaultQ() const { return m_impl->default_q; }
VectorX Skeleton::defaultU() const { return m_impl->default_u; }

void Skeleton::setState(const VectorX& q, const VectorX& u) {
  Impl& impl = *m_impl;
  MYO_DEMAND(q.size() == impl.num_q && u.size() == impl.num_u, "setState: wrong q or u size");
  // updQ()/updU() invalidate Position/Velocity and everything above
  SimTK::Vector& state_q = impl.state.updQ();
  for (int i = 0; i < impl.num_q; ++i) state_q[i] = q[i];
  SimTK::Vector& state_u = impl.state.updU();
  for (int i = 0; i < impl.num_u; ++i) state_u[i] = u[i];
  impl.q = q;
  impl.u = u;
}

void Skeleton::setTime(double t) {
  if (m_impl->state.getTime() != t) m_impl->state.setTime(t);
}

double Skeleton::time() const { return m_impl->state.getTime(); }

void Skeleton::setSpeeds(const VectorX& u) {
  Impl& impl = *m_impl;
  MYO_DEMAND(u.size() == impl.num_u, "setSpeeds: wrong u size");
  SimTK::Vector& state_u = impl.state.updU();
  for (int i = 0; i < impl.num_u; ++i) state_u[i] = u[i];
  impl.u = u;
}

const VectorX& Skeleton::q() const { return m_impl->q; }
const VectorX& Skeleton::u() const { return m_impl->u; }

double Skeleton::coordinateValue(int coordinate) const {
  const Impl& impl = *m_impl;
  MYO_DEMAND(coordinate >= 0 && coordinate < static_cast<int>(impl.coordinates.size()),
             "coordinate index out of range");
  const CoordinateSlot& slot = impl.coordinates[coordinate];
  if (slot.q_index >= 0) return impl.q[slot.q_index];
  // a rotation of a ball, ellipsoid or free joint: the body-fixed X-Y-Z angle of its quaternion
  const int first = slot.quaternion_q_index;
  const SimTK::Quaternion quaternion(SimTK::Vec4(impl.q[first], impl.q[first + 1],
                                                 impl.q[first + 2], impl.q[first + 3]));
  const SimTK::Vec3 angles = SimTK::Rotation(quaternion).convertRotationToBodyFixedXYZ();
  return angles[slot.rotation_axis];
}

double Skeleton::coordinateSpeed(int coordinate) const {
  MYO_DEMAND(coordinate >= 0 && coordinate < static_cast<int>(m_impl->coordinates.size()),
             "coordinate index out of range");
  return m_impl->u[m_impl->coordinates[coordinate].u_index];
}

// ---- dynamics ----

void Skeleton::calcMassMatrix(MatrixX& A) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  impl.matter.calcM(state, impl.matrix_scratch);
  A.resize(impl.num_u, impl.num_u);
  for (int j = 0; j < impl.num_u; ++j)
    for (int i = 0; i < impl.num_u; ++i) A(i, j) = impl.matrix_scratch(i, j);
}

void Skeleton::calcCoriolis(VectorX& b) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  // inverse dynamics at u_dot = 0 with no applied force: residual = b(q,u) (sized zero
  // vectors: Simbody allocates fewer temporaries than for empty ones)
  impl.matter.calcResidualForceIgnoringConstraints(state, impl.zero_u, impl.zero_body_forces,
                                                   impl.zero_u, impl.u_scratch);
  impl.copyU(impl.u_scratch, b);
}

void Skeleton::calcGravity(VectorX& g) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  // gravity as body forces: m*gravity at each mass centre, torque about the body origin
  SimTK::Vector_<SimTK::SpatialVec>& body_forces = impl.body_scratch;
  body_forces.setToZero();
  const SimTK::Vec3 gravity = toSimTK(impl.model.data().gravity);
  for (int b = 0; b < static_cast<int>(impl.mass_bodies.size()); ++b) {
    const SimTK::MobilizedBody& mobod = impl.matter.getMobilizedBody(impl.mass_bodies[b]);
    const SimTK::Vec3 force = impl.body_masses[b] * gravity;
    const SimTK::Vec3 r_com_G = mobod.getBodyRotation(state) * impl.mass_centers[b];
    body_forces[impl.mass_bodies[b]] += SimTK::SpatialVec(r_com_G % force, force);
  }
  // generalized gravity force J^T F; g is the load, its negative
  impl.matter.multiplyBySystemJacobianTranspose(state, body_forces, impl.u_scratch);
  impl.copyU(impl.u_scratch, g);
  g = -g;
}

void Skeleton::calcPassiveElementLoad(VectorX& load) const {
  const Impl& impl = *m_impl;
  load.setZero(impl.num_u);
  if (impl.passive_elements.empty()) return;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  // Force::calcForceContribution() zeroes its outputs first: one element at a time, summed
  SimTK::Vector_<SimTK::SpatialVec>& body_total = impl.body_scratch;
  body_total.setToZero();
  SimTK::Vector& mobility_total = impl.mobility_scratch;
  mobility_total.setToZero();
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
  SimTK::Vector_<SimTK::Vec3> particle_forces;  // Simbody's particles: none in our systems
  SimTK::Vector mobility_forces;
  for (const SimTK::Force& force : impl.passive_elements) {
    force.calcForceContribution(state, body_forces, particle_forces, mobility_forces);
    body_total += body_forces;
    mobility_total += mobility_forces;
  }
  impl.matter.multiplyBySystemJacobianTranspose(state, body_total, impl.u_scratch);
  impl.u_scratch += mobility_total;
  impl.copyU(impl.u_scratch, load);
  load = -load;
}

void Skeleton::calcConstraintAccelerationEquations(MatrixX& G, VectorX& c) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  SimTK::Matrix g;
  impl.matter.calcG(state, g);
  SimTK::Vector bias;
  impl.matter.calcBiasForAccelerationConstraints(state, bias);
  const int m = g.nrow();
  G.resize(m, impl.num_u);
  c.resize(m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < impl.num_u; ++j) G(i, j) = g(i, j);
    c[i] = -bias[i];  // Simbody: G u_dot + bias = 0
  }
}

void Skeleton::multiplyByMassMatrixInverse(const VectorX& v, VectorX& x) const {
  const Impl& impl = *m_impl;
  MYO_DEMAND(v.size() == impl.num_u, "multiplyByMassMatrixInverse: wrong v size");
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  for (int i = 0; i < impl.num_u; ++i) impl.mobility_scratch[i] = v[i];
  impl.matter.multiplyByMInv(state, impl.mobility_scratch, impl.u_scratch);
  impl.copyU(impl.u_scratch, x);
}

void Skeleton::multiplyByMassMatrix(const VectorX& v, VectorX& x) const {
  const Impl& impl = *m_impl;
  MYO_DEMAND(v.size() == impl.num_u, "multiplyByMassMatrix: wrong v size");
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  for (int i = 0; i < impl.num_u; ++i) impl.mobility_scratch[i] = v[i];
  impl.matter.multiplyByM(state, impl.mobility_scratch, impl.u_scratch);
  impl.copyU(impl.u_scratch, x);
}

void Skeleton::calcAccelerations(const VectorX& tau, const std::vector<PointForce>& forces,
                                 VectorX& udot) const {
  Impl& impl = *m_impl;
  MYO_DEMAND(tau.size() == impl.num_u, "calcAccelerations: wrong tau size");
  impl.realize(SimTK::Stage::Position);
  impl.accumulatePointForces(forces);
  for (int i = 0; i < impl.num_u; ++i) impl.mobility_scratch[i] = tau[i];
  // the discrete forces live in the state: setting them invalidates Dynamics and above
  impl.applied_forces.setAllMobilityForces(impl.state, impl.mobility_scratch);
  impl.applied_forces.setAllBodyForces(impl.state, impl.body_scratch);
  try {
    impl.system.realize(impl.state, SimTK::Stage::Acceleration);
  } catch (const std::exception& e) {
    throw SimulationError("t = " + detail::formatNumber(impl.state.getTime()) +
                          " s: skeleton forward dynamics failed: " + e.what());
  }
  impl.copyU(impl.state.getUDot(), udot);
}

void Skeleton::calcQDot(VectorX& qdot) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  const SimTK::Vector& state_qdot = state.getQDot();
  qdot.resize(impl.num_q);
  for (int i = 0; i < impl.num_q; ++i) qdot[i] = state_qdot[i];
}

void Skeleton::calcSpeedMatrix(MatrixX& N) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  N.resize(impl.num_q, impl.num_u);
  SimTK::Vector qdot(impl.num_q);
  impl.mobility_scratch.setToZero();
  for (int j = 0; j < impl.num_u; ++j) {
    impl.mobility_scratch[j] = 1.0;
    impl.matter.multiplyByN(state, false, impl.mobility_scratch, qdot);
    impl.mobility_scratch[j] = 0.0;
    for (int i = 0; i < impl.num_q; ++i) N(i, j) = qdot[i];
  }
}

void Skeleton::calcGeneralizedForces(const std::vector<PointForce>& forces, VectorX& tau) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  impl.accumulatePointForces(forces);
  impl.matter.multiplyBySystemJacobianTranspose(state, impl.body_scratch, impl.u_scratch);
  impl.copyU(impl.u_scratch, tau);
}

double Skeleton::calcEnergy() const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Dynamics);
  return impl.system.calcEnergy(state);
}

// ---- kinematics ----

BodyPose Skeleton::bodyPose(int body) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  const SimTK::Transform& X_GB = impl.mobilizedBody(body).getBodyTransform(state);
  BodyPose pose;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) pose.R_GB(i, j) = X_GB.R().asMat33()(i, j);
  pose.p_GB = toEigen(X_GB.p());
  return pose;
}

Vec3 Skeleton::calcStationPosition(int body, const Vec3& point_in_body) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  return toEigen(impl.mobilizedBody(body).findStationLocationInGround(state, toSimTK(point_in_body)));
}

Vec3 Skeleton::calcStationVelocity(int body, const Vec3& point_in_body) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  return toEigen(impl.mobilizedBody(body).findStationVelocityInGround(state, toSimTK(point_in_body)));
}

void Skeleton::calcStationJacobian(int body, const Vec3& point_in_body, MatrixX& J) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  impl.matter.calcStationJacobian(state, impl.mobilizedBody(body).getMobilizedBodyIndex(),
                                  toSimTK(point_in_body), impl.matrix_scratch);
  J.resize(3, impl.num_u);
  for (int j = 0; j < impl.num_u; ++j)
    for (int i = 0; i < 3; ++i) J(i, j) = impl.matrix_scratch(i, j);
}

Vec3 Skeleton::calcStationBiasAcceleration(int body, const Vec3& point_in_body) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  impl.one_body[0] = impl.mobilizedBody(body).getMobilizedBodyIndex();
  impl.one_station[0] = toSimTK(point_in_body);
  impl.matter.calcBiasForStationJacobian(state, impl.one_body, impl.one_station,
                                         impl.one_vec3);
  return toEigen(impl.one_vec3[0]);
}

Vec3 Skeleton::calcBodyAngularVelocity(int body) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  return toEigen(impl.mobilizedBody(body).getBodyAngularVelocity(state));
}

void Skeleton::calcBodyAngularJacobian(int body, MatrixX& J) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  const SimTK::MobilizedBodyIndex index = impl.mobilizedBody(body).getMobilizedBodyIndex();
  // row k of J_w is (J_w^T e_k)^T: a unit torque about ground axis k on the body
  J.resize(3, impl.num_u);
  for (int k = 0; k < 3; ++k) {
    impl.body_scratch.setToZero();
    SimTK::Vec3 torque(0);
    torque[k] = 1;
    impl.body_scratch[index] = SimTK::SpatialVec(torque, SimTK::Vec3(0));
    impl.matter.multiplyBySystemJacobianTranspose(state, impl.body_scratch, impl.u_scratch);
    for (int j = 0; j < impl.num_u; ++j) J(k, j) = impl.u_scratch[j];
  }
}

Vec3 Skeleton::calcBodyAngularBiasAcceleration(int body) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  impl.one_body[0] = impl.mobilizedBody(body).getMobilizedBodyIndex();
  impl.one_station[0] = SimTK::Vec3(0);
  impl.matter.calcBiasForFrameJacobian(state, impl.one_body, impl.one_station,
                                       impl.one_spatial);
  return toEigen(impl.one_spatial[0][0]);
}

Vec3 Skeleton::calcCenterOfMass() const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  return toEigen(impl.matter.calcSystemMassCenterLocationInGround(state));
}

void Skeleton::calcCenterOfMassJacobian(MatrixX& J) const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  // J_com = sum_i (m_i/M) J_i at each mass centre; row k is J_com^T e_k, one O(n) pass
  J.resize(3, impl.num_u);
  for (int k = 0; k < 3; ++k) {
    impl.body_scratch.setToZero();
    for (int b = 0; b < static_cast<int>(impl.mass_bodies.size()); ++b) {
      const SimTK::MobilizedBody& mobod = impl.matter.getMobilizedBody(impl.mass_bodies[b]);
      SimTK::Vec3 force(0);
      force[k] = impl.body_masses[b] / impl.total_mass;
      const SimTK::Vec3 r_com_G = mobod.getBodyRotation(state) * impl.mass_centers[b];
      impl.body_scratch[impl.mass_bodies[b]] += SimTK::SpatialVec(r_com_G % force, force);
    }
    impl.matter.multiplyBySystemJacobianTranspose(state, impl.body_scratch, impl.u_scratch);
    for (int j = 0; j < impl.num_u; ++j) J(k, j) = impl.u_scratch[j];
  }
}

Vec3 Skeleton::calcCenterOfMassBiasAcceleration() const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Velocity);
  impl.matter.calcBiasForStationJacobian(state, impl.mass_bodies, impl.mass_centers,
                                         impl.mass_center_bias);
  SimTK::Vec3 bias(0);
  for (int b = 0; b < static_cast<int>(impl.mass_bodies.size()); ++b)
    bias += (impl.body_masses[b] / impl.total_mass) * impl.mass_center_bias[b];
  return toEigen(bias);
}

double Skeleton::totalMass() const { return m_impl->total_mass; }

// ---- constraints ----

VectorX Skeleton::calcConstraintErrors() const {
  const Impl& impl = *m_impl;
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  VectorX errors(impl.num_constraint_equations);
  int row = 0;
  for (const SimTK::Constraint& constraint : impl.shared->constraints) {
    const SimTK::Vector perr = constraint.getPositionErrorsAsVector(state);
    for (int i = 0; i < perr.size(); ++i) errors[row++] = perr[i];
  }
  MYO_DEMAND(row == impl.num_constraint_equations, "constraint equation count changed");
  return errors;
}

bool Skeleton::project(double tolerance) {
  Impl& impl = *m_impl;
  MYO_DEMAND(tolerance > 0, "project: tolerance must be > 0");
  try {
    impl.system.realize(impl.state, SimTK::Stage::Position);
    impl.system.project(impl.state, tolerance);
  } catch (const std::exception& e) {
    throw SimulationError("t = " + detail::formatNumber(impl.state.getTime()) +
                          " s: skeleton projection onto the constraints (tolerance " +
                          detail::formatNumber(tolerance) + ") failed: " + e.what());
  }
  bool changed = false;
  const SimTK::Vector& state_q = impl.state.getQ();
  for (int i = 0; i < impl.num_q; ++i) {
    if (state_q[i] != impl.q[i]) changed = true;
    impl.q[i] = state_q[i];
  }
  const SimTK::Vector& state_u = impl.state.getU();
  for (int i = 0; i < impl.num_u; ++i) {
    if (state_u[i] != impl.u[i]) changed = true;
    impl.u[i] = state_u[i];
  }
  return changed;
}

// ---- Simbody access ----

const SimTK::MultibodySystem& SkeletonSimbodyAccess::getSystem(const Skeleton& skeleton) {
  return skeleton.m_impl->system;
}
const SimTK::SimbodyMatterSubsystem& SkeletonSimbodyAccess::getMatter(const Skeleton& skeleton) {
  return skeleton.m_impl->matter;
}
const SimTK::State& SkeletonSimbodyAccess::getState(const Skeleton& skeleton) {
  return skeleton.m_impl->state;
}
const SimTK::Force::DiscreteForces& SkeletonSimbodyAccess::getAppliedForces(
    const Skeleton& skeleton) {
  return skeleton.m_impl->applied_forces;
}
SimTK::MobilizedBodyIndex SkeletonSimbodyAccess::getMobilizedBodyIndex(const Skeleton& skeleton,
                                                                       int body) {
  return skeleton.m_impl->mobilizedBody(body).getMobilizedBodyIndex();
}

}  // namespace myospace
