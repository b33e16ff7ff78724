// The .osim importer's forces other than muscles and its point-on-line and constant-distance
// constraints (lib/convert/osim_forces.cpp): OpenSim's BouncingBlock converts strictly with
// every element and follows OpenSim 4.6's forward run; CoordinateLimitForce's degrees become
// radians; omitted properties take OpenSim 4's defaults; bad values fail with file and line.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "convert/convert.h"
#include "sim/simulation.h"
#include "support/csv_table.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

constexpr double kDegree = kPi / 180.0;

std::string bouncingBlock(const char* file) { return test::sharedPath("models/opensim/BouncingBlock/") + file; }

std::string writeOsim(const std::string& name, const std::string& forces, const std::string& constraints = "",
                      const std::string& model_extra = "") {
  const std::string path = test::programScratchDirectory().file("osim_forces_" + name + ".osim");
  std::ofstream(path) << R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="m">
    <BodySet name="bodyset"><objects>
      <Body name="a"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body>
      <Body name="b"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <PinJoint name="pin">
        <socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/a</socket_child_frame>
        <coordinates><Coordinate name="angle"/></coordinates>
      </PinJoint>
      <SliderJoint name="rail">
        <socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/b</socket_child_frame>
        <coordinates><Coordinate name="x"/></coordinates>
      </SliderJoint>
    </objects></JointSet>
    <ConstraintSet name="constraintset"><objects>)" + constraints + R"(</objects></ConstraintSet>
    <ForceSet name="forceset"><objects>)" + forces + R"(</objects></ForceSet>)" + model_extra + R"(
  </Model>
</OpenSimDocument>
)";
  return path;
}

}  // namespace

TEST_CASE("BouncingBlock converts strictly with its constraints, contact, spring, limit and bushing") {
  MYO_REQUIRE_SHARED("models/opensim/BouncingBlock/bouncing_block.osim");
  // The file's <HuntCrossleyForce::ContactParametersSet> is a name with colons, which
  // namespace-aware parsers (Python's ElementTree) reject at line 528; XML 1.0 allows it and
  // tinyxml2 (like OpenSim's own parser) reads it.
  ConversionReport report;
  const ModelData d = convertOsim(bouncingBlock("bouncing_block.osim"), {}, &report);
  CHECK(report.warnings.empty());
  REQUIRE(d.points_on_line.size() == 2);
  CHECK(d.points_on_line[0].name == "lock_block_to_y_axis");
  CHECK(d.points_on_line[0].line_body == "ground");
  CHECK(d.points_on_line[0].follower_body == "block");
  CHECK(d.points_on_line[0].line_direction == Vec3(0, 1, 0));
  CHECK(d.points_on_line[1].follower_body == "link2");
  const ForceElements& f = d.forces;
  REQUIRE(f.coordinate_limits.size() == 1);
  const CoordinateLimitForce& knee = f.coordinate_limits[0];
  CHECK(knee.coordinate == "pin2_rot");
  // 20 N m/deg, limits 0 and -140 deg, damping 1 N m s/deg, transition 5 deg
  CHECK(knee.upper_stiffness == Approx(20 / kDegree).epsilon(1e-15));
  CHECK(knee.lower_stiffness == Approx(20 / kDegree).epsilon(1e-15));
  CHECK(knee.upper_limit == 0);
  CHECK(knee.lower_limit == Approx(-140 * kDegree).epsilon(1e-15));
  CHECK(knee.damping == Approx(1 / kDegree).epsilon(1e-15));
  CHECK(knee.transition == Approx(5 * kDegree).epsilon(1e-15));
  REQUIRE(f.point_springs.size() == 1);
  CHECK(f.point_springs[0].body1 == "block");
  CHECK(f.point_springs[0].body2 == "link2");
  CHECK(f.point_springs[0].stiffness == 2000);
  CHECK(f.point_springs[0].rest_length == 0.80000000000000004);
  REQUIRE(f.bushings.size() == 1);
  CHECK(f.bushings[0].body1 == "block");
  CHECK(f.bushings[0].body2 == "link1");
  CHECK(f.bushings[0].frame2.position == Vec3(0, 0.5, 0));
  CHECK(f.bushings[0].rotational_stiffness == Vec3(10, 10, 10));
  CHECK(f.bushings[0].rotational_damping == Vec3(0.1, 0.1, 0.1));
  REQUIRE(f.contacts.size() == 1);
  const ContactForce& contact = f.contacts[0];
  CHECK(contact.transition_velocity == 0.10000000000000001);
  REQUIRE(contact.surfaces.size() == 2);
  CHECK(contact.surfaces[0].name == "platform");
  CHECK(contact.surfaces[0].shape == ContactShape::HalfSpace);
  CHECK(contact.surfaces[0].body == "ground");
  CHECK(contact.surfaces[0].frame.orientation == Vec3(0, 0, -1.5707963300000001));
  CHECK(contact.surfaces[1].name == "heel");
  CHECK(contact.surfaces[1].shape == ContactShape::Sphere);
  CHECK(contact.surfaces[1].body == "link2");
  CHECK(contact.surfaces[1].radius == 0.050000000000000003);
  for (const ContactSurface& s : contact.surfaces) {
    CHECK(s.stiffness == 1e8);
    CHECK(s.dissipation == 0.5);
    CHECK(s.static_friction == 0.90000000000000002);
    CHECK(s.dynamic_friction == 0.90000000000000002);
    CHECK(s.viscous_friction == 0.59999999999999998);
  }
  CHECK_NOTHROW(Model(d));
}

TEST_CASE("Gait10dof18musc's ankle CoordinateLimitForce converts (per degree to per radian)") {
  MYO_REQUIRE_SHARED("models/opensim/Gait10dof18musc/subject01_metabolics_spring.osim");
  ConvertOptions lenient;
  lenient.lenient = true;  // for its Umberger2010 probe
  const ModelData d =
      convertOsim(test::sharedPath("models/opensim/Gait10dof18musc/subject01_metabolics_spring.osim"), lenient);
  REQUIRE(d.forces.coordinate_limits.size() == 1);
  const CoordinateLimitForce& c = d.forces.coordinate_limits[0];
  CHECK(c.name == "AnkleLimitSpringDamper");
  CHECK(c.coordinate == "ankle_angle_r");
  CHECK(c.upper_stiffness == Approx(10 / kDegree).epsilon(1e-15));
  CHECK(c.upper_limit == Approx(5 * kDegree).epsilon(1e-15));
  CHECK(c.lower_stiffness == Approx(1 / kDegree).epsilon(1e-15));
  CHECK(c.lower_limit == Approx(-90 * kDegree).epsilon(1e-15));
  CHECK(c.damping == Approx(0.01 / kDegree).epsilon(1e-15));
  CHECK(c.transition == Approx(2 * kDegree).epsilon(1e-15));
  CHECK_NOTHROW(Model(d));
}

TEST_CASE("omitted force and constraint properties take OpenSim 4's defaults") {
  const std::string path = writeOsim("defaults", R"(
      <CoordinateLimitForce name="rot"><coordinate>angle</coordinate></CoordinateLimitForce>
      <CoordinateLimitForce name="trans"><coordinate>x</coordinate><lower_limit>-1</lower_limit></CoordinateLimitForce>
      <SpringGeneralizedForce name="sgf"><coordinate>x</coordinate><stiffness>3</stiffness></SpringGeneralizedForce>
      <PointToPointSpring name="p2p"><socket_body1>/bodyset/a</socket_body1><socket_body2>/bodyset/b</socket_body2></PointToPointSpring>
      <BushingForce name="bush"><socket_frame1>/ground</socket_frame1><socket_frame2>/bodyset/a</socket_frame2></BushingForce>
      <CoordinateLimitForce name="off"><appliesForce>false</appliesForce><coordinate>x</coordinate></CoordinateLimitForce>)",
                                     R"(
      <PointOnLineConstraint><socket_line_body>/ground</socket_line_body><socket_follower_body>/bodyset/b</socket_follower_body>
        <line_direction_vec>2 0 0</line_direction_vec></PointOnLineConstraint>
      <ConstantDistanceConstraint name="rod"><socket_body_1>/bodyset/a</socket_body_1><socket_body_2>/bodyset/b</socket_body_2>
        <location_body_1>0 1 0</location_body_1><constant_distance>0.7</constant_distance></ConstantDistanceConstraint>)");
  ConversionReport report;
  const ModelData d = convertOsim(path, {}, &report);
  REQUIRE(d.forces.coordinate_limits.size() == 2);  // "off" left out with a note
  const CoordinateLimitForce& rot = d.forces.coordinate_limits[0];
  // OpenSim: stiffness 1 per degree, limits 0, damping 0.001 per degree/s, transition 0.1 deg
  CHECK(rot.upper_stiffness == Approx(1 / kDegree).epsilon(1e-15));
  CHECK(rot.lower_stiffness == Approx(1 / kDegree).epsilon(1e-15));
  CHECK(rot.upper_limit == 0);
  CHECK(rot.lower_limit == 0);
  CHECK(rot.damping == Approx(0.001 / kDegree).epsilon(1e-15));
  CHECK(rot.transition == Approx(0.1 * kDegree).epsilon(1e-15));
  const CoordinateLimitForce& trans = d.forces.coordinate_limits[1];  // a slider: SI as written
  CHECK(trans.upper_stiffness == 1);
  CHECK(trans.lower_limit == -1);
  CHECK(trans.damping == 0.001);
  CHECK(trans.transition == 0.1);
  REQUIRE(d.forces.coordinate_springs.size() == 1);
  CHECK(d.forces.coordinate_springs[0].stiffness == 3);
  CHECK(d.forces.coordinate_springs[0].rest_value == 0);
  CHECK(d.forces.coordinate_springs[0].viscosity == 0);
  REQUIRE(d.forces.point_springs.size() == 1);
  CHECK(d.forces.point_springs[0].stiffness == 1);
  CHECK(d.forces.point_springs[0].rest_length == 0);
  REQUIRE(d.forces.bushings.size() == 1);
  CHECK(d.forces.bushings[0].rotational_stiffness == Vec3::Zero());
  REQUIRE(d.points_on_line.size() == 1);
  CHECK(d.points_on_line[0].name.empty());  // unnamed, as OpenSim allows
  CHECK(d.points_on_line[0].line_direction == Vec3(2, 0, 0));
  REQUIRE(d.constant_distances.size() == 1);
  CHECK(d.constant_distances[0].point1 == Vec3(0, 1, 0));
  CHECK(d.constant_distances[0].distance == 0.7);
  bool noted = false;
  for (const std::string& n : report.notes) noted = noted || n.find("<CoordinateLimitForce name=\"off\">") != std::string::npos;
  CHECK(noted);
  CHECK_NOTHROW(Model(d));
}

TEST_CASE("bad force and constraint properties in a .osim are errors with file and line") {
  CHECK_THROWS_WITH(convertOsim(writeOsim("rod", "", "<ConstantDistanceConstraint name=\"r\"><socket_body_1>/bodyset/a</socket_body_1>"
                                                      "<socket_body_2>/bodyset/b</socket_body_2></ConstantDistanceConstraint>")),
                    Contains("osim_forces_rod.osim:18: <ConstantDistanceConstraint name=\"r\">: missing property <constant_distance>"));
  CHECK_THROWS_WITH(convertOsim(writeOsim("line", "", "<PointOnLineConstraint><socket_line_body>/ground</socket_line_body>"
                                                      "<socket_follower_body>/bodyset/b</socket_follower_body></PointOnLineConstraint>")),
                    Contains("line_direction_vec = 0 0 0"));
  CHECK_THROWS_WITH(convertOsim(writeOsim("coordinate", "<CoordinateLimitForce><coordinate>knee</coordinate></CoordinateLimitForce>")),
                    Contains("coordinate \"knee\" is not a coordinate"));
  CHECK_THROWS_WITH(convertOsim(writeOsim("geometry", "<HuntCrossleyForce name=\"hc\"><HuntCrossleyForce::ContactParametersSet><objects>"
                                                      "<HuntCrossleyForce::ContactParameters><geometry>floor</geometry>"
                                                      "</HuntCrossleyForce::ContactParameters></objects>"
                                                      "</HuntCrossleyForce::ContactParametersSet></HuntCrossleyForce>")),
                    Contains("geometry \"floor\" is not in the model's ContactGeometrySet"));
  // a stiffness of zero (OpenSim's default) would make OpenSim's damping term NaN: the Model refuses it
  CHECK_THROWS_WITH(Model(convertOsim(writeOsim("stiffness", "<CoordinateLimitForce name=\"z\"><coordinate>angle</coordinate>"
                                                             "<upper_stiffness>0</upper_stiffness></CoordinateLimitForce>"))),
                    Contains("<coordinate_limit name=\"z\">: upper_stiffness = 0; must be > 0"));
}

namespace {

// OpenSim 4.6's forward run (validation/reference/generate_osim_forces.py,
// generate_osim_expression_forces.py: RK-Merson at accuracy 1e-8 from the default state)
// against ours (CVODE at rtol 1e-8): worst errors
void compareForward(const std::string& path, const char* reference_file, double end_time, double& rotation,
                    double& translation) {
  const std::string file = path.substr(path.find_last_of('/') + 1);
  const Model model(convertOsim(path));
  Scenario scenario;
  scenario.end_time = end_time;
  scenario.integrator.relative_tolerance = 1e-8;
  scenario.integrator.absolute_tolerance = 1e-8;
  Simulation simulation(model, scenario);
  const Trajectory ours = simulation.run();
  INFO(ours.failure);
  REQUIRE(ours.complete);
  const test::CsvTable reference = test::readCsv(test::repoPath(reference_file));
  REQUIRE(reference.rows.size() == ours.numRows());
  rotation = translation = 0;
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const std::string column = model.coordinateNames()[c] + ".q";
    const int theirs = reference.column(column);
    REQUIRE(theirs >= 0);
    const std::vector<double> q = ours.column(column);
    double worst = 0, worst_time = 0;
    for (size_t r = 0; r < reference.rows.size(); ++r) {
      const double error = std::fabs(q[r] - std::stod(reference.rows[r][theirs]));
      if (error > worst) worst = error, worst_time = ours.times[r];
    }
    const bool translational = model.coordinate(c).motion == MotionType::Translational;
    WARN(file << " " << column << ": worst |ours - OpenSim| = " << worst << (translational ? " m" : " rad") << " at t = "
              << worst_time << " s");
    (translational ? translation : rotation) = std::max(translational ? translation : rotation, worst);
  }
  WARN(file << ": " << simulation.statistics().summary());
}

}  // namespace

TEST_CASE("BouncingBlock follows OpenSim 4.6's forward simulation") {
  MYO_REQUIRE_SHARED("models/opensim/BouncingBlock/bouncing_block.osim");
  for (const auto& [file, reference] :
       {std::pair<const char*, const char*>{"bouncing_block.osim", "validation/reference/opensim46_forward_bouncing_block.csv"},
        {"bouncing_block_weak_spring.osim", "validation/reference/opensim46_forward_bouncing_block_weak_spring.csv"}}) {
    INFO(file);
    double rotation = 0, translation = 0;
    compareForward(bouncingBlock(file), reference, 1.0, rotation, translation);
    // the issue's bounds: 1e-3 rad for rotations, 1e-4 m for translations
    CHECK(rotation < 1e-3);
    CHECK(translation < 1e-4);
  }
}

TEST_CASE("expression-based forces and smooth contact convert strictly (OpenSim 4.6's own file)") {
  // validation/reference/generate_osim_expression_forces.py wrote it with OpenSim 4.6
  ConversionReport report;
  const ModelData d =
      convertOsim(test::repoPath("data/models/opensim/opensim46_expression_forces.osim"), {}, &report);
  CHECK(report.warnings.empty());
  for (const std::string& n : report.notes) CHECK_THAT(n, !Contains("contact geometry"));
  const ForceElements& f = d.forces;
  REQUIRE(f.coordinate_expressions.size() == 2);
  CHECK(f.coordinate_expressions[0].name == "pin_law");
  CHECK(f.coordinate_expressions[0].coordinate == "pin_angle");
  CHECK(f.coordinate_expressions[0].expression ==
        "-10*q-0.5*qdot+2*sin(3*q)^2-step(q)*qdot^3+max(q,-0.2)/(1+square(qdot))");
  CHECK(f.coordinate_expressions[1].coordinate == "ty");
  REQUIRE(f.point_expressions.size() == 1);
  const PointExpression& tether = f.point_expressions[0];
  CHECK(tether.body1 == "link");
  CHECK(tether.body2 == "block");
  CHECK(tether.point1 == Vec3(0.1, -1, 0.05));
  CHECK(tether.point2 == Vec3(0.05, 0.1, -0.1));
  CHECK(tether.expression == "50*(d-0.8)+3*ddot+0.1*d^3+tanh(ddot)");
  REQUIRE(f.smooth_contacts.size() == 1);
  const SmoothContact& c = f.smooth_contacts[0];
  CHECK(c.name == "ball_contact");
  CHECK(c.sphere.name == "ball");
  CHECK(c.sphere.body == "block");
  CHECK(c.sphere.frame.position == Vec3(0.02, -0.1, 0.03));
  CHECK(c.sphere.radius == 0.05);
  CHECK(c.half_space.name == "floor");
  CHECK(c.half_space.body == "ground");
  CHECK(c.half_space.frame.orientation == Vec3(0, 0, -kPi / 2));
  CHECK(c.stiffness == 1e7);
  CHECK(c.dissipation == 2);
  CHECK(c.static_friction == 0.8);
  CHECK(c.dynamic_friction == 0.6);
  CHECK(c.viscous_friction == 0.4);
  CHECK(c.transition_velocity == 0.1);
  CHECK(c.constant_contact_force == 1e-5);  // omitted in the file: OpenSim's default
  CHECK(c.hertz_smoothing == 300);
  CHECK(c.hunt_crossley_smoothing == 50);
  CHECK_NOTHROW(Model(d));
}

namespace {

const char* const kContactGeometry = R"(
    <ContactGeometrySet name="contactgeometryset"><objects>
      <ContactSphere name="ball"><socket_frame>/bodyset/b</socket_frame><location>0 0.1 0</location><radius>0.2</radius></ContactSphere>
      <ContactHalfSpace name="floor"><socket_frame>/ground</socket_frame><orientation>0 0 -1.5707963267948966</orientation></ContactHalfSpace>
    </objects></ContactGeometrySet>)";

}  // namespace

TEST_CASE("expression forces: OpenSim strips whitespace; omitted properties take OpenSim 4's defaults") {
  const std::string path = writeOsim("expressions", R"(
      <ExpressionBasedCoordinateForce name="law"><coordinate>angle</coordinate><expression> -10 * q
        - 0.5 * qdot </expression></ExpressionBasedCoordinateForce>
      <ExpressionBasedCoordinateForce name="zero"><coordinate>x</coordinate></ExpressionBasedCoordinateForce>
      <ExpressionBasedPointToPointForce name="p2p"><body1>/bodyset/a</body1><body2>b</body2>
        <expression>-d</expression></ExpressionBasedPointToPointForce>
      <SmoothSphereHalfSpaceForce name="contact"><socket_sphere>/contactgeometryset/ball</socket_sphere>
        <socket_half_space>/contactgeometryset/floor</socket_half_space></SmoothSphereHalfSpaceForce>
      <ExpressionBasedCoordinateForce name="off"><appliesForce>false</appliesForce><coordinate>x</coordinate></ExpressionBasedCoordinateForce>)",
                                     "", kContactGeometry);
  ConversionReport report;
  const ModelData d = convertOsim(path, {}, &report);
  CHECK(report.warnings.empty());
  REQUIRE(d.forces.coordinate_expressions.size() == 2);  // "off" left out with a note
  CHECK(d.forces.coordinate_expressions[0].expression == "-10*q-0.5*qdot");
  CHECK(d.forces.coordinate_expressions[1].expression == "0.0");
  REQUIRE(d.forces.point_expressions.size() == 1);
  CHECK(d.forces.point_expressions[0].body1 == "a");
  CHECK(d.forces.point_expressions[0].body2 == "b");
  CHECK(d.forces.point_expressions[0].point1 == Vec3::Zero());
  REQUIRE(d.forces.smooth_contacts.size() == 1);
  const SmoothContact& c = d.forces.smooth_contacts[0];
  // OpenSim 4.6's constructProperties
  CHECK(c.stiffness == 1);
  CHECK(c.dissipation == 0);
  CHECK(c.static_friction == 0);
  CHECK(c.dynamic_friction == 0);
  CHECK(c.viscous_friction == 0);
  CHECK(c.transition_velocity == 0.01);
  CHECK(c.constant_contact_force == 1e-5);
  CHECK(c.hertz_smoothing == 300);
  CHECK(c.hunt_crossley_smoothing == 50);
  CHECK(c.sphere.body == "b");
  CHECK(c.sphere.frame.position == Vec3(0, 0.1, 0));
  CHECK(c.sphere.radius == 0.2);
  CHECK_NOTHROW(Model(d));
}

TEST_CASE("bad expression forces and smooth contacts in a .osim are errors with file and line") {
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("bad_expression", "<ExpressionBasedCoordinateForce name=\"e\"><coordinate>angle</coordinate>"
                                              "<expression>-10*q-</expression></ExpressionBasedCoordinateForce>")),
      Contains("osim_forces_bad_expression.osim:19: <expression>: expression \"-10*q-\" at character 7: expected a number"));
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("bad_variable", "<ExpressionBasedPointToPointForce name=\"p\"><body1>a</body1><body2>b</body2>"
                                            "<expression>10*q</expression></ExpressionBasedPointToPointForce>")),
      Contains("osim_forces_bad_variable.osim:19: <expression>: expression \"10*q\" at character 4: unknown variable \"q\" "
               "(the variables are d, ddot"));
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("bad_function", "<ExpressionBasedCoordinateForce name=\"e\"><coordinate>angle</coordinate>"
                                            "<expression>pow(q,3)</expression></ExpressionBasedCoordinateForce>")),
      Contains("osim_forces_bad_function.osim:19: <expression>: expression \"pow(q,3)\" at character 1: unknown function "
               "\"pow\" (not one of OpenSim's Lepton functions"));
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("bad_body", "<ExpressionBasedPointToPointForce name=\"p\"><body1>nope</body1><body2>b</body2>"
                                        "</ExpressionBasedPointToPointForce>")),
      Contains("frame \"nope\" is not a body or frame of the model"));
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("bad_coordinate", "<ExpressionBasedCoordinateForce><coordinate>knee</coordinate>"
                                              "</ExpressionBasedCoordinateForce>")),
      Contains("coordinate \"knee\" is not a coordinate"));
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("bad_socket", "<SmoothSphereHalfSpaceForce name=\"s\"><socket_sphere>/contactgeometryset/floor</socket_sphere>"
                                          "<socket_half_space>/contactgeometryset/floor</socket_half_space></SmoothSphereHalfSpaceForce>",
                            "", kContactGeometry)),
      Contains("osim_forces_bad_socket.osim:19: <socket_sphere>: socket_sphere = \"/contactgeometryset/floor\" is a "
               "ContactHalfSpace; expected a ContactSphere"));
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("missing_socket", "<SmoothSphereHalfSpaceForce name=\"s\"><socket_sphere>/contactgeometryset/ball</socket_sphere>"
                                              "</SmoothSphereHalfSpaceForce>", "", kContactGeometry)),
      Contains("osim_forces_missing_socket.osim:19: <SmoothSphereHalfSpaceForce name=\"s\">: missing property <socket_half_space>"));
  CHECK_THROWS_WITH(
      convertOsim(writeOsim("bad_number", "<SmoothSphereHalfSpaceForce name=\"s\"><socket_sphere>ball</socket_sphere>"
                                          "<socket_half_space>floor</socket_half_space><stiffness>0x10</stiffness>"
                                          "</SmoothSphereHalfSpaceForce>", "", kContactGeometry)),
      Contains("osim_forces_bad_number.osim:19"));
  // a negative stiffness converts; the Model refuses it naming the element
  CHECK_THROWS_WITH(
      Model(convertOsim(writeOsim("negative", "<SmoothSphereHalfSpaceForce name=\"s\"><socket_sphere>ball</socket_sphere>"
                                              "<socket_half_space>floor</socket_half_space><stiffness>-5</stiffness>"
                                              "</SmoothSphereHalfSpaceForce>", "", kContactGeometry))),
      Contains("<smooth_contact name=\"s\">: stiffness = -5 N/m^2; must be >= 0"));
}

TEST_CASE("the expression forces and smooth contact model follows OpenSim 4.6's forward simulation") {
  // validation/reference/generate_osim_expression_forces.py: 0.5 s with gravity, the ball
  // sliding and rolling on the floor, the tether and both expression laws acting
  double rotation = 0, translation = 0;
  compareForward(test::repoPath("data/models/opensim/opensim46_expression_forces.osim"),
                 "validation/reference/opensim46_forward_expression_forces.csv", 0.5, rotation, translation);
  // BouncingBlock's bounds: 1e-3 rad for rotations, 1e-4 m for translations
  CHECK(rotation < 1e-3);
  CHECK(translation < 1e-4);
}
