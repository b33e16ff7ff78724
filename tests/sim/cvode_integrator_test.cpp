// Tests of the CVODE integrator wrapper (lib/sim/cvode_integrator.h) and the coloured
// difference-quotient Jacobian (lib/sim/difference_quotient_jacobian.h) on problems with
// closed forms or published reference values.

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "common/error.h"
#include "sim/cvode_integrator.h"
#include "sim/difference_quotient_jacobian.h"
#include "ode_test_systems.h"

// Counting global operator new, for the no-allocation test (test binary only).
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
// (GCC's -Wmismatched-new-delete cannot see that this new and delete pair up)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace myospace {
namespace {

using namespace test_systems;

// ---------------------------------------------------------------------------------------

TEST_CASE("A stiff linear system with a fast transient matches its closed form in few steps") {
  StiffLinear system(1000.0);
  CvodeSettings settings;
  settings.relative_tolerance = 1e-8;
  settings.absolute_tolerance = 1e-10;
  CvodeIntegrator integrator(system, settings);

  const double y0 = 2.0;
  const auto times = CvodeIntegrator::makeUniformTimes(0.0, 10.0, 100.0);
  double worst = 0;
  integrator.integrate(0.0, VectorX::Constant(1, y0), 10.0, times, {},
                       [&](double t, const VectorX& y) {
                         worst = std::max(worst, std::abs(y[0] - system.calcExact(t, y0)));
                       });
  // global error of variable-order BDF on this contractive problem stays within ten
  // local tolerances (rtol |y| + atol ~ 1e-8; measured 1e-8)
  constexpr double kGlobalErrorTolerance = 1e-7;
  CHECK(worst < kGlobalErrorTolerance);
  // an explicit method needs h < 2/lambda = 2 ms for stability: >= 5000 steps to t = 10
  constexpr long kExplicitStabilitySteps = 5000;
  const IntegratorStatistics stats = integrator.getStatistics();
  CHECK(stats.steps < kExplicitStabilitySteps / 5);
  CHECK(integrator.getTime() == 10.0);
  INFO("steps " << stats.steps << ", f evaluations " << stats.getTotalRhsEvaluations());
}

TEST_CASE("Robertson kinetics at t = 40 match the published reference values") {
  // Reference (Hairer & Wanner; the CVODE and IDA example outputs at t = 40):
  const double kReference[3] = {0.7158270687, 9.185534764e-6, 0.2841637457};
  struct Variant {
    const char* name;
    JacobianMethod jacobian;
    LinearSolverKind solver;
  };
  const Variant variants[] = {
      {"CVODE dense DQ", JacobianMethod::CvodeDifferenceQuotient, LinearSolverKind::Dense},
      {"coloured DQ, dense LU", JacobianMethod::ColoredDifferenceQuotient, LinearSolverKind::Dense},
      {"analytic, dense LU", JacobianMethod::Analytic, LinearSolverKind::Dense},
      {"coloured DQ, KLU", JacobianMethod::ColoredDifferenceQuotient, LinearSolverKind::SparseKlu},
      {"analytic, KLU", JacobianMethod::Analytic, LinearSolverKind::SparseKlu},
  };
  for (const Variant& variant : variants) {
    SECTION(variant.name) {
      Robertson system;
      CvodeSettings settings;
      settings.relative_tolerance = 1e-10;
      settings.absolute_tolerances = Eigen::Vector3d(1e-14, 1e-18, 1e-14);
      settings.jacobian = variant.jacobian;
      settings.linear_solver = variant.solver;
      CvodeIntegrator integrator(system, settings);
      integrator.reinitialize(0.0, Eigen::Vector3d(1, 0, 0));
      integrator.advanceTo(40.0);
      const VectorX& y = integrator.getState();
      // the reference has 10 significant digits; rtol 1e-10 gives a global error of
      // ~1e-9 relative here (measured 0.3-1.6e-9 over the variants): 1e-8 leaves a
      // margin of 6 and still fails a Jacobian or solver that is off
      constexpr double kRelativeTolerance = 1e-8;
      for (int i = 0; i < 3; ++i) {
        INFO(variant.name << ": y" << i + 1 << " relative error "
                          << std::abs(y[i] - kReference[i]) / kReference[i]);
        CHECK(std::abs(y[i] - kReference[i]) <= kRelativeTolerance * kReference[i]);
      }
      // mass is conserved by the equations: y1 + y2 + y3 = 1
      constexpr double kMassTolerance = 1e-9;
      CHECK(std::abs(y.sum() - 1.0) < kMassTolerance);
    }
  }
}

TEST_CASE("The coloured difference quotient equals the dense one and costs a handful of evaluations") {
  Brusselator system(100);
  const int n = system.size();
  const VectorX y = system.calcInitialState();
  VectorX fy(n);
  system.calcDerivative(0.0, y, fy);
  const VectorX weights = VectorX::Constant(n, 1e6);  // 1 / (rtol |y| + atol), typical
  const double step = 1e-3;

  auto colored = DifferenceQuotientJacobian::makeColored(system.getJacobianPattern());
  auto dense = DifferenceQuotientJacobian::makeDense(n);
  MatrixX j_colored(n, n), j_dense(n, n), j_exact = MatrixX::Zero(n, n);

  const long before_colored = system.getEvaluations();
  REQUIRE(colored.calcDense(system, 0.0, y, fy, weights, step, j_colored) == OdeStatus::Ok);
  const long colored_evaluations = system.getEvaluations() - before_colored;
  const long before_dense = system.getEvaluations();
  REQUIRE(dense.calcDense(system, 0.0, y, fy, weights, step, j_dense) == OdeStatus::Ok);
  const long dense_evaluations = system.getEvaluations() - before_dense;
  system.calcJacobian(0.0, y, fy, j_exact);

  // a row of BRUSS has 4 nonzeros, so no grouping can do with fewer than 4 evaluations;
  // greedy colouring of this band pattern needs at most 6
  CHECK(colored_evaluations == colored.getGroupCount());
  CHECK(colored_evaluations >= 4);
  CHECK(colored_evaluations <= 6);
  CHECK(dense_evaluations == n);

  // the same increments perturb columns that share no row, so each entry comes from the
  // same arithmetic: equal to rounding
  constexpr double kSameArithmetic = 1e-12;
  CHECK((j_colored - j_dense).cwiseAbs().maxCoeff() <= kSameArithmetic * j_dense.cwiseAbs().maxCoeff());
  // and both approximate the analytic Jacobian to forward-difference accuracy:
  // truncation ~ |f''| inc / 2 with inc ~ sqrt(eps) |y| ~ 1e-8, round-off ~ eps |f| / inc
  constexpr double kForwardDifferenceAccuracy = 1e-5;
  CHECK((j_colored - j_exact).cwiseAbs().maxCoeff() <=
        kForwardDifferenceAccuracy * j_exact.cwiseAbs().maxCoeff());
}

TEST_CASE("A greedy colouring never puts two columns that share a row in one group") {
  // an arrow pattern as a musculoskeletal plant has: a dense core of 8 states coupled
  // both ways to 20 two-state satellites that are otherwise independent
  const int core = 8, satellites = 20, n = core + 2 * satellites;
  JacobianPattern pattern(n);
  pattern.addBlock(0, core, 0, core);
  for (int s = 0; s < satellites; ++s) {
    const int first = core + 2 * s;
    pattern.addBlock(first, 2, first, 2);  // a satellite's own 2x2 block
    pattern.addBlock(first, 2, 0, core);   // satellite <- core
  }
  SECTION("with core rows that ignore the satellites, the satellites share groups") {
    const auto groups = pattern.calcColumnGroups();
    // the core columns conflict with everything; satellite columns only with their twin
    CHECK(groups.size() == static_cast<size_t>(core + 2));
  }
  SECTION("with core rows that read every satellite, no two columns can share a group") {
    pattern.addBlock(core / 2, core / 2, core, 2 * satellites);  // core accelerations <- satellites
    const auto groups = pattern.calcColumnGroups();
    // a row with n nonzeros: the lower bound on groups is n
    CHECK(groups.size() == static_cast<size_t>(n));
  }
  // every grouping is valid: no two columns of a group share a row
  const auto groups = pattern.calcColumnGroups();
  std::vector<int> group_of_row(static_cast<size_t>(n));
  for (const auto& group : groups) {
    std::fill(group_of_row.begin(), group_of_row.end(), -1);
    for (int column : group)
      for (int row : pattern.getRowsOfColumn(column)) {
        CHECK(group_of_row[static_cast<size_t>(row)] == -1);
        group_of_row[static_cast<size_t>(row)] = column;
      }
  }
}

TEST_CASE("Integrating with the coloured Jacobian gives the same solution for far fewer evaluations") {
  const double t_end = 10.0;
  const int cells = 100;
  auto run = [&](JacobianMethod method, LinearSolverKind solver, VectorX& y_end) {
    Brusselator system(cells);
    CvodeSettings settings;
    settings.relative_tolerance = 1e-8;
    settings.absolute_tolerance = 1e-10;
    settings.jacobian = method;
    settings.linear_solver = solver;
    CvodeIntegrator integrator(system, settings);
    integrator.reinitialize(0.0, system.calcInitialState());
    integrator.advanceTo(t_end);
    y_end = integrator.getState();
    return integrator.getStatistics();
  };
  VectorX y_dense, y_colored, y_klu;
  const auto dense = run(JacobianMethod::CvodeDifferenceQuotient, LinearSolverKind::Dense, y_dense);
  const auto colored = run(JacobianMethod::ColoredDifferenceQuotient, LinearSolverKind::Dense, y_colored);
  const auto klu = run(JacobianMethod::ColoredDifferenceQuotient, LinearSolverKind::SparseKlu, y_klu);

  // three runs at rtol 1e-8 agree to well within their own global error (~1e-6)
  constexpr double kRunAgreement = 1e-6;
  CHECK((y_colored - y_dense).cwiseAbs().maxCoeff() < kRunAgreement);
  CHECK((y_klu - y_dense).cwiseAbs().maxCoeff() < kRunAgreement);

  // one Jacobian costs n = 200 evaluations densely, <= 6 coloured
  REQUIRE(dense.jacobian_evaluations > 0);
  REQUIRE(colored.jacobian_evaluations > 0);
  const double dense_per_jacobian =
      static_cast<double>(dense.jacobian_rhs_evaluations) / dense.jacobian_evaluations;
  const double colored_per_jacobian =
      static_cast<double>(colored.jacobian_rhs_evaluations) / colored.jacobian_evaluations;
  CHECK(dense_per_jacobian == Approx(2.0 * cells));
  CHECK(colored_per_jacobian <= 6.0);
  CHECK(klu.jacobian_rhs_evaluations / klu.jacobian_evaluations <= 6);
  INFO("dense: " << dense.steps << " steps, " << dense.getTotalRhsEvaluations()
                 << " f; coloured: " << colored.steps << " steps, "
                 << colored.getTotalRhsEvaluations() << " f");
  CHECK(colored.jacobian_rhs_evaluations * 20 < dense.jacobian_rhs_evaluations);
  CHECK(colored.getTotalRhsEvaluations() * 3 < dense.getTotalRhsEvaluations());
}

TEST_CASE("A plant-shaped system with dense rows gives the same motion with every Jacobian and solver") {
  const int dofs = 4, muscles = 12;
  ArrowSystem system(dofs, muscles);
  const int n = system.size();

  // the analytic Jacobian is right: it matches a dense difference quotient
  const VectorX y_probe = system.calcInitialState() + VectorX::LinSpaced(n, -0.01, 0.01);
  VectorX f_probe(n);
  system.calcDerivative(0.1, y_probe, f_probe);
  MatrixX j_analytic = MatrixX::Zero(n, n), j_quotient(n, n);
  system.calcJacobian(0.1, y_probe, f_probe, j_analytic);
  auto dense = DifferenceQuotientJacobian::makeDense(n);
  dense.calcDense(system, 0.1, y_probe, f_probe, VectorX::Constant(n, 1e8), 1e-4, j_quotient);
  // forward differences with increments ~ sqrt(eps): relative accuracy ~1e-7 of the
  // largest entry (the cubic tendon's curvature is the truncation term)
  constexpr double kForwardDifferenceAccuracy = 1e-5;
  CHECK((j_analytic - j_quotient).cwiseAbs().maxCoeff() <=
        kForwardDifferenceAccuracy * j_analytic.cwiseAbs().maxCoeff());

  // a u' row reads every q, u and l (2 nd + m entries), so no grouping needs fewer
  // evaluations; colouring reaches that bound by pairing each activation column (rows
  // a_k, l_k only) with another muscle's length column
  CHECK(DifferenceQuotientJacobian::makeColored(system.getJacobianPattern()).getGroupCount() ==
        2 * dofs + muscles);

  struct Variant {
    JacobianMethod jacobian;
    LinearSolverKind solver;
  };
  const Variant variants[] = {
      {JacobianMethod::CvodeDifferenceQuotient, LinearSolverKind::Dense},
      {JacobianMethod::ColoredDifferenceQuotient, LinearSolverKind::SparseKlu},
      {JacobianMethod::Analytic, LinearSolverKind::Dense},
      {JacobianMethod::Analytic, LinearSolverKind::SparseKlu},
  };
  std::vector<VectorX> finals;
  for (const Variant& variant : variants) {
    ArrowSystem run_system(dofs, muscles);
    CvodeSettings settings;
    settings.relative_tolerance = 1e-9;
    settings.absolute_tolerance = 1e-12;
    settings.jacobian = variant.jacobian;
    settings.linear_solver = variant.solver;
    CvodeIntegrator integrator(run_system, settings);
    integrator.reinitialize(0.0, run_system.calcInitialState());
    integrator.advanceTo(1.0);
    finals.push_back(integrator.getState());
  }
  // runs at rtol 1e-9 agree to their global error (states are ~1e-3 m and ~1e-1 rad/s)
  constexpr double kRunAgreement = 1e-7;
  for (size_t i = 1; i < finals.size(); ++i) {
    INFO("variant " << i);
    CHECK((finals[i] - finals[0]).cwiseAbs().maxCoeff() < kRunAgreement);
  }
  // and something happened: the muscles pulled the joints away from rest
  CHECK(finals[0].segment(0, dofs).cwiseAbs().maxCoeff() > 1e-4);
}

TEST_CASE("Dense output at a fixed rate matches the closed form between internal steps") {
  StiffLinear system(1000.0);
  CvodeSettings settings;
  settings.relative_tolerance = 1e-9;
  settings.absolute_tolerance = 1e-11;
  CvodeIntegrator integrator(system, settings);
  const double y0 = 1.5;
  const auto times = CvodeIntegrator::makeUniformTimes(0.0, 2.0, 1000.0);  // 1 kHz
  std::vector<double> seen_times;
  double worst = 0;
  integrator.integrate(0.0, VectorX::Constant(1, y0), 2.0, times, {},
                       [&](double t, const VectorX& y) {
                         seen_times.push_back(t);
                         worst = std::max(worst, std::abs(y[0] - system.calcExact(t, y0)));
                       });
  REQUIRE(seen_times == times);
  const IntegratorStatistics stats = integrator.getStatistics();
  // far fewer steps than outputs: most outputs lie between internal steps
  CHECK(stats.steps * 4 < static_cast<long>(times.size()));
  // interpolation error of CVODE's dense output is of the order of the local error
  // (rtol 1e-9: measured 3e-9 at the worst output)
  constexpr double kInterpolationTolerance = 3e-8;
  CHECK(worst < kInterpolationTolerance);
}

TEST_CASE("Steps of an input at boundary times are never stepped across") {
  // y' = -k (y - input): input 0 on [0, 0.3), 1 on [0.3, 0.7), -0.5 on [0.7, 1]
  const double k = 20.0;
  const std::vector<double> boundaries = {0.3, 0.7};
  const double inputs[] = {0.0, 1.0, -0.5};
  FirstOrderLag system(k);
  CvodeSettings settings;
  settings.relative_tolerance = 1e-10;
  settings.absolute_tolerance = 1e-12;
  CvodeIntegrator integrator(system, settings);

  auto exact = [&](double t) {
    double y = 0.8, t_start = 0.0;
    for (int segment = 0; segment < 3; ++segment) {
      const double t_segment_end = segment < 2 ? boundaries[static_cast<size_t>(segment)] : 1e9;
      const double t_here = std::min(t, t_segment_end);
      const double u = inputs[segment];
      const double y_here = u + (y - u) * std::exp(-k * (t_here - t_start));
      if (t <= t_segment_end) return y_here;
      y = y_here;
      t_start = t_segment_end;
    }
    return y;
  };

  int segment = 0;
  bool crossed = false;
  system.setInput(inputs[0]);
  const auto times = CvodeIntegrator::makeUniformTimes(0.0, 1.0, 200.0);
  double worst = 0;
  integrator.integrate(
      0.0, VectorX::Constant(1, 0.8), 1.0, times, boundaries,
      [&](double t, const VectorX& y) { worst = std::max(worst, std::abs(y[0] - exact(t))); },
      [&](double t, VectorX&) {
        // f never saw this segment's input beyond the segment's end
        if (system.getLatestTimeOfSegment() > t) crossed = true;
        ++segment;
        system.setInput(inputs[segment]);
      });
  CHECK_FALSE(crossed);
  CHECK(segment == 2);
  CHECK(integrator.getStatistics().reinitializations == 3);
  // rtol 1e-10 on a contractive scalar problem: global error well below 1e-8
  constexpr double kPiecewiseTolerance = 1e-8;
  CHECK(worst < kPiecewiseTolerance);
}

TEST_CASE("Projection keeps a rotating point on the unit circle to 1e-10") {
  const double omega = 2 * kPi;  // one turn per second
  auto run = [&](bool project, double& worst_radius, double& worst_position) {
    RotatingPoint system(omega, project);
    CvodeSettings settings;
    settings.relative_tolerance = 1e-6;
    settings.absolute_tolerance = 1e-8;
    CvodeIntegrator integrator(system, settings);
    worst_radius = worst_position = 0;
    integrator.integrate(0.0, Eigen::Vector2d(1, 0), 5.0,
                         CvodeIntegrator::makeUniformTimes(0.0, 5.0, 100.0), {},
                         [&](double t, const VectorX& y) {
                           worst_radius = std::max(worst_radius, std::abs(y.norm() - 1.0));
                           worst_position = std::max(
                               worst_position,
                               (y - Eigen::Vector2d(std::cos(omega * t), std::sin(omega * t))).norm());
                         });
    return integrator.getStatistics();
  };
  double radius_free, position_free, radius_projected, position_projected;
  run(false, radius_free, position_free);
  const IntegratorStatistics stats = run(true, radius_projected, position_projected);
  // without projection BDF drifts off the circle at the level of the tolerance
  CHECK(radius_free > 1e-8);
  constexpr double kManifoldTolerance = 1e-10;
  CHECK(radius_projected < kManifoldTolerance);
  CHECK(stats.projection_evaluations > 0);
  // projection must not spoil the phase: five turns at rtol 1e-6 stay within 1e-3
  constexpr double kPhaseTolerance = 1e-3;
  CHECK(position_projected < kPhaseTolerance);
}

TEST_CASE("A blow-up throws a SimulationError naming the time, the flag and the component") {
  BlowUp system;  // blowup.value = 1 / (1 - t)
  CvodeSettings settings;
  settings.max_steps = 5000;
  CvodeIntegrator integrator(system, settings);
  std::vector<double> output_times;
  const auto times = CvodeIntegrator::makeUniformTimes(0.0, 2.0, 100.0);
  std::string message;
  try {
    integrator.integrate(0.0, Eigen::Vector2d(1, 1), 2.0, times, {},
                         [&](double t, const VectorX&) { output_times.push_back(t); });
  } catch (const SimulationError& error) {
    message = error.what();
  }
  INFO(message);
  REQUIRE_FALSE(message.empty());
  const double t_fail = parseFailureTime(message);
  // the solution 1 / (1 - t) leaves floating point just before t = 1
  CHECK(t_fail > 0.99);
  CHECK(t_fail < 1.0);
  CHECK(message.find("CV_") != std::string::npos);
  CHECK(message.find("largest weighted local errors: blowup.value") != std::string::npos);
  // the outputs before the failure were delivered and stand
  REQUIRE_FALSE(output_times.empty());
  CHECK(output_times.back() <= t_fail);
  CHECK(output_times.back() >= 0.98);
  CHECK(integrator.getTime() == t_fail);
}

TEST_CASE("A right-hand side that fails for good stops integration with its time and reason") {
  SECTION("by status: the CVODE flag is named") {
    FailsLate system(0.5, false);
    CvodeIntegrator integrator(system);
    integrator.reinitialize(0.0, VectorX::Constant(1, 1.0));
    std::string message;
    try {
      integrator.advanceTo(1.0);
    } catch (const SimulationError& error) {
      message = error.what();
    }
    INFO(message);
    CHECK(message.find("CV_RHSFUNC_FAIL") != std::string::npos);
    // the last successful step, before the failing time
    const double t_fail = parseFailureTime(message);
    CHECK(t_fail <= 0.5);
    CHECK(t_fail > 0.3);
    // and the time at which f itself failed
    const std::string key = "f(t, y) failed for good at t = ";
    const auto at = message.find(key);
    REQUIRE(at != std::string::npos);
    CHECK(std::strtod(message.c_str() + at + key.size(), nullptr) > 0.5);
  }
  SECTION("by exception: the system's message is kept") {
    FailsLate system(0.5, true);
    CvodeIntegrator integrator(system);
    integrator.reinitialize(0.0, VectorX::Constant(1, 1.0));
    std::string message;
    try {
      integrator.advanceTo(1.0);
    } catch (const SimulationError& error) {
      message = error.what();
    }
    INFO(message);
    CHECK(message.find("fiber_length = -0.01 m; must be > 0") != std::string::npos);
    CHECK(parseFailureTime(message) <= 0.5);
    // and the integrator can be restarted from where it stopped
    integrator.reinitialize(integrator.getTime(), integrator.getState());
    CHECK(integrator.getState()[0] == Approx(std::exp(-integrator.getTime())).epsilon(1e-4));
  }
}

TEST_CASE("Bad settings are rejected with the setting and its value") {
  Brusselator system(3);
  CvodeSettings settings;
  settings.relative_tolerance = -1;
  CHECK_THROWS_WITH(CvodeIntegrator(system, settings),
                    Catch::Contains("relative_tolerance = -1; must be > 0"));
  StiffLinear no_pattern(1.0);
  CvodeSettings sparse;
  sparse.linear_solver = LinearSolverKind::SparseKlu;
  sparse.jacobian = JacobianMethod::ColoredDifferenceQuotient;
  CHECK_THROWS_AS(CvodeIntegrator(no_pattern, sparse), InputError);
}

TEST_CASE("The integration loop allocates nothing after the first interval") {
  for (auto solver : {LinearSolverKind::Dense, LinearSolverKind::SparseKlu}) {
    Brusselator system(20);
    CvodeSettings settings;
    settings.jacobian = JacobianMethod::ColoredDifferenceQuotient;
    settings.linear_solver = solver;
    CvodeIntegrator integrator(system, settings);
    integrator.reinitialize(0.0, system.calcInitialState());
    const auto times = CvodeIntegrator::makeUniformTimes(0.0, 2.0, 100.0);
    double sum = 0;
    const OutputCallback on_output = [&](double, const VectorX& y) { sum += y[0]; };
    integrator.advanceTo(0.1, times, on_output);  // warm-up: first factorisation etc.
    const long before = g_allocations.load();
    integrator.advanceTo(2.0, times, on_output);
    const long allocations = g_allocations.load() - before;
    CHECK(allocations == 0);
    CHECK(integrator.getStatistics().jacobian_evaluations > 1);
    CHECK(sum != 0);
  }
}

TEST_CASE("Restarts that keep the Jacobian give the same solution with far fewer Jacobians") {
  // The stiff Brusselator (20 cells, KLU on its pattern, structured Jacobian) with a
  // restart every 5 ms, as control updates with a zero-order hold cause: the restart
  // forgets the BDF history, and with reuse_jacobian_across_restarts its first Newton
  // matrix comes from the last Jacobian instead of a new one.
  Brusselator system(20);
  VectorX y0(system.size());
  for (int i = 0; i < 20; ++i) {
    y0[2 * i] = 1 + std::sin(2 * kPi * (i + 1) / 21.0);
    y0[2 * i + 1] = 3;
  }
  const auto times = CvodeIntegrator::makeUniformTimes(0.0, 2.0, 100.0);
  std::vector<double> restarts;
  for (int k = 1; k < 400; ++k) restarts.push_back(0.005 * k);
  auto run = [&](bool reuse, double rtol, IntegratorStatistics& stats) {
    CvodeSettings settings;
    settings.relative_tolerance = rtol;
    settings.absolute_tolerance = rtol;
    settings.jacobian = JacobianMethod::Analytic;
    settings.linear_solver =
        CvodeIntegrator::isSparseKluAvailable() ? LinearSolverKind::SparseKlu : LinearSolverKind::Dense;
    settings.reuse_jacobian_across_restarts = reuse;
    CvodeIntegrator integrator(system, settings);
    std::vector<VectorX> out;
    integrator.integrate(0.0, y0, 2.0, times, restarts, [&](double, const VectorX& y) { out.push_back(y); },
                         [](double, VectorX&) {});
    stats = integrator.getStatistics();
    return out;
  };
  IntegratorStatistics fresh, kept, reference_stats;
  const auto reference = run(false, 1e-10, reference_stats);
  const auto a = run(false, 1e-6, fresh), b = run(true, 1e-6, kept);
  double error_fresh = 0, error_kept = 0;
  for (size_t i = 0; i < reference.size(); ++i) {
    error_fresh = std::max(error_fresh, (a[i] - reference[i]).cwiseAbs().maxCoeff());
    error_kept = std::max(error_kept, (b[i] - reference[i]).cwiseAbs().maxCoeff());
  }
  INFO("Jacobians fresh " << fresh.jacobian_evaluations << ", kept " << kept.jacobian_evaluations << " (+"
                          << kept.jacobian_reuses << " reused); error fresh " << error_fresh << ", kept " << error_kept);
  CHECK(fresh.jacobian_evaluations >= 400);  // one per restart at least
  CHECK(fresh.jacobian_reuses == 0);
  // a Jacobian lives jacobian_update_interval (51) steps: at a few steps per 5 ms
  // segment, about one per ten segments
  CHECK(kept.jacobian_evaluations * 4 < fresh.jacobian_evaluations);
  CHECK(kept.jacobian_reuses > 300);
  // the Newton matrix only changes how the corrector converges, not the error control:
  // both runs are within the same small multiple of the tolerance of the reference
  CHECK(error_kept < 3 * error_fresh + 1e-7);
}

}  // namespace
TEST_CASE("Restarts that start from a fraction of the previous step save right-hand sides at the same accuracy",
          "[cvode]") {
  // The plant-shaped system (6 coordinates, 20 two-state muscles, stiff tendons) restarted
  // every 10 ms for 1 s, as a controlled run is at 100 Hz, against one run at rtol 1e-10
  // without restarts. CVODE's own first-step estimate costs about two right-hand sides per
  // restart and starts far below the step the solution allows; a quarter of the step it would
  // have taken next starts near it. Measured here: 2223 against 2205 right-hand sides (the
  // saving is small on this smooth system; on the plant's reach and Fig 9 it is 22-26%,
  // tests/simulation/controller_test.cpp), errors 1.39e-4 and 1.59e-4 against the reference.
  // The bound on the error: 3x CVODE's own estimate's, the spread of global errors between
  // two schemes at one tolerance.
  ArrowSystem system(6, 20);
  const VectorX y0 = system.calcInitialState();
  std::vector<double> boundaries;
  for (int i = 1; i < 100; ++i) boundaries.push_back(i / 100.0);
  auto run = [&](double rtol, double fraction, const std::vector<double>& restarts, IntegratorStatistics& stats) {
    CvodeSettings settings;
    settings.relative_tolerance = rtol;
    settings.absolute_tolerance = rtol * 1e-2;
    settings.jacobian = JacobianMethod::Analytic;
    settings.linear_solver = LinearSolverKind::SparseKlu;
    settings.restart_step_fraction = fraction;
    CvodeIntegrator integrator(system, settings);
    VectorX y_end;
    integrator.integrate(0.0, y0, 1.0, {1.0}, restarts, [&](double, const VectorX& y) { y_end = y; });
    stats = integrator.getStatistics();
    return y_end;
  };
  IntegratorStatistics reference_stats, estimated, kept;
  const VectorX reference = run(1e-10, 0.0, {}, reference_stats);
  const double error_estimated = (run(1e-6, 0.0, boundaries, estimated) - reference).cwiseAbs().maxCoeff();
  const double error_kept = (run(1e-6, 0.25, boundaries, kept) - reference).cwiseAbs().maxCoeff();
  INFO("CVODE's first step: " << estimated.rhs_evaluations << " f, error " << error_estimated
                              << "; a quarter of the next: " << kept.rhs_evaluations << " f, error " << error_kept);
  CHECK(kept.rhs_evaluations < estimated.rhs_evaluations);
  CHECK(error_kept < 3 * error_estimated);
  CvodeSettings bad;
  bad.restart_step_fraction = 2;
  CHECK_THROWS_WITH(CvodeIntegrator(system, bad), Catch::Contains("restart_step_fraction = 2"));
}

}  // namespace myospace
