// Tests of the vectorised muscle set (lib/muscle/muscle_set.h), including the proof that
// evaluation allocates nothing.

#include "muscle/muscle_set.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <ctime>
#include <cstdlib>
#include <new>

#include "muscle/stiff_tendon.h"

// Counting allocator for this test binary (test-only global state; the library has none).
// Eigen allocates with malloc, not operator new, so on glibc malloc itself is interposed
// (forwarding to glibc's __libc_* entry points); operator new is counted elsewhere.
#include "support/sanitizers.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#if MYO_TEST_UNDER_ASAN
// ASan owns malloc: no counting (the allocation test below is skipped)
#elif defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}
#else
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

using namespace myospace;

namespace {

MuscleParameters make(MuscleFamily family, TendonModel tendon, double damping = 0.1) {
  MuscleParameters p;
  p.family = family;
  p.tendon = tendon;
  p.max_isometric_force = 500;
  p.optimal_fiber_length = 0.1;
  p.tendon_slack_length = 0.2;
  p.pennation_angle_at_optimal = 0.2;
  p.millard.fiber_damping = damping;
  return p;
}

std::vector<MuscleParameters> mixedSet() {
  return {make(MuscleFamily::Thelen2003, TendonModel::Elastic),
          make(MuscleFamily::Millard2012, TendonModel::Elastic),
          make(MuscleFamily::Millard2012, TendonModel::Elastic, 0.0),
          make(MuscleFamily::Thelen2003, TendonModel::Stiff),
          make(MuscleFamily::Millard2012, TendonModel::Stiff),
          make(MuscleFamily::Millard2012, TendonModel::Elastic),
          make(MuscleFamily::DeGrooteFregly2016, TendonModel::Elastic)};
}

double threadSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Inputs {
  VectorX a, u, l, l_dot, l_m;
  explicit Inputs(int n) : a(n), u(n), l(n), l_dot(n), l_m(n) {
    for (int i = 0; i < n; ++i) {
      a[i] = 0.1 + 0.8 * ((i * 37) % 100) / 100.0;
      u[i] = 0.05 + 0.9 * ((i * 53) % 100) / 100.0;
      l[i] = 0.28 + 0.05 * ((i * 17) % 100) / 100.0;
      l_dot[i] = -0.3 + 0.6 * ((i * 71) % 100) / 100.0;
      l_m[i] = 0.08 + 0.04 * ((i * 29) % 100) / 100.0;
    }
  }
};

}  // namespace

TEST_CASE("MuscleSet evaluates every muscle exactly as the per-muscle functions") {
  const std::vector<MuscleParameters> params = mixedSet();
  const MuscleSet set(params);
  const int n = set.size();
  const Inputs in(n);
  MuscleSetOutputs out = set.makeOutputs();
  set.calcDynamics(in.a, in.u, in.l, in.l_dot, in.l_m, out);
  for (int i = 0; i < n; ++i) {
    const Musculotendon& m = set.getMuscle(i);
    const ContractionInfo c = m.getTendonModel() == TendonModel::Elastic
                                  ? calcElasticTendonContraction(m, in.a[i], in.l[i], in.l_dot[i], in.l_m[i])
                                  : calcStiffTendonContraction(m, in.a[i], in.l[i], in.l_dot[i]);
    CHECK(out.activation_rate[i] == m.getActivationDynamics().calcActivationRate(in.a[i], in.u[i]));
    CHECK(out.fiber_velocity[i] == c.fiber_velocity);
    CHECK(out.tendon_force[i] == c.tendon_force);
    CHECK(out.force_activation_gain[i] == c.force_activation_gain);
    CHECK(out.passive_force_along_tendon[i] == c.passive_force_along_tendon);
    CHECK(out.pennation_angle[i] == c.pennation_angle);
    CHECK(out.fiber_clamped[i] == (c.fiber_clamped ? 1 : 0));
  }
  CHECK(set.getElasticMuscleIndices() == std::vector<int>{0, 1, 2, 5, 6});
}

TEST_CASE("MuscleSet's stiff-tendon evaluation treats every muscle as stiff (for the controller)") {
  const MuscleSet set(mixedSet());
  const Inputs in(set.size());
  MuscleSetOutputs out = set.makeOutputs();
  set.calcStiffTendon(in.a, in.l, in.l_dot, out);
  for (int i = 0; i < set.size(); ++i) {
    const ContractionInfo c = calcStiffTendonContraction(set.getMuscle(i), in.a[i], in.l[i], in.l_dot[i]);
    CHECK(out.force_activation_gain[i] == c.force_activation_gain);
    CHECK(out.saturation_force[i] == c.saturation_force);
    CHECK(out.tendon_force[i] == c.tendon_force);
  }
}

TEST_CASE("MuscleSet shares one Millard curve set between muscles with equal curve parameters") {
  const MuscleSet set(mixedSet());
  CHECK(&set.getMuscle(1).getMillardCurves() == &set.getMuscle(5).getMillardCurves());
  CHECK(&set.getMuscle(1).getMillardCurves() != &set.getMuscle(2).getMillardCurves());  // classic
}

TEST_CASE("MuscleSet equilibrium initialisation balances every elastic muscle") {
  const MuscleSet set(mixedSet(), {"a", "b", "c", "d", "e", "f", "g"});
  const Inputs in(set.size());
  const VectorX zero = VectorX::Zero(set.size());
  VectorX l_m(set.size());
  set.calcEquilibriumFiberLengths(in.a, in.l, zero, l_m);
  MuscleSetOutputs out = set.makeOutputs();
  set.calcDynamics(in.a, in.u, in.l, zero, l_m, out);
  for (int i : set.getElasticMuscleIndices()) CHECK(std::abs(out.norm_fiber_velocity[i]) < 1e-9);
  CHECK(set.getMuscle(3).getName() == "d");
}

TEST_CASE("MuscleSet evaluation allocates nothing, for hundreds of muscles") {
  std::vector<MuscleParameters> params;
  for (int i = 0; i < 300; ++i) params.push_back(mixedSet()[i % 7]);
  const MuscleSet set(params);
  const Inputs in(set.size());
  MuscleSetOutputs out = set.makeOutputs();
  VectorX rate(set.size());
  VectorX state(4 * set.size());
  state.setConstant(0.3);
  if (MYO_TEST_UNDER_ASAN) {
    WARN("SKIPPED: allocation counting is off under AddressSanitizer");
    return;
  }
  const long before = g_allocations.load();
  set.calcDynamics(in.a, in.u, in.l, in.l_dot, in.l_m, out);
  set.calcStiffTendon(in.a, in.l, in.l_dot, out);
  set.calcActivationRates(in.a, in.u, rate);
  // a segment of a larger state vector binds without a copy too
  set.calcActivationRates(state.segment(0, set.size()), state.segment(set.size(), set.size()), rate);
  CHECK(g_allocations.load() - before == 0);
  // the counter does count: Eigen vectors (malloc) and std::vector (operator new) allocate
  const long evaluated = g_allocations.load();
  const MuscleSetOutputs other = set.makeOutputs();
  CHECK(g_allocations.load() - evaluated >= 25);  // one per output array
  const long before_vector = g_allocations.load();
  std::vector<int> numbers(10);
  CHECK(g_allocations.load() - before_vector == 1);
}

TEST_CASE("MuscleSet right-hand side cost per muscle", "[.benchmark]") {
  for (const MuscleParameters& p : {make(MuscleFamily::Thelen2003, TendonModel::Elastic),
                                    make(MuscleFamily::Millard2012, TendonModel::Elastic),
                                    make(MuscleFamily::Millard2012, TendonModel::Stiff),
                                    make(MuscleFamily::DeGrooteFregly2016, TendonModel::Elastic)}) {
    const MuscleSet set(std::vector<MuscleParameters>(300, p));
    const Inputs in(set.size());
    MuscleSetOutputs out = set.makeOutputs();
    const int repeats = 2000;
    // thread CPU time: the machine may be shared, wall-clock time would count other jobs
    const double start = threadSeconds();
    for (int r = 0; r < repeats; ++r) set.calcDynamics(in.a, in.u, in.l, in.l_dot, in.l_m, out);
    const double seconds = threadSeconds() - start;
    WARN((p.family == MuscleFamily::Thelen2003 ? "Thelen" : p.family == MuscleFamily::Millard2012 ? "Millard" : "DeGroote")
         << (p.tendon == TendonModel::Elastic ? " elastic" : " stiff") << ": "
         << seconds / (repeats * set.size()) * 1e6 << " us per muscle");
  }
}
