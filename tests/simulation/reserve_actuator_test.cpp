// Reserve actuators (<controller><reserve>): the controller's activation solve takes
// coordinate actuators beside the muscles, as OpenSim's CMC does, and they make up what
// the muscles cannot give.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

// The reach of data/scenarios/reach.xml on the distal-strong arm with every muscle at
// `strength` times its F_iso, and a coordinate actuator of 20 N m per unit control,
// control in [-1, 1], on each joint.
ModelData weakArmWithMotors(double strength) {
  const std::string file = test::repoPath("data/models/planar_arm_distal_strong.xml");
  ModelData d = parseModelDataXml(test::readFile(file), file);
  for (Muscle& m : d.muscles) m.parameters.max_isometric_force *= strength;
  for (const char* coordinate : {"shoulder", "elbow", "wrist"}) {
    Actuator a;
    a.name = std::string(coordinate) + "_reserve";
    a.kind = ActuatorKind::Coordinate;
    a.coordinate = coordinate;
    a.optimal_force = 20;
    a.min_control = -1;
    a.max_control = 1;
    d.actuators.push_back(a);
  }
  return d;
}

Scenario reach(bool with_reserves) {
  Scenario s = readScenarioXml(test::repoPath("data/scenarios/reach.xml"));
  s.end_time = 1.5;
  if (with_reserves)
    for (const char* coordinate : {"shoulder", "elbow", "wrist"}) {
      ReserveSpec r;
      r.actuator = std::string(coordinate) + "_reserve";
      s.controller.reserves.push_back(r);
    }
  return s;
}

double columnMax(const Trajectory& t, const std::string& column, double from_time) {
  const std::vector<double> v = t.column(column);
  double worst = 0;
  for (size_t i = 0; i < v.size(); ++i)
    if (t.times[i] >= from_time) worst = std::max(worst, std::fabs(v[i]));
  return worst;
}

}  // namespace

TEST_CASE("reserve actuators make up the torque muscles at 10% strength cannot give", "[controller][actuators]") {
  const Model weak(weakArmWithMotors(0.1));
  Simulation without(weak, reach(false));
  const Trajectory a = without.run();
  REQUIRE(a.complete);
  Simulation with(weak, reach(true));
  const Trajectory b = with.run();
  INFO(b.failure);
  REQUIRE(b.complete);
  const double shortfall_without = columnMax(a, "control.torque_shortfall", 0.0);
  const double shortfall_with = columnMax(b, "control.torque_shortfall", 0.0);
  const double error_without = a.column("hand.error").back(), error_with = b.column("hand.error").back();
  const double motor = std::max({columnMax(b, "shoulder_reserve.desired_control", 0.0),
                                 columnMax(b, "elbow_reserve.desired_control", 0.0),
                                 columnMax(b, "wrist_reserve.desired_control", 0.0)});
  WARN("torque shortfall without reserves " << shortfall_without << " N m, with " << shortfall_with
                                            << " N m; final hand error " << error_without << " m vs " << error_with
                                            << " m; largest reserve control " << motor);
  // at 10% strength the muscles cannot hold the arm against gravity (about 2 N m at the
  // shoulder): the solve falls short by newtons metres and the hand misses
  CHECK(shortfall_without > 0.5);
  CHECK(error_without > 0.01);
  // with 3 x 20 N m of reserve every commanded torque is reachable: the shortfall is the
  // solver's rounding (its gradient tolerance is 1e-11 of the torque scale, ~1e-9 N m)
  CHECK(shortfall_with < 1e-6);
  CHECK(error_with < 1e-3);  // the reach's own bound (controller_test.cpp)
  CHECK(motor > 0.01);       // the reserves do work
  CHECK(motor <= 1.0);       // within their control bounds
  // the plant applies what the controller chose: the actuator's control column holds it
  const std::vector<double> applied = b.column("elbow_reserve.control"), desired = b.column("elbow_reserve.desired_control");
  for (size_t i = 0; i < applied.size(); ++i) CHECK(applied[i] == Approx(desired[i]).margin(1e-12));
}

TEST_CASE("an expensive reserve is left alone while the muscles suffice", "[controller][actuators]") {
  const Model strong(weakArmWithMotors(1.0));
  Scenario s = reach(true);
  for (ReserveSpec& r : s.controller.reserves) r.weight = 1e6;
  Simulation simulation(strong, s);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  const double motor = std::max({columnMax(t, "shoulder_reserve.desired_control", 0.0),
                                 columnMax(t, "elbow_reserve.desired_control", 0.0),
                                 columnMax(t, "wrist_reserve.desired_control", 0.0)});
  WARN("largest reserve control at weight 1e6: " << motor);
  // minimum effort: a unit of reserve torque costs 1e6 / 20^2 = 2500 per (N m)^2, a muscle's
  // a few per (N m)^2 at most, so the reserves take about 1e-3 of the torque or less
  CHECK(motor < 1e-3);
  CHECK(t.column("hand.error").back() < 1e-3);
}

TEST_CASE("reserve actuators are checked against the model and the mode", "[controller][actuators][input]") {
  const Model model(weakArmWithMotors(1.0));
  Scenario s = reach(true);
  s.controller.reserves[0].actuator = "no_such_motor";
  CHECK_THROWS_WITH(Simulation(model, s).run(), Contains("actuator = \"no_such_motor\" is not an actuator of the model"));
  ModelData unbounded = weakArmWithMotors(1.0);
  unbounded.actuators[1].max_control = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(Simulation(Model(unbounded), reach(true)).run(),
                    Contains("<reserve actuator=\"elbow_reserve\">") && Contains("finite min_control and max_control"));
  const std::string torque_mode = R"(<scenario name="r" version="1"><model file="m.xml"/><time end="1"/>
    <controller actuation="torques"><task name="hand" kind="station" station="hand" axes="x y"/>
    <reserve actuator="elbow_reserve"/></controller></scenario>)";
  CHECK_THROWS_WITH(parseScenarioXml(torque_mode, "r.xml", "."), Contains("r.xml:3") && Contains("reserve actuators go with actuation=\"muscles\""));
}
