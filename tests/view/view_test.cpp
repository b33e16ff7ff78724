// lib/view: the scene's frames against the planar arm's closed-form kinematics, wrap arcs
// on their surfaces, the WebSocket pieces against the RFC examples, the message parser,
// and the stepped Simulation (begin/advanceTo) with live goals and forces.

#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/error.h"
#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "skeleton/skeleton.h"
#include "support/test_support.h"
#include "view/json_message.h"
#include "view/view_scene.h"
#include "view/websocket.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

// the numbers of a flat JSON array `"key":[...]` in `json` (the first one)
std::vector<double> numbersOf(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\":[");
  REQUIRE(at != std::string::npos);
  const size_t begin = at + key.size() + 4, end = json.find(']', begin);
  std::vector<double> out;
  std::stringstream s(json.substr(begin, end - begin));
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(std::stod(cell));
  return out;
}

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) out += digits[c >> 4], out += digits[c & 15];
  return out;
}

int columnOf(const std::vector<std::string>& columns, const std::string& name) {
  for (size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k);
  FAIL("no column " << name);
  return -1;
}

}  // namespace

TEST_CASE("SHA-1 and base64 and the WebSocket accept key against the examples of their standards") {
  // FIPS 180-2 appendix A.1 and A.2
  CHECK(hex(sha1("abc")) == "a9993e364706816aba3e25717850c26c9cd0d89d");
  CHECK(hex(sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")) ==
        "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
  CHECK(hex(sha1("")) == "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  // RFC 4648 section 10
  CHECK(base64Encode("") == "");
  CHECK(base64Encode("f") == "Zg==");
  CHECK(base64Encode("fo") == "Zm8=");
  CHECK(base64Encode("foo") == "Zm9v");
  CHECK(base64Encode("foobar") == "Zm9vYmFy");
  // RFC 6455 section 1.3
  CHECK(webSocketAccept("dGhlIHNhbXBsZSBub25jZQ==") == "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");
}

TEST_CASE("Page messages: flat JSON objects are parsed and anything else is refused with its position") {
  const JsonObject m = parseFlatJsonObject(R"( {"type":"push", "force":[1, -2.5e1, 0], "on":true, "n":null, "s":"a\"\u00e9"} )");
  CHECK(m.at("type").string == "push");
  CHECK(m.at("force").numbers == std::vector<double>{1, -25, 0});
  CHECK(m.at("on").boolean);
  CHECK(m.at("n").kind == JsonValue::Kind::Null);
  CHECK(m.at("s").string == "a\"\xc3\xa9");
  CHECK(parseFlatJsonObject("{}").empty());
  CHECK_THROWS_WITH(parseFlatJsonObject("{\"a\":{\"b\":1}}"), Contains("at byte 5: nested objects"));
  CHECK_THROWS_WITH(parseFlatJsonObject("{\"a\":1,\"a\":2}"), Contains("key \"a\" appears twice"));
  CHECK_THROWS_WITH(parseFlatJsonObject("{\"a\":1} x"), Contains("at byte 8: text after the object"));
  CHECK_THROWS_WITH(parseFlatJsonObject("{\"a\":[1,\"x\"]}"), Contains("at byte 8: not a value"));
  CHECK_THROWS_WITH(parseFlatJsonObject("{\"a\":1e400}"), Contains("out of range"));
  CHECK_THROWS_WITH(parseFlatJsonObject("{\"a\":\"\\q\"}"), Contains("bad escape"));
  CHECK_THROWS_WITH(parseFlatJsonObject("{\"a\":01.}"), Contains("digits expected after '.'"));
  CHECK_THROWS_WITH(parseFlatJsonObject(""), Contains("expected '{', found the end"));
  CHECK_THROWS_AS(parseFlatJsonObject("{\"a\":tru}"), InputError);
}

TEST_CASE("Frames: body poses of the planar arm are its closed-form kinematics to the 1e-4 rounding") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  ViewScene scene(model);
  const double q1 = 0.4, q2 = 1.1, q3 = 0.3;
  ViewInstant instant;
  instant.q = scene.positionsFromCoordinates({q1, q2, q3});
  instant.activation = std::vector<double>(model.muscles().size(), 0.5);
  const std::string frame = scene.frameJson(instant);
  const std::vector<double> b = numbersOf(frame, "b");
  REQUIRE(b.size() == 21);  // 3 bodies x (position, quaternion x y z w)
  // pins about z at the ground origin, 0.31 m and 0.27 m along each link's x (the model file)
  const double angle[3] = {q1, q1 + q2, q1 + q2 + q3};
  const Vec3 origin[3] = {Vec3::Zero(), 0.31 * Vec3(std::cos(q1), std::sin(q1), 0),
                          0.31 * Vec3(std::cos(q1), std::sin(q1), 0) + 0.27 * Vec3(std::cos(q1 + q2), std::sin(q1 + q2), 0)};
  for (int i = 0; i < 3; ++i) {
    INFO("body " << i);
    for (int k = 0; k < 3; ++k) CHECK(b[7 * i + k] == Approx(origin[i][k]).margin(0.6e-4));
    CHECK(b[7 * i + 3] == Approx(0).margin(0.6e-4));
    CHECK(b[7 * i + 4] == Approx(0).margin(0.6e-4));
    CHECK(b[7 * i + 5] == Approx(std::sin(angle[i] / 2)).margin(0.6e-4));
    CHECK(b[7 * i + 6] == Approx(std::cos(angle[i] / 2)).margin(0.6e-4));
  }
  // the hand station (0.075 m along the hand's x? the model's own value) is on the hand: the
  // station is at its body's origin plus its location turned by the hand's angle
  const std::vector<double> s = numbersOf(frame, "s");
  const Station& hand = model.stations()[0];
  const Vec3 expected = origin[2] + Eigen::AngleAxisd(angle[2], Vec3::UnitZ()) * hand.location;
  for (int k = 0; k < 3; ++k) CHECK(s[static_cast<size_t>(k)] == Approx(expected[k]).margin(0.6e-4));
  const std::vector<double> a = numbersOf(frame, "a");
  CHECK(a == std::vector<double>(model.muscles().size(), 0.5));
  CHECK_THAT(scene.sceneJson(), Contains("\"muscles\":[\"m1_"));
}

TEST_CASE("Frames: the triceps' wrap arc lies on its cylinder") {
  const Model model = readModelXml(test::repoPath("data/models/elbow_wrap.xml"));
  ViewScene scene(model);
  ViewInstant instant;
  instant.q = scene.positionsFromCoordinates({2.0});  // flexed: the triceps wraps (the scenario's comment)
  const std::string frame = scene.frameJson(instant);
  const int triceps = model.findMuscleIndex("triceps");
  // the muscle paths: "m":[[...],[...],...]; take the triceps' list
  const size_t m_at = frame.find("\"m\":[");
  REQUIRE(m_at != std::string::npos);
  size_t at = m_at + 5;
  for (int i = 0; i < triceps; ++i) at = frame.find("],[", at) + 2;
  const size_t end = frame.find(']', at + 1);
  std::vector<double> p;
  std::stringstream cells(frame.substr(at + 1, end - at - 1));
  std::string cell;
  while (std::getline(cells, cell, ',')) p.push_back(std::stod(cell));
  REQUIRE(p.size() % 3 == 0);
  const WrapObject* cylinder = nullptr;
  for (const WrapObject& w : model.data().wrap_objects)
    if (w.kind == WrapKind::Cylinder) cylinder = &w;
  REQUIRE(cylinder != nullptr);
  // the humerus is welded to ground with identity frames: the cylinder's frame is in ground
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(cylinder->frame.orientation[0], Vec3::UnitX()) *
                             Eigen::AngleAxisd(cylinder->frame.orientation[1], Vec3::UnitY()) *
                             Eigen::AngleAxisd(cylinder->frame.orientation[2], Vec3::UnitZ()))
                                .toRotationMatrix();
  const Vec3 axis = R.col(2), centre = cylinder->frame.position;
  const double radius = cylinder->dimensions[0];
  int on_surface = 0;
  for (size_t k = 0; k < p.size(); k += 3) {
    const Vec3 x(p[k], p[k + 1], p[k + 2]);
    const Vec3 d = x - centre;
    const double distance = (d - d.dot(axis) * axis).norm();
    if (std::abs(distance - radius) < 2e-4) ++on_surface;  // rounding: 1e-4 per component
  }
  // two tangent points and the 11 arc samples between them (kSamples = 12 in view_scene.cpp)
  INFO(frame.substr(at, end - at + 1));
  CHECK(on_surface >= 13);
}

TEST_CASE("A stepped run is the same simulation as run() and a live goal moves the target by a minimum-jerk move") {
  const Scenario scenario = readScenarioXml(test::repoPath("data/scenarios/reach.xml"));
  const Model model = readModelXml(scenario.model_file);
  Simulation whole(model, scenario);
  const Trajectory reference = whole.run();
  Simulation stepped(model, scenario);
  stepped.begin();
  REQUIRE(stepped.controlPeriod() == Approx(1.0 / 200));
  const std::vector<std::string>& columns = stepped.columns();
  REQUIRE(columns == reference.columns);
  const int shoulder = columnOf(columns, "shoulder.q");
  // 0.02 s steps (4 control periods) to t = 1.2: the same control updates and restarts
  std::vector<double> row;
  double worst = 0;
  for (int k = 1; k <= 60; ++k) {
    stepped.advanceTo(0.02 * k);
    stepped.currentRow(row);
    const size_t r = static_cast<size_t>(2 * k);  // the reference's rows are every 0.01 s
    REQUIRE(reference.times[r] == Approx(0.02 * k));
    worst = std::max(worst, std::abs(row[static_cast<size_t>(shoulder)] - reference.at(r, static_cast<size_t>(shoulder))));
  }
  // the same boundaries and outputs at stop times instead of dense output: equal to the
  // integrator's tolerance (rtol = atol = 1e-5)
  INFO("worst shoulder difference " << worst << " rad");
  CHECK(worst < 1e-5);

  // a goal from t = 1.2 s: (0.14, 0.57) m over 0.4 s, from the target held then (0.172, 0.5399)
  const int tx = columnOf(columns, "hand.target_x"), ty = columnOf(columns, "hand.target_y");
  stepped.setTaskGoal("hand", {0.14, 0.57}, 0.4);
  stepped.advanceTo(1.4);
  stepped.currentRow(row);
  // half way the minimum-jerk profile 10 s^3 - 15 s^4 + 6 s^5 is 1/2
  CHECK(row[static_cast<size_t>(tx)] == Approx(0.5 * (0.172 + 0.14)).margin(1e-12));
  CHECK(row[static_cast<size_t>(ty)] == Approx(0.5 * (0.5399 + 0.57)).margin(1e-12));
  stepped.advanceTo(1.6);
  stepped.currentRow(row);
  CHECK(row[static_cast<size_t>(tx)] == Approx(0.14).margin(1e-12));
  CHECK(row[static_cast<size_t>(ty)] == Approx(0.57).margin(1e-12));

  CHECK_THROWS_WITH(stepped.setTaskGoal("elbow", {0, 0}, 0), Contains("no task \"elbow\""));
  CHECK_THROWS_WITH(stepped.setTaskGoal("hand", {0, 0, 0}, 0), Contains("has 2 coordinates; 3 values given"));
  CHECK_THROWS_WITH(stepped.setTaskGoal("hand", {0, NAN}, 0), Contains("not finite"));

  // forces: a window in the past and an unknown body are refused, the forces in effect kept
  ExternalForce push;
  push.name = "p";
  push.body = "hand";
  push.fx = Signal::constant(3);
  push.start = 1.0;
  push.end = 2.0;
  CHECK_THROWS_WITH(stepped.addExternalForce(push), Contains("must start at or after t = 1.6"));
  push.start = 1.6;
  push.body = "tail";
  CHECK_THROWS_AS(stepped.addExternalForce(push), InputError);
  CHECK(stepped.currentForces().empty());
  push.body = "hand";
  stepped.addExternalForce(push);
  REQUIRE(stepped.currentForces().size() == 1);
  CHECK(stepped.currentForces()[0].force == Vec3(3, 0, 0));
  stepped.advanceTo(2.1);
  CHECK(stepped.currentForces().empty());
}

TEST_CASE("Coordinate values of ball, free and ellipsoid rotations go to their quaternions and back") {
  // the Skeleton's own coordinateValue() reads the X-Y-Z body-fixed angles of a quaternion
  // back: the round trip checks the q index and the angle convention of every joint kind
  const Model model = readModelXml(test::repoPath("data/models/showcase.xml"));
  ViewScene scene(model);
  Skeleton skeleton(model);
  std::vector<double> values;
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const Coordinate& coordinate = model.coordinate(c);
    // a tenth of the way into the range from the default, alternating sides
    const double span = std::isfinite(coordinate.range_max - coordinate.range_min) ? coordinate.range_max - coordinate.range_min : 1.0;
    double v = coordinate.default_value + (c % 2 ? -0.1 : 0.1) * std::min(span, 1.0);
    v = std::min(std::max(v, coordinate.range_min), coordinate.range_max);
    values.push_back(v);
  }
  const VectorX q = scene.positionsFromCoordinates(values);
  skeleton.setState(q, VectorX::Zero(skeleton.nu()));
  for (int c = 0; c < model.numCoordinates(); ++c) {
    INFO(model.coordinateNames()[static_cast<size_t>(c)]);
    CHECK(skeleton.coordinateValue(c) == Approx(values[static_cast<size_t>(c)]).margin(1e-9));
  }
}
