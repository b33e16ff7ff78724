// The shared SIMM models s26, dynamic and mocap (with mocap.msl, leg_r.msl, leg_l.msl)
// convert, build a Skeleton and simulate 0.2 s passively (zero excitation); mocap's
// incomplete arm_r/arm_l.msl fail naming what is missing.
//
// Passive check with a closed form: every SIMM model here hangs from ground by six free
// dofs (pelvis), with only internal forces (muscles, couplers), so the whole-body centre of
// mass falls freely: after t it has moved g t^2 / 2 along gravity (zero initial speed).

#include <cmath>

#include "convert/convert.h"
#include "convert/simm_build.h"
#include "model/scenario.h"
#include "sim/simulation.h"
#include "skeleton/skeleton.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

constexpr double kEndTime = 0.2;  // s
// free-fall check: CVODE's relative tolerance 1e-6 on states of order 1 m over 0.2 s
// gives errors of order 1e-6 m; the bound leaves a factor of 100
constexpr double kFreeFallTolerance = 1e-4;  // m

ModelData convertShared(const std::string& jnt, const std::string& msl, ConversionReport& report, bool lenient) {
  ConvertOptions options;
  options.lenient = lenient;
  return convertSimm(myospace::test::sharedPath(jnt), msl.empty() ? "" : myospace::test::sharedPath(msl), options,
                     &report);
}

struct PassiveRun {
  Trajectory trajectory;
  double com_drop_along_gravity = 0;  // m
  double com_sideways = 0;            // m
  double expected_drop = 0;           // m
};

PassiveRun simulatePassively(const Model& model) {
  Scenario scenario;
  scenario.name = "passive";
  scenario.end_time = kEndTime;
  scenario.default_excitation = Signal::constant(0.0);
  scenario.output.rate = 50;
  scenario.output.stations = false;
  Simulation simulation(model, scenario);
  PassiveRun run;
  run.trajectory = simulation.run();
  // centre of mass at the start and at the end, from the coordinates
  Skeleton skeleton(model);
  const Trajectory& t = run.trajectory;
  auto comAt = [&](size_t row) {
    VectorX q = skeleton.defaultQ();
    for (int c = 0; c < model.numCoordinates(); ++c) {
      const int column = t.findColumn(model.coordinateNames()[c] + ".q");
      REQUIRE(column >= 0);
      q[skeleton.coordinateQIndex(c)] = t.at(row, column);
    }
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    return skeleton.calcCenterOfMass();
  };
  REQUIRE(t.numRows() >= 2);
  const Vec3 start = comAt(0), end = comAt(t.numRows() - 1);
  const Vec3 g = model.data().gravity;
  const double elapsed = t.times.back() - t.times.front();
  run.expected_drop = 0.5 * g.norm() * elapsed * elapsed;
  const Vec3 down = g.normalized();
  run.com_drop_along_gravity = (end - start).dot(down);
  run.com_sideways = ((end - start) - run.com_drop_along_gravity * down).norm();
  return run;
}

void requireFreeFall(const PassiveRun& run) {
  INFO("failure: " << run.trajectory.failure);
  REQUIRE(run.trajectory.complete);
  CHECK(run.trajectory.times.back() == Approx(kEndTime).margin(1e-12));
  INFO("centre of mass dropped " << run.com_drop_along_gravity << " m (free fall " << run.expected_drop
                                 << " m), sideways " << run.com_sideways << " m");
  CHECK(std::fabs(run.com_drop_along_gravity - run.expected_drop) < kFreeFallTolerance);
  CHECK(run.com_sideways < kFreeFallTolerance);
}

bool mentions(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("s26 converts (Thelen muscles, markers) and falls freely for 0.2 s with zero excitation") {
  MYO_REQUIRE_SHARED("models/simm/s26/s26.jnt");
  ConversionReport report;
  // strict mode refuses it, naming what the native model cannot hold
  CHECK_THROWS_WITH(convertShared("models/simm/s26/s26.jnt", "models/simm/s26/s26.msl", report, false),
                    Catch::Contains("s26.") && Catch::Contains("<"));
  ConversionReport lenient;
  const Model model(convertShared("models/simm/s26/s26.jnt", "models/simm/s26/s26.msl", lenient, true));
  CHECK(model.bodies().size() == 16);
  CHECK(model.joints().size() == 16);
  CHECK(model.muscles().size() == 92);
  CHECK(model.stations().size() == 19);
  CHECK(mentions(lenient.warnings, "Vmax0"));
  CHECK(mentions(lenient.warnings, "triangle inequality"));
  // Thelen (2003) parameters taken from the default muscle's dynamic parameters
  const MuscleParameters& p = model.muscles().front().parameters;
  CHECK(p.family == MuscleFamily::Thelen2003);
  CHECK(p.activation_law == ActivationLaw::Thelen2003);
  CHECK(p.thelen.tendon_strain_at_max_force == 0.033);
  CHECK(p.thelen.active_force_length_width == 0.5);
  CHECK(p.thelen.passive_force_length_shape == 4.0);
  CHECK(p.thelen.force_velocity_shape == 0.3);
  CHECK(p.thelen.max_lengthening_force == 1.8);
  CHECK(p.activation_time_constant == 0.01);
  CHECK(p.deactivation_time_constant == 0.04);
  requireFreeFall(simulatePassively(model));
}

TEST_CASE("dynamic converts (preprocessor options, {} arithmetic) and falls freely for 0.2 s") {
  MYO_REQUIRE_SHARED("models/simm/dynamic/dynamic.jnt");
  ConversionReport report;
  const Model model(convertShared("models/simm/dynamic/dynamic.jnt", "models/simm/dynamic/dynamic.msl", report, true));
  CHECK(model.bodies().size() == 32);  // 33 segments with ground; VARUS_VALGUS 0 leaves out the helpers
  CHECK(model.muscles().size() == 88);
  CHECK(model.stations().size() == 165);
  CHECK(mentions(report.notes, "VARUS_VALGUS=0"));
  CHECK(mentions(report.notes, "rounded to six decimals"));
  // gravity -Z (GROUND_PLANE_XY)
  CHECK(model.data().gravity.isApprox(Vec3(0, 0, -9.80665)));
  // PELVIS_MASS = {0.1117 * BODY_MASS} = 8.37750 kg, printed by SIMM as 8.377500
  const int pelvis = model.findBodyIndex("pelvis");
  REQUIRE(pelvis > 0);
  CHECK(model.bodies()[pelvis - 1].mass == 8.3775);
  requireFreeFall(simulatePassively(model));
}

TEST_CASE("mocap converts with mocap.msl, leg_r.msl and leg_l.msl and builds a Skeleton") {
  MYO_REQUIRE_SHARED("models/simm/mocap/mocap.jnt");
  for (const char* msl : {"models/simm/mocap/leg_r.msl", "models/simm/mocap/leg_l.msl", "models/simm/mocap/mocap.msl"}) {
    INFO(msl);
    ConversionReport report;
    const Model model(convertShared("models/simm/mocap/mocap.jnt", msl, report, true));
    CHECK(model.bodies().size() == 122);
    CHECK(model.stations().size() == 239);
    CHECK(model.muscles().size() == (std::string(msl).find("leg_") != std::string::npos ? 44u : 88u));
    Skeleton skeleton(model);
    CHECK(skeleton.nu() == model.numCoordinates());
    CHECK(mentions(report.warnings, "kinematic SIMM model"));
  }
}

// The suite's slowest test (tag [slow]): mocap's 71 coordinate couplers (fingers) make
// every right-hand side a constrained Simbody solve, about 1.5 min CPU for 0.2 s; ctest
// runs it beside the others.
TEST_CASE("mocap with leg_r.msl falls freely for 0.2 s with zero excitation", "[slow]") {
  MYO_REQUIRE_SHARED("models/simm/mocap/mocap.jnt");
  ConversionReport report;
  const Model model(convertShared("models/simm/mocap/mocap.jnt", "models/simm/mocap/leg_r.msl", report, true));
  requireFreeFall(simulatePassively(model));
}

TEST_CASE("mocap's arm_r.msl and arm_l.msl fail naming the missing segments, after warning about missing wrap objects") {
  MYO_REQUIRE_SHARED("models/simm/mocap/arm_r.msl");
  for (const char* side : {"r", "l"}) {
    const std::string msl = std::string("models/simm/mocap/arm_") + side + ".msl";
    INFO(msl);
    ConversionReport report;
    CHECK_THROWS_WITH(convertShared("models/simm/mocap/mocap.jnt", msl, report, true),
                      Catch::Contains("arm_" + std::string(side) + ".msl:") &&
                          Catch::Contains("is not defined in the joint file") && Catch::Contains("segment \"DELT"));
    CHECK(mentions(report.warnings, "wrapobject \"delt2hum_" + std::string(side) + "\" is not defined"));
  }
}
