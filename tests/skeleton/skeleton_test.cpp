// Skeleton: the Simbody system of a Model and its dynamics and kinematics queries.
//
// Closed forms are the textbook planar-chain Lagrangian (e.g. Spong, Hutchinson,
// Vidyasagar 2006, Robot Modeling and Control, sec. 7.4, two-link; extended here link by
// link). Independent checks: finite differences of positions and Jacobians, energy
// conservation and constraint satisfaction under Simbody's own integrator.

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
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
