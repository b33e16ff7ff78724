// ActivationSolver: optimality certificates (KKT), brute force on tiny problems, closed
// forms, the effort identity of Eq 33, infeasible and rank-deficient problems.

#include "control/activation_solver.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace myospace {
namespace {

// Tolerances, each with its reason.
// The solver stops at relative gradient/multiplier levels of 1e-11; the certificates
// below recompute multipliers by a least-squares solve whose conditioning on random
// muscle-like matrices stays below ~1e3: 1e-7 relative leaves a margin of 10.
constexpr double kKktTolerance = 1e-7;
// Closed forms and brute force are exact rational functions of the data evaluated in
// double precision; the solvers' factorisations add O(n eps cond) with cond < 1e3.
constexpr double kExactTolerance = 1e-10;
// Bounds are imposed exactly (variables on a bound take its value).
constexpr double kBoundTolerance = 0.0;

// Muscle-like gains: each muscle crosses 1-3 consecutive dofs with moment arm x force
// between 5 and 60 N·m per unit activation, of either sign.
MatrixX randomMuscleGains(int n, int r, std::mt19937& rng) {
  std::uniform_int_distribution<int> first(0, n - 1), span(1, 3), sign(0, 1);
  std::uniform_real_distribution<double> magnitude(5.0, 60.0);
  MatrixX K = MatrixX::Zero(n, r);
  for (int j = 0; j < r; ++j) {
    const int start = first(rng), count = span(rng);
    for (int i = start; i < std::min(n, start + count); ++i)
      K(i, j) = (sign(rng) ? 1.0 : -1.0) * magnitude(rng);
  }
  // every dof gets at least one flexor and one extensor, so the box is rich enough
  for (int i = 0; i < n; ++i) {
    K(i, (2 * i) % r) = magnitude(rng);
    K(i, (2 * i + 1) % r) = -magnitude(rng);
  }
  return K;
}

VectorX uniformVector(int size, double lo, double hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> dist(lo, hi);
  VectorX v(size);
  for (int i = 0; i < size; ++i) v(i) = dist(rng);
  return v;
}

struct Problem {
  MatrixX K;
  VectorX target, weights, lower, upper;
};

// Independent optimality certificate of the lexicographic problem at `a`:
// phase 1: g = K^T (t - K a) has g_i <= 0 at lower, >= 0 at upper, = 0 inside;
// phase 2: the solver's multipliers lambda give nu = w_i a_i - k_i^T lambda >= 0 at lower,
// <= 0 at upper, = 0 inside. Checking a certificate is independent of how it was found
// (lambda is not unique where the interior columns do not span range(K), so the test
// cannot fit its own).
void requireKkt(const Problem& p, const VectorX& a, const VectorX& lambda) {
  const int r = static_cast<int>(p.K.cols());
  for (int j = 0; j < r; ++j) {
    REQUIRE(a(j) >= p.lower(j) - kBoundTolerance);
    REQUIRE(a(j) <= p.upper(j) + kBoundTolerance);
  }
  const VectorX residual = p.target - p.K * a;
  const VectorX g = p.K.transpose() * residual;
  const double scale = p.target.norm() + (p.K.cwiseAbs() * a.cwiseAbs()).norm();
  for (int j = 0; j < r; ++j) {
    const double tol = kKktTolerance * p.K.col(j).norm() * scale;
    if (a(j) == p.lower(j)) {
      REQUIRE(g(j) <= tol);
    } else if (a(j) == p.upper(j)) {
      REQUIRE(g(j) >= -tol);
    } else {
      REQUIRE(std::abs(g(j)) <= tol);
    }
  }
  const VectorX nu = p.weights.cwiseProduct(a) - p.K.transpose() * lambda;
  const double nu_scale = p.weights.cwiseProduct(a).cwiseAbs().maxCoeff() + 1e-300;
  for (int j = 0; j < r; ++j) {
    INFO("variable " << j << " a = " << a(j) << " nu = " << nu(j));
    if (a(j) == p.lower(j))
      REQUIRE(nu(j) >= -kKktTolerance * nu_scale);
    else if (a(j) == p.upper(j))
      REQUIRE(nu(j) <= kKktTolerance * nu_scale);
    else
      REQUIRE(std::abs(nu(j)) <= kKktTolerance * nu_scale);
  }
}

// Exhaustive reference for tiny problems: every assignment of each variable to
// {lower, upper, free}; on the free ones the minimum-norm (weighted) least-squares /
// equality-constrained solution; the best feasible one wins. Exact because an optimum
// of each phase is the unique solution on its own active set (see activation_solver.h).
VectorX bruteForce(const Problem& p) {
  const int r = static_cast<int>(p.K.cols());
  int combos = 1;
  for (int j = 0; j < r; ++j) combos *= 3;
  auto assignment = [&](int code, std::vector<int>& state) {
    for (int j = 0; j < r; ++j) {
      state[j] = code % 3;
      code /= 3;
    }
  };
  auto feasible = [&](const VectorX& a) {
    for (int j = 0; j < r; ++j)
      if (a(j) < p.lower(j) - 1e-12 || a(j) > p.upper(j) + 1e-12) return false;
    return true;
  };
  std::vector<int> state(r);
  // phase 1: the nearest reachable torque
  double best = 1e300;
  VectorX y_star;
  for (int code = 0; code < combos; ++code) {
    assignment(code, state);
    VectorX a(r), rhs = p.target;
    std::vector<int> freeIdx;
    for (int j = 0; j < r; ++j) {
      if (state[j] == 2) {
        freeIdx.push_back(j);
        continue;
      }
      a(j) = state[j] == 0 ? p.lower(j) : p.upper(j);
      rhs -= a(j) * p.K.col(j);
    }
    if (!freeIdx.empty()) {
      MatrixX KF(p.K.rows(), freeIdx.size());
      for (size_t k = 0; k < freeIdx.size(); ++k) KF.col(k) = p.K.col(freeIdx[k]);
      const VectorX aF = KF.completeOrthogonalDecomposition().solve(rhs);
      for (size_t k = 0; k < freeIdx.size(); ++k) a(freeIdx[k]) = aF(k);
    }
    if (!feasible(a)) continue;
    const double value = (p.K * a - p.target).norm();
    if (value < best) {
      best = value;
      y_star = p.K * a;
    }
  }
  // phase 2: least weighted effort with K a = y*
  double best_effort = 1e300;
  VectorX best_a;
  const double consistency = 1e-9 * (y_star.norm() + p.K.norm());
  for (int code = 0; code < combos; ++code) {
    assignment(code, state);
    VectorX a(r), rhs = y_star;
    std::vector<int> freeIdx;
    for (int j = 0; j < r; ++j) {
      if (state[j] == 2) {
        freeIdx.push_back(j);
        continue;
      }
      a(j) = state[j] == 0 ? p.lower(j) : p.upper(j);
      rhs -= a(j) * p.K.col(j);
    }
    if (!freeIdx.empty()) {
      MatrixX BF(p.K.rows(), freeIdx.size());
      for (size_t k = 0; k < freeIdx.size(); ++k)
        BF.col(k) = p.K.col(freeIdx[k]) / std::sqrt(p.weights(freeIdx[k]));
      const VectorX zF = BF.completeOrthogonalDecomposition().solve(rhs);
      for (size_t k = 0; k < freeIdx.size(); ++k)
        a(freeIdx[k]) = zF(k) / std::sqrt(p.weights(freeIdx[k]));
    }
    if (!feasible(a) || (p.K * a - y_star).norm() > consistency) continue;
    const double effort = a.dot(p.weights.cwiseProduct(a));
    if (effort < best_effort) {
      best_effort = effort;
      best_a = a;
    }
  }
  return best_a;
}

// reach_factor 1: t = K a_true is reachable; larger factors scale t beyond reach.
Problem randomProblem(int n, int r, std::mt19937& rng, double reach_factor) {
  Problem p;
  p.K = randomMuscleGains(n, r, rng);
  p.weights = uniformVector(r, 0.5, 2.0, rng);
  p.lower = VectorX::Constant(r, 0.01);
  p.upper = VectorX::Ones(r);
  const VectorX a_true = uniformVector(r, 0.05, 0.95, rng);
  p.target = p.K * a_true;
  p.target *= reach_factor;
  return p;
}

}  // namespace

TEST_CASE("two muscles on one joint share a torque in proportion to gain over weight") {
  // min a1^2 + a2^2 s.t. 2 a1 + a2 = t: a = (2, 1) t / 5 (Lagrange), inside the box.
  Problem p{MatrixX(1, 2), VectorX(1), VectorX::Ones(2), VectorX::Constant(2, 0.01),
            VectorX::Ones(2)};
  p.K << 2.0, 1.0;
  ActivationSolver solver(1, 2);
  VectorX a;
  p.target << 1.0;
  solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(a(0) == Approx(0.4).epsilon(kExactTolerance));
  CHECK(a(1) == Approx(0.2).epsilon(kExactTolerance));
  CHECK(solver.getReport().shortfall <= kExactTolerance);
  CHECK(solver.getReport().converged);

  // t = 2.8: the free solution (1.12, 0.56) breaks a1 <= 1, so a1 = 1 and a2 = 0.8.
  p.target << 2.8;
  solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(a(0) == 1.0);
  CHECK(a(1) == Approx(0.8).epsilon(kExactTolerance));

  // t = 3.5 exceeds the strongest torque 3: both saturate, 0.5 N·m short.
  p.target << 3.5;
  solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(a(0) == 1.0);
  CHECK(a(1) == 1.0);
  CHECK(solver.getReport().shortfall == Approx(0.5).epsilon(kExactTolerance));
  CHECK(solver.getReport().num_at_upper == 2);
}

TEST_CASE("an antagonist stays at minimum activation and the agonist carries its pull") {
  // 2 a1 - a2 = 1 with a2 >= 0.01: the free optimum (0.4, -0.2) breaks a2's bound, so
  // a2 = 0.01 and a1 = (1 + 0.01) / 2.
  Problem p{MatrixX(1, 2), VectorX::Constant(1, 1.0), VectorX::Ones(2),
            VectorX::Constant(2, 0.01), VectorX::Ones(2)};
  p.K << 2.0, -1.0;
  ActivationSolver solver(1, 2);
  VectorX a;
  solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(a(1) == 0.01);
  CHECK(a(0) == Approx(0.505).epsilon(kExactTolerance));
}

TEST_CASE("the least-effort pattern without active bounds has effort g^T (K K^T)^-1 g (Eq 33)") {
  std::mt19937 rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 10, r = 40;
    Problem p;
    p.K = randomMuscleGains(n, r, rng);
    p.weights = VectorX::Ones(r);
    p.lower = VectorX::Constant(r, -1e3);  // wide enough never to bind
    p.upper = VectorX::Constant(r, 1e3);
    p.target = uniformVector(n, -20.0, 20.0, rng);
    ActivationSolver solver(n, r);
    VectorX a;
    solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
    const double expected = p.target.dot((p.K * p.K.transpose()).ldlt().solve(p.target));
    CHECK(solver.getReport().converged);
    CHECK(solver.getReport().num_at_lower + solver.getReport().num_at_upper == 0);
    CHECK(a.squaredNorm() == Approx(expected).epsilon(kExactTolerance));
    CHECK(solver.getReport().shortfall <= kExactTolerance * p.target.norm());
  }
}

TEST_CASE("tiny problems agree with exhaustive enumeration of active sets") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 3, r = 2 + trial % 5;
    Problem p = randomProblem(n, r, rng, trial % 4 == 3 ? 3.0 : 1.0);
    if (trial % 4 == 2) p.target = uniformVector(n, -200.0, 200.0, rng);  // anything
    INFO("trial " << trial << " n = " << n << " r = " << r);
    ActivationSolver solver(n, r);
    VectorX a;
    solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
    const VectorX expected = bruteForce(p);
    CHECK(solver.getReport().converged);
    CHECK((a - expected).lpNorm<Eigen::Infinity>() <= 1e-9);
    const double expected_shortfall = (p.K * expected - p.target).norm();
    CHECK(std::abs(solver.getReport().shortfall - expected_shortfall) <=
          1e-9 * (1 + p.target.norm()));
  }
}

TEST_CASE("random whole-body-sized problems meet the KKT conditions of both phases") {
  std::mt19937 rng(2005);
  const int sizes[][2] = {{6, 20}, {12, 50}, {30, 144}, {60, 300}};
  for (const auto& size : sizes) {
    // reachable targets (variants 0-2), one dof far out of reach (3), all far (4)
    for (int variant = 0; variant < 5; ++variant) {
      const int n = size[0], r = size[1];
      INFO("n = " << n << " r = " << r << " variant " << variant);
      Problem p = randomProblem(n, r, rng, variant == 4 ? 4.0 * r : 1.0);
      if (variant == 3) p.target(n / 2) += 10 * p.K.row(n / 2).cwiseAbs().sum();
      ActivationSolver solver(n, r);
      VectorX a;
      const auto& report = solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
      CHECK(report.converged);
      if (variant < 3) CHECK(report.rank == n);
      if (variant < 3) CHECK(report.shortfall <= 1e-9 * p.target.norm());
      if (variant >= 3) CHECK(report.shortfall > 0.1 * p.target.norm() / n);
      requireKkt(p, a, solver.getMultipliers());
    }
  }
}

TEST_CASE("rows no muscle reaches and duplicated rows leave the reachable part exact") {
  std::mt19937 rng(11);
  const int n = 12, r = 50;
  Problem p = randomProblem(n, r, rng, 1.0);
  // dofs 0-2 are crossed by no muscle (a floating base); row 5 is a copy of row 4 (two
  // coordinates a coupler ties together)
  p.K.topRows(3).setZero();
  p.K.row(5) = p.K.row(4);
  const VectorX reachable_target = p.K * uniformVector(r, 0.05, 0.95, rng);
  p.target = reachable_target;
  p.target.head(3) << 3.0, -4.0, 12.0;  // |unreachable part| = 13
  ActivationSolver solver(n, r);
  VectorX a;
  const auto& report = solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(report.converged);
  CHECK(report.rank == n - 4);
  CHECK(report.shortfall == Approx(13.0).epsilon(1e-12));
  CHECK((p.K * a - reachable_target).norm() <= 1e-9 * reachable_target.norm());
  requireKkt(p, a, solver.getMultipliers());
}

TEST_CASE("a torque beyond reach is met as closely as possible by saturated muscles") {
  // One joint, all muscles flex: the strongest torque is sum k_i; everything saturates.
  const int r = 8;
  Problem p{MatrixX(1, r), VectorX(1), VectorX::Ones(r), VectorX::Constant(r, 0.02),
            VectorX::Ones(r)};
  for (int j = 0; j < r; ++j) p.K(0, j) = 1.0 + j;
  p.target << 100.0;  // sum k = 36
  ActivationSolver solver(1, r);
  VectorX a;
  solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(a.minCoeff() == 1.0);
  CHECK(solver.getReport().shortfall == Approx(64.0).epsilon(kExactTolerance));
  // and below reach, but under the passive floor sum k a_min: everything at a_min
  p.target << -1.0;
  solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(a.maxCoeff() == 0.02);
  CHECK(solver.getReport().shortfall == Approx(1.0 + 0.02 * 36).epsilon(kExactTolerance));
}

TEST_CASE("a muscle with equal bounds is held at its value") {
  Problem p{MatrixX(1, 3), VectorX::Constant(1, 1.0), VectorX::Ones(3), VectorX(3), VectorX(3)};
  p.K << 1.0, 1.0, 1.0;
  p.lower << 0.0, 0.3, 0.0;
  p.upper << 1.0, 0.3, 1.0;
  ActivationSolver solver(1, 3);
  VectorX a;
  solver.solve(p.K, p.target, p.weights, p.lower, p.upper, a);
  CHECK(a(1) == 0.3);
  CHECK(a(0) == Approx(0.35).epsilon(kExactTolerance));
  CHECK(a(2) == Approx(0.35).epsilon(kExactTolerance));
}

}  // namespace myospace

namespace myospace {

TEST_CASE("warm starts along a slowly varying sequence give the cold solutions") {
  std::mt19937 rng(99);
  const int n = 30, r = 144;
  const Problem base = randomProblem(n, r, rng, 1.0);
  ActivationSolverOptions cold_options;
  cold_options.warm_start = false;
  ActivationSolver warm(n, r), cold(n, r, cold_options);
  int warm_started = 0;
  const VectorX a_path = uniformVector(r, 0.05, 0.95, rng), a_drift = uniformVector(r, -0.3, 0.3, rng);
  for (int step = 0; step < 40; ++step) {
    // a control loop: gains and target drift by ~1% per step
    Problem p = base;
    p.K *= 1.0 + 0.01 * std::sin(0.3 * step);
    p.K.row(step % n) *= 1.0 + 0.02 * std::cos(0.7 * step);
    p.target = p.K * (a_path + 0.02 * step * a_drift).cwiseMax(0.02).cwiseMin(0.98);
    if (step == 25) p.target *= 50.0;  // one step out of reach, then back
    VectorX a_warm, a_cold;
    const auto& report = warm.solve(p.K, p.target, p.weights, p.lower, p.upper, a_warm);
    cold.solve(p.K, p.target, p.weights, p.lower, p.upper, a_cold);
    INFO("step " << step);
    CHECK(report.converged);
    warm_started += report.warm_started ? 1 : 0;
    CHECK((a_warm - a_cold).lpNorm<Eigen::Infinity>() <= 1e-9);
    CHECK(std::abs(report.shortfall - cold.getReport().shortfall) <= 1e-9 * (1 + p.target.norm()));
    requireKkt(p, a_warm, warm.getMultipliers());
    if (step == 25 || step == 26) CHECK_FALSE(report.warm_started);  // no warm start from/into out of reach
  }
  // most steps reuse the previous active set
  CHECK(warm_started >= 30);
}

}  // namespace myospace

namespace myospace {

TEST_CASE("phase 1 started from the last solution gives the cold solutions along an out-of-reach sequence") {
  // a control loop whose torque stays out of reach (muscles saturated): the full warm start
  // never applies, phase 1 starts from the previous solution's free set instead. The
  // solution is unique (activation_solver.h), so both meet it to the solver's tolerances:
  // the same 1e-9 as the reachable sequence above.
  std::mt19937 rng(144);
  const int n = 30, r = 144;
  const Problem base = randomProblem(n, r, rng, 1.0);
  ActivationSolverOptions cold_options;
  cold_options.warm_start = false;
  ActivationSolver warm(n, r), cold(n, r, cold_options);
  const VectorX a_path = uniformVector(r, 0.05, 0.95, rng), a_drift = uniformVector(r, -0.3, 0.3, rng);
  int warm_iterations = 0, cold_iterations = 0;
  for (int step = 0; step < 30; ++step) {
    Problem p = base;
    p.K *= 1.0 + 0.01 * std::sin(0.3 * step);
    p.K.row(step % n) *= 1.0 + 0.02 * std::cos(0.7 * step);
    // some components far out of reach, the others inside
    p.target = p.K * (a_path + 0.02 * step * a_drift).cwiseMax(0.02).cwiseMin(0.98);
    for (int i = 0; i < n; i += 3) p.target(i) *= 20.0 + step;
    VectorX a_warm, a_cold;
    const auto& report = warm.solve(p.K, p.target, p.weights, p.lower, p.upper, a_warm);
    cold.solve(p.K, p.target, p.weights, p.lower, p.upper, a_cold);
    INFO("step " << step);
    CHECK(report.converged);
    CHECK_FALSE(report.warm_started);
    CHECK(report.phase1_warm_started == (step > 0));
    CHECK_FALSE(cold.getReport().phase1_warm_started);
    CHECK(report.shortfall > 1.0);  // out of reach indeed
    CHECK((a_warm - a_cold).lpNorm<Eigen::Infinity>() <= 1e-9);
    CHECK(std::abs(report.shortfall - cold.getReport().shortfall) <= 1e-9 * (1 + p.target.norm()));
    requireKkt(p, a_warm, warm.getMultipliers());
    if (step > 0) {
      warm_iterations += report.phase1_iterations;
      cold_iterations += cold.getReport().phase1_iterations;
    }
  }
  // the point of it: far fewer active-set changes
  CHECK(2 * warm_iterations < cold_iterations);
}

}  // namespace myospace
