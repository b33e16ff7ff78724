// Tests of io/model_xml.h: the showcase model, round trips (write then read gives the same
// model), defaults, and every format error, each naming file, line, element and bad value.
// Small models are inline raw-string XML; the first line of each string is line 1.

#include "io/model_xml.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <unistd.h>

#include "model/model_compare.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using Catch::Matchers::Contains;
using namespace myospace;

namespace {

// A minimal valid model; tests edit one attribute of it. Line numbers: the <body> is on
// line 3, the <joint> on line 6, the <coordinate> on line 7, the <muscle> on line 11, its
// path points on lines 13 and 14.
std::string pendulum() {
  return R"(<myospace_model version="1" name="pendulum">
  <bodies>
    <body name="link" mass="1.5" mass_center="0 -0.25 0" inertia="0.03 0.001 0.03"/>
  </bodies>
  <joints>
    <joint name="hinge" kind="pin" parent="ground" child="link">
      <coordinate name="angle" range="-2 2"/>
    </joint>
  </joints>
  <muscles>
    <muscle name="flexor" max_isometric_force="100" optimal_fiber_length="0.1" tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="0.05 0 0"/>
        <fixed_point body="link" location="0.02 -0.2 0"/>
      </path>
    </muscle>
  </muscles>
</myospace_model>
)";
}

// `text` with the first occurrence of `from` replaced by `to` (which must occur).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

void requireRejected(const std::string& xml, const std::string& expected) {
  INFO("expected: " << expected);
  REQUIRE_THROWS_AS(parseModelXml(xml, "test.xml"), InputError);
  REQUIRE_THROWS_WITH(parseModelXml(xml, "test.xml"), Contains(expected));
}

void requireSameAfterRoundTrip(const Model& model) {
  const std::string text = modelToXml(model);
  const Model again = parseModelXml(text, "roundtrip.xml");
  std::string difference;
  INFO(difference);
  CHECK(sameModel(model.data(), again.data(), &difference));
  CHECK(difference == "");
  // and writing the re-read model gives the same text
  CHECK(modelToXml(again) == text);
}

// in this program's scratch directory: unique per run, removed at exit
std::string temporaryPath(const std::string& name) { return test::programScratchDirectory().file("io_test_" + name); }

}  // namespace

TEST_CASE("the showcase model uses every joint kind, constraint kind, force element kind and function kind") {
  const Model model = readModelXml(test::repoPath("data/models/showcase.xml"));
  std::set<JointKind> kinds;
  for (const Joint& j : model.joints()) kinds.insert(j.kind);
  CHECK(kinds.size() == 10);  // weld ... scapulothoracic, ellipsoid
  std::set<FunctionKind> functions;
  for (const Joint& j : model.joints())
    if (j.kind == JointKind::Custom)
      for (const SpatialAxis& axis : j.spatial) functions.insert(axis.function.kind());
  for (const auto& k : model.data().couplers) functions.insert(k.function.kind());
  CHECK(functions.count(FunctionKind::SimmSpline) == 1);
  CHECK(functions.count(FunctionKind::NaturalCubicSpline) == 1);
  CHECK(model.data().couplers.size() == 1);
  CHECK(model.data().welds.size() == 1);
  CHECK(model.data().points_on_line.size() == 1);
  CHECK(model.data().constant_distances.size() == 1);
  const ForceElements& forces = model.data().forces;
  CHECK(forces.coordinate_limits.size() == 1);
  CHECK(forces.coordinate_springs.size() == 1);
  CHECK(forces.point_springs.size() == 1);
  CHECK(forces.bushings.size() == 1);
  REQUIRE(forces.contacts.size() == 1);
  CHECK(forces.contacts[0].surfaces.size() == 2);
  bool via = false, moving = false, catmull = false;
  for (const Muscle& m : model.muscles()) {
    catmull = catmull || m.path.interpolation == PathInterpolation::CatmullRom;
    for (const PathPoint& p : m.path.points) {
      via = via || p.kind == PathPointKind::Via;
      moving = moving || p.kind == PathPointKind::Moving;
    }
  }
  CHECK(via);
  CHECK(moving);
  CHECK(catmull);
}

TEST_CASE("the showcase model's defaults satisfy its coupler and its weld") {
  const Model model = readModelXml(test::repoPath("data/models/showcase.xml"));
  const auto& coupler = model.data().couplers[0];
  const double knee = model.coordinate(model.findCoordinateIndex(coupler.independent)).default_value;
  const double patella = model.coordinate(model.findCoordinateIndex(coupler.dependent)).default_value;
  // the default is written with round-trip digits of the spline's value
  CHECK(patella == coupler.function.calcValue(knee));
  // with the arm's coordinates at zero and no joint-frame rotations on the way, the palm
  // (the weld's frame1) is at the sum of the joint frame offsets from ground to the hand;
  // the tool's free joint (F = ground frame) must start there
  Vec3 palm = model.data().welds[0].frame1.position;
  for (std::string body = model.data().welds[0].body1; body != "ground";) {
    const Joint& joint = model.joints()[model.findJointOfBody(body)];
    REQUIRE(joint.frame_in_parent.orientation.isZero(0));
    palm += joint.frame_in_parent.position - joint.frame_in_child.position;
    body = joint.parent_body;
  }
  // five additions of numbers below 2: a few ulps
  constexpr double kOffsetSum = 1e-15;
  const Joint& tool = model.joints()[model.findJointOfBody(model.data().welds[0].body2)];
  CHECK(tool.coordinates[3].default_value == Approx(palm.x()).margin(kOffsetSum));
  CHECK(tool.coordinates[4].default_value == Approx(palm.y()).margin(kOffsetSum));
  CHECK(tool.coordinates[5].default_value == Approx(palm.z()).margin(kOffsetSum));
}

TEST_CASE("reading keeps the line of every element") {
  const Model model = parseModelXml(pendulum(), "test.xml");
  CHECK(model.data().source.line == 1);
  CHECK(model.bodies()[0].source.file == "test.xml");
  CHECK(model.bodies()[0].source.line == 3);
  CHECK(model.joints()[0].source.line == 6);
  CHECK(model.joints()[0].coordinates[0].source.line == 7);
  CHECK(model.muscles()[0].source.line == 11);
  CHECK(model.muscles()[0].path.points[1].source.line == 14);
}

TEST_CASE("omitted values get the documented defaults") {
  const Model model = parseModelXml(pendulum(), "test.xml");
  const MuscleParameters defaults;
  const MuscleParameters& p = model.muscles()[0].parameters;
  CHECK(model.data().gravity == Vec3(0, -9.80665, 0));
  CHECK(model.bodies()[0].inertia_products == Vec3::Zero());
  CHECK(model.joints()[0].frame_in_parent.position == Vec3::Zero());
  CHECK(model.joints()[0].coordinates[0].motion == MotionType::Rotational);
  CHECK_FALSE(model.joints()[0].coordinates[0].clamped);
  CHECK(p.family == defaults.family);
  CHECK(p.max_contraction_velocity == defaults.max_contraction_velocity);
  CHECK(p.max_pennation_angle == defaults.max_pennation_angle);
  CHECK(p.thelen.max_lengthening_force == defaults.thelen.max_lengthening_force);
  CHECK(p.millard.tendon_stiffness_at_one_norm_force == defaults.millard.tendon_stiffness_at_one_norm_force);
  CHECK(model.muscles()[0].path.interpolation == PathInterpolation::Straight);
}

TEST_CASE("a custom joint's coordinate motion follows the axes that use it") {
  const std::string xml = R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="j" kind="custom" parent="ground" child="b">
      <coordinate name="turn"/>
      <coordinate name="both"/>
      <coordinate name="push"/>
      <rotation1 axis="0 0 1" coordinate="turn"/>
      <rotation2 axis="1 0 0" coordinate="both"/>
      <translation1 axis="1 0 0" coordinate="both"><linear slope="0.01"/></translation1>
      <translation2 axis="0 1 0" coordinate="push"/>
    </joint>
  </joints>
</myospace_model>)";
  const Model model = parseModelXml(xml, "custom.xml");
  const Joint& j = model.joints()[0];
  CHECK(j.coordinates[0].motion == MotionType::Rotational);
  CHECK(j.coordinates[1].motion == MotionType::Coupled);
  CHECK(j.coordinates[2].motion == MotionType::Translational);
  // an axis with a coordinate and no function is the identity; one without is constant 0
  CHECK(j.spatial[0].function == Function::linear(1, 0));
  CHECK(j.spatial[2].function == Function::constant(0));
  CHECK(j.spatial[2].axis == Vec3::UnitZ());
  CHECK(j.spatial[3].function == Function::linear(0.01, 0));
  requireSameAfterRoundTrip(model);
}

TEST_CASE("the showcase model written and read back is the same model") {
  requireSameAfterRoundTrip(readModelXml(test::repoPath("data/models/showcase.xml")));
}

TEST_CASE("a model built in code with unusual numbers round-trips exactly") {
  Model base = parseModelXml(pendulum(), "test.xml");
  ModelData d = base.data();
  d.name = "code & <built>";
  d.gravity = Vec3(0.1 + 0.2, -9.81, 1.0 / 3.0);
  d.bodies[0].mass = 1e-300 * 1e300 * 1.2345678901234567;
  d.bodies[0].inertia_products = Vec3(1e-17, -2.5e-9, 0);
  d.joints[0].frame_in_child.orientation = Vec3(kPi / 7, -kPi / 3, 2.0 / 3.0);
  d.joints[0].coordinates[0].default_speed = -0.7;
  d.joints[0].coordinates[0].locked = true;
  MuscleParameters& p = d.muscles[0].parameters;
  p.family = MuscleFamily::Millard2012;
  p.tendon = TendonModel::Stiff;
  p.activation_law = ActivationLaw::Paper2005;
  p.thelen.force_velocity_shape = 0.3000000000000001;
  p.millard.fiber_damping = 0.0;
  p.millard.passive_curviness = 0.123456789012345678;
  d.muscles[0].path.interpolation = PathInterpolation::CatmullRom;
  PathPoint moving;
  moving.name = "moving";
  moving.body = "link";
  moving.kind = PathPointKind::Moving;
  moving.location = Vec3(0.01, 0.02, 0.03);
  moving.moving_coordinate[0] = "angle";
  moving.moving_function[0] = Function::polynomial({1e-3, -2e-2, 0.1});
  moving.moving_coordinate[2] = "angle";
  moving.moving_function[2] = Function::piecewiseLinear({-1, 0, 1}, {0.0, 0.01, 0.015});
  d.muscles[0].path.points.insert(d.muscles[0].path.points.begin() + 1, moving);
  Station s;
  s.name = "tip";
  s.body = "link";
  s.location = Vec3(0, -0.5, 0);
  d.stations = {s};
  PointConstraint pc;
  pc.name = "tether";
  pc.body1 = "link";
  pc.body2 = "ground";
  pc.point1 = Vec3(0, -0.5, 0);
  pc.point2 = Vec3(0, -0.5, 0);
  d.points = {pc};
  requireSameAfterRoundTrip(Model(d));
}

TEST_CASE("writeModelXml writes a complete file and never a partial one") {
  const Model model = readModelXml(test::repoPath("data/models/showcase.xml"));
  const std::string path = temporaryPath("showcase.xml");
  writeModelXml(model, path);
  std::string difference;
  CHECK(sameModel(model.data(), readModelXml(path).data(), &difference));
  std::remove(path.c_str());
  REQUIRE_THROWS_WITH(writeModelXml(model, "/nonexistent-dir/m.xml"), Contains("/nonexistent-dir/m.xml"));
}

TEST_CASE("a missing file or malformed XML is reported with file and line") {
  REQUIRE_THROWS_WITH(readModelXml("/nonexistent/model.xml"),
                      Contains("/nonexistent/model.xml: cannot open model file"));
  requireRejected("<myospace_model version=\"1\">\n  <bodies>\n    <body name=link/>\n  </bodies>\n</myospace_model>\n",
                  "test.xml:3: malformed XML: XML_ERROR_PARSING_ATTRIBUTE (XMLElement name=body)");
  // tinyxml2 names the line of the element left open
  requireRejected("<myospace_model version=\"1\">\n  <bodies>\n  </bodes>\n</myospace_model>\n",
                  "test.xml:2: malformed XML: XML_ERROR_MISMATCHED_ELEMENT (XMLElement name=bodies)");
  requireRejected("<model version=\"1\"/>", "test.xml:1: root element is <model>; expected <myospace_model>");
  requireRejected("<myospace_model version=\"2\"/>",
                  "test.xml:1: <myospace_model>: version = \"2\" is not supported");
  requireRejected("<myospace_model/>", "test.xml:1: <myospace_model>: missing required attribute \"version\"");
}

TEST_CASE("unknown elements and attributes are errors naming the allowed ones") {
  requireRejected(edit(pendulum(), "mass=", "mas="),
                  "test.xml:3: <body name=\"link\">: unknown attribute \"mas\"; allowed: name, mass, mass_center, inertia, inertia_products");
  requireRejected(edit(pendulum(), "range=\"-2 2\"", "clamp=\"true\""), "test.xml:7: <coordinate name=\"angle\">: unknown attribute \"clamp\"");
  requireRejected(edit(pendulum(), "tendon_slack_length=\"0.2\"", "tendon_slack_length=\"0.2\" fiber_damping=\"0.1\""),
                  "test.xml:11: <muscle name=\"flexor\">: unknown attribute \"fiber_damping\"");
  requireRejected(edit(pendulum(), "location=\"0.05 0 0\"", "location=\"0.05 0 0\" coordinate=\"angle\""),
                  "test.xml:13: <fixed_point>: unknown attribute \"coordinate\"");
  const std::string bad_child = R"(<myospace_model version="1">
  <bodies>
    <bdy name="x"/>
  </bodies>
</myospace_model>)";
  requireRejected(bad_child, "test.xml:3: <bodies>: unknown element <bdy>; allowed here: <body>");
  const std::string rotation_in_pin = R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="j" kind="pin" parent="ground" child="b">
      <coordinate name="q"/>
      <rotation1 axis="0 0 1" coordinate="q"/>
    </joint>
  </joints>
</myospace_model>)";
  requireRejected(rotation_in_pin, "test.xml:6: <joint name=\"j\">: unknown element <rotation1>");
  const std::string text = R"(<myospace_model version="1">
  <gravity value="0 -9.81 0">down</gravity>
</myospace_model>)";
  requireRejected(text, "test.xml:2: <gravity>: unexpected text \"down\"");
  const std::string twice = R"(<myospace_model version="1">
  <gravity value="0 -9.81 0"/>
  <gravity value="0 -9.80 0"/>
</myospace_model>)";
  requireRejected(twice, "test.xml:3: <myospace_model>: <gravity> appears more than once (first at line 2)");
}

TEST_CASE("missing, non-numeric and non-finite values are errors naming the value") {
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" inertia="0.01 0.01 0.01"/></bodies>
</myospace_model>)",
                  "test.xml:2: <body name=\"b\">: missing required attribute \"mass\"");
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" mass="abc" inertia="0.01 0.01 0.01"/></bodies>
</myospace_model>)",
                  "test.xml:2: <body name=\"b\">: mass = \"abc\" is not a number");
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" mass="nan" inertia="0.01 0.01 0.01"/></bodies>
</myospace_model>)",
                  "test.xml:2: <body name=\"b\">: mass = nan: must be finite");
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" mass="1.5kg" inertia="0.01 0.01 0.01"/></bodies>
</myospace_model>)",
                  "mass = \"1.5kg\" is not a number");
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" mass="1e999" inertia="0.01 0.01 0.01"/></bodies>
</myospace_model>)",
                  "mass = \"1e999\" is not a number");
  requireRejected(edit(pendulum(), "range=", "default_value=\"-inf\" range="),
                  "test.xml:7: <coordinate name=\"angle\">: default_value = -inf: must be finite");
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" inertia="0.01 x 0.01"/></bodies>
</myospace_model>)",
                  "test.xml:2: <body name=\"b\">: inertia[1] = \"x\" is not a number");
  requireRejected(R"(<myospace_model version="1">
  <muscles>
    <muscle name="m" optimal_fiber_length="0.1" tendon_slack_length="0.2"><path/></muscle>
  </muscles>
</myospace_model>)",
                  "test.xml:3: <muscle name=\"m\">: missing required attribute \"max_isometric_force\"");
  requireRejected(R"(<myospace_model version="1">
  <muscles>
    <muscle name="m" max_isometric_force="1" optimal_fiber_length="0.1" tendon_slack_length="0.2"/>
  </muscles>
</myospace_model>)",
                  "test.xml:3: <muscle name=\"m\">: missing required element <path>");
}

TEST_CASE("vectors with the wrong number of components are errors") {
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" mass_center="0 1" inertia="0.01 0.01 0.01"/></bodies>
</myospace_model>)",
                  "test.xml:2: <body name=\"b\">: mass_center = \"0 1\": expected 3 space-separated numbers, got 2");
  requireRejected(edit(pendulum(), "range=\"-2 2\"", "range=\"-1 0 1\""),
                  "test.xml:7: <coordinate name=\"angle\">: range = \"-1 0 1\": expected 2 space-separated numbers, got 3");
  requireRejected(R"(<myospace_model version="1">
  <gravity value="0 -9.81 0 0"/>
</myospace_model>)",
                  "test.xml:2: <gravity>: value = \"0 -9.81 0 0\": expected 3 space-separated numbers, got 4");
}

TEST_CASE("unknown enumeration words are errors listing the allowed words") {
  requireRejected(R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" inertia="0.01 0.01 0.01"/></bodies>
  <joints><joint name="j" kind="hinge" parent="ground" child="b"/></joints>
</myospace_model>)",
                  "test.xml:3: <joint name=\"j\">: kind = \"hinge\" is not a joint kind; allowed: weld, pin, slider, universal, ball, planar, free, custom");
  requireRejected(edit(pendulum(), "range=", "motion=\"angular\" range="),
                  "test.xml:7: <coordinate name=\"angle\">: motion = \"angular\" is not a motion type; allowed: rotational, translational, coupled");
  requireRejected(edit(pendulum(), "range=", "clamped=\"yes\" range="),
                  "test.xml:7: <coordinate name=\"angle\">: clamped = \"yes\" is not a boolean; allowed: true, false");
  requireRejected(edit(pendulum(), "max_isometric_force", "family=\"hill\" max_isometric_force"),
                  "test.xml:11: <muscle name=\"flexor\">: family = \"hill\" is not a muscle family; allowed: thelen2003, millard2012, degroote_fregly2016, schutte1993");
  requireRejected(edit(pendulum(), "max_isometric_force", "tendon=\"rigid\" max_isometric_force"), "tendon = \"rigid\" is not a tendon model; allowed: elastic, stiff");
  requireRejected(edit(pendulum(), "max_isometric_force", "activation_law=\"fast\" max_isometric_force"),
                  "activation_law = \"fast\" is not an activation law; allowed: thelen2003, paper2005, schutte1993");
}

TEST_CASE("functions are read strictly, with the line of the function element") {
  const auto coupled = [](const std::string& function) {
    return R"(<myospace_model version="1">
  <bodies>
    <body name="a" mass="1" inertia="0.01 0.01 0.01"/>
    <body name="b" mass="1" inertia="0.01 0.01 0.01"/>
  </bodies>
  <joints>
    <joint name="ja" kind="pin" parent="ground" child="a"><coordinate name="qa"/></joint>
    <joint name="jb" kind="slider" parent="a" child="b"><coordinate name="qb"/></joint>
  </joints>
  <constraints>
    <coupler name="k" dependent="qb" independent="qa">
      )" + function + R"(
    </coupler>
  </constraints>
</myospace_model>)";
  };
  CHECK_NOTHROW(parseModelXml(coupled(R"(<simm_spline x="0 1 2" y="0 0.01 0.03"/>)"), "test.xml"));
  requireRejected(coupled(R"(<simm_spline x="0 1 0.5" y="0 0.01 0.03"/>)"),
                  "test.xml:12: <simm_spline>: x[2] = 0.5 after x[1] = 1: x must be strictly increasing");
  requireRejected(coupled(R"(<natural_cubic_spline x="0 1 2" y="0 0.01"/>)"),
                  "test.xml:12: <natural_cubic_spline>: x has 3 values but y has 2");
  requireRejected(coupled(R"(<linear intercept="1"/>)"), "test.xml:12: <linear>: missing required attribute \"slope\"");
  requireRejected(coupled(R"(<polynomial coefficients=""/>)"),
                  "test.xml:12: <polynomial>: coefficients = \"\": expected at least one number");
  requireRejected(coupled(R"(<constant value="1"/><constant value="2"/>)"),
                  "test.xml:12: <coupler name=\"k\">: has more than one function");
  requireRejected(coupled(""), "test.xml:11: <coupler name=\"k\">: needs a function child");
  requireRejected(coupled(R"(<spline x="0 1" y="0 1"/>)"), "test.xml:12: <coupler name=\"k\">: unknown element <spline>");
  requireRejected(coupled(R"(<piecewise_linear x="0 1" y="0 inf"/>)"),
                  "test.xml:12: <piecewise_linear>: y[1] = inf: must be finite");
}

TEST_CASE("a custom joint's axis naming another joint's coordinate is an error at the axis line") {
  const std::string xml = R"(<myospace_model version="1">
  <bodies><body name="b" mass="1" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="j" kind="custom" parent="ground" child="b">
      <coordinate name="q"/>
      <rotation1 axis="0 0 1" coordinate="p"/>
    </joint>
  </joints>
</myospace_model>)";
  requireRejected(xml, "test.xml:6: <rotation1>: coordinate = \"p\" is not a coordinate of joint \"j\"");
}

TEST_CASE("model validation errors name the line of the offending element") {
  requireRejected(edit(pendulum(), "inertia=", "inertia_products=\"0.05 0 0\" inertia="), "test.xml:3: <body name=\"link\">: inertia moments");
  const std::string bad_parent = R"(<myospace_model version="1">
  <bodies><body name="femur" mass="9" inertia="0.1 0.03 0.1"/></bodies>
  <joints>
    <joint name="knee" kind="pin" parent="femr" child="femur"><coordinate name="q"/></joint>
  </joints>
</myospace_model>)";
  requireRejected(edit(pendulum(), "range=\"-2 2\"", "range=\"2 -2\""),
                  "test.xml:7: <coordinate name=\"angle\">: range = \"2 -2\": min must be <= max");
  requireRejected(bad_parent, "test.xml:4: <joint name=\"knee\">: parent_body = \"femr\" is not a body");
  requireRejected(edit(pendulum(), "range=", "default_value=\"3\" clamped=\"true\" range="),
                  "test.xml:7: <coordinate name=\"angle\">: default_value = 3 rad is outside the range [-2, 2]");
  requireRejected(edit(pendulum(), "max_isometric_force", "pennation_angle_at_optimal=\"1.6\" max_isometric_force"),
                  "test.xml:11: <muscle name=\"flexor\">: pennation_angle_at_optimal = 1.6 rad; must be in [0, pi/2)");
  requireRejected(edit(pendulum(), "body=\"ground\" location", "name=\"origin\" body=\"grund\" location"),
                  "test.xml:13: <fixed_point name=\"origin\">: body = \"grund\" is not a body");
}

namespace {
// pendulum() with a wrap cylinder (lines 10-14) and a <wrap> in the muscle path (line 20)
std::string pendulumWithWrap() {
  const std::string with_object = edit(pendulum(), "  <muscles>", R"(  <wrap_objects>
    <wrap_object name="drum" body="link" kind="cylinder" dimensions="0.03 0.1 0">
      <frame position="0 -0.1 0" orientation="0 0 0.5"/>
    </wrap_object>
  </wrap_objects>
  <muscles>)");
  return edit(with_object, "      </path>", "        <wrap object=\"drum\" range=\"1 2\"/>\n      </path>");
}
}  // namespace

TEST_CASE("wrap objects and path wraps are read, written back and validated") {
  const Model model = parseModelXml(pendulumWithWrap(), "test.xml");
  REQUIRE(model.data().wrap_objects.size() == 1);
  CHECK(model.data().wrap_objects[0].frame.orientation.z() == 0.5);
  REQUIRE(model.muscles()[0].path.wraps.size() == 1);
  CHECK(model.muscles()[0].path.wraps[0].source.line == 20);
  CHECK(model.muscles()[0].path.wraps[0].range_end == 2);
  requireSameAfterRoundTrip(model);

  requireRejected(edit(pendulumWithWrap(), "object=\"drum\"", "object=\"drm\""),
                  "test.xml:20: <wrap object=\"drm\">: object = \"drm\" is not a wrap object (in muscle \"flexor\")");
  requireRejected(edit(pendulumWithWrap(), "range=\"1 2\"", "range=\"1 3\""),
                  "test.xml:20: <wrap object=\"drum\">: range = \"1 3\": must be -1 -1 (whole path) or 1 <= begin <= end <= 2");
  requireRejected(edit(pendulumWithWrap(), "dimensions=\"0.03 0.1 0\"", "dimensions=\"0 0.1 0\""),
                  "test.xml:11: <wrap_object name=\"drum\">: dimensions = \"0 0.1 0\" m: component 1 must be > 0");
  requireRejected(edit(pendulumWithWrap(), "body=\"link\" kind", "body=\"lnk\" kind"),
                  "test.xml:11: <wrap_object name=\"drum\">: body = \"lnk\" is not a body");
}

TEST_CASE("De Groote-Fregly curve parameters are read, written back and validated") {
  const std::string xml =
      edit(pendulum(), "      <path>", "      <degroote active_force_width_scale=\"1.5\" fiber_damping=\"0.01\"/>\n      <path>");
  const Model model = parseModelXml(xml, "test.xml");
  const DeGrooteFreglyCurveParameters defaults;
  CHECK(model.muscles()[0].parameters.degroote.active_force_width_scale == 1.5);
  CHECK(model.muscles()[0].parameters.degroote.fiber_damping == 0.01);
  CHECK(model.muscles()[0].parameters.degroote.tendon_strain_at_one_norm_force ==
        defaults.tendon_strain_at_one_norm_force);
  requireSameAfterRoundTrip(model);
  requireRejected(edit(xml, "active_force_width_scale=\"1.5\"", "active_force_width_scale=\"0.5\""),
                  "test.xml:11: <muscle name=\"flexor\">: degroote active_force_width_scale = 0.5; must be >= 1");
  requireRejected(edit(xml, "fiber_damping=\"0.01\"", "damping=\"0.01\""),
                  "test.xml:12: <degroote>: unknown attribute \"damping\"");
}

TEST_CASE("allow_nonphysical_inertia takes an inertia that passes Simbody's test though it is not physical") {
  // the thoracoscapular shoulder's clavicle: principal moments (1.44e-5, 2.47e-4, 3.23e-4)
  // fail the triangle inequality (1.44e-5 + 2.47e-4 < 3.23e-4), its body-axis entries pass
  // Simbody's test (moments' triangle inequality, |2 Iyz| <= Ixx, |2 Ixz| <= Iyy, |2 Ixy| <= Izz)
  auto model = [](const std::string& attributes, const std::string& products) {
    return std::string(R"(<myospace_model version="1" name="m">
  <bodies><body name="clavicle" mass="0.2" inertia="0.00026767372964065194 0.00026767372964065194 4.901323980777646e-05" inertia_products=")") +
           products + "\" " + attributes + R"(/></bodies>
  <joints><joint name="j" kind="pin" parent="ground" child="clavicle"><coordinate name="q"/></joint></joints>
</myospace_model>)";
  };
  const std::string clavicle = "-2.0942636311609564e-05 -7.717230909574294e-05 5.9260645548665655e-05";
  CHECK_THROWS_WITH(parseModelXml(model("", clavicle), "m.xml"),
                    Catch::Contains("m.xml:2") && Catch::Contains("are not a physical inertia") &&
                        Catch::Contains("allow_nonphysical_inertia"));
  const Model accepted = parseModelXml(model("allow_nonphysical_inertia=\"true\"", clavicle), "m.xml");
  CHECK(accepted.bodies()[0].allow_nonphysical_inertia);
  // written back with the attribute, read back the same
  CHECK(parseModelXml(modelToXml(accepted), "again.xml").bodies()[0].allow_nonphysical_inertia);
  // a product beyond Simbody's bound (|2 Ixy| = 1e-4 > Izz = 4.9e-5) is refused even so
  CHECK_THROWS_WITH(parseModelXml(model("allow_nonphysical_inertia=\"true\"", "5e-05 0 0"), "m.xml"),
                    Catch::Contains("fail Simbody's inertia test"));
}
