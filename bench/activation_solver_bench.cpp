// Time per ActivationSolver::solve() at the paper's whole-body size (30 joints, 144
// muscles; De Sapio et al. 2005, Sect. 6.2) and around it. Prints one line per case:
// sizes, reachable or not, mean microseconds per solve, and the iteration counts.
// Not part of the pass/fail suite. The machine's speed at the moment of the run is
// printed first as the time of one 30 x 144 matrix-vector product (the solver's
// dominant kernel), so figures from a loaded machine can be normalised.

#include <chrono>
#include <cstdio>
#include <cmath>
#include <random>
#include <vector>

#include "control/activation_solver.h"

namespace {

using myospace::MatrixX;
using myospace::VectorX;

// Muscle-like gains: each muscle crosses 1-3 consecutive dofs, 5-60 N·m per activation.
MatrixX muscleGains(int n, int r, std::mt19937& rng) {
  std::uniform_int_distribution<int> first(0, n - 1), span(1, 3), sign(0, 1);
  std::uniform_real_distribution<double> magnitude(5.0, 60.0);
  MatrixX K = MatrixX::Zero(n, r);
  for (int j = 0; j < r; ++j) {
    const int start = first(rng), count = span(rng);
    for (int i = start; i < std::min(n, start + count); ++i)
      K(i, j) = (sign(rng) ? 1.0 : -1.0) * magnitude(rng);
  }
  for (int i = 0; i < n; ++i) {
    K(i, (2 * i) % r) = magnitude(rng);
    K(i, (2 * i + 1) % r) = -magnitude(rng);
  }
  return K;
}

void run(int n, int r, int unactuated, double reach, int problems, std::mt19937& rng) {
  std::uniform_real_distribution<double> activation(0.05, 0.95);
  myospace::ActivationSolverOptions cold;
  cold.warm_start = false;  // independent problems: measure the two-phase solve
  myospace::ActivationSolver solver(n, r, cold);
  const VectorX weights = VectorX::Ones(r), lower = VectorX::Constant(r, 0.01),
                upper = VectorX::Ones(r);
  VectorX a(r), a_true(r);
  double seconds = 0;
  long phase1 = 0, phase2 = 0, solves = 0, converged = 0;
  for (int p = 0; p < problems; ++p) {
    MatrixX K = muscleGains(n, r, rng);
    K.topRows(unactuated).setZero();  // e.g. a floating base no muscle acts on
    for (int j = 0; j < r; ++j) a_true(j) = activation(rng);
    const VectorX target = reach * (K * a_true);
    const int repeats = 20;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < repeats; ++k) {
      const auto& report = solver.solve(K, target, weights, lower, upper, a);
      phase1 += report.phase1_iterations;
      phase2 += report.phase2_iterations;
      converged += report.converged ? 1 : 0;
      ++solves;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  std::printf("n=%3d r=%3d unactuated=%d reach=%-5g  %8.1f us/solve  phase1 %5.1f  phase2 %5.1f "
              "iterations  converged %ld/%ld\n",
              n, r, unactuated, reach, 1e6 * seconds / solves, double(phase1) / solves,
              double(phase2) / solves, converged, solves);
}

double timeReferenceProduct() {
  const MatrixX B = MatrixX::Random(30, 144);
  VectorX x = VectorX::Random(144);
  // a Map cannot be resized: keeps GCC 12's -Wuse-after-free false positive in Eigen's
  // resize path away
  std::vector<double> y_storage(30, 0.0);
  Eigen::Map<VectorX> y(y_storage.data(), 30);
  const int repeats = 20000;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) {
    y.noalias() = B * x;
    x(k % 144) += 1e-12 * y(0);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
}

// A control loop: one K and target drifting ~1% per step, so each solve can start from
// the previous active set.
void runSequence(int n, int r, int steps, std::mt19937& rng) {
  std::uniform_real_distribution<double> activation(0.05, 0.95), drift(-0.3, 0.3);
  myospace::ActivationSolver solver(n, r);
  const VectorX weights = VectorX::Ones(r), lower = VectorX::Constant(r, 0.01),
                upper = VectorX::Ones(r);
  const MatrixX K0 = muscleGains(n, r, rng);
  VectorX a(r), a_path(r), a_drift(r);
  for (int j = 0; j < r; ++j) {
    a_path(j) = activation(rng);
    a_drift(j) = drift(rng);
  }
  double seconds = 0;
  long warm = 0, iterations = 0;
  for (int step = 0; step < steps; ++step) {
    const MatrixX K = K0 * (1.0 + 0.01 * std::sin(0.3 * step));
    const VectorX target = K * (a_path + 0.001 * step * a_drift).cwiseMax(0.02).cwiseMin(0.98);
    const auto start = std::chrono::steady_clock::now();
    const auto& report = solver.solve(K, target, weights, lower, upper, a);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    warm += report.warm_started ? 1 : 0;
    iterations += report.phase1_iterations + report.phase2_iterations;
  }
  std::printf("n=%3d r=%3d control-loop sequence  %8.1f us/solve  warm-started %ld/%d  "
              "%.1f iterations/solve\n",
              n, r, 1e6 * seconds / steps, warm, steps, double(iterations) / steps);
}

}  // namespace

int main() {
  std::printf("reference: one 30 x 144 matrix-vector product takes %.2f us\n",
              1e6 * timeReferenceProduct());
  std::mt19937 rng(2005);
  run(6, 20, 0, 1.0, 50, rng);
  run(12, 50, 0, 1.0, 50, rng);
  run(30, 144, 0, 1.0, 50, rng);
  run(36, 144, 6, 1.0, 50, rng);   // 30 joints + a 6-dof floating base
  run(30, 144, 0, 3.0, 50, rng);   // partly out of reach
  run(60, 300, 0, 1.0, 20, rng);
  runSequence(30, 144, 1000, rng);
  return 0;
}
