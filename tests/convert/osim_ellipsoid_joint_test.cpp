// OpenSim's EllipsoidJoint through the importer and the native `ellipsoid` joint kind: a
// body with mass on an ellipsoid joint against OpenSim 4.6's accelerations and poses
// (validation/reference/generate_osim_ellipsoid_joint.py), the native radii attribute's
// round trip, and the errors for missing or bad radii.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "model/model_compare.h"
#include "sim/simulation.h"
#include "skeleton/skeleton.h"
#include "support/csv_table.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

namespace myospace {
namespace {

using Catch::Matchers::Contains;

const char* const kModel = "data/models/opensim/ellipsoid_joint_test_model.osim";
const char* const kReference = "validation/reference/opensim46_ellipsoid_joint.csv";

std::string writeTemporary(const std::string& name, const std::string& text) {
  const std::string path = test::programScratchDirectory().file("ellipsoid_joint_" + name + ".osim");
  std::ofstream(path) << text;
  return path;
}

// one body on an EllipsoidJoint to ground (OpenSim 4 layout); `radii` is the joint's last
// property line (line 14 of the file), empty for none
std::string oneJointOsim(const std::string& radii) {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="ej">
    <BodySet><objects>
      <Body name="link"><mass>1</mass><inertia>0.01 0.01 0.01 0 0 0</inertia></Body>
    </objects></BodySet>
    <JointSet><objects>
      <EllipsoidJoint name="ej">
        <socket_parent_frame>/ground</socket_parent_frame>
        <socket_child_frame>/bodyset/link</socket_child_frame>
        <coordinates>
          <Coordinate name="rx"/><Coordinate name="ry"/><Coordinate name="rz"><clamped>true</clamped></Coordinate>
        </coordinates>
)" + radii + R"(
      </EllipsoidJoint>
    </objects></JointSet>
  </Model>
</OpenSimDocument>
)";
}

}  // namespace

TEST_CASE("an ellipsoid joint's accelerations and poses match OpenSim 4.6", "[convert][ellipsoid_joint]") {
  ModelData data = convertOsim(test::repoPath(kModel));  // strict
  REQUIRE(data.joints.size() == 1);
  const Joint& joint = data.joints[0];
  CHECK(joint.kind == JointKind::Ellipsoid);
  CHECK(joint.ellipsoid_radii == Vec3(0.07, 0.15, 0.1));
  REQUIRE(joint.coordinates.size() == 3);
  CHECK(joint.coordinates[0].name == "rx");
  CHECK(joint.coordinates[2].name == "rz");
  for (const Coordinate& c : joint.coordinates) CHECK(c.motion == MotionType::Rotational);

  const test::CsvTable table = test::readCsv(test::repoPath(kReference));
  REQUIRE(table.rows.size() == 12);
  const int udot = table.column("udot0"), position = table.column("p_x"), rotation = table.column("R00");
  REQUIRE(table.column("u0") == 3);
  // The file's inputs and outputs are exact doubles (17 digits). OpenSim's mobilizer holds
  // R_FM as Euler angles, ours as the quaternion of the same angles: R_FM agrees to
  // ~1e-16, so p_GB (~0.5 m) and R_GB to ~1e-15, and u_dot (up to ~60 rad/s^2, from a
  // 3x3 articulated inertia of ~0.01 kg m^2) to ~1e-13; 1e-9 leaves four orders of margin
  // while any modelling difference (a wrong radius axis, p_FM = D n vs the normal point,
  // u in M instead of F) shows at 1e-3 or more.
  constexpr double kAccelerationTolerance = 1e-9;  // rad/s^2
  constexpr double kPositionTolerance = 1e-12;     // m
  constexpr double kRotationTolerance = 1e-12;     // rotation-matrix entries
  double worst_udot = 0, worst_position = 0, worst_rotation = 0;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& row = table.rows[r];
    for (int k = 0; k < 3; ++k) {
      data.joints[0].coordinates[k].default_value = std::stod(row[k]);      // rad, X-Y-Z angles
      data.joints[0].coordinates[k].default_speed = std::stod(row[3 + k]);  // rad/s, w_FM in F
    }
    const Model model(data);
    Skeleton skeleton(model);
    skeleton.setState(skeleton.defaultQ(), skeleton.defaultU());
    VectorX accelerations;
    skeleton.calcAccelerations(VectorX::Zero(skeleton.nu()), {}, accelerations);
    const BodyPose pose = skeleton.bodyPose(model.findBodyIndex("link"));
    INFO("sample " << r);
    for (int i = 0; i < 3; ++i) {
      const int u = skeleton.coordinateUIndex(i);
      CHECK(skeleton.coordinateSpeed(i) == std::stod(row[3 + i]));
      CHECK(std::fabs(skeleton.coordinateValue(i) - std::stod(row[i])) < 1e-12);
      const double da = std::fabs(accelerations[u] - std::stod(row[udot + i]));
      const double dp = std::fabs(pose.p_GB[i] - std::stod(row[position + i]));
      CHECK(da < kAccelerationTolerance);
      CHECK(dp < kPositionTolerance);
      worst_udot = std::max(worst_udot, da);
      worst_position = std::max(worst_position, dp);
      for (int k = 0; k < 3; ++k) {
        const double dr = std::fabs(pose.R_GB(i, k) - std::stod(row[rotation + 3 * i + k]));
        CHECK(dr < kRotationTolerance);
        worst_rotation = std::max(worst_rotation, dr);
      }
    }
  }
  WARN("ellipsoid joint vs OpenSim 4.6: max |du_dot| = " << worst_udot << " rad/s^2, max |dp| = "
                                                         << worst_position << " m, max |dR| = " << worst_rotation);
}

TEST_CASE("an ellipsoid joint simulates, conserving energy, and a locked one holds its pose",
          "[convert][ellipsoid_joint]") {
  ModelData data = convertOsim(test::repoPath(kModel));
  const std::vector<double> angles{0.3, -0.4, 0.5};  // rad
  for (int k = 0; k < 3; ++k) data.joints[0].coordinates[k].default_value = angles[k];
  SECTION("free: the link swings under gravity alone, its energy kept") {
    const Model model(data);
    Scenario scenario;
    scenario.end_time = 0.5;
    scenario.integrator.relative_tolerance = 1e-10;
    scenario.integrator.absolute_tolerance = 1e-10;
    Simulation simulation(model, scenario);
    const Trajectory trajectory = simulation.run();
    INFO(trajectory.failure);
    REQUIRE(trajectory.complete);
    // E = T + V (J) at the start and the end: rebuild the state from the .q angles and .u
    // (the angles are the quaternion's X-Y-Z angles; the speeds the u themselves)
    auto energyAt = [&](size_t row) {
      ModelData at = data;
      for (int k = 0; k < 3; ++k) {
        const std::string name = at.joints[0].coordinates[k].name;
        at.joints[0].coordinates[k].default_value = trajectory.column(name + ".q")[row];
        at.joints[0].coordinates[k].default_speed = trajectory.column(name + ".u")[row];
      }
      const Model m(at);
      Skeleton skeleton(m);
      skeleton.setState(skeleton.defaultQ(), skeleton.defaultU());
      return skeleton.calcEnergy();
    };
    const double e0 = energyAt(0), e1 = energyAt(trajectory.numRows() - 1);
    CHECK(trajectory.column("rx.q").back() != Approx(angles[0]));  // it moved
    // rtol 1e-10 on ~6 J (measured drift -6.3e-9 J): 1e-6 J catches a wrong mass matrix or
    // bias term, which would not conserve it
    CHECK(std::fabs(e1 - e0) < 1e-6);
    WARN("ellipsoid joint, 0.5 s at rtol 1e-10: energy " << e0 << " J, drift " << e1 - e0 << " J");
  }
  SECTION("locked: the three rotations held together (the joint is then rigid)") {
    for (Coordinate& c : data.joints[0].coordinates) c.locked = true;
    const Model model(data);
    Scenario scenario;
    scenario.end_time = 0.2;
    Simulation simulation(model, scenario);
    const Trajectory trajectory = simulation.run();
    INFO(trajectory.failure);
    REQUIRE(trajectory.complete);
    for (int k = 0; k < 3; ++k)
      for (double v : trajectory.column(data.joints[0].coordinates[k].name + ".q"))
        CHECK(std::fabs(v - angles[k]) < 1e-8);  // rad, the integrator's tolerance
  }
}

TEST_CASE("EllipsoidJoint radii are required and positive, and clamping a rotation is dropped",
          "[convert][ellipsoid_joint]") {
  SECTION("radii read, clamped dropped with a note") {
    ConversionReport report;
    const ModelData data =
        convertOsim(writeTemporary("given", oneJointOsim("<radii_x_y_z>0.08 0.2 0.09</radii_x_y_z>")), {}, &report);
    CHECK(data.joints[0].kind == JointKind::Ellipsoid);
    CHECK(data.joints[0].ellipsoid_radii == Vec3(0.08, 0.2, 0.09));
    CHECK_FALSE(data.joints[0].coordinates[2].clamped);
    CHECK(std::any_of(report.notes.begin(), report.notes.end(),
                      [](const std::string& n) { return n.find("clamped = true dropped") != std::string::npos; }));
    CHECK_NOTHROW(Model(data));
  }
  SECTION("missing (OpenSim's default is NaN) or non-positive radii name the file, line and value") {
    CHECK_THROWS_WITH(convertOsim(writeTemporary("no_radii", oneJointOsim(""))),
                      Contains("ellipsoid_joint_no_radii.osim:8:") && Contains("EllipsoidJoint") &&
                          Contains("radii_x_y_z"));
    CHECK_THROWS_WITH(convertOsim(writeTemporary("zero_radius", oneJointOsim("<radii_x_y_z>0.08 0 0.09</radii_x_y_z>"))),
                      Contains("ellipsoid_joint_zero_radius.osim:14:") && Contains("radii_x_y_z") &&
                          Contains("0.08") && Contains("must be > 0"));
  }
}

TEST_CASE("native ellipsoid joints round-trip and report errors with lines", "[io][ellipsoid_joint]") {
  const std::string model = R"(<myospace_model version="1" name="ej">
  <bodies>
    <body name="link" mass="1" inertia="0.01 0.01 0.01"/>
  </bodies>
  <joints>
    <joint name="ej" kind="KIND" parent="ground" child="link"RADII>
      <coordinate name="rx" default_value="0.1"/>
      <coordinate name="ry"/>
      <coordinate name="rz"/>
    </joint>
  </joints>
</myospace_model>
)";
  auto with = [&](const std::string& kind, const std::string& radii) {
    std::string text = model;
    text.replace(text.find("KIND"), 4, kind);
    text.replace(text.find("RADII"), 5, radii);
    return text;
  };
  SECTION("round trip") {
    const Model parsed = parseModelXml(with("ellipsoid", R"( radii="0.08 0.2 0.09")"), "ej.xml");
    const Joint& j = parsed.data().joints[0];
    CHECK(j.kind == JointKind::Ellipsoid);
    CHECK(j.ellipsoid_radii == Vec3(0.08, 0.2, 0.09));
    const std::string written = modelToXml(parsed);
    CHECK_THAT(written, Contains("kind=\"ellipsoid\"") && Contains("radii=\"0.08 0.2 0.09\""));
    const Model back = parseModelXml(written, "written.xml");
    std::string difference;
    CHECK(sameModel(parsed.data(), back.data(), &difference));
    INFO(difference);
    ModelData other = back.data();
    other.joints[0].ellipsoid_radii[1] = 0.21;
    CHECK_FALSE(sameModel(parsed.data(), other));
    // at zero coordinates M is F shifted by (0, 0, r_z)
    Skeleton skeleton(parsed);
    VectorX q = skeleton.defaultQ();
    q.setZero();
    q[0] = 1;  // identity quaternion, scalar first
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    CHECK((skeleton.bodyPose(parsed.findBodyIndex("link")).p_GB - Vec3(0, 0, 0.09)).norm() < 1e-15);
  }
  SECTION("errors name the file, line and value") {
    CHECK_THROWS_WITH(parseModelXml(with("ellipsoid", ""), "ej.xml"), Contains("ej.xml:6:") && Contains("radii"));
    CHECK_THROWS_WITH(parseModelXml(with("ellipsoid", R"( radii="0.08 -0.2 0.09")"), "ej.xml"),
                      Contains("ej.xml:6:") && Contains("0.08 -0.2 0.09") && Contains("must be > 0"));
    CHECK_THROWS_WITH(parseModelXml(with("ellipsoid", R"( radii="0.08 0.2")"), "ej.xml"),
                      Contains("ej.xml:6:") && Contains("radii"));
    CHECK_THROWS_WITH(parseModelXml(with("ball", R"( radii="0.08 0.2 0.09")"), "ej.xml"),
                      Contains("ej.xml:6:") && Contains("radii"));
  }
  SECTION("the model checks programmatic radii") {
    ModelData data = parseModelXml(with("ellipsoid", R"( radii="0.08 0.2 0.09")"), "ej.xml").data();
    data.joints[0].ellipsoid_radii = Vec3(0.08, std::nan(""), 0.09);
    CHECK_THROWS_WITH(Model(data), Contains("ej.xml:6:") && Contains("ellipsoid_radii"));
    data.joints[0].ellipsoid_radii = Vec3(0.08, 0.0, 0.09);
    CHECK_THROWS_WITH(Model(data), Contains("ej.xml:6:") && Contains("must be > 0"));
  }
}

}  // namespace myospace
