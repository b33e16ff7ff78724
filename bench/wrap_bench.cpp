// Benchmark of wrapped muscle paths (issue "Step 7"). Prints:
//  1. the cost of one wrap evaluation per surface kind (and ellipsoid method), in us per
//     call, over a fixed set of random segments that wrap (and, separately, over a mixed
//     set where some do not touch the surface);
//  2. for a real model (default: Rajagopal2016 from ../shared/, or the model file given),
//     the cost of the paths' update (lengths, L(q), l_dot) and of one plant right-hand side
//     with and without its wrapping, and a forward run with and without wrapping (every
//     muscle at 0.5): steps, rejected steps (error-test failures), Newton convergence
//     failures, CPU s per simulated s.
// Timings are CPU time of this thread, best of several repetitions. A program, not a
// test: it prints figures and exits 0.
//
// Usage: wrap_bench [MODEL.osim|MODEL.xml] [--end T]   (run from the repository root)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "bench_clock.h"
#include "convert/convert.h"
#include "sim/plant.h"
#include "sim/simulation.h"
#include "skeleton/wrap_geometry.h"

using namespace myospace;
using myospace::bench::cpuSeconds;

namespace {

template <class F>
double bestMicroseconds(F&& f, int inner, int repetitions = 5) {
  double best = 1e300;
  for (int rep = 0; rep < repetitions; ++rep) {
    const double t0 = cpuSeconds();
    for (int i = 0; i < inner; ++i) f();
    best = std::min(best, (cpuSeconds() - t0) / inner);
  }
  return best * 1e6;
}

struct Segment {
  Vec3 p1, p2;
};

// Random segments around a surface of size ~0.03 m: end points 0.04-0.2 m from the
// centre in random directions (seeded: the same set every run).
std::vector<Segment> makeSegments(const WrapSurface& surface, bool wrapped_only, int count) {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> unit(-1, 1), radius(0.04, 0.2);
  std::vector<Segment> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 1000000; ++tries) {
    Vec3 d1(unit(rng), unit(rng), unit(rng)), d2(unit(rng), unit(rng), unit(rng));
    if (d1.norm() < 0.1 || d2.norm() < 0.1) continue;
    const Segment s{radius(rng) * d1.normalized(), radius(rng) * d2.normalized()};
    if (wrapped_only && !calcWrap(s.p1, s.p2, surface).wraps()) continue;
    out.push_back(s);
  }
  return out;
}

void benchSurface(const char* label, const WrapSurface& surface) {
  const std::vector<Segment> wrapped = makeSegments(surface, true, 500);
  const std::vector<Segment> mixed = makeSegments(surface, false, 500);
  double sink = 0;
  auto run = [&](const std::vector<Segment>& set) {
    return bestMicroseconds(
               [&] {
                 for (const Segment& s : set) sink += calcWrap(s.p1, s.p2, surface).arc_length;
               },
               surface.kind == WrapSurface::Kind::Ellipsoid ? 2 : 40) /
           static_cast<double>(set.size());
  };
  const double us_wrapped = run(wrapped), us_mixed = run(mixed);
  int mixed_wraps = 0;
  for (const Segment& s : mixed) mixed_wraps += calcWrap(s.p1, s.p2, surface).wraps() ? 1 : 0;
  std::printf("  %-26s %9.3f %9.3f   (%d of %zu mixed segments wrap)%s\n", label, us_wrapped, us_mixed, mixed_wraps,
              mixed.size(), sink == 12345.678 ? " " : "");
}

struct RunFigures {
  double cpu_per_sim_second = 0;
  long steps = 0, rejected = 0, convergence_failures = 0, rhs = 0;
  bool complete = false;
  std::string failure;
};

RunFigures runForward(const Model& model, double end_time) {
  Scenario s;
  s.end_time = end_time;
  s.integrator.relative_tolerance = 1e-6;
  s.integrator.absolute_tolerance = 1e-6;
  s.output.rate = 100;
  s.default_excitation = Signal::constant(0.5);
  RunFigures f;
  try {
    Simulation simulation(model, s);
    const double t0 = cpuSeconds();
    const Trajectory t = simulation.run();
    f.cpu_per_sim_second = (cpuSeconds() - t0) / end_time;
    const RunStatistics& st = simulation.statistics();
    f.steps = st.steps;
    f.rejected = st.error_test_failures;
    f.convergence_failures = st.newton_convergence_failures;
    f.rhs = st.rhs_evaluations + st.jacobian_rhs_evaluations;
    f.complete = t.complete;
  } catch (const std::exception& e) {
    f.failure = e.what();
  }
  return f;
}

struct ModelFigures {
  double path_us = 0, rhs_us = 0;
  int wrapped_muscles = 0, wraps = 0;
};

ModelFigures measureModel(const Model& model) {
  ModelFigures f;
  for (const Muscle& m : model.muscles()) {
    f.wrapped_muscles += m.path.wraps.empty() ? 0 : 1;
    f.wraps += static_cast<int>(m.path.wraps.size());
  }
  MusculoskeletalPlant plant(model);
  const PlantLayout& L = plant.layout();
  const VectorX a = VectorX::Constant(L.num_muscles, 0.5);
  plant.setHeldExcitations(a);
  const VectorX y = plant.makeInitialState(0.0, plant.skeleton().defaultQ(), plant.skeleton().defaultU(), a);
  // cycle through nine nearby states so that nothing kept from earlier states is reused
  // (MusclePaths keeps each wrap's last four segments)
  constexpr int kStates = 9;
  std::vector<VectorX> states(kStates, y);
  for (int s = 0; s < kStates; ++s)
    for (int k = 0; k < L.nq; ++k) states[s][k] += 1e-4 * s;
  VectorX ydot(y.size());
  int next = 0;
  f.rhs_us = bestMicroseconds([&] { plant.calcDerivative(0.0, states[++next % kStates], ydot); }, 200);
  Skeleton& skeleton = plant.skeleton();
  const VectorX u = y.segment(L.nq, L.nu);
  f.path_us = bestMicroseconds(
      [&] {
        skeleton.setState(states[++next % kStates].head(L.nq), u);
        plant.paths().update();
      },
      200);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_file = "../shared/models/opensim/Rajagopal2016/Rajagopal2016.osim";
  double end_time = 0.2;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--end") == 0 && i + 1 < argc)
      end_time = std::atof(argv[++i]);
    else
      model_file = argv[i];
  }
  std::printf("myospace wrap benchmark (CPU time of one thread; best of 5)\n\n");
  std::printf("1. one wrap evaluation, us per call (goal: cylinder, sphere <= 0.3; ellipsoid, torus <= 2)\n");
  std::printf("  %-26s %9s %9s\n", "surface", "wrapped", "mixed");
  WrapSurface cylinder;
  cylinder.kind = WrapSurface::Kind::Cylinder;
  cylinder.dimensions = Vec3(0.03, 0.3, 0);
  benchSurface("cylinder r 0.03 l 0.3", cylinder);
  WrapSurface refined = cylinder;
  refined.refine_tangents = true;
  benchSurface("cylinder, refined tangents", refined);
  WrapSurface quadrant = cylinder;
  quadrant.quadrant_axis = 0;
  quadrant.quadrant_sign = 1;
  benchSurface("cylinder, quadrant +x", quadrant);
  WrapSurface sphere;
  sphere.kind = WrapSurface::Kind::Sphere;
  sphere.dimensions = Vec3(0.03, 0, 0);
  benchSurface("sphere r 0.03", sphere);
  WrapSurface ellipsoid;
  ellipsoid.kind = WrapSurface::Kind::Ellipsoid;
  ellipsoid.dimensions = Vec3(0.035, 0.025, 0.03);
  const std::pair<const char*, WrapMethod> methods[] = {
      {"ellipsoid hybrid", WrapMethod::Hybrid}, {"ellipsoid midpoint", WrapMethod::Midpoint},
      {"ellipsoid axial", WrapMethod::Axial}};
  for (const auto& [label, method] : methods) {
    ellipsoid.method = method;
    benchSurface(label, ellipsoid);
  }
  WrapSurface torus;
  torus.kind = WrapSurface::Kind::Torus;
  torus.dimensions = Vec3(0.01, 0.04, 0);
  benchSurface("torus tube 0.01 ring 0.04", torus);

  std::printf("\n2. %s\n", model_file.c_str());
  ConvertOptions options;
  options.lenient = true;  // Rajagopal2016's CoordinateActuators (no input here) are left out
  ConvertOptions straight = options;
  straight.ignore_wrapping = true;
  Model wrapped_model = [&] {
    try {
      return loadModelFiles({model_file}, options);
    } catch (const std::exception& e) {
      std::printf("  cannot load the model: %s\n", e.what());
      std::exit(0);
    }
  }();
  const Model straight_model = loadModelFiles({model_file}, straight);
  const ModelFigures w = measureModel(wrapped_model), s = measureModel(straight_model);
  std::printf("  %zu muscles, %d with wraps (%d wraps)\n", wrapped_model.muscles().size(), w.wrapped_muscles, w.wraps);
  std::printf("  %-22s %12s %12s %8s\n", "", "with wraps", "without", "ratio");
  std::printf("  %-22s %12.1f %12.1f %8.2f\n", "pose + paths, us", w.path_us, s.path_us, w.path_us / s.path_us);
  std::printf("  %-22s %12.1f %12.1f %8.2f\n", "right-hand side, us", w.rhs_us, s.rhs_us, w.rhs_us / s.rhs_us);
  std::printf("\n  forward run, every muscle at 0.5, %.2f s, rtol 1e-6:\n", end_time);
  std::printf("  %-12s %8s %9s %11s %8s %10s\n", "", "steps", "rejected", "conv.fail", "rhs", "cpu s/s");
  const RunFigures rw = runForward(wrapped_model, end_time), rs = runForward(straight_model, end_time);
  for (const auto& [label, r] : {std::pair<const char*, const RunFigures&>{"wrapped", rw}, {"straight", rs}}) {
    if (!r.failure.empty()) {
      std::printf("  %-12s failed: %s\n", label, r.failure.c_str());
      continue;
    }
    std::printf("  %-12s %8ld %9ld %11ld %8ld %10.3f%s\n", label, r.steps, r.rejected, r.convergence_failures, r.rhs,
                r.cpu_per_sim_second, r.complete ? "" : "  (incomplete)");
  }
  return 0;
}
