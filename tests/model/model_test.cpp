// Tests of model/model.h: a valid model's lookup tables, and every validation error the
// Model constructor raises, each naming file, line, element and the bad value.

#include "model/model.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/musculotendon.h"
#include "muscle/stiff_tendon.h"

#include <cmath>
#include <functional>
#include <memory>

#include "support/test_support.h"

using Catch::Matchers::Contains;
using namespace myospace;

namespace {

SourceLocation at(int line) { return {"arm.xml", line}; }

Body makeBody(const std::string& name, double mass, int line) {
  Body b;
  b.name = name;
  b.mass = mass;
  b.mass_center = Vec3(0, -0.1, 0);
  b.inertia_moments = Vec3(0.01, 0.002, 0.01);
  b.source = at(line);
  return b;
}

Coordinate makeCoordinate(const std::string& name, int line) {
  Coordinate c;
  c.name = name;
  c.range_min = -1.0;
  c.range_max = 2.0;
  c.source = at(line);
  return c;
}

Joint makeJoint(const std::string& name, JointKind kind, const std::string& parent, const std::string& child,
                int line) {
  Joint j;
  j.name = name;
  j.kind = kind;
  j.parent_body = parent;
  j.child_body = child;
  j.frame_in_parent.position = Vec3(0, -0.3, 0);
  j.source = at(line);
  return j;
}

PathPoint makePoint(const std::string& body, PathPointKind kind, const Vec3& location, int line) {
  PathPoint p;
  p.body = body;
  p.kind = kind;
  p.location = location;
  p.source = at(line);
  return p;
}

// ground -pin shoulder-> upper_arm -pin elbow-> forearm -ball wrist-> hand, a biceps with
// a via point, a station. Lines are those of an imagined arm.xml.
ModelData makeArm() {
  ModelData d;
  d.name = "arm";
  d.source = at(1);
  d.bodies = {makeBody("upper_arm", 2.0, 3), makeBody("forearm", 1.2, 4), makeBody("hand", 0.4, 5)};
  Joint shoulder = makeJoint("shoulder", JointKind::Pin, "ground", "upper_arm", 10);
  shoulder.frame_in_parent.position = Vec3(0, 1.4, 0);
  shoulder.coordinates = {makeCoordinate("shoulder_flex", 11)};
  Joint elbow = makeJoint("elbow", JointKind::Pin, "upper_arm", "forearm", 12);
  elbow.coordinates = {makeCoordinate("elbow_flex", 13)};
  Joint wrist = makeJoint("wrist", JointKind::Ball, "forearm", "hand", 14);
  wrist.coordinates = {makeCoordinate("wrist_x", 15), makeCoordinate("wrist_y", 16), makeCoordinate("wrist_z", 17)};
  d.joints = {shoulder, elbow, wrist};
  Station tip;
  tip.name = "hand_tip";
  tip.body = "hand";
  tip.location = Vec3(0, -0.1, 0);
  tip.source = at(30);
  d.stations = {tip};
  Muscle biceps;
  biceps.name = "biceps";
  biceps.source = at(40);
  biceps.parameters.max_isometric_force = 600;
  biceps.parameters.optimal_fiber_length = 0.12;
  biceps.parameters.tendon_slack_length = 0.2;
  PathPoint via = makePoint("upper_arm", PathPointKind::Via, Vec3(0.03, -0.25, 0), 42);
  via.coordinate = "elbow_flex";
  via.range_min = 0.0;
  via.range_max = 0.8;
  biceps.path.points = {makePoint("ground", PathPointKind::Fixed, Vec3(0.03, 1.45, 0), 41), via,
                        makePoint("forearm", PathPointKind::Fixed, Vec3(0.02, -0.04, 0), 43)};
  d.muscles = {biceps};
  return d;
}

// Changes the arm with `edit`, builds it, and requires an InputError containing `expected`.
void requireRejected(const std::function<void(ModelData&)>& edit, const std::string& expected) {
  ModelData d = makeArm();
  edit(d);
  INFO("expected: " << expected);
  REQUIRE_THROWS_AS(Model(d), InputError);
  REQUIRE_THROWS_WITH(Model(d), Contains(expected));
}

Coordinate& coordinateOf(ModelData& d, int joint, int index) { return d.joints[joint].coordinates[index]; }

}  // namespace

TEST_CASE("a valid model builds and answers lookups by name") {
  const Model model(makeArm());
  CHECK(model.numCoordinates() == 5);
  CHECK(model.coordinateNames()[1] == "elbow_flex");
  CHECK(model.coordinate(4).name == "wrist_z");
  CHECK(model.findCoordinateIndex("wrist_y") == 3);
  CHECK(model.findCoordinateIndex("nothing") == -1);
  CHECK(model.findBodyIndex("ground") == 0);
  CHECK(model.findBodyIndex("forearm") == 2);
  CHECK(model.findJointIndex("wrist") == 2);
  CHECK(model.findJointOfBody("hand") == 2);
  CHECK(model.findJointOfBody("ground") == -1);
  CHECK(model.findMuscleIndex("biceps") == 0);
  CHECK(model.findStationIndex("hand_tip") == 0);
  CHECK(model.name() == "arm");
}

TEST_CASE("joints listed child before parent are ordered parent before child") {
  ModelData d = makeArm();
  std::swap(d.joints[0], d.joints[2]);  // wrist, elbow, shoulder
  const Model model(d);
  CHECK(model.jointTopologicalOrder() == std::vector<int>{2, 1, 0});
  CHECK(model.coordinateNames()[0] == "wrist_x");  // model order is file order
}

TEST_CASE("the model rejects unphysical bodies") {
  requireRejected([](ModelData& d) { d.bodies[1].mass = -0.5; },
                  "arm.xml:4: <body name=\"forearm\">: mass = -0.5 kg; must be >= 0");
  // mass 0 is a massless body (tests/skeleton/massless_body_test.cpp), without inertia
  requireRejected([](ModelData& d) { d.bodies[1].mass = 0; },
                  "arm.xml:4: <body name=\"forearm\">: mass = 0 kg with inertia moments");
  requireRejected([](ModelData& d) { d.bodies[1].mass = NAN; },
                  "arm.xml:4: <body name=\"forearm\">: mass = nan kg: must be finite");
  requireRejected([](ModelData& d) { d.bodies[0].inertia_moments = Vec3(0.01, -0.002, 0.01); },
                  "arm.xml:3: <body name=\"upper_arm\">: inertia moments = \"0.01 -0.002 0.01\" kg m^2: moments must be >= 0");
  requireRejected([](ModelData& d) { d.bodies[0].inertia_moments = Vec3(0.01, 0.002, 0.02); },
                  "arm.xml:3: <body name=\"upper_arm\">: inertia moments = \"0.01 0.002 0.02\" kg m^2 violate the triangle inequality");
  requireRejected([](ModelData& d) { d.bodies[0].inertia_products = Vec3(0.009, 0, 0); },
                  "arm.xml:3: <body name=\"upper_arm\">: inertia moments = \"0.01 0.002 0.01\", products = \"0.009 0 0\" kg m^2 are not a physical inertia");
  requireRejected([](ModelData& d) { d.bodies[2].mass_center = Vec3(0, INFINITY, 0); },
                  "arm.xml:5: <body name=\"hand\">: mass_center = \"0 inf 0\": must be finite");
  requireRejected([](ModelData& d) { d.bodies[2].name = "forearm"; },
                  "arm.xml:5: <body name=\"forearm\">: a body with this name is already defined");
  requireRejected([](ModelData& d) { d.bodies[2].name = "ground"; },
                  "arm.xml:5: <body name=\"ground\">: \"ground\" is implicit");
  requireRejected([](ModelData& d) { d.gravity = Vec3(0, NAN, 0); },
                  "arm.xml:1: <myospace_model name=\"arm\">: gravity = \"0 nan 0\": must be finite");
}

TEST_CASE("a zero inertia (a point mass) is valid") {
  ModelData d = makeArm();
  d.bodies[2].inertia_moments = Vec3::Zero();
  CHECK_NOTHROW(Model(d));
}

TEST_CASE("the model rejects joints that do not resolve or have the wrong coordinates") {
  requireRejected([](ModelData& d) { d.joints[1].parent_body = "uper_arm"; },
                  "arm.xml:12: <joint name=\"elbow\">: parent_body = \"uper_arm\" is not a body");
  requireRejected([](ModelData& d) { d.joints[1].child_body = "forarm"; },
                  "arm.xml:12: <joint name=\"elbow\">: child_body = \"forarm\" is not a body");
  requireRejected([](ModelData& d) { d.joints[0].child_body = "ground"; },
                  "arm.xml:10: <joint name=\"shoulder\">: child_body = \"ground\": ground is fixed");
  requireRejected([](ModelData& d) { d.joints[1].parent_body = "forearm"; },
                  "arm.xml:12: <joint name=\"elbow\">: parent_body = child_body = \"forearm\"");
  requireRejected([](ModelData& d) { d.joints[2].name = "elbow"; },
                  "arm.xml:14: <joint name=\"elbow\">: a joint with this name is already defined");
  requireRejected([](ModelData& d) { d.joints[2].coordinates.pop_back(); },
                  "arm.xml:14: <joint name=\"wrist\">: a ball joint has 3 coordinate(s), but 2 are given");
  requireRejected([](ModelData& d) { d.joints[1].kind = JointKind::Weld; },
                  "arm.xml:12: <joint name=\"elbow\">: a weld joint has 0 coordinate(s), but 1 are given");
  requireRejected([](ModelData& d) { d.joints[1].frame_in_child.orientation = Vec3(NAN, 0, 0); },
                  "arm.xml:12: <joint name=\"elbow\">: frame_in_child orientation = \"nan 0 0\": must be finite");
}

TEST_CASE("the model requires a tree of joints rooted at ground") {
  requireRejected(
      [](ModelData& d) {
        Joint extra = makeJoint("second_elbow", JointKind::Weld, "ground", "forearm", 18);
        d.joints.push_back(extra);
      },
      "arm.xml:18: <joint name=\"second_elbow\">: child_body = \"forearm\" is already moved by joint \"elbow\"");
  requireRejected(
      [](ModelData& d) { d.joints.push_back(makeJoint("second_elbow", JointKind::Weld, "ground", "forearm", 18)); },
      "use a <weld> or <point> constraint instead of a second joint");
  requireRejected([](ModelData& d) { d.bodies.push_back(makeBody("loose", 1.0, 6)); },
                  "arm.xml:6: <body name=\"loose\">: is not moved by any joint");
  requireRejected(
      [](ModelData& d) {
        // upper_arm's parent becomes hand: upper_arm -> forearm -> hand -> upper_arm
        d.joints[0].parent_body = "hand";
      },
      "joints form a loop that does not reach ground");
}

TEST_CASE("the model rejects inconsistent coordinates") {
  requireRejected([](ModelData& d) { coordinateOf(d, 1, 0).name = "shoulder_flex"; },
                  "arm.xml:13: <coordinate name=\"shoulder_flex\">: a coordinate with this name is already defined");
  requireRejected(
      [](ModelData& d) {
        coordinateOf(d, 1, 0).range_min = 1.5;
        coordinateOf(d, 1, 0).range_max = 0.5;
      },
      "arm.xml:13: <coordinate name=\"elbow_flex\">: range = \"1.5 0.5\": min must be <= max");
  requireRejected(
      [](ModelData& d) {
        coordinateOf(d, 1, 0).clamped = true;
        coordinateOf(d, 1, 0).default_value = 2.5;
      },
      "arm.xml:13: <coordinate name=\"elbow_flex\">: default_value = 2.5 rad is outside the range [-1, 2] of a clamped coordinate");
  requireRejected([](ModelData& d) { coordinateOf(d, 1, 0).default_speed = INFINITY; },
                  "arm.xml:13: <coordinate name=\"elbow_flex\">: default_speed = inf: must be finite");
  requireRejected([](ModelData& d) { coordinateOf(d, 1, 0).motion = MotionType::Translational; },
                  "arm.xml:13: <coordinate name=\"elbow_flex\">: motion = \"translational\", but coordinate 1 of a pin joint is rotational");
  requireRejected([](ModelData& d) { coordinateOf(d, 2, 1).clamped = true; },
                  "arm.xml:16: <coordinate name=\"wrist_y\">: clamped = true: the rotation of a ball joint is a quaternion");
  requireRejected([](ModelData& d) { coordinateOf(d, 2, 2).locked = true; },
                  "arm.xml:17: <coordinate name=\"wrist_z\">: locked = true, but the joint's first rotational coordinate has locked = false");
}

TEST_CASE("an unclamped coordinate may start outside its range") {
  ModelData d = makeArm();
  coordinateOf(d, 1, 0).default_value = 2.5;
  CHECK_NOTHROW(Model(d));
}

namespace {
// the elbow as a custom joint: rotation about z and a translation along x, both of elbow_flex
void makeCustomElbow(ModelData& d) {
  Joint& elbow = d.joints[1];
  elbow.kind = JointKind::Custom;
  elbow.coordinates[0].motion = MotionType::Coupled;
  for (int a = 0; a < 6; ++a) {
    elbow.spatial[a].axis = Vec3::Unit(a % 3);
    elbow.spatial[a].coordinate.clear();
    elbow.spatial[a].function = Function::constant(0);
  }
  elbow.spatial[0].axis = Vec3::UnitZ();
  elbow.spatial[0].coordinate = "elbow_flex";
  elbow.spatial[0].function = Function::linear(1, 0);
  elbow.spatial[3].coordinate = "elbow_flex";
  elbow.spatial[3].function = Function::simmSpline({-1, 0, 1, 2}, {0.0, 0.01, 0.015, 0.0});
}
}  // namespace

TEST_CASE("a custom joint with spline-driven axes is valid") {
  ModelData d = makeArm();
  makeCustomElbow(d);
  CHECK_NOTHROW(Model(d));
}

TEST_CASE("the model rejects custom joints with bad axes") {
  requireRejected(
      [](ModelData& d) {
        makeCustomElbow(d);
        d.joints[1].spatial[0].axis = Vec3(0, 0, 2);
      },
      "arm.xml:12: <joint name=\"elbow\">: rotation1 axis = \"0 0 2\" has length 2; must be a unit vector");
  requireRejected(
      [](ModelData& d) {
        makeCustomElbow(d);
        d.joints[1].spatial[3].coordinate = "shoulder_flex";
      },
      "arm.xml:12: <joint name=\"elbow\">: translation1 coordinate = \"shoulder_flex\" is not a coordinate of this joint");
  requireRejected(
      [](ModelData& d) {
        makeCustomElbow(d);
        d.joints[1].coordinates.push_back(makeCoordinate("elbow_extra", 19));
      },
      "arm.xml:19: <coordinate name=\"elbow_extra\">: is not used by any spatial axis of custom joint \"elbow\"");
  requireRejected(
      [](ModelData& d) {
        makeCustomElbow(d);
        d.joints[1].coordinates.push_back(makeCoordinate("elbow_extra", 19));
        d.joints[1].spatial[1].axis = Vec3::UnitZ();
        d.joints[1].spatial[1].coordinate = "elbow_extra";
      },
      "arm.xml:12: <joint name=\"elbow\">: rotation axes that carry coordinates are linearly dependent");
  requireRejected(
      [](ModelData& d) {
        makeCustomElbow(d);
        d.joints[1].coordinates.clear();
        for (auto& axis : d.joints[1].spatial) axis.coordinate.clear();
      },
      "arm.xml:12: <joint name=\"elbow\">: a custom joint has 1 to 6 coordinates, but 0 are given");
  requireRejected(
      [](ModelData& d) {
        makeCustomElbow(d);
        d.joints[1].spatial[3].function = Function::polynomial({});
      },
      "arm.xml:12: <joint name=\"elbow\">: translation1: <polynomial> has no coefficients");
  requireRejected(
      [](ModelData& d) {
        makeCustomElbow(d);
        d.joints[1].spatial[0].function = Function::linear(NAN, 0);
      },
      "arm.xml:12: <joint name=\"elbow\">: rotation1: <linear> coefficient nan: must be finite");
}

namespace {
CoordinateCouplerConstraint makeCoupler(const std::string& name, const std::string& dependent,
                                        const std::string& independent, int line) {
  CoordinateCouplerConstraint k;
  k.name = name;
  k.dependent = dependent;
  k.independent = independent;
  k.function = Function::linear(0.5, 0);
  k.source = at(line);
  return k;
}
}  // namespace

TEST_CASE("a coupler between scalar coordinates is valid") {
  ModelData d = makeArm();
  d.couplers = {makeCoupler("k", "shoulder_flex", "elbow_flex", 20)};
  CHECK_NOTHROW(Model(d));
}

TEST_CASE("the model rejects couplers that do not resolve or refer to themselves") {
  requireRejected([](ModelData& d) { d.couplers = {makeCoupler("k", "elbo_flex", "shoulder_flex", 20)}; },
                  "arm.xml:20: <coupler name=\"k\">: dependent = \"elbo_flex\" is not a coordinate");
  requireRejected([](ModelData& d) { d.couplers = {makeCoupler("k", "elbow_flex", "shoulder", 20)}; },
                  "arm.xml:20: <coupler name=\"k\">: independent = \"shoulder\" is not a coordinate");
  requireRejected([](ModelData& d) { d.couplers = {makeCoupler("k", "elbow_flex", "elbow_flex", 20)}; },
                  "arm.xml:20: <coupler name=\"k\">: dependent = independent = \"elbow_flex\"");
  requireRejected(
      [](ModelData& d) {
        d.couplers = {makeCoupler("k1", "elbow_flex", "shoulder_flex", 20),
                      makeCoupler("k2", "shoulder_flex", "elbow_flex", 21)};
      },
      "is part of a cycle of couplers");
  requireRejected(
      [](ModelData& d) {
        d.couplers = {makeCoupler("k1", "elbow_flex", "shoulder_flex", 20),
                      makeCoupler("k2", "elbow_flex", "shoulder_flex", 21)};
      },
      "arm.xml:21: <coupler name=\"k2\">: dependent = \"elbow_flex\" is already the dependent of coupler \"k1\"");
  requireRejected(
      [](ModelData& d) {
        coordinateOf(d, 1, 0).locked = true;
        d.couplers = {makeCoupler("k", "elbow_flex", "shoulder_flex", 20)};
      },
      "arm.xml:20: <coupler name=\"k\">: dependent = \"elbow_flex\" is locked");
  requireRejected([](ModelData& d) { d.couplers = {makeCoupler("k", "wrist_x", "elbow_flex", 20)}; },
                  "arm.xml:20: <coupler name=\"k\">: dependent = \"wrist_x\" is a rotational coordinate of ball joint \"wrist\"");
  requireRejected(
      [](ModelData& d) {
        d.couplers = {makeCoupler("k", "elbow_flex", "shoulder_flex", 20)};
        d.couplers[0].function = Function::constant(INFINITY);
      },
      "arm.xml:20: <coupler name=\"k\">: function: <constant> coefficient inf: must be finite");
}

TEST_CASE("the model rejects weld and point constraints that do not resolve") {
  WeldConstraint weld;
  weld.name = "grip";
  weld.body1 = "hand";
  weld.body2 = "ground";
  weld.source = at(22);
  PointConstraint point;
  point.name = "pin";
  point.body1 = "forearm";
  point.body2 = "ground";
  point.source = at(23);
  {
    ModelData d = makeArm();
    d.welds = {weld};
    d.points = {point};
    CHECK_NOTHROW(Model(d));
  }
  requireRejected([&](ModelData& d) { d.welds = {weld}; d.welds[0].body2 = "gound"; },
                  "arm.xml:22: <weld name=\"grip\">: body2 = \"gound\" is not a body");
  requireRejected([&](ModelData& d) { d.welds = {weld}; d.welds[0].body2 = "hand"; },
                  "arm.xml:22: <weld name=\"grip\">: body1 = body2 = \"hand\"");
  requireRejected([&](ModelData& d) { d.welds = {weld}; d.welds[0].frame2.position = Vec3(NAN, 0, 0); },
                  "arm.xml:22: <weld name=\"grip\">: frame2 position = \"nan 0 0\": must be finite");
  requireRejected([&](ModelData& d) { d.points = {point}; d.points[0].body1 = "forarm"; },
                  "arm.xml:23: <point name=\"pin\">: body1 = \"forarm\" is not a body");
  requireRejected([&](ModelData& d) { d.points = {point}; d.points[0].point2 = Vec3(0, 0, INFINITY); },
                  "arm.xml:23: <point name=\"pin\">: point2 = \"0 0 inf\": must be finite");
  requireRejected(
      [&](ModelData& d) {
        d.welds = {weld};
        d.points = {point};
        d.points[0].name = "grip";
      },
      "arm.xml:23: <point name=\"grip\">: a constraint with this name is already defined");
}

TEST_CASE("the model rejects stations that do not resolve") {
  requireRejected([](ModelData& d) { d.stations[0].body = "hnd"; },
                  "arm.xml:30: <station name=\"hand_tip\">: body = \"hnd\" is not a body");
  requireRejected([](ModelData& d) { d.stations.push_back(d.stations[0]); d.stations[1].source = at(31); },
                  "arm.xml:31: <station name=\"hand_tip\">: a station with this name is already defined");
  requireRejected([](ModelData& d) { d.stations[0].location = Vec3(NAN, 0, 0); },
                  "arm.xml:30: <station name=\"hand_tip\">: location = \"nan 0 0\": must be finite");
}

TEST_CASE("the model rejects out-of-range muscle parameters, naming the value and unit") {
  using P = MuscleParameters;
  const std::string m = "arm.xml:40: <muscle name=\"biceps\">: ";
  const std::vector<std::pair<std::function<void(P&)>, std::string>> cases = {
      {[](P& p) { p.max_isometric_force = -10; }, "max_isometric_force = -10 N; must be > 0"},
      {[](P& p) { p.optimal_fiber_length = 0; }, "optimal_fiber_length = 0 m; must be > 0"},
      {[](P& p) { p.tendon_slack_length = NAN; }, "tendon_slack_length = nan m: must be finite"},
      {[](P& p) { p.pennation_angle_at_optimal = kPi / 2; },
       "pennation_angle_at_optimal = 1.5707963267948966 rad; must be in [0, pi/2)"},
      {[](P& p) { p.pennation_angle_at_optimal = -0.1; }, "pennation_angle_at_optimal = -0.1 rad; must be in [0, pi/2)"},
      {[](P& p) { p.max_contraction_velocity = 0; }, "max_contraction_velocity = 0 optimal fiber lengths/s; must be > 0"},
      {[](P& p) { p.activation_time_constant = -0.01; }, "activation_time_constant = -0.01 s; must be > 0"},
      {[](P& p) { p.deactivation_time_constant = 0; }, "deactivation_time_constant = 0 s; must be > 0"},
      {[](P& p) { p.minimum_activation = 1; }, "minimum_activation = 1; must be in [0, 1)"},
      {[](P& p) { p.max_pennation_angle = 1.6; }, "max_pennation_angle = 1.6 rad; must be < pi/2"},
      {[](P& p) { p.pennation_angle_at_optimal = 0.5; p.max_pennation_angle = 0.4; },
       "max_pennation_angle = 0.4 rad; must be > pennation_angle_at_optimal = 0.5 rad"},
      {[](P& p) { p.thelen.max_lengthening_force = 1.0; }, "thelen max_lengthening_force = 1; must be > 1 = 1"},
      {[](P& p) { p.thelen.tendon_strain_at_max_force = 0; }, "thelen tendon_strain_at_max_force = 0; must be > 0"},
      {[](P& p) { p.thelen.fv_linear_extrapolation_threshold = 1.5; },
       "thelen fv_linear_extrapolation_threshold = 1.5; must be < 1"},
      {[](P& p) { p.thelen.fv_linear_extrapolation_threshold = 0.7; },
       "thelen fv_linear_extrapolation_threshold = 0.7; must be > 1 / max_lengthening_force = 0.7142857142857143"},
      {[](P& p) { p.millard.active_transition_norm_fiber_length = 0.3; },
       "millard active_transition_norm_fiber_length = 0.3; must be > active_min_norm_fiber_length = 0.4441"},
      {[](P& p) { p.millard.active_max_norm_fiber_length = 0.9; }, "millard active_max_norm_fiber_length = 0.9; must be > 1 = 1"},
      {[](P& p) { p.millard.active_shallow_ascending_slope = 4; },
       "millard active_shallow_ascending_slope = 4; must be < 1 / (1 - active_transition_norm_fiber_length) = 3.7037037037037033"},
      {[](P& p) { p.millard.passive_curviness = 1.2; }, "millard passive_curviness = 1.2; must be in [0, 1]"},
      {[](P& p) { p.millard.tendon_stiffness_at_one_norm_force = 10; },
       "millard tendon_stiffness_at_one_norm_force = 10; must be > 1 / tendon_strain_at_one_norm_force = 20.408163265306122"},
      {[](P& p) { p.millard.fv_isometric_slope = 0.5; }, "millard fv_isometric_slope = 0.5; must be > 1 = 1"},
      {[](P& p) { p.millard.fiber_damping = -0.1; }, "millard fiber_damping = -0.1; must be >= 0"},
      {[](P& p) { p.millard.tendon_norm_force_at_toe_end = 1; }, "millard tendon_norm_force_at_toe_end = 1; must be in (0, 1)"},
      {[](P& p) { p.degroote.active_force_width_scale = 0.5; }, "degroote active_force_width_scale = 0.5; must be >= 1"},
      {[](P& p) { p.degroote.tendon_strain_at_one_norm_force = 0; },
       "degroote tendon_strain_at_one_norm_force = 0; must be > 0"},
      {[](P& p) { p.degroote.fiber_damping = -0.1; }, "degroote fiber_damping = -0.1; must be >= 0"},
  };
  for (const auto& [edit, message] : cases)
    requireRejected([&](ModelData& d) { edit(d.muscles[0].parameters); }, m + message);
}

TEST_CASE("an elastic-tendon muscle that inverts f_V needs minimum_activation >= 0.01, with file:line") {
  const std::string m = "arm.xml:40: <muscle name=\"biceps\">: ";
  // Thelen: the muscle library used to refuse this itself, without file:line
  requireRejected([](ModelData& d) { d.muscles[0].parameters.minimum_activation = 0.005; },
                  m + "minimum_activation = 0.005; an elastic-tendon thelen2003 muscle needs >= 0.01");
  // Millard below 0.001 damping (classic Hill): the model used to demand only a_min > 0
  requireRejected(
      [](ModelData& d) {
        MuscleParameters& p = d.muscles[0].parameters;
        p.family = MuscleFamily::Millard2012;
        p.minimum_activation = 0.005;
        p.millard.fiber_damping = 0.0005;
      },
      m + "minimum_activation = 0.005; an elastic-tendon millard2012 muscle with fiber_damping = 0.0005 (below 0.001: "
          "classic Hill) needs >= 0.01");
  // De Groote without damping: the model used to accept it
  requireRejected(
      [](ModelData& d) {
        MuscleParameters& p = d.muscles[0].parameters;
        p.family = MuscleFamily::DeGrooteFregly2016;
        p.minimum_activation = 0;
      },
      m + "minimum_activation = 0; an elastic-tendon degroote_fregly2016 muscle with fiber_damping = 0 needs >= 0.01");
  // stiff tendons and damped fibres may have zero minimum activation
  for (MuscleFamily family : {MuscleFamily::Thelen2003, MuscleFamily::Millard2012, MuscleFamily::DeGrooteFregly2016}) {
    ModelData d = makeArm();
    d.muscles[0].parameters.family = family;
    d.muscles[0].parameters.minimum_activation = 0;
    d.muscles[0].parameters.tendon = TendonModel::Stiff;
    CHECK_NOTHROW(Model(d));
  }
  ModelData damped = makeArm();
  damped.muscles[0].parameters.family = MuscleFamily::DeGrooteFregly2016;
  damped.muscles[0].parameters.minimum_activation = 0;
  damped.muscles[0].parameters.degroote.fiber_damping = 0.01;
  CHECK_NOTHROW(Model(damped));
}

TEST_CASE("the model's muscle rules are the muscle library's: every accepted muscle compiles and runs") {
  // one set of rules: whatever the Model accepts, Musculotendon builds (its constructor
  // aborts on a precondition the Model did not guarantee) and gives a finite fibre
  // velocity at zero activation (clamped to a_min), where an inverted f_V is singular
  int accepted = 0, rejected = 0;
  for (MuscleFamily family : {MuscleFamily::Thelen2003, MuscleFamily::Millard2012, MuscleFamily::DeGrooteFregly2016})
    for (TendonModel tendon : {TendonModel::Elastic, TendonModel::Stiff})
      for (double damping : {0.0, 0.0005, 0.001, 0.1})
        for (double minimum : {0.0, 0.005, 0.01, 0.05}) {
          ModelData d = makeArm();
          MuscleParameters& p = d.muscles[0].parameters;
          p.family = family;
          p.tendon = tendon;
          p.millard.fiber_damping = damping;
          p.degroote.fiber_damping = damping;
          p.minimum_activation = minimum;
          std::unique_ptr<Model> model;
          try {
            model = std::make_unique<Model>(d);
          } catch (const InputError& e) {
            CHECK_THAT(e.what(), Contains("arm.xml:40: <muscle name=\"biceps\">: minimum_activation = "));
            ++rejected;
            continue;
          }
          ++accepted;
          const Musculotendon muscle(model->muscles()[0].parameters, "biceps");
          const double l = p.optimal_fiber_length * std::cos(p.pennation_angle_at_optimal) + p.tendon_slack_length;
          const double fiber_length = p.optimal_fiber_length;
          const ContractionInfo c = tendon == TendonModel::Elastic
                                        ? calcElasticTendonContraction(muscle, 0.0, 1.05 * l, 0.0, fiber_length)
                                        : calcStiffTendonContraction(muscle, 0.0, l, 0.0);
          INFO("family " << family << " tendon " << static_cast<int>(tendon) << " damping "
                         << damping << " a_min " << minimum);
          CHECK(std::isfinite(c.fiber_velocity));
          CHECK(std::isfinite(c.tendon_force));
        }
  // rejected, each with a_min 0 or 0.005: Thelen elastic at any damping (4 x 2), Millard
  // elastic with damping 0 or 0.0005 (2 x 2), De Groote elastic with damping 0 (1 x 2)
  CHECK(rejected == 8 + 4 + 2);
  CHECK(accepted == 3 * 2 * 4 * 4 - rejected);
}

TEST_CASE("every element needs a name") {
  requireRejected([](ModelData& d) { d.bodies[1].name.clear(); }, "arm.xml:4: <body>: name is empty");
  requireRejected([](ModelData& d) { d.joints[1].name.clear(); }, "arm.xml:12: <joint>: name is empty");
  requireRejected([](ModelData& d) { coordinateOf(d, 1, 0).name.clear(); },
                  "arm.xml:13: <coordinate>: name is empty (in joint \"elbow\")");
  requireRejected([](ModelData& d) { d.stations[0].name.clear(); }, "arm.xml:30: <station>: name is empty");
  requireRejected([](ModelData& d) { d.muscles[0].name.clear(); }, "arm.xml:40: <muscle>: name is empty");
  requireRejected(
      [](ModelData& d) {
        d.couplers = {makeCoupler("", "elbow_flex", "shoulder_flex", 20)};
      },
      "arm.xml:20: <coupler>: name is empty");
}

TEST_CASE("the model rejects muscle paths that do not resolve") {
  requireRejected([](ModelData& d) { d.muscles[0].path.points.resize(1); },
                  "arm.xml:40: <muscle name=\"biceps\">: path has 1 point(s); needs at least 2");
  requireRejected([](ModelData& d) { d.muscles[0].path.points[2].body = "forarm"; },
                  "arm.xml:43: <fixed_point>: body = \"forarm\" is not a body");
  requireRejected([](ModelData& d) { d.muscles[0].path.points[1].coordinate = "elbo_flex"; },
                  "arm.xml:42: <via_point>: coordinate = \"elbo_flex\" is not a coordinate");
  requireRejected(
      [](ModelData& d) {
        d.muscles[0].path.points[1].range_min = 1.0;
        d.muscles[0].path.points[1].range_max = 0.5;
      },
      "arm.xml:42: <via_point>: range = \"1 0.5\": min must be <= max");
  requireRejected([](ModelData& d) { std::swap(d.muscles[0].path.points[1], d.muscles[0].path.points[2]); },
                  "arm.xml:42: <via_point>: a via point cannot be the insertion of muscle \"biceps\"");
  requireRejected([](ModelData& d) { d.muscles[0].path.points[1].coordinate = "wrist_y"; },
                  "arm.xml:42: <via_point>: coordinate = \"wrist_y\" is a rotational coordinate of ball joint \"wrist\"");
  requireRejected(
      [](ModelData& d) {
        PathPoint& p = d.muscles[0].path.points[2];
        p.kind = PathPointKind::Moving;
        p.name = "insertion";
        p.moving_coordinate[1] = "elbow_flexion";
        p.moving_function[1] = Function::linear(0.01, 0);
      },
      "arm.xml:43: <moving_point name=\"insertion\">: y coordinate = \"elbow_flexion\" is not a coordinate");
  requireRejected([](ModelData& d) { d.muscles.push_back(d.muscles[0]); },
                  "arm.xml:40: <muscle name=\"biceps\">: a muscle with this name is already defined");
}

TEST_CASE("joint kinds have their documented names and coordinate counts") {
  CHECK(std::string(jointKindName(JointKind::Universal)) == "universal");
  CHECK(jointKindCoordinateCount(JointKind::Weld) == 0);
  CHECK(jointKindCoordinateCount(JointKind::Planar) == 3);
  CHECK(jointKindCoordinateCount(JointKind::Free) == 6);
  CHECK(jointKindCoordinateCount(JointKind::Custom) == -1);
  CHECK(std::string(functionKindName(FunctionKind::NaturalCubicSpline)) == "natural_cubic_spline");
}
