// Benchmark of the musculoskeletal plant and its integration (issue "Step 3"): scalable
// synthetic models, an N-link planar chain with M muscles each crossing one to three
// joints, for N in {3, 10, 30} and M in {6, 36, 144}. Prints, per model:
//  - right-hand-side cost (us) and evaluations per second, split into rigid-body
//    dynamics, paths + moment arms, and muscle dynamics;
//  - the cost of one structured Jacobian against a dense difference quotient (n RHS);
//  - wall seconds per simulated second of a 1 s feed-forward run (constant excitation
//    0.5) at rtol 1e-4 and 1e-6, with steps and RHS evaluations (Jacobians included);
//  - steps at excitation 0.01 against 0.5 (rtol 1e-4).
// Timings are CPU time of this thread (steady under load from other processes) and the
// best of several repetitions. A program, not a test: it prints figures and exits 0.
//
// Usage: plant_bench [--quick | N M]   (--quick: only N = 3, 10 and M = 6, 36; N M: one model)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "bench_clock.h"
#include "sim/cvode_integrator.h"
#include "sim/plant.h"
#include "sim/simulation.h"
#include "synthetic_chain.h"

using namespace myospace;
using myospace::bench::cpuSeconds;
using myospace::bench::makeChain;

namespace {

template <typename F>
double bestMicroseconds(F&& f, int inner) {
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const double t0 = cpuSeconds();
    for (int i = 0; i < inner; ++i) f();
    best = std::min(best, (cpuSeconds() - t0) / inner);
  }
  return best * 1e6;
}

struct RunFigures {
  double wall_per_sim_second = 0;
  long steps = 0, rhs = 0;
  bool complete = false;
};

RunFigures runFeedForward(const Model& model, double rtol, double excitation) {
  Scenario s;
  s.end_time = 1.0;
  s.integrator.relative_tolerance = rtol;
  s.integrator.absolute_tolerance = rtol;
  s.integrator.max_step = 0.0;
  s.output.rate = 100;
  s.output.muscles = false;
  s.output.stations = false;
  s.default_excitation = Signal::constant(excitation);
  if (std::getenv("PLANT_BENCH_DENSE")) s.integrator.jacobian = "dense";
  Simulation simulation(model, s);
  const double t0 = cpuSeconds();
  const Trajectory t = simulation.run();
  RunFigures f;
  f.wall_per_sim_second = (cpuSeconds() - t0) / 1.0;
  f.steps = simulation.statistics().steps;
  f.rhs = simulation.statistics().rhs_evaluations + simulation.statistics().jacobian_rhs_evaluations;
  f.complete = t.complete;
  if (std::getenv("PLANT_BENCH_VERBOSE"))
    std::fprintf(stderr, "  [%s rtol %g excitation %g] %s\n", model.name().c_str(), rtol, excitation,
                 simulation.statistics().summary().c_str());
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::vector<int> link_counts = quick ? std::vector<int>{3, 10} : std::vector<int>{3, 10, 30};
  std::vector<int> muscle_counts = quick ? std::vector<int>{6, 36} : std::vector<int>{6, 36, 144};
  if (argc == 3) {
    link_counts = {std::atoi(argv[1])};
    muscle_counts = {std::atoi(argv[2])};
  }
  std::printf("myospace plant benchmark (CPU time of one thread; best of 5)\n\n");
  std::printf("%4s %4s %5s | %8s %9s | %7s %7s %7s | %9s %9s | %8s %6s %7s | %8s %6s %7s | %6s %6s\n", "N",
              "M", "n", "rhs_us", "rhs/s", "rbd_us", "path_us", "musc_us", "jac_us", "dense_us", "s/s@1e-4",
              "steps", "rhs", "s/s@1e-6", "steps", "rhs", "st0.01", "st0.5");
  for (int links : link_counts)
    for (int muscles : muscle_counts) {
      const Model model = makeChain(links, muscles);
      MusculoskeletalPlant plant(model);
      const PlantLayout& L = plant.layout();
      VectorX a = VectorX::Constant(L.num_muscles, 0.5);
      plant.setHeldExcitations(a);
      const VectorX y = plant.makeInitialState(0.0, plant.skeleton().defaultQ(), plant.skeleton().defaultU(), a);
      VectorX ydot(y.size()), fy(y.size());
      MatrixX J = MatrixX::Zero(y.size(), y.size());
      const int inner = std::max(20, 20000 / (links * 10 + muscles * 5));
      const double rhs_us = bestMicroseconds([&] { plant.calcDerivative(0.0, y, ydot); }, inner);
      // parts: paths, muscles, rigid-body dynamics at the same state
      plant.evaluate(0.0, y);
      const double path_us = bestMicroseconds([&] { plant.paths().update(); }, inner);
      const VectorX lengths = plant.paths().getLengths(), speeds = plant.paths().getLengtheningSpeeds();
      VectorX fiber = VectorX::Zero(L.num_muscles);
      for (int k = 0; k < L.num_elastic; ++k) fiber[plant.elasticMuscles()[k]] = y[L.lm_begin() + k];
      MuscleSetOutputs out = plant.muscles().makeOutputs();
      const VectorX activation = y.segment(L.a_begin(), L.num_muscles);
      const double muscle_us = bestMicroseconds(
          [&] { plant.muscles().calcDynamics(activation, a, lengths, speeds, fiber, out); }, inner);
      VectorX tau = VectorX::Zero(L.nu), udot(L.nu);
      const std::vector<PointForce> none;
      const double rbd_us = bestMicroseconds([&] { plant.skeleton().calcAccelerations(tau, none, udot); }, inner);
      plant.calcDerivative(0.0, y, fy);
      const double jac_us = bestMicroseconds(
          [&] {
            J.setZero();
            plant.calcJacobian(0.0, y, fy, J);
          },
          std::max(2, inner / 20));
      const double dense_us = rhs_us * y.size();  // CVODE's dense difference quotient: n RHS
      const RunFigures loose = runFeedForward(model, 1e-4, 0.5);
      const RunFigures tight = runFeedForward(model, 1e-6, 0.5);
      const RunFigures low = runFeedForward(model, 1e-4, 0.01);
      std::printf("%4d %4d %5d | %8.1f %9.0f | %7.1f %7.1f %7.1f | %9.0f %9.0f | %8.3f %6ld %7ld | %8.3f %6ld %7ld | %6ld %6ld%s\n",
                  links, muscles, static_cast<int>(y.size()), rhs_us, 1e6 / rhs_us, rbd_us, path_us, muscle_us,
                  jac_us, dense_us, loose.wall_per_sim_second, loose.steps, loose.rhs, tight.wall_per_sim_second,
                  tight.steps, tight.rhs, low.steps, loose.steps,
                  loose.complete && tight.complete && low.complete ? "" : "  (a run failed)");
      std::fflush(stdout);
    }
  std::printf("\nrhs_us: one right-hand side; rbd/path/musc: its parts (rigid-body forward dynamics, paths and\n"
              "moment arms, muscle dynamics). jac_us: one structured Jacobian; dense_us: n right-hand sides\n"
              "(CVODE's dense difference quotient). s/s: CPU seconds per simulated second (1 s run, constant\n"
              "excitation 0.5); rhs includes the Jacobians' evaluations. st0.01/st0.5: steps at excitation\n"
              "0.01 and 0.5 (rtol 1e-4).\n");
  return 0;
}
