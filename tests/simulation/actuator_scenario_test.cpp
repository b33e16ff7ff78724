// Actuators in the native model format and in scenarios: the <actuators> section read and
// written back, muscles that apply no force, <controls> naming actuators, their output
// columns, and a right-hand-side failure that names its cause.

#include <catch2/catch.hpp>

#include <cmath>

#include "io/model_xml.h"
#include "io/opensim_names.h"
#include "io/scenario_xml.h"
#include "model/model_compare.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

constexpr double kG = 9.80665;

// a pendulum: a 2 kg point mass 0.5 m below a pin about z, gravity -y; a coordinate
// actuator on the pin, a torque actuator, a point actuator, a path actuator and a path
// spring (the last four used by the round trip only)
std::string pendulumXml(const std::string& extra_actuators = "", const std::string& muscles = "") {
  return R"(<myospace_model version="1" name="pendulum">
  <bodies><body name="bob" mass="2" mass_center="0 -0.5 0" inertia="0 0 0"/></bodies>
  <joints>
    <joint name="pin" kind="pin" parent="ground" child="bob">
      <coordinate name="angle" default_value="0.5" range="-3 3"/>
    </joint>
  </joints>
)" + muscles + R"(  <actuators>
    <coordinate_actuator name="motor" coordinate="angle" optimal_force="10"/>
)" + extra_actuators +
         R"(  </actuators>
</myospace_model>)";
}

const char* const kEveryKind = R"(    <torque_actuator name="twist" body_a="bob" axis="0 0 1" torque_is_global="false" optimal_force="2"/>
    <point_actuator name="push" body="bob" point="0 -0.5 0" direction="1 0 0" force_is_global="true" min_control="-1" max_control="1"/>
    <path_actuator name="cable" optimal_force="30">
      <path>
        <fixed_point body="ground" location="0.3 0 0"/>
        <fixed_point body="bob" location="0 -0.5 0"/>
      </path>
    </path_actuator>
    <path_spring name="spring" resting_length="0.2" stiffness="100" dissipation="0.1">
      <path>
        <fixed_point body="ground" location="-0.3 0 0"/>
        <via_point body="bob" location="0 -0.25 0" coordinate="angle" range="-1 1"/>
        <fixed_point body="bob" location="0 -0.5 0"/>
      </path>
    </path_spring>
)";

Scenario scenarioXml(const std::string& body) {
  return parseScenarioXml(R"(<scenario name="s" version="1">
  <model file="unused.xml"/>
  <time start="0" end="0.5"/>
  <integrator relative_tolerance="1e-10" absolute_tolerance="1e-10"/>
  <output rate="20"/>
)" + body + "\n</scenario>",
                          "scenario.xml", ".");
}

}  // namespace

TEST_CASE("the <actuators> section reads, validates and writes back every kind", "[actuators][model]") {
  const Model model = parseModelXml(pendulumXml(kEveryKind), "pendulum.xml");
  REQUIRE(model.actuators().size() == 5);
  const Actuator& push = model.actuators()[2];
  CHECK(push.kind == ActuatorKind::Point);
  CHECK(push.point_is_global == false);  // default
  CHECK(push.force_is_global == true);
  CHECK(push.max_control == 1);
  CHECK(model.actuators()[0].min_control == -std::numeric_limits<double>::infinity());  // default: unbounded
  CHECK(model.actuators()[4].path.points.size() == 3);
  CHECK(model.findActuatorIndex("spring") == 4);
  const Model again = parseModelXml(modelToXml(model), "again.xml");
  std::string difference;
  CHECK(sameModel(model.data(), again.data(), &difference));
  INFO(difference);
}

TEST_CASE("actuator errors name the file, the line, the element and the value", "[actuators][model]") {
  CHECK_THROWS_WITH(parseModelXml(pendulumXml(R"(    <coordinate_actuator name="bad" coordinate="knee"/>
)"),
                                  "pendulum.xml"),
                    Contains("pendulum.xml:10") && Contains("<coordinate_actuator name=\"bad\">") &&
                        Contains("coordinate = \"knee\" is not a coordinate"));
  CHECK_THROWS_WITH(parseModelXml(pendulumXml(R"(    <path_spring name="s" resting_length="0.1" dissipation="0"><path>
      <fixed_point body="ground" location="0 0 0"/><fixed_point body="bob" location="0 0 0"/></path></path_spring>
)"),
                                  "pendulum.xml"),
                    Contains("pendulum.xml:10") && Contains("stiffness"));
  CHECK_THROWS_WITH(parseModelXml(pendulumXml(R"(    <coordinate_actuator name="motor" coordinate="angle"/>
)"),
                                  "pendulum.xml"),
                    Contains("pendulum.xml:10") && Contains("already defined"));
  CHECK_THROWS_WITH(parseModelXml(pendulumXml(R"(    <torque_actuator name="t" body_a="bob" axis="0 0 0"/>
)"),
                                  "pendulum.xml"),
                    Contains("pendulum.xml:10") && Contains("axis"));
}

TEST_CASE("a coordinate actuator holding a pendulum against gravity keeps it still; control and force columns",
          "[actuators][simulation]") {
  const Model model = parseModelXml(pendulumXml(), "pendulum.xml");
  // gravity's torque at angle q: -m g d sin q; the motor's c F balances it
  const double q0 = 0.5, hold = 2 * kG * 0.5 * std::sin(q0) / 10;
  const Scenario scenario = scenarioXml("<controls><constant actuator=\"motor\" value=\"" +
                                        detail::formatNumber(hold) + "\"/></controls>");
  Simulation simulation(model, scenario);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  for (double q : t.column("angle.q")) CHECK(q == Approx(q0).margin(1e-9));  // rtol 1e-10 over 0.5 s
  for (double c : t.column("motor.control")) CHECK(c == hold);
  for (double f : t.column("motor.force")) CHECK(f == Approx(10 * hold).epsilon(1e-15));
  // unheld (control 0 where no signal is given) it falls: q'' = -(g / d) sin q at the start
  Simulation falling(model, scenarioXml(""));
  const Trajectory u = falling.run();
  REQUIRE(u.complete);
  CHECK(u.column("motor.control").back() == 0);
  CHECK(u.column("angle.q").back() < q0 - 0.1);
}

TEST_CASE("<controls> is <excitations> by another name; actuators the model lacks are errors with file:line",
          "[actuators][scenario]") {
  const Scenario s = scenarioXml(R"(<controls default="0.2">
    <step actuator="motor" time="0.1" before="-2" after="3"/>
  </controls>)");
  REQUIRE(s.controls.count("motor") == 1);
  CHECK(s.controls.at("motor").calcValue(0.2) == 3);
  CHECK(s.default_excitation.value == 0.2);
  CHECK_THROWS_WITH(scenarioXml("<excitations/><controls/>"), Contains("scenario.xml") && Contains("twice"));
  CHECK_THROWS_WITH(scenarioXml(R"(<controls><constant muscle="m" actuator="motor" value="1"/></controls>)"),
                    Contains("exactly one"));
  const Model model = parseModelXml(pendulumXml(), "pendulum.xml");
  const Scenario wrong = scenarioXml(R"(<controls>
    <constant actuator="elbow_motor" value="1"/>
  </controls>)");
  CHECK_THROWS_WITH(Simulation(model, wrong), Contains("scenario.xml:7") &&
                                                  Contains("actuator = \"elbow_motor\" is not an actuator of the model"));
}

TEST_CASE("a muscle with applies_force = false is kept and applies no force", "[actuators][simulation]") {
  // no gravity; the muscle alone could pull the bob; disabled, the bob does not move
  const std::string muscle = R"(  <muscles>
    <muscle name="flexor" applies_force="false" max_isometric_force="500" optimal_fiber_length="0.1" tendon_slack_length="0.2">
      <path><fixed_point body="ground" location="0.25 -0.1 0"/><fixed_point body="bob" location="0 -0.5 0"/></path>
    </muscle>
  </muscles>
)";
  std::string xml = pendulumXml("", muscle);
  xml.replace(xml.find("<bodies>"), 0, "<gravity value=\"0 0 0\"/>\n  ");
  const Model model = parseModelXml(xml, "pendulum.xml");
  REQUIRE(model.muscles().size() == 1);
  CHECK_FALSE(model.muscles()[0].applies_force);
  CHECK(parseModelXml(modelToXml(model), "again.xml").muscles()[0].applies_force == false);
  Simulation simulation(model, scenarioXml("<excitations default=\"1\"/>"));
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  for (double q : t.column("angle.q")) CHECK(q == 0.5);  // exactly: no force at all
  CHECK(t.column("flexor.activation").back() > 0.9);     // its states evolve
  CHECK(t.column("flexor.tendon_force").back() > 100);   // and its output is the force it would apply
}

TEST_CASE("a non-finite control stops the run with the actuator, the time and the value named",
          "[actuators][simulation]") {
  const Model model = parseModelXml(pendulumXml(), "pendulum.xml");
  Scenario scenario = scenarioXml("");
  scenario.controls["motor"] = Signal::constant(std::nan(""));  // built in code: no reader to refuse it
  Simulation simulation(model, scenario);
  const Trajectory t = simulation.run();
  CHECK_FALSE(t.complete);
  INFO(t.failure);
  CHECK_THAT(t.failure, Contains("at t = 0 s actuator \"motor\" (coordinate_actuator): control = nan"));
}

TEST_CASE("actuator columns are OpenSim outputs, not states", "[actuators][io]") {
  const Model model = parseModelXml(pendulumXml(kEveryKind), "pendulum.xml");
  const std::vector<std::string> names =
      openSimColumnNames(model, {"motor.control", "motor.force", "spring.force", "cable.force"});
  CHECK(names == std::vector<std::string>{"/forceset/motor|control", "/forceset/motor|actuation",
                                          "/forceset/spring|tension", "/forceset/cable|actuation"});
  CHECK_FALSE(isOpenSimState(model, "motor.control"));
  CHECK_FALSE(isOpenSimState(model, "spring.force"));
}
