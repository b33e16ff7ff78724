// Regression tests of the robustness classes of step 13: absurd but finite numbers are
// refused where they are read, no allocation follows an unchecked number, a run never
// writes a non-finite value, and a failure at the first time still leaves the header,
// marked incomplete. Each input here is a reproducer of our own making.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "io/trajectory.h"
#include "sim/simulation.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

std::string pendulum(const std::string& mass_center = "0 -0.5 0") {
  return R"(<myospace_model version="1" name="pendulum">
  <bodies><body name="bob" mass="2" mass_center=")" +
         mass_center + R"(" inertia="0 0 0"/></bodies>
  <joints>
    <joint name="pin" kind="pin" parent="ground" child="bob">
      <coordinate name="angle" default_value="0.5" range="-3 3"/>
    </joint>
  </joints>
  <actuators><coordinate_actuator name="motor" coordinate="angle" optimal_force="10"/></actuators>
</myospace_model>)";
}

Scenario scenario(const std::string& time, const std::string& output, const std::string& body = "") {
  return parseScenarioXml(R"(<scenario name="s" version="1">
  <model file="unused.xml"/>
  )" + time + "\n  " + output + "\n" + body + "\n</scenario>",
                          "s.xml", ".");
}

}  // namespace

TEST_CASE("absurd finite numbers are refused where they are read, naming file, line and value", "[robustness][input]") {
  // a mass centre of 1e308 m made Simbody fail with "Inertia matrix contains a NaN"
  CHECK_THROWS_WITH(parseModelXml(pendulum("1e308 0 0"), "p.xml"),
                    Contains("p.xml:2") && Contains("mass_center[0] = 1e308") && Contains("implausible"));
  // below the format's 1e12 the model's plausibility ranges (docs/model-format.md) apply
  CHECK_THROWS_WITH(parseModelXml(pendulum("1e11 0 0"), "p.xml"),
                    Contains("p.xml:2") && Contains("mass_center = \"1e+11 0 0\" m: implausible (beyond 1000 m)"));
  CHECK_NOTHROW(parseModelXml(pendulum("0 -999 0"), "p.xml"));
  CHECK_THROWS_WITH(scenario(R"(<time end="1e30"/>)", R"(<output rate="100"/>)"),
                    Contains("s.xml:3") && Contains("end = 1e30") && Contains("implausible"));
}

TEST_CASE("output rows and control updates are bounded before anything is allocated", "[robustness][input]") {
  const Model model = parseModelXml(pendulum(), "p.xml");
  // rate x span rows used to be reserved up front: 1e11 x 1e4 s gave bad_alloc
  CHECK_THROWS_WITH(Simulation(model, scenario(R"(<time end="1e4"/>)", R"(<output rate="1e11"/>)")),
                    Contains("<output>") && Contains("rate = 1e+11 Hz") && Contains("at most 1e7"));
  // 1e5 s at 100 Hz is exactly 1e7 + 1 rows: one too many
  CHECK_THROWS_WITH(Simulation(model, scenario(R"(<time end="1e5"/>)", R"(<output rate="100"/>)")),
                    Contains("at most 1e7"));
  CHECK_THROWS_WITH(Simulation(model, scenario(R"(<time end="2e6"/>)", R"(<output rate="1"/>)")),
                    Contains("<time>") && Contains("(0, 1e6] s"));
  CHECK_THROWS_WITH(Simulation(model, scenario(R"(<time end="1"/>)", R"(<output rate="100"/>)",
                                               R"(<integrator relative_tolerance="1e-20"/>)")),
                    Contains("relative_tolerance = 1e-20"));
}

TEST_CASE("an integration method the product lacks, or one that cannot take the Jacobian asked for, is refused",
          "[robustness][input][rosenbrock]") {
  CHECK_THROWS_WITH(scenario(R"(<time end="1"/>)", R"(<output rate="100"/>)", R"(  <integrator method="rk4"/>)"),
                    Contains("s.xml:5") && Contains("<integrator>") && Contains("method = \"rk4\"") &&
                        Contains("allowed: bdf, ros2"));
  CHECK_THROWS_WITH(
      scenario(R"(<time end="1"/>)", R"(<output rate="100"/>)", R"(  <integrator method="ros2" jacobian="dense"/>)"),
      Contains("s.xml:5") && Contains("jacobian = \"dense\"") && Contains("method = \"ros2\""));
  // the same checks for a scenario built in code
  const Model model = parseModelXml(pendulum(), "p.xml");
  Scenario s = scenario(R"(<time end="1"/>)", R"(<output rate="100"/>)");
  s.integrator.method = "euler";
  CHECK_THROWS_WITH(Simulation(model, s), Contains("method = \"euler\""));
  s.integrator.method = "ros2";
  s.integrator.jacobian = "dense";
  CHECK_THROWS_WITH(Simulation(model, s), Contains("jacobian = \"dense\""));
  s.integrator.jacobian = "grouped";
  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  CHECK(t.complete);
  CHECK(simulation.statistics().newton_iterations == 0);  // it ran ROS2
}

TEST_CASE("controller rates and gains beyond any physical servo are refused", "[robustness][input][controller]") {
  const Model model = parseModelXml(pendulum(), "p.xml");
  auto controlled = [](const std::string& controller_attributes, const std::string& task_attributes) {
    return scenario(R"(<time end="1"/>)", R"(<output rate="100"/>)",
                    "<controller actuation=\"torques\" " + controller_attributes +
                        "><task name=\"swing\" kind=\"coordinate\" coordinate=\"angle\" " + task_attributes +
                        "/><posture potential=\"none\"/></controller>");
  };
  // a control period of 1e15 s overflowed the excitation synthesis
  CHECK_THROWS_WITH(Simulation(model, controlled("rate=\"1e-9\"", "")), Contains("rate = 1e-09 Hz") && Contains("[1, 1e6] Hz"));
  CHECK_THROWS_WITH(Simulation(model, controlled("rate=\"100\"", "kx=\"1e11\"")),
                    Contains("<task name=\"swing\">") && Contains("kx = 1e+11"));
  CHECK_THROWS_WITH(Simulation(model, controlled("rate=\"100\"", "kv=\"1e9\"")), Contains("kv = 1e+09"));
  CHECK_NOTHROW(Simulation(model, controlled("rate=\"100\"", "kx=\"400\" kv=\"40\"")));
}

TEST_CASE("a failure at the first time leaves the header, marked incomplete, and no non-finite value", "[robustness][output]") {
  const Model model = parseModelXml(pendulum(), "p.xml");
  Scenario s = scenario(R"(<time end="0.5"/>)", R"(<output rate="20"/>)");
  s.controls["motor"] = Signal::constant(std::nan(""));  // built in code: no reader would take it
  test::ScratchDirectory scratch("robustness");
  const std::string csv = scratch.file("out.csv");
  RunOutcome outcome;
  {
    CsvTrajectoryWriter writer(csv);
    Simulation simulation(model, s);
    outcome = simulation.run(writer);
  }
  CHECK_FALSE(outcome.complete);
  CHECK(outcome.rows == 0);
  CHECK_THAT(outcome.failure, Contains("at t = 0 s") && Contains("\"motor.control\" = nan") &&
                                  Contains("actuator \"motor\" (coordinate_actuator): control = nan"));
  const std::string text = test::readFile(csv);
  INFO(text);
  CHECK(text.rfind("time,angle.q,angle.u", 0) == 0);  // the header
  CHECK_THAT(text, Contains("# incomplete: at t = 0 s"));
  // the header and the failure line, no row (a row would hold the nan)
  CHECK(std::count(text.begin(), text.end(), '\n') == 2);
}

TEST_CASE("a model with nothing to simulate is refused before the integrator", "[robustness][input]") {
  // it reached CVODE, which reported "system size = 0"
  const Model welded = parseModelXml(R"(<myospace_model version="1" name="still">
  <bodies><body name="b" mass="1" inertia="1 1 1"/></bodies>
  <joints><joint name="w" kind="weld" parent="ground" child="b"/></joints>
</myospace_model>)",
                                     "still.xml");
  CHECK_THROWS_WITH(Simulation(welded, scenario(R"(<time end="1"/>)", R"(<output rate="10"/>)")),
                    Contains("still.xml:1") && Contains("nothing to simulate") && Contains("1 bodies, 0 coordinates"));
}

TEST_CASE("a run starting at gimbal lock is refused naming the joint, its coordinates and the value set", "[robustness][input]") {
  // Euler angles z-x-y: at x = 90 deg the first and third axes align (gait2392's
  // pelvis_list = pi/2 used to fail in Simbody at t = 1e-9 s)
  const Model model = parseModelXml(R"(<myospace_model version="1" name="gimbal">
  <bodies><body name="b" mass="1" mass_center="0 -0.2 0" inertia="0.01 0.02 0.03"/></bodies>
  <joints>
    <joint name="euler" kind="custom" parent="ground" child="b">
      <coordinate name="yaw"/><coordinate name="tilt"/><coordinate name="roll"/>
      <rotation1 axis="0 0 1" coordinate="yaw"/>
      <rotation2 axis="1 0 0" coordinate="tilt"/>
      <rotation3 axis="0 1 0" coordinate="roll"/>
    </joint>
  </joints>
</myospace_model>)",
                                    "gimbal.xml");
  auto at = [&](const std::string& tilt) {
    return scenario(R"(<time end="0.1"/>)", R"(<output rate="10"/>)",
                    "<initial_state><coordinate name=\"tilt\" value=\"" + tilt + "\"/></initial_state>");
  };
  CHECK_THROWS_WITH(Simulation(model, at("1.5707963267948966")).run(),
                    Contains("s.xml:5") && Contains("<coordinate name=\"tilt\">") && Contains("the initial pose is singular") &&
                        Contains("joint \"euler\"") && Contains("tilt = 1.5707963267948966") && Contains("+-90 deg"));
  Simulation fine(model, at("0.3"));
  CHECK(fine.run().complete);
}
