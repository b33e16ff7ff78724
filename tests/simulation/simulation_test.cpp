// Accuracy tests of the coupled skeleton + muscle simulation (lib/sim/simulation.h):
// settling to OpenSim's static equilibrium, constraint keeping, convergence with the
// tolerance, and the structured Jacobian against the dense difference quotient.

#include <catch2/catch.hpp>

#include <cmath>

#include "io/model_xml.h"
#include "support/csv_table.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// One muscle from a ground point to a block on a slider along x: l = 0.30 m + q.
// Parameters of opensim46_single_muscle_static_equilibrium.csv (SOURCE.txt): Fmax 1000 N,
// lopt 0.10 m, lts 0.20 m, alpha0 0.3 rad, vmax 10 lopt/s; Thelen defaults otherwise.
std::string sliderMuscleXml(const std::string& family, bool locked) {
  return R"(<myospace_model version="1" name="slider_muscle">
  <gravity value="0 0 0"/>
  <bodies><body name="block" mass="1" mass_center="0 0 0" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="slide" kind="slider" parent="ground" child="block">
      <coordinate name="x" motion="translational" default_value="0" range="-0.1 0.1" locked=")" +
         std::string(locked ? "true" : "false") + R"("/>
    </joint>
  </joints>
  <muscles>
    <muscle name="m" family=")" + family + R"(" tendon="elastic" max_isometric_force="1000"
            optimal_fiber_length="0.1" tendon_slack_length="0.2" pennation_angle_at_optimal="0.3"
            max_contraction_velocity="10">
      <path>
        <fixed_point name="origin" body="ground" location="-0.3 0 0"/>
        <fixed_point name="insertion" body="block" location="0 0 0"/>
      </path>
    </muscle>
  </muscles>
</myospace_model>)";
}

Scenario stepScenario(double end_time) {
  Scenario s;
  s.end_time = end_time;
  s.integrator.relative_tolerance = 1e-8;
  s.integrator.absolute_tolerance = 1e-8;
  s.integrator.max_step = 0.01;
  s.output.rate = 100;
  Signal step;
  step.kind = Signal::Kind::Step;
  step.time = 0.1;
  step.before = 0.01;
  step.after = 1.0;
  s.excitations["m"] = step;
  return s;
}

struct EquilibriumRow {
  double tendon_force = 0, fiber_length = 0;
};

EquilibriumRow openSimEquilibrium(const std::string& model, double activation, double length) {
  const auto table = test::readCsv(test::sharedPath(
      "data/published/opensim46_reference_outputs/opensim46_single_muscle_static_equilibrium.csv"));
  for (const auto& row : table.rows)
    if (row[0] == model && row[1] == "elastic" && std::abs(std::stod(row[2]) - activation) < 1e-12 &&
        std::abs(std::stod(row[3]) - length) < 1e-12)
      return {std::stod(row[4]), std::stod(row[5])};
  FAIL("no reference row for " << model << " a=" << activation << " l=" << length);
  return {};
}

double lastValue(const Trajectory& t, const std::string& column) { return t.column(column).back(); }

}  // namespace

TEST_CASE("An isometric muscle stepped to full excitation settles to OpenSim's static equilibrium",
          "[simulation]") {
  MYO_REQUIRE_SHARED("data/published/opensim46_reference_outputs/opensim46_single_muscle_static_equilibrium.csv");
  for (const auto& [family, reference_name] :
       std::vector<std::pair<std::string, std::string>>{{"thelen2003", "thelen"}, {"millard2012", "millard"}}) {
    INFO(family);
    const Model model = parseModelXml(sliderMuscleXml(family, true), "slider_muscle.xml");
    Simulation simulation(model, stepScenario(1.5));
    const Trajectory t = simulation.run();
    REQUIRE(t.complete);
    // the slider is locked at 0: path length 0.30 m
    CHECK(std::abs(lastValue(t, "x.q")) < 1e-10);
    const EquilibriumRow ref = openSimEquilibrium(reference_name, 1.0, 0.30);
    // 1.4 s after the step the fibre has settled (activation tau 10 ms, fibre-tendon
    // relaxation well under 0.1 s); the remaining transient and the equilibrium solve's
    // own tolerance are far below 1e-4 relative, the issue's equilibrium tolerance.
    CHECK(lastValue(t, "m.tendon_force") == Approx(ref.tendon_force).epsilon(1e-4));
    CHECK(lastValue(t, "m.fiber_length") == Approx(ref.fiber_length).epsilon(1e-4));
    CHECK(lastValue(t, "m.activation") == Approx(1.0).margin(1e-6));
  }
}

TEST_CASE("The muscle-driven planar arm keeps its coordinate coupler constraint to 1e-8", "[simulation]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm_coupled.xml"));
  Scenario s;
  s.end_time = 1.0;
  s.integrator.relative_tolerance = 1e-6;
  s.integrator.absolute_tolerance = 1e-6;
  s.output.rate = 200;
  s.default_excitation = Signal::constant(0.2);
  Signal step;
  step.kind = Signal::Kind::Step;
  step.time = 0.2;
  step.before = 0.1;
  step.after = 0.9;
  s.excitations["m3_elbow_flexor"] = step;
  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  const auto elbow = t.column("elbow.q"), wrist = t.column("wrist.q");
  double worst = 0, elbow_travel = 0;
  for (size_t i = 0; i < elbow.size(); ++i) {
    worst = std::max(worst, std::abs(wrist[i] - (0.5 * elbow[i] + 0.4)));  // the model's coupler
    elbow_travel = std::max(elbow_travel, std::abs(elbow[i] - elbow[0]));
  }
  CHECK(elbow_travel > 0.1);  // the arm really moved
  CHECK(worst < 1e-8);
}

namespace {

Scenario armScenario(double rtol) {
  // the arm swings up by about 1 rad at the shoulder and 1.3 rad at the elbow in 0.5 s
  Scenario s;
  s.end_time = 0.5;
  s.integrator.relative_tolerance = rtol;
  s.integrator.absolute_tolerance = rtol;
  s.output.rate = 100;
  s.default_excitation = Signal::constant(0.1);
  Signal step;
  step.kind = Signal::Kind::Step;
  step.time = 0.1;
  step.before = 0.5;
  step.after = 0.9;
  s.excitations["m1_shoulder_flexor"] = step;
  step.before = 0.2;
  step.after = 0.5;
  s.excitations["m3_elbow_flexor"] = step;
  s.excitations["m5_biarticular_flexor"] = Signal::constant(0.5);
  s.excitations["m7_wrist_flexor"] = Signal::constant(0.3);
  return s;
}

double maxAngleDifference(const Trajectory& a, const Trajectory& b) {
  double worst = 0;
  for (const char* c : {"shoulder.q", "elbow.q", "wrist.q"}) {
    const auto x = a.column(c), y = b.column(c);
    REQUIRE(x.size() == y.size());
    for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x[i] - y[i]));
  }
  return worst;
}

}  // namespace

TEST_CASE("Trajectories converge as the tolerance tightens", "[simulation]") {
  // the arm without its joint-range limit forces: the smooth dynamics the bounds below are
  // about (a wrist driven into its 1000 N m/rad limit is a near-impact, 1.5e-3 rad at 1e-4)
  ModelData data = parseModelDataXml(test::readFile(test::repoPath("data/models/planar_arm.xml")), "planar_arm.xml");
  data.forces.coordinate_limits.clear();
  const Model model(data);
  auto run = [&](double rtol) {
    Simulation simulation(model, armScenario(rtol));
    Trajectory t = simulation.run();
    REQUIRE(t.complete);
    return t;
  };
  const Trajectory reference = run(1e-8), loose = run(1e-4), medium = run(1e-6);
  const double error_loose = maxAngleDifference(loose, reference);
  const double error_medium = maxAngleDifference(medium, reference);
  INFO("error at rtol 1e-4: " << error_loose << " rad, at 1e-6: " << error_medium << " rad");
  CHECK(error_loose < 1e-3);            // the issue's bound
  CHECK(error_medium < error_loose);    // the error shrinks with the tolerance
  CHECK(error_medium < 0.1 * error_loose + 1e-9);  // by about the tolerance ratio (100x), at least 10x
}

TEST_CASE("The structured Jacobian gives the same trajectory as CVODE's dense difference quotient",
          "[simulation]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  Scenario s = armScenario(1e-8);
  Simulation structured(model, s);
  const Trajectory a = structured.run();
  s.integrator.jacobian = "dense";
  Simulation dense(model, s);
  const Trajectory b = dense.run();
  REQUIRE(a.complete);
  REQUIRE(b.complete);
  // both are converged solutions at rtol 1e-8: they agree to well under 1e-5 rad
  CHECK(maxAngleDifference(a, b) < 1e-5);
  // the structured Jacobian costs fewer right-hand sides per Jacobian (2n_dof vs n states)
  const RunStatistics& sa = structured.statistics();
  const RunStatistics& sb = dense.statistics();
  REQUIRE(sa.jacobian_evaluations > 0);
  REQUIRE(sb.jacobian_evaluations > 0);
  const double per_jacobian_a = double(sa.jacobian_rhs_evaluations) / sa.jacobian_evaluations;
  const double per_jacobian_b = double(sb.jacobian_rhs_evaluations) / sb.jacobian_evaluations;
  CHECK(per_jacobian_a == Approx(6.0));   // nq + nu = 6 for the three-link arm
  CHECK(per_jacobian_b == Approx(24.0));  // n = 6 + 9 activations + 9 fibre lengths
}

namespace {

// The Millard (2013) sinusoidal-stretch benchmark as OpenSim 4.6 ran it (SOURCE.txt):
// F_iso 1 N, l_opt 0.02 m, alpha_o 30 deg, l_ts 0.20 m, v_max 10 l_opt/s, path length
// l(t) = l_p0 + 0.5 l_opt sin(2 pi t) with l_p0 = l_opt cos(alpha_o) + l_ts, constant
// excitation. Here the path runs from a ground point to a block on a slider whose
// coordinate is prescribed as that sinusoid.
std::string stretchModelXml(const std::string& family, const std::string& tendon) {
  return R"(<myospace_model version="1" name="stretch">
  <gravity value="0 0 0"/>
  <bodies><body name="block" mass="1" mass_center="0 0 0" inertia="0.01 0.01 0.01"/></bodies>
  <joints>
    <joint name="slide" kind="slider" parent="ground" child="block">
      <coordinate name="x" motion="translational" range="-0.1 0.1"/>
    </joint>
  </joints>
  <muscles>
    <muscle name="m" family=")" + family + R"(" tendon=")" + tendon + R"(" max_isometric_force="1"
            optimal_fiber_length="0.02" tendon_slack_length="0.2" pennation_angle_at_optimal="0.5235987755982988"
            max_contraction_velocity="10">
      <path>
        <fixed_point name="origin" body="ground" location="-0.21732050807568877 0 0"/>
        <fixed_point name="insertion" body="block" location="0 0 0"/>
      </path>
    </muscle>
  </muscles>
</myospace_model>)";
}

}  // namespace

TEST_CASE("A muscle on a prescribed sinusoidal slider reproduces OpenSim 4.6's stretch benchmark",
          "[simulation]") {
  const std::string file = "data/published/opensim46_reference_outputs/opensim46_sinusoidal_stretch_benchmark.csv";
  MYO_REQUIRE_SHARED(file);
  const auto table = test::readCsv(test::sharedPath(file));
  struct Case {
    std::string reference_model, reference_tendon, family, tendon;
  };
  for (const Case& c : std::vector<Case>{{"millard", "elastic", "millard2012", "elastic"},
                                         {"millard", "rigid", "millard2012", "stiff"},
                                         {"thelen", "elastic", "thelen2003", "elastic"}})
    for (const double activation : {0.1, 0.5, 1.0}) {
      INFO(c.reference_model << " " << c.reference_tendon << " activation " << activation);
      const Model model = parseModelXml(stretchModelXml(c.family, c.tendon), "stretch.xml");
      Scenario s;
      s.end_time = 2.0;
      s.integrator.relative_tolerance = 1e-8;
      s.integrator.absolute_tolerance = 1e-8;
      s.output.rate = 100;
      s.default_excitation = Signal::constant(activation);
      PrescribedMotion stretch;
      stretch.coordinate = "x";
      stretch.amplitude = 0.5 * 0.02;
      stretch.frequency = 1.0;
      s.prescribed_motions.push_back(stretch);
      Simulation simulation(model, s);
      const Trajectory t = simulation.run();
      REQUIRE(t.complete);
      const auto force = t.column("m.tendon_force");
      const auto x = t.column("x.q");
      double sum = 0;
      int n = 0;
      for (const auto& row : table.rows) {
        if (row[0] != c.reference_model || row[1] != c.reference_tendon || std::stod(row[2]) != activation) continue;
        const double time = std::stod(row[3]);
        if (time < 1.0 - 1e-9) continue;  // the second cycle: periodic steady state
        const size_t i = static_cast<size_t>(std::lround(time * 100));
        REQUIRE(std::abs(t.times[i] - time) < 1e-9);
        // the prescribed path length is OpenSim's
        REQUIRE(0.21732050807568877 + x[i] == Approx(std::stod(row[4])).margin(1e-7));
        const double error = force[i] - std::stod(row[5]);
        sum += error * error;
        ++n;
      }
      REQUIRE(n > 90);
      const double rms = std::sqrt(sum / n);
      INFO("RMS tendon-force difference over t in [1, 2]: " << rms << " N (F_iso = 1 N)");
      CHECK(rms < 0.01);  // the issue's bound: 1% of F_iso
    }
}
