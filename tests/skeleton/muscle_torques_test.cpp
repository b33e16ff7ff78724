// Tests of the muscle torques Gamma = -L^T f_T (Eq 3), the torque-activation gain
// K_Gamma = -L^T K_f (Eq 15), passive torques (Eq 17) and the torque bounds of Eq 32.

#include <cmath>
#include <string>
#include <vector>

#include "support/allocation_counter.h"
#include "validate/arm26_model.h"
#include "skeleton/muscle_path.h"
#include "skeleton/muscle_torques.h"
#include "skeleton/path_test_models.h"
#include "skeleton/skeleton.h"
#include "support/test_support.h"

namespace myospace {
namespace {

const std::string kReferenceDir = "data/published/opensim46_reference_outputs/";
constexpr double kDegree = kPi / 180.0;
// Sums of a few products of O(1e3) N and O(0.1) m terms: rounding ~1e-13 N m.
constexpr double kTorqueRoundingTolerance = 1e-10;  // N m

// The tension `f` of every muscle applied as point forces at its active points, located
// independently by the Skeleton: F_j = f (e_j - e_{j-1}) pulls each point towards its
// neighbours. Straight paths of fixed and via points only (muscles with zero tension are
// skipped).
std::vector<PointForce> tensionPointForces(const Skeleton& skeleton, const MusclePaths& paths,
                                           const VectorX& tension) {
  const Model& model = skeleton.model();
  std::vector<PointForce> forces;
  for (int m = 0; m < paths.numMuscles(); ++m) {
    if (tension[m] == 0) continue;
    const Muscle& muscle = model.muscles()[m];
    const int n = paths.getNumActivePoints(m);
    std::vector<int> bodies;
    std::vector<Vec3> local, ground;
    for (int k = 0; k < n; ++k) {
      const PathPoint& p = muscle.path.points[paths.getActivePointIndex(m, k)];
      REQUIRE(p.kind != PathPointKind::Moving);
      bodies.push_back(model.findBodyIndex(p.body));
      local.push_back(p.location);
      ground.push_back(skeleton.calcStationPosition(bodies.back(), p.location));
    }
    for (int k = 0; k < n; ++k) {
      Vec3 direction = Vec3::Zero();
      if (k + 1 < n) direction += (ground[k + 1] - ground[k]).normalized();
      if (k > 0) direction -= (ground[k] - ground[k - 1]).normalized();
      forces.push_back({bodies[k], local[k], tension[m] * direction});
    }
  }
  return forces;
}

Model loadArm26() {
  return validate::buildArm26NoWrapModel(test::sharedPath(kReferenceDir + "arm26_bodies_joints.csv"),
                                     test::sharedPath(kReferenceDir + "arm26_muscles_and_paths.csv"),
                                     validate::Arm26JointStyle::Custom);
}

TEST_CASE("Muscle torques equal the generalized forces of the tensions applied along the paths") {
  MYO_REQUIRE_SHARED(kReferenceDir + "arm26_muscles_and_paths.csv");
  const Model model = loadArm26();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  VectorX tension(paths.numMuscles());
  for (int m = 0; m < tension.size(); ++m) tension[m] = 50.0 + 37.0 * m;
  const int shoulder = skeleton.coordinateQIndex(model.findCoordinateIndex("r_shoulder_elev"));
  const int elbow = skeleton.coordinateQIndex(model.findCoordinateIndex("r_elbow_flex"));
  for (double shoulder_deg : {0.0, 45.0, 90.0}) {
    for (double elbow_deg : {5.0, 60.0, 125.0}) {
      VectorX q = skeleton.defaultQ();
      q[shoulder] = shoulder_deg * kDegree;
      q[elbow] = elbow_deg * kDegree;
      skeleton.setState(q, VectorX::Zero(skeleton.nu()));
      paths.updatePositions();
      VectorX torques, virtual_work;
      calcMuscleTorques(paths.getMuscleJacobian(), tension, torques);
      skeleton.calcGeneralizedForces(tensionPointForces(skeleton, paths, tension), virtual_work);
      INFO("shoulder " << shoulder_deg << " deg, elbow " << elbow_deg << " deg");
      CHECK((torques - virtual_work).norm() < kTorqueRoundingTolerance);
      CHECK(torques.norm() > 1.0);
    }
  }
}

TEST_CASE("Muscle torques equal the virtual work of the tensions through ball, slider and custom joints") {
  // the rig's straight muscles without moving points
  const Model model = test::buildPathRigModel();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  skeleton.setState(skeleton.defaultQ(), VectorX::Zero(skeleton.nu()));
  paths.updatePositions();
  VectorX tension = VectorX::Zero(paths.numMuscles());
  tension[model.findMuscleIndex("straight2")] = 120.0;
  tension[model.findMuscleIndex("via")] = 80.0;
  tension[model.findMuscleIndex("branch")] = 200.0;
  VectorX torques, virtual_work;
  calcMuscleTorques(paths.getMuscleJacobian(), tension, torques);
  skeleton.calcGeneralizedForces(tensionPointForces(skeleton, paths, tension), virtual_work);
  CHECK((torques - virtual_work).norm() < kTorqueRoundingTolerance);
  CHECK(torques.norm() > 1.0);
}

TEST_CASE("Biceps tension flexes the elbow and triceps tension extends it (arm26, elbow 90 degrees)") {
  MYO_REQUIRE_SHARED(kReferenceDir + "arm26_muscles_and_paths.csv");
  const Model model = loadArm26();
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  VectorX q = skeleton.defaultQ();
  q[skeleton.coordinateQIndex(model.findCoordinateIndex("r_elbow_flex"))] = 90 * kDegree;
  skeleton.setState(q, VectorX::Zero(skeleton.nu()));
  paths.updatePositions();
  const int elbow_u = skeleton.coordinateUIndex(model.findCoordinateIndex("r_elbow_flex"));
  // 100 N times SOURCE.txt's moment arms (5 decimals: 0.5e-5 m * 100 N)
  constexpr double kKeyTorqueTolerance = 0.5e-3;  // N m
  for (const auto& [name, moment_arm] : {std::pair<const char*, double>{"BIClong", 0.04875},
                                         {"BRA", 0.02269}, {"TRIlat", -0.01619}}) {
    VectorX tension = VectorX::Zero(paths.numMuscles());
    tension[model.findMuscleIndex(name)] = 100.0;
    VectorX torques;
    calcMuscleTorques(paths.getMuscleJacobian(), tension, torques);
    INFO(name);
    CHECK(torques[elbow_u] == Approx(100.0 * moment_arm).margin(kKeyTorqueTolerance));
  }
}

// A fixed, non-trivial muscle Jacobian (r = 4 muscles, nu = 3), m/rad.
MatrixX sampleJacobian() {
  MatrixX L(4, 3);
  L << -0.03, 0.01, 0.0,  //
      0.02, -0.04, 0.005,  //
      0.0, 0.015, -0.02,   //
      -0.01, 0.0, 0.03;
  return L;
}

TEST_CASE("K_Gamma = -L^T K_f and Gamma_P = -L^T f_P by hand") {
  MatrixX L(2, 2);
  L << 0.05, -0.02,  //
      -0.03, 0.0;
  const VectorX gains = (VectorX(2) << 1000.0, 500.0).finished();
  MatrixX K;
  calcTorqueActivationGain(L, gains, K);
  REQUIRE(K.rows() == 2);
  REQUIRE(K.cols() == 2);
  CHECK(K(0, 0) == Approx(-50.0));
  CHECK(K(0, 1) == Approx(15.0));
  CHECK(K(1, 0) == Approx(20.0));
  CHECK(K(1, 1) == 0.0);
  const VectorX passive = (VectorX(2) << 10.0, 20.0).finished();
  VectorX gamma_p;
  calcPassiveTorques(L, passive, gamma_p);
  CHECK(gamma_p[0] == Approx(-0.5 + 0.6));
  CHECK(gamma_p[1] == Approx(0.2));
}

TEST_CASE("Gamma_P + K_Gamma a equals the torques of the stiff-tendon forces f_P + K_f a (Eq 13, 16)") {
  const MatrixX L = sampleJacobian();
  const VectorX passive = (VectorX(4) << 12.0, 0.0, 35.0, 4.0).finished();
  const VectorX gains = (VectorX(4) << 800.0, 450.0, 1200.0, 300.0).finished();
  const VectorX a = (VectorX(4) << 0.2, 0.9, 0.05, 0.6).finished();
  MatrixX K;
  VectorX gamma_p, total;
  calcTorqueActivationGain(L, gains, K);
  calcPassiveTorques(L, passive, gamma_p);
  calcMuscleTorques(L, passive + gains.cwiseProduct(a), total);
  CHECK((gamma_p + K * a - total).norm() < kTorqueRoundingTolerance);
}

TEST_CASE("Torque bounds by hand for two muscles on one coordinate") {
  MatrixX K(1, 2);
  K << 2.0, -3.0;
  const VectorX gamma_p = VectorX::Constant(1, 0.5);
  const VectorX a_min = (VectorX(2) << 0.1, 0.2).finished();
  MuscleTorqueBounds bounds;
  calcMuscleTorqueBounds(K, gamma_p, a_min, bounds);
  // upper: flexor fully on (2), extensor at a_min (-0.6); lower: flexor at a_min (0.2), extensor on (-3)
  CHECK(bounds.upper[0] == Approx(0.5 + 2.0 - 0.6));
  CHECK(bounds.lower[0] == Approx(0.5 + 0.2 - 3.0));
}

TEST_CASE("Torque bounds are the extremes of Gamma_P + K_Gamma a over every corner of the activation box") {
  const MatrixX L = sampleJacobian();
  const VectorX gains = (VectorX(4) << 800.0, 450.0, 1200.0, 300.0).finished();
  const VectorX a_min = (VectorX(4) << 0.01, 0.02, 0.0, 0.05).finished();
  const VectorX gamma_p = (VectorX(3) << 0.3, -0.2, 0.1).finished();
  MatrixX K;
  calcTorqueActivationGain(L, gains, K);
  MuscleTorqueBounds bounds;
  calcMuscleTorqueBounds(K, gamma_p, a_min, bounds);
  // brute force: Gamma is linear in a, so its extremes over the box are at corners
  VectorX lowest = VectorX::Constant(3, 1e300), highest = VectorX::Constant(3, -1e300);
  for (int corner = 0; corner < 16; ++corner) {
    VectorX a(4);
    for (int i = 0; i < 4; ++i) a[i] = (corner >> i) & 1 ? 1.0 : a_min[i];
    const VectorX gamma = gamma_p + K * a;
    lowest = lowest.cwiseMin(gamma);
    highest = highest.cwiseMax(gamma);
  }
  CHECK((bounds.lower - lowest).norm() < kTorqueRoundingTolerance);
  CHECK((bounds.upper - highest).norm() < kTorqueRoundingTolerance);
  CHECK((bounds.upper - bounds.lower).minCoeff() > 1.0);
}

TEST_CASE("The torque functions allocate nothing once their outputs are sized") {
  const MatrixX L = sampleJacobian();
  const VectorX forces = (VectorX(4) << 100.0, 200.0, 50.0, 10.0).finished();
  const VectorX a_min = VectorX::Constant(4, 0.01);
  VectorX torques(3), passive(3);
  MatrixX K(3, 4);
  MuscleTorqueBounds bounds{VectorX(3), VectorX(3)};
  const std::size_t before = test::allocationCount();
  calcMuscleTorques(L, forces, torques);
  calcPassiveTorques(L, forces, passive);
  calcTorqueActivationGain(L, forces, K);
  calcMuscleTorqueBounds(K, passive, a_min, bounds);
  CHECK(test::allocationCount() - before == 0);
}

}  // namespace
}  // namespace myospace
