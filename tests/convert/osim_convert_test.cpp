// Tests of the OpenSim .osim importer (lib/convert/osim_*.cpp): every shared OpenSim model
// imports (listing what lenient mode leaves out), the muscle-free and wrap-free ones
// simulate, arm26's paths reproduce OpenSim 4.6's moment arms, forward simulations of
// Tug_of_War and Leg6Dof9Musc agree with OpenSim 4.6 (validation/reference/), OpenSim's
// defaults fill omitted properties, wrap objects survive the native format, and malformed
// input fails with file and line.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "convert/convert.h"
#include "convert/osim_convert.h"
#include "io/model_xml.h"
#include "support/csv_table.h"
#include "sim/simulation.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

namespace myospace {
namespace {

using Catch::Matchers::Contains;

constexpr double kDegree = kPi / 180.0;

std::string opensimModel(const std::string& relative) { return test::sharedPath("models/opensim/" + relative); }

// a small .osim file in this program's scratch directory for the error and default tests
std::string writeTemporary(const std::string& name, const std::string& text) {
  const std::string path = test::programScratchDirectory().file("osim_test_" + name + ".osim");
  std::ofstream(path) << text;
  return path;
}

ConvertOptions lenient() {
  ConvertOptions o;
  o.lenient = true;
  return o;
}

// Every .osim under ../shared/models/opensim/, with whether it converts strictly (without
// --lenient) and the number of elements lenient mode leaves out or approximates.
struct SharedModel {
  const char* file;
  bool strict;
  size_t warnings;
};
const SharedModel kSharedModels[] = {
    {"Arm26/arm26.osim", true, 0},
    {"Arm26/tutorial_CMC/InverseKinematics/arm26.osim", true, 0},
    {"Arm26/tutorial_CMC/OutputReference/arm26_with_bucket.osim", true, 0},
    // 2 PointOnLineConstraint, HuntCrossleyForce (ContactHalfSpace, ContactSphere),
    // PointToPointSpring, CoordinateLimitForce, BushingForce: all represented
    {"BouncingBlock/bouncing_block.osim", true, 0},
    {"BouncingBlock/bouncing_block_weak_spring.osim", true, 0},
    {"DoublePendulum/double_pendulum.osim", true, 0},  // 2 CoordinateActuators, kept
    {"Gait10dof18musc/gait10dof18musc.osim", true, 0},
    {"Gait10dof18musc/subject01.osim", true, 0},
    {"Gait10dof18musc/subject01_metabolics.osim", true, 0},                 // Umberger2010 probe (read)
    {"Gait10dof18musc/subject01_metabolics_path_actuator.osim", true, 0},   // probe, PathActuator
    {"Gait10dof18musc/subject01_metabolics_path_spring.osim", true, 0},     // probe, PathSpring
    {"Gait10dof18musc/subject01_metabolics_spring.osim", true, 0},          // probe, CoordinateLimitForce
    {"Gait2354_Simbody/gait2354_simbody.osim", true, 0},
    {"Gait2354_Simbody/subject01_simbody.osim", true, 0},
    {"Gait2392_Simbody/gait2392_millard2012muscle.osim", true, 0},
    {"Gait2392_Simbody/gait2392_thelen2003muscle.osim", true, 0},
    {"Gait2392_Simbody/subject01.osim", true, 0},
    {"Gait2392_Simbody/subject01_adjusted.osim", true, 0},
    {"Gait2392_Simbody/subject01_simbody_adjusted.osim", true, 0},
    // toes_r's inertia (0 0 0.00090462) is not physical; it is welded (mtp_r) to calcn_r and
    // merged into it (the composite, as Simbody simulates the pair): a note, no warning
    {"Leg6Dof9Musc/leg6dof9musc.osim", true, 0},
    {"Rajagopal2016/Rajagopal2016.osim", true, 0},  // 17 CoordinateActuators, kept
    {"Pendulum/double_pendulum.osim", true, 0},  // 2 CoordinateActuators, kept
    {"Tug_of_War/Tug_of_War.osim", true, 0},
    {"Tug_of_War/Tug_of_War_Millard.osim", true, 0},
};

TEST_CASE("every shared OpenSim model imports, strictly or with the listed lenient warnings") {
  MYO_REQUIRE_SHARED("models/opensim/Arm26/arm26.osim");
  for (const SharedModel& entry : kSharedModels) {
    const std::string path = opensimModel(entry.file);
    INFO(entry.file);
    if (entry.strict) {
      ConversionReport report;
      const ModelData data = convertOsim(path, {}, &report);
      CHECK(report.warnings.size() == entry.warnings);
      CHECK_NOTHROW(Model(data));
    } else {
      CHECK_THROWS_AS(convertOsim(path), InputError);
    }
    ConversionReport report;
    const ModelData data = convertOsim(path, lenient(), &report);
    for (const std::string& w : report.warnings) UNSCOPED_INFO("warning: " << w);
    CHECK(report.warnings.size() == entry.warnings);
    CHECK_NOTHROW(Model(data));
  }
}

TEST_CASE("welded bodies a native body cannot hold are merged into their parent as the composite") {
  MYO_REQUIRE_SHARED("models/opensim/Leg6Dof9Musc/leg6dof9musc.osim");
  ConversionReport report;
  const ModelData data = convertOsim(opensimModel("Leg6Dof9Musc/leg6dof9musc.osim"), {}, &report);
  // the file: calcn_r 1.07224816 kg at (0.102693, 0.0308079, 0) with moments (0.00090462,
  // 0.00361848, 0.00361848); toes_r 0.18614228 kg at (0.0359425, 0.00616157, -0.0184847)
  // in its frame, which mtp_r welds at (0.18382, -0.00205386, 0.00102692) in calcn_r, no rotation
  CHECK(std::none_of(data.bodies.begin(), data.bodies.end(), [](const Body& b) { return b.name == "toes_r"; }));
  const Body& calcn = *std::find_if(data.bodies.begin(), data.bodies.end(),
                                    [](const Body& b) { return b.name == "calcn_r"; });
  const double m1 = 1.07224816, m2 = 0.18614228;
  const Vec3 c1(0.102693, 0.0308079, 0), c2 = Vec3(0.0359425, 0.00616157, -0.0184847) + Vec3(0.18382, -0.00205386, 0.00102692);
  const Vec3 com = (m1 * c1 + m2 * c2) / (m1 + m2);
  constexpr double kRoundOff = 1e-15;  // sums of products of the file's numbers
  CHECK(calcn.mass == Approx(m1 + m2).margin(kRoundOff));
  CHECK((calcn.mass_center - com).norm() < kRoundOff);
  // Izz about the composite centre: both moments plus the parallel-axis terms (x, y offsets)
  const Vec3 d1 = c1 - com, d2 = c2 - com;
  const double izz = 0.00361848 + 0.00090462 + m1 * (d1.x() * d1.x() + d1.y() * d1.y()) +
                     m2 * (d2.x() * d2.x() + d2.y() * d2.y());
  CHECK(calcn.inertia_moments.z() == Approx(izz).margin(kRoundOff));
  CHECK(calcn.inertia_products.x() == Approx(-(m1 * d1.x() * d1.y() + m2 * d2.x() * d2.y())).margin(kRoundOff));
  bool noted = false;
  for (const std::string& n : report.notes) noted = noted || n.find("<Body name=\"toes_r\">") != std::string::npos;
  CHECK(noted);
}

TEST_CASE("BothLegs.osim (OpenSim 1.9 format) imports strictly: its Schutte muscles are the schutte1993 family") {
  MYO_REQUIRE_SHARED("models/simm/bothlegs/BothLegs.osim");
  const std::string path = test::sharedPath("models/simm/bothlegs/BothLegs.osim");
  ConversionReport report;
  const ModelData data = convertOsim(path, {}, &report);
  // SOURCE.txt: 13 joints (CustomJoint), 25 coordinates, 8 couplers, 93 muscles, 16 via points
  CHECK(data.bodies.size() == 13);
  CHECK(data.joints.size() == 13);
  size_t coordinates = 0, via = 0;
  for (const Joint& j : data.joints) coordinates += j.coordinates.size();
  for (const Muscle& m : data.muscles)
    for (const PathPoint& p : m.path.points) via += p.kind == PathPointKind::Via;
  CHECK(coordinates == 25);
  CHECK(data.couplers.size() == 8);
  CHECK(data.muscles.size() == 93);
  CHECK(via == 16);
  CHECK(report.warnings.empty());
  for (const Muscle& m : data.muscles) CHECK(m.parameters.family == MuscleFamily::Schutte1993);
  // the same model as saved in 2011 (Version 20302) reads the same
  ConversionReport report_2011;
  const ModelData data_2011 =
      convertOsim(test::sharedPath("models/simm/bothlegs/BothLegs_v20302_2011.osim"), {}, &report_2011);
  CHECK(data_2011.joints.size() == data.joints.size());
  CHECK(data_2011.couplers.size() == data.couplers.size());
  CHECK(data_2011.muscles.size() == data.muscles.size());
  CHECK(report_2011.warnings.empty());
  // GMED1 as written in the file (line 222 ff.)
  const Muscle& gmed1 = data.muscles.front();
  CHECK(gmed1.name == "GMED1");
  CHECK(gmed1.parameters.max_isometric_force == 546.0);
  CHECK(gmed1.parameters.optimal_fiber_length == 0.0535);
  CHECK(gmed1.parameters.tendon_slack_length == 0.078);
  CHECK(gmed1.parameters.pennation_angle_at_optimal == 0.13962634);
  // its Schutte properties (line 268 ff.): time_scale 0.1, activation1 0.01, activation2 0.04,
  // damping 0.05, the tabulated curves
  CHECK(gmed1.parameters.activation_law == ActivationLaw::Schutte1993);
  CHECK(gmed1.parameters.schutte.time_scale == 0.1);
  CHECK(gmed1.parameters.schutte.activation1 == 0.01);
  CHECK(gmed1.parameters.schutte.activation2 == 0.04);
  CHECK(gmed1.parameters.schutte.damping == 0.05);
  CHECK(gmed1.parameters.schutte.tendon_force_length.x().size() == 17);
  CHECK(gmed1.parameters.schutte.passive_curve_given);
  CHECK(gmed1.path.points.front().body == "pelvis");
  CHECK(gmed1.path.points.front().location == Vec3(-0.0408, 0.0304, 0.1209));
}

// The seven shared models without wrapping simulate 1 s with every muscle excited at 0.5
// from OpenSim's default state (coordinate defaults, default activations).
TEST_CASE("the shared models without wrapping simulate 1 s at constant excitation 0.5") {
  MYO_REQUIRE_SHARED("models/opensim/Tug_of_War/Tug_of_War.osim");
  const char* const kFiles[] = {"Tug_of_War/Tug_of_War.osim", "Gait10dof18musc/gait10dof18musc.osim",
                                "Gait2354_Simbody/gait2354_simbody.osim",
                                "Gait2392_Simbody/gait2392_thelen2003muscle.osim",
                                "Leg6Dof9Musc/leg6dof9musc.osim", "Pendulum/double_pendulum.osim",
                                "DoublePendulum/double_pendulum.osim"};
  for (const char* file : kFiles) {
    INFO(file);
    OsimInitialState initial;
    const Model model(convertOsim(opensimModel(file), lenient(), nullptr, &initial));
    Scenario scenario;
    scenario.end_time = 1.0;
    scenario.default_excitation = Signal::constant(0.5);
    scenario.initial_activations = initial.activations;
    Simulation simulation(model, scenario);
    const Trajectory trajectory = simulation.run();
    INFO(trajectory.failure);
    CHECK(trajectory.complete);
    REQUIRE(trajectory.numRows() == 101);  // 100 Hz output, both ends
    CHECK(trajectory.times.back() == Approx(1.0).margin(1e-12));
    for (double v : trajectory.values) REQUIRE(std::isfinite(v));
  }
}

// The four shared models with wrapping convert with their wraps (leniently where they hold
// what is not wrapping: Arnold2010's Thelen2003Muscle_Deprecated damping and toe inertias,
// the shoulder's non-physical inertias) and simulate from OpenSim's default state
// with every muscle at 0.5 without an integrator failure at contact onset or lift-off: arm26
// 1 s, Rajagopal2016 0.2 s, the shoulder 0.2 s, Arnold2010 0.05 s (its 30 ellipsoids are
// OpenSim's costly hybrid construction, ~30 us each).
TEST_CASE("the shared models with wrapping convert with their wraps and simulate") {
  MYO_REQUIRE_SHARED("models/opensim/Arm26/arm26.osim");
  const std::pair<const char*, double> kRuns[] = {{"Arm26/arm26.osim", 1.0},
                                                  {"Rajagopal2016/Rajagopal2016.osim", 0.2},
                                                  {"ThoracoscapularShoulder/ThoracoscapularShoulderModel.osim", 0.2},
                                                  {"Arnold2010/Arnold2010_pelvisFixed.osim", 0.05}};
  for (const auto& [file, end_time] : kRuns) {
    INFO(file);
    OsimInitialState initial;
    const Model model(convertOsim(opensimModel(file), lenient(), nullptr, &initial));
    size_t wraps = 0;
    for (const Muscle& m : model.muscles()) wraps += m.path.wraps.size();
    CHECK(wraps > 0);
    Scenario scenario;
    scenario.end_time = end_time;
    scenario.default_excitation = Signal::constant(0.5);
    scenario.initial_activations = initial.activations;
    Simulation simulation(model, scenario);
    const Trajectory trajectory = simulation.run();
    INFO(trajectory.failure);
    CHECK(trajectory.complete);
    CHECK(trajectory.times.back() == Approx(end_time).margin(1e-12));
    for (double v : trajectory.values) REQUIRE(std::isfinite(v));
  }
}

// Every .osim under ../shared/models/opensim/ and ../shared/models/simm/bothlegs/, found by
// walking the directories (a model added there is covered without editing this list):
// each converts strictly unless kLenientModels names it with its reason, and each
// simulates at constant excitation 0.1 from OpenSim's default state without an integrator
// failure, 1 s, or kShortRuns' time where a model costs more than 20 s for 1 s.
struct LenientModel {
  const char* file;  // under ../shared/models/
  const char* reason;
};
// none today: Arnold2010 and the thoracoscapular shoulder convert strictly since their
// inertias that Simbody refuses, on locked joints, are carried by the parents
// (docs/convert-osim.md), and Arnold2010's Thelen2003Muscles' Vmax0 and damping are ignored,
// as OpenSim 4.6 ignores them
const std::vector<LenientModel> kLenientModels = {};
// models that cannot be simulated, with the reason
const LenientModel kNotSimulated[] = {
    {"simm/bothlegs/BothLegs.osim", "every body is massless in the file: the mass matrix is singular"},
    {"simm/bothlegs/BothLegs_v20302_2011.osim", "every body is massless in the file: the mass matrix is singular"},
};
// models simulated for less than 1 s, with the time (s) and why
struct ShortRun {
  const char* file;
  double end_time;
  const char* reason;
};
const ShortRun kShortRuns[] = {
    // measured: 0.2 s in 6 s wall (13 s with the machine loaded), so 1 s would take 30 s
    // or more: its 30 wrap ellipsoids are OpenSim's costly hybrid construction. Every other
    // model takes < 3 s for 1 s (Rajagopal2016 2.7 s, the shoulder 0.7 s; all 28 files 13 s)
    {"opensim/Arnold2010/Arnold2010_pelvisFixed.osim", 0.2, "30 wrap ellipsoids, > 20 s for 1 s"},
};

template <typename Entry>
const Entry* findEntry(const Entry* begin, const Entry* end, const std::string& file) {
  const Entry* it = std::find_if(begin, end, [&](const Entry& e) { return file == e.file; });
  return it == end ? nullptr : it;
}

std::vector<std::string> sharedOsimFiles() {
  std::vector<std::string> files;
  const std::filesystem::path root = test::sharedPath("models");
  for (const char* directory : {"opensim", "simm/bothlegs"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / directory))
      if (entry.is_regular_file() && entry.path().extension() == ".osim")
        files.push_back(std::filesystem::relative(entry.path(), root).generic_string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST_CASE("every shared .osim converts strictly (or is listed lenient) and simulates at excitation 0.1",
          "[convert][shared_models]") {
  MYO_REQUIRE_SHARED("models/opensim/Arm26/arm26.osim");
  const std::vector<std::string> files = sharedOsimFiles();
  CHECK(files.size() >= 28);
  for (const LenientModel& m : kLenientModels)
    CHECK(std::find(files.begin(), files.end(), m.file) != files.end());
  for (const std::string& file : files) {
    INFO(file);
    const LenientModel* lenient_entry = findEntry(kLenientModels.data(), kLenientModels.data() + kLenientModels.size(), file);
    const std::string path = test::sharedPath("models/" + file);
    if (lenient_entry == nullptr) {
      CHECK_NOTHROW(convertOsim(path));  // strict
    } else {
      INFO("lenient: " << lenient_entry->reason);
      CHECK_THROWS_AS(convertOsim(path), InputError);
    }
    OsimInitialState initial;
    ModelData data = convertOsim(path, lenient(), nullptr, &initial);
    if (const LenientModel* skip = findEntry(std::begin(kNotSimulated), std::end(kNotSimulated), file)) {
      const Model model(std::move(data));
      CHECK_THROWS_AS(Skeleton(model), InputError);
      WARN(file << ": not simulated: " << skip->reason);
      continue;
    }
    const Model model(std::move(data));
    Scenario scenario;
    const ShortRun* short_run = findEntry(std::begin(kShortRuns), std::end(kShortRuns), file);
    scenario.end_time = short_run ? short_run->end_time : 1.0;
    scenario.default_excitation = Signal::constant(0.1);
    scenario.initial_activations = initial.activations;
    const auto start = std::chrono::steady_clock::now();
    Simulation simulation(model, scenario);
    const Trajectory trajectory = simulation.run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WARN(file << ": " << scenario.end_time << " s simulated in " << wall << " s wall");
    INFO(trajectory.failure);
    CHECK(trajectory.complete);
    CHECK(trajectory.times.back() == Approx(scenario.end_time).margin(1e-12));
    for (double v : trajectory.values) REQUIRE(std::isfinite(v));
  }
}

// OpenSim 4.6's forward simulation (validation/reference/generate_osim_forward.py: constant
// excitation 0.5, RK-Merson at accuracy 1e-8, from the default state with default
// activations and equilibrated fibres) against ours (CVODE at rtol 1e-8).
void compareWithOpenSim(const std::string& model_file, const std::string& reference_file) {
  OsimInitialState initial;
  const Model model(convertOsim(opensimModel(model_file), {}, nullptr, &initial));
  Scenario scenario;
  scenario.end_time = 1.0;
  scenario.default_excitation = Signal::constant(0.5);
  scenario.initial_activations = initial.activations;
  scenario.integrator.relative_tolerance = 1e-8;
  scenario.integrator.absolute_tolerance = 1e-8;
  Simulation simulation(model, scenario);
  const Trajectory ours = simulation.run();
  REQUIRE(ours.complete);

  // both tolerances from the issue: 1e-3 rad for rotations, 1e-4 m for translations
  constexpr double kRotationTolerance = 1e-3;     // rad
  constexpr double kTranslationTolerance = 1e-4;  // m
  const test::CsvTable reference = test::readCsv(test::repoPath(reference_file));
  REQUIRE(reference.rows.size() == ours.numRows());
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const std::string column = model.coordinateNames()[c] + ".q";
    const int theirs = reference.column(column);
    REQUIRE(theirs >= 0);
    const std::vector<double> q = ours.column(column);
    double worst = 0, worst_time = 0;
    for (size_t r = 0; r < reference.rows.size(); ++r) {
      REQUIRE(std::stod(reference.rows[r][0]) == Approx(ours.times[r]).margin(1e-12));
      const double error = std::fabs(q[r] - std::stod(reference.rows[r][theirs]));
      if (error > worst) worst = error, worst_time = ours.times[r];
    }
    const bool translational = model.coordinate(c).motion == MotionType::Translational;
    WARN(model_file << " " << column << ": worst |ours - OpenSim| = " << worst << (translational ? " m" : " rad")
                    << " at t = " << worst_time << " s");
    CHECK(worst < (translational ? kTranslationTolerance : kRotationTolerance));
  }
}

TEST_CASE("Tug_of_War follows OpenSim 4.6's forward simulation") {
  MYO_REQUIRE_SHARED("models/opensim/Tug_of_War/Tug_of_War.osim");
  compareWithOpenSim("Tug_of_War/Tug_of_War.osim", "validation/reference/opensim46_forward_tug_of_war.csv");
}

TEST_CASE("Leg6Dof9Musc follows OpenSim 4.6's forward simulation") {
  MYO_REQUIRE_SHARED("models/opensim/Leg6Dof9Musc/leg6dof9musc.osim");
  compareWithOpenSim("Leg6Dof9Musc/leg6dof9musc.osim", "validation/reference/opensim46_forward_leg6dof9musc.csv");
}

TEST_CASE("arm26 without wrapping reproduces OpenSim 4.6's lengths and moment arms") {
  MYO_REQUIRE_SHARED("models/opensim/Arm26/arm26.osim");
  MYO_REQUIRE_SHARED("data/published/opensim46_reference_outputs/opensim46_arm26_nowrap_moment_arms.csv");
  ConvertOptions options;
  options.ignore_wrapping = true;
  ConversionReport report;
  const Model model(convertOsim(opensimModel("Arm26/arm26.osim"), options, &report));
  CHECK(report.warnings.size() == 5);  // TRIlong, TRIlat, TRImed, BIClong, BICshort wrap
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const int shoulder = model.findCoordinateIndex("r_shoulder_elev");
  const int elbow = model.findCoordinateIndex("r_elbow_flex");
  const test::CsvTable table = test::readCsv(test::sharedPath(
      "data/published/opensim46_reference_outputs/opensim46_arm26_nowrap_moment_arms.csv"));
  constexpr double kOpenSimTolerance = 1e-6;  // m, the issue's bound (file values have 9 decimals)
  double worst_length = 0, worst_arm = 0;
  for (const std::vector<std::string>& row : table.rows) {
    VectorX q = skeleton.defaultQ();
    q[skeleton.coordinateQIndex(shoulder)] = std::stod(row[table.column("shoulder_elev_deg")]) * kDegree;
    q[skeleton.coordinateQIndex(elbow)] = std::stod(row[table.column("elbow_flex_deg")]) * kDegree;
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    paths.updatePositions();
    const int m = model.findMuscleIndex(row[table.column("muscle")]);
    REQUIRE(m >= 0);
    worst_length = std::max(worst_length, std::fabs(paths.getLengths()[m] - std::stod(row[table.column("mt_length_m")])));
    worst_arm = std::max(worst_arm, std::fabs(paths.getMomentArm(m, elbow) -
                                              std::stod(row[table.column("moment_arm_elbow_m")])));
    worst_arm = std::max(worst_arm, std::fabs(paths.getMomentArm(m, shoulder) -
                                              std::stod(row[table.column("moment_arm_shoulder_m")])));
  }
  WARN("arm26 from .osim vs OpenSim 4.6 over " << table.rows.size() << " rows: worst length error "
                                               << worst_length << " m, worst moment-arm error " << worst_arm << " m");
  CHECK(worst_length < kOpenSimTolerance);
  CHECK(worst_arm < kOpenSimTolerance);
}

TEST_CASE("arm26's wrap objects and path wraps are kept and survive the native format") {
  MYO_REQUIRE_SHARED("models/opensim/Arm26/arm26.osim");
  const ModelData data = convertOsim(opensimModel("Arm26/arm26.osim"));
  REQUIRE(data.wrap_objects.size() == 4);
  // TRI on r_humerus, as in the file: WrapCylinder radius 0.016, length 0.05, quadrant all
  const auto tri = std::find_if(data.wrap_objects.begin(), data.wrap_objects.end(),
                                [](const WrapObject& w) { return w.name == "TRI"; });
  REQUIRE(tri != data.wrap_objects.end());
  CHECK(tri->kind == WrapKind::Cylinder);
  CHECK(tri->body == "r_humerus");
  CHECK(tri->dimensions == Vec3(0.016, 0.05, 0));
  CHECK(tri->quadrant == "all");
  CHECK(tri->frame.position == Vec3(0.0028, -0.2919, -0.0069));
  // TRIlongglen's quadrant "x" is "+x"
  const auto glen = std::find_if(data.wrap_objects.begin(), data.wrap_objects.end(),
                                 [](const WrapObject& w) { return w.name == "TRIlongglen"; });
  REQUIRE(glen != data.wrap_objects.end());
  CHECK(glen->quadrant == "+x");
  const Model model(data);
  const Muscle& trilong = model.muscles()[model.findMuscleIndex("TRIlong")];
  REQUIRE(trilong.path.wraps.size() == 3);
  CHECK(trilong.path.wraps[0].wrap_object == "TRI");
  CHECK(trilong.path.wraps[0].method == "hybrid");
  CHECK(trilong.path.wraps[0].range_begin == -1);

  const ModelData back = parseModelDataXml(modelToXml(model), "arm26.xml");
  REQUIRE(back.wrap_objects.size() == data.wrap_objects.size());
  for (size_t i = 0; i < data.wrap_objects.size(); ++i) {
    CHECK(back.wrap_objects[i].name == data.wrap_objects[i].name);
    CHECK(back.wrap_objects[i].body == data.wrap_objects[i].body);
    CHECK(back.wrap_objects[i].kind == data.wrap_objects[i].kind);
    CHECK(back.wrap_objects[i].dimensions == data.wrap_objects[i].dimensions);
    CHECK(back.wrap_objects[i].frame.position == data.wrap_objects[i].frame.position);
    CHECK(back.wrap_objects[i].frame.orientation == data.wrap_objects[i].frame.orientation);
    CHECK(back.wrap_objects[i].quadrant == data.wrap_objects[i].quadrant);
    CHECK(back.wrap_objects[i].active == data.wrap_objects[i].active);
  }
  for (size_t m = 0; m < data.muscles.size(); ++m) {
    REQUIRE(back.muscles[m].path.wraps.size() == data.muscles[m].path.wraps.size());
    for (size_t w = 0; w < data.muscles[m].path.wraps.size(); ++w) {
      CHECK(back.muscles[m].path.wraps[w].wrap_object == data.muscles[m].path.wraps[w].wrap_object);
      CHECK(back.muscles[m].path.wraps[w].method == data.muscles[m].path.wraps[w].method);
    }
  }
}

TEST_CASE("ignoring wrapping strips every wrap, one warning per wrapped muscle") {
  MYO_REQUIRE_SHARED("models/opensim/Arm26/arm26.osim");
  const Model wrapped(convertOsim(opensimModel("Arm26/arm26.osim")));
  ModelData data = wrapped.data();
  ConversionReport report;
  stripWrapping(data, &report);
  // arm26: TRIlong, TRIlat, TRImed, BIClong, BICshort wrap (BRA does not)
  CHECK(report.warnings.size() == 5);
  CHECK(report.warnings.front().find("wrapping over TRI") != std::string::npos);
  CHECK(data.wrap_objects.empty());
  const Model stripped(data);  // named: a range-for over a temporary's member dangles (ASan found it)
  for (const Muscle& m : stripped.muscles()) CHECK(m.path.wraps.empty());
}

// ---------------------------------------------------------------------------------------
// OpenSim's defaults for omitted properties, and the frame mapping

const char* const kOneMuscleModel = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="one_muscle">
    <gravity>0 -9.80665 0</gravity>
    <BodySet><objects>
      <Body name="block">
        <mass>2</mass>
        <mass_center>0 0.1 0</mass_center>
        <inertia>0.1 0.2 0.25 0.01 0 0</inertia>
      </Body>
    </objects></BodySet>
    <JointSet><objects>
      <PinJoint name="pin">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>block_offset</socket_child_frame>
        <coordinates><Coordinate name="angle"><default_value>0.3</default_value></Coordinate></coordinates>
        <frames>
          <PhysicalOffsetFrame name="ground_offset">
            <socket_parent>/ground</socket_parent>
            <translation>0 1 0</translation>
            <orientation>0.1 0.2 0.3</orientation>
          </PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="block_offset">
            <socket_parent>/bodyset/block</socket_parent>
            <translation>0 0.5 0</translation>
          </PhysicalOffsetFrame>
        </frames>
      </PinJoint>
    </objects></JointSet>
    <ForceSet><objects>
      <Thelen2003Muscle name="thelen">
        <GeometryPath><PathPointSet><objects>
          <PathPoint name="origin"><socket_parent_frame>/ground</socket_parent_frame><location>0 1.5 0</location></PathPoint>
          <PathPoint name="insertion"><socket_parent_frame>/jointset/pin/block_offset</socket_parent_frame><location>0.1 0 0</location></PathPoint>
        </objects></PathPointSet></GeometryPath>
      </Thelen2003Muscle>
      <Millard2012EquilibriumMuscle name="millard">
        <max_isometric_force>500</max_isometric_force>
        <GeometryPath><PathPointSet><objects>
          <PathPoint name="origin"><socket_parent_frame>/ground</socket_parent_frame><location>0 1.5 0.1</location></PathPoint>
          <PathPoint name="insertion"><socket_parent_frame>/bodyset/block</socket_parent_frame><location>0 0 0</location></PathPoint>
        </objects></PathPointSet></GeometryPath>
        <FiberForceLengthCurve><strain_at_one_norm_force>0.6</strain_at_one_norm_force></FiberForceLengthCurve>
        <TendonForceLengthCurve><strain_at_one_norm_force>0.04</strain_at_one_norm_force><curviness></curviness></TendonForceLengthCurve>
      </Millard2012EquilibriumMuscle>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)";

TEST_CASE("omitted muscle properties take OpenSim 4's defaults") {
  OsimInitialState initial;
  const ModelData data = convertOsim(writeTemporary("defaults", kOneMuscleModel), {}, nullptr, &initial);
  REQUIRE(data.muscles.size() == 2);
  // Thelen2003Muscle::constructProperties and Muscle's (OpenSim 4.x)
  const MuscleParameters& t = data.muscles[0].parameters;
  CHECK(t.family == MuscleFamily::Thelen2003);
  CHECK(t.tendon == TendonModel::Elastic);
  CHECK(t.max_isometric_force == 1000.0);
  CHECK(t.optimal_fiber_length == 0.1);
  CHECK(t.tendon_slack_length == 0.2);
  CHECK(t.max_contraction_velocity == 10.0);
  CHECK(t.activation_time_constant == 0.015);
  CHECK(t.deactivation_time_constant == 0.050);
  CHECK(t.minimum_activation == 0.01);
  CHECK(t.max_pennation_angle == std::acos(0.1));
  CHECK(t.thelen.tendon_strain_at_max_force == 0.04);
  CHECK(t.thelen.max_lengthening_force == 1.4);
  CHECK(t.thelen.active_force_length_width == 0.45);
  CHECK(t.thelen.passive_force_length_shape == 5.0);
  CHECK(t.thelen.force_velocity_shape == 0.25);
  // Millard2012EquilibriumMuscle::constructProperties, and the curves' optional properties:
  // FiberForceLengthCurve computes k_iso = 2 / (e1 - e0) when none is given; the tendon
  // curve's empty <curviness> is "not given", so all three are computed (1.375 / e0, 2/3, 0.5)
  const MuscleParameters& m = data.muscles[1].parameters;
  CHECK(m.family == MuscleFamily::Millard2012);
  CHECK(m.max_isometric_force == 500.0);
  CHECK(m.activation_time_constant == 0.010);
  CHECK(m.deactivation_time_constant == 0.040);
  CHECK(m.millard.fiber_damping == 0.1);
  CHECK(m.millard.passive_strain_at_one_norm_force == 0.6);
  CHECK(m.millard.passive_stiffness_at_one_norm_force == 2.0 / 0.6);
  CHECK(m.millard.passive_stiffness_at_low_force == 0.2);
  CHECK(m.millard.passive_curviness == 0.75);
  CHECK(m.millard.tendon_strain_at_one_norm_force == 0.04);
  CHECK(m.millard.tendon_stiffness_at_one_norm_force == 1.375 / 0.04);
  CHECK(m.millard.tendon_norm_force_at_toe_end == 2.0 / 3.0);
  // ActivationFiberLengthMuscle's default_activation
  CHECK(initial.activations.at("thelen") == 0.05);
  CHECK(initial.activations.at("millard") == 0.05);
  // Coordinate's default range is -10 .. 10
  CHECK(data.joints[0].coordinates[0].range_min == -10.0);
  CHECK(data.joints[0].coordinates[0].range_max == 10.0);
  CHECK(data.joints[0].coordinates[0].default_value == 0.3);
}

TEST_CASE("a DeGrooteFregly2016Muscle takes OpenSim's defaults; its activation law is approximated with a warning") {
  std::string text(kOneMuscleModel);
  const size_t begin = text.find("<Millard2012EquilibriumMuscle");
  const size_t end = text.find("</Millard2012EquilibriumMuscle>") + std::strlen("</Millard2012EquilibriumMuscle>");
  text.replace(begin, end - begin,
               "<DeGrooteFregly2016Muscle name=\"degroote\"><GeometryPath><PathPointSet><objects>"
               "<PathPoint name=\"a\"><socket_parent_frame>/ground</socket_parent_frame><location>0 1.5 0.1</location></PathPoint>"
               "<PathPoint name=\"b\"><socket_parent_frame>/bodyset/block</socket_parent_frame><location>0 0 0</location></PathPoint>"
               "</objects></PathPointSet></GeometryPath></DeGrooteFregly2016Muscle>");
  ConversionReport report;
  OsimInitialState initial;
  const ModelData data = convertOsim(writeTemporary("degroote", text), {}, &report, &initial);
  REQUIRE(data.muscles.size() == 2);
  // DeGrooteFregly2016Muscle::constructProperties (OpenSim 4.x)
  const MuscleParameters& p = data.muscles[1].parameters;
  CHECK(p.family == MuscleFamily::DeGrooteFregly2016);
  CHECK(p.activation_time_constant == 0.015);
  CHECK(p.deactivation_time_constant == 0.060);
  CHECK(p.degroote.active_force_width_scale == 1.0);
  CHECK(p.degroote.fiber_damping == 0.0);
  CHECK(p.degroote.passive_fiber_strain_at_one_norm_force == 0.6);
  CHECK(p.degroote.tendon_strain_at_one_norm_force == 0.049);
  CHECK(initial.activations.at("degroote") == 0.5);
  // OpenSim's default is undamped with an elastic tendon: f_V is inverted, singular at
  // zero activation, so activation gets the model's floor 0.01 (said in the warning)
  CHECK(p.minimum_activation == 0.01);
  REQUIRE(report.warnings.size() == 1);
  CHECK_THAT(report.warnings[0], Contains("<DeGrooteFregly2016Muscle name=\"degroote\">") && Contains("Thelen's law") &&
                                     Contains("activation is kept >= 0.01"));
  CHECK_NOTHROW(Model(data));
}

TEST_CASE("joint offset frames become the joint's frames on its bodies; points on them move to the body") {
  const ModelData data = convertOsim(writeTemporary("frames", kOneMuscleModel));
  const Joint& pin = data.joints.at(0);
  CHECK(pin.kind == JointKind::Pin);
  CHECK(pin.parent_body == "ground");
  CHECK(pin.child_body == "block");
  CHECK(pin.frame_in_parent.position == Vec3(0, 1, 0));
  CHECK(pin.frame_in_parent.orientation == Vec3(0.1, 0.2, 0.3));  // same convention, copied exactly
  CHECK(pin.frame_in_child.position == Vec3(0, 0.5, 0));
  CHECK(pin.frame_in_child.orientation == Vec3(0, 0, 0));
  // the insertion on /jointset/pin/block_offset (0.5 up the block, no rotation): block (0.1, 0.5, 0)
  CHECK(data.muscles[0].path.points[1].body == "block");
  CHECK(data.muscles[0].path.points[1].location == Vec3(0.1, 0.5, 0));
  // inertia: 6 numbers Ixx Iyy Izz Ixy Ixz Iyz
  CHECK(data.bodies[0].inertia_moments == Vec3(0.1, 0.2, 0.25));
  CHECK(data.bodies[0].inertia_products == Vec3(0.01, 0, 0));
}

TEST_CASE("moving path points take OpenSim's clamped location and unclamped derivative") {
  MYO_REQUIRE_SHARED("models/opensim/Leg6Dof9Musc/leg6dof9musc.osim");
  const Model model(convertOsim(opensimModel("Leg6Dof9Musc/leg6dof9musc.osim")));
  const Muscle& rect_fem = model.muscles()[model.findMuscleIndex("rect_fem_r")];
  const PathPoint& moving = rect_fem.path.points.back();
  REQUIRE(moving.kind == PathPointKind::Moving);
  CHECK(moving.moving_coordinate[0] == "knee_angle_r");
  // knee_angle_r's range is -2.0943951 .. 0.17453293 (the file); the x_location SimmSpline has
  // knots to 2.0944. MovingPathPoint::getLocation evaluates at the clamped coordinate,
  // getdPointdQ at the coordinate itself.
  const Function& f = moving.moving_function[0];
  REQUIRE(f.hasClampedArgument());
  CHECK(f.argumentMax() == 0.17453293);
  const FunctionValue beyond = f.calcDerivatives(0.3);
  CHECK(beyond.value == f.calcValue(0.17453293));
  const Function unclamped = Function::simmSpline(f.x(), f.y());
  CHECK(beyond.d1 == unclamped.calcDerivatives(0.3).d1);
  CHECK(f.calcValue(-0.5) == unclamped.calcValue(-0.5));
  // and the native format keeps the clamp
  const ModelData back = parseModelDataXml(modelToXml(model), "leg.xml");
  CHECK(back.muscles[model.findMuscleIndex("rect_fem_r")].path.points.back().moving_function[0] == f);
}

// ---------------------------------------------------------------------------------------
// malformed input: errors name the file and line

TEST_CASE("a truncated .osim file is an error with file and line") {
  const std::string text(kOneMuscleModel);
  const std::string path = writeTemporary("truncated", text.substr(0, text.find("<ForceSet>") + 40));
  REQUIRE_THROWS_AS(convertOsim(path), InputError);
  REQUIRE_THROWS_WITH(convertOsim(path), Contains(path + ":") && Contains("malformed XML"));
}

TEST_CASE("an unknown joint type is an error with file, line and the type") {
  std::string text(kOneMuscleModel);
  text.replace(text.find("<PinJoint name"), 9, "<HingeJoint");
  text.replace(text.find("</PinJoint>"), 11, "</HingeJoint>");
  const std::string path = writeTemporary("unknown_joint", text);
  REQUIRE_THROWS_WITH(convertOsim(path), Contains(path + ":13: <HingeJoint name=\"pin\">") &&
                                             Contains("unsupported joint type HingeJoint"));
  // not even lenient mode can leave out a joint
  REQUIRE_THROWS_AS(convertOsim(path, lenient()), InputError);
}

TEST_CASE("a path point on a missing body is an error with file, line and the frame") {
  std::string text(kOneMuscleModel);
  text.replace(text.find("/bodyset/block</socket_parent_frame><location>0 0 0"), 14, "/bodyset/blok");
  const std::string path = writeTemporary("missing_body", text);
  REQUIRE_THROWS_WITH(convertOsim(path), Contains(path + ":41: <socket_parent_frame>") &&
                                             Contains("\"/bodyset/blok\" is not a body or frame"));
}

TEST_CASE("an unrecognised element is an error, and with --lenient a warning naming it") {
  std::string text(kOneMuscleModel);
  text.replace(text.find("<mass>2</mass>"), 14, "<mass>2</mass><buoyancy>1</buoyancy>");
  const std::string path = writeTemporary("unknown_element", text);
  REQUIRE_THROWS_WITH(convertOsim(path), Contains(path + ":7: <buoyancy>") && Contains("unrecognised"));
  ConversionReport report;
  CHECK_NOTHROW(convertOsim(path, lenient(), &report));
  REQUIRE(report.warnings.size() == 1);
  CHECK_THAT(report.warnings[0], Contains(":7: <buoyancy>"));
}

TEST_CASE("a coupler with two independent coordinates is an error, a lenient warning") {
  std::string text(kOneMuscleModel);
  text.replace(text.find("<ForceSet>"), 10,
               "<ConstraintSet><objects><CoordinateCouplerConstraint name=\"k\">"
               "<coupled_coordinates_function><LinearFunction><coefficients>1 0</coefficients></LinearFunction>"
               "</coupled_coordinates_function><independent_coordinate_names>angle angle</independent_coordinate_names>"
               "<dependent_coordinate_name>angle</dependent_coordinate_name></CoordinateCouplerConstraint>"
               "</objects></ConstraintSet><ForceSet>");
  const std::string path = writeTemporary("coupler", text);
  REQUIRE_THROWS_WITH(convertOsim(path), Contains("<CoordinateCouplerConstraint name=\"k\">") &&
                                             Contains("2 independent coordinates"));
  ConversionReport report;
  const ModelData data = convertOsim(path, lenient(), &report);
  CHECK(data.couplers.empty());
  CHECK(report.warnings.size() == 1);
}

}  // namespace
}  // namespace myospace

namespace myospace {
namespace {

const Actuator& actuatorNamed(const ModelData& d, const std::string& name) {
  for (const Actuator& a : d.actuators)
    if (a.name == name) return a;
  FAIL("no actuator " << name);
  return d.actuators.front();
}

}  // namespace

TEST_CASE("the shared models' actuators convert with OpenSim's parameters") {
  MYO_REQUIRE_SHARED("models/opensim/Rajagopal2016/Rajagopal2016.osim");
  {  // Rajagopal2016: 17 CoordinateActuators, strictly
    const ModelData d = convertOsim(opensimModel("Rajagopal2016/Rajagopal2016.osim"));
    CHECK(d.actuators.size() == 17);  // opensim 4.6: 97 actuators, 80 muscles
    for (const Actuator& a : d.actuators) CHECK(a.kind == ActuatorKind::Coordinate);
    const Actuator& lumbar = actuatorNamed(d, "lumbar_ext");
    CHECK(lumbar.coordinate == "lumbar_extension");
    CHECK(lumbar.optimal_force == 10);
    CHECK(lumbar.min_control == -std::numeric_limits<double>::infinity());
    CHECK(lumbar.max_control == std::numeric_limits<double>::infinity());
  }
  {  // DoublePendulum: Torq1, Torq2 on q1, q2, optimal_force 1
    const ModelData d = convertOsim(opensimModel("DoublePendulum/double_pendulum.osim"));
    REQUIRE(d.actuators.size() == 2);
    CHECK(actuatorNamed(d, "Torq2").coordinate == "q2");
    CHECK(actuatorNamed(d, "Torq2").optimal_force == 1);
  }
  {  // subject01_metabolics_path_actuator: strictly, with its probe
    ConversionReport report;
    const ModelData d = convertOsim(opensimModel("Gait10dof18musc/subject01_metabolics_path_actuator.osim"), {}, &report);
    CHECK(report.warnings.empty());
    CHECK(d.probes.size() == 1);
    const Actuator& a = actuatorNamed(d, "PlantarFlexAssist");
    CHECK(a.kind == ActuatorKind::Path);
    CHECK(a.optimal_force == 10);
    REQUIRE(a.path.points.size() == 2);
    CHECK(a.path.points[0].body == "tibia_r");
    CHECK(a.path.points[1].location.isApprox(Vec3(0, 0.0318395, -0.00544352), 1e-15));
    CHECK_NOTHROW(Model(d));
  }
  {  // subject01_metabolics_path_spring: the spring with its conditional point
    ConversionReport report;
    const ModelData d = convertOsim(opensimModel("Gait10dof18musc/subject01_metabolics_path_spring.osim"), {}, &report);
    CHECK(report.warnings.empty());
    const Actuator& a = actuatorNamed(d, "BiarticularSpringDamper");
    CHECK(a.kind == ActuatorKind::PathSpring);
    CHECK(a.resting_length == 0.4);
    CHECK(a.stiffness == 10000);
    CHECK(a.dissipation == 0.01);
    REQUIRE(a.path.points.size() == 3);
    CHECK(a.path.points[1].kind == PathPointKind::Via);
    CHECK(a.path.points[1].coordinate == "knee_angle_r");
    CHECK_NOTHROW(Model(d));
  }
}

TEST_CASE("forces under <Model><components> (OpenSim 4, Moco) are read; a disabled muscle is kept") {
  MYO_REQUIRE_SHARED("models/opensim/Pendulum/double_pendulum.osim");
  // what OpenSim 4.6 writes after Model::addComponent of an actuator and a muscle with
  // appliesForce false (generate: Model.addComponent, printToXML)
  std::string text = test::readFile(opensimModel("Pendulum/double_pendulum.osim"));
  const size_t model = text.find('>', text.find("<Model name=")) + 1;
  text.insert(model, R"(
		<components>
			<CoordinateActuator name="extra_motor">
				<coordinate>q1</coordinate>
				<optimal_force>4</optimal_force>
			</CoordinateActuator>
			<Thelen2003Muscle name="comp_muscle">
				<appliesForce>false</appliesForce>
				<GeometryPath name="path">
					<PathPointSet>
						<objects>
							<PathPoint name="a">
								<socket_parent_frame>/ground</socket_parent_frame>
								<location>0.1 1 0</location>
							</PathPoint>
							<PathPoint name="b">
								<socket_parent_frame>/bodyset/rod1</socket_parent_frame>
								<location>0 0.2 0</location>
							</PathPoint>
						</objects>
					</PathPointSet>
				</GeometryPath>
				<max_isometric_force>100</max_isometric_force>
			</Thelen2003Muscle>
		</components>)");
  ConversionReport report;
  const ModelData d = convertOsim(writeTemporary("components", text), {}, &report);  // strict
  CHECK(d.actuators.size() == 3);
  CHECK(actuatorNamed(d, "extra_motor").optimal_force == 4);
  REQUIRE(d.muscles.size() == 1);
  CHECK(d.muscles[0].name == "comp_muscle");
  CHECK_FALSE(d.muscles[0].applies_force);
  bool noted = false;
  for (const std::string& n : report.notes) noted = noted || n.find("appliesForce = false") != std::string::npos;
  CHECK(noted);
  // isDisabled = true (files before 4.0) means the same
  std::string old = text;
  old.replace(old.find("<appliesForce>false</appliesForce>"), 34, "<isDisabled>true</isDisabled>");
  CHECK_FALSE(convertOsim(writeTemporary("components_old", old)).muscles[0].applies_force);
}

}  // namespace myospace
