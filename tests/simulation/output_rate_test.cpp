// Rows are samples of one integration, whatever the output rate: CVODE steps toward the next
// boundary or the end and the rows come from its dense output (CvodeIntegrator::advanceTo),
// so 100 Hz and 1 kHz output give the same internal steps and bit-identical values at the
// times they share (docs/scenario-format.md, <output rate>). Independent computation: the
// same run at the other rate (any dependence on the output times shows as a difference).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "convert/convert.h"
#include "model/scenario.h"
#include "sim/simulation.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

Trajectory runAt(const Model& model, double rate, RunStatistics& statistics) {
  Scenario s;
  s.name = "output_rate";
  s.start_time = 0;
  s.end_time = 0.3;
  s.integrator.relative_tolerance = 1e-5;
  s.integrator.absolute_tolerance = 1e-5;
  s.integrator.max_step = 0.01;
  s.output.rate = rate;
  s.default_excitation = Signal::constant(0.5);
  Simulation simulation(model, s);
  Trajectory t = simulation.run();
  statistics = simulation.statistics();
  return t;
}

}  // namespace

TEST_CASE("100 Hz and 1 kHz output give the same steps and bit-identical rows at common times (gait10dof18musc)",
          "[simulation][output_rate]") {
  MYO_REQUIRE_SHARED("models/opensim/Gait10dof18musc/gait10dof18musc.osim");
  const Model model(convertOsim(test::sharedPath("models/opensim/Gait10dof18musc/gait10dof18musc.osim")));
  RunStatistics coarse_stats, fine_stats;
  const Trajectory coarse = runAt(model, 100, coarse_stats);
  const Trajectory fine = runAt(model, 1000, fine_stats);
  REQUIRE(coarse.complete);
  REQUIRE(fine.complete);
  REQUIRE(coarse.numRows() == 31);
  REQUIRE(fine.numRows() == 301);
  CHECK(coarse_stats.steps == fine_stats.steps);
  CHECK(coarse_stats.rhs_evaluations == fine_stats.rhs_evaluations);
  CHECK(coarse_stats.error_test_failures == fine_stats.error_test_failures);
  REQUIRE(coarse.columns == fine.columns);
  size_t differing = 0;
  for (size_t r = 0; r < coarse.numRows(); ++r) {
    const size_t f = 10 * r;  // t = r / 100 s
    REQUIRE(std::abs(fine.times[f] - coarse.times[r]) < 1e-15);
    for (size_t c = 0; c < coarse.columns.size(); ++c)
      if (coarse.at(r, c) != fine.at(f, c)) ++differing;
  }
  CHECK(differing == 0);
  // the time profile accounts for parts of the wall time: each stage >= 0, their sum within it
  for (const RunStatistics& st : {coarse_stats, fine_stats}) {
    const double stages = st.skeleton_seconds + st.paths_seconds + st.muscles_seconds + st.jacobian_seconds + st.output_seconds;
    CHECK(std::min({st.skeleton_seconds, st.paths_seconds, st.muscles_seconds, st.jacobian_seconds, st.output_seconds}) >= 0);
    CHECK(st.paths_seconds > 0);  // 18 muscle paths evaluated at every right-hand side
    CHECK(stages <= st.wall_seconds * 1.0001);
  }
  // ten times the rows cost more output time; the integration is the same
  CHECK(fine_stats.output_seconds > coarse_stats.output_seconds);
}
