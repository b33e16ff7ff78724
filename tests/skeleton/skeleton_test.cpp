// Skeleton: the Simbody system of a Model and its dynamics and kinematics queries.
//
// Closed forms are the textbook planar-chain Lagrangian (e.g. Spong, Hutchinson,
// Vidyasagar 2006, Robot Modeling and Control, sec. 7.4, two-link; extended here link by
// link). Independent checks: finite differences of positions and Jacobians, energy
// conservation and constraint satisfaction under Simbody's own integrator.

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Simbody.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "model/model.h"
#include "skeleton/skeleton.h"
#include "skeleton/skeleton_simbody.h"

using namespace myospace;

namespace {

constexpr double kGravity = 9.80665;  // m/s^2, the ModelData default magnitude

// The recursive O(n) algorithms accumulate a few round-offs per body on quantities of
// order 1; 1e-10 relative to the largest entry leaves a margin of 10^5 over double
// precision while any modelling error (wrong shift, axis, sign) is of order 1e-2..1.
constexpr double kClosedFormTolerance = 1e-10;

Body makeBody(const std::string& name, double mass, Vec3 com, Vec3 moments, Vec3 products = Vec3::Zero()) {
  Body body;
  body.name = name;
  body.mass = mass;
  body.mass_center = com;
  body.inertia_moments = moments;
  body.inertia_products = products;
  return body;
}

Coordinate makeCoordinate(const std::string& name, MotionType motion, double value = 0,
                          double speed = 0) {
  Coordinate c;
  c.name = name;
  c.motion = motion;
  c.default_value = value;
  c.default_speed = speed;
  c.range_min = -10;
  c.range_max = 10;
  return c;
}

FrameOffset frame(Vec3 position, Vec3 orientation = Vec3::Zero()) {
  FrameOffset f;
  f.position = position;
  f.orientation = orientation;
  return f;
}

Joint makeJoint(const std::string& name, JointKind kind, const std::string& parent,
                const std::string& child, FrameOffset in_parent, FrameOffset in_child,
                std::vector<Coordinate> coordinates) {
  Joint joint;
  joint.name = name;
  joint.kind = kind;
  joint.parent_body = parent;
  joint.child_body = child;
  joint.frame_in_parent = in_parent;
  joint.frame_in_child = in_child;
  joint.coordinates = std::move(coordinates);
  return joint;
}

/// A planar chain in the x-y plane of pin joints about z, gravity -y. Link i has length
/// l_i (the next joint at (l_i, 0, 0) in its frame), mass m_i with its centre at
/// (c_i, 0, 0) and central inertia I_i about z (other moments and the products only act
/// out of the plane and must not enter A, b or g).
struct PlanarChain {
  std::vector<double> l, m, c, I;
};

Model buildPlanarChain(const PlanarChain& chain) {
  ModelData data;
  data.name = "planar_chain";
  std::string parent = "ground";
  for (std::size_t i = 0; i < chain.l.size(); ++i) {
    const std::string name = "link" + std::to_string(i + 1);
    data.bodies.push_back(makeBody(name, chain.m[i], Vec3(chain.c[i], 0, 0),
                                   Vec3(0.7 * chain.I[i], 0.9 * chain.I[i], chain.I[i]),
                                   Vec3(0.01 * chain.I[i], 0, 0)));
    const Vec3 joint_position = i == 0 ? Vec3::Zero() : Vec3(chain.l[i - 1], 0, 0);
    data.joints.push_back(makeJoint("joint" + std::to_string(i + 1), JointKind::Pin, parent, name,
                                    frame(joint_position), frame(Vec3::Zero()),
                                    {makeCoordinate("q" + std::to_string(i + 1), MotionType::Rotational)}));
    parent = name;
  }
  return Model(data);
}

/// Closed-form A(q) of a planar chain: A = sum_i m_i Jv_i^T Jv_i + I_i Jw_i^T Jw_i with
/// the mass centre p_i = sum_{k<i} l_k e(theta_k) + c_i e(theta_i), theta_k = q_1+..+q_k,
/// e(t) = (cos t, sin t). Entry (j, k) of body i's translational part is
/// m_i * r_ij . r_ik with r_ij = d p_i / d q_j = sum_{n >= j, n <= i} a_in e'(theta_n),
/// a_in = l_n (n < i) or c_i (n = i); the dot products e'(theta_a) . e'(theta_b) =
/// cos(theta_a - theta_b).
MatrixX closedFormMassMatrix(const PlanarChain& chain, const VectorX& q) {
  const int n = static_cast<int>(q.size());
  VectorX theta(n);
  double sum = 0;
  for (int i = 0; i < n; ++i) theta[i] = (sum += q[i]);
  MatrixX A = MatrixX::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    auto arm = [&](int k) { return k < i ? chain.l[k] : chain.c[i]; };
    for (int j = 0; j <= i; ++j)
      for (int k = 0; k <= i; ++k) {
        double dot = 0;  // r_ij . r_ik
        for (int a = j; a <= i; ++a)
          for (int b = k; b <= i; ++b) dot += arm(a) * arm(b) * std::cos(theta[a] - theta[b]);
        A(j, k) += chain.m[i] * dot + chain.I[i];  // rotation: Jw_i = [1 .. 1 (i+1 times) 0 ..]
      }
  }
  return A;
}

/// dA/dq_s of the closed form, by the same sums: d cos(theta_a - theta_b) / d q_s =
/// -sin(theta_a - theta_b) ([s <= a] - [s <= b]).
MatrixX closedFormMassMatrixDerivative(const PlanarChain& chain, const VectorX& q, int s) {
  const int n = static_cast<int>(q.size());
  VectorX theta(n);
  double sum = 0;
  for (int i = 0; i < n; ++i) theta[i] = (sum += q[i]);
  MatrixX dA = MatrixX::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    auto arm = [&](int k) { return k < i ? chain.l[k] : chain.c[i]; };
    for (int j = 0; j <= i; ++j)
      for (int k = 0; k <= i; ++k)
        for (int a = j; a <= i; ++a)
          for (int b = k; b <= i; ++b)
            dA(j, k) -= chain.m[i] * arm(a) * arm(b) * std::sin(theta[a] - theta[b]) *
                        ((s <= a ? 1.0 : 0.0) - (s <= b ? 1.0 : 0.0));
  }
  return dA;
}

/// b_i = sum_jk Gamma_ijk u_j u_k, Gamma_ijk = (dA_ij/dq_k + dA_ik/dq_j - dA_jk/dq_i) / 2
/// (Christoffel symbols of the first kind).
VectorX closedFormCoriolis(const PlanarChain& chain, const VectorX& q, const VectorX& u) {
  const int n = static_cast<int>(q.size());
  std::vector<MatrixX> dA;
  for (int s = 0; s < n; ++s) dA.push_back(closedFormMassMatrixDerivative(chain, q, s));
  VectorX b = VectorX::Zero(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        b[i] += 0.5 * (dA[k](i, j) + dA[j](i, k) - dA[i](j, k)) * u[j] * u[k];
  return b;
}

/// g_j = dV/dq_j, V = g sum_i m_i y_i, y_i = sum_{k<i} l_k sin theta_k + c_i sin theta_i.
VectorX closedFormGravity(const PlanarChain& chain, const VectorX& q) {
  const int n = static_cast<int>(q.size());
  VectorX theta(n);
  double sum = 0;
  for (int i = 0; i < n; ++i) theta[i] = (sum += q[i]);
  VectorX g = VectorX::Zero(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j)
      for (int a = j; a <= i; ++a)
        g[j] += kGravity * chain.m[i] * (a < i ? chain.l[a] : chain.c[i]) * std::cos(theta[a]);
  return g;
}

double maxAbs(const MatrixX& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("A, b and g of a planar two-link chain match the textbook closed form", "[skeleton]") {
  const PlanarChain chain{{0.8, 0.6}, {3.0, 2.0}, {0.35, 0.25}, {0.12, 0.07}};
  Skeleton skeleton(buildPlanarChain(chain));
  REQUIRE(skeleton.nq() == 2);
  REQUIRE(skeleton.nu() == 2);

  const VectorX q = (VectorX(2) << 0.4, -1.1).finished();
  const VectorX u = (VectorX(2) << 1.3, -0.7).finished();
  skeleton.setState(q, u);
  MatrixX A;
  VectorX b, g;
  skeleton.calcMassMatrix(A);
  skeleton.calcCoriolis(b);
  skeleton.calcGravity(g);

  // the explicit two-link forms (Spong et al. 2006, eq. 7.87-7.90 with our symbols)
  const double m1 = 3.0, m2 = 2.0, l1 = 0.8, c1 = 0.35, c2 = 0.25, I1 = 0.12, I2 = 0.07;
  const double c_2 = std::cos(q[1]), s_2 = std::sin(q[1]);
  MatrixX A_expected(2, 2);
  A_expected(0, 0) = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * c_2);
  A_expected(0, 1) = A_expected(1, 0) = I2 + m2 * (c2 * c2 + l1 * c2 * c_2);
  A_expected(1, 1) = I2 + m2 * c2 * c2;
  const double h = m2 * l1 * c2 * s_2;
  const VectorX b_expected = (VectorX(2) << -h * (2 * u[0] * u[1] + u[1] * u[1]), h * u[0] * u[0]).finished();
  const double t1 = std::cos(q[0]), t12 = std::cos(q[0] + q[1]);
  const VectorX g_expected =
      (VectorX(2) << kGravity * ((m1 * c1 + m2 * l1) * t1 + m2 * c2 * t12), kGravity * m2 * c2 * t12)
          .finished();

  CHECK(maxAbs(A - A_expected) <= kClosedFormTolerance * maxAbs(A_expected));
  CHECK(maxAbs(b - b_expected) <= kClosedFormTolerance * maxAbs(b_expected));
  CHECK(maxAbs(g - g_expected) <= kClosedFormTolerance * maxAbs(g_expected));
  // and the general chain sums reproduce the explicit two-link forms
  CHECK(maxAbs(closedFormMassMatrix(chain, q) - A_expected) <= 1e-14 * maxAbs(A_expected));
  CHECK(maxAbs(closedFormCoriolis(chain, q, u) - b_expected) <= 1e-14 * maxAbs(b_expected));
  CHECK(maxAbs(closedFormGravity(chain, q) - g_expected) <= 1e-14 * maxAbs(g_expected));
}

TEST_CASE("A, b and g of a planar three-link chain match the Lagrangian closed form", "[skeleton]") {
  const PlanarChain chain{{0.5, 0.45, 0.3}, {4.0, 2.5, 1.2}, {0.2, 0.22, 0.12}, {0.09, 0.05, 0.02}};
  Skeleton skeleton(buildPlanarChain(chain));
  for (const auto& [q1, q2, q3] : {std::tuple{0.0, 0.0, 0.0}, std::tuple{0.7, -0.4, 1.9},
                                    std::tuple{-2.1, 2.5, -0.9}}) {
    const VectorX q = (VectorX(3) << q1, q2, q3).finished();
    const VectorX u = (VectorX(3) << 0.9, -1.7, 2.3).finished();
    skeleton.setState(q, u);
    MatrixX A;
    VectorX b, g;
    skeleton.calcMassMatrix(A);
    skeleton.calcCoriolis(b);
    skeleton.calcGravity(g);
    const MatrixX A_expected = closedFormMassMatrix(chain, q);
    const VectorX b_expected = closedFormCoriolis(chain, q, u);
    const VectorX g_expected = closedFormGravity(chain, q);
    INFO("q = " << q.transpose());
    CHECK(maxAbs(A - A_expected) <= kClosedFormTolerance * maxAbs(A_expected));
    CHECK(maxAbs(b - b_expected) <= kClosedFormTolerance * maxAbs(b_expected));
    CHECK(maxAbs(g - g_expected) <= kClosedFormTolerance * maxAbs(g_expected));

    // forward dynamics solves A u_dot + b + g = tau
    const VectorX tau = (VectorX(3) << 3.0, -1.0, 0.5).finished();
    VectorX udot;
    skeleton.calcAccelerations(tau, {}, udot);
    const VectorX expected_udot = A_expected.ldlt().solve(tau - b_expected - g_expected);
    CHECK(maxAbs(udot - expected_udot) <= kClosedFormTolerance * maxAbs(expected_udot));
    // and multiplyByMassMatrixInverse is A^-1
    VectorX x;
    skeleton.multiplyByMassMatrixInverse(tau, x);
    const VectorX expected_x = A_expected.ldlt().solve(tau);
    CHECK(maxAbs(x - expected_x) <= kClosedFormTolerance * maxAbs(expected_x));
  }
}

namespace {

/// A 3-D tree that uses every moving joint kind with rotated joint frames:
/// ground -free-> pelvis -ball-> thigh -custom-> shank -universal-> foot,
/// pelvis -planar-> arm -slider-> hand, pelvis -pin-> head, foot -weld-> toe.
/// The custom joint is SIMM-knee-like: rotation about z by the coordinate, translations
/// along x and y as splines of it.
Model buildEveryJointTree() {
  ModelData data;
  data.name = "every_joint";
  data.bodies = {makeBody("pelvis", 10, Vec3(0.02, 0.05, -0.01), Vec3(0.1, 0.08, 0.09), Vec3(0.005, -0.002, 0.001)),
                 makeBody("thigh", 7, Vec3(0, -0.2, 0.01), Vec3(0.12, 0.02, 0.11), Vec3(0.001, 0.002, -0.003)),
                 makeBody("shank", 3, Vec3(0.01, -0.18, 0), Vec3(0.05, 0.006, 0.05)),
                 makeBody("foot", 1, Vec3(0.05, -0.02, 0.0), Vec3(0.002, 0.004, 0.004)),
                 makeBody("toe", 0.2, Vec3(0.02, 0, 0), Vec3(1e-4, 1e-4, 1e-4)),
                 makeBody("arm", 2, Vec3(0, -0.15, 0.02), Vec3(0.02, 0.003, 0.02)),
                 makeBody("hand", 0.5, Vec3(0.03, 0, 0), Vec3(5e-4, 5e-4, 5e-4)),
                 makeBody("head", 4, Vec3(0, 0.1, 0), Vec3(0.02, 0.02, 0.02))};
  using M = MotionType;
  data.joints.push_back(makeJoint("root", JointKind::Free, "ground", "pelvis", frame(Vec3(0, 1, 0), Vec3(0.1, 0.2, -0.3)),
                                  frame(Vec3::Zero()),
                                  {makeCoordinate("root_rx", M::Rotational, 0.2), makeCoordinate("root_ry", M::Rotational, -0.3),
                                   makeCoordinate("root_rz", M::Rotational, 0.4), makeCoordinate("root_x", M::Translational, 0.1),
                                   makeCoordinate("root_y", M::Translational, 0.9), makeCoordinate("root_z", M::Translational, -0.2)}));
  data.joints.push_back(makeJoint("hip", JointKind::Ball, "pelvis", "thigh", frame(Vec3(0, -0.1, 0.1), Vec3(0.0, 0.3, 0.1)),
                                  frame(Vec3(0, 0.02, 0), Vec3(0.1, 0, 0)),
                                  {makeCoordinate("hip_rx", M::Rotational, 0.3), makeCoordinate("hip_ry", M::Rotational, 0.1),
                                   makeCoordinate("hip_rz", M::Rotational, -0.5)}));
  Joint knee = makeJoint("knee", JointKind::Custom, "thigh", "shank", frame(Vec3(0, -0.4, 0), Vec3(0, 0, 0.05)),
                         frame(Vec3::Zero()), {makeCoordinate("knee_angle", M::Rotational, -0.6)});
  knee.spatial[0].axis = Vec3::UnitZ();
  knee.spatial[0].coordinate = "knee_angle";
  knee.spatial[0].function = Function::linear(1.0, 0.0);
  knee.spatial[1].function = Function::constant(0.0);  // default axes x: a dead, parallel axis
  knee.spatial[2].function = Function::constant(0.0);
  knee.spatial[3].axis = Vec3::UnitX();
  knee.spatial[3].coordinate = "knee_angle";
  knee.spatial[3].function = Function::naturalCubicSpline({-2.0, -1.0, 0.0, 0.5}, {-0.004, -0.002, 0.0, 0.001});
  knee.spatial[4].axis = Vec3::UnitY();
  knee.spatial[4].coordinate = "knee_angle";
  knee.spatial[4].function = Function::naturalCubicSpline({-2.0, -1.0, 0.0, 0.5}, {-0.42, -0.41, -0.40, -0.402});
  knee.spatial[5].axis = Vec3::UnitZ();
  knee.spatial[5].function = Function::constant(0.0);
  data.joints.push_back(knee);
  data.joints.push_back(makeJoint("ankle", JointKind::Universal, "shank", "foot", frame(Vec3(0, -0.4, 0), Vec3(0, 0.2, 0)),
                                  frame(Vec3(-0.03, 0.02, 0)),
                                  {makeCoordinate("ankle_x", M::Rotational, 0.2), makeCoordinate("ankle_y", M::Rotational, -0.1)}));
  data.joints.push_back(makeJoint("toe_weld", JointKind::Weld, "foot", "toe", frame(Vec3(0.12, -0.03, 0), Vec3(0, 0, 0.3)),
                                  frame(Vec3::Zero()), {}));
  data.joints.push_back(makeJoint("shoulder", JointKind::Planar, "pelvis", "arm", frame(Vec3(0, 0.3, 0.15), Vec3(0.4, 0, 0)),
                                  frame(Vec3(0, 0.01, 0)),
                                  {makeCoordinate("arm_rz", M::Rotational, 0.7), makeCoordinate("arm_x", M::Translational, 0.02),
                                   makeCoordinate("arm_y", M::Translational, -0.01)}));
  data.joints.push_back(makeJoint("wrist", JointKind::Slider, "arm", "hand", frame(Vec3(0, -0.3, 0), Vec3(0, 0, -1.2)),
                                  frame(Vec3::Zero()), {makeCoordinate("hand_slide", M::Translational, 0.05)}));
  data.joints.push_back(makeJoint("neck", JointKind::Pin, "pelvis", "head", frame(Vec3(0, 0.4, 0), Vec3(0, 0.5, 0)),
                                  frame(Vec3(0, -0.05, 0)), {makeCoordinate("neck_angle", M::Rotational, 0.25)}));
  return Model(data);
}

/// q moved along the direction of u for a time step h: q + h * N(q) u (then the
/// quaternions are renormalised by Simbody when positions are computed).
VectorX advance(Skeleton& skeleton, const VectorX& q, const VectorX& u, double h) {
  skeleton.setState(q, u);
  VectorX qdot;
  skeleton.calcQDot(qdot);
  return q + h * qdot;
}

}  // namespace

TEST_CASE("station Jacobians match central differences of station positions", "[skeleton]") {
  Skeleton skeleton(buildEveryJointTree());
  REQUIRE(skeleton.nu() == 6 + 3 + 1 + 2 + 3 + 1 + 1);
  REQUIRE(skeleton.nq() == skeleton.nu() + 2);  // two quaternions
  const VectorX q0 = skeleton.defaultQ();
  const int nu = skeleton.nu();
  // central differences: truncation ~ h^2 |p'''| ~ 1e-12 m, round-off ~ 1e-16 / h ~ 1e-10
  // m/rad; 1e-8 is above both and far below the size of a wrong column (~0.1 m/rad)
  constexpr double kStep = 1e-6;
  constexpr double kJacobianTolerance = 1e-8;
  const Vec3 point(0.03, -0.02, 0.01);
  for (int body : {1, 2, 3, 4, 5, 6, 7, 8}) {
    skeleton.setState(q0, VectorX::Zero(nu));
    MatrixX J;
    skeleton.calcStationJacobian(body, point, J);
    REQUIRE(J.rows() == 3);
    REQUIRE(J.cols() == nu);
    for (int k = 0; k < nu; ++k) {
      const VectorX e = VectorX::Unit(nu, k);
      const VectorX q_plus = advance(skeleton, q0, e, kStep);
      const VectorX q_minus = advance(skeleton, q0, e, -kStep);
      skeleton.setState(q_plus, VectorX::Zero(nu));
      const Vec3 p_plus = skeleton.calcStationPosition(body, point);
      skeleton.setState(q_minus, VectorX::Zero(nu));
      const Vec3 p_minus = skeleton.calcStationPosition(body, point);
      const Vec3 column = (p_plus - p_minus) / (2 * kStep);
      INFO("body " << body << ", u " << k);
      CHECK((J.col(k) - column).norm() < kJacobianTolerance);
    }
  }
}

TEST_CASE("station, angular and mass-centre bias accelerations match differences of J(q) u",
          "[skeleton]") {
  Skeleton skeleton(buildEveryJointTree());
  const int nu = skeleton.nu();
  const VectorX q0 = skeleton.defaultQ();
  VectorX u(nu);
  for (int i = 0; i < nu; ++i) u[i] = 0.8 * std::sin(1.7 * i + 0.3);
  // J(q + h qdot) u - J(q - h qdot) u over 2h: truncation ~ h^2 ~ 1e-10, round-off
  // ~ 1e-16 / h ~ 1e-11 on terms of order 1 (m/s^2, rad/s^2)
  constexpr double kStep = 1e-5;
  constexpr double kBiasTolerance = 1e-7;
  const VectorX q_plus = advance(skeleton, q0, u, kStep);
  const VectorX q_minus = advance(skeleton, q0, u, -kStep);
  const Vec3 point(0.03, -0.02, 0.01);
  for (int body : {1, 2, 3, 4, 5, 6, 7, 8}) {
    MatrixX J_plus, J_minus, W_plus, W_minus;
    skeleton.setState(q_plus, u);
    skeleton.calcStationJacobian(body, point, J_plus);
    skeleton.calcBodyAngularJacobian(body, W_plus);
    skeleton.setState(q_minus, u);
    skeleton.calcStationJacobian(body, point, J_minus);
    skeleton.calcBodyAngularJacobian(body, W_minus);
    skeleton.setState(q0, u);
    const Vec3 station_expected = (J_plus - J_minus) * u / (2 * kStep);
    const Vec3 angular_expected = (W_plus - W_minus) * u / (2 * kStep);
    INFO("body " << body);
    CHECK((skeleton.calcStationBiasAcceleration(body, point) - station_expected).norm() < kBiasTolerance);
    CHECK((skeleton.calcBodyAngularBiasAcceleration(body) - angular_expected).norm() < kBiasTolerance);
    // the velocity queries agree with their Jacobians
    MatrixX J, W;
    skeleton.calcStationJacobian(body, point, J);
    skeleton.calcBodyAngularJacobian(body, W);
    CHECK((skeleton.calcStationVelocity(body, point) - J * u).norm() < 1e-12);
    CHECK((skeleton.calcBodyAngularVelocity(body) - W * u).norm() < 1e-12);
  }
  MatrixX C_plus, C_minus, C;
  skeleton.setState(q_plus, u);
  skeleton.calcCenterOfMassJacobian(C_plus);
  skeleton.setState(q_minus, u);
  skeleton.calcCenterOfMassJacobian(C_minus);
  skeleton.setState(q0, u);
  CHECK((skeleton.calcCenterOfMassBiasAcceleration() - (C_plus - C_minus) * u / (2 * kStep)).norm() <
        kBiasTolerance);
  // and the mass-centre Jacobian is the derivative of the mass centre
  skeleton.calcCenterOfMassJacobian(C);
  const VectorX q_a = advance(skeleton, q0, u, 1e-6);
  const VectorX q_b = advance(skeleton, q0, u, -1e-6);
  skeleton.setState(q_a, u);
  const Vec3 com_a = skeleton.calcCenterOfMass();
  skeleton.setState(q_b, u);
  const Vec3 com_b = skeleton.calcCenterOfMass();
  CHECK(((com_a - com_b) / 2e-6 - C * u).norm() < 1e-8);
  CHECK(skeleton.totalMass() == Approx(10 + 7 + 3 + 1 + 0.2 + 2 + 0.5 + 4).epsilon(1e-15));
}

namespace {

/// Integrates the skeleton's Simbody system from its working state to t_end with
/// Runge-Kutta-Merson (error control and constraint projection by Simbody), calling
/// `check(state)` at every reporting time step.
template <class Check>
SimTK::State integrateWithSimbody(const Skeleton& skeleton, double t_end, double accuracy,
                                  double report_interval, Check check) {
  const SimTK::MultibodySystem& system = SkeletonSimbodyAccess::getSystem(skeleton);
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(accuracy);
  integrator.setConstraintTolerance(accuracy);
  SimTK::TimeStepper stepper(system, integrator);
  SimTK::State state = SkeletonSimbodyAccess::getState(skeleton);
  state.setTime(0);
  stepper.initialize(state);
  for (double t = report_interval; t <= t_end + 1e-12; t += report_interval) {
    stepper.stepTo(t);
    check(integrator.getState());
  }
  return integrator.getState();
}

VectorX toEigen(const SimTK::Vector& v) {
  VectorX out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
  return out;
}

}  // namespace

TEST_CASE("a passive double pendulum conserves energy under Simbody's integrator", "[skeleton]") {
  const PlanarChain chain{{1.0, 0.8}, {1.5, 1.0}, {0.5, 0.4}, {0.1, 0.05}};
  Skeleton skeleton(buildPlanarChain(chain));
  skeleton.setState((VectorX(2) << 1.2, -0.5).finished(), (VectorX(2) << 0.0, 2.0).finished());
  const double energy0 = skeleton.calcEnergy();
  // the closed form: kinetic u^T A u / 2 plus potential g sum m_i y_i
  MatrixX A;
  skeleton.calcMassMatrix(A);
  const VectorX u0 = skeleton.u();
  const double y1 = 0.5 * std::sin(1.2), y2 = std::sin(1.2) + 0.4 * std::sin(0.7);
  CHECK(energy0 == Approx(0.5 * u0.dot(A * u0) + kGravity * (1.5 * y1 + 1.0 * y2)).epsilon(1e-12));

  // RK-Merson at accuracy 1e-10 over 10 s (about 5 periods of chaotic-range motion)
  // keeps the energy error near 1e-9 relative; 1e-6 is the stated requirement
  constexpr double kEnergyDrift = 1e-6;
  double worst = 0;
  Skeleton probe(buildPlanarChain(chain));
  integrateWithSimbody(skeleton, 10.0, 1e-10, 0.5, [&](const SimTK::State& state) {
    probe.setState(toEigen(state.getQ()), toEigen(state.getU()));
    worst = std::max(worst, std::fabs(probe.calcEnergy() - energy0) / std::fabs(energy0));
  });
  CHECK(worst < kEnergyDrift);
  // and the motion was not trivial
  CHECK(std::fabs(probe.q()[0] - 1.2) > 1e-2);
}

namespace {

/// Two pins on one body chain (ground -pin q1-> a -pin q2-> b) and a slider on ground
/// (ground -slider s-> c); coupler s = f(q1) with a nonlinear spline, q2 locked.
ModelData buildCoupledData() {
  ModelData data;
  data.name = "coupled";
  data.bodies = {makeBody("a", 2, Vec3(0.3, 0, 0), Vec3(0.01, 0.02, 0.03)),
                 makeBody("b", 1, Vec3(0.2, 0, 0), Vec3(0.01, 0.01, 0.01)),
                 makeBody("c", 0.7, Vec3(0, 0, 0), Vec3(0.001, 0.001, 0.001))};
  using M = MotionType;
  data.joints.push_back(makeJoint("j1", JointKind::Pin, "ground", "a", frame(Vec3::Zero()), frame(Vec3::Zero()),
                                  {makeCoordinate("q1", M::Rotational, 0.3, 1.5)}));
  data.joints.push_back(makeJoint("j2", JointKind::Pin, "a", "b", frame(Vec3(0.6, 0, 0)), frame(Vec3::Zero()),
                                  {makeCoordinate("q2", M::Rotational, -0.4)}));
  data.joints.push_back(makeJoint("j3", JointKind::Slider, "ground", "c", frame(Vec3(0, 0, 0.5)), frame(Vec3::Zero()),
                                  {makeCoordinate("s", M::Translational, 0.0)}));
  CoordinateCouplerConstraint coupler;
  coupler.name = "s_of_q1";
  coupler.dependent = "s";
  coupler.independent = "q1";
  coupler.function = Function::naturalCubicSpline({-2, -1, 0, 1, 2}, {0.3, -0.1, 0.05, 0.2, -0.25});
  data.couplers.push_back(coupler);
  data.joints[1].coordinates[0].locked = true;
  return data;
}

}  // namespace

TEST_CASE("a coordinate coupler and a lock hold to 1e-9 during a Simbody simulation", "[skeleton]") {
  const ModelData data = buildCoupledData();
  const Function& f = data.couplers[0].function;
  Skeleton skeleton{Model(data)};
  REQUIRE(skeleton.numConstraintEquations() == 2);  // the coupler and the lock
  // the defaults violate the coupler (s = 0, f(0.3) != 0): project first
  CHECK(std::fabs(skeleton.calcConstraintErrors()[0]) > 1e-3);
  CHECK(skeleton.project(1e-12));
  const int q1 = skeleton.coordinateQIndex(0), q2 = skeleton.coordinateQIndex(1),
            s = skeleton.coordinateQIndex(2);
  CHECK(std::fabs(skeleton.q()[s] - f.calcValue(skeleton.q()[q1])) < 1e-11);
  CHECK(skeleton.q()[q2] == Approx(-0.4).margin(1e-12));
  CHECK(skeleton.calcConstraintErrors().cwiseAbs().maxCoeff() < 1e-11);
  CHECK_FALSE(skeleton.project(1e-12));  // already on the manifold

  // the forward dynamics respects the constraints at the acceleration level:
  // s_ddot = f'(q1) q1_ddot + f''(q1) q1_dot^2, q2_ddot = 0
  VectorX udot;
  skeleton.calcAccelerations(VectorX::Zero(3), {}, udot);
  const FunctionValue fv = f.calcDerivatives(skeleton.q()[q1]);
  const double q1dot = skeleton.u()[skeleton.coordinateUIndex(0)];
  CHECK(udot[skeleton.coordinateUIndex(2)] ==
        Approx(fv.d1 * udot[skeleton.coordinateUIndex(0)] + fv.d2 * q1dot * q1dot).margin(1e-9));
  CHECK(std::fabs(udot[skeleton.coordinateUIndex(1)]) < 1e-9);

  // a tight integration keeps both on the manifold (constraint tolerance 1e-10)
  constexpr double kConstraintHold = 1e-9;
  double worst = 0;
  integrateWithSimbody(skeleton, 2.0, 1e-10, 0.05, [&](const SimTK::State& state) {
    worst = std::max(worst, std::fabs(state.getQ()[s] - f.calcValue(state.getQ()[q1])));
    worst = std::max(worst, std::fabs(state.getQ()[q2] + 0.4));
  });
  CHECK(worst < kConstraintHold);
}

TEST_CASE("weld and point constraints close loops and project onto their manifold", "[skeleton]") {
  // a four-bar-like loop: two pendulums whose tips are joined by a point constraint,
  // and a third body welded to the second pendulum
  ModelData data;
  data.name = "loops";
  data.bodies = {makeBody("left", 1, Vec3(0, -0.5, 0), Vec3(0.02, 0.001, 0.02)),
                 makeBody("right", 1, Vec3(0, -0.5, 0), Vec3(0.02, 0.001, 0.02)),
                 makeBody("free", 0.5, Vec3::Zero(), Vec3(0.001, 0.001, 0.001))};
  using M = MotionType;
  data.joints.push_back(makeJoint("jl", JointKind::Ball, "ground", "left", frame(Vec3(-0.3, 0, 0)), frame(Vec3::Zero()),
                                  {makeCoordinate("l_x", M::Rotational, 0.0), makeCoordinate("l_y", M::Rotational, 0.0),
                                   makeCoordinate("l_z", M::Rotational, 0.3)}));
  data.joints.push_back(makeJoint("jr", JointKind::Pin, "ground", "right", frame(Vec3(0.3, 0, 0)), frame(Vec3::Zero()),
                                  {makeCoordinate("r_z", M::Rotational, 0.2)}));
  data.joints.push_back(makeJoint("jf", JointKind::Free, "ground", "free", frame(Vec3::Zero()), frame(Vec3::Zero()),
                                  {makeCoordinate("f_rx", M::Rotational), makeCoordinate("f_ry", M::Rotational),
                                   makeCoordinate("f_rz", M::Rotational), makeCoordinate("f_x", M::Translational),
                                   makeCoordinate("f_y", M::Translational), makeCoordinate("f_z", M::Translational)}));
  PointConstraint point;
  point.name = "tips";
  point.body1 = "left";
  point.point1 = Vec3(0.3, -1.0, 0);
  point.body2 = "right";
  point.point2 = Vec3(-0.3, -1.0, 0);
  data.points.push_back(point);
  WeldConstraint weld;
  weld.name = "glue";
  weld.body1 = "right";
  weld.frame1 = frame(Vec3(0, -0.3, 0.1), Vec3(0.2, 0, 0));
  weld.body2 = "free";
  weld.frame2 = frame(Vec3::Zero());
  data.welds.push_back(weld);
  Skeleton skeleton{Model(data)};
  REQUIRE(skeleton.numConstraintEquations() == 3 + 6);
  CHECK(skeleton.calcConstraintErrors().cwiseAbs().maxCoeff() > 1e-2);
  CHECK(skeleton.project(1e-12));
  CHECK(skeleton.calcConstraintErrors().cwiseAbs().maxCoeff() < 1e-11);
  const Vec3 tip_left = skeleton.calcStationPosition(1, point.point1);
  const Vec3 tip_right = skeleton.calcStationPosition(2, point.point2);
  CHECK((tip_left - tip_right).norm() < 1e-11);
  const BodyPose glued = skeleton.bodyPose(3);
  CHECK((glued.p_GB - skeleton.calcStationPosition(2, weld.frame1.position)).norm() < 1e-11);
  VectorX udot;
  skeleton.calcAccelerations(VectorX::Zero(skeleton.nu()), {}, udot);
  // the tips' relative acceleration vanishes: J_rel udot + bias_rel = 0
  MatrixX J_left, J_right;
  skeleton.calcStationJacobian(1, point.point1, J_left);
  skeleton.calcStationJacobian(2, point.point2, J_right);
  const Vec3 relative = (J_left - J_right) * udot + skeleton.calcStationBiasAcceleration(1, point.point1) -
                        skeleton.calcStationBiasAcceleration(2, point.point2);
  CHECK(relative.norm() < 1e-9);
}

namespace {

Eigen::Matrix3d rotationAbout(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// R = Rx(a) Ry(b) Rz(c), the model's body-fixed X-Y-Z convention.
Eigen::Matrix3d bodyFixedXYZ(const Vec3& angles) {
  return rotationAbout(Vec3::UnitX(), angles[0]) * rotationAbout(Vec3::UnitY(), angles[1]) *
         rotationAbout(Vec3::UnitZ(), angles[2]);
}

/// Ground -joint-> body "b"; F on ground rotated and offset, M on b offset and rotated.
struct OneJoint {
  FrameOffset F = frame(Vec3(0.1, 0.2, -0.3), Vec3(0.3, -0.2, 0.5));
  FrameOffset M = frame(Vec3(-0.05, 0.02, 0.04), Vec3(-0.1, 0.4, 0.2));
  /// X_GB = X_GF X_FM X_MB with X_MB = X_BM^-1.
  BodyPose expectedPose(const Eigen::Matrix3d& R_FM, const Vec3& p_FM) const {
    const Eigen::Matrix3d R_GF = bodyFixedXYZ(F.orientation), R_BM = bodyFixedXYZ(M.orientation);
    BodyPose pose;
    pose.R_GB = R_GF * R_FM * R_BM.transpose();
    pose.p_GB = F.position + R_GF * (p_FM - R_FM * R_BM.transpose() * M.position);
    return pose;
  }
  Skeleton build(JointKind kind, std::vector<Coordinate> coordinates,
                 const std::array<SpatialAxis, 6>* spatial = nullptr) const {
    ModelData data;
    data.name = "one_joint";
    data.bodies = {makeBody("b", 1.0, Vec3(0.01, 0.02, 0.03), Vec3(0.01, 0.012, 0.014))};
    Joint joint = makeJoint("j", kind, "ground", "b", F, M, std::move(coordinates));
    if (spatial) joint.spatial = *spatial;
    data.joints.push_back(joint);
    return Skeleton{Model(data)};
  }
};

// the pose is built from products of a few rotations: round-off only
constexpr double kPoseTolerance = 1e-14;

void checkPose(const BodyPose& actual, const BodyPose& expected) {
  CHECK((actual.R_GB - expected.R_GB).cwiseAbs().maxCoeff() < kPoseTolerance);
  CHECK((actual.p_GB - expected.p_GB).cwiseAbs().maxCoeff() < kPoseTolerance);
}

}  // namespace

TEST_CASE("every joint kind builds and maps its coordinates as documented", "[skeleton]") {
  using M = MotionType;
  const OneJoint setup;
  SECTION("weld: no coordinates, M coincides with F") {
    Skeleton s = setup.build(JointKind::Weld, {});
    CHECK(s.nq() == 0);
    checkPose(s.bodyPose(1), setup.expectedPose(Eigen::Matrix3d::Identity(), Vec3::Zero()));
  }
  SECTION("pin: rotation by q about F's z") {
    Skeleton s = setup.build(JointKind::Pin, {makeCoordinate("a", M::Rotational, 0.8, 0.3)});
    REQUIRE(s.nq() == 1);
    CHECK(s.coordinateQIndex(0) == 0);
    CHECK(s.coordinateValue(0) == 0.8);
    CHECK(s.coordinateSpeed(0) == 0.3);
    checkPose(s.bodyPose(1), setup.expectedPose(rotationAbout(Vec3::UnitZ(), 0.8), Vec3::Zero()));
    // angular velocity u along F's z, in ground
    CHECK((s.calcBodyAngularVelocity(1) - 0.3 * bodyFixedXYZ(setup.F.orientation).col(2)).norm() < 1e-14);
  }
  SECTION("slider: translation by exactly q along F's x") {
    Skeleton s = setup.build(JointKind::Slider, {makeCoordinate("x", M::Translational, 0.37)});
    checkPose(s.bodyPose(1), setup.expectedPose(Eigen::Matrix3d::Identity(), Vec3(0.37, 0, 0)));
    const Vec3 origin0 = s.bodyPose(1).p_GB;
    s.setState((VectorX(1) << 0.37 + 0.25).finished(), VectorX::Zero(1));
    CHECK((s.bodyPose(1).p_GB - origin0 - 0.25 * bodyFixedXYZ(setup.F.orientation).col(0)).norm() < 1e-15);
  }
  SECTION("universal: rotation about F's x, then about the new y") {
    Skeleton s = setup.build(JointKind::Universal,
                             {makeCoordinate("a", M::Rotational, 0.4), makeCoordinate("b", M::Rotational, -0.7)});
    checkPose(s.bodyPose(1), setup.expectedPose(rotationAbout(Vec3::UnitX(), 0.4) * rotationAbout(Vec3::UnitY(), -0.7),
                                                Vec3::Zero()));
  }
  SECTION("planar: rotation about F's z, translation along F's x and y") {
    Skeleton s = setup.build(JointKind::Planar, {makeCoordinate("a", M::Rotational, 0.6),
                                                 makeCoordinate("x", M::Translational, 0.2),
                                                 makeCoordinate("y", M::Translational, -0.3)});
    checkPose(s.bodyPose(1), setup.expectedPose(rotationAbout(Vec3::UnitZ(), 0.6), Vec3(0.2, -0.3, 0)));
  }
  SECTION("ball: the X-Y-Z defaults become a unit quaternion, u is w_FM in F") {
    const Vec3 angles(0.3, -0.5, 1.1);
    Skeleton s = setup.build(JointKind::Ball, {makeCoordinate("rx", M::Rotational, angles[0], 0.2),
                                               makeCoordinate("ry", M::Rotational, angles[1], -0.1),
                                               makeCoordinate("rz", M::Rotational, angles[2], 0.4)});
    REQUIRE(s.nq() == 4);
    REQUIRE(s.nu() == 3);
    for (int c = 0; c < 3; ++c) {
      CHECK(s.coordinateQIndex(c) == -1);
      CHECK(s.coordinateUIndex(c) == c);
      CHECK(s.coordinateValue(c) == Approx(angles[c]).margin(1e-14));
    }
    const Eigen::Quaterniond quaternion(bodyFixedXYZ(angles));
    const VectorX q = s.defaultQ();
    const Eigen::Vector4d expected_q(quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z());
    const double sign = q[0] * quaternion.w() >= 0 ? 1.0 : -1.0;  // q and -q: one rotation
    CHECK((q - sign * expected_q).cwiseAbs().maxCoeff() < 1e-15);
    checkPose(s.bodyPose(1), setup.expectedPose(bodyFixedXYZ(angles), Vec3::Zero()));
    const Vec3 w_F(0.2, -0.1, 0.4);
    CHECK((s.calcBodyAngularVelocity(1) - bodyFixedXYZ(setup.F.orientation) * w_F).norm() < 1e-14);
  }
  SECTION("free: quaternion then translation in F; u is w_FM then v_FM, both in F") {
    const Vec3 angles(-0.2, 0.3, 0.1);
    Skeleton s = setup.build(JointKind::Free, {makeCoordinate("rx", M::Rotational, angles[0]),
                                               makeCoordinate("ry", M::Rotational, angles[1]),
                                               makeCoordinate("rz", M::Rotational, angles[2]),
                                               makeCoordinate("x", M::Translational, 0.5, 1.0),
                                               makeCoordinate("y", M::Translational, -0.6, 2.0),
                                               makeCoordinate("z", M::Translational, 0.7, 3.0)});
    REQUIRE(s.nq() == 7);
    REQUIRE(s.nu() == 6);
    for (int c = 3; c < 6; ++c) {
      CHECK(s.coordinateQIndex(c) == c + 1);
      CHECK(s.coordinateUIndex(c) == c);
    }
    checkPose(s.bodyPose(1), setup.expectedPose(bodyFixedXYZ(angles), Vec3(0.5, -0.6, 0.7)));
    // M's origin moves with v_FM = (1, 2, 3) in F
    const Vec3 m_origin_in_b = -bodyFixedXYZ(setup.M.orientation).transpose() * Vec3::Zero() + setup.M.position;
    CHECK((s.calcStationVelocity(1, m_origin_in_b) - bodyFixedXYZ(setup.F.orientation) * Vec3(1, 2, 3)).norm() < 1e-14);
  }
  SECTION("custom: a constant rotation may be parallel to a driven one") {
    std::array<SpatialAxis, 6> spatial;
    spatial[0].axis = Vec3(0, 0, 1);
    spatial[0].coordinate = "a";
    spatial[1].axis = Vec3(0, 0, 1);
    spatial[1].function = Function::constant(0.2);
    for (int i = 2; i < 6; ++i) spatial[i].function = Function::constant(0.0);
    Skeleton s = setup.build(JointKind::Custom, {makeCoordinate("a", M::Rotational, 0.5)}, &spatial);
    checkPose(s.bodyPose(1), setup.expectedPose(rotationAbout(Vec3::UnitZ(), 0.7), Vec3::Zero()));
  }
  SECTION("custom: OpenSim spatial transform, later rotation axes turn with earlier ones") {
    std::array<SpatialAxis, 6> spatial;
    spatial[0].axis = Vec3(0, 0, 1);
    spatial[0].coordinate = "flex";
    spatial[0].function = Function::linear(2.0, 0.1);
    spatial[1].axis = Vec3(1, 0, 0);
    spatial[1].coordinate = "abd";
    spatial[1].function = Function::linear(1.0, 0.0);
    spatial[2].axis = Vec3(0, 1, 0);
    spatial[2].function = Function::constant(0.25);  // a constant, live rotation
    spatial[3].axis = Vec3(1, 0, 0);
    spatial[3].coordinate = "flex";
    spatial[3].function = Function::polynomial({0.1, -0.2, 0.03});  // 0.1 x^2 - 0.2 x + 0.03
    spatial[4].axis = Vec3(0, 1, 0);
    spatial[4].function = Function::constant(-0.4);
    spatial[5].axis = Vec3(0, 1, 0);  // dead and parallel to translation2: replaced
    spatial[5].function = Function::constant(0.0);
    Skeleton s = setup.build(JointKind::Custom,
                             {makeCoordinate("flex", M::Rotational, 0.5), makeCoordinate("abd", M::Rotational, -0.2)},
                             &spatial);
    REQUIRE(s.nq() == 2);
    const double flex = 0.5, abd = -0.2;
    const Eigen::Matrix3d R_FM = rotationAbout(Vec3::UnitZ(), 2 * flex + 0.1) * rotationAbout(Vec3::UnitX(), abd) *
                                 rotationAbout(Vec3::UnitY(), 0.25);
    const Vec3 p_FM(0.1 * flex * flex - 0.2 * flex + 0.03, -0.4, 0);
    checkPose(s.bodyPose(1), setup.expectedPose(R_FM, p_FM));
  }
}

TEST_CASE("a 34-dof tree builds, realizes and gives a finite symmetric positive definite A",
          "[skeleton]") {
  // the NDEBUG header-layout crash (docs/architecture.md) hit realizeTopology() on a 34-DOF tree
  ModelData data;
  data.name = "tree34";
  using M = MotionType;
  auto add = [&](const std::string& name, const std::string& parent, JointKind kind, Vec3 where,
                 std::vector<Coordinate> coordinates) {
    data.bodies.push_back(makeBody(name, 2.0, Vec3(0, -0.1, 0), Vec3(0.02, 0.01, 0.02)));
    data.joints.push_back(makeJoint(name + "_joint", kind, parent, name, frame(where, Vec3(0.1, 0.0, 0.2)),
                                    frame(Vec3::Zero()), std::move(coordinates)));
  };
  auto coords = [&](const std::string& prefix, std::vector<M> motions) {
    std::vector<Coordinate> out;
    for (std::size_t i = 0; i < motions.size(); ++i)
      out.push_back(makeCoordinate(prefix + std::to_string(i), motions[i], 0.1 * (i + 1)));
    return out;
  };
  const M R = M::Rotational, T = M::Translational;
  add("pelvis", "ground", JointKind::Free, Vec3(0, 1, 0), coords("pelvis", {R, R, R, T, T, T}));
  for (const std::string side : {"l", "r"}) {
    add("thigh_" + side, "pelvis", JointKind::Ball, Vec3(0, -0.1, side == "l" ? -0.1 : 0.1), coords("hip_" + side, {R, R, R}));
    add("shank_" + side, "thigh_" + side, JointKind::Pin, Vec3(0, -0.4, 0), coords("knee_" + side, {R}));
    add("foot_" + side, "shank_" + side, JointKind::Universal, Vec3(0, -0.4, 0), coords("ankle_" + side, {R, R}));
    add("upper_" + side, "torso", JointKind::Ball, Vec3(0, 0.3, side == "l" ? -0.2 : 0.2), coords("shoulder_" + side, {R, R, R}));
    add("fore_" + side, "upper_" + side, JointKind::Pin, Vec3(0, -0.3, 0), coords("elbow_" + side, {R}));
    add("hand_" + side, "fore_" + side, JointKind::Universal, Vec3(0, -0.25, 0), coords("wrist_" + side, {R, R}));
    if (side == "l") add("torso", "pelvis", JointKind::Ball, Vec3(0, 0.2, 0), coords("lumbar", {R, R, R}));
  }
  add("head", "torso", JointKind::Pin, Vec3(0, 0.4, 0), coords("neck", {R}));
  Skeleton skeleton{Model(data)};
  REQUIRE(skeleton.nu() == 34);
  REQUIRE(skeleton.nq() == 34 + 6);  // five ball quaternions and the free one: one extra q each
  VectorX u(34);
  for (int i = 0; i < 34; ++i) u[i] = 0.3 * std::cos(i);
  skeleton.setState(skeleton.defaultQ(), u);
  MatrixX A;
  skeleton.calcMassMatrix(A);
  REQUIRE(A.allFinite());
  CHECK((A - A.transpose()).cwiseAbs().maxCoeff() < 1e-12 * A.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<MatrixX> eigen(A);
  CHECK(eigen.eigenvalues().minCoeff() > 0);
  // the O(n) inverse agrees with the explicit matrix
  VectorX v = VectorX::LinSpaced(34, -1, 1), x;
  skeleton.multiplyByMassMatrixInverse(v, x);
  CHECK((A * x - v).norm() < 1e-10 * v.norm());
  // and forward dynamics is consistent with A, b, g
  VectorX b, g, udot;
  skeleton.calcCoriolis(b);
  skeleton.calcGravity(g);
  skeleton.calcAccelerations(VectorX::Zero(34), {}, udot);
  CHECK((A * udot + b + g).norm() < 1e-9 * (b.norm() + g.norm()));
}

TEST_CASE("point forces act through J^T in forward dynamics and as generalized forces",
          "[skeleton]") {
  Skeleton skeleton(buildEveryJointTree());
  const int nu = skeleton.nu();
  VectorX u(nu);
  for (int i = 0; i < nu; ++i) u[i] = 0.5 * std::cos(0.9 * i);
  skeleton.setState(skeleton.defaultQ(), u);
  const std::vector<PointForce> forces{{3, Vec3(0.02, -0.1, 0.0), Vec3(10, -5, 3)},
                                       {7, Vec3(0.01, 0, 0.02), Vec3(-2, 4, 1)},
                                       {3, Vec3(-0.02, 0.05, 0.01), Vec3(0, 0, -6)}};
  VectorX tau_points;
  skeleton.calcGeneralizedForces(forces, tau_points);
  VectorX expected = VectorX::Zero(nu);
  for (const PointForce& force : forces) {
    MatrixX J;
    skeleton.calcStationJacobian(force.body, force.point_in_body, J);
    expected += J.transpose() * force.force_in_ground;
  }
  CHECK((tau_points - expected).norm() < 1e-12 * expected.norm());

  // A u_dot + b + g = tau + J^T F (no constraints in this tree)
  MatrixX A;
  VectorX b, g, udot;
  skeleton.calcMassMatrix(A);
  skeleton.calcCoriolis(b);
  skeleton.calcGravity(g);
  const VectorX tau = VectorX::LinSpaced(nu, -2, 3);
  skeleton.calcAccelerations(tau, forces, udot);
  CHECK((A * udot + b + g - tau - tau_points).norm() < 1e-10 * (tau + tau_points - g).norm());
  // a second call with no point forces does not keep the old ones
  VectorX udot_free;
  skeleton.calcAccelerations(tau, {}, udot_free);
  CHECK((A * udot_free + b + g - tau).norm() < 1e-10 * (tau - g).norm());
}

TEST_CASE("a locked ball joint keeps its default rotation", "[skeleton]") {
  using M = MotionType;
  const OneJoint setup;
  std::vector<Coordinate> coordinates{makeCoordinate("rx", M::Rotational, 0.3), makeCoordinate("ry", M::Rotational, -0.2),
                                      makeCoordinate("rz", M::Rotational, 0.5)};
  for (Coordinate& c : coordinates) c.locked = true;
  Skeleton s = setup.build(JointKind::Ball, coordinates);
  REQUIRE(s.numConstraintEquations() == 3);
  CHECK(s.calcConstraintErrors().cwiseAbs().maxCoeff() < 1e-14);
  VectorX udot;
  s.calcAccelerations(VectorX::Constant(3, 2.0), {}, udot);  // torques and gravity
  CHECK(udot.cwiseAbs().maxCoeff() < 1e-10);
  // moved off the lock, projection brings it back
  VectorX q = s.defaultQ();
  q[1] += 0.01;
  s.setState(q, VectorX::Zero(3));
  CHECK(s.calcConstraintErrors().cwiseAbs().maxCoeff() > 1e-3);
  CHECK(s.project(1e-12));
  for (int c = 0; c < 3; ++c) CHECK(s.coordinateValue(c) == Approx(coordinates[c].default_value).margin(1e-10));
}

TEST_CASE("custom joint bias terms are exact for any assignment of coordinates to axes",
          "[skeleton]") {
  // Simbody's FunctionBased mobilizer got variants 1 and 3 wrong (0.77 rad/s^2 angular
  // bias error at these speeds); see spatial_transform_mobilizer.h
  constexpr double kStep = 1e-5;           // truncation ~h^2, round-off ~1e-16/h: ~1e-10
  constexpr double kBiasTolerance = 1e-8;  // m/s^2, rad/s^2, N m

  using M = MotionType;
  const OneJoint setup;
  for (int variant = 0; variant < 4; ++variant) {
    std::array<SpatialAxis, 6> spatial;
    spatial[0].axis = Vec3(0, 0, 1);
    spatial[1].axis = Vec3(1, 0, 0);
    spatial[2].axis = Vec3(0, 1, 0);
    std::vector<Coordinate> coordinates;
    if (variant == 0) {  // two rotations of one coordinate
      spatial[0].coordinate = "a";
      spatial[1].coordinate = "a";
      spatial[1].function = Function::polynomial({0.5, 0.3, 0.0});
      spatial[2].function = Function::constant(0.0);
      coordinates = {makeCoordinate("a", M::Rotational, 0.4)};
    } else if (variant == 1) {  // rotation1 by the second mobility
      spatial[0].coordinate = "b";
      spatial[1].coordinate = "a";
      spatial[2].function = Function::constant(0.0);
      coordinates = {makeCoordinate("a", M::Rotational, 0.4), makeCoordinate("b", M::Rotational, -0.3)};
    } else if (variant == 3) {  // Holzbaur shoulder pattern: rotation3 = -rotation1's coordinate
      spatial[0].coordinate = "a";
      spatial[1].coordinate = "b";
      spatial[2].coordinate = "a";
      spatial[2].function = Function::linear(-1.0, 0.0);
      coordinates = {makeCoordinate("a", M::Rotational, 0.4), makeCoordinate("b", M::Rotational, -0.3)};
    } else {  // three rotations, natural order
      spatial[0].coordinate = "a";
      spatial[1].coordinate = "b";
      spatial[2].coordinate = "c";
      coordinates = {makeCoordinate("a", M::Rotational, 0.4), makeCoordinate("b", M::Rotational, -0.3),
                     makeCoordinate("c", M::Rotational, 0.7)};
    }
    for (int i = 3; i < 6; ++i) spatial[i].function = Function::constant(0.0);
    spatial[3].axis = Vec3(1, 0, 0);
    spatial[4].axis = Vec3(0, 1, 0);
    spatial[5].axis = Vec3(0, 0, 1);
    Skeleton s = setup.build(JointKind::Custom, coordinates, &spatial);
    const int nu = s.nu();
    const VectorX q0 = s.defaultQ();
    const VectorX u = VectorX::LinSpaced(nu, 0.7, -1.1);
    const double h = kStep;
    MatrixX Jp, Jm, Wp, Wm;
    s.setState(q0 + h * u, u);
    s.calcStationJacobian(1, Vec3(0.1, 0.2, 0.3), Jp);
    s.calcBodyAngularJacobian(1, Wp);
    s.setState(q0 - h * u, u);
    s.calcStationJacobian(1, Vec3(0.1, 0.2, 0.3), Jm);
    s.calcBodyAngularJacobian(1, Wm);
    s.setState(q0, u);
    const Vec3 fd = (Jp - Jm) * u / (2 * h), wfd = (Wp - Wm) * u / (2 * h);
    INFO("variant " << variant);
    CHECK((s.calcStationBiasAcceleration(1, Vec3(0.1, 0.2, 0.3)) - fd).norm() < kBiasTolerance);
    CHECK((s.calcBodyAngularBiasAcceleration(1) - wfd).norm() < kBiasTolerance);
    // Coriolis b against Christoffel symbols of central differences of A (nq = nu here)
    std::vector<MatrixX> dA;
    for (int k = 0; k < nu; ++k) {
      MatrixX A_plus, A_minus;
      s.setState(q0 + h * VectorX::Unit(nu, k), u);
      s.calcMassMatrix(A_plus);
      s.setState(q0 - h * VectorX::Unit(nu, k), u);
      s.calcMassMatrix(A_minus);
      dA.push_back((A_plus - A_minus) / (2 * h));
    }
    s.setState(q0, u);
    VectorX b, b_expected = VectorX::Zero(nu);
    s.calcCoriolis(b);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nu; ++j)
        for (int k = 0; k < nu; ++k) b_expected[i] += 0.5 * (dA[k](i, j) + dA[j](i, k) - dA[i](j, k)) * u[j] * u[k];
    CHECK((b - b_expected).norm() < kBiasTolerance);
  }
}

// Skeleton::newWorkspace: one Simbody system, two working states. Independent computation:
// the closed-form A(q) of the planar chain at each skeleton's own q, and a Skeleton built
// afresh at the workspace's state.
TEST_CASE("a workspace shares the skeleton's system but not its working state", "[skeleton][workspace]") {
  const PlanarChain chain{{0.3, 0.25, 0.2}, {2.0, 1.5, 0.6}, {0.15, 0.12, 0.08}, {0.02, 0.015, 0.004}};
  const Model model = buildPlanarChain(chain);
  Skeleton plant(model);
  const VectorX q_plant = (VectorX(3) << 0.3, -0.5, 0.9).finished();
  const VectorX u_plant = (VectorX(3) << 0.4, 0.1, -0.2).finished();
  plant.setState(q_plant, u_plant);
  VectorX udot_before;
  plant.calcAccelerations(VectorX::Zero(3), {}, udot_before);

  const std::unique_ptr<Skeleton> controller = plant.newWorkspace();
  CHECK(controller->q() == q_plant);  // starts at the skeleton's state
  CHECK(controller->u() == u_plant);
  // the controller perturbs its own state and applies its own forces
  const VectorX q_other = (VectorX(3) << -1.1, 1.4, 0.2).finished();
  controller->setState(q_other, VectorX::Zero(3));
  VectorX udot_other;
  controller->calcAccelerations((VectorX(3) << 5.0, -2.0, 1.0).finished(), {}, udot_other);
  MatrixX A_other, A_plant;
  controller->calcMassMatrix(A_other);
  plant.calcMassMatrix(A_plant);
  CHECK((A_other - closedFormMassMatrix(chain, q_other)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((A_plant - closedFormMassMatrix(chain, q_plant)).cwiseAbs().maxCoeff() < 1e-12);
  // the plant's working state is untouched: its q, u, the applied forces it holds (none),
  // and so its accelerations, bit for bit
  CHECK(plant.q() == q_plant);
  CHECK(SkeletonSimbodyAccess::getState(plant).getQ()[1] == q_plant[1]);
  VectorX udot_after;
  plant.calcAccelerations(VectorX::Zero(3), {}, udot_after);
  CHECK(udot_after == udot_before);
  // the workspace computes what a skeleton of its own computes
  Skeleton fresh(model);
  fresh.setState(q_other, VectorX::Zero(3));
  VectorX udot_fresh;
  fresh.calcAccelerations((VectorX(3) << 5.0, -2.0, 1.0).finished(), {}, udot_fresh);
  CHECK(udot_other == udot_fresh);
}
