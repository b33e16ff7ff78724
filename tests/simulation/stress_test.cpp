// Stress test (step 13): 200 runs with random excitations, initial states and tolerances
// (fixed seed) on gait10dof18musc (from ../shared/) and the planar arm. Each run must end
// either complete or with a named failure (time and component), never with a crash, an
// exception other than the two error kinds, or a non-finite value in its output.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

struct StressTally {
  int runs = 0, complete = 0, failed = 0, refused = 0;
  std::string first_failure, first_refusal;
};

void stress(const Model& model, double end_time, int runs, std::mt19937& rng, StressTally& tally) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < runs; ++k) {
    Scenario s;
    s.end_time = end_time;
    s.output.rate = 50;
    // tolerances from 1e-9 to 1e-2 (log-uniform), some runs with the dense Jacobian
    const double tolerance = std::pow(10.0, -9.0 + 7.0 * unit(rng));
    s.integrator.relative_tolerance = tolerance;
    s.integrator.absolute_tolerance = tolerance;
    s.integrator.max_steps = 20000;
    if (unit(rng) < 0.2) s.integrator.jacobian = "dense";
    for (const Muscle& m : model.muscles()) {
      const double roll = unit(rng);
      if (roll < 0.4) {
        s.excitations[m.name] = Signal::constant(unit(rng));
      } else if (roll < 0.8) {
        Signal step;
        step.kind = Signal::Kind::Step;
        step.time = end_time * unit(rng);
        step.before = unit(rng);
        step.after = unit(rng);
        s.excitations[m.name] = step;
      }  // else the default excitation, 0
    }
    // initial values anywhere in the coordinates' ranges, speeds up to 20 rad/s or m/s
    for (int c = 0; c < model.numCoordinates(); ++c) {
      const Coordinate& coordinate = model.coordinate(c);
      if (coordinate.locked || unit(rng) < 0.3) continue;
      const std::string& name = model.coordinateNames()[c];
      s.initial_values[name] = coordinate.range_min + (coordinate.range_max - coordinate.range_min) * unit(rng);
      s.initial_speeds[name] = 40 * (unit(rng) - 0.5);
    }
    ++tally.runs;
    try {
      Simulation simulation(model, s);
      const Trajectory t = simulation.run();
      long non_finite = 0;
      for (double v : t.values) non_finite += std::isfinite(v) ? 0 : 1;
      CHECK(non_finite == 0);
      if (t.complete) {
        ++tally.complete;
      } else {
        ++tally.failed;
        // a numerical failure names its time
        CHECK_THAT(t.failure, Catch::Matchers::Contains("t = "));
        if (tally.first_failure.empty()) tally.first_failure = t.failure;
      }
    } catch (const InputError& e) {
      // e.g. a random pose that is singular: refused, named
      ++tally.refused;
      CHECK(std::string(e.what()).size() > 20);
      if (tally.first_refusal.empty()) tally.first_refusal = e.what();
    }
  }
}

}  // namespace

TEST_CASE("200 random runs end complete or with a named failure, never non-finite", "[stress][robustness]") {
  MYO_REQUIRE_SHARED("models/opensim/Gait10dof18musc/gait10dof18musc.osim");
  std::mt19937 rng(20261220);
  StressTally arm, gait;
  stress(readModelXml(test::repoPath("data/models/planar_arm.xml")), 1.0, 100, rng, arm);
  stress(Model(convertOsim(test::sharedPath("models/opensim/Gait10dof18musc/gait10dof18musc.osim"))), 0.3, 100, rng,
         gait);
  for (const auto& [name, t] : {std::pair<const char*, const StressTally&>{"planar arm", arm}, {"gait10dof18musc", gait}})
    WARN(name << ": " << t.runs << " runs, " << t.complete << " complete, " << t.failed << " named failures, "
              << t.refused << " refused at setup" << (t.first_failure.empty() ? "" : "; e.g. ") << t.first_failure
              << (t.first_refusal.empty() ? "" : "; refused e.g. ") << t.first_refusal);
  CHECK(arm.runs + gait.runs == 200);
}
