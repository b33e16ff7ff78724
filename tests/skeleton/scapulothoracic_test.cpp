// The scapulothoracic joint's mobilizer (lib/skeleton/scapulothoracic_mobilizer.h).
//
// Independent references: central differences of positions (velocities), of Jacobians
// (bias accelerations, i.e. HDot) and of the mass matrix (Coriolis terms through the
// Christoffel symbols); energy conservation under Simbody's own integrator; and OpenSim's
// construction of the same joint from Simbody's built-in Ellipsoid, Pin and Weld
// mobilizers with Euler angles (ScapulothoracicJoint::extendAddToSystem, OpenSim 4.6),
// built here in Simbody directly, for poses and forward dynamics.

#include <catch2/catch.hpp>

#include <Simbody.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/model.h"
#include "skeleton/skeleton.h"
#include "skeleton/skeleton_simbody.h"

using namespace myospace;

namespace {

constexpr double kGravity = 9.80665;

// a scapula-like body: 0.7 kg, centre of mass off the joint, a full inertia
struct Setup {
  FrameOffset F, M;  // joint frames on the thorax (ground here) and on the scapula
  ScapulothoracicParameters geometry;
  Vec3 com = Vec3(-0.05, -0.03, 0.02);
  Vec3 moments = Vec3(0.0012, 0.0011, 0.0009), products = Vec3(0.0001, -0.00005, 0.00008);
  double mass = 0.7;
};

Setup shoulderLike(bool winged) {
  Setup s;
  s.F.position = Vec3(-0.0294, -0.0173, 0.0703);
  s.F.orientation = Vec3(0.1, -0.87, 0.2);
  s.M.position = Vec3(-0.0598, -0.039, -0.056);
  s.M.orientation = Vec3(-0.5181, -1.1416, -0.2854);
  s.geometry.ellipsoid_radii = Vec3(0.083, 0.2, 0.09);
  if (winged) {
    s.geometry.winging_axis_origin = {0.012, -0.025};
    s.geometry.winging_axis_direction = 0.4;
  }
  return s;
}

ModelData buildData(const Setup& s, const std::vector<double>& q, const std::vector<double>& u) {
  ModelData data;
  data.name = "scapulothoracic";
  Body body;
  body.name = "scapula";
  body.mass = s.mass;
  body.mass_center = s.com;
  body.inertia_moments = s.moments;
  body.inertia_products = s.products;
  data.bodies.push_back(body);
  Joint joint;
  joint.name = "st";
  joint.kind = JointKind::Scapulothoracic;
  joint.parent_body = "ground";
  joint.child_body = "scapula";
  joint.frame_in_parent = s.F;
  joint.frame_in_child = s.M;
  joint.scapulothoracic = s.geometry;
  const char* names[4] = {"abduction", "elevation", "upward_rotation", "winging"};
  for (int k = 0; k < 4; ++k) {
    Coordinate c;
    c.name = names[k];
    c.default_value = q[k];
    c.default_speed = u[k];
    joint.coordinates.push_back(c);
  }
  data.joints.push_back(joint);
  return data;
}

const std::vector<std::vector<double>> kPoses = {
    {0, 0, 0, 0}, {-0.31, -0.05, 0.21, 0.27}, {0.6, 0.4, -0.9, -0.5}, {-1.1, 0.9, 1.4, 0.8}};
const std::vector<double> kSpeeds = {0.9, -1.3, 1.7, -2.1};

VectorX toEigen(const std::vector<double>& v) { return Eigen::Map<const VectorX>(v.data(), v.size()); }

Vec3 vee(const Eigen::Matrix3d& S) { return Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)) / 2; }

SimTK::Transform toTransform(const FrameOffset& f) {
  return SimTK::Transform(SimTK::Rotation(SimTK::BodyRotationSequence, f.orientation[0], SimTK::XAxis,
                                          f.orientation[1], SimTK::YAxis, f.orientation[2], SimTK::ZAxis),
                          SimTK::Vec3(f.position[0], f.position[1], f.position[2]));
}

/// OpenSim 4.6's ScapulothoracicJoint as Simbody mobilizers: an Ellipsoid (radii y, x, z;
/// Euler angles) on the parent frame turned +90 degrees about z, whose M frame is its
/// massless body's frame turned +90 degrees about z; a Pin about the winging axis between
/// two massless bodies; a Weld to the scapula at its child frame.
struct OpenSimChain {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Ellipsoid ellipsoid;
  SimTK::MobilizedBody::Pin winging;
  SimTK::MobilizedBody::Weld scapula;
  SimTK::State state;

  explicit OpenSimChain(const Setup& s) {
    SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, -kGravity, 0));
    const SimTK::Rotation quarter(SimTK::Pi / 2, SimTK::ZAxis);
    const SimTK::Transform X_GF = toTransform(s.F);
    const Vec3& r = s.geometry.ellipsoid_radii;
    ellipsoid = SimTK::MobilizedBody::Ellipsoid(matter.Ground(), SimTK::Transform(X_GF.R() * quarter, X_GF.p()),
                                                SimTK::Body::Massless(), SimTK::Transform(quarter),
                                                SimTK::Vec3(r[1], r[0], r[2]));
    const double d = s.geometry.winging_axis_direction;
    const SimTK::Transform W(SimTK::Rotation(SimTK::UnitVec3(-std::sin(d), std::cos(d), 0), SimTK::ZAxis),
                             SimTK::Vec3(s.geometry.winging_axis_origin[0], s.geometry.winging_axis_origin[1], 0));
    winging = SimTK::MobilizedBody::Pin(ellipsoid, W, SimTK::Body::Massless(), W);
    const SimTK::Vec3 com(s.com[0], s.com[1], s.com[2]);
    const SimTK::Inertia central(SimTK::Vec3(s.moments[0], s.moments[1], s.moments[2]),
                                 SimTK::Vec3(s.products[0], s.products[1], s.products[2]));
    const SimTK::Body::Rigid body(SimTK::MassProperties(s.mass, com, central.shiftFromMassCenter(-com, s.mass)));
    scapula = SimTK::MobilizedBody::Weld(winging, SimTK::Transform(), body, toTransform(s.M));
    system.realizeTopology();
    state = system.getDefaultState();
    matter.setUseEulerAngles(state, true);
    system.realizeModel(state);
  }

  // OpenSim's speeds: the Ellipsoid's angular velocity in its F frame, from the angle rates
  static SimTK::Vec3 angularVelocity(const std::vector<double>& q, const SimTK::Vec3& rates) {
    const double a = q[0], e = q[1];
    const SimTK::Mat33 axes(1, 0, std::sin(e),                       //
                            0, std::cos(a), -std::sin(a) * std::cos(e),  //
                            0, std::sin(a), std::cos(a) * std::cos(e));
    return axes * rates;
  }

  void set(const std::vector<double>& q, const std::vector<double>& qdot) {
    for (int k = 0; k < 3; ++k) ellipsoid.setOneQ(state, k, q[k]);
    winging.setOneQ(state, 0, q[3]);
    const SimTK::Vec3 w = angularVelocity(q, SimTK::Vec3(qdot[0], qdot[1], qdot[2]));
    for (int k = 0; k < 3; ++k) ellipsoid.setOneU(state, k, w[k]);
    winging.setOneU(state, 0, qdot[3]);
    system.realize(state, SimTK::Stage::Acceleration);
  }
};

}  // namespace

TEST_CASE("scapulothoracic poses equal OpenSim's Ellipsoid-Pin-Weld chain", "[skeleton][scapulothoracic]") {
  // both are products of a few rotations: round-off only
  constexpr double kPoseTolerance = 1e-14;
  for (bool winged : {false, true}) {
    const Setup setup = shoulderLike(winged);
    OpenSimChain chain(setup);
    for (const std::vector<double>& q : kPoses) {
      Skeleton skeleton{Model(buildData(setup, q, {0, 0, 0, 0}))};
      chain.set(q, {0, 0, 0, 0});
      const BodyPose pose = skeleton.bodyPose(1);
      const SimTK::Transform& X = chain.scapula.getBodyTransform(chain.state);
      double rotation_error = 0, position_error = 0;
      for (int i = 0; i < 3; ++i) {
        position_error = std::max(position_error, std::fabs(pose.p_GB[i] - X.p()[i]));
        for (int k = 0; k < 3; ++k) rotation_error = std::max(rotation_error, std::fabs(pose.R_GB(i, k) - X.R()[i][k]));
      }
      INFO("winged " << winged << " q " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]);
      CHECK(position_error < kPoseTolerance);
      CHECK(rotation_error < kPoseTolerance);
    }
  }
}

TEST_CASE("scapulothoracic velocities match central differences of poses", "[skeleton][scapulothoracic]") {
  // h = 1e-6: truncation ~h^2 |third derivative| ~1e-12, round-off ~1e-16/h ~1e-10
  constexpr double kStep = 1e-6;
  constexpr double kTolerance = 1e-8;  // m/s, rad/s at speeds of order 1
  const Vec3 station(0.03, -0.02, 0.05);
  for (bool winged : {false, true}) {
    const Setup setup = shoulderLike(winged);
    for (const std::vector<double>& q : kPoses) {
      Skeleton s{Model(buildData(setup, q, kSpeeds))};
      REQUIRE(s.nq() == 4);
      REQUIRE(s.nu() == 4);
      const VectorX q0 = toEigen(q), u = toEigen(kSpeeds);
      VectorX qdot;
      s.setState(q0, u);
      s.calcQDot(qdot);
      CHECK((qdot - u).norm() == 0);  // u is the rate of the coordinates
      const Vec3 v = s.calcStationVelocity(1, station), w = s.calcBodyAngularVelocity(1);
      s.setState(q0 + kStep * u, u);
      const Vec3 p_plus = s.calcStationPosition(1, station);
      const Eigen::Matrix3d R_plus = s.bodyPose(1).R_GB;
      s.setState(q0 - kStep * u, u);
      const Vec3 p_minus = s.calcStationPosition(1, station);
      const Eigen::Matrix3d R_minus = s.bodyPose(1).R_GB;
      s.setState(q0, u);
      const Eigen::Matrix3d R0 = s.bodyPose(1).R_GB;
      const Vec3 v_fd = (p_plus - p_minus) / (2 * kStep);
      const Vec3 w_fd = vee((R_plus - R_minus) / (2 * kStep) * R0.transpose());
      INFO("winged " << winged << " q " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]);
      CHECK((v - v_fd).norm() < kTolerance);
      CHECK((w - w_fd).norm() < kTolerance);
    }
  }
}

TEST_CASE("scapulothoracic HDot: bias accelerations and Coriolis terms match differences",
          "[skeleton][scapulothoracic]") {
  constexpr double kStep = 1e-5;           // truncation ~h^2, round-off ~1e-16/h: ~1e-10
  constexpr double kBiasTolerance = 1e-8;  // m/s^2, rad/s^2, N m
  const Vec3 station(0.03, -0.02, 0.05);
  for (bool winged : {false, true}) {
    const Setup setup = shoulderLike(winged);
    for (const std::vector<double>& q : kPoses) {
      Skeleton s{Model(buildData(setup, q, kSpeeds))};
      const VectorX q0 = toEigen(q), u = toEigen(kSpeeds);
      const int nu = 4;
      // J(q) u differenced along the motion: d/dt (J u) at fixed u = Jdot u
      MatrixX Jp, Jm, Wp, Wm;
      s.setState(q0 + kStep * u, u);
      s.calcStationJacobian(1, station, Jp);
      s.calcBodyAngularJacobian(1, Wp);
      s.setState(q0 - kStep * u, u);
      s.calcStationJacobian(1, station, Jm);
      s.calcBodyAngularJacobian(1, Wm);
      s.setState(q0, u);
      INFO("winged " << winged << " q " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]);
      CHECK((s.calcStationBiasAcceleration(1, station) - (Jp - Jm) * u / (2 * kStep)).norm() < kBiasTolerance);
      CHECK((s.calcBodyAngularBiasAcceleration(1) - (Wp - Wm) * u / (2 * kStep)).norm() < kBiasTolerance);
      // b = C(q, u) u from Christoffel symbols of central differences of A(q)
      std::vector<MatrixX> dA;
      for (int k = 0; k < nu; ++k) {
        MatrixX A_plus, A_minus;
        s.setState(q0 + kStep * VectorX::Unit(nu, k), u);
        s.calcMassMatrix(A_plus);
        s.setState(q0 - kStep * VectorX::Unit(nu, k), u);
        s.calcMassMatrix(A_minus);
        dA.push_back((A_plus - A_minus) / (2 * kStep));
      }
      s.setState(q0, u);
      VectorX b, b_expected = VectorX::Zero(nu);
      s.calcCoriolis(b);
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nu; ++j)
          for (int k = 0; k < nu; ++k)
            b_expected[i] += 0.5 * (dA[k](i, j) + dA[j](i, k) - dA[i](j, k)) * u[j] * u[k];
      CHECK((b - b_expected).norm() < kBiasTolerance);
    }
  }
}

TEST_CASE("scapulothoracic forward dynamics equal OpenSim's Ellipsoid-Pin-Weld chain",
          "[skeleton][scapulothoracic]") {
  // OpenSim's Ellipsoid speeds are w = N(q) qdot, so its udot = N qddot + Ndot qdot; Ndot
  // by a central difference along the motion (h = 1e-6: error ~1e-11 on rad/s^2 of order
  // 10); the rest is round-off of two O(n) solves with massless bodies
  constexpr double kStep = 1e-6;
  constexpr double kTolerance = 1e-8;  // rad/s^2
  for (bool winged : {false, true}) {
    const Setup setup = shoulderLike(winged);
    OpenSimChain chain(setup);
    for (const std::vector<double>& q : kPoses) {
      Skeleton s{Model(buildData(setup, q, kSpeeds))};
      VectorX qddot;
      s.calcAccelerations(VectorX::Zero(4), {}, qddot);
      chain.set(q, kSpeeds);
      const SimTK::Vec3 rates(kSpeeds[0], kSpeeds[1], kSpeeds[2]);
      std::vector<double> q_plus = q, q_minus = q;
      for (int k = 0; k < 4; ++k) q_plus[k] += kStep * kSpeeds[k], q_minus[k] -= kStep * kSpeeds[k];
      const SimTK::Vec3 ndot_qdot = (OpenSimChain::angularVelocity(q_plus, rates) -
                                     OpenSimChain::angularVelocity(q_minus, rates)) / (2 * kStep);
      const SimTK::Vec3 expected =
          OpenSimChain::angularVelocity(q, SimTK::Vec3(qddot[0], qddot[1], qddot[2])) + ndot_qdot;
      const SimTK::Vector& udot = chain.state.getUDot();
      REQUIRE(udot.size() == 4);
      INFO("winged " << winged << " q " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]);
      for (int k = 0; k < 3; ++k) CHECK(std::fabs(udot[k] - expected[k]) < kTolerance);
      CHECK(std::fabs(udot[3] - qddot[3]) < kTolerance);
      // and the same kinetic energy for the same motion
      MatrixX A;
      s.calcMassMatrix(A);
      const VectorX u = toEigen(kSpeeds);
      CHECK(0.5 * u.dot(A * u) == Approx(chain.matter.calcKineticEnergy(chain.state)).epsilon(1e-12));
    }
  }
}

TEST_CASE("a free-swinging scapula conserves energy under Simbody's integrator", "[skeleton][scapulothoracic]") {
  // RK-Merson at accuracy 1e-10 over 2 s; the energy error, relative to the initial
  // kinetic energy, stays far below 1e-7; a wrong HDot (any Coriolis error) shows at
  // 1e-3..1e-1
  constexpr double kEnergyDrift = 1e-7;
  const Setup setup = shoulderLike(true);
  const std::vector<double> q0 = {-0.31, -0.05, 0.21, 0.27};
  Skeleton skeleton{Model(buildData(setup, q0, kSpeeds))};
  Skeleton probe{Model(buildData(setup, q0, kSpeeds))};
  const double energy0 = skeleton.calcEnergy();
  MatrixX A;
  skeleton.calcMassMatrix(A);
  const double kinetic0 = 0.5 * toEigen(kSpeeds).dot(A * toEigen(kSpeeds));
  REQUIRE(kinetic0 > 0);
  const SimTK::MultibodySystem& system = SkeletonSimbodyAccess::getSystem(skeleton);
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(system, integrator);
  SimTK::State state = SkeletonSimbodyAccess::getState(skeleton);
  state.setTime(0);
  stepper.initialize(state);
  double worst = 0, travel = 0;
  for (int k = 1; k <= 40; ++k) {
    stepper.stepTo(0.05 * k);
    const SimTK::State& now = integrator.getState();
    VectorX q(4), u(4);
    for (int i = 0; i < 4; ++i) q[i] = now.getQ()[i], u[i] = now.getU()[i];
    probe.setState(q, u);
    worst = std::max(worst, std::fabs(probe.calcEnergy() - energy0) / kinetic0);
    travel = std::max(travel, (q - toEigen(q0)).cwiseAbs().maxCoeff());
  }
  CHECK(worst < kEnergyDrift);
  CHECK(travel > 0.5);  // the scapula really moved (rad)
}
