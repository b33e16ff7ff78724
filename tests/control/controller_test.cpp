// TaskController (Eq 36-39): closed-loop task dynamics on an exact model, muscle mode,
// and the servo's trajectories.

#include "control/controller.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "control/control_test_models.h"
#include "control/synthetic_muscles.h"

namespace myospace {
namespace {

// Forward dynamics (Simbody's articulated-body algorithm) against our Cholesky-based
// operational-space quantities: two roundoff paths through matrices of condition
// < 1e4: 1e-9 relative to the accelerations involved.
constexpr double kDynamicsTolerance = 1e-9;

double maxAbs(const VectorX& v) { return v.cwiseAbs().maxCoeff(); }

// Minimum-jerk profile written out independently of task_servo.cpp: position, velocity
// and acceleration factors at time t of a move over [t0, t1].
void minimumJerk(double t, double t0, double t1, double& s, double& s_dot, double& s_ddot) {
  const double D = t1 - t0, x = (t - t0) / D;
  s = 10 * std::pow(x, 3) - 15 * std::pow(x, 4) + 6 * std::pow(x, 5);
  s_dot = (30 * x * x - 60 * std::pow(x, 3) + 30 * std::pow(x, 4)) / D;
  s_ddot = (60 * x - 180 * x * x + 120 * std::pow(x, 3)) / (D * D);
}

VectorX taskAcceleration(const Skeleton& skeleton, const TaskLevel& level, const VectorX& torque) {
  VectorX udot;
  skeleton.calcAccelerations(torque, {}, udot);
  return level.kin.J * udot + level.kin.bias;
}

}  // namespace

TEST_CASE("with the controller's torque the task error obeys e'' + K_v e' + K_x e = 0") {
  // planar 4-link chain, tip (x, y) on a minimum-jerk move, joint-centering posture
  Skeleton skeleton(test::buildControlPlanarChain(4));
  TaskControllerOptions options;
  options.posture = {0.3, 3.0};
  TaskController controller(skeleton, options);
  const auto tip = StationTask::fromStation(skeleton, "tip", {0, 1});
  const VectorX start = (VectorX(2) << 0.9, 0.6).finished(), end = (VectorX(2) << 0.4, 1.1).finished();
  const double kx = 100, kv = 20;  // the paper's Fig 7 gains
  controller.addTask(tip, ServoGains::scalar(2, kx, kv),
                     std::make_shared<MinimumJerkMove>(tip, start, end, 0.2, 1.2));
  const JointCenteringPotential centering(skeleton);
  controller.setPosturePotential(centering.asPotential());

  std::mt19937 rng(40);
  for (int trial = 0; trial < 20; ++trial) {
    test::setRandomState(skeleton, rng);
    const double t = 0.25 + 0.9 * trial / 20.0;  // inside the move: feed-forward active
    const ControlOutput& out = controller.compute(t);
    const TaskLevel& level = controller.getOperationalSpace().getLevel(0);
    // what the closed loop must give, from the state and the move (computed here)
    double s, s_dot, s_ddot;
    minimumJerk(t, 0.2, 1.2, s, s_dot, s_ddot);
    const VectorX x_d = start + s * (end - start), xdot_d = s_dot * (end - start),
                  xddot_d = s_ddot * (end - start);
    const VectorX e = level.kin.x - x_d, edot = level.kin.xdot - xdot_d;
    const VectorX expected = xddot_d - kx * e - kv * edot;
    const VectorX xddot = taskAcceleration(skeleton, level, out.torque);
    CHECK(maxAbs(xddot - expected) <= kDynamicsTolerance * maxAbs(expected));
    // e'' + K_v e' + K_x e = 0
    CHECK(maxAbs((xddot - xddot_d) + kv * edot + kx * e) <= kDynamicsTolerance * maxAbs(expected));
    CHECK(out.achieved_torque == out.torque);
    CHECK(out.posture_torque.norm() > 0);
  }
}

TEST_CASE("orientation and centre-of-mass servos at two priorities close their loops") {
  Skeleton skeleton(test::buildControlSpatialArm());
  TaskControllerOptions options;
  options.posture = {0.0, 1.0};
  options.posture_gravity_compensation = true;
  TaskController controller(skeleton, options);
  const auto hand = std::make_shared<OrientationTask>("hand", skeleton, 3);
  const auto com = std::make_shared<CenterOfMassTask>("com", std::vector<int>{0});
  const VectorX target_rotation = (VectorX(3) << 0.3, -0.5, 0.8).finished();
  controller.addTask(hand, ServoGains::criticallyDamped(3, 50.0),
                     std::make_shared<FixedTarget>(target_rotation), 0);
  controller.addTask(com, ServoGains::scalar(1, 30.0, 8.0),
                     std::make_shared<FixedTarget>(VectorX::Constant(1, 0.05)), 1);
  std::mt19937 rng(41);
  for (int trial = 0; trial < 10; ++trial) {
    test::setRandomState(skeleton, rng);
    const ControlOutput& out = controller.compute(0.0);
    const OperationalSpace& os = controller.getOperationalSpace();
    // level 0: w_dot = -K_x log(R R_d^T) - K_v w (Eq 38 for orientation)
    const TaskLevel& top = os.getLevel(0);
    VectorX e(3);
    hand->calcError(top.kin.x, target_rotation, e);
    const VectorX expected_top = -50.0 * e - 2.0 * std::sqrt(50.0) * top.kin.xdot;
    CHECK(maxAbs(taskAcceleration(skeleton, top, out.torque) - expected_top) <=
          kDynamicsTolerance * maxAbs(expected_top));
    // level 1 is not in conflict (3 + 1 rows on 6 dofs): its servo holds too
    const TaskLevel& low = os.getLevel(1);
    const VectorX expected_low = -30.0 * (low.kin.x.array() - 0.05).matrix() - 8.0 * low.kin.xdot;
    CHECK(maxAbs(taskAcceleration(skeleton, low, out.torque) - expected_low) <=
          kDynamicsTolerance * (maxAbs(expected_low) + maxAbs(expected_top)));
    CHECK_FALSE(out.task_singular);
  }
}

TEST_CASE("in muscle mode the activations realise the torque when the muscles are strong enough") {
  Skeleton skeleton(test::buildControlPlanarChain(3));
  test::SyntheticMuscles muscles(3, 18, 1000.0);  // ~3000 N m each way per dof: ample
  TaskControllerOptions options;
  options.mode = ActuationMode::Muscles;
  options.posture = {0.0, 2.0};
  options.posture_gravity_compensation = true;
  TaskController controller(skeleton, options, &muscles);
  const auto tip = StationTask::fromStation(skeleton, "tip", {1});
  controller.addTask(tip, ServoGains::scalar(1, 100.0, 20.0),
                     std::make_shared<FixedTarget>(VectorX::Constant(1, 0.5)));
  std::mt19937 rng(42);
  for (int trial = 0; trial < 10; ++trial) {
    test::setRandomState(skeleton, rng);
    const ControlOutput& out = controller.compute(0.0);
    REQUIRE(out.activations.size() == 18);
    CHECK(out.activation_report.converged);
    CHECK(out.activations.minCoeff() >= 0.01);
    CHECK(out.activations.maxCoeff() <= 1.0);
    CHECK(out.torque_shortfall <= 1e-9 * maxAbs(out.torque));
    // the achieved torque is the muscles' Gamma_P + K_Gamma a, recomputed here
    MatrixX K;
    VectorX passive;
    muscles.calcActivationGains(skeleton, K, passive);
    CHECK(maxAbs(passive + K * out.activations - out.torque) <= 1e-9 * maxAbs(out.torque));
  }
}

TEST_CASE("in muscle mode weak muscles report the torque they fall short by") {
  Skeleton skeleton(test::buildControlPlanarChain(3));
  test::SyntheticMuscles muscles(3, 6, 0.5);  // far too weak to hold the chain up
  TaskControllerOptions options;
  options.mode = ActuationMode::Muscles;
  options.posture_gravity_compensation = true;
  TaskController controller(skeleton, options, &muscles);
  const auto tip = StationTask::fromStation(skeleton, "tip", {1});
  controller.addTask(tip, ServoGains::scalar(1, 100.0, 20.0),
                     std::make_shared<FixedTarget>(VectorX::Constant(1, 0.5)));
  std::mt19937 rng(43);
  test::setRandomState(skeleton, rng);
  const ControlOutput& out = controller.compute(0.0);
  CHECK(out.activation_report.converged);
  CHECK(out.torque_shortfall > 1.0);
  CHECK(out.torque_shortfall == Approx((out.achieved_torque - out.torque).norm()).epsilon(1e-12));
}

TEST_CASE("a minimum-jerk move starts and ends at rest on its end points") {
  Skeleton skeleton(test::buildControlPlanarChain(2));
  const auto tip = StationTask::fromStation(skeleton, "tip", {0, 1});
  const VectorX a = (VectorX(2) << 0.1, 0.2).finished(), b = (VectorX(2) << 0.5, -0.1).finished();
  const MinimumJerkMove move(tip, a, b, 1.0, 3.0);
  VectorX x, v, acc;
  move.evaluate(0.5, x, v, acc);
  CHECK(x == a);
  CHECK(v.isZero());
  move.evaluate(2.0, x, v, acc);  // midpoint: s = 1/2, s' = 15/8 / D, s'' = 0
  CHECK(maxAbs(x - 0.5 * (a + b)) <= 1e-15);
  CHECK(maxAbs(v - (15.0 / 8.0 / 2.0) * (b - a)) <= 1e-15);
  CHECK(maxAbs(acc) <= 1e-15);
  move.evaluate(4.0, x, v, acc);
  CHECK(maxAbs(x - b) <= 1e-15);
  CHECK(v.isZero());
  CHECK(acc.isZero());
  CHECK_THROWS_AS(MinimumJerkMove(tip, a, b, 1.0, 1.0), InputError);
  CHECK_THROWS_AS(TaskServo(tip, ServoGains::scalar(3, 1, 1), std::make_shared<FixedTarget>(a)),
                  InputError);
  CHECK_THROWS_AS(ServoGains::scalar(2, -1.0, 1.0), InputError);
}

TEST_CASE("a minimum-jerk rotation turns about one axis with angular velocity s' D") {
  Skeleton skeleton(test::buildControlSpatialArm());
  const auto hand = std::make_shared<OrientationTask>("hand", skeleton, 3);
  const VectorX r0 = (VectorX(3) << 0.2, 0.1, -0.3).finished(), r1 = (VectorX(3) << -0.4, 0.6, 0.2).finished();
  const MinimumJerkMove move(hand, r0, r1, 0.0, 1.0);
  VectorX x, w, alpha, x2, w2, alpha2;
  const double t = 0.37, h = 1e-6;
  move.evaluate(t, x, w, alpha);
  move.evaluate(t + h, x2, w2, alpha2);
  // R(t + h) R(t)^T ~ exp(w h): the angular velocity in ground
  const Vec3 w_numeric = rotationVectorFromMatrix(rotationFromVector(x2) * rotationFromVector(x).transpose()) / h;
  CHECK(maxAbs(w_numeric - w) <= 1e-5 * maxAbs(w));
  move.evaluate(1.0, x, w, alpha);
  VectorX e(3);
  hand->calcError(x, r1, e);
  CHECK(maxAbs(e) <= 1e-12);
}

TEST_CASE("inertial posture damping is -K_d A u projected into the null space") {
  // no potential, no gravity compensation: Gamma_p = -K_d A u, then N^T (Eq 26), against A
  // and N^T formed here from the controller's own operational space
  Skeleton skeleton(test::buildControlPlanarChain(4));
  TaskControllerOptions options;
  options.posture = {0.0, 3.0};
  options.posture.inertial_damping = true;
  TaskController controller(skeleton, options);
  const auto tip = StationTask::fromStation(skeleton, "tip", {0, 1});
  const VectorX x0 = (VectorX(2) << 0.9, 0.6).finished();
  controller.addTask(tip, ServoGains::scalar(2, 100, 20), std::make_shared<FixedTarget>(x0));
  std::mt19937 rng(41);
  for (int trial = 0; trial < 5; ++trial) {
    test::setRandomState(skeleton, rng);
    const ControlOutput& out = controller.compute(0.0);
    MatrixX A;
    skeleton.calcMassMatrix(A);
    const VectorX expected =
        controller.getOperationalSpace().getNullspaceProjectorTranspose() * (-3.0 * (A * skeleton.u()));
    // one matrix product apart: roundoff of A's entries times |u|
    CHECK(maxAbs(out.posture_torque - expected) <= 1e-12 * (1 + maxAbs(expected)));
  }
}

TEST_CASE("a posture gradient period holds grad U_p between its recomputations") {
  // a potential that counts its evaluations: central differences cost 2 nu per gradient
  Skeleton skeleton(test::buildControlPlanarChain(3));
  TaskControllerOptions options;
  options.posture = {0.3, 3.0};
  options.posture_gradient_period = 0.05;
  TaskController controller(skeleton, options);
  const auto tip = StationTask::fromStation(skeleton, "tip", {0});
  controller.addTask(tip, ServoGains::scalar(1, 100, 20),
                     std::make_shared<FixedTarget>((VectorX(1) << 0.9).finished()));
  const JointCenteringPotential centering(skeleton);
  const PosturePotential inner = centering.asPotential();
  int evaluations = 0;
  controller.setPosturePotential([&](const VectorX& q) {
    ++evaluations;
    return inner(q);
  });
  skeleton.setState(skeleton.defaultQ(), skeleton.defaultU());
  // control updates every 10 ms for 0.1 s: gradients at 0, 0.05 and 0.1 s only
  for (int k = 0; k <= 10; ++k) controller.compute(0.01 * k);
  CHECK(evaluations == 3 * 2 * skeleton.nu());
}

}  // namespace myospace
