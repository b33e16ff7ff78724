// Posture potentials (Eq 32, 33, joint centering) and their gradients in u space.

#include "control/posture.h"

#include <catch2/catch.hpp>

#include "control/activation_solver.h"
#include "control/control_test_models.h"
#include "control/synthetic_muscles.h"

namespace myospace {
namespace {

// Central differences at h = 1e-5: truncation h^2 |U'''| / 6 ~ 2e-11 |U'''| and
// roundoff ~ eps |U| / h ~ 2e-11 |U|; for these potentials (|U| and its derivatives
// within a factor 10 of each other on the rad scale) 1e-8 relative has a margin of ~50.
constexpr double kGradientTolerance = 1e-8;
// Richardson reference (H = 1e-2): error ~H^4 |U^(5)| / 30 ~ 3e-10 |U^(5)|, roundoff
// ~eps |U| / H ~ 1e-14 |U|; the muscle potentials' derivatives stay within 100x of the
// gradient: 1e-6 relative.
constexpr double kRichardsonTolerance = 1e-6;

double maxAbs(const VectorX& v) { return v.cwiseAbs().maxCoeff(); }

// An independent derivative: fourth-order Richardson extrapolation of central
// differences at H = 1e-2 and H / 2 along scalar coordinates (error ~H^4 = 1e-8 of U's
// fifth derivative).
VectorX richardsonGradient(const PosturePotential& U, const VectorX& q0) {
  const double H = 1e-2;
  VectorX g(q0.size());
  for (int i = 0; i < q0.size(); ++i) {
    auto central = [&](double h) {
      VectorX qp = q0, qm = q0;
      qp(i) += h;
      qm(i) -= h;
      return (U(qp) - U(qm)) / (2 * h);
    };
    g(i) = (4 * central(H / 2) - central(H)) / 3;
  }
  return g;
}

}  // namespace

TEST_CASE("the central-difference gradient of potential energy is the gravity load g") {
  // g = dV/dq in u space (Eq 1's gravity term), also through a ball joint's quaternion
  for (int model = 0; model < 2; ++model) {
    Skeleton skeleton(model == 0 ? test::buildControlPlanarChain(4) : test::buildControlSpatialArm());
    const PosturePotential energy = [&skeleton](const VectorX& q) {
      skeleton.setState(q, VectorX::Zero(skeleton.nu()));
      return skeleton.calcEnergy();  // potential energy only, at zero speed
    };
    std::mt19937 rng(30 + model);
    for (int trial = 0; trial < 10; ++trial) {
      test::setRandomState(skeleton, rng);
      const VectorX q = skeleton.q(), u = skeleton.u();
      VectorX gradient, g;
      calcPotentialGradient(energy, skeleton, kPostureGradientStep, gradient);
      // the state is restored
      CHECK(skeleton.q() == q);
      CHECK(skeleton.u() == u);
      skeleton.calcGravity(g);
      CHECK(maxAbs(gradient - g) <= kGradientTolerance * maxAbs(g));
    }
  }
}

TEST_CASE("joint centering has the analytic gradient w (q - c) / h^2") {
  Skeleton skeleton(test::buildControlSpatialArm());
  const JointCenteringPotential centering(skeleton, 2.0);
  std::mt19937 rng(32);
  test::setRandomState(skeleton, rng);
  VectorX analytic, numeric;
  centering.calcGradient(skeleton.q(), analytic);
  calcPotentialGradient(centering.asPotential(), skeleton, kPostureGradientStep, numeric);
  CHECK(maxAbs(analytic - numeric) <= kGradientTolerance * maxAbs(analytic));
  // ranges are [-3, 3]: centre 0, half range 3; elbow flexion is q index 4, u index 3
  const double q_elbow = skeleton.q()(skeleton.coordinateQIndex(3));
  CHECK(analytic(skeleton.coordinateUIndex(3)) == Approx(2.0 * q_elbow / 9.0).epsilon(1e-14));
  // the ball joint's rotations are not part of it
  CHECK(analytic.head(3).isZero());
}

TEST_CASE("joint centering weighs each coordinate by its own weight") {
  Skeleton skeleton(test::buildControlSpatialArm());
  const int nc = skeleton.model().numCoordinates();
  std::vector<double> weights(static_cast<size_t>(nc), 1.0);
  weights[3] = 5.0;  // elbow flexion
  const JointCenteringPotential weighted(skeleton, weights), uniform(skeleton, 1.0);
  std::mt19937 rng(35);
  test::setRandomState(skeleton, rng);
  VectorX gw, g1;
  weighted.calcGradient(skeleton.q(), gw);
  uniform.calcGradient(skeleton.q(), g1);
  // ranges [-3, 3]: w (q - 0) / 3^2 on elbow flexion, the uniform gradient elsewhere
  const int u_elbow = skeleton.coordinateUIndex(3);
  const double q_elbow = skeleton.q()(skeleton.coordinateQIndex(3));
  CHECK(gw(u_elbow) == Approx(5.0 * q_elbow / 9.0).epsilon(1e-14));
  for (int i = 0; i < skeleton.nu(); ++i)
    if (i != u_elbow) CHECK(gw(i) == g1(i));
  // U = 1/2 sum w x^2: the weighted value adds 4 times the elbow's uniform term
  const double x = q_elbow / 3.0;
  CHECK(weighted.calcValue(skeleton.q()) == Approx(uniform.calcValue(skeleton.q()) + 4.0 * 0.5 * x * x).epsilon(1e-14));
  CHECK(JointCenteringPotential::centers(skeleton, 3));
  CHECK_FALSE(JointCenteringPotential::centers(skeleton, 0));  // a ball rotation
}

TEST_CASE("Eq 32 takes the given weight of each actuated dof") {
  Skeleton skeleton(test::buildControlPlanarChain(3));
  test::SyntheticMuscles muscles(3, 12, 40.0);
  std::mt19937 rng(36);
  test::setRandomState(skeleton, rng);
  const VectorX q = skeleton.q();
  const VectorX w = (VectorX(3) << 2.0, 0.0, 3.0).finished();
  const PosturePotential weighted = makeMuscleEffortPotential(skeleton, muscles, MuscleEffortMeasure::JointStrength, w);
  const PosturePotential uniform = makeMuscleEffortPotential(skeleton, muscles, MuscleEffortMeasure::JointStrength);
  // the sum of Eq 32 with these w_i, from g, K_Gamma and the bounds at (q, 0)
  skeleton.setState(q, VectorX::Zero(3));
  VectorX g, passive;
  MatrixX K;
  skeleton.calcGravity(g);
  muscles.calcActivationGains(skeleton, K, passive);
  MuscleTorqueBounds bounds;
  calcMuscleTorqueBounds(K, passive, muscles.getMinimumActivations(), bounds);
  const double expected = calcJointStrengthEffort(g, bounds, w);
  CHECK(weighted(q) == Approx(expected).epsilon(1e-14));
  CHECK(uniform(q) == Approx(calcJointStrengthEffort(g, bounds, VectorX::Ones(3))).epsilon(1e-14));
  CHECK(std::abs(weighted(q) - uniform(q)) > 1e-6 * uniform(q));  // the weights matter here
  CHECK(findActuatedDofs(skeleton, muscles) == std::vector<int>{0, 1, 2});
}

TEST_CASE("Eq 32 divides gravity by the bound in its direction") {
  // g = (2, -3): upper bound 4 for the first, lower bound -6 for the second
  MuscleTorqueBounds bounds{(VectorX(2) << -1.0, -6.0).finished(), (VectorX(2) << 4.0, 1.0).finished()};
  const VectorX g = (VectorX(2) << 2.0, -3.0).finished();
  const VectorX w = (VectorX(2) << 1.0, 2.0).finished();
  CHECK(calcJointStrengthEffort(g, bounds, w) == Approx(1.0 * 0.25 + 2.0 * 0.25));
  // muscles that cannot pull in the needed direction
  bounds.upper(0) = -0.5;
  CHECK_THROWS_AS(calcJointStrengthEffort(g, bounds, w), SimulationError);
}

TEST_CASE("Eq 33 is the least sum of squared activations that holds g") {
  MatrixX K(1, 2);
  K << 2.0, 1.0;
  CHECK(calcMuscleEffort(VectorX::Constant(1, 1.0), K) == Approx(1.0 / 5.0));
  // against the activation solver with bounds that never bind
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = 5, r = 12;
  MatrixX K2(n, r);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < r; ++j) K2(i, j) = 30 * unit(rng);
  VectorX g(n);
  for (int i = 0; i < n; ++i) g(i) = 10 * unit(rng);
  ActivationSolver solver(n, r);
  VectorX a;
  solver.solve(K2, g, VectorX::Ones(r), VectorX::Constant(r, -1e3), VectorX::Constant(r, 1e3), a);
  CHECK(calcMuscleEffort(g, K2) == Approx(a.squaredNorm()).epsilon(1e-10));
  // a dof no muscle acts on makes K K^T singular unless it is left out
  MatrixX K3 = MatrixX::Zero(n + 1, r);
  K3.bottomRows(n) = K2;
  VectorX g3(n + 1);
  g3 << 4.0, g;
  CHECK_THROWS_AS(calcMuscleEffort(g3, K3), SimulationError);
  CHECK(calcMuscleEffort(g3, K3, {1, 2, 3, 4, 5}) == Approx(a.squaredNorm()).epsilon(1e-10));
}

TEST_CASE("muscle-effort potentials re-evaluate the muscles at each perturbed q") {
  Skeleton skeleton(test::buildControlPlanarChain(3));
  test::SyntheticMuscles muscles(3, 12, 40.0);
  std::mt19937 rng(34);
  for (MuscleEffortMeasure measure : {MuscleEffortMeasure::MuscleEffort, MuscleEffortMeasure::JointStrength}) {
    for (int trial = 0; trial < 5; ++trial) {
      test::setRandomState(skeleton, rng);
      const PosturePotential U = makeMuscleEffortPotential(skeleton, muscles, measure);
      const VectorX q = skeleton.q();
      const VectorX reference = richardsonGradient(U, q);
      skeleton.setState(q, skeleton.u());
      VectorX gradient;
      calcPotentialGradient(U, skeleton, kPostureGradientStep, gradient);
      CHECK(maxAbs(gradient - reference) <= kRichardsonTolerance * maxAbs(reference));
      CHECK(maxAbs(reference) > 0);
    }
  }
}

TEST_CASE("the posture servo is -K_p grad U - K_d u (Eq 39)") {
  VectorX torque;
  calcPostureTorque({0.3, 3.0}, (VectorX(2) << 1.0, -2.0).finished(),
                    (VectorX(2) << 0.5, 0.1).finished(), torque);
  CHECK(torque(0) == Approx(-0.3 - 1.5));
  CHECK(torque(1) == Approx(0.6 - 0.3));
}

}  // namespace myospace
