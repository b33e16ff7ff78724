// Operational-space quantities (Eq 20-27) and strict priorities, checked against their
// defining identities and against the skeleton's forward dynamics.

#include "control/operational_space.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "control/control_test_models.h"

namespace myospace {
namespace {

// Identities that hold exactly in exact arithmetic, evaluated through one Cholesky of
// A (condition < 1e4 for these chains) and an eigendecomposition: ~1e4 * 1e-16 times
// the magnitudes involved, so 1e-10 relative leaves a margin of 1e2.
constexpr double kIdentityTolerance = 1e-10;
// Forward dynamics goes through Simbody's O(n) articulated-body algorithm rather than
// our Cholesky: a different roundoff path of the same size.
constexpr double kDynamicsTolerance = 1e-9;

double maxAbs(const MatrixX& m) { return m.cwiseAbs().maxCoeff(); }

VectorX randomVector(int n, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VectorX v(n);
  for (int i = 0; i < n; ++i) v(i) = scale * unit(rng);
  return v;
}

// u_dot under torque, then the level's task acceleration J u_dot + Jdot u.
VectorX taskAcceleration(const Skeleton& skeleton, const TaskLevel& level, const VectorX& torque) {
  VectorX udot;
  skeleton.calcAccelerations(torque, {}, udot);
  return level.kin.J * udot + level.kin.bias;
}

}  // namespace

TEST_CASE("J-bar is a dynamically consistent generalized inverse and N^T annihilates J^T") {
  Skeleton skeleton(test::buildControlPlanarChain(4));
  TaskStack stack;
  stack.addTask(StationTask::fromStation(skeleton, "tip", {0, 1}));
  OperationalSpace os(stack, skeleton);
  std::mt19937 rng(20);
  for (int trial = 0; trial < 20; ++trial) {
    test::setRandomState(skeleton, rng);
    os.update(skeleton);
    const TaskLevel& level = os.getLevel(0);
    const MatrixX& J = level.kin.J;
    const MatrixX I2 = MatrixX::Identity(2, 2);
    CHECK(maxAbs(J * level.Jbar - I2) <= kIdentityTolerance);
    CHECK(maxAbs(os.getNullspaceProjectorTranspose() * J.transpose()) <=
          kIdentityTolerance * maxAbs(J));
    // the definitions with an explicit inverse, as an independent computation (Eq 20-24)
    const MatrixX Ainv = os.getMassMatrix().inverse();
    const MatrixX Lambda = (J * Ainv * J.transpose()).inverse();
    const MatrixX Jbar = Ainv * J.transpose() * Lambda;
    const VectorX mu = Jbar.transpose() * os.getCoriolis() - Lambda * level.kin.bias;
    const VectorX p = Jbar.transpose() * os.getGravity();
    const MatrixX NT = MatrixX::Identity(4, 4) - J.transpose() * Jbar.transpose();
    CHECK(maxAbs(level.Lambda - Lambda) <= kIdentityTolerance * maxAbs(Lambda));
    CHECK(maxAbs(level.Jbar - Jbar) <= kIdentityTolerance * maxAbs(Jbar));
    CHECK(maxAbs(level.mu - mu) <= kIdentityTolerance * (1 + maxAbs(mu)));
    CHECK(maxAbs(level.p - p) <= kIdentityTolerance * maxAbs(p));
    CHECK(maxAbs(os.getNullspaceProjectorTranspose() - NT) <= kIdentityTolerance);
    CHECK(level.rank == 2);
    CHECK_FALSE(level.isSingular());
  }
}

TEST_CASE("posture torques through N^T never accelerate the task (J A^-1 N^T Gamma_p = 0)") {
  Skeleton skeleton(test::buildControlPlanarChain(3));
  TaskStack stack;
  stack.addTask(StationTask::fromStation(skeleton, "tip", {0}));
  OperationalSpace os(stack, skeleton);
  std::mt19937 rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    test::setRandomState(skeleton, rng);
    os.update(skeleton);
    const VectorX posture = randomVector(3, rng, 50.0);  // N m
    VectorX projected, Ainv_projected;
    os.projectPostureTorque(posture, projected);
    os.solveMassMatrix(projected, Ainv_projected);
    const double task_effect = (os.getLevel(0).kin.J * Ainv_projected).norm();
    // relative to what the unprojected torque would do to the task
    VectorX Ainv_posture;
    os.solveMassMatrix(posture, Ainv_posture);
    CHECK(task_effect <= kIdentityTolerance * (os.getLevel(0).kin.J * Ainv_posture).norm() + 1e-12);
  }
}

TEST_CASE("the task torque gives the commanded task acceleration under forward dynamics") {
  for (int model = 0; model < 2; ++model) {
    Skeleton skeleton(model == 0 ? test::buildControlPlanarChain(3) : test::buildControlSpatialArm());
    TaskStack stack;
    if (model == 0) {
      stack.addTask(StationTask::fromStation(skeleton, "tip", {0, 1}));
    } else {
      stack.addTask(StationTask::fromStation(skeleton, "hand_tip", {0, 1, 2}));
      stack.addTask(std::make_shared<CenterOfMassTask>("com", std::vector<int>{1}));
    }
    OperationalSpace os(stack, skeleton);
    std::mt19937 rng(22 + model);
    for (int trial = 0; trial < 20; ++trial) {
      test::setRandomState(skeleton, rng);
      os.update(skeleton);
      const int m = os.getLevel(0).dimension;
      const std::vector<VectorX> desired = {randomVector(m, rng, 5.0)};
      std::vector<VectorX> forces;
      VectorX torque, posture;
      os.calcTaskTorque(desired, forces, torque);
      os.projectPostureTorque(randomVector(skeleton.nu(), rng, 20.0), posture);
      // f = Lambda a* + mu + p (Eq 31) for the single level
      const TaskLevel& level = os.getLevel(0);
      CHECK(maxAbs(forces[0] - (level.Lambda * desired[0] + level.mu + level.p)) <=
            kIdentityTolerance * maxAbs(forces[0]));
      const VectorX xddot = taskAcceleration(skeleton, level, torque + posture);
      CHECK(maxAbs(xddot - desired[0]) <= kDynamicsTolerance * (1 + maxAbs(desired[0])));
    }
  }
}

namespace {

// The 4-link planar chain with its tip pinned to the ground where it is at the default
// pose (a point constraint: three equations of which the z one is redundant for pins
// about z, so S = G A^-1 G^T is singular), at states on the loop.
Model buildPinnedChain() {
  ModelData d = test::buildControlPlanarChain(4).data();
  Skeleton open(Model(d), {});
  const int tip_body = open.model().findBodyIndex("link4");
  const Vec3 tip_local = open.model().stations()[open.model().findStationIndex("tip")].location;
  const Vec3 tip_ground = open.calcStationPosition(tip_body, tip_local);
  PointConstraint pin;
  pin.name = "tip_pin";
  pin.body1 = "link4";
  pin.point1 = tip_local;
  pin.body2 = "ground";
  pin.point2 = tip_ground;
  d.points.push_back(pin);
  return Model(d);
}

void setRandomLoopState(Skeleton& skeleton, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VectorX q = skeleton.defaultQ(), u(skeleton.nu());
  for (int i = 0; i < q.size(); ++i) q(i) += 0.15 * unit(rng);
  for (int i = 0; i < u.size(); ++i) u(i) = unit(rng);
  skeleton.setState(q, u);
  skeleton.project(1e-13);
}

}  // namespace

TEST_CASE("with a closed loop the task torque gives the commanded acceleration on the constrained plant") {
  // Simbody's constrained forward dynamics (its own constraint-force solve) is the
  // independent computation; the formulas are P in place of A^-1 (operational_space.h)
  Skeleton skeleton(buildPinnedChain());
  REQUIRE(skeleton.numConstraintEquations() == 3);
  TaskStack stack;
  stack.addTask(StationTask::fromStation(skeleton, "mid", {0}), 0);
  stack.addTask(std::make_shared<CoordinateTask>("q3", skeleton, skeleton.model().findCoordinateIndex("q3")), 1);
  OperationalSpace os(stack, skeleton);
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    setRandomLoopState(skeleton, rng);
    REQUIRE(skeleton.calcConstraintErrors().cwiseAbs().maxCoeff() < 1e-10);
    os.update(skeleton);
    CHECK(os.getNumConstraintEquations() == 3);
    CHECK(os.getConstraintRank() == 2);  // the z equation is redundant
    const std::vector<VectorX> desired = {randomVector(1, rng, 5.0), randomVector(1, rng, 5.0)};
    std::vector<VectorX> forces;
    VectorX torque, posture;
    os.calcTaskTorque(desired, forces, torque);
    os.projectPostureTorque(randomVector(skeleton.nu(), rng, 20.0), posture);
    for (int k = 0; k < 2; ++k) {
      const VectorX xddot = taskAcceleration(skeleton, os.getLevel(k), torque + posture);
      CHECK(maxAbs(xddot - desired[k]) <= kDynamicsTolerance * (1 + maxAbs(desired[k])));
    }
    // torques in range(G^T) are carried by the constraint: the accelerations do not change
    VectorX udot, udot_loaded;
    skeleton.calcAccelerations(torque, {}, udot);
    const VectorX carried = os.getConstraintJacobian().transpose() * randomVector(3, rng, 50.0);
    skeleton.calcAccelerations(torque + carried, {}, udot_loaded);
    CHECK(maxAbs(udot_loaded - udot) <= kDynamicsTolerance * (1 + maxAbs(udot)));
    // P is symmetric and P G^T = 0
    VectorX x, y;
    const VectorX v = randomVector(skeleton.nu(), rng, 1.0), w = randomVector(skeleton.nu(), rng, 1.0);
    os.applyConstrainedInverse(v, x);
    os.applyConstrainedInverse(w, y);
    CHECK(std::abs(w.dot(x) - v.dot(y)) <= kIdentityTolerance * (1 + std::abs(w.dot(x))));
    VectorX z;
    os.applyConstrainedInverse(os.getConstraintJacobian().transpose() * VectorX::Ones(3), z);
    CHECK(maxAbs(z) <= kIdentityTolerance * maxAbs(os.getConstraintJacobian()));
  }
}

TEST_CASE("a lower-priority task never changes a higher one's acceleration") {
  // 5-link planar chain: level 0 the tip (x, y), level 1 the first link's end (x) and
  // the third joint angle: 4 task rows on 5 dofs, not in conflict at generic states
  Skeleton skeleton(test::buildControlPlanarChain(5));
  TaskStack stack;
  stack.addTask(StationTask::fromStation(skeleton, "tip", {0, 1}), 0);
  stack.addTask(StationTask::fromStation(skeleton, "mid", {0}), 3);
  stack.addTask(std::make_shared<CoordinateTask>("q3", skeleton, 2), 3);
  OperationalSpace os(stack, skeleton);
  REQUIRE(os.getNumLevels() == 2);
  std::mt19937 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    test::setRandomState(skeleton, rng);
    os.update(skeleton);
    std::vector<VectorX> desired = {randomVector(2, rng, 5.0), randomVector(2, rng, 5.0)};
    std::vector<VectorX> forces;
    VectorX torque, posture;
    os.calcTaskTorque(desired, forces, torque);
    os.projectPostureTorque(randomVector(5, rng, 20.0), posture);
    const VectorX high = taskAcceleration(skeleton, os.getLevel(0), torque + posture);
    const VectorX low = taskAcceleration(skeleton, os.getLevel(1), torque + posture);
    CHECK(maxAbs(high - desired[0]) <= kDynamicsTolerance * 10);
    CHECK(maxAbs(low - desired[1]) <= kDynamicsTolerance * 10);  // not in conflict: met too
    // another lower-level command: the higher level's acceleration is unchanged
    desired[1] = randomVector(2, rng, 50.0);
    os.calcTaskTorque(desired, forces, torque);
    const VectorX high2 = taskAcceleration(skeleton, os.getLevel(0), torque + posture);
    CHECK(maxAbs(high2 - high) <= kDynamicsTolerance * 10);
    CHECK(os.getLevel(1).rank == 2);
  }
}

TEST_CASE("a lower task in conflict with a higher one is reported singular and harms nothing") {
  // level 1 repeats level 0's x: J_{1|prec} = 0
  Skeleton skeleton(test::buildControlPlanarChain(3));
  TaskStack stack;
  stack.addTask(StationTask::fromStation(skeleton, "tip", {0, 1}), 0);
  stack.addTask(StationTask::fromStation(skeleton, "tip", {0}), 1);
  OperationalSpace os(stack, skeleton);
  std::mt19937 rng(24);
  test::setRandomState(skeleton, rng);
  os.update(skeleton);
  CHECK(os.getLevel(1).rank == 0);
  CHECK(os.getLevel(1).isSingular());
  std::vector<VectorX> desired = {randomVector(2, rng, 5.0), randomVector(1, rng, 5.0)};
  std::vector<VectorX> forces;
  VectorX torque;
  os.calcTaskTorque(desired, forces, torque);
  CHECK(torque.allFinite());
  CHECK(maxAbs(taskAcceleration(skeleton, os.getLevel(0), torque) - desired[0]) <=
        kDynamicsTolerance * 10);
}

TEST_CASE("a task at a kinematic singularity keeps an exact null space and finite torques") {
  // straight chain along x: the tip cannot move along x, J A^-1 J^T has rank 1
  Skeleton skeleton(test::buildControlPlanarChain(3));
  skeleton.setState(VectorX::Zero(3), (VectorX(3) << 0.3, -0.2, 0.1).finished());
  TaskStack stack;
  stack.addTask(StationTask::fromStation(skeleton, "tip", {0, 1}));
  OperationalSpace os(stack, skeleton);
  os.update(skeleton);
  const TaskLevel& level = os.getLevel(0);
  CHECK(level.rank == 1);
  CHECK(level.isSingular());
  CHECK(level.condition_number > 1e10);
  CHECK(level.Lambda.allFinite());
  CHECK(level.Jbar.allFinite());
  std::mt19937 rng(25);
  VectorX projected, Ainv_projected;
  os.projectPostureTorque(randomVector(3, rng, 20.0), projected);
  os.solveMassMatrix(projected, Ainv_projected);
  CHECK(maxAbs(level.kin.J * Ainv_projected) <= kIdentityTolerance * 20);
  // the reachable direction (y) still gets its acceleration
  std::vector<VectorX> forces;
  VectorX torque;
  os.calcTaskTorque({(VectorX(2) << 0.0, 2.0).finished()}, forces, torque);
  const VectorX xddot = taskAcceleration(skeleton, level, torque);
  CHECK(xddot(1) == Approx(2.0).epsilon(kDynamicsTolerance));
}

TEST_CASE("orientation errors are rotation vectors in ground and invert compose") {
  Skeleton skeleton(test::buildControlSpatialArm());
  const OrientationTask task("hand", skeleton, 3);
  std::mt19937 rng(26);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorX x = randomVector(3, rng, 1.5), delta = randomVector(3, rng, 1.0);
    const VectorX y = task.compose(x, delta);
    VectorX e(3);
    task.calcError(y, x, e);
    CHECK(maxAbs(e - delta) <= 1e-12);
    // R(y) = exp(delta) R(x)
    CHECK(maxAbs(rotationFromVector(y) - rotationFromVector(delta) * rotationFromVector(x)) <= 1e-12);
  }
}

TEST_CASE("an orientation task's angular acceleration follows the command") {
  Skeleton skeleton(test::buildControlSpatialArm());
  TaskStack stack;
  stack.addTask(std::make_shared<OrientationTask>("hand", skeleton, 3));
  OperationalSpace os(stack, skeleton);
  std::mt19937 rng(27);
  for (int trial = 0; trial < 10; ++trial) {
    test::setRandomState(skeleton, rng);
    os.update(skeleton);
    const std::vector<VectorX> desired = {randomVector(3, rng, 5.0)};
    std::vector<VectorX> forces;
    VectorX torque;
    os.calcTaskTorque(desired, forces, torque);
    CHECK(maxAbs(taskAcceleration(skeleton, os.getLevel(0), torque) - desired[0]) <=
          kDynamicsTolerance * 10);
    // the task velocity is the body's angular velocity
    CHECK(maxAbs(os.getLevel(0).kin.xdot - os.getLevel(0).kin.J * skeleton.u()) <= 1e-12);
  }
}

TEST_CASE("task definitions reject bad axes, bodies and coordinates") {
  Skeleton skeleton(test::buildControlSpatialArm());
  CHECK_THROWS_AS(StationTask("s", skeleton, 1, Vec3::Zero(), {0, 0}), InputError);
  CHECK_THROWS_AS(StationTask("s", skeleton, 1, Vec3::Zero(), {3}), InputError);
  CHECK_THROWS_AS(StationTask("s", skeleton, 9, Vec3::Zero()), InputError);
  CHECK_THROWS_AS(StationTask::fromStation(skeleton, "nowhere"), InputError);
  CHECK_THROWS_AS(CenterOfMassTask("c", {}), InputError);
  // the shoulder's rotations are a quaternion: no scalar coordinate task
  CHECK_THROWS_AS(CoordinateTask("c", skeleton, 0), InputError);
  CHECK_NOTHROW(CoordinateTask("c", skeleton, 3));
}

}  // namespace myospace
