// Actuators' generalized forces (sim/actuator_forces.h): against OpenSim 4.6 at sampled
// states and controls (validation/reference/generate_osim_actuators.py), and closed forms.

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "convert/convert.h"
#include "model/model.h"
#include "sim/actuator_forces.h"
#include "skeleton/skeleton.h"
#include "support/csv_table.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// the model with only actuator `name` (the reference applies one actuator at a time)
Model onlyActuator(const ModelData& data, const std::string& name) {
  ModelData d = data;
  d.actuators.clear();
  for (const Actuator& a : data.actuators)
    if (a.name == name) d.actuators.push_back(a);
  REQUIRE(d.actuators.size() == 1);
  return Model(d);
}

struct Evaluation {
  VectorX tau;  // by model coordinate
  double force = 0, length = 0, speed = 0;
};

// one actuator's generalized forces at (q, u) by model coordinate, with control c
Evaluation evaluate(const Model& model, const std::map<std::string, double>& q, const std::map<std::string, double>& u,
                    double control) {
  Skeleton skeleton(model);
  VectorX qv = skeleton.defaultQ(), uv = skeleton.defaultU();
  for (const auto& [name, value] : q) qv[skeleton.coordinateQIndex(model.findCoordinateIndex(name))] = value;
  for (const auto& [name, value] : u) uv[skeleton.coordinateUIndex(model.findCoordinateIndex(name))] = value;
  skeleton.setState(qv, uv);
  ActuatorForces actuators(model, skeleton);
  actuators.setHeldControls(VectorX::Constant(actuators.size(), control));
  VectorX tau = VectorX::Zero(skeleton.nu());
  actuators.addGeneralizedForces(0.0, true, tau);
  Evaluation e;
  e.tau.resize(model.numCoordinates());
  for (int c = 0; c < model.numCoordinates(); ++c) e.tau[c] = tau[skeleton.coordinateUIndex(c)];
  e.force = actuators.forces()[0];
  e.length = actuators.pathLength(0);
  e.speed = actuators.pathLengtheningSpeed(0);
  return e;
}

// a body on a slider along ground x (coordinate "x"), or on a pin about z ("angle")
ModelData oneBody(JointKind kind) {
  ModelData d;
  d.name = "one_body";
  Body b;
  b.name = "block";
  b.mass = 2;
  b.inertia_moments = Vec3(0.1, 0.1, 0.1);
  d.bodies.push_back(b);
  Joint j;
  j.name = "joint";
  j.kind = kind;
  j.parent_body = "ground";
  j.child_body = "block";
  Coordinate c;
  c.name = kind == JointKind::Slider ? "x" : "angle";
  c.motion = kind == JointKind::Slider ? MotionType::Translational : MotionType::Rotational;
  c.range_min = -10;
  c.range_max = 10;
  j.coordinates.push_back(c);
  d.joints.push_back(j);
  return d;
}

PathPoint fixedPoint(const std::string& body, const Vec3& location) {
  PathPoint p;
  p.body = body;
  p.location = location;
  return p;
}

}  // namespace

TEST_CASE("each actuator's generalized forces match OpenSim 4.6 at sampled states and controls", "[actuators]") {
  const std::string model_file = test::repoPath("data/models/opensim/actuators_test_model.osim");
  const test::CsvTable reference = test::readCsv(test::repoPath("validation/reference/opensim46_actuator_forces.csv"));
  REQUIRE(reference.rows.size() == 28);  // 7 actuators x 4 samples
  ConversionReport report;
  const ModelData data = convertOsim(model_file, {}, &report);  // strict: every actuator maps
  CHECK(report.warnings.empty());
  REQUIRE(data.actuators.size() == 7);
  const std::vector<std::string> coordinates = {"hip_flex", "knee_x", "knee_y", "ankle_slide"};
  // the reference's 10 significant digits on values up to ~50 N m: 1e-8 absolute, 1e-9 relative
  constexpr double kMargin = 1e-8, kRelative = 1e-9;
  double worst = 0;
  for (const std::vector<std::string>& row : reference.rows) {
    auto value = [&](const std::string& column) { return std::stod(row[reference.column(column)]); };
    const std::string name = row[reference.column("actuator")];
    INFO("sample " << row[0] << ", actuator " << name);
    std::map<std::string, double> q, u;
    for (const std::string& c : coordinates) {
      q[c] = value(c + ".q");
      u[c] = value(c + ".u");
    }
    const Model model = onlyActuator(data, name);
    const Evaluation e = evaluate(model, q, u, value("control"));
    for (const std::string& c : coordinates) {
      INFO("coordinate " << c);
      const double expected = value(c + ".tau");
      CHECK(e.tau[model.findCoordinateIndex(c)] == Approx(expected).margin(kMargin).epsilon(kRelative));
      worst = std::max(worst, std::abs(e.tau[model.findCoordinateIndex(c)] - expected));
    }
    CHECK(e.force == Approx(value("force")).margin(kMargin).epsilon(kRelative));
    CHECK(e.length == Approx(value("length")).margin(1e-10));
    CHECK(e.speed == Approx(value("lengthening_speed")).margin(1e-9));
  }
  WARN("largest generalized-force difference from OpenSim 4.6: " << worst);
}

TEST_CASE("a coordinate actuator of optimal force F and control c gives generalized force c F, unclamped",
          "[actuators]") {
  ModelData d = oneBody(JointKind::Pin);
  Actuator a;
  a.name = "motor";
  a.kind = ActuatorKind::Coordinate;
  a.coordinate = "angle";
  a.optimal_force = 40;
  a.min_control = -1;
  a.max_control = 1;
  d.actuators.push_back(a);
  const Model model(d);
  // c beyond max_control: OpenSim does not clamp in forward dynamics, neither do we
  for (double c : {0.0, 0.25, -0.8, 3.0}) {
    const Evaluation e = evaluate(model, {{"angle", 0.4}}, {{"angle", -1.0}}, c);
    CHECK(e.tau[0] == c * 40);  // exact: one product
    CHECK(e.force == c * 40);
  }
  // applies_force = false: kept, no force
  d.actuators[0].applies_force = false;
  const Evaluation off = evaluate(Model(d), {{"angle", 0.4}}, {}, 0.5);
  CHECK(off.tau[0] == 0);
  CHECK(off.force == 0);
}

TEST_CASE("torque and point actuators: closed forms about a pin and along a slider", "[actuators]") {
  {  // a torque along ground z, given as (0 0 2): normalised, c F about the pin (axis z)
    ModelData d = oneBody(JointKind::Pin);
    Actuator a;
    a.name = "torque";
    a.kind = ActuatorKind::Torque;
    a.body_a = "block";
    a.axis = Vec3(0, 0, 2);
    a.optimal_force = 6;
    d.actuators.push_back(a);
    CHECK(evaluate(Model(d), {{"angle", 1.1}}, {}, 0.5).tau[0] == Approx(3).epsilon(1e-15));
    // about x: no component on the pin
    d.actuators[0].axis = Vec3(1, 0, 0);
    CHECK(std::abs(evaluate(Model(d), {{"angle", 1.1}}, {}, 0.5).tau[0]) < 1e-15);
  }
  {  // a point force along (1 1 0)/sqrt 2 (body frame = ground's on a slider): c F / sqrt 2
    ModelData d = oneBody(JointKind::Slider);
    Actuator a;
    a.name = "push";
    a.kind = ActuatorKind::Point;
    a.body = "block";
    a.point = Vec3(0.3, 0.2, 0.1);
    a.direction = Vec3(1, 1, 0);
    a.optimal_force = 10;
    d.actuators.push_back(a);
    CHECK(evaluate(Model(d), {{"x", 0.7}}, {}, 0.4).tau[0] == Approx(4 / std::sqrt(2.0)).epsilon(1e-15));
  }
}

TEST_CASE("a path actuator and a path spring on a straight line: tension along it", "[actuators]") {
  // slider along x; path from the ground origin to the body point (0, 0.5, 0): the point is
  // at (q, 0.5, 0), l = sqrt(q^2 + 0.25), dl/dq = q / l, l_dot = (q / l) u
  const double q = 0.6, u = -0.9;
  const double l = std::sqrt(q * q + 0.25), ldot = q / l * u;
  ModelData d = oneBody(JointKind::Slider);
  Actuator a;
  a.name = "cable";
  a.kind = ActuatorKind::Path;
  a.optimal_force = 50;
  a.path.points = {fixedPoint("ground", Vec3::Zero()), fixedPoint("block", Vec3(0, 0.5, 0))};
  d.actuators.push_back(a);
  const Evaluation pa = evaluate(Model(d), {{"x", q}}, {{"x", u}}, 0.3);
  constexpr double kRoundOff = 1e-14;  // a few operations on numbers of order 1-15
  CHECK(pa.force == Approx(15).epsilon(1e-15));
  CHECK(pa.length == Approx(l).epsilon(kRoundOff));
  CHECK(pa.speed == Approx(ldot).epsilon(kRoundOff));
  CHECK(pa.tau[0] == Approx(-15 * q / l).epsilon(kRoundOff));  // tension pulls the body back

  // path spring: T = k (l - l0)(1 + d l_dot) when stretched, 0 when slack
  d.actuators[0].kind = ActuatorKind::PathSpring;
  d.actuators[0].stiffness = 400;
  d.actuators[0].resting_length = 0.5;
  d.actuators[0].dissipation = 0.3;
  const Evaluation ps = evaluate(Model(d), {{"x", q}}, {{"x", u}}, 0.0);
  const double tension = 400 * (l - 0.5) * (1 + 0.3 * ldot);
  CHECK(ps.force == Approx(tension).epsilon(kRoundOff));
  CHECK(ps.tau[0] == Approx(-tension * q / l).epsilon(kRoundOff));
  d.actuators[0].resting_length = 1.0;  // longer than the path: slack
  const Evaluation slack = evaluate(Model(d), {{"x", q}}, {{"x", u}}, 0.0);
  CHECK(slack.force == 0);
  CHECK(slack.tau[0] == 0);
}
