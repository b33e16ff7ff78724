// The control loop's hot paths allocate nothing once constructed.

#include <catch2/catch.hpp>

#include <random>

#include "control/activation_solver.h"
#include "support/allocation_counter.h"

namespace myospace {

TEST_CASE("the allocation counter sees an Eigen heap allocation") {
  const std::size_t before = test::allocationCount();
  VectorX v = VectorX::Zero(1000);
  const std::size_t after = test::allocationCount();
  CHECK(v.size() == 1000);
  CHECK(after - before >= 1);
}

TEST_CASE("an activation solve allocates nothing after construction") {
  std::mt19937 rng(144);
  std::uniform_real_distribution<double> gain(-60.0, 60.0), activation(0.05, 0.95);
  const int n = 30, r = 144;
  MatrixX K = MatrixX::Zero(n, r);
  for (int j = 0; j < r; ++j) {
    K(j % n, j) = gain(rng);
    K((j + 1) % n, j) = gain(rng);
  }
  VectorX a_true(r);
  for (int j = 0; j < r; ++j) a_true(j) = activation(rng);
  const VectorX reachable = K * a_true;
  const VectorX unreachable = 50.0 * reachable;
  const VectorX weights = VectorX::Ones(r), lower = VectorX::Constant(r, 0.01),
                upper = VectorX::Ones(r);
  ActivationSolver solver(n, r);
  VectorX a(r);
  const VectorX nearby = 1.01 * reachable;  // the next step of a control loop: warm start
  for (const VectorX* target : {&reachable, &nearby, &unreachable}) {
    const std::size_t before = test::allocationCount();
    const auto& report = solver.solve(K, *target, weights, lower, upper, a);
    const std::size_t after = test::allocationCount();
    CHECK(report.converged);
    CHECK(report.warm_started == (target == &nearby));
    CHECK(after - before == 0);
  }
}

}  // namespace myospace

namespace myospace {

TEST_CASE("an activation solve started from the last out-of-reach solution allocates nothing") {
  std::mt19937 rng(145);
  std::uniform_real_distribution<double> gain(-60.0, 60.0), activation(0.05, 0.95);
  const int n = 30, r = 144;
  MatrixX K = MatrixX::Zero(n, r);
  for (int j = 0; j < r; ++j) {
    K(j % n, j) = gain(rng);
    K((j + 1) % n, j) = gain(rng);
  }
  VectorX a_true(r);
  for (int j = 0; j < r; ++j) a_true(j) = activation(rng);
  const VectorX weights = VectorX::Ones(r), lower = VectorX::Constant(r, 0.01), upper = VectorX::Ones(r);
  ActivationSolver solver(n, r);
  VectorX a(r);
  const VectorX first = 50.0 * (K * a_true), second = 1.01 * first;
  solver.solve(K, first, weights, lower, upper, a);
  const std::size_t before = test::allocationCount();
  const auto& report = solver.solve(K, second, weights, lower, upper, a);
  const std::size_t after = test::allocationCount();
  CHECK(report.converged);
  CHECK(report.phase1_warm_started);
  CHECK(after - before == 0);
}

}  // namespace myospace
