// OpenSim's ScapulothoracicJoint through the importer and the native format: the shared
// thoracoscapular shoulder model's scapula poses against OpenSim 4.6
// (validation/reference/generate_osim_scapulothoracic.py), OpenSim's property defaults and
// speed convention, the native <scapulothoracic> element's round trip and its errors.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "model/model_compare.h"
#include "skeleton/skeleton.h"
#include "support/csv_table.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

namespace myospace {
namespace {

using Catch::Matchers::Contains;

const char* const kShoulder = "models/opensim/ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim";

const Joint& findJoint(const ModelData& data, const std::string& name) {
  for (const Joint& j : data.joints)
    if (j.name == name) return j;
  FAIL("no joint " << name);
  return data.joints.front();
}

std::string writeTemporary(const std::string& name, const std::string& extension, const std::string& text) {
  const std::string path = test::programScratchDirectory().file("scapulothoracic_" + name + extension);
  std::ofstream(path) << text;
  return path;
}

// one body on a ScapulothoracicJoint to ground; `properties` are the joint's extra lines
std::string oneJointOsim(const std::string& properties, const std::string& rotation_speed = "0") {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="st">
    <BodySet><objects>
      <Body name="scapula"><mass>0.7</mass><inertia>0.001 0.001 0.001 0 0 0</inertia></Body>
    </objects></BodySet>
    <JointSet><objects>
      <ScapulothoracicJoint name="st">
        <socket_parent_frame>/ground</socket_parent_frame>
        <socket_child_frame>/bodyset/scapula</socket_child_frame>
        <coordinates>
          <Coordinate name="abd"><default_value>0.2</default_value></Coordinate>
          <Coordinate name="elv"><default_value>-0.3</default_value></Coordinate>
          <Coordinate name="rot"><default_speed_value>)" +
         rotation_speed + R"(</default_speed_value></Coordinate>
          <Coordinate name="wing"/>
        </coordinates>
)" + properties +
         R"(
      </ScapulothoracicJoint>
    </objects></JointSet>
  </Model>
</OpenSimDocument>
)";
}

}  // namespace

TEST_CASE("the shoulder model's scapula poses match OpenSim 4.6", "[convert][scapulothoracic]") {
  MYO_REQUIRE_SHARED(kShoulder);
  ConversionReport report;
  ModelData data = convertOsim(test::sharedPath(kShoulder), ConvertOptions{}, &report);  // strict
  CHECK(report.warnings.empty());
  // the radius's inertia fails Simbody's test; on its locked radioulnar joint it is used as given
  for (const Body& b : data.bodies)
    if (b.name == "radius") CHECK(b.allow_nonphysical_inertia);
  const Joint& st = findJoint(data, "scapulothoracic");
  REQUIRE(st.kind == JointKind::Scapulothoracic);
  REQUIRE(st.coordinates.size() == 4);
  CHECK(st.coordinates[0].name == "scapula_abduction");
  CHECK(st.coordinates[3].name == "scapula_winging");
  CHECK(st.coordinates[0].default_value == -0.31156113764349197);
  CHECK(st.coordinates[0].clamped);
  CHECK(st.scapulothoracic.ellipsoid_radii == Vec3(0.082997500000000002, 0.199991, 0.083001000000000005));
  CHECK(st.scapulothoracic.winging_axis_origin[0] == 0);
  CHECK(st.scapulothoracic.winging_axis_direction == 0);
  const int joint_index = static_cast<int>(&st - data.joints.data());
  // the poses need the skeleton only; two muscles (SerratusAnterior_I, _S: stiff tendons
  // with tendon_slack_length 0, which the native model rejects) would stop Model()
  data.muscles.clear();
  data.wrap_objects.clear();

  const test::CsvTable table = test::readCsv(test::repoPath("validation/reference/opensim46_scapulothoracic_poses.csv"));
  REQUIRE(table.rows.size() == 12);
  const int first_coordinate = table.column("winging_direction") + 1, first_pose = table.column("p_x");
  REQUIRE(first_coordinate > 0);
  REQUIRE(first_pose == first_coordinate + 10);
  // 10 significant digits in the file: 5e-11 relative on positions of ~0.2 m and rotation
  // entries of ~1 (the coordinate values are exact in the file except the model's default
  // values, whose last-digit rounding moves the pose by ~1e-11); OpenSim composes the
  // same rotations through three mobilizers, a few round-offs
  constexpr double kPositionTolerance = 1e-9;  // m
  constexpr double kRotationTolerance = 1e-9;  // rotation-matrix entries (rad for small angles)
  double worst_position = 0, worst_rotation = 0;
  for (const std::vector<std::string>& row : table.rows) {
    ScapulothoracicParameters& p = data.joints[joint_index].scapulothoracic;
    p.winging_axis_origin = {std::stod(row[1]), std::stod(row[2])};
    p.winging_axis_direction = std::stod(row[3]);
    const Model model(data);
    Skeleton skeleton(model);
    VectorX q = skeleton.defaultQ();
    for (int c = first_coordinate; c < first_pose; ++c) {
      const int index = model.findCoordinateIndex(table.header[c]);
      REQUIRE(index >= 0);
      q[skeleton.coordinateQIndex(index)] = std::stod(row[c]);
    }
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    const BodyPose pose = skeleton.bodyPose(model.findBodyIndex("scapula"));
    INFO(row[0] << " row with abduction " << row[first_coordinate + 6]);
    for (int i = 0; i < 3; ++i) {
      const double dp = std::fabs(pose.p_GB[i] - std::stod(row[first_pose + i]));
      CHECK(dp < kPositionTolerance);
      worst_position = std::max(worst_position, dp);
      for (int k = 0; k < 3; ++k) {
        const double dr = std::fabs(pose.R_GB(i, k) - std::stod(row[first_pose + 3 + 3 * i + k]));
        CHECK(dr < kRotationTolerance);
        worst_rotation = std::max(worst_rotation, dr);
      }
    }
  }
  CHECK(worst_position < kPositionTolerance);
  CHECK(worst_rotation < kRotationTolerance);
}

TEST_CASE("ScapulothoracicJoint properties take OpenSim's defaults; speeds become angle rates",
          "[convert][scapulothoracic]") {
  SECTION("winging origin and direction default to 0") {
    const ModelData data = convertOsim(writeTemporary(
        "defaults", ".osim", oneJointOsim("<thoracic_ellipsoid_radii_x_y_z>0.08 0.2 0.09</thoracic_ellipsoid_radii_x_y_z>")));
    const Joint& j = findJoint(data, "st");
    CHECK(j.kind == JointKind::Scapulothoracic);
    CHECK(j.scapulothoracic.ellipsoid_radii == Vec3(0.08, 0.2, 0.09));
    CHECK(j.scapulothoracic.winging_axis_origin == std::array<double, 2>{0, 0});
    CHECK(j.scapulothoracic.winging_axis_direction == 0);
    for (const Coordinate& c : j.coordinates) CHECK(c.motion == MotionType::Rotational);
    CHECK_NOTHROW(Model(data));
  }
  SECTION("given winging properties are read") {
    const ModelData data = convertOsim(writeTemporary(
        "given", ".osim",
        oneJointOsim("<thoracic_ellipsoid_radii_x_y_z>0.08 0.2 0.09</thoracic_ellipsoid_radii_x_y_z>\n"
                     "<scapula_winging_axis_origin>0.01 -0.02</scapula_winging_axis_origin>\n"
                     "<scapula_winging_axis_direction>0.3</scapula_winging_axis_direction>")));
    const Joint& j = findJoint(data, "st");
    CHECK(j.scapulothoracic.winging_axis_origin == std::array<double, 2>{0.01, -0.02});
    CHECK(j.scapulothoracic.winging_axis_direction == 0.3);
  }
  SECTION("the radii are required (OpenSim's default is NaN), and must be positive") {
    CHECK_THROWS_WITH(convertOsim(writeTemporary("no_radii", ".osim", oneJointOsim(""))),
                      Contains(":8:") && Contains("thoracic_ellipsoid_radii_x_y_z"));
    CHECK_THROWS_WITH(convertOsim(writeTemporary("zero_radius", ".osim",
                                                 oneJointOsim("<thoracic_ellipsoid_radii_x_y_z>0.08 0 0.09"
                                                              "</thoracic_ellipsoid_radii_x_y_z>"))),
                      Contains(":17:") && Contains("must be > 0"));
  }
  SECTION("OpenSim's ellipsoid speeds (angular velocity) are converted to angle rates") {
    ConversionReport report;
    const ModelData data = convertOsim(
        writeTemporary("speed", ".osim",
                       oneJointOsim("<thoracic_ellipsoid_radii_x_y_z>0.08 0.2 0.09</thoracic_ellipsoid_radii_x_y_z>", "1.5")),
        {}, &report);
    const Joint& j = findJoint(data, "st");
    CHECK(j.coordinates[2].default_speed != 1.5);  // converted
    CHECK(report.notes.size() >= 1);
    // OpenSim's speeds (0, 0, 1.5) are w in its ellipsoid frame E, which is the parent
    // frame turned +90 degrees about z: in the parent frame (ground here) w = (0, 0, 1.5)
    // too (Rz(90) (x, y, z) = (-y, x, z)); the converted rates give that angular velocity
    Skeleton skeleton{Model(data)};
    CHECK((skeleton.calcBodyAngularVelocity(1) - Vec3(0, 0, 1.5)).norm() < 1e-14);
  }
}

TEST_CASE("native scapulothoracic joints round-trip and report errors with lines", "[io][scapulothoracic]") {
  const std::string model = R"(<myospace_model version="1" name="st">
  <bodies>
    <body name="scapula" mass="0.7" inertia="0.001 0.001 0.001"/>
  </bodies>
  <joints>
    <joint name="st" kind="scapulothoracic" parent="ground" child="scapula">
      <coordinate name="a" default_value="0.1"/>
      <coordinate name="e"/>
      <coordinate name="r"/>
      <coordinate name="w" range="-1.5 1.5"/>
      GEOMETRY
    </joint>
  </joints>
</myospace_model>
)";
  auto with = [&](const std::string& geometry) {
    std::string text = model;
    text.replace(text.find("GEOMETRY"), 8, geometry);
    return text;
  };
  SECTION("round trip") {
    const Model parsed = parseModelXml(
        with(R"(<scapulothoracic ellipsoid_radii="0.08 0.2 0.09" winging_axis_origin="0.01 -0.02" winging_axis_direction="0.3"/>)"),
        "st.xml");
    const ModelData& data = parsed.data();
    const Joint& j = findJoint(data, "st");
    CHECK(j.kind == JointKind::Scapulothoracic);
    CHECK(j.scapulothoracic.ellipsoid_radii == Vec3(0.08, 0.2, 0.09));
    CHECK(j.scapulothoracic.winging_axis_origin == std::array<double, 2>{0.01, -0.02});
    CHECK(j.scapulothoracic.winging_axis_direction == 0.3);
    CHECK(j.coordinates[3].motion == MotionType::Rotational);
    const std::string written = modelToXml(parsed);
    CHECK_THAT(written, Contains("kind=\"scapulothoracic\"") && Contains("<scapulothoracic"));
    const Model back = parseModelXml(written, "written.xml");
    std::string difference;
    CHECK(sameModel(data, back.data(), &difference));
    INFO(difference);
    // and it differs when the geometry does
    ModelData other = back.data();
    other.joints[0].scapulothoracic.winging_axis_direction = 0.31;
    CHECK_FALSE(sameModel(data, other));
    other.joints[0].scapulothoracic.winging_axis_direction = 0.3;
    other.joints[0].scapulothoracic.winging_axis_origin[1] = -0.021;
    CHECK_FALSE(sameModel(data, other));
  }
  SECTION("errors name the file, line and value") {
    CHECK_THROWS_WITH(parseModelXml(with(""), "st.xml"),
                      Contains("st.xml:6:") && Contains("<scapulothoracic ellipsoid_radii"));
    CHECK_THROWS_WITH(parseModelXml(with(R"(<scapulothoracic ellipsoid_radii="0.08 -0.2 0.09"/>)"), "st.xml"),
                      Contains("st.xml:11:") && Contains("must be > 0"));
    CHECK_THROWS_WITH(parseModelXml(with(R"(<scapulothoracic ellipsoid_radii="0.08 0.2"/>)"), "st.xml"),
                      Contains("st.xml:11:") && Contains("ellipsoid_radii"));
    CHECK_THROWS_WITH(parseModelXml(with(R"(<scapulothoracic ellipsoid_radii="0.08 0.2 0.09" winging_axis_origin="0 0 0"/>)"),
                                    "st.xml"),
                      Contains("st.xml:11:") && Contains("winging_axis_origin"));
    CHECK_THROWS_WITH(parseModelXml(with(R"(<scapulothoracic ellipsoid_radii="0.08 0.2 0.09" axis="1 0 0"/>)"), "st.xml"),
                      Contains("st.xml:11:") && Contains("axis"));
    CHECK_THROWS_WITH(parseModelXml(with(R"(<scapulothoracic ellipsoid_radii="0.08 0.2 0.09"/><scapulothoracic ellipsoid_radii="0.08 0.2 0.09"/>)"),
                                    "st.xml"),
                      Contains("st.xml:"));
    // a custom joint's axes are not allowed here, and a pin joint has no <scapulothoracic>
    CHECK_THROWS_WITH(parseModelXml(with(R"(<scapulothoracic ellipsoid_radii="0.08 0.2 0.09"/><rotation1 axis="1 0 0"/>)"),
                                    "st.xml"),
                      Contains("st.xml:11:") && Contains("rotation1"));
  }
  SECTION("the model checks programmatic geometry") {
    ModelData data = parseModelXml(with(R"(<scapulothoracic ellipsoid_radii="0.08 0.2 0.09"/>)"), "st.xml").data();
    data.joints[0].scapulothoracic.ellipsoid_radii = Vec3(0.08, 0.0, 0.09);
    CHECK_THROWS_WITH(Model(data), Contains("st.xml:11:") && Contains("ellipsoid_radii"));
    data.joints[0].scapulothoracic.ellipsoid_radii = Vec3(0.08, 0.2, 0.09);
    data.joints[0].scapulothoracic.winging_axis_direction = std::nan("");
    CHECK_THROWS_WITH(Model(data), Contains("winging_axis_direction"));
  }
}

}  // namespace myospace
