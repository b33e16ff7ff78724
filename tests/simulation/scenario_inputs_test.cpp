// Scenario inputs as the plant and the controller see them (lib/sim/plant.h,
// lib/sim/scenario_controller.h): initial activations and a_min, external forces as
// signals of time, the fibre-length tolerance scale of each muscle family, and the
// posture potential's per-coordinate weights.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/plant.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

// the planar arm's muscles all have minimum_activation 0.01 (the default, model-format.md)
constexpr double kArmMinimumActivation = 0.01;

Scenario shortArmScenario(double default_excitation) {
  Scenario s;
  s.end_time = 0.3;
  s.output.rate = 100;
  s.default_excitation = Signal::constant(default_excitation);
  return s;
}

// a block on a frictionless slider along x, no gravity, no muscles
std::string sliderXml(double mass) {
  return R"(<myospace_model version="1" name="slider">
  <gravity value="0 0 0"/>
  <bodies><body name="block" mass=")" +
         detail::formatNumber(mass) + R"(" mass_center="0 0 0" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="slide" kind="slider" parent="ground" child="block">
      <coordinate name="x" motion="translational" default_value="0" range="-10 10"/>
    </joint>
  </joints>
</myospace_model>)";
}

// three elastic-tendon muscles on a slider, one per family, each with its own tendon
// strain at F_iso (l_M^o 0.1 m, l_T^s 0.2 m)
std::string threeFamiliesXml() {
  auto muscle = [](const char* name, const char* family, const char* curves) {
    return std::string(R"(    <muscle name=")") + name + R"(" family=")" + family +
           R"(" tendon="elastic" max_isometric_force="1000" optimal_fiber_length="0.1" tendon_slack_length="0.2">
      )" + curves + R"(
      <path>
        <fixed_point name="origin" body="ground" location="-0.3 0 0"/>
        <fixed_point name="insertion" body="block" location="0 0 0"/>
      </path>
    </muscle>
)";
  };
  return R"(<myospace_model version="1" name="three_families">
  <gravity value="0 0 0"/>
  <bodies><body name="block" mass="1" mass_center="0 0 0" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="slide" kind="slider" parent="ground" child="block">
      <coordinate name="x" motion="translational" default_value="0" range="-0.1 0.1"/>
    </joint>
  </joints>
  <muscles>
)" + muscle("thelen", "thelen2003", R"(<thelen tendon_strain_at_max_force="0.045"/>)") +
         muscle("millard", "millard2012", R"(<millard tendon_strain_at_one_norm_force="0.06" tendon_stiffness_at_one_norm_force="30"/>)") +
         muscle("degroote", "degroote_fregly2016", R"(<degroote tendon_strain_at_one_norm_force="0.03"/>)") +
         R"(  </muscles>
</myospace_model>)";
}

}  // namespace

TEST_CASE("Muscles without excitation start and stay at their minimum activation", "[simulation][activation]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  for (const Muscle& m : model.muscles()) REQUIRE(m.parameters.minimum_activation == kArmMinimumActivation);
  // excitation 0 (the default) and excitation a_min: both hold activation at a_min, since
  // u and a are clamped to [a_min, 1] and da/dt = (u - a) / tau = 0 there (Eq 4). The
  // activation state never moves, so it is a_min to rounding.
  for (double excitation : {0.0, kArmMinimumActivation}) {
    INFO("excitation " << excitation);
    Simulation simulation(model, shortArmScenario(excitation));
    const Trajectory t = simulation.run();
    REQUIRE(t.complete);
    REQUIRE(t.times.size() > 20);
    for (const Muscle& m : model.muscles()) {
      const std::vector<double> a = t.column(m.name + ".activation");
      INFO(m.name);
      CHECK(*std::min_element(a.begin(), a.end()) == Approx(kArmMinimumActivation).margin(1e-12));
      CHECK(*std::max_element(a.begin(), a.end()) == Approx(kArmMinimumActivation).margin(1e-12));
    }
  }
}

TEST_CASE("The plant's initial activations are clamped to [a_min, 1]", "[simulation][activation]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  MusculoskeletalPlant plant(model);
  const PlantLayout& L = plant.layout();
  VectorX a = VectorX::Constant(L.num_muscles, 0.5);
  a[0] = 0.0;    // below a_min: starts at a_min
  a[1] = 0.004;  // below a_min
  const VectorX y = plant.makeInitialState(0.0, plant.skeleton().defaultQ(), plant.skeleton().defaultU(), a);
  CHECK(y[L.a_begin() + 0] == kArmMinimumActivation);
  CHECK(y[L.a_begin() + 1] == kArmMinimumActivation);
  CHECK(y[L.a_begin() + 2] == 0.5);  // inside [a_min, 1]: unchanged
}

TEST_CASE("An external force is its signal's value at every time of its window", "[simulation][forces]") {
  const double mass = 2.0;  // kg
  const Model model = parseModelXml(sliderXml(mass), "slider.xml");
  Scenario s;
  s.end_time = 1.0;
  s.integrator.relative_tolerance = 1e-10;
  s.integrator.absolute_tolerance = 1e-10;
  s.output.rate = 100;
  ExternalForce push;
  push.name = "ramp";
  push.body = "block";
  // F_x(t) = 10 t N (piecewise linear through (0, 0) and (1, 10)), applied from 0.5 s on
  Signal ramp;
  ramp.kind = Signal::Kind::PiecewiseLinear;
  ramp.times = {0.0, 1.0};
  ramp.values = {0.0, 10.0};
  push.fx = ramp;
  push.fy = Signal::constant(0.0);
  push.fz = Signal::constant(0.0);
  push.start = 0.5;
  push.end = 2.0;
  s.forces.push_back(push);
  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  // from rest at 0.5 s under x'' = 10 t / m = 5 t: v(1) = 2.5 (1 - 0.25) = 1.875 m/s and
  // x(1) = 2.5 (1/3 - 1/24 - 0.25 * 0.5) = 5/12 m. The force frozen at its start value
  // (5 N) would give 1.25 m/s and 0.3125 m. Integrated at rtol 1e-10: 1e-7 relative.
  CHECK(t.column("x.u").back() == Approx(1.875).epsilon(1e-7));
  CHECK(t.column("x.q").back() == Approx(5.0 / 12.0).epsilon(1e-7));
  // before the window nothing moves (exactly: zero force, zero state); the row at 0.5 s
  // itself comes from the interpolant of the step after the window opens, exact to rounding
  const std::vector<double> x = t.column("x.q");
  for (size_t i = 0; i < t.times.size(); ++i) {
    INFO("t = " << t.times[i] << ", x = " << x[i]);
    if (t.times[i] < 0.5) CHECK(x[i] == 0.0);
    if (t.times[i] == 0.5) CHECK(std::abs(x[i]) < 1e-15);
  }
}

TEST_CASE("A sampled force signal without samples is refused naming the force", "[simulation][forces]") {
  const Model model = parseModelXml(sliderXml(1.0), "slider.xml");
  MusculoskeletalPlant plant(model);
  ExternalForce f;
  f.name = "empty";
  f.body = "block";
  f.fy.kind = Signal::Kind::PiecewiseLinear;  // no times, no values
  f.source = SourceLocation{"push.xml", 7};
  CHECK_THROWS_WITH(plant.setExternalForces({f}), Contains("push.xml:7: <force name=\"empty\">: fy is a sampled signal"));
}

TEST_CASE("Each family's fibre-length tolerance scale is its own tendon stretch at F_iso", "[simulation][tolerance]") {
  const Model model = parseModelXml(threeFamiliesXml(), "three_families.xml");
  MusculoskeletalPlant plant(model);
  const PlantLayout& L = plant.layout();
  REQUIRE(L.num_elastic == 3);
  // min(l_M^o, e_T l_T^s) with l_M^o = 0.1 m, l_T^s = 0.2 m and each muscle's e_T
  // (plant.h): Thelen 0.045 -> 0.009 m, Millard 0.06 -> 0.012 m, De Groote 0.03 ->
  // 0.006 m (De Groote used to get Thelen's default 0.04 -> 0.008 m)
  const std::vector<double> expected = {0.045 * 0.2, 0.06 * 0.2, 0.03 * 0.2};
  for (int k = 0; k < 3; ++k) {
    INFO(model.muscles()[plant.elasticMuscles()[k]].name);
    CHECK(plant.toleranceScale()[L.lm_begin() + k] == Approx(expected[plant.elasticMuscles()[k]]).epsilon(1e-15));
  }
}

namespace {

// the planar arm under joint centering with the given <weight> lines, as a scenario file
Scenario centeringScenario(const std::string& potential, const std::string& weights) {
  const std::string text = R"(<scenario name="weights" version="1">
  <model file="../models/planar_arm.xml"/>
  <time start="0" end="0.02"/>
  <controller actuation="torques" rate="0">
    <task name="hand" kind="station" station="hand" axes="x y"/>
    <posture potential=")" + potential + R"(" kp="0.3" kd="3">
)" + weights + R"(    </posture>
  </controller>
</scenario>)";
  return parseScenarioXml(text, "weights.xml", test::repoPath("data/scenarios"));
}

}  // namespace

TEST_CASE("Posture weights weigh the joint-centering terms", "[simulation][posture]") {
  const Scenario scenario =
      centeringScenario("joint_centering", "      <weight coordinate=\"elbow\" value=\"4\"/>\n"
                                           "      <weight coordinate=\"wrist\" value=\"0\"/>\n");
  const Model model = readModelXml(scenario.model_file);
  Simulation simulation(model, scenario);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  // U_p = 1/2 sum_i w_i ((q_i - c_i) / h_i)^2 at the initial (default) posture, from the
  // model's ranges: shoulder w = 1, elbow w = 4, wrist w = 0 (posture.h)
  double expected = 0;
  for (const auto& [name, w] : std::vector<std::pair<std::string, double>>{{"shoulder", 1}, {"elbow", 4}, {"wrist", 0}}) {
    const Coordinate& c = model.coordinate(model.findCoordinateIndex(name));
    const double x = (c.default_value - 0.5 * (c.range_max + c.range_min)) / (0.5 * (c.range_max - c.range_min));
    expected += 0.5 * w * x * x;
  }
  REQUIRE(expected > 0);
  // the first row is the initial state: the same arithmetic, to rounding
  CHECK(t.column("posture.effort").front() == Approx(expected).epsilon(1e-12));
}

TEST_CASE("Posture weights the potential has no use for are errors naming the file and line", "[simulation][posture]") {
  // Eq 33 has no per-coordinate weights
  CHECK_THROWS_WITH(centeringScenario("gravity_effort", "      <weight coordinate=\"elbow\" value=\"2\"/>\n"),
                    Contains("weights.xml:7: <weight") &&
                        Contains("potential = \"gravity_effort\" has no per-coordinate weights"));
  CHECK_THROWS_WITH(centeringScenario("none", "      <weight coordinate=\"elbow\" value=\"2\"/>\n"),
                    Contains("weights.xml:7:") && Contains("potential = \"none\" has no per-coordinate weights"));
  CHECK_THROWS_WITH(centeringScenario("joint_centering", "      <weight coordinate=\"elbow\" value=\"2\"/>\n"
                                                         "      <weight coordinate=\"elbow\" value=\"3\"/>\n"),
                    Contains("weights.xml:8:") && Contains("coordinate = \"elbow\" already has a weight"));
  // a coordinate the model lacks: when the controller meets the model, before integrating
  const Scenario typo = centeringScenario("gravity_bounds", "      <weight coordinate=\"elbw\" value=\"2\"/>\n");
  const Model model = readModelXml(typo.model_file);
  Simulation simulation(model, typo);
  CHECK_THROWS_WITH(simulation.run(),
                    Contains("weights.xml:7: <weight coordinate=\"elbw\">: coordinate = \"elbw\" is not a coordinate"));
}

namespace {

// counts what the simulation hands over, and when
struct CountingSink : TrajectorySink {
  int begun = 0, ended = 0;
  size_t rows = 0;
  double last_time = -1;
  bool in_order = true;
  void begin(const std::vector<std::string>&) override { ++begun; }
  void addRow(double time, const std::vector<double>&) override {
    in_order = in_order && time > last_time && ended == 0;
    last_time = time;
    ++rows;
  }
  void end(bool, const std::string&) override { ++ended; }
};

}  // namespace

TEST_CASE("The simulation hands each row to its sink as soon as it is computed", "[simulation][output]") {
  // the progress callback runs after each output row; the sink's count at that moment is
  // the number of rows so far, so no rows wait in the simulation for the end of the run
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  Simulation simulation(model, shortArmScenario(0.2));
  CountingSink sink;
  std::vector<size_t> rows_at_progress;
  const RunOutcome outcome =
      simulation.run(sink, [&](double, double, double) { rows_at_progress.push_back(sink.rows); });
  REQUIRE(outcome.complete);
  CHECK(sink.begun == 1);
  CHECK(sink.ended == 1);
  CHECK(sink.in_order);
  // 0 to 0.3 s at 100 Hz: 31 rows
  CHECK(sink.rows == 31u);
  CHECK(outcome.rows == 31u);
  REQUIRE(rows_at_progress.size() == 31u);
  for (size_t k = 0; k < rows_at_progress.size(); ++k) CHECK(rows_at_progress[k] == k + 1);
}
