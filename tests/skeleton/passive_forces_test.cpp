// Passive force elements (model/force_elements.h, skeleton/passive_forces.cpp) and the
// point-on-line and constant-distance constraints.
//
// - Generalized forces of each element alone, f = A u_dot + b at gravity zero and without
//   constraints: closed forms (coordinate limit force, coordinate spring, point spring) on a
//   native model, and OpenSim 4.6's values for the four forces of OpenSim's BouncingBlock
//   (HuntCrossleyForce, PointToPointSpring, CoordinateLimitForce, BushingForce) at 12
//   sampled states each (validation/reference/generate_osim_forces.py, the same f = M u_dot
//   + b from OpenSim's calcResidualForceIgnoringConstraints).
// - Constraints in forward runs (CVODE at rtol 1e-8): a bead on a frictionless incline
//   (point on line: closed form x = g t^2 / 4) and a point-mass pendulum on a rod (constant
//   distance: the same motion as the pinned pendulum); the constraint errors stay at the
//   projection tolerance.

#include <catch2/catch.hpp>

#include <Simbody.h>

#include <cmath>
#include <string>
#include <vector>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "model/model_compare.h"
#include "model/scenario.h"
#include "sim/simulation.h"
#include "skeleton/skeleton.h"
#include "support/csv_table.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// f = A u_dot + b of the model's forces alone (gravity must be zero, no constraints)
VectorX generalizedForces(const Skeleton& skeleton) {
  VectorX udot, b;
  MatrixX A;
  skeleton.calcAccelerations(VectorX::Zero(skeleton.nu()), {}, udot);
  skeleton.calcMassMatrix(A);
  skeleton.calcCoriolis(b);
  return A * udot + b;
}

// A pendulum (pin, "angle") and a slider ("x") with a coordinate limit force on the angle,
// a coordinate spring on the slider and a point spring from ground to the pendulum.
const char* const kSpringsModel = R"(<myospace_model version="1" name="springs">
  <gravity value="0 0 0"/>
  <bodies>
    <body name="link" mass="2" mass_center="0 -0.3 0" inertia="0.02 0.01 0.03"/>
    <body name="cart" mass="3" inertia="0.1 0.1 0.1"/>
  </bodies>
  <joints>
    <joint name="hinge" kind="pin" parent="ground" child="link">
      <coordinate name="angle"/>
    </joint>
    <joint name="rail" kind="slider" parent="ground" child="cart">
      <coordinate name="x"/>
    </joint>
  </joints>
  <forces>
    <coordinate_limit name="angle_limit" coordinate="angle" upper_limit="0.5" lower_limit="-0.5"
        upper_stiffness="10" lower_stiffness="20" damping="0.3" transition="0.1"/>
    <coordinate_spring name="rail_spring" coordinate="x" stiffness="50" rest_value="0.2" viscosity="2"/>
    <point_spring name="tie" body1="ground" point1="0 1 0" body2="link" point2="0 -0.5 0"
        stiffness="100" rest_length="0.3"/>
  </forces>
</myospace_model>)";

// the quintic step of SimTK::Function::Step from 0 to 1 over [0, 1]
double quintic(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

}  // namespace

TEST_CASE("coordinate limit force, coordinate spring and point spring match their closed forms") {
  const Model model = parseModelXml(kSpringsModel, "springs.xml");
  Skeleton skeleton(model);
  const int qa = skeleton.coordinateQIndex(model.findCoordinateIndex("angle"));
  const int qx = skeleton.coordinateQIndex(model.findCoordinateIndex("x"));
  // round-off of A u_dot + b on forces of order 10 N m (kClosedFormTolerance of skeleton_test)
  constexpr double kTolerance = 1e-10;
  for (const double angle : {-0.7, -0.65, -0.55, -0.5, -0.2, 0.0, 0.3, 0.5, 0.52, 0.55, 0.58, 0.6, 0.9}) {
    for (const double speed : {-1.5, 0.0, 0.7}) {
      const double x = 0.1 + angle, xdot = 0.3 - speed;
      VectorX q = VectorX::Zero(skeleton.nq()), u = VectorX::Zero(skeleton.nu());
      q[qa] = angle;
      u[qa] = speed;
      q[qx] = x;
      u[qx] = xdot;
      skeleton.setState(q, u);
      const VectorX f = generalizedForces(skeleton);
      // OpenSim CoordinateLimitForce::calcLimitForce
      const double k_up = 10 * (angle <= 0.5 ? 0 : angle >= 0.6 ? 1 : quintic((angle - 0.5) / 0.1));
      const double k_lo = 20 * (angle >= -0.5 ? 0 : angle <= -0.6 ? 1 : 1 - quintic((angle + 0.6) / 0.1));
      const double limit = -k_up * (angle - 0.5) + k_lo * (-0.5 - angle) - 0.3 * (k_up / 10 + k_lo / 20) * speed;
      // the tie: tension 100 (d - 0.3) from the link's point toward (0, 1, 0)
      const Vec3 p(0.5 * std::sin(angle), -0.5 * std::cos(angle), 0), dp(0.5 * std::cos(angle), 0.5 * std::sin(angle), 0);
      const Vec3 to_anchor = Vec3(0, 1, 0) - p;
      const double d = to_anchor.norm();
      const double tie = 100 * (d - 0.3) * to_anchor.dot(dp) / d;
      INFO("angle " << angle << " speed " << speed);
      CHECK(f[qa] == Approx(limit + tie).margin(kTolerance * 100));
      CHECK(f[qx] == Approx(-50 * (x - 0.2) - 2 * xdot).margin(kTolerance * 100));
      if (angle >= -0.5 && angle <= 0.5) CHECK(limit == 0);
    }
  }
}

TEST_CASE("the coordinate limit force's potential energy is OpenSim's and its force is -dV/dq") {
  // only the limit: the tie and the rail spring removed
  ModelData data = parseModelDataXml(kSpringsModel, "springs.xml");
  data.forces.point_springs.clear();
  data.forces.coordinate_springs.clear();
  const Model model(data);
  Skeleton skeleton(model);
  const int qa = skeleton.coordinateQIndex(model.findCoordinateIndex("angle"));
  auto energy = [&](double angle) {
    VectorX q = VectorX::Zero(skeleton.nq()), u = VectorX::Zero(skeleton.nu());
    q[qa] = angle;
    skeleton.setState(q, u);
    return skeleton.calcEnergy();
  };
  CHECK(energy(0.3) == 0);
  // beyond the transition: K (-(2/14) dq^2 + delta^2 / 2)
  CHECK(energy(0.8) == Approx(10 * (-2.0 / 14.0 * 0.01 + 0.5 * 0.09)).epsilon(1e-14));
  for (const double angle : {0.53, 0.57, 0.75, -0.52, -0.58, -0.8}) {
    constexpr double h = 1e-6;  // central difference: error ~ h^2 V''' ~ 1e-10
    VectorX q = VectorX::Zero(skeleton.nq()), u = VectorX::Zero(skeleton.nu());
    q[qa] = angle;
    skeleton.setState(q, u);
    const double f = generalizedForces(skeleton)[qa];
    INFO("angle " << angle);
    CHECK(-(energy(angle + h) - energy(angle - h)) / (2 * h) == Approx(f).margin(1e-7));
  }
}

TEST_CASE("BouncingBlock's forces give OpenSim 4.6's generalized forces at sampled states") {
  MYO_REQUIRE_SHARED("models/opensim/BouncingBlock/bouncing_block.osim");
  const ModelData converted = convertOsim(test::sharedPath("models/opensim/BouncingBlock/bouncing_block.osim"));
  const test::CsvTable reference = test::readCsv(test::repoPath("validation/reference/opensim46_forces_bouncing_block.csv"));
  REQUIRE(reference.rows.size() == 48);
  std::map<std::string, double> worst;
  for (const std::vector<std::string>& row : reference.rows) {
    const std::string force = row[0];
    // the model with only this force, no gravity, no constraints (the reference's setting)
    ModelData data = converted;
    data.gravity.setZero();
    data.points_on_line.clear();
    ForceElements only;
    for (const ContactForce& c : data.forces.contacts)
      if (c.name == force) only.contacts.push_back(c);
    for (const PointSpring& s : data.forces.point_springs)
      if (s.name == force) only.point_springs.push_back(s);
    for (const CoordinateLimitForce& c : data.forces.coordinate_limits)
      if (c.name == force) only.coordinate_limits.push_back(c);
    for (Bushing b : data.forces.bushings)
      if (b.name == force) {
        // the reference's bushing: its frame on link1 moved and turned, every term nonzero
        b.frame2.position = Vec3(0.1, 0.45, -0.05);
        b.frame2.orientation = Vec3(0.3, -0.2, 0.5);
        b.rotational_stiffness = Vec3(10, 20, 30);
        b.translational_stiffness = Vec3(100, 200, 300);
        b.rotational_damping = Vec3(0.1, 0.2, 0.3);
        b.translational_damping = Vec3(1, 2, 3);
        only.bushings.push_back(b);
      }
    REQUIRE(!only.empty());
    data.forces = only;
    const Model model(data);
    Skeleton skeleton(model);
    REQUIRE(skeleton.nq() == 9);
    REQUIRE(skeleton.nu() == 8);
    std::vector<double> v;
    for (size_t i = 1; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    // OpenSim's block rotation is X-Y-Z angles; ours the quaternion (w x y z) of the same
    const SimTK::Quaternion quaternion =
        SimTK::Rotation(SimTK::BodyRotationSequence, v[0], SimTK::XAxis, v[1], SimTK::YAxis, v[2], SimTK::ZAxis)
            .convertRotationToQuaternion();
    VectorX q(9), u(8), expected(8);
    for (int i = 0; i < 4; ++i) q[i] = quaternion[i];
    for (int i = 0; i < 5; ++i) q[4 + i] = v[3 + i];
    for (int i = 0; i < 8; ++i) u[i] = v[8 + i], expected[i] = v[16 + i];
    skeleton.setState(q, u);
    const VectorX f = generalizedForces(skeleton);
    // round-off: both sides form M u_dot + b (|M u_dot| up to ~1e4 with contact), and the
    // reference's 15 digits: 1e-9 relative to the row's largest force
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    const double error = (f - expected).cwiseAbs().maxCoeff() / scale;
    worst[force] = std::max(worst[force], error);
    INFO(force << " q " << q.transpose() << "\nu " << u.transpose() << "\nours " << f.transpose()
               << "\nOpenSim " << expected.transpose());
    CHECK(error < 1e-9);
  }
  for (const auto& [force, error] : worst) WARN(force << ": worst |ours - OpenSim| / max|f| = " << error);
}

namespace {

// a bead (planar joint) held on the line y = -x by a point-on-line constraint, and a bob
// (planar joint) held 1 m from the origin by a constant-distance constraint, under gravity;
// a pinned point-mass pendulum of the same mass and length to compare the bob with
const char* const kConstraintsModel = R"(<myospace_model version="1" name="constraints">
  <bodies>
    <body name="bead" mass="0.5" inertia="0.001 0.001 0.001"/>
    <body name="bob" mass="2" inertia="0.01 0.01 0.01"/>
    <body name="pinned" mass="2" mass_center="0 -1 0" inertia="0 0 0"/>
  </bodies>
  <joints>
    <joint name="bead_joint" kind="planar" parent="ground" child="bead">
      <coordinate name="bead_rz"/><coordinate name="bead_x"/><coordinate name="bead_y"/>
    </joint>
    <joint name="bob_joint" kind="planar" parent="ground" child="bob">
      <coordinate name="bob_rz"/><coordinate name="bob_x" default_value="0.6"/><coordinate name="bob_y" default_value="-0.8"/>
    </joint>
    <joint name="pin" kind="pin" parent="ground" child="pinned">
      <coordinate name="pin_angle" default_value="0.643501108793284"/>
    </joint>
  </joints>
  <constraints>
    <point_on_line line_body="ground" follower_body="bead" line_direction="1 -1 0"/>
    <constant_distance name="rod" body1="ground" body2="bob" distance="1"/>
  </constraints>
</myospace_model>)";

}  // namespace

TEST_CASE("point-on-line and constant-distance constraints hold in a forward run and move as closed forms") {
  const Model model = parseModelXml(kConstraintsModel, "constraints.xml");
  Scenario scenario;
  scenario.end_time = 1.0;
  scenario.integrator.relative_tolerance = 1e-8;
  scenario.integrator.absolute_tolerance = 1e-8;
  Simulation simulation(model, scenario);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  const std::vector<double> bx = t.column("bead_x.q"), by = t.column("bead_y.q");
  const std::vector<double> ox = t.column("bob_x.q"), oy = t.column("bob_y.q"), angle = t.column("pin_angle.q");
  const double g = 9.80665;
  double line = 0, incline = 0, rod = 0, pendulum = 0;
  for (size_t r = 0; r < t.numRows(); ++r) {
    line = std::max(line, std::fabs(bx[r] + by[r]));
    incline = std::max(incline, std::fabs(bx[r] - g * t.times[r] * t.times[r] / 4));
    rod = std::max(rod, std::fabs(std::hypot(ox[r], oy[r]) - 1));
    pendulum = std::max(pendulum, std::hypot(ox[r] - std::sin(angle[r]), oy[r] + std::cos(angle[r])));
  }
  WARN("point on line: |x + y| <= " << line << " m, |x - g t^2/4| <= " << incline << " m; rod: ||r| - 1| <= " << rod
                                    << " m, |bob - pinned pendulum| <= " << pendulum << " m");
  // the constraints are projected at each step (to rtol 1e-8 and below): their errors stay
  // at that level; the motions follow their closed forms to the integrator's accuracy
  CHECK(line < 1e-8);
  CHECK(rod < 1e-8);
  CHECK(incline < 1e-6);
  CHECK(pendulum < 1e-6);
}

TEST_CASE("constraints and forces survive the native format") {
  ModelData data = parseModelDataXml(kConstraintsModel, "constraints.xml");
  const ModelData springs = parseModelDataXml(kSpringsModel, "springs.xml");
  data.forces = springs.forces;
  // the springs name bodies of the other model: rename to this one's
  data.forces.point_springs[0].body2 = "bob";
  data.forces.coordinate_limits[0].coordinate = "pin_angle";
  data.forces.coordinate_springs[0].coordinate = "bead_rz";
  Bushing bushing;
  bushing.name = "bush";
  bushing.body1 = "bead";
  bushing.body2 = "bob";
  bushing.frame1.position = Vec3(0.1, 0.2, 0.3);
  bushing.frame2.orientation = Vec3(0.4, 0.5, 0.6);
  bushing.rotational_stiffness = Vec3(1, 2, 3);
  bushing.translational_damping = Vec3(4, 5, 6);
  data.forces.bushings.push_back(bushing);
  ContactForce contact;
  contact.name = "floor_contact";
  contact.transition_velocity = 0.2;
  ContactSurface floor, ball;
  floor.shape = ContactShape::HalfSpace;
  floor.body = "ground";
  floor.frame.orientation = Vec3(0, 0, -kPi / 2);
  floor.stiffness = 1e7;
  ball.name = "ball";
  ball.body = "bob";
  ball.radius = 0.05;
  ball.stiffness = 2e7;
  ball.dissipation = 0.5;
  ball.static_friction = 0.9;
  ball.dynamic_friction = 0.8;
  ball.viscous_friction = 0.1;
  contact.surfaces = {floor, ball};
  data.forces.contacts.push_back(contact);
  const Model model(data);
  const ModelData back = parseModelDataXml(modelToXml(model), "roundtrip.xml");
  std::string difference;
  CHECK(sameModel(model.data(), back, &difference));
  INFO(difference);
  CHECK(difference.empty());
}

TEST_CASE("bad force element and constraint values are errors naming file, line, element and value") {
  auto error = [](const std::string& forces, const std::string& constraints = "") {
    const std::string text = std::string(R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" inertia="1 1 1"/></bodies>
  <joints><joint name="j" kind="pin" parent="ground" child="b"><coordinate name="q"/></joint></joints>
  <constraints>)") + constraints + "</constraints>\n  <forces>" + forces + "</forces>\n</myospace_model>";
    try {
      parseModelXml(text, "bad.xml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  using Catch::Matchers::Contains;
  CHECK_THAT(error(R"(<coordinate_limit name="l" coordinate="q" upper_limit="1" lower_limit="0" upper_stiffness="0" lower_stiffness="1" transition="0.1"/>)"),
             Contains("bad.xml:5: <coordinate_limit name=\"l\">: upper_stiffness = 0; must be > 0"));
  CHECK_THAT(error(R"(<coordinate_limit coordinate="nope" upper_limit="1" lower_limit="0" upper_stiffness="1" lower_stiffness="1" transition="0.1"/>)"),
             Contains("<coordinate_limit>: coordinate = \"nope\" is not a coordinate"));
  CHECK_THAT(error(R"(<coordinate_limit coordinate="q" upper_limit="nan" lower_limit="0" upper_stiffness="1" lower_stiffness="1" transition="0.1"/>)"),
             Contains("upper_limit"));
  CHECK_THAT(error(R"(<coordinate_spring coordinate="q" stiffness="-1"/>)"), Contains("stiffness = -1; must be >= 0"));
  CHECK_THAT(error(R"(<point_spring body1="b" body2="b" stiffness="1"/>)"), Contains("two different bodies"));
  CHECK_THAT(error(R"(<bushing body1="ground" body2="b" rotational_stiffness="1 -2 3"/>)"),
             Contains("rotational_stiffness = \"1 -2 3\" N m/rad; each must be >= 0"));
  CHECK_THAT(error(R"(<contact><sphere body="b" radius="0" stiffness="1"/><half_space body="ground" stiffness="1"/></contact>)"),
             Contains("<sphere>: radius = 0 m; must be > 0"));
  CHECK_THAT(error(R"(<contact transition_velocity="0"><sphere body="b" radius="1" stiffness="1"/><half_space body="ground" stiffness="1"/></contact>)"),
             Contains("transition_velocity = 0 m/s; must be > 0"));
  CHECK_THAT(error(R"(<contact><sphere body="b" radius="1" stiffness="1"/></contact>)"), Contains("contact needs at least 2"));
  CHECK_THAT(error(R"(<bushing body1="ground" body2="b" wobble="1"/>)"), Contains("wobble"));
  CHECK_THAT(error("", R"(<point_on_line line_body="ground" follower_body="b" line_direction="0 0 0"/>)"),
             Contains("bad.xml:4: <point_on_line>: line_direction = \"0 0 0\": must be nonzero"));
  CHECK_THAT(error("", R"(<constant_distance name="c" body1="ground" body2="b" distance="-1"/>)"),
             Contains("<constant_distance name=\"c\">: distance = -1 m; must be > 0"));
  CHECK_THAT(error("", R"(<constant_distance body1="ground" body2="b"/>)"), Contains("distance"));
}

namespace {

// A pendulum ("angle") and a ball on a slider along x ("x"): a coordinate expression on
// the angle, a point expression from ground to the pendulum, and smooth contact of the
// ball (radius 0.05 m, centred at the body origin) against the half space x > 0 of ground.
const char* const kExpressionModel = R"(<myospace_model version="1" name="expressions">
  <gravity value="0 0 0"/>
  <bodies>
    <body name="link" mass="2" mass_center="0 -0.3 0" inertia="0.02 0.01 0.03"/>
    <body name="ball" mass="3" inertia="0.1 0.1 0.1"/>
  </bodies>
  <joints>
    <joint name="hinge" kind="pin" parent="ground" child="link">
      <coordinate name="angle"/>
    </joint>
    <joint name="rail" kind="slider" parent="ground" child="ball">
      <coordinate name="x"/>
    </joint>
  </joints>
  <forces>
    <coordinate_expression name="angle_law" coordinate="angle" expression="-10*q - 0.5*qdot + sin(q)^2"/>
    <point_expression name="tether" body1="ground" point1="0 1 0" body2="link" point2="0 -0.5 0"
        expression="20*(d - 0.3) + 2*ddot"/>
    <smooth_contact name="wall" stiffness="1e7" dissipation="2" static_friction="0.8" dynamic_friction="0.6"
        viscous_friction="0.4" transition_velocity="0.1">
      <sphere name="ball" body="ball" radius="0.05"/>
      <half_space name="wall" body="ground"/>
    </smooth_contact>
  </forces>
</myospace_model>)";

}  // namespace

TEST_CASE("coordinate expression, point expression and smooth contact match their closed forms") {
  const Model model = parseModelXml(kExpressionModel, "expressions.xml");
  Skeleton skeleton(model);
  const int qa = skeleton.coordinateQIndex(model.findCoordinateIndex("angle"));
  const int qx = skeleton.coordinateQIndex(model.findCoordinateIndex("x"));
  // round-off of A u_dot + b on forces up to ~100 N
  constexpr double kTolerance = 1e-10;
  for (const double angle : {-0.9, -0.3, 0.0, 0.4, 1.1}) {
    for (const double depth : {-0.002, 0.0, 0.001, 0.003}) {
      for (const double speed : {-0.3, 0.0, 0.2}) {
        const double x = -0.05 + depth;  // the ball's deepest point at x = depth
        VectorX q = VectorX::Zero(skeleton.nq()), u = VectorX::Zero(skeleton.nu());
        q[qa] = angle;
        u[qa] = 2 * speed;
        q[qx] = x;
        u[qx] = speed;
        skeleton.setState(q, u);
        const VectorX f = generalizedForces(skeleton);
        const double law = -10 * angle - 0.5 * 2 * speed + std::sin(angle) * std::sin(angle);
        // the tether: tension T = 20 (d - 0.3) + 2 ddot pulling the link's point toward (0, 1, 0)
        const Vec3 p(0.5 * std::sin(angle), -0.5 * std::cos(angle), 0), dp(0.5 * std::cos(angle), 0.5 * std::sin(angle), 0);
        const Vec3 to_anchor = Vec3(0, 1, 0) - p;
        const double d = to_anchor.norm();
        const double ddot = -to_anchor.dot(dp) * 2 * speed / d;
        const double tether = (20 * (d - 0.3) + 2 * ddot) * to_anchor.dot(dp) / d;
        // the wall: Simbody's smooth Hunt-Crossley with k = E^(2/3) / 2, indentation `depth`,
        // its rate `speed`; no slip, so no friction; the force pushes the ball to -x
        const double k = 0.5 * std::pow(1e7, 2.0 / 3.0);
        const double hertz = (4.0 / 3.0) * k * std::sqrt(0.05 * k) * std::pow(std::sqrt(depth * depth + 1e-5), 1.5) *
                             (0.5 + 0.5 * std::tanh(300 * depth));
        const double normal = hertz * (1 + 1.5 * 2 * speed) * (0.5 + 0.5 * std::tanh(50 * (speed + 2.0 / (3.0 * 2))));
        INFO("angle " << angle << " depth " << depth << " speed " << speed);
        CHECK(f[qa] == Approx(law + tether).margin(kTolerance * 100));
        CHECK(f[qx] == Approx(-normal).epsilon(1e-12).margin(kTolerance * 100));
      }
    }
  }
}

TEST_CASE("expression forces and smooth contact give OpenSim 4.6's generalized forces at sampled states") {
  // validation/reference/generate_osim_expression_forces.py: the model and the samples
  const ModelData converted = convertOsim(test::repoPath("data/models/opensim/opensim46_expression_forces.osim"));
  const test::CsvTable reference = test::readCsv(test::repoPath("validation/reference/opensim46_expression_forces.csv"));
  REQUIRE(reference.rows.size() == 48);
  std::map<std::string, double> worst;
  for (const std::vector<std::string>& row : reference.rows) {
    const std::string force = row[0];
    ModelData data = converted;
    data.gravity.setZero();
    ForceElements only;
    for (const CoordinateExpression& c : data.forces.coordinate_expressions)
      if (c.name == force) only.coordinate_expressions.push_back(c);
    for (const PointExpression& p : data.forces.point_expressions)
      if (p.name == force) only.point_expressions.push_back(p);
    for (const SmoothContact& c : data.forces.smooth_contacts)
      if (c.name == force) only.smooth_contacts.push_back(c);
    REQUIRE(!only.empty());
    data.forces = only;
    const Model model(data);
    Skeleton skeleton(model);
    REQUIRE(skeleton.nq() == 8);
    REQUIRE(skeleton.nu() == 7);
    std::vector<double> v;
    for (size_t i = 1; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    // OpenSim's block rotation is X-Y-Z angles; ours the quaternion (w x y z) of the same
    const SimTK::Quaternion quaternion =
        SimTK::Rotation(SimTK::BodyRotationSequence, v[0], SimTK::XAxis, v[1], SimTK::YAxis, v[2], SimTK::ZAxis)
            .convertRotationToQuaternion();
    VectorX q(8), u(7), expected(7);
    for (int i = 0; i < 4; ++i) q[i] = quaternion[i];
    for (int i = 0; i < 4; ++i) q[4 + i] = v[3 + i];
    for (int i = 0; i < 7; ++i) u[i] = v[7 + i], expected[i] = v[14 + i];
    skeleton.setState(q, u);
    const VectorX f = generalizedForces(skeleton);
    // round-off: both sides form M u_dot + b from the same forces (17 digits written);
    // 1e-9 relative to the row's largest force, as for BouncingBlock
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    const double error = (f - expected).cwiseAbs().maxCoeff() / scale;
    worst[force] = std::max(worst[force], error);
    INFO(force << " q " << q.transpose() << "\nu " << u.transpose() << "\nours " << f.transpose()
               << "\nOpenSim " << expected.transpose());
    CHECK(error < 1e-9);
  }
  REQUIRE(worst.size() == 4);
  for (const auto& [force, error] : worst) WARN(force << ": worst |ours - OpenSim| / max|f| = " << error);
}

TEST_CASE("expression forces and smooth contact survive the native format") {
  const Model model = parseModelXml(kExpressionModel, "expressions.xml");
  const std::string xml = modelToXml(model);
  const ModelData back = parseModelDataXml(xml, "roundtrip.xml");
  std::string difference;
  CHECK(sameModel(model.data(), back, &difference));
  INFO(difference);
  CHECK(difference.empty());
  REQUIRE(back.forces.smooth_contacts.size() == 1);
  const SmoothContact& c = back.forces.smooth_contacts[0];
  CHECK(c.constant_contact_force == 1e-5);  // the defaults, OpenSim's
  CHECK(c.hertz_smoothing == 300);
  CHECK(c.hunt_crossley_smoothing == 50);
  CHECK(back.forces.coordinate_expressions.at(0).expression == "-10*q - 0.5*qdot + sin(q)^2");
}

TEST_CASE("bad expression forces and smooth contacts are errors naming file, line, element and value") {
  auto error = [](const std::string& forces) {
    const std::string text = std::string(R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" inertia="1 1 1"/></bodies>
  <joints><joint name="j" kind="pin" parent="ground" child="b"><coordinate name="q"/></joint></joints>
  <forces>)") + forces + "</forces>\n</myospace_model>";
    try {
      parseModelXml(text, "bad.xml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  using Catch::Matchers::Contains;
  CHECK_THAT(error(R"(<coordinate_expression name="e" coordinate="q" expression="-10*q-"/>)"),
             Contains("bad.xml:4: <coordinate_expression name=\"e\">: expression \"-10*q-\" at character 7: expected a number"));
  CHECK_THAT(error(R"(<coordinate_expression coordinate="q" expression="-10*d"/>)"),
             Contains("unknown variable \"d\" (the variables are q, qdot"));
  CHECK_THAT(error(R"(<coordinate_expression coordinate="nope" expression="q"/>)"),
             Contains("coordinate = \"nope\" is not a coordinate"));
  CHECK_THAT(error(R"(<coordinate_expression coordinate="q"/>)"), Contains("expression"));
  CHECK_THAT(error(R"(<point_expression name="p" body1="ground" body2="b" expression="d*qdot"/>)"),
             Contains("bad.xml:4: <point_expression name=\"p\">: expression \"d*qdot\" at character 3: unknown variable"));
  CHECK_THAT(error(R"(<point_expression body1="b" body2="b" expression="d"/>)"), Contains("two different bodies"));
  CHECK_THAT(error(R"(<point_expression body1="ground" body2="c" expression="d"/>)"), Contains("body2 = \"c\" is not a body"));
  const std::string surfaces = R"(<sphere body="b" radius="0.1"/><half_space body="ground"/>)";
  CHECK_THAT(error(R"(<smooth_contact name="s" stiffness="-1">)" + surfaces + "</smooth_contact>"),
             Contains("bad.xml:4: <smooth_contact name=\"s\">: stiffness = -1 N/m^2; must be >= 0"));
  CHECK_THAT(error(R"(<smooth_contact stiffness="1" transition_velocity="0">)" + surfaces + "</smooth_contact>"),
             Contains("transition_velocity = 0 m/s; must be > 0"));
  CHECK_THAT(error(R"(<smooth_contact stiffness="1" hertz_smoothing="0">)" + surfaces + "</smooth_contact>"),
             Contains("hertz_smoothing = 0 1/m; must be > 0"));
  CHECK_THAT(error(R"(<smooth_contact stiffness="1"><sphere body="b" radius="0"/><half_space body="ground"/></smooth_contact>)"),
             Contains("<sphere>: radius = 0 m; must be > 0"));
  CHECK_THAT(error(R"(<smooth_contact stiffness="1"><sphere body="b" radius="1"/></smooth_contact>)"),
             Contains("missing <half_space>"));
  CHECK_THAT(error(R"(<smooth_contact stiffness="1"><sphere body="b" radius="1"/><sphere body="b" radius="1"/><half_space body="ground"/></smooth_contact>)"),
             Contains("a second <sphere>"));
  CHECK_THAT(error(R"(<smooth_contact stiffness="1"><sphere body="b" radius="1"/><half_space body="b"/></smooth_contact>)"),
             Contains("both on body \"b\""));
}

TEST_CASE("the controller's passive load holds the expression laws but not smooth contact") {
  // calcPassiveElementLoad(): minus the generalized force of the passive elements, which
  // are the coordinate and point expressions here; smooth contact (like Hunt-Crossley) is not one
  const Model model = parseModelXml(kExpressionModel, "expressions.xml");
  ModelData without_contact = model.data();
  without_contact.forces.smooth_contacts.clear();
  const Model laws(without_contact);
  Skeleton skeleton(model), laws_only(laws);
  const int qa = skeleton.coordinateQIndex(model.findCoordinateIndex("angle"));
  const int qx = skeleton.coordinateQIndex(model.findCoordinateIndex("x"));
  VectorX q = VectorX::Zero(skeleton.nq()), u = VectorX::Zero(skeleton.nu());
  q[qa] = 0.4;
  u[qa] = -0.7;
  q[qx] = -0.048;  // the ball 2 mm into the wall: the contact force is large
  u[qx] = 0.1;
  skeleton.setState(q, u);
  laws_only.setState(q, u);
  VectorX load;
  skeleton.calcPassiveElementLoad(load);
  const VectorX f = generalizedForces(laws_only);
  CHECK(std::fabs(generalizedForces(skeleton)[qx]) > 10);  // the contact acts on the ball
  CHECK((load + f).cwiseAbs().maxCoeff() < 1e-10 * std::max(1.0, f.cwiseAbs().maxCoeff()));
  CHECK(load[qx] == 0);
}
