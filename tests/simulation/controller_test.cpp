// Closed-loop tests of the scenario's task-level controller (lib/sim/scenario_controller.h
// on lib/control): the exact closed-loop task dynamics in ideal-torque mode, and reaching
// and disturbance rejection with the muscles of the elastic-tendon plant.

#include <catch2/catch.hpp>

#include <cmath>

#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

Trajectory runScenarioFile(const std::string& relative) {
  const Scenario scenario = readScenarioXml(test::repoPath(relative));
  const Model model = readModelXml(scenario.model_file);
  Simulation simulation(model, scenario);
  Trajectory t = simulation.run();
  REQUIRE(t.complete);
  return t;
}

}  // namespace

TEST_CASE("In ideal-torque mode the task error follows e'' + K_v e' + K_x e = 0 exactly", "[controller]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  Scenario s;
  s.end_time = 1.5;
  s.integrator.relative_tolerance = 1e-10;
  s.integrator.absolute_tolerance = 1e-10;
  s.output.rate = 100;
  s.controller.enabled = true;
  s.controller.actuation = ControllerSpec::Actuation::Torques;
  s.controller.rate = 0;  // continuous, inside the right-hand side
  TaskSpec hand;
  hand.name = "hand";
  hand.station = "hand";
  hand.axes = {0, 1};
  hand.kx = {100.0};
  hand.kv = {20.0};
  TaskSpec::Goal goal;
  goal.value = {0.172, 0.5399};  // a step of the target at t = 0
  hand.goals.push_back(goal);
  s.controller.tasks.push_back(hand);
  s.controller.posture.potential = PostureSpec::Potential::JointCentering;
  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  const auto x = t.column("hand.x"), y = t.column("hand.y");
  // critically damped (K_x = 100 1/s^2, K_v = 20 1/s, omega = 10 rad/s), starting at rest:
  // e(t) = e0 (1 + omega t) exp(-omega t)
  const double ex0 = x[0] - 0.172, ey0 = y[0] - 0.5399;
  REQUIRE(std::hypot(ex0, ey0) > 0.05);  // a real move
  double worst = 0;
  for (size_t i = 0; i < t.numRows(); ++i) {
    const double time = t.times[i];
    const double shape = (1 + 10 * time) * std::exp(-10 * time);
    worst = std::max(worst, std::hypot(x[i] - (0.172 + ex0 * shape), y[i] - (0.5399 + ey0 * shape)));
  }
  INFO("largest deviation from the analytic response: " << worst << " m");
  // the model is exact; what remains is integration error at rtol 1e-10
  CHECK(worst < 1e-5);
}

TEST_CASE("Reaching with muscles brings the hand within 1 mm of the target", "[controller]") {
  const Trajectory t = runScenarioFile("data/scenarios/reach.xml");
  const double error = t.column("hand.error").back();
  INFO("final hand error " << error << " m");
  CHECK(error < 1e-3);
  CHECK(t.column("hand.target_x").back() == Approx(0.172));
  CHECK(t.column("control.torque_shortfall").back() < 1e-6);  // the muscles can do it
  // the controller moved the hand: it started about 8 cm away
  CHECK(t.column("hand.error").front() == Approx(0.0).margin(1e-12));  // the move starts where the hand is
  const auto x = t.column("hand.x");
  CHECK(std::abs(x.back() - x.front()) > 0.05);
}

TEST_CASE("After a push the hand returns to within 1 mm of its target", "[controller]") {
  const Trajectory t = runScenarioFile("data/scenarios/reach_push.xml");
  const auto error = t.column("hand.error");
  double during = 0;
  for (size_t i = 0; i < t.numRows(); ++i)
    if (t.times[i] > 1.5 && t.times[i] < 2.0) during = std::max(during, error[i]);
  INFO("largest error after the push " << during << " m, final " << error.back() << " m");
  CHECK(during > 0.01);  // the push really knocked the hand off the target
  CHECK(error.back() < 1e-3);
}
