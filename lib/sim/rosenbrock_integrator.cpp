#include "sim/rosenbrock_integrator.h"

#ifdef MYOSPACE_HAVE_KLU
#include <klu.h>
#endif

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "common/error.h"
#include "sim/difference_quotient_jacobian.h"

namespace myospace {

namespace {

// Times closer than this (relative to their magnitude) are the same time (as in CVODE's).
constexpr double kTimeRoundoffFactor = 16 * std::numeric_limits<double>::epsilon();
double timeRoundoff(double a, double b) { return kTimeRoundoffFactor * std::max({1.0, std::abs(a), std::abs(b)}); }

const double kGamma = 1.0 + 1.0 / std::sqrt(2.0);
// Step size control (Hairer & Wanner II, IV.8): safety factor, bounds of one change.
constexpr double kSafety = 0.9;
constexpr double kMinShrink = 0.2;
constexpr double kMaxGrowth = 2.0;
// h grows only when the estimate allows at least this factor, so that W is refactored seldom.
constexpr double kGrowthThreshold = 1.5;
// W = I - gamma h_W J serves steps h with h_W / h in [1/kWSlack, kWSlack] without a new
// factorisation: it is W for the matrix (h_W / h) J, and ROS2 keeps its order for any matrix
// (a W-method). Its stability function at infinity, 1 - 2/(gamma c) + 1/(2 gamma^2 c^2) with
// c = h_W / h, is -0.08 at c = 1/1.1 and 0.08 at c = 1.1 (0 at c = 1). (A slack of 1.25, where
// it reaches -0.2 and 0.17, cost 2139 rejected steps in 9551 on y' = -1e4 (y - cos t) - sin t
// against 34 in 7969 with 1.1 or with a new factorisation at every change.)
constexpr double kWSlack = 1.1;
// The tolerance asked of a projection, in the weighted RMS norm (CVODE's default eps_proj).
constexpr double kProjectionTolerance = 0.1;
// A rejected step renews a Jacobian this many steps old (a younger one only at the second
// rejection in a row): on the whole-body model a Jacobian costs ~50 steps.
constexpr long kOldJacobian = 20;
// A failed right-hand side (a state out of a curve's domain, a non-finite value): retry shorter.
constexpr double kFailureShrink = 0.25;

}  // namespace

struct RosenbrockIntegrator::Impl {
  Impl(OdeSystem& system_in, const RosenbrockSettings& settings_in);
  ~Impl();

  void validate() const;
  void setUpMatrix();
  // f(t, y) into out; false on a failure the step can retry (Recoverable, non-finite).
  bool evaluate(double t_eval, const VectorX& y_eval, VectorX& out);
  void computeJacobian();
  void computeTimeDerivative();
  void factor(double h_w);
  void solve(VectorX& rhs_and_solution);
  double errorNorm(const VectorX& error, const VectorX& y_old, const VectorX& y_new);
  void project(double t_at, VectorX& y_at);
  void advanceTo(double t_stop, const std::vector<double>& output_times, const OutputCallback& on_output);
  [[noreturn]] void fail(double t_fail, const std::string& why);
  std::string worstComponents() const;

  OdeSystem& system;
  RosenbrockSettings settings;
  int n = 0;

  double t = 0;
  VectorX y, f;                // current state and f(t, y) (valid when f_valid)
  bool f_valid = false;
  VectorX y_old, f_old;        // the step's start, for interpolation
  VectorX k1, k2, y_stage, f_stage, y_new, error, atol, correction, interpolated;
  VectorX time_derivative;     // df/dt at the step's start
  bool time_dependent = false; // f read t at the last Jacobian: df/dt is renewed every step
  bool time_derivative_current = false;  // time_derivative is that of the current (t, y)
  double h = 0;                // the step size the error control asks for

  // the Jacobian on the pattern plus the diagonal, compressed by column
  std::vector<int> column_starts, row_indices, diagonal;
  std::vector<double> jacobian, w_values;
  MatrixX dense_jacobian;      // calcJacobian's dense scratch
  bool have_jacobian = false;
  bool jacobian_current = false;  // computed at the current (t, y) and inputs
  bool renew_jacobian = false;
  long steps_since_jacobian = 0;
  int rejections_in_row = 0;
  double factored_h = 0;       // h of the factorisation of W; 0: none

  bool use_klu = false;
#ifdef MYOSPACE_HAVE_KLU
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
#endif
  MatrixX dense_w;
  Eigen::PartialPivLU<MatrixX> dense_lu;
  VectorX dense_solution;      // the dense path's solve (PartialPivLU has no in-place solve)

  // the last failed evaluation, for messages
  int nonfinite_component = -1;
  double nonfinite_time = 0;

  IntegratorStatistics stats;
};

RosenbrockIntegrator::Impl::Impl(OdeSystem& system_in, const RosenbrockSettings& settings_in)
    : system(system_in), settings(settings_in), n(system_in.size()) {
  validate();
  for (VectorX* v : {&y, &f, &y_old, &f_old, &k1, &k2, &y_stage, &f_stage, &y_new, &error, &correction, &interpolated, &time_derivative, &dense_solution})
    *v = VectorX::Zero(n);
  if (settings.absolute_tolerances.size() == n) {
    atol = settings.absolute_tolerances;
  } else {
    const VectorX preferred = system.getAbsoluteTolerances();
    atol = preferred.size() == n ? preferred : VectorX::Constant(n, settings.absolute_tolerance);
  }
  h = settings.max_step;
  setUpMatrix();
}

RosenbrockIntegrator::Impl::~Impl() {
#ifdef MYOSPACE_HAVE_KLU
  if (numeric) klu_free_numeric(&numeric, &common);
  if (symbolic) klu_free_symbolic(&symbolic, &common);
#endif
}

void RosenbrockIntegrator::Impl::validate() const {
  const auto bad = [](const std::string& what) { throw InputError("<integrator method=\"ros2\">: " + what); };
  const std::string tolerance_problem = checkSizeAndTolerances(
      system, settings.relative_tolerance, settings.absolute_tolerance, settings.absolute_tolerances);
  if (!tolerance_problem.empty()) bad(tolerance_problem);
  if (!(settings.max_step > 0) || !std::isfinite(settings.max_step))
    bad("max_step = " + detail::formatNumber(settings.max_step) + "; must be > 0 (the method has no other first step)");
  if (!(settings.min_step >= 0)) bad("min_step = " + detail::formatNumber(settings.min_step) + "; must be >= 0");
  if (settings.max_steps < 1) bad("max_steps = " + std::to_string(settings.max_steps) + "; must be >= 1");
  if (settings.jacobian_update_interval < 1)
    bad("jacobian_update_interval = " + std::to_string(settings.jacobian_update_interval) + "; must be >= 1");
  if (!system.hasJacobian()) bad("the system has no calcJacobian()");
}

void RosenbrockIntegrator::Impl::setUpMatrix() {
  dense_jacobian = MatrixX::Zero(n, n);
#ifdef MYOSPACE_HAVE_KLU
  use_klu = system.hasJacobianPattern();
#endif
  if (use_klu) {
    const DifferenceQuotientJacobian structure = DifferenceQuotientJacobian::makeColored(system.getJacobianPattern());
    column_starts = structure.getColumnStarts();  // the pattern plus the diagonal
    row_indices = structure.getRowIndices();
    diagonal.assign(static_cast<size_t>(n), -1);
    for (int j = 0; j < n; ++j)
      for (int k = column_starts[static_cast<size_t>(j)]; k < column_starts[static_cast<size_t>(j) + 1]; ++k)
        if (row_indices[static_cast<size_t>(k)] == j) diagonal[static_cast<size_t>(j)] = k;
    for (int j = 0; j < n; ++j) MYO_DEMAND(diagonal[static_cast<size_t>(j)] >= 0, "Rosenbrock: pattern without its diagonal");
    jacobian.assign(row_indices.size(), 0.0);
    w_values.assign(row_indices.size(), 0.0);
#ifdef MYOSPACE_HAVE_KLU
    klu_defaults(&common);
    common.ordering = 0;  // AMD on A + A^T, as the CVODE solver (the plant's couplings run both ways)
    symbolic = klu_analyze(n, column_starts.data(), row_indices.data(), &common);
    MYO_DEMAND(symbolic, "klu_analyze failed");
#endif
  } else {
    dense_w = MatrixX::Zero(n, n);
  }
}

bool RosenbrockIntegrator::Impl::evaluate(double t_eval, const VectorX& y_eval, VectorX& out) {
  ++stats.rhs_evaluations;
  OdeStatus status;
  try {
    status = system.calcDerivative(t_eval, y_eval, out);
  } catch (const SimulationError& e) {
    throw SimulationError("ROS2 integrator failed at t = " + detail::formatNumber(t_eval) +
                          " s: the system failed: " + e.what());
  }
  if (status == OdeStatus::Unrecoverable) {
    std::string message = "f(t, y) failed for good at t = " + detail::formatNumber(t_eval) + " s";
    const std::string diagnosis = system.diagnoseFailure(t_eval, y_eval);
    if (!diagnosis.empty()) message += "; " + diagnosis;
    fail(t, message);
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(out[i])) {
      nonfinite_component = i;
      nonfinite_time = t_eval;
      return false;
    }
  return status == OdeStatus::Ok;
}

void RosenbrockIntegrator::Impl::computeJacobian() {
  dense_jacobian.setZero();
  OdeStatus status;
  try {
    status = system.calcJacobian(t, y, f, dense_jacobian);
  } catch (const SimulationError& e) {
    throw SimulationError("ROS2 integrator failed at t = " + detail::formatNumber(t) + " s: the Jacobian failed: " + e.what());
  }
  if (status != OdeStatus::Ok || !dense_jacobian.allFinite())
    fail(t, "the Jacobian at the current state failed or is not finite");
  if (use_klu)
    for (int j = 0; j < n; ++j)
      for (int k = column_starts[static_cast<size_t>(j)]; k < column_starts[static_cast<size_t>(j) + 1]; ++k)
        jacobian[static_cast<size_t>(k)] = dense_jacobian(row_indices[static_cast<size_t>(k)], j);
  computeTimeDerivative();
  time_dependent = !time_derivative.isZero(0.0);
  ++stats.jacobian_evaluations;
  have_jacobian = true;
  jacobian_current = true;
  renew_jacobian = false;
  steps_since_jacobian = 0;
  factored_h = 0;  // W must be refactored with it
}

void RosenbrockIntegrator::Impl::computeTimeDerivative() {
  // df/dt by a forward difference, into the segment (a step starts at a boundary's right
  // limit or inside a segment, never at its left limit); exactly zero where f does not read t
  const double dt = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(t));
  --stats.rhs_evaluations;  // counted as the Jacobian's
  ++stats.jacobian_rhs_evaluations;
  if (evaluate(t + dt, y, f_stage)) time_derivative = (f_stage - f) / dt;
  else time_derivative.setZero();
}

void RosenbrockIntegrator::Impl::factor(double h_w) {
  const double c = -kGamma * h_w;
  if (use_klu) {
#ifdef MYOSPACE_HAVE_KLU
    for (size_t k = 0; k < jacobian.size(); ++k) w_values[k] = c * jacobian[k];
    for (int j = 0; j < n; ++j) w_values[static_cast<size_t>(diagonal[static_cast<size_t>(j)])] += 1.0;
    bool ok = false;
    if (numeric) {
      // the pivots of the first factorisation, unless they turned bad (KLU's own test)
      ok = klu_refactor(column_starts.data(), row_indices.data(), w_values.data(), symbolic, numeric, &common) &&
           klu_rcond(symbolic, numeric, &common) && common.rcond > 1e-12;
      if (!ok) klu_free_numeric(&numeric, &common);
    }
    if (!ok) {
      numeric = klu_factor(column_starts.data(), row_indices.data(), w_values.data(), symbolic, &common);
      if (!numeric) fail(t, "W = I - gamma h J is singular (KLU status " + std::to_string(common.status) + ")");
    }
#endif
  } else {
    dense_w = c * dense_jacobian;
    dense_w.diagonal().array() += 1.0;
    dense_lu.compute(dense_w);
  }
  factored_h = h_w;
  ++stats.linear_solver_setups;
}

void RosenbrockIntegrator::Impl::solve(VectorX& b) {
  if (use_klu) {
#ifdef MYOSPACE_HAVE_KLU
    klu_solve(symbolic, numeric, n, 1, b.data(), &common);
#endif
  } else {
    dense_solution.noalias() = dense_lu.solve(b);
    b.swap(dense_solution);
  }
}

double RosenbrockIntegrator::Impl::errorNorm(const VectorX& e, const VectorX& a, const VectorX& b) {
  double sum = 0;
  const double rtol = settings.relative_tolerance;
  for (int i = 0; i < n; ++i) {
    const double scale = rtol * std::max(std::abs(a[i]), std::abs(b[i])) + atol[i];
    const double w = e[i] / scale;
    sum += w * w;
  }
  const double norm = std::sqrt(sum / n);
  return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
}

void RosenbrockIntegrator::Impl::project(double t_at, VectorX& y_at) {
  if (!system.hasProjection()) return;
  correction.setZero();
  Eigen::Map<VectorX> no_error(nullptr, 0);
  ++stats.projection_evaluations;
  const OdeStatus status = system.project(t_at, y_at, correction, kProjectionTolerance, no_error);
  if (status != OdeStatus::Ok) {
    ++stats.projection_failures;
    fail(t_at, "the projection onto the constraints failed");
  }
  y_at += correction;
}

std::string RosenbrockIntegrator::Impl::worstComponents() const {
  // the components with the largest weighted error of the last step tried
  VectorX weighted(n);
  for (int i = 0; i < n; ++i)
    weighted[i] = std::abs(error[i]) / (settings.relative_tolerance * std::abs(y[i]) + atol[i]);
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const int shown = std::max(0, std::min(settings.reported_components, n));
  std::partial_sort(order.begin(), order.begin() + shown, order.end(), [&](int a, int b) {
    return weighted[a] > weighted[b] || (std::isnan(weighted[a]) && !std::isnan(weighted[b]));
  });
  std::string s;
  for (int k = 0; k < shown; ++k) {
    const int i = order[static_cast<size_t>(k)];
    if (!(weighted[i] != 0)) continue;
    s += s.empty() ? "largest weighted local errors:" : ",";
    s += " " + system.getComponentName(i) + " = " + detail::formatNumber(y[i]) + " (error " +
         detail::formatNumber(error[i]) + ", weighted " + detail::formatNumber(weighted[i]) + ")";
  }
  return s;
}

void RosenbrockIntegrator::Impl::fail(double t_fail, const std::string& why) {
  std::string message = "ROS2 integrator failed at t = " + detail::formatNumber(t_fail) + " s: " + why;
  if (nonfinite_component >= 0)
    message += "; f(t, y) was not finite in " + system.getComponentName(nonfinite_component) +
               " at t = " + detail::formatNumber(nonfinite_time) + " s";
  const std::string worst = worstComponents();
  if (!worst.empty()) message += "; " + worst;
  throw SimulationError(message);
}

void RosenbrockIntegrator::Impl::advanceTo(double t_stop, const std::vector<double>& output_times,
                                           const OutputCallback& on_output) {
  const double roundoff = timeRoundoff(t, t_stop);
  auto it = std::upper_bound(output_times.begin(), output_times.end(), t + roundoff);
  const auto end = output_times.end();
  const double min_step = settings.min_step > 0 ? settings.min_step : 1e-12;
  long steps_here = 0;
  while (t_stop - t > roundoff) {
    if (!f_valid) {
      if (!evaluate(t, y, f)) fail(t, "f(t, y) failed at the step's start");
      f_valid = true;
    }
    if (!have_jacobian || (renew_jacobian && !jacobian_current)) computeJacobian();
    else if (time_dependent && !time_derivative_current) computeTimeDerivative();
    time_derivative_current = true;
    // the segment to t_stop in equal steps of at most h
    const double remaining = t_stop - t;
    const double pieces = std::max(1.0, std::ceil(remaining / h * (1 - 1e-9)));
    const double step = pieces == 1.0 ? remaining : remaining / pieces;
    if (factored_h == 0 || factored_h > kWSlack * step || factored_h * kWSlack < step) factor(step);

    // the two stages
    k1 = f + (kGamma * step) * time_derivative;
    solve(k1);
    y_stage = y + step * k1;
    bool ok = evaluate(t + step, y_stage, f_stage);
    double norm = std::numeric_limits<double>::infinity();
    if (ok) {
      k2 = f_stage - 2.0 * k1 - (kGamma * step) * time_derivative;
      solve(k2);
      y_new = y + (1.5 * step) * k1 + (0.5 * step) * k2;
      error = (0.5 * step) * (k1 + k2);
      norm = errorNorm(error, y, y_new);
    }
    if (!(norm <= 1.0)) {
      ++stats.error_test_failures;
      ++rejections_in_row;
      if (!jacobian_current && (steps_since_jacobian >= kOldJacobian || rejections_in_row >= 2)) {
        computeJacobian();  // an old Jacobian may be why: try again with a new one first
      } else {
        h = step * (ok ? std::max(kMinShrink, kSafety / std::sqrt(norm)) : kFailureShrink);
        if (h < min_step)
          fail(t, "the step would shrink below " + detail::formatNumber(min_step) + " s (h = " + detail::formatNumber(h) +
                      " s)" + (ok ? std::string() : std::string("; f(t, y) failed at the stage")));
      }
      continue;
    }

    // accepted
    rejections_in_row = 0;
    y_old.swap(y);
    f_old.swap(f);
    const double t_old = t;
    y.swap(y_new);
    t = pieces == 1.0 ? t_stop : t_old + step;
    project(t, y);
    f_valid = false;
    time_derivative_current = false;
    jacobian_current = false;
    ++stats.steps;
    ++steps_here;
    stats.last_step = step;
    if (++steps_since_jacobian >= settings.jacobian_update_interval) renew_jacobian = true;
    const double allowed = norm > 0 ? kSafety / std::sqrt(norm) : kMaxGrowth;
    if (allowed >= kGrowthThreshold) h = std::min(settings.max_step, step * std::min(kMaxGrowth, allowed));
    else h = std::max(h, step);

    // outputs in (t_old, t]: the step's end as it is, others from the Hermite cubic
    const double at_end = timeRoundoff(t, t);
    bool emitted = false;
    for (; it != end && *it <= t + at_end; ++it) {
      emitted = true;
      if (*it >= t - at_end) {
        if (on_output) on_output(*it, y);
        continue;
      }
      if (!f_valid) {
        if (!evaluate(t, y, f)) fail(t, "f(t, y) failed at the step's end");
        f_valid = true;
      }
      const double theta = (*it - t_old) / step;
      const double t2 = theta * theta, t3 = t2 * theta;
      interpolated = (2 * t3 - 3 * t2 + 1) * y_old + ((t3 - 2 * t2 + theta) * step) * f_old +
                     (-2 * t3 + 3 * t2) * y + ((t3 - t2) * step) * f;
      if (settings.project_outputs) project(*it, interpolated);
      if (on_output) on_output(*it, interpolated);
    }
    if (emitted) steps_here = 0;
    if (steps_here > settings.max_steps)
      fail(t, "more than max_steps = " + std::to_string(settings.max_steps) + " steps without an output or boundary");
  }
  t = t_stop;
  for (; it != end && *it <= t_stop + roundoff; ++it)
    if (on_output) on_output(*it, y);
}

RosenbrockIntegrator::RosenbrockIntegrator(OdeSystem& system, const RosenbrockSettings& settings)
    : m_impl(std::make_unique<Impl>(system, settings)) {}

RosenbrockIntegrator::~RosenbrockIntegrator() = default;

void RosenbrockIntegrator::integrate(double t0, const ConstVectorRef& y0, double t_end,
                                     const std::vector<double>& output_times,
                                     const std::vector<double>& boundary_times, const OutputCallback& on_output,
                                     const BoundaryCallback& on_boundary) {
  Impl& im = *m_impl;
  MYO_DEMAND(y0.size() == im.n, "RosenbrockIntegrator::integrate: state size differs from the system's");
  MYO_DEMAND(t_end >= t0, "RosenbrockIntegrator::integrate: t_end < t0");
  MYO_DEMAND(std::is_sorted(output_times.begin(), output_times.end()) &&
                 std::is_sorted(boundary_times.begin(), boundary_times.end()),
             "RosenbrockIntegrator::integrate: output and boundary times must be sorted");
  const auto start = std::chrono::steady_clock::now();
  struct WallClock {
    double& total;
    std::chrono::steady_clock::time_point start;
    ~WallClock() { total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  } wall_clock{im.stats.wall_time, start};

  im.t = t0;
  im.y = y0;
  im.f_valid = false;
  im.jacobian_current = false;
  im.time_derivative_current = false;
  im.nonfinite_component = -1;
  ++im.stats.reinitializations;
  im.stats.last_order = 2;

  const double roundoff0 = timeRoundoff(t0, t0);
  for (auto it = std::lower_bound(output_times.begin(), output_times.end(), t0 - roundoff0);
       it != output_times.end() && *it <= t0 + roundoff0; ++it)
    if (on_output) on_output(*it, im.y);

  for (double boundary : boundary_times) {
    const double roundoff = timeRoundoff(boundary, t_end);
    if (boundary <= im.t + roundoff || boundary >= t_end - roundoff) continue;
    im.advanceTo(boundary, output_times, on_output);
    if (on_boundary) {
      on_boundary(boundary, im.y);
      MYO_DEMAND(im.y.size() == im.n, "BoundaryCallback resized the state");
    }
    // the inputs may have changed: f is evaluated anew, the Jacobian and W are kept
    im.f_valid = false;
    im.jacobian_current = false;
    im.time_derivative_current = false;
    ++im.stats.reinitializations;
  }
  im.advanceTo(t_end, output_times, on_output);
}

double RosenbrockIntegrator::getTime() const { return m_impl->t; }
const VectorX& RosenbrockIntegrator::getState() const { return m_impl->y; }
IntegratorStatistics RosenbrockIntegrator::getStatistics() const { return m_impl->stats; }
const RosenbrockSettings& RosenbrockIntegrator::getSettings() const { return m_impl->settings; }
double RosenbrockIntegrator::gamma() { return kGamma; }

}  // namespace myospace
