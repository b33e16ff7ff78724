// Tests of muscle paths: path geometry (polyline, Catmull-Rom), lengths and moment arms
// against OpenSim 4.6 (arm26 without wrapping), the analytic muscle Jacobian against
// finite differences, l_dot = L u, crossing, and allocation-free updates.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "support/allocation_counter.h"
#include "validate/arm26_model.h"
#include "skeleton/muscle_path.h"
#include "skeleton/path_test_models.h"
#include "skeleton/skeleton.h"
#include "support/test_support.h"

namespace myospace {
namespace {

using validate::Arm26JointStyle;

const std::string kReferenceDir = "data/published/opensim46_reference_outputs/";
constexpr double kDegree = kPi / 180.0;

// The brief's acceptance bound against OpenSim (the table has 9 decimals, 1e-9 m).
constexpr double kOpenSimTolerance = 1e-6;  // m
// SOURCE.txt quotes its key numbers to 5 decimals.
constexpr double kKeyNumberTolerance = 0.5e-5;  // m
// Rounding of lengths of ~1 m summed from a few terms.
constexpr double kRoundingTolerance = 1e-13;  // m
// Central differences with step h = 1e-5 (rad or m): truncation h^2/6 |l'''| <= 2e-11 for
// |l'''| <= 1 m/rad^3 (links of 0.2-0.3 m), rounding eps |l| / h ~ 1e-11.
constexpr double kFiniteDifferenceStep = 1e-5;
constexpr double kFiniteDifferenceTolerance = 1e-8;  // m/rad

struct Arm26 {
  Model model;
  int shoulder, elbow;
};

Arm26 loadArm26(Arm26JointStyle style) {
  Model model = validate::buildArm26NoWrapModel(test::sharedPath(kReferenceDir + "arm26_bodies_joints.csv"),
                                            test::sharedPath(kReferenceDir + "arm26_muscles_and_paths.csv"),
                                            style);
  const int shoulder = model.findCoordinateIndex("r_shoulder_elev");
  const int elbow = model.findCoordinateIndex("r_elbow_flex");
  return {model, shoulder, elbow};
}

void setArm(Skeleton& skeleton, const Arm26& arm, double shoulder, double elbow) {
  VectorX q = skeleton.defaultQ();
  q[skeleton.coordinateQIndex(arm.shoulder)] = shoulder;
  q[skeleton.coordinateQIndex(arm.elbow)] = elbow;
  skeleton.setState(q, VectorX::Zero(skeleton.nu()));
}

// Lengths at q (quaternions normalised by projection).
VectorX lengthsAt(Skeleton& skeleton, MusclePaths& paths, const VectorX& q) {
  skeleton.setState(q, VectorX::Zero(skeleton.nu()));
  skeleton.project(1e-14);
  paths.updatePositions();
  return paths.getLengths();
}

// Thread CPU time, us: timings that a loaded machine (other builds) distorts less.
double cpuMicroseconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

// ---- path geometry -------------------------------------------------------------------

TEST_CASE("The polyline length is the sum of its segments and its gradient is e_{j-1} - e_j") {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 4, 0)};
  std::vector<Vec3> g(3);
  const double length = calcPolylineLength(p.data(), 3, g.data());
  CHECK(length == Approx(7.0).margin(kRoundingTolerance));
  CHECK((g[0] - Vec3(-1, 0, 0)).norm() < kRoundingTolerance);
  CHECK((g[1] - Vec3(1, -1, 0)).norm() < kRoundingTolerance);
  CHECK((g[2] - Vec3(0, 1, 0)).norm() < kRoundingTolerance);
}

TEST_CASE("A two-point Catmull-Rom spline is the straight segment") {
  const std::vector<Vec3> p = {Vec3(0.1, -0.2, 0.3), Vec3(-0.05, 0.15, 0.2)};
  std::vector<Vec3> g(2);
  const double length = calcCatmullRomLength(p, g);
  const Vec3 e = (p[1] - p[0]).normalized();
  CHECK(length == Approx((p[1] - p[0]).norm()).margin(kRoundingTolerance));
  CHECK((g[0] + e).norm() < 1e-13);
  CHECK((g[1] - e).norm() < 1e-13);
  // reflected ghost ends give uniform speed: the parameter midpoint is the midpoint
  CHECK((calcCatmullRomPoint(p.data(), 2, 0, 0.5) - 0.5 * (p[0] + p[1])).norm() < kRoundingTolerance);
}

TEST_CASE("The Catmull-Rom spline passes through every point with the tangents of its definition") {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(0.1, -0.05, 0.02), Vec3(0.15, -0.15, 0.0),
                               Vec3(0.12, -0.3, -0.03), Vec3(0.2, -0.35, 0.01)};
  const int n = static_cast<int>(p.size());
  // one-sided differences with step 1e-6 in t: error ~ 1e-6 |C''| <= 1e-6 m
  constexpr double dt = 1e-6, kTangentTolerance = 2e-6;
  for (int k = 0; k + 1 < n; ++k) {
    INFO("segment " << k);
    CHECK((calcCatmullRomPoint(p.data(), n, k, 0.0) - p[k]).norm() < kRoundingTolerance);
    CHECK((calcCatmullRomPoint(p.data(), n, k, 1.0) - p[k + 1]).norm() < kRoundingTolerance);
    const Vec3 start_tangent = (calcCatmullRomPoint(p.data(), n, k, dt) - p[k]) / dt;
    const Vec3 end_tangent = (p[k + 1] - calcCatmullRomPoint(p.data(), n, k, 1.0 - dt)) / dt;
    // interior tangents (P_{k+1} - P_{k-1}) / 2; end tangents the end chords (reflection)
    const Vec3 expected_start = k == 0 ? Vec3(p[1] - p[0]) : Vec3(0.5 * (p[k + 1] - p[k - 1]));
    const Vec3 expected_end = k + 2 == n ? Vec3(p[n - 1] - p[n - 2]) : Vec3(0.5 * (p[k + 2] - p[k]));
    CHECK((start_tangent - expected_start).norm() < kTangentTolerance);
    CHECK((end_tangent - expected_end).norm() < kTangentTolerance);
  }
}

// Length by Richardson-extrapolated chord sums of the spline's own points: an
// independent reference (uses only point evaluation). Chord sums have an error
// expansion in even powers of 1/N; two levels leave O(N^-4) ~ 1e-16 relative.
double chordReferenceLength(const std::vector<Vec3>& p) {
  const int n = static_cast<int>(p.size());
  auto chords = [&](int per_segment) {
    double sum = 0;
    for (int k = 0; k + 1 < n; ++k) {
      Vec3 previous = p[k];
      for (int s = 1; s <= per_segment; ++s) {
        const Vec3 next = calcCatmullRomPoint(p.data(), n, k, static_cast<double>(s) / per_segment);
        sum += (next - previous).norm();
        previous = next;
      }
    }
    return sum;
  };
  const double coarse = chords(2048), fine = chords(4096);
  return (4.0 * fine - coarse) / 3.0;
}

TEST_CASE("The Catmull-Rom length quadrature is accurate to 1e-9 relative on muscle-like paths") {
  // the brief's accuracy target; the reference itself is good to ~1e-13
  constexpr double kQuadratureRelativeTolerance = 1e-9;
  const std::map<std::string, std::vector<Vec3>> paths = {
      {"right-angle bend over a via point",
       {Vec3(0, 0, 0), Vec3(0.0, -0.2, 0.0), Vec3(0.2, -0.2, 0.0), Vec3(0.25, -0.22, 0.01)}},
      {"three-dimensional winding path",
       {Vec3(0, 0, 0), Vec3(0.05, -0.05, 0.02), Vec3(0.06, -0.12, -0.03), Vec3(0.0, -0.2, -0.05),
        Vec3(-0.04, -0.25, 0.0), Vec3(-0.02, -0.32, 0.04)}},
      {"115 degree bend with chords 1:3",
       {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1 + 0.3 * std::cos(2.0), 0.3 * std::sin(2.0), 0.0),
        Vec3(0.1 + 0.3 * std::cos(2.0) + 0.1 * std::cos(2.5), 0.3 * std::sin(2.0) + 0.1 * std::sin(2.5), 0.0)}},
      {"arm26 BIClong points (ground frame, elbow straight)",
       {Vec3(-0.039235, 0.00347, 0.14795), Vec3(-0.028945, 0.01391, 0.15639),
        Vec3(-0.017545 + 0.02131, -0.007 + 0.01793, 0.17 + 0.01028),
        Vec3(-0.017545 + 0.02378, -0.007 - 0.00511, 0.17 + 0.01201),
        Vec3(-0.017545 + 0.01345, -0.007 - 0.02827, 0.17 + 0.00136),
        Vec3(-0.017545 + 0.01068, -0.007 - 0.07736, 0.17 - 0.00165)}},
  };
  for (const auto& [name, p] : paths) {
    INFO(name);
    std::vector<Vec3> g(p.size());
    const double length = calcCatmullRomLength(p, g);
    const double reference = chordReferenceLength(p);
    CHECK(std::fabs(length - reference) / reference < kQuadratureRelativeTolerance);
  }
}

TEST_CASE("The Catmull-Rom length gradient equals central differences of the length") {
  // step 1e-6 m on points ~5 cm apart: truncation h^2/6 |l'''| ~ 1e-12 * 400 / 6, rounding
  // eps * 0.3 m / h ~ 6e-11: both far below 1e-8
  constexpr double h = 1e-6, kGradientTolerance = 1e-8;
  std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(0.04, -0.05, 0.02), Vec3(0.06, -0.12, -0.03),
                         Vec3(0.0, -0.2, -0.05), Vec3(-0.03, -0.24, 0.0)};
  std::vector<Vec3> g(p.size()), scratch(p.size());
  calcCatmullRomLength(p, g);
  for (size_t j = 0; j < p.size(); ++j) {
    for (int a = 0; a < 3; ++a) {
      std::vector<Vec3> plus = p, minus = p;
      plus[j][a] += h;
      minus[j][a] -= h;
      const double fd = (calcCatmullRomLength(plus, scratch) - calcCatmullRomLength(minus, scratch)) / (2 * h);
      INFO("point " << j << " axis " << a);
      CHECK(g[j][a] == Approx(fd).margin(kGradientTolerance));
    }
  }
}

// ---- arm26 against OpenSim -------------------------------------------------------------

TEST_CASE("arm26 without wrapping: lengths and moment arms match OpenSim 4.6 at every tabulated posture") {
  MYO_REQUIRE_SHARED(kReferenceDir + "opensim46_arm26_nowrap_moment_arms.csv");
  const std::vector<validate::Arm26Reference> reference =
      validate::readArm26Reference(test::sharedPath(kReferenceDir + "opensim46_arm26_nowrap_moment_arms.csv"));
  REQUIRE(reference.size() == 252);
  for (Arm26JointStyle style : {Arm26JointStyle::Custom, Arm26JointStyle::RotatedPin}) {
    const Arm26 arm = loadArm26(style);
    Skeleton skeleton(arm.model);
    MusclePaths paths(skeleton);
    double worst_length = 0, worst_elbow = 0, worst_shoulder = 0;
    for (const validate::Arm26Reference& row : reference) {
      setArm(skeleton, arm, row.shoulder_deg * kDegree, row.elbow_deg * kDegree);
      paths.updatePositions();
      const int m = arm.model.findMuscleIndex(row.muscle);
      REQUIRE(m >= 0);
      worst_length = std::max(worst_length, std::fabs(paths.getLengths()[m] - row.length));
      worst_elbow = std::max(worst_elbow, std::fabs(paths.getMomentArm(m, arm.elbow) - row.moment_arm_elbow));
      worst_shoulder =
          std::max(worst_shoulder, std::fabs(paths.getMomentArm(m, arm.shoulder) - row.moment_arm_shoulder));
    }
    INFO((style == Arm26JointStyle::Custom ? "custom joints" : "rotated pin joints")
         << ": worst length error " << worst_length << " m, elbow moment arm " << worst_elbow
         << " m, shoulder moment arm " << worst_shoulder << " m");
    CHECK(worst_length < kOpenSimTolerance);
    CHECK(worst_elbow < kOpenSimTolerance);
    CHECK(worst_shoulder < kOpenSimTolerance);
  }
}

TEST_CASE("arm26 without wrapping reproduces SOURCE.txt's key moment arms at elbow 90 degrees") {
  MYO_REQUIRE_SHARED(kReferenceDir + "arm26_muscles_and_paths.csv");
  const Arm26 arm = loadArm26(Arm26JointStyle::Custom);
  Skeleton skeleton(arm.model);
  MusclePaths paths(skeleton);
  setArm(skeleton, arm, 0.0, 90 * kDegree);
  paths.updatePositions();
  const std::map<std::string, double> expected = {{"BIClong", 0.04875}, {"BICshort", 0.04875},
                                                  {"BRA", 0.02269},     {"TRIlong", -0.01619},
                                                  {"TRIlat", -0.01619}, {"TRImed", -0.01619}};
  for (const auto& [name, moment_arm] : expected) {
    INFO(name);
    CHECK(paths.getMomentArm(arm.model.findMuscleIndex(name), arm.elbow) ==
          Approx(moment_arm).margin(kKeyNumberTolerance));
  }
}

TEST_CASE("arm26: the elbow is crossed by all six muscles, the shoulder only by those from the scapula") {
  MYO_REQUIRE_SHARED(kReferenceDir + "arm26_muscles_and_paths.csv");
  const Arm26 arm = loadArm26(Arm26JointStyle::Custom);
  Skeleton skeleton(arm.model);
  MusclePaths paths(skeleton);
  CHECK(paths.findMusclesCrossing(arm.elbow).size() == 6);
  std::vector<std::string> shoulder;
  for (int m : paths.findMusclesCrossing(arm.shoulder)) shoulder.push_back(arm.model.muscles()[m].name);
  CHECK(shoulder == std::vector<std::string>{"TRIlong", "BIClong", "BICshort"});
  // a muscle that does not cross a coordinate has exactly zero moment arm about it
  setArm(skeleton, arm, 0.7, 1.1);
  paths.updatePositions();
  for (const char* name : {"TRIlat", "TRImed", "BRA"})
    CHECK(paths.getMomentArm(arm.model.findMuscleIndex(name), arm.shoulder) == 0.0);
}

TEST_CASE("calcMomentArmSweep reproduces OpenSim's elbow table at shoulder 0 and restores the state") {
  MYO_REQUIRE_SHARED(kReferenceDir + "opensim46_arm26_nowrap_moment_arms.csv");
  const std::vector<validate::Arm26Reference> reference =
      validate::readArm26Reference(test::sharedPath(kReferenceDir + "opensim46_arm26_nowrap_moment_arms.csv"));
  const Arm26 arm = loadArm26(Arm26JointStyle::Custom);
  Skeleton skeleton(arm.model);
  MusclePaths paths(skeleton);
  setArm(skeleton, arm, 0.3, 0.4);
  const VectorX q_before = skeleton.q();

  std::vector<double> elbow_values;
  for (int deg = 0; deg <= 130; deg += 10) elbow_values.push_back(deg * kDegree);
  VectorX base = skeleton.defaultQ();
  base[skeleton.coordinateQIndex(arm.shoulder)] = 0.0;
  const MomentArmSweep sweep = calcMomentArmSweep(skeleton, paths, arm.elbow, base, elbow_values);
  REQUIRE(sweep.muscles.size() == 6);
  REQUIRE(sweep.lengths.rows() == 14);
  int compared = 0;
  for (const validate::Arm26Reference& row : reference) {
    if (row.shoulder_deg != 0.0) continue;
    const int v = static_cast<int>(std::lround(row.elbow_deg / 10));
    const int column = static_cast<int>(
        std::find(sweep.muscles.begin(), sweep.muscles.end(), arm.model.findMuscleIndex(row.muscle)) -
        sweep.muscles.begin());
    CHECK(sweep.lengths(v, column) == Approx(row.length).margin(kOpenSimTolerance));
    CHECK(sweep.moment_arms(v, column) == Approx(row.moment_arm_elbow).margin(kOpenSimTolerance));
    ++compared;
  }
  CHECK(compared == 84);
  CHECK((skeleton.q() - q_before).norm() == 0.0);
}

// ---- the muscle Jacobian on a rig with every joint and point kind ------------------------

TEST_CASE("The muscle Jacobian equals central differences of l along every generalized speed") {
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const VectorX q0 = skeleton.defaultQ();
  skeleton.setState(q0, VectorX::Zero(skeleton.nu()));
  paths.updatePositions();
  const MatrixX L = paths.getMuscleJacobian();
  // the default state has every via point active
  CHECK(paths.getNumActivePoints(model.findMuscleIndex("via")) == 4);
  CHECK(paths.getNumActivePoints(model.findMuscleIndex("spline")) == 5);

  // moving along q(t) = q0 + t qdot(u = e_c) changes l at the rate L(:, c)
  for (int c = 0; c < skeleton.nu(); ++c) {
    VectorX u = VectorX::Zero(skeleton.nu());
    u[c] = 1.0;
    skeleton.setState(q0, u);
    VectorX qdot;
    skeleton.calcQDot(qdot);
    const double h = kFiniteDifferenceStep;
    const VectorX plus = lengthsAt(skeleton, paths, q0 + h * qdot);
    const VectorX minus = lengthsAt(skeleton, paths, q0 - h * qdot);
    const VectorX fd = (plus - minus) / (2 * h);
    for (int m = 0; m < paths.numMuscles(); ++m) {
      INFO("muscle " << model.muscles()[m].name << ", u column " << c);
      CHECK(L(m, c) == Approx(fd[m]).margin(kFiniteDifferenceTolerance));
    }
  }
  // the rig is not degenerate: every muscle has some moment arm
  for (int m = 0; m < paths.numMuscles(); ++m) CHECK(L.row(m).norm() > 1e-3);
}

TEST_CASE("On a 30-link chain the muscle Jacobian equals central differences of l") {
  // one probe body serves all 30 columns; 87 muscles of one to three joints
  const Model model = test::buildChainModel(30);
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const VectorX q0 = skeleton.defaultQ();
  skeleton.setState(q0, VectorX::Zero(skeleton.nu()));
  paths.updatePositions();
  CHECK(paths.getJacobianProbeBodies().size() == 1);
  const MatrixX L = paths.getMuscleJacobian();
  double worst = 0;
  for (int c = 0; c < skeleton.nu(); ++c) {
    VectorX plus = q0, minus = q0;
    plus[c] += kFiniteDifferenceStep;
    minus[c] -= kFiniteDifferenceStep;
    const VectorX fd = (lengthsAt(skeleton, paths, plus) - lengthsAt(skeleton, paths, minus)) / (2 * kFiniteDifferenceStep);
    worst = std::max(worst, (L.col(c) - fd).cwiseAbs().maxCoeff());
  }
  INFO("worst |L - finite difference| = " << worst << " m/rad");
  CHECK(worst < kFiniteDifferenceTolerance);
  // a muscle's row is non-zero only on the joints it crosses
  const int two5 = model.findMuscleIndex("two5");  // link4 -> link5 -> link6: joints 5 and 6
  for (int c = 0; c < skeleton.nu(); ++c) {
    INFO("column " << c);
    CHECK((L(two5, c) != 0.0) == (c == 5 || c == 6));
  }
}

TEST_CASE("A coordinate that moves every body of a path alike has exactly zero moment arm") {
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  skeleton.setState(skeleton.defaultQ(), VectorX::Zero(skeleton.nu()));
  paths.updatePositions();
  const int branch = model.findMuscleIndex("branch");
  const int q1 = model.findCoordinateIndex("q1");
  CHECK_FALSE(paths.crosses(branch, q1));
  CHECK(paths.getMomentArm(branch, q1) == 0.0);
  // and finite differences agree that l does not change
  const VectorX q0 = skeleton.defaultQ();
  VectorX plus = q0, minus = q0;
  plus[skeleton.coordinateQIndex(q1)] += 0.1;
  minus[skeleton.coordinateQIndex(q1)] -= 0.1;
  CHECK(lengthsAt(skeleton, paths, plus)[branch] ==
        Approx(lengthsAt(skeleton, paths, minus)[branch]).margin(kRoundingTolerance));
  // crossing includes coordinates that drive moving points and via points
  CHECK(paths.crosses(model.findMuscleIndex("moving"), model.findCoordinateIndex("s3")));
  CHECK(paths.crosses(model.findMuscleIndex("spline"), q1));
  CHECK(paths.crosses(model.findMuscleIndex("spline_moving"), model.findCoordinateIndex("k5")));
  CHECK_FALSE(paths.crosses(model.findMuscleIndex("straight2"), model.findCoordinateIndex("s3")));
}

// The polyline through a muscle's points, located independently with calcStationPosition.
double independentPolylineLength(const Skeleton& skeleton, const Muscle& muscle, const std::vector<int>& points,
                                 const std::vector<Vec3>& locations) {
  const Model& model = skeleton.model();
  double length = 0;
  Vec3 previous = Vec3::Zero();
  for (size_t k = 0; k < points.size(); ++k) {
    const PathPoint& p = muscle.path.points[points[k]];
    const Vec3 x = skeleton.calcStationPosition(model.findBodyIndex(p.body), locations[k]);
    if (k > 0) length += (x - previous).norm();
    previous = x;
  }
  return length;
}

TEST_CASE("A via point is on the path exactly while its coordinate is inside its range") {
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const int via = model.findMuscleIndex("via");
  const Muscle& muscle = model.muscles()[via];
  const int q2a = skeleton.coordinateQIndex(model.findCoordinateIndex("q2a"));
  std::vector<Vec3> all_locations, ends_locations;
  for (const PathPoint& p : muscle.path.points) all_locations.push_back(p.location);
  ends_locations = {all_locations[0], all_locations[2], all_locations[3]};
  for (double value : {-0.5, 0.3, 0.8, 0.81, -0.51, 1.5}) {
    VectorX q = skeleton.defaultQ();
    q[q2a] = value;
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    paths.updatePositions();
    const bool active = value >= -0.5 && value <= 0.8;
    INFO("q2a = " << value);
    CHECK(paths.getNumActivePoints(via) == (active ? 4 : 3));
    const double expected = active ? independentPolylineLength(skeleton, muscle, {0, 1, 2, 3}, all_locations)
                                   : independentPolylineLength(skeleton, muscle, {0, 2, 3}, ends_locations);
    CHECK(paths.getLengths()[via] == Approx(expected).margin(kRoundingTolerance));
  }
}

TEST_CASE("A moving point is where its functions put it in its body") {
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  skeleton.setState(skeleton.defaultQ(), VectorX::Zero(skeleton.nu()));
  paths.updatePositions();
  const int m = model.findMuscleIndex("moving");
  const PathPoint& p = model.muscles()[m].path.points[1];
  const double q1 = skeleton.coordinateValue(model.findCoordinateIndex("q1"));
  const double s3 = skeleton.coordinateValue(model.findCoordinateIndex("s3"));
  const Vec3 local(p.moving_function[0].calcValue(q1), p.location.y(), p.moving_function[2].calcValue(s3));
  const Vec3 expected = skeleton.calcStationPosition(model.findBodyIndex(p.body), local);
  CHECK(paths.getActivePointIndex(m, 1) == 1);
  CHECK((paths.getActivePoint(m, 1) - expected).norm() < kRoundingTolerance);
}

TEST_CASE("The lengthening speed is L u and the rate of change of l along the motion") {
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const VectorX q0 = skeleton.defaultQ();
  VectorX u(skeleton.nu());
  for (int i = 0; i < u.size(); ++i) u[i] = 0.3 * std::sin(1.7 * i + 0.4) + (i % 2 ? 0.2 : -0.1);
  skeleton.setState(q0, u);
  paths.update();
  const VectorX speeds = paths.getLengtheningSpeeds();
  CHECK((speeds - paths.getMuscleJacobian() * u).norm() < kRoundingTolerance);
  VectorX qdot;
  skeleton.calcQDot(qdot);
  const double h = kFiniteDifferenceStep;
  const VectorX fd = (lengthsAt(skeleton, paths, q0 + h * qdot) - lengthsAt(skeleton, paths, q0 - h * qdot)) / (2 * h);
  for (int m = 0; m < paths.numMuscles(); ++m) {
    INFO("muscle " << model.muscles()[m].name);
    CHECK(speeds[m] == Approx(fd[m]).margin(kFiniteDifferenceTolerance));
  }
  // setSpeeds keeps q: updateSpeeds alone gives the new L u
  skeleton.setState(q0, u);
  paths.updatePositions();
  const VectorX u2 = -2.0 * u;
  skeleton.setSpeeds(u2);
  paths.updateSpeeds();
  CHECK((paths.getLengtheningSpeeds() + 2.0 * speeds).norm() < kRoundingTolerance);
}

TEST_CASE("A moment-arm sweep of a ball joint's rotation is an input error naming the coordinate") {
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const int b4x = model.findCoordinateIndex("b4x");
  REQUIRE_THROWS_AS(calcMomentArmSweep(skeleton, paths, b4x, skeleton.defaultQ(), {0.0, 0.1}), InputError);
  REQUIRE_THROWS_WITH(calcMomentArmSweep(skeleton, paths, b4x, skeleton.defaultQ(), {0.0, 0.1}),
                      Catch::Contains("<coordinate name=\"b4x\">") && Catch::Contains("scalar"));
}

// ---- allocation and speed --------------------------------------------------------------

TEST_CASE("Updating lengths, Jacobian and speeds allocates nothing beyond the Skeleton queries it makes") {
  // Simbody allocates inside realize() and its Jacobian operators; MusclePaths itself
  // must add nothing: the allocations of update() are exactly those of the same Skeleton
  // queries made directly at a fresh state
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  VectorX q = skeleton.defaultQ();
  const VectorX u = VectorX::Constant(skeleton.nu(), 0.1);
  skeleton.setState(q, u);
  paths.update();  // warm-up: Simbody sizes its caches on first use
  MatrixX scratch(3, skeleton.nu());

  q[0] += 0.01;
  skeleton.setState(q, u);
  const std::size_t queries_start = test::allocationCount();
  skeleton.bodyPose(1);  // realizes Position
  for (int body : paths.getJacobianProbeBodies()) {
    skeleton.calcBodyAngularJacobian(body, scratch);
    skeleton.calcStationJacobian(body, Vec3::Zero(), scratch);
  }
  const std::size_t skeleton_allocations = test::allocationCount() - queries_start;

  q[0] += 0.01;
  skeleton.setState(q, u);
  const std::size_t update_start = test::allocationCount();
  paths.update();
  const std::size_t update_allocations = test::allocationCount() - update_start;
  CHECK(update_allocations == skeleton_allocations);

  const std::size_t speeds_start = test::allocationCount();
  paths.updateSpeeds();
  CHECK(test::allocationCount() - speeds_start == 0);
}

// A 30-link chain with 87 muscles (29 straight, 28 straight with a via point, 27
// Catmull-Rom over 4 points): where update() spends its time, in thread CPU time (the
// brief's target is about 1 us per muscle). Hidden: run  test_muscle_path "[.benchmark]".
TEST_CASE("Timing of muscle path updates on a 30-link chain", "[.benchmark]") {
  const Model model = test::buildChainModel(30);
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  VectorX q = skeleton.defaultQ();
  const VectorX u = VectorX::Constant(skeleton.nu(), 0.1);
  MatrixX scratch(3, skeleton.nu());
  constexpr int kRepeats = 2000;
  double realize = 0, probes = 0, update = 0, sink = 0;
  for (int r = 0; r < kRepeats; ++r) {
    q[r % q.size()] += 1e-4;
    skeleton.setState(q, u);
    const double t0 = cpuMicroseconds();
    sink += skeleton.bodyPose(1).p_GB[0];  // realizes Position
    const double t1 = cpuMicroseconds();
    for (int body : paths.getJacobianProbeBodies()) {
      skeleton.calcBodyAngularJacobian(body, scratch);
      skeleton.calcStationJacobian(body, Vec3::Zero(), scratch);
    }
    const double t2 = cpuMicroseconds();
    paths.update();
    const double t3 = cpuMicroseconds();
    realize += t1 - t0;
    probes += t2 - t1;
    update += t3 - t2;
    sink += paths.getLengths()[0];
  }
  realize /= kRepeats;
  probes /= kRepeats;
  update /= kRepeats;
  std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(0.04, -0.05, 0.02), Vec3(0.06, -0.12, -0.03), Vec3(0.0, -0.2, -0.05)};
  std::vector<Vec3> g(4);
  constexpr int kCalls = 100000;
  const double s0 = cpuMicroseconds();
  for (int r = 0; r < kCalls; ++r) {
    p[1][0] += 1e-12;
    sink += calcCatmullRomLength(p.data(), 4, g.data());
  }
  const double s1 = cpuMicroseconds();
  for (int r = 0; r < kCalls; ++r) {
    p[1][0] += 1e-12;
    sink += calcPolylineLength(p.data(), 4, g.data());
  }
  const double s2 = cpuMicroseconds();
  std::printf("30-link chain, %d muscles, %zu Jacobian probe(s): realize Position %.2f us; update() %.2f us "
              "of which probe Jacobians %.2f us; the rest %.3f us per muscle\n"
              "4-point path: Catmull-Rom %.3f us, polyline %.3f us (checksum %g)\n",
              paths.numMuscles(), paths.getJacobianProbeBodies().size(), realize, update, probes,
              (update - probes) / paths.numMuscles(), (s1 - s0) / kCalls, (s2 - s1) / kCalls, sink);
  CHECK(update > 0);
}

}  // namespace
}  // namespace myospace
