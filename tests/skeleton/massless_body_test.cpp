// Massless bodies (mass 0, inertia 0): allowed where the mass matrix stays positive
// definite, refused with the bodies named where it does not (lib/skeleton/
// mass_matrix_check.cpp), and diagnosed when a simulation meets a singular mass matrix.
//
// Independent computations: the same chain with the massless body's welded child lumped
// onto it (one rigid body, no massless body: its mass properties transformed by the weld
// here, not by the library), the textbook two-link planar Lagrangian (Spong, Hutchinson,
// Vidyasagar 2006, Robot Modeling and Control, sec. 7.4, with the second link's centre
// of mass off its axis), and a universal joint against the two pins through a massless
// gimbal that form it.

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

#include "io/model_xml.h"
#include "model/model.h"
#include "sim/simulation.h"
#include "skeleton/skeleton.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

constexpr double kGravity = 9.80665;
// Simbody's recursions against each other and against the closed form: a few round-offs
// per body on quantities of order 1 (see skeleton_test.cpp)
constexpr double kTolerance = 1e-10;

Body makeBody(const std::string& name, double mass, Vec3 com, Vec3 moments, Vec3 products = Vec3::Zero()) {
  Body b;
  b.name = name;
  b.mass = mass;
  b.mass_center = com;
  b.inertia_moments = moments;
  b.inertia_products = products;
  return b;
}

Coordinate makeCoordinate(const std::string& name, MotionType motion = MotionType::Rotational) {
  Coordinate c;
  c.name = name;
  c.motion = motion;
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

Joint makeJoint(const std::string& name, JointKind kind, const std::string& parent, const std::string& child,
                FrameOffset in_parent, std::vector<Coordinate> coordinates, FrameOffset in_child = FrameOffset()) {
  Joint j;
  j.name = name;
  j.kind = kind;
  j.parent_body = parent;
  j.child_body = child;
  j.frame_in_parent = in_parent;
  j.frame_in_child = in_child;
  j.coordinates = std::move(coordinates);
  return j;
}

double relativeDifference(const MatrixX& a, const MatrixX& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

// Two-link leg in the x-y plane, gravity -y: hip pin at ground, thigh, knee at
// (l1, 0, 0) on the thigh. The knee moves a massless "shank_frame"; the shank (with the
// mass) is welded to it at p, turned by theta about z (an OpenSim walker knee: a custom
// joint moving a massless body, the tibia welded to it).
struct Leg {
  double m1 = 7.5, c1 = 0.18, I1 = 0.11, l1 = 0.42;  // thigh: kg, m (com on x), kg m^2 (zz)
  double m2 = 3.2, cx = 0.17, I2 = 0.045;           // shank: kg, com on its x (m), kg m^2 (zz)
  Vec3 p = Vec3(0.03, -0.02, 0);                    // weld position on shank_frame, m
  double theta = 0.35;                              // weld rotation about z, rad
  Vec3 shank_other_moments = Vec3(0.004, 0.043, 0);  // Ixx, Iyy of the shank (Izz = I2)
};

Joint kneeJoint(const Leg& leg, const std::string& child, bool custom) {
  if (!custom)
    return makeJoint("knee", JointKind::Pin, "thigh", child, frame(Vec3(leg.l1, 0, 0)), {makeCoordinate("knee_angle")});
  // OpenSim walker-knee style: rotation about z plus translations that follow the angle
  Joint j = makeJoint("knee", JointKind::Custom, "thigh", child, frame(Vec3(leg.l1, 0, 0)),
                      {makeCoordinate("knee_angle", MotionType::Coupled)});
  j.spatial[0].axis = Vec3::UnitZ();
  j.spatial[0].coordinate = "knee_angle";
  j.spatial[0].function = Function::linear(1.0, 0.0);
  j.spatial[1].axis = Vec3::UnitX();
  j.spatial[1].function = Function::constant(0.0);
  j.spatial[2].axis = Vec3::UnitY();
  j.spatial[2].function = Function::constant(0.0);
  j.spatial[3].axis = Vec3::UnitX();
  j.spatial[3].coordinate = "knee_angle";
  j.spatial[3].function = Function::polynomial({0.004, -0.01, 0.002});
  j.spatial[4].axis = Vec3::UnitY();
  j.spatial[4].coordinate = "knee_angle";
  j.spatial[4].function = Function::polynomial({-0.003, 0.006, -0.001});
  j.spatial[5].axis = Vec3::UnitZ();
  j.spatial[5].function = Function::constant(0.0);
  return j;
}

ModelData legWithMasslessBody(const Leg& leg, bool custom_knee) {
  ModelData d;
  d.name = "leg_massless";
  d.gravity = Vec3(0, -kGravity, 0);
  d.bodies.push_back(makeBody("thigh", leg.m1, Vec3(leg.c1, 0, 0), Vec3(0.02, 0.1, leg.I1)));
  d.bodies.push_back(makeBody("shank_frame", 0, Vec3::Zero(), Vec3::Zero()));
  d.bodies.push_back(makeBody("shank", leg.m2, Vec3(leg.cx, 0, 0),
                              Vec3(leg.shank_other_moments.x(), leg.shank_other_moments.y(), leg.I2)));
  d.joints.push_back(makeJoint("hip", JointKind::Pin, "ground", "thigh", frame(Vec3::Zero()), {makeCoordinate("hip_angle")}));
  d.joints.push_back(kneeJoint(leg, "shank_frame", custom_knee));
  d.joints.push_back(makeJoint("shank_weld", JointKind::Weld, "shank_frame", "shank",
                               frame(leg.p, Vec3(0, 0, leg.theta)), {}));
  return d;
}

// The same leg with the shank lumped onto the knee's child: its mass centre and central
// inertia carried through the weld (X = (Rz(theta), p)) into the knee child's frame.
ModelData legLumped(const Leg& leg, bool custom_knee) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(leg.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d I = Vec3(leg.shank_other_moments.x(), leg.shank_other_moments.y(), leg.I2).asDiagonal();
  const Eigen::Matrix3d I_lumped = R * I * R.transpose();
  ModelData d;
  d.name = "leg_lumped";
  d.gravity = Vec3(0, -kGravity, 0);
  d.bodies.push_back(makeBody("thigh", leg.m1, Vec3(leg.c1, 0, 0), Vec3(0.02, 0.1, leg.I1)));
  d.bodies.push_back(makeBody("shank", leg.m2, leg.p + R * Vec3(leg.cx, 0, 0), I_lumped.diagonal(),
                              Vec3(I_lumped(0, 1), I_lumped(0, 2), I_lumped(1, 2))));
  d.joints.push_back(makeJoint("hip", JointKind::Pin, "ground", "thigh", frame(Vec3::Zero()), {makeCoordinate("hip_angle")}));
  d.joints.push_back(kneeJoint(leg, "shank", custom_knee));
  return d;
}

// The planar two-link closed form with the second centre of mass at distance d2, angle
// delta in the knee's child frame: A udot + b + g = tau.
void closedFormLeg(const Leg& leg, const Eigen::Vector2d& q, const Eigen::Vector2d& u, Eigen::Matrix2d& A,
                   Eigen::Vector2d& b, Eigen::Vector2d& g) {
  const Vec3 r = leg.p + Eigen::AngleAxisd(leg.theta, Eigen::Vector3d::UnitZ()) * Vec3(leg.cx, 0, 0);
  const double d2 = std::hypot(r.x(), r.y()), delta = std::atan2(r.y(), r.x());
  const double phi = q[1] + delta;
  const double a22 = leg.I2 + leg.m2 * d2 * d2;
  const double a12 = a22 + leg.m2 * leg.l1 * d2 * std::cos(phi);
  const double a11 = leg.I1 + leg.m1 * leg.c1 * leg.c1 + leg.m2 * leg.l1 * leg.l1 + 2 * a12 - a22;
  A << a11, a12, a12, a22;
  const double h = leg.m2 * leg.l1 * d2 * std::sin(phi);
  b << -h * (2 * u[0] * u[1] + u[1] * u[1]), h * u[0] * u[0];
  const double g2 = leg.m2 * kGravity * d2 * std::cos(q[0] + phi);
  g << (leg.m1 * leg.c1 + leg.m2 * leg.l1) * kGravity * std::cos(q[0]) + g2, g2;
}

struct Dynamics {
  MatrixX A;
  VectorX b, g, udot;
};

Dynamics dynamicsAt(Skeleton& skeleton, const VectorX& q, const VectorX& u, const VectorX& tau) {
  Dynamics out;
  skeleton.setState(q, u);
  skeleton.calcMassMatrix(out.A);
  skeleton.calcCoriolis(out.b);
  skeleton.calcGravity(out.g);
  skeleton.calcAccelerations(tau, {}, out.udot);
  return out;
}

void requireSameDynamics(const Dynamics& x, const Dynamics& y) {
  CHECK(relativeDifference(x.A, y.A) < kTolerance);
  CHECK(relativeDifference(x.b, y.b) < kTolerance);
  CHECK(relativeDifference(x.g, y.g) < kTolerance);
  CHECK(relativeDifference(x.udot, y.udot) < kTolerance);
}

// the number after "at t = " in a message (NaN when absent)
double timeInMessage(const std::string& message) {
  const std::string key = "at t = ";
  const size_t at = message.find(key);
  return at == std::string::npos ? std::nan("") : std::stod(message.substr(at + key.size()));
}

}  // namespace

TEST_CASE("a body of mass 0 and inertia 0 is valid; negative, non-finite or inertia without mass is not",
          "[model][massless]") {
  auto model = [](const std::string& body) {
    return R"(<myospace_model version="1" name="m">
  <bodies>
    )" + body + R"(
    <body name="b" mass="1" inertia="0.1 0.1 0.1"/>
  </bodies>
  <joints>
    <joint name="j" kind="pin" parent="ground" child="a"><coordinate name="q"/></joint>
    <joint name="k" kind="weld" parent="a" child="b"/>
  </joints>
</myospace_model>)";
  };
  const Model ok = parseModelXml(model(R"(<body name="a" mass="0" inertia="0 0 0"/>)"), "m.xml");
  CHECK(ok.bodies()[0].mass == 0);
  REQUIRE_THROWS_WITH(parseModelXml(model(R"(<body name="a" mass="-1" inertia="0 0 0"/>)"), "m.xml"),
                      Contains("m.xml:3: <body name=\"a\">: mass = -1 kg; must be >= 0"));
  REQUIRE_THROWS_WITH(parseModelXml(model(R"(<body name="a" mass="0" inertia="0.01 0.01 0.01"/>)"), "m.xml"),
                      Contains("m.xml:3: <body name=\"a\">: mass = 0 kg with inertia moments") &&
                          Contains("a massless body has no inertia"));
  ModelData data = parseModelDataXml(model(R"(<body name="a" mass="0" inertia="0 0 0"/>)"), "m.xml");
  data.bodies[0].mass = std::nan("");
  REQUIRE_THROWS_WITH(Model(data), Contains("<body name=\"a\">: mass = nan kg: must be finite"));
}

TEST_CASE("a massless body between a pin and a weld gives the lumped chain's dynamics and the closed form",
          "[skeleton][massless]") {
  const Leg leg;
  Skeleton massless(Model(legWithMasslessBody(leg, false)));
  Skeleton lumped(Model(legLumped(leg, false)));
  REQUIRE(massless.nu() == 2);
  REQUIRE(lumped.nu() == 2);
  const std::vector<Eigen::Vector2d> poses{{0.3, -0.7}, {-1.1, 1.9}, {2.5, 0.05}};
  const Eigen::Vector2d u(1.3, -2.1), tau(4.0, -1.5);
  for (const Eigen::Vector2d& q : poses) {
    const Dynamics x = dynamicsAt(massless, q, u, tau);
    const Dynamics y = dynamicsAt(lumped, q, u, tau);
    requireSameDynamics(x, y);
    Eigen::Matrix2d A;
    Eigen::Vector2d b, g;
    closedFormLeg(leg, q, u, A, b, g);
    const Eigen::Vector2d udot = A.ldlt().solve(tau - b - g);
    CHECK(relativeDifference(x.A, A) < kTolerance);
    CHECK(relativeDifference(x.b, b) < kTolerance);
    CHECK(relativeDifference(x.g, g) < kTolerance);
    CHECK(relativeDifference(x.udot, udot) < kTolerance);
  }
  CHECK(massless.totalMass() == Approx(leg.m1 + leg.m2).epsilon(1e-15));
  CHECK((massless.calcCenterOfMass() - lumped.calcCenterOfMass()).norm() < 1e-14);
}

TEST_CASE("a massless body moved by a walker-knee custom joint gives the lumped chain's dynamics",
          "[skeleton][massless]") {
  const Leg leg;
  Skeleton massless(Model(legWithMasslessBody(leg, true)));
  Skeleton lumped(Model(legLumped(leg, true)));
  const Eigen::Vector2d u(-0.8, 2.4), tau(-3.0, 2.0);
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.2, -0.4), Eigen::Vector2d(-0.6, -1.9)})
    requireSameDynamics(dynamicsAt(massless, q, u, tau), dynamicsAt(lumped, q, u, tau));
}

TEST_CASE("two pins through a massless gimbal move as the universal joint they form", "[skeleton][massless]") {
  const Body link = makeBody("link", 2.4, Vec3(0.1, -0.3, 0.05), Vec3(0.05, 0.012, 0.047), Vec3(0.002, -0.001, 0.003));
  ModelData pins;
  pins.name = "pins";
  pins.bodies = {makeBody("gimbal", 0, Vec3::Zero(), Vec3::Zero()), link};
  // pin 1 about ground x (its z turned onto x), pin 2 about the gimbal's y
  const FrameOffset z_to_x = frame(Vec3::Zero(), Vec3(0, kPi / 2, 0));
  const FrameOffset z_to_y = frame(Vec3::Zero(), Vec3(-kPi / 2, 0, 0));
  pins.joints.push_back(makeJoint("abduction", JointKind::Pin, "ground", "gimbal", z_to_x, {makeCoordinate("q1")}, z_to_x));
  pins.joints.push_back(makeJoint("flexion", JointKind::Pin, "gimbal", "link", z_to_y, {makeCoordinate("q2")}, z_to_y));
  ModelData universal;
  universal.name = "universal";
  universal.bodies = {link};
  universal.joints.push_back(makeJoint("joint", JointKind::Universal, "ground", "link", frame(Vec3::Zero()),
                                       {makeCoordinate("q1"), makeCoordinate("q2")}));
  Skeleton split(Model(std::move(pins)));
  Skeleton whole(Model(std::move(universal)));
  const Eigen::Vector2d u(0.9, -1.7), tau(0.5, 2.5);
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.4, -0.3), Eigen::Vector2d(-1.2, 1.1)}) {
    requireSameDynamics(dynamicsAt(split, q, u, tau), dynamicsAt(whole, q, u, tau));
    CHECK((split.bodyPose(2).R_GB - whole.bodyPose(1).R_GB).cwiseAbs().maxCoeff() < 1e-14);
  }
}

TEST_CASE("a terminal massless body is refused with the body, its joint and file:line named",
          "[skeleton][massless]") {
  auto arm = [](const std::string& wrist) {
    return R"(<myospace_model version="1" name="arm">
  <bodies>
    <body name="forearm" mass="1.2" mass_center="0.15 0 0" inertia="0.001 0.01 0.01"/>
    <body name="hand" mass="0" inertia="0 0 0"/>
  </bodies>
  <joints>
    <joint name="elbow" kind="pin" parent="ground" child="forearm"><coordinate name="elbow_flexion"/></joint>
    )" + wrist + R"(
  </joints>
</myospace_model>)";
  };
  const Model pinned = parseModelXml(arm(R"(<joint name="wrist" kind="pin" parent="forearm" child="hand">
      <frame_in_parent position="0.3 0 0"/><coordinate name="wrist_flexion"/></joint>)"),
                                     "arm.xml");
  REQUIRE_THROWS_AS(Skeleton(pinned), InputError);
  REQUIRE_THROWS_WITH(Skeleton(pinned),
                      Contains("arm.xml:4: <body name=\"hand\">: the mass matrix at the default pose is not "
                               "positive definite") &&
                          Contains("coordinates wrist_flexion can move body \"hand\" while every body with mass "
                                   "stays still") &&
                          Contains("massless body \"hand\" (pin joint \"wrist\", line 4) has no body with mass "
                                   "further out: a massless body at the end of a chain must be welded to its parent"));

  // welded, the same massless body is a frame on the forearm: allowed, no inertia added
  const Model welded = parseModelXml(arm(R"(<joint name="wrist" kind="weld" parent="forearm" child="hand">
      <frame_in_parent position="0.3 0 0"/></joint>)"),
                                     "arm.xml");
  Skeleton skeleton(welded);
  MatrixX A;
  skeleton.calcMassMatrix(A);
  REQUIRE(A.rows() == 1);
  CHECK(A(0, 0) == Approx(0.01 + 1.2 * 0.15 * 0.15).epsilon(1e-14));
  CHECK_FALSE(skeleton.findMassMatrixSingularity().has_value());
}

TEST_CASE("a massless body whose freedom no body with mass takes up is refused", "[skeleton][massless]") {
  // two pins about the same axis with the massless body between them: the pair turns
  // the massless body while the shank stays still
  const std::string text = R"(<myospace_model version="1" name="knee">
  <bodies>
    <body name="femur" mass="8" mass_center="0 -0.2 0" inertia="0.1 0.02 0.1"/>
    <body name="tibia_wlkr" mass="0" inertia="0 0 0"/>
    <body name="tibia" mass="3" mass_center="0 -0.2 0" inertia="0.04 0.005 0.04"/>
  </bodies>
  <joints>
    <joint name="hip" kind="pin" parent="ground" child="femur"><coordinate name="hip_flexion"/></joint>
    <joint name="knee_a" kind="pin" parent="femur" child="tibia_wlkr">
      <frame_in_parent position="0 -0.4 0"/><coordinate name="knee_a_angle"/>
    </joint>
    <joint name="knee_b" kind="pin" parent="tibia_wlkr" child="tibia"><coordinate name="knee_b_angle"/></joint>
  </joints>
</myospace_model>)";
  const Model model = parseModelXml(text, "knee.xml");
  REQUIRE_THROWS_WITH(Skeleton(model),
                      Contains("knee.xml:4: <body name=\"tibia_wlkr\">: the mass matrix at the default pose is not "
                               "positive definite") &&
                          Contains("coordinates knee_a_angle, knee_b_angle can move body \"tibia_wlkr\"") &&
                          Contains("massless body \"tibia_wlkr\" (pin joint \"knee_a\", line 4) has freedom that no "
                                   "body with mass further out takes up"));

  // a body of mass but no inertia turning about its own centre of mass is singular too
  const std::string point_mass = R"(<myospace_model version="1" name="bead">
  <bodies><body name="bead" mass="1" inertia="0 0 0"/></bodies>
  <joints><joint name="spin" kind="pin" parent="ground" child="bead"><coordinate name="spin_angle"/></joint></joints>
</myospace_model>)";
  REQUIRE_THROWS_WITH(Skeleton(parseModelXml(point_mass, "bead.xml")),
                      Contains("bead.xml:2: <body name=\"bead\">") &&
                          Contains("body \"bead\" has mass but no inertia and spins about its centre of mass"));
}

TEST_CASE("a model whose every body is massless is refused before any integration", "[simulation][massless]") {
  const std::string text = R"(<myospace_model version="1" name="ghost">
  <bodies>
    <body name="upper" mass="0" inertia="0 0 0"/>
    <body name="lower" mass="0" inertia="0 0 0"/>
  </bodies>
  <joints>
    <joint name="shoulder" kind="pin" parent="ground" child="upper"><coordinate name="shoulder_angle"/></joint>
    <joint name="elbow" kind="pin" parent="upper" child="lower">
      <frame_in_parent position="0.3 0 0"/><coordinate name="elbow_angle"/>
    </joint>
  </joints>
</myospace_model>)";
  const Model model = parseModelXml(text, "ghost.xml");
  Scenario scenario;
  scenario.end_time = 0.1;
  REQUIRE_THROWS_AS(Simulation(model, scenario), InputError);
  REQUIRE_THROWS_WITH(Simulation(model, scenario),
                      Contains("ghost.xml:3: <body name=\"upper\">: the mass matrix at the default pose is not "
                               "positive definite") &&
                          Contains("every body is massless") &&
                          Contains("coordinates shoulder_angle, elbow_angle can move bodies \"upper\", \"lower\""));
}

TEST_CASE("a simulation that meets a singular mass matrix names the time and the bodies", "[simulation][massless]") {
  // a massless arm spins about z; a bead (mass, no inertia) slides out along it, at
  // r = max(q, 0): positive definite while q > 0, singular once the bead reaches the axis
  const std::string text = R"(<myospace_model version="1" name="bead_on_arm">
  <gravity value="0 0 0"/>
  <bodies>
    <body name="arm" mass="0" inertia="0 0 0"/>
    <body name="bead" mass="0.5" inertia="0 0 0"/>
  </bodies>
  <joints>
    <joint name="spin" kind="pin" parent="ground" child="arm"><coordinate name="spin_angle"/></joint>
    <joint name="reach" kind="custom" parent="arm" child="bead">
      <coordinate name="reach_q" motion="translational" default_value="0.3" default_speed="-1" range="-1 1"/>
      <translation1 axis="1 0 0" coordinate="reach_q"><piecewise_linear x="-1 0 1" y="0 0 1"/></translation1>
    </joint>
  </joints>
</myospace_model>)";
  const Model model = parseModelXml(text, "bead.xml");
  Scenario scenario;
  scenario.end_time = 0.5;
  scenario.output.rate = 100;
  Simulation simulation(model, scenario);  // positive definite at the default pose
  const Trajectory trajectory = simulation.run();
  REQUIRE_FALSE(trajectory.complete);
  INFO(trajectory.failure);
  CHECK_THAT(trajectory.failure, Contains("the mass matrix is not positive definite") &&
                                     Contains("bodies \"arm\", \"bead\"") &&
                                     Contains("massless body \"arm\" (pin joint \"spin\", line 4)"));
  // the bead reaches the axis at t = 0.3 s (constant speed: no force acts)
  const size_t at = trajectory.failure.find("the mass matrix");
  REQUIRE(at != std::string::npos);
  const double t = timeInMessage(trajectory.failure.substr(trajectory.failure.rfind("at t = ", at)));
  CHECK(t >= 0.3 - 1e-9);
  CHECK(t < 0.31);
}

// A body whose inertia Simbody refuses (allow_nonphysical_inertia: diagonal failing the
// triangle inequality, as Arnold2010's toes) on a locked pin moves rigidly with its parent;
// the skeleton carries the refused part on the parent. Independent computation: the pair
// lumped here into one rigid body (mass, centre of mass and inertia by the parallel-axis
// theorem at the locked pose, X_AB = X_PF Rz(q0) X_BM^-1 from Eigen rotations, not the
// library), on the same ball joint.
namespace {

Eigen::Matrix3d bodyFixedXYZ(const Vec3& o) {
  return (Eigen::AngleAxisd(o[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(o[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(o[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Matrix3d inertiaOf(const Body& b) {
  const Vec3& m = b.inertia_moments;
  const Vec3& p = b.inertia_products;
  Eigen::Matrix3d I;
  I << m[0], p[0], p[1], p[0], m[1], p[2], p[1], p[2], m[2];
  return I;
}

Eigen::Matrix3d parallelAxis(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

namespace {

// the carried pair against the lumped body, for a parent `upper`
void requireCarriedPairIsRigid(const Body& upper) {
  Body toes = makeBody("toes", 0.5, Vec3(0.05, -0.01, 0.02), Vec3(1e-4, 2e-4, 9e-4));
  toes.allow_nonphysical_inertia = true;
  REQUIRE_FALSE(isSimbodyValidInertia(toes.inertia_moments, toes.inertia_products));
  std::vector<Coordinate> ball{makeCoordinate("rx"), makeCoordinate("ry"), makeCoordinate("rz")};
  ball[0].default_value = 0.4;
  ball[1].default_value = -0.3;
  ball[2].default_value = 0.9;
  Coordinate mtp = makeCoordinate("mtp");
  mtp.default_value = 0.7;
  mtp.locked = true;
  const FrameOffset in_parent = frame(Vec3(0.2, 0.0, 0.0), Vec3(0.3, -0.4, 0.5));
  const FrameOffset in_child = frame(Vec3(0.01, 0.02, 0.03), Vec3(0.1, 0.0, 0.2));

  ModelData pair;
  pair.name = "pair";
  pair.gravity = Vec3(0, -kGravity, 0);
  pair.bodies = {upper, toes};
  pair.joints = {makeJoint("shoulder", JointKind::Ball, "ground", "upper", frame(Vec3(0, 1, 0)), ball),
                 makeJoint("mtp", JointKind::Pin, "upper", "toes", in_parent, {mtp}, in_child)};

  // X_AB = X_PF Rz(q0) X_BM^-1
  const Eigen::Matrix3d R_PF = bodyFixedXYZ(in_parent.orientation), R_BM = bodyFixedXYZ(in_child.orientation);
  const Eigen::Matrix3d R_AB = R_PF * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                               R_BM.transpose();
  const Vec3 p_AB = in_parent.position - R_AB * in_child.position;
  const Vec3 toes_com = p_AB + R_AB * toes.mass_center;
  const double mass = upper.mass + toes.mass;
  const Vec3 com = (upper.mass * upper.mass_center + toes.mass * toes_com) / mass;
  const Eigen::Matrix3d I = inertiaOf(upper) + parallelAxis(upper.mass, upper.mass_center - com) +
                            R_AB * inertiaOf(toes) * R_AB.transpose() + parallelAxis(toes.mass, toes_com - com);
  ModelData lumped;
  lumped.name = "lumped";
  lumped.gravity = pair.gravity;
  lumped.bodies = {makeBody("upper", mass, com, Vec3(I(0, 0), I(1, 1), I(2, 2)), Vec3(I(0, 1), I(0, 2), I(1, 2)))};
  lumped.joints = {pair.joints[0]};
  lumped.bodies[0].allow_nonphysical_inertia = true;  // the sum of a physical and a non-physical inertia

  Skeleton carried{Model(pair)};
  Skeleton rigid{Model(lumped)};
  REQUIRE(carried.nu() == 4);
  REQUIRE(rigid.nu() == 3);
  VectorX u = VectorX::Zero(4);
  u[carried.coordinateUIndex(0)] = 0.3;
  u[carried.coordinateUIndex(1)] = -0.2;
  u[carried.coordinateUIndex(2)] = 0.5;
  const Dynamics x = dynamicsAt(carried, carried.defaultQ(), u, VectorX::Zero(4));
  const Dynamics y = dynamicsAt(rigid, rigid.defaultQ(), Eigen::Vector3d(0.3, -0.2, 0.5), VectorX::Zero(3));
  const int mtp_u = carried.coordinateUIndex(3);
  std::vector<int> ball_u{carried.coordinateUIndex(0), carried.coordinateUIndex(1), carried.coordinateUIndex(2)};
  MatrixX A_ball(3, 3);
  VectorX udot_ball(3);
  for (int r = 0; r < 3; ++r) {
    udot_ball[r] = x.udot[ball_u[r]];
    for (int c = 0; c < 3; ++c) A_ball(r, c) = x.A(ball_u[r], ball_u[c]);
  }
  CHECK(relativeDifference(A_ball, y.A) < kTolerance);
  CHECK(relativeDifference(udot_ball, y.udot) < kTolerance);
  CHECK(std::abs(x.udot[mtp_u]) < kTolerance);  // the lock holds
  // the sphere alone (what a lenient import did) is a different body: the check above can fail
  const double diag = toes.inertia_moments.norm() / std::sqrt(3.0);
  CHECK((inertiaOf(toes) - diag * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4);
  CHECK((carried.calcCenterOfMass() - rigid.calcCenterOfMass()).norm() < 1e-14);
}

}  // namespace

TEST_CASE("an inertia Simbody refuses on a locked joint is carried by the parent: the rigid pair's dynamics",
          "[skeleton][inertia]") {
  SECTION("a heavy parent takes the refused inertia alone") {
    requireCarriedPairIsRigid(
        makeBody("upper", 2.0, Vec3(0.1, 0.02, 0.0), Vec3(0.02, 0.03, 0.04), Vec3(0.001, 0.0, 0.002)));
  }
  SECTION("a light parent, whose inertia alone cannot take it, takes most of the child's mass with it") {
    // 2e-4 + 3e-4 + (the refused part's -3.5e-4 .. -4.3e-4 on two axes) fails the test: the
    // parent needs the parallel-axis inertia of the moved mass (0.5 kg about 0.2 m away)
    requireCarriedPairIsRigid(makeBody("upper", 0.3, Vec3(0.1, 0.0, 0.0), Vec3(2e-4, 3e-4, 4e-4)));
  }
}

TEST_CASE("an inertia Simbody refuses is refused on a joint that moves", "[model][inertia]") {
  Body toes = makeBody("toes", 0.5, Vec3(0.05, 0, 0), Vec3(1e-4, 2e-4, 9e-4));
  toes.allow_nonphysical_inertia = true;
  ModelData data;
  data.name = "m";
  data.bodies = {makeBody("upper", 1.0, Vec3(0.1, 0, 0), Vec3(0.01, 0.01, 0.01)), toes};
  data.joints = {makeJoint("hip", JointKind::Pin, "ground", "upper", frame(Vec3::Zero()), {makeCoordinate("hip")}),
                 makeJoint("mtp", JointKind::Pin, "upper", "toes", frame(Vec3(0.2, 0, 0)), {makeCoordinate("mtp")})};
  REQUIRE_THROWS_WITH(Model(data), Contains("<body name=\"toes\">") && Contains("fail Simbody's inertia test") &&
                                       Contains("held rigid to its parent") && Contains("\"mtp\""));
  data.joints[1].coordinates[0].locked = true;
  CHECK_NOTHROW(Model(data));
}
