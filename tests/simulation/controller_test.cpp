// Closed-loop tests of the scenario's task-level controller (lib/sim/scenario_controller.h
// on lib/control): the exact closed-loop task dynamics in ideal-torque mode, and reaching
// and disturbance rejection with the muscles of the elastic-tendon plant.

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "control/muscle_actuation.h"
#include "control/posture.h"
#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

Trajectory runScenarioFile(const std::string& relative) {
  const Scenario scenario = readScenarioXml(test::repoPath(relative));
  const Model model = readModelXml(scenario.model_file);
  Simulation simulation(model, scenario);
  Trajectory t = simulation.run();
  REQUIRE(t.complete);
  return t;
}

}  // namespace

TEST_CASE("In ideal-torque mode the task error follows e'' + K_v e' + K_x e = 0 exactly", "[controller]") {
  const Model model = readModelXml(test::repoPath("data/models/planar_arm.xml"));
  Scenario s;
  s.end_time = 1.5;
  s.integrator.relative_tolerance = 1e-10;
  s.integrator.absolute_tolerance = 1e-10;
  s.output.rate = 100;
  s.controller.enabled = true;
  s.controller.actuation = ControllerSpec::Actuation::Torques;
  s.controller.rate = 0;  // continuous, inside the right-hand side
  TaskSpec hand;
  hand.name = "hand";
  hand.kind = "station";
  hand.attributes = {{"station", "hand"}, {"axes", "x y"}};
  hand.kx = {100.0};
  hand.kv = {20.0};
  TaskSpec::Goal goal;
  goal.value = {0.172, 0.5399};  // a step of the target at t = 0
  hand.goals.push_back(goal);
  s.controller.tasks.push_back(hand);
  s.controller.posture.potential = PostureSpec::Potential::JointCentering;
  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  const auto x = t.column("hand.x"), y = t.column("hand.y");
  // critically damped (K_x = 100 1/s^2, K_v = 20 1/s, omega = 10 rad/s), starting at rest:
  // e(t) = e0 (1 + omega t) exp(-omega t)
  const double ex0 = x[0] - 0.172, ey0 = y[0] - 0.5399;
  REQUIRE(std::hypot(ex0, ey0) > 0.05);  // a real move
  double worst = 0;
  for (size_t i = 0; i < t.numRows(); ++i) {
    const double time = t.times[i];
    const double shape = (1 + 10 * time) * std::exp(-10 * time);
    worst = std::max(worst, std::hypot(x[i] - (0.172 + ex0 * shape), y[i] - (0.5399 + ey0 * shape)));
  }
  INFO("largest deviation from the analytic response: " << worst << " m");
  // the model is exact; what remains is integration error at rtol 1e-10
  CHECK(worst < 1e-5);
}

TEST_CASE("Reaching with muscles brings the hand within 1 mm of the target", "[controller]") {
  const Trajectory t = runScenarioFile("data/scenarios/reach.xml");
  const double error = t.column("hand.error").back();
  INFO("final hand error " << error << " m");
  CHECK(error < 1e-3);
  CHECK(t.column("hand.target_x").back() == Approx(0.172));
  CHECK(t.column("control.torque_shortfall").back() < 1e-6);  // the muscles can do it
  // the controller moved the hand: it started about 8 cm away
  CHECK(t.column("hand.error").front() == Approx(0.0).margin(1e-12));  // the move starts where the hand is
  const auto x = t.column("hand.x");
  CHECK(std::abs(x.back() - x.front()) > 0.05);
}

TEST_CASE("After a push the hand returns to within 1 mm of its target", "[controller]") {
  const Trajectory t = runScenarioFile("data/scenarios/reach_push.xml");
  const auto error = t.column("hand.error");
  double during = 0;
  for (size_t i = 0; i < t.numRows(); ++i)
    if (t.times[i] > 1.5 && t.times[i] < 2.0) during = std::max(during, error[i]);
  INFO("largest error after the push " << during << " m, final " << error.back() << " m");
  CHECK(during > 0.01);  // the push really knocked the hand off the target
  CHECK(error.back() < 1e-3);
}

namespace {

// The planar arm's self-motion manifold at a hand target: for a shoulder angle q1 the
// wrist lies where the circles |W - E| = L2 (around the elbow E) and |T - W| = L3
// (around the target T) meet; `branch` picks one of the two intersections.
constexpr double kL1 = 0.31, kL2 = 0.27, kL3 = 0.15;  // data/models/generate_planar_arm.py

bool postureOnManifold(double q1, const Vec3& target, int branch, Eigen::Vector3d& q) {
  const Eigen::Vector2d E(kL1 * std::cos(q1), kL1 * std::sin(q1)), T(target.x(), target.y());
  const double d = (T - E).norm();
  if (d > kL2 + kL3 || d < std::abs(kL2 - kL3)) return false;
  const double a = (kL2 * kL2 - kL3 * kL3 + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, kL2 * kL2 - a * a));
  const Eigen::Vector2d along = (T - E) / d, across(-along.y(), along.x());
  const Eigen::Vector2d W = E + a * along + branch * h * across;
  const double phi2 = std::atan2(W.y() - E.y(), W.x() - E.x());
  const double phi3 = std::atan2(T.y() - W.y(), T.x() - W.x());
  auto wrap = [](double angle) { return std::atan2(std::sin(angle), std::cos(angle)); };
  q = Eigen::Vector3d(q1, wrap(phi2 - q1), wrap(phi3 - phi2));
  return true;
}

struct ReachResult {
  Eigen::Vector3d final_q;
  Eigen::Vector3d minimum_q;
  double hand_error = 0;
};

// Reaches the target of reach.xml on `model_file` with posture gains kp, kd, then finds by
// brute force the minimum of the same U_p (Eq 33, stiff-tendon K_Gamma) along the
// self-motion manifold through the final posture.
ReachResult reachAndFindMinimum(const std::string& model_file, double kp, double kd) {
  Scenario s = readScenarioXml(test::repoPath("data/scenarios/reach.xml"));
  s.model_file = test::repoPath("data/models/" + model_file);
  s.end_time = 5.0;
  s.controller.posture.kp = kp;
  s.controller.posture.kd = kd;
  const Model model = readModelXml(s.model_file);
  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  REQUIRE(t.complete);
  ReachResult r;
  r.final_q = Eigen::Vector3d(t.column("shoulder.q").back(), t.column("elbow.q").back(), t.column("wrist.q").back());
  r.hand_error = t.column("hand.error").back();
  // U_p along the manifold, 0.01 deg steps in the shoulder angle within the joint ranges
  Skeleton skeleton(model);
  StiffTendonActuation muscles(skeleton);
  const PosturePotential effort = makeMuscleEffortPotential(skeleton, muscles, MuscleEffortMeasure::MuscleEffort);
  const Vec3 target(0.172, 0.5399, 0);
  Eigen::Vector3d q_branch;
  int branch = 1;
  postureOnManifold(r.final_q[0], target, 1, q_branch);
  if ((q_branch - r.final_q).norm() > 1e-3) branch = -1;
  double best = 1e300;
  for (double q1 = 5 * kPi / 180; q1 <= 175 * kPi / 180; q1 += 0.01 * kPi / 180) {
    Eigen::Vector3d q;
    if (!postureOnManifold(q1, target, branch, q)) continue;
    bool in_range = true;
    for (int j = 0; j < 3; ++j)
      in_range = in_range && q[j] >= model.coordinate(j).range_min && q[j] <= model.coordinate(j).range_max;
    if (!in_range) continue;
    const double u = effort(VectorX(q));
    if (u < best) {
      best = u;
      r.minimum_q = q;
    }
  }
  REQUIRE(best < 1e300);
  return r;
}

}  // namespace

TEST_CASE("The reaching arm settles at the effort minimum of its self-motion manifold, "
          "and the two strength variants settle on opposite sides of the nominal posture",
          "[controller][posture]") {
  // posture gains large enough for the null-space motion to settle within the run: U_p of
  // these arms is O(0.01-0.1), so the paper's K_p = 0.3 moves the posture by well under a
  // degree per second (reach.xml keeps the paper's gains for the task itself)
  const ReachResult nominal = reachAndFindMinimum("planar_arm.xml", 30, 3);
  const ReachResult distal = reachAndFindMinimum("planar_arm_distal_strong.xml", 30, 3);
  const ReachResult proximal = reachAndFindMinimum("planar_arm_proximal_strong.xml", 240, 4);
  const double degree = kPi / 180;
  for (const ReachResult* r : {&nominal, &distal, &proximal}) {
    INFO("final posture " << r->final_q.transpose() / degree << " deg; manifold minimum "
                          << r->minimum_q.transpose() / degree << " deg");
    CHECK(r->hand_error < 1e-3);
    CHECK((r->final_q - r->minimum_q).cwiseAbs().maxCoeff() < 1.0 * degree);
  }
  // Fig 7: stronger distal muscles raise the shoulder, stronger proximal ones lower it
  INFO("shoulder: nominal " << nominal.final_q[0] / degree << ", distal " << distal.final_q[0] / degree
                            << ", proximal " << proximal.final_q[0] / degree << " deg");
  CHECK(distal.final_q[0] - nominal.final_q[0] > 1.0 * degree);
  CHECK(nominal.final_q[0] - proximal.final_q[0] > 1.0 * degree);
}

namespace {

// A complete run of `s` on `model`, with its counters.
Trajectory runComplete(const Model& model, const Scenario& s, RunStatistics& stats) {
  Simulation simulation(model, s);
  Trajectory t = simulation.run();
  REQUIRE(t.complete);
  stats = simulation.statistics();
  return t;
}

// The largest distance between the hands of two runs of the reach at their common rows.
double handDifference(const Trajectory& x, const Trajectory& y) {
  const auto x1 = x.column("hand.actual_x"), y1 = x.column("hand.actual_y");
  const auto x2 = y.column("hand.actual_x"), y2 = y.column("hand.actual_y");
  REQUIRE(x1.size() == x2.size());
  double worst = 0;
  for (size_t i = 0; i < x1.size(); ++i) worst = std::max(worst, std::hypot(x1[i] - x2[i], y1[i] - y2[i]));
  return worst;
}

}  // namespace

TEST_CASE("Restarts that keep their Jacobian reproduce the zero-order-hold reach within 1% of the control period's effect",
          "[controller]") {
  // The 3 s reach at 200 Hz restarts CVODE at each of its 600 control updates. Kept
  // Jacobians (the default) against a new one per restart (reuse_jacobian = false, the old
  // scheme): both integrate the same held-excitation ODE to rtol 1e-5, so they differ by
  // integration error only. The bound is the effect of the control period itself, the same
  // reach at 400 Hz: measured 7.3e-6 m against 1.5e-3 m; 1% of it is a bound with a margin
  // of 2 that still fails if kept Jacobians changed the control (a step-size or state error
  // at the restarts would be of the order of the period's effect).
  const Scenario base = readScenarioXml(test::repoPath("data/scenarios/reach.xml"));
  const Model model = readModelXml(base.model_file);
  auto run = [&](bool reuse, double rate, RunStatistics& stats) {
    Scenario s = base;
    s.integrator.reuse_jacobian = reuse;
    s.controller.rate = rate;
    return runComplete(model, s, stats);
  };
  RunStatistics kept, fresh, faster;
  const Trajectory a = run(true, 200, kept), b = run(false, 200, fresh), c = run(true, 400, faster);
  const double scheme = handDifference(a, b), period = handDifference(a, c);
  INFO("kept vs new Jacobians " << scheme << " m; 200 vs 400 Hz " << period << " m; Jacobians " << kept.jacobian_evaluations
                                << " vs " << fresh.jacobian_evaluations << "; right-hand sides " << kept.rhs_evaluations
                                << " vs " << fresh.rhs_evaluations);
  CHECK(period > 1e-4);  // the control period matters at all (else the bound means nothing)
  CHECK(scheme < 0.01 * period);
  CHECK(fresh.jacobian_evaluations >= 600);  // one per restart
  CHECK(kept.jacobian_evaluations * 10 < fresh.jacobian_evaluations);
  // the kept step (a quarter of the next one) saves CVODE's first-step estimate at each
  // restart: measured 3497 against 4702 right-hand sides outside the Jacobians (74%)
  CHECK(kept.rhs_evaluations * 5 < fresh.rhs_evaluations * 4);
  CHECK(kept.restarts == fresh.restarts);
}

TEST_CASE("The ROS2 integrator reproduces the zero-order-hold reach within a tenth of the control period's effect",
          "[controller][rosenbrock]") {
  // The same held-excitation ODE (reach.xml, 200 Hz) integrated by ROS2 at rtol 1e-6, whose
  // steps go on across the control updates, and by CVODE's BDF at the scenario's 1e-5,
  // restarted at each: they differ by integration error only (measured 1.7e-5 m; ROS2 at 1e-5,
  // of order 2, is 1.2e-4 m away). The bound is a tenth of the control period's own effect (the
  // reach at 400 Hz, 1.5e-3 m): it fails a scheme that changed what the controller sees (a
  // state error at the updates is of the order of the period's effect).
  const Scenario base = readScenarioXml(test::repoPath("data/scenarios/reach.xml"));
  const Model model = readModelXml(base.model_file);
  auto run = [&](const char* method, double rate, RunStatistics& stats) {
    Scenario s = base;
    s.integrator.method = method;
    // ROS2 at a tenth of the tolerance: order 2 needs it for BDF's accuracy at 1e-5
    if (s.integrator.method == "ros2") s.integrator.relative_tolerance = s.integrator.absolute_tolerance = 1e-6;
    s.controller.rate = rate;
    return runComplete(model, s, stats);
  };
  RunStatistics bdf, ros2, faster;
  const Trajectory a = run("bdf", 200, bdf), b = run("ros2", 200, ros2), c = run("bdf", 400, faster);
  const double scheme = handDifference(a, b), period = handDifference(a, c);
  INFO("ROS2 vs BDF " << scheme << " m; 200 vs 400 Hz " << period << " m; ROS2 steps " << ros2.steps << ", Jacobians "
                      << ros2.jacobian_evaluations << ", Newton iterations " << ros2.newton_iterations);
  CHECK(period > 1e-4);
  CHECK(scheme < 0.1 * period);
  CHECK(ros2.newton_iterations == 0);  // linearly implicit: no Newton iteration
  CHECK(ros2.jacobian_evaluations < 600 / 2);  // not one per control update
}

TEST_CASE("A settled start holds the posture from the first instant", "[controller]") {
  // The arm of reach.xml holding its initial hand position (no targets) for 0.3 s. Without
  // settle the muscles start at the scenario's initial activation (a_min: the controller
  // gives no excitations before the run) and the arm sags until they have risen; settled,
  // they start at the activations the controller asks for, which hold the arm.
  Scenario s = readScenarioXml(test::repoPath("data/scenarios/reach.xml"));
  const Model model = readModelXml(s.model_file);
  s.end_time = 0.3;
  for (TaskSpec& t : s.controller.tasks) t.goals.clear();
  auto worstError = [&](bool settle, double& first_activation_gap) {
    Scenario run = s;
    run.controller.settle = settle;
    Simulation simulation(model, run);
    const Trajectory t = simulation.run();
    REQUIRE(t.complete);
    first_activation_gap = 0;
    for (const Muscle& m : model.muscles())
      first_activation_gap = std::max(first_activation_gap, std::abs(t.column(m.name + ".activation").front() -
                                                                     t.column(m.name + ".desired_activation").front()));
    const auto e = t.column("hand.error");
    return *std::max_element(e.begin(), e.end());
  };
  double gap_settled = 0, gap_unsettled = 0;
  const double settled = worstError(true, gap_settled), unsettled = worstError(false, gap_unsettled);
  INFO("worst hand error over 0.3 s: settled " << settled << " m, not settled " << unsettled << " m; activation gaps at t = 0: "
                                              << gap_settled << ", " << gap_unsettled);
  // settled: the start activations are the solve's (three passes converge the incremental
  // model's anchor to roundoff) and the hold stays within 0.1 mm (measured 1.4e-5 m; not
  // settled 3.4e-3 m, so the factor 10 has a margin of 20)
  CHECK(gap_settled < 1e-6);
  CHECK(settled < 1e-4);
  CHECK(unsettled > 10 * settled);
}

TEST_CASE("The incremental muscle-effort gradient equals the generic central differences", "[controller]") {
  // makeMuscleEffortGradient re-evaluates only the muscles crossing the perturbed
  // coordinate; calcPotentialGradient re-evaluates every muscle at every perturbed posture.
  // Same formula, same steps: they agree to roundoff, on a wrapped path (the elbow over its
  // cylinder) and on the planar arm's muscles crossing one to three joints, for Eq 33 and 32.
  for (const char* file : {"data/models/elbow_wrap.xml", "data/models/planar_arm.xml"}) {
    const Model model = readModelXml(test::repoPath(file));
    Skeleton skeleton(model);
    StiffTendonActuation muscles(skeleton);
    VectorX q = skeleton.defaultQ();
    for (int i = 0; i < q.size(); ++i) q[i] += 0.1 * (i + 1);  // away from the defaults
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    for (MuscleEffortMeasure measure : {MuscleEffortMeasure::MuscleEffort, MuscleEffortMeasure::JointStrength}) {
      const PosturePotential potential = makeMuscleEffortPotential(skeleton, muscles, measure);
      const PostureGradient fast = makeMuscleEffortGradient(skeleton, muscles, measure);
      VectorX generic, incremental;
      calcPotentialGradient(potential, skeleton, kPostureGradientStep, generic);
      fast(skeleton, kPostureGradientStep, incremental);
      INFO(file << ": generic " << generic.transpose() << ", incremental " << incremental.transpose());
      REQUIRE(generic.size() == incremental.size());
      // differences of U values that agree to a few ulp, divided by 2h = 2e-5: ~1e-11
      // relative to |U| / h; 1e-9 of the gradient's scale leaves a margin of 100
      CHECK((generic - incremental).cwiseAbs().maxCoeff() <= 1e-9 * (1 + generic.cwiseAbs().maxCoeff()));
      CHECK(generic.cwiseAbs().maxCoeff() > 0);
      // the working state is restored
      CHECK((skeleton.q() - q).cwiseAbs().maxCoeff() == 0);
    }
  }
}

TEST_CASE("Muscle gains from another set of paths at the same state equal those from the own paths", "[controller]") {
  // the scenario controller takes K_Gamma from the plant's paths, evaluated at the state
  // the controller's own workspace is at (calcActivationGainsFromPaths); paths are a
  // function of q and u alone, wrapped ones included: the same numbers, exactly
  for (const char* file : {"data/models/elbow_wrap.xml", "data/models/planar_arm.xml"}) {
    const Model model = readModelXml(test::repoPath(file));
    Skeleton skeleton(model);
    const std::unique_ptr<Skeleton> other = skeleton.newWorkspace();
    StiffTendonActuation muscles(skeleton);
    MusclePaths other_paths(*other);
    VectorX q = skeleton.defaultQ(), u = VectorX::Zero(skeleton.nu());
    for (int i = 0; i < q.size(); ++i) q[i] += 0.1 * (i + 1);
    for (int i = 0; i < u.size(); ++i) u[i] = 0.5 - 0.2 * i;
    other->setState(skeleton.defaultQ(), u);  // another history first
    other_paths.update();
    skeleton.setState(q, u);
    other->setState(q, u);
    other_paths.update();
    MatrixX own_K, other_K;
    VectorX own_passive, other_passive;
    muscles.calcActivationGains(skeleton, own_K, own_passive);
    muscles.calcActivationGainsFromPaths(other_paths, other_K, other_passive);
    INFO(file);
    CHECK(own_K.cwiseAbs().maxCoeff() > 0);
    CHECK((own_K - other_K).cwiseAbs().maxCoeff() == 0);
    CHECK((own_passive - other_passive).cwiseAbs().maxCoeff() == 0);
  }
}
