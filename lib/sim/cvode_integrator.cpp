#include "sim/cvode_integrator.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <cvode/cvode_proj.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>
#ifdef MYOSPACE_HAVE_KLU
#include <sunlinsol/sunlinsol_klu.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <numeric>

#include "common/error.h"
#include "sim/difference_quotient_jacobian.h"

namespace myospace {

namespace {

// Times closer than this (relative to their magnitude) are the same output/stop time.
constexpr double kTimeRoundoffFactor = 16 * std::numeric_limits<double>::epsilon();

double timeRoundoff(double a, double b) {
  return kTimeRoundoffFactor * std::max({1.0, std::abs(a), std::abs(b)});
}

int toCvodeStatus(OdeStatus status) {
  switch (status) {
    case OdeStatus::Ok: return 0;
    case OdeStatus::Recoverable: return 1;
    case OdeStatus::Unrecoverable: return -1;
  }
  return -1;
}

std::string cvodeFlagName(int flag) {
  // CVodeGetReturnFlagName returns a malloc'ed string
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name ? name : ("CVODE flag " + std::to_string(flag));
  std::free(name);
  return result;
}

#ifdef MYOSPACE_HAVE_KLU
// KLU with its symbolic analysis kept across restarts. CVODE initialises its linear solver
// at the first step after every CVodeReInit, and SUNDIALS' KLU then analyses the pattern and
// factors from scratch (klu_analyze + klu_factor with pivoting) instead of refactoring on the
// pivots it has (klu_refactor). The pattern never changes here, so this wrapper passes only
// the first initialisation on: on the 30-link, 144-muscle chain under 1 kHz control (a
// restart per update) the analyses and full factorisations were 14% of the run (profile:
// klu_kernel and btf), the time went from 7.6 to 6.3 s.
struct KeptKluContent {
  SUNLinearSolver klu = nullptr;
  bool initialized = false;
};

KeptKluContent* keptKlu(SUNLinearSolver s) { return static_cast<KeptKluContent*>(s->content); }

SUNLinearSolver makeKeptKlu(SUNLinearSolver klu, SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->content = new KeptKluContent{klu, false};
  s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_KLU; };
  s->ops->initialize = [](SUNLinearSolver self) -> int {
    KeptKluContent* c = keptKlu(self);
    if (c->initialized) return SUNLS_SUCCESS;
    c->initialized = true;
    return SUNLinSolInitialize(c->klu);
  };
  s->ops->setup = [](SUNLinearSolver self, SUNMatrix A) { return SUNLinSolSetup(keptKlu(self)->klu, A); };
  s->ops->solve = [](SUNLinearSolver self, SUNMatrix A, N_Vector x, N_Vector b, realtype tolerance) {
    return SUNLinSolSolve(keptKlu(self)->klu, A, x, b, tolerance);
  };
  s->ops->lastflag = [](SUNLinearSolver self) { return SUNLinSolLastFlag(keptKlu(self)->klu); };
  s->ops->free = [](SUNLinearSolver self) -> int {
    if (!self) return SUNLS_SUCCESS;
    if (self->content) {
      SUNLinSolFree(keptKlu(self)->klu);
      delete keptKlu(self);
      self->content = nullptr;
    }
    SUNLinSolFreeEmpty(self);
    return SUNLS_SUCCESS;
  };
  return s;
}
#endif

std::string jacobianMethodName(JacobianMethod method) {
  switch (method) {
    case JacobianMethod::CvodeDifferenceQuotient: return "CvodeDifferenceQuotient";
    case JacobianMethod::ColoredDifferenceQuotient: return "ColoredDifferenceQuotient";
    case JacobianMethod::Analytic: return "Analytic";
  }
  return "?";
}

}  // namespace

struct CvodeIntegrator::Impl {
  Impl(OdeSystem& system_in, const CvodeSettings& settings_in);
  ~Impl();

  void validateSettings() const;
  void setUpCvode();
  void setUpLinearSolver();
  void check(int flag, const char* call) const;
  void foldCounters();
  IntegratorStatistics readCvodeCounters() const;
  [[noreturn]] void fail(int flag, double t_fail);
  void emit(double t_output, const OutputCallback& on_output);
  void deliverOutputs(std::vector<double>::const_iterator& it,
                      std::vector<double>::const_iterator end, double up_to,
                      const OutputCallback& on_output);

  // CVODE callbacks (user_data = Impl*)
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data);
  static int jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* data,
                      N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);
  static int projection(realtype t, N_Vector y, N_Vector correction, realtype tolerance,
                        N_Vector error, void* data);
  static void errorHandler(int code, const char* module, const char* function, char* message,
                           void* data);

  OdeSystem& system;
  CvodeSettings settings;
  int n = 0;

  SUNContext context = nullptr;
  void* cvode = nullptr;
  VectorX state;            // storage of y_vector
  VectorX weights;          // storage of weights_vector
  VectorX local_errors;     // storage of errors_vector
  VectorX tolerances;       // storage of tolerances_vector (vector atol)
  VectorX boundary_state;   // scratch for integrate()'s boundary callback
  VectorX output_correction;  // scratch for projecting outputs
  N_Vector y_vector = nullptr;
  N_Vector weights_vector = nullptr;
  N_Vector errors_vector = nullptr;
  N_Vector tolerances_vector = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;

  // Jacobian machinery
  std::unique_ptr<DifferenceQuotientJacobian> quotient;  // coloured DQ (or sparse structure)
  std::vector<sunindextype> sparse_column_starts;
  std::vector<sunindextype> sparse_row_indices;
  MatrixX analytic_scratch;  // Analytic + sparse: dense J, then gathered
  // the last Jacobian's values (sparse: on the structure; dense: column-major), for reuse
  // across a restart (CvodeSettings::reuse_jacobian_across_restarts)
  std::vector<double> saved_jacobian;
  long saved_jacobian_step = -1;  // total steps when it was computed; -1: none
  bool offer_saved_jacobian = false;
  long jacobian_reuses = 0;
  long totalSteps() const {
    long steps = 0;
    if (initialized) CVodeGetNumSteps(cvode, &steps);
    return folded.steps + steps;
  }

  double t = 0;
  bool initialized = false;
  bool failed = false;

  // failure reporting
  std::string cvode_message;
  std::exception_ptr pending_exception;
  int nonfinite_component = -1;
  double nonfinite_time = 0;
  double unrecoverable_rhs_time = std::numeric_limits<double>::quiet_NaN();

  // counters
  IntegratorStatistics folded;   // CVODE's counters of earlier segments (ReInit resets them)
  long own_jacobian_rhs = 0;
  long reinitializations = 0;
  double wall_time = 0;
};

CvodeIntegrator::Impl::Impl(OdeSystem& system_in, const CvodeSettings& settings_in)
    : system(system_in), settings(settings_in), n(system_in.size()) {
  validateSettings();
  state = VectorX::Zero(n);
  weights = VectorX::Zero(n);
  local_errors = VectorX::Zero(n);
  boundary_state = VectorX::Zero(n);
  output_correction = VectorX::Zero(n);
  setUpCvode();
}

CvodeIntegrator::Impl::~Impl() {
  if (cvode) CVodeFree(&cvode);
  if (linear_solver) SUNLinSolFree(linear_solver);
  if (matrix) SUNMatDestroy(matrix);
  if (y_vector) N_VDestroy(y_vector);
  if (weights_vector) N_VDestroy(weights_vector);
  if (errors_vector) N_VDestroy(errors_vector);
  if (tolerances_vector) N_VDestroy(tolerances_vector);
  if (context) SUNContext_Free(&context);
}

void CvodeIntegrator::Impl::validateSettings() const {
  const auto bad = [](const std::string& what) {
    throw InputError("<integrator>: " + what);
  };
  const std::string tolerance_problem = checkSizeAndTolerances(
      system, settings.relative_tolerance, settings.absolute_tolerance, settings.absolute_tolerances);
  if (!tolerance_problem.empty()) bad(tolerance_problem);
  if (settings.max_order < 1 || settings.max_order > 5)
    bad("max_order = " + std::to_string(settings.max_order) + "; must be in 1..5 (BDF)");
  if (settings.max_steps <= 0)
    bad("max_steps = " + std::to_string(settings.max_steps) + "; must be > 0");
  if (settings.jacobian_update_interval <= 0 || settings.linear_setup_interval <= 0)
    bad("jacobian_update_interval = " + std::to_string(settings.jacobian_update_interval) +
        ", linear_setup_interval = " + std::to_string(settings.linear_setup_interval) +
        "; both must be > 0");
  if (!(settings.max_gamma_change > 0))
    bad("max_gamma_change = " + detail::formatNumber(settings.max_gamma_change) + "; must be > 0");
  if (settings.initial_step < 0 || settings.max_step < 0 || settings.min_step < 0)
    bad("initial_step, max_step and min_step must be >= 0 (0 = CVODE's choice)");
  if (!(settings.restart_step_fraction >= 0 && settings.restart_step_fraction <= 1))
    bad("restart_step_fraction = " + detail::formatNumber(settings.restart_step_fraction) + "; must be in [0, 1]");
  const bool sparse = settings.linear_solver == LinearSolverKind::SparseKlu;
  if (sparse && !system.hasJacobianPattern())
    bad("linear_solver = SparseKlu needs the system's Jacobian pattern");
  if (sparse && settings.jacobian == JacobianMethod::CvodeDifferenceQuotient)
    bad("linear_solver = SparseKlu needs jacobian = ColoredDifferenceQuotient or Analytic "
        "(CVODE has no sparse difference quotient)");
#ifndef MYOSPACE_HAVE_KLU
  if (sparse) bad("linear_solver = SparseKlu: this build has no KLU");
#endif
  if (settings.jacobian == JacobianMethod::ColoredDifferenceQuotient &&
      !system.hasJacobianPattern())
    bad("jacobian = ColoredDifferenceQuotient needs the system's Jacobian pattern");
  if (settings.jacobian == JacobianMethod::Analytic && !system.hasJacobian())
    bad("jacobian = Analytic needs the system's calcJacobian()");
}

void CvodeIntegrator::Impl::check(int flag, const char* call) const {
  // a setup call failing is a bug in this file or a broken SUNDIALS, not user input
  if (flag < 0) {
    const std::string message = std::string(call) + " returned " + cvodeFlagName(flag) +
                                (cvode_message.empty() ? "" : ": " + cvode_message);
    MYO_DEMAND(false, message.c_str());
  }
}

void CvodeIntegrator::Impl::setUpCvode() {
  MYO_DEMAND(SUNContext_Create(nullptr, &context) == 0 && context, "SUNContext_Create failed");
  y_vector = N_VMake_Serial(n, state.data(), context);
  weights_vector = N_VMake_Serial(n, weights.data(), context);
  errors_vector = N_VMake_Serial(n, local_errors.data(), context);
  MYO_DEMAND(y_vector && weights_vector && errors_vector, "N_VMake_Serial failed");

  cvode = CVodeCreate(CV_BDF, context);
  MYO_DEMAND(cvode, "CVodeCreate failed");
  // CVODE's messages go into our exceptions, never to stderr
  check(CVodeSetErrHandlerFn(cvode, &Impl::errorHandler, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(cvode, &Impl::rhs, 0.0, y_vector), "CVodeInit");
  check(CVodeSetUserData(cvode, this), "CVodeSetUserData");

  // tolerances: settings' vector, else the system's vector, else the scalar
  tolerances = settings.absolute_tolerances;
  if (tolerances.size() == 0) {
    tolerances = system.getAbsoluteTolerances();
    if (tolerances.size() != 0 && tolerances.size() != n)
      throw InputError("<integrator>: the system's absolute tolerances have " +
                       std::to_string(tolerances.size()) + " entries; it has " +
                       std::to_string(n) + " states");
  }
  if (tolerances.size() == n) {
    tolerances_vector = N_VMake_Serial(n, tolerances.data(), context);
    check(CVodeSVtolerances(cvode, settings.relative_tolerance, tolerances_vector),
          "CVodeSVtolerances");
  } else {
    check(CVodeSStolerances(cvode, settings.relative_tolerance, settings.absolute_tolerance),
          "CVodeSStolerances");
  }

  check(CVodeSetMaxOrd(cvode, settings.max_order), "CVodeSetMaxOrd");
  check(CVodeSetMaxNumSteps(cvode, settings.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxErrTestFails(cvode, settings.max_error_test_failures),
        "CVodeSetMaxErrTestFails");
  check(CVodeSetMaxConvFails(cvode, settings.max_convergence_failures), "CVodeSetMaxConvFails");
  if (settings.max_step > 0) check(CVodeSetMaxStep(cvode, settings.max_step), "CVodeSetMaxStep");
  if (settings.min_step > 0) check(CVodeSetMinStep(cvode, settings.min_step), "CVodeSetMinStep");
  // "t + h = t" is reported through the failure message, not as repeated warnings
  check(CVodeSetMaxHnilWarns(cvode, -1), "CVodeSetMaxHnilWarns");

  setUpLinearSolver();

  if (system.hasProjection()) {
    check(CVodeSetProjFn(cvode, &Impl::projection), "CVodeSetProjFn");
    check(CVodeSetProjErrEst(cvode, settings.project_error_estimate ? SUNTRUE : SUNFALSE),
          "CVodeSetProjErrEst");
  }
}

void CvodeIntegrator::Impl::setUpLinearSolver() {
  const bool sparse = settings.linear_solver == LinearSolverKind::SparseKlu;

  if (settings.jacobian == JacobianMethod::ColoredDifferenceQuotient || sparse) {
    const JacobianPattern pattern = system.getJacobianPattern();
    MYO_DEMAND(pattern.size() == n, "OdeSystem::getJacobianPattern(): size differs from size()");
    quotient = std::make_unique<DifferenceQuotientJacobian>(
        DifferenceQuotientJacobian::makeColored(pattern));
  }

  if (sparse) {
#ifdef MYOSPACE_HAVE_KLU
    // structure: the pattern plus the diagonal, compressed by column
    const auto& starts = quotient->getColumnStarts();
    const auto& rows = quotient->getRowIndices();
    sparse_column_starts.assign(starts.begin(), starts.end());
    sparse_row_indices.assign(rows.begin(), rows.end());
    matrix = SUNSparseMatrix(n, n, quotient->countNonzeros(), CSC_MAT, context);
    MYO_DEMAND(matrix, "SUNSparseMatrix failed");
    linear_solver = SUNLinSol_KLU(y_vector, matrix, context);
    MYO_DEMAND(linear_solver, "SUNLinSol_KLU failed");
    // AMD on A + A^T: the plant's couplings run both ways (q <-> muscle states), so the
    // structure is nearly symmetric; ~7% faster than KLU's default COLAMD in the bench
    constexpr int kKluOrderingAmd = 0;
    check(SUNLinSol_KLUSetOrdering(linear_solver, kKluOrderingAmd), "SUNLinSol_KLUSetOrdering");
    linear_solver = makeKeptKlu(linear_solver, context);
    MYO_DEMAND(linear_solver, "SUNLinSolNewEmpty failed");
    if (settings.jacobian == JacobianMethod::Analytic) analytic_scratch = MatrixX::Zero(n, n);
#endif
  } else {
    matrix = SUNDenseMatrix(n, n, context);
    MYO_DEMAND(matrix, "SUNDenseMatrix failed");
    linear_solver = SUNLinSol_Dense(y_vector, matrix, context);
    MYO_DEMAND(linear_solver, "SUNLinSol_Dense failed (a shared SUNDIALS mixed in? docs/architecture.md)");
  }
  check(CVodeSetLinearSolver(cvode, linear_solver, matrix), "CVodeSetLinearSolver");
  if (settings.jacobian != JacobianMethod::CvodeDifferenceQuotient)
    check(CVodeSetJacFn(cvode, &Impl::jacobian), "CVodeSetJacFn");
  check(CVodeSetJacEvalFrequency(cvode, settings.jacobian_update_interval),
        "CVodeSetJacEvalFrequency");
  check(CVodeSetLSetupFrequency(cvode, settings.linear_setup_interval), "CVodeSetLSetupFrequency");
  check(CVodeSetDeltaGammaMaxLSetup(cvode, settings.max_gamma_change), "CVodeSetDeltaGammaMaxLSetup");
}

int CvodeIntegrator::Impl::rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* self = static_cast<Impl*>(data);
  const int n = self->n;
  Eigen::Map<const VectorX> y_map(N_VGetArrayPointer(y), n);
  Eigen::Map<VectorX> ydot_map(N_VGetArrayPointer(ydot), n);
  OdeStatus status;
  try {
    status = self->system.calcDerivative(t, y_map, ydot_map);
  } catch (...) {
    // exceptions must not unwind through CVODE's C frames: keep it, stop CVODE
    if (!self->pending_exception) self->pending_exception = std::current_exception();
    if (std::isnan(self->unrecoverable_rhs_time)) self->unrecoverable_rhs_time = t;
    return -1;
  }
  if (status == OdeStatus::Unrecoverable && std::isnan(self->unrecoverable_rhs_time))
    self->unrecoverable_rhs_time = t;
  if (status == OdeStatus::Recoverable && self->nonfinite_component < 0)
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(ydot_map[i])) {  // the system's own finiteness check: keep the cause
        self->nonfinite_component = i;
        self->nonfinite_time = t;
        break;
      }
  if (status != OdeStatus::Ok) return toCvodeStatus(status);
  // a non-finite derivative is a recoverable failure: CVODE retries with a smaller step
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(ydot_map[i])) {
      if (self->nonfinite_component < 0) {
        self->nonfinite_component = i;
        self->nonfinite_time = t;
      }
      return 1;
    }
  return 0;
}

int CvodeIntegrator::Impl::jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jac,
                                    void* data, N_Vector, N_Vector, N_Vector) {
  auto* self = static_cast<Impl*>(data);
  const int n = self->n;
  Eigen::Map<const VectorX> y_map(N_VGetArrayPointer(y), n);
  Eigen::Map<const VectorX> fy_map(N_VGetArrayPointer(fy), n);
  const bool sparse = SUNMatGetID(jac) == SUNMATRIX_SPARSE;
  double* values = sparse ? SUNSparseMatrix_Data(jac) : SUNDenseMatrix_Data(jac);
  const size_t count = sparse ? static_cast<size_t>(SUNSparseMatrix_NNZ(jac)) : static_cast<size_t>(n) * n;
  const bool offered = self->offer_saved_jacobian;
  self->offer_saved_jacobian = false;
  if (offered && self->saved_jacobian.size() == count && self->saved_jacobian_step >= 0 &&
      self->totalSteps() - self->saved_jacobian_step < self->settings.jacobian_update_interval) {
    std::copy(self->saved_jacobian.begin(), self->saved_jacobian.end(), values);
    if (sparse) {
      std::copy(self->sparse_column_starts.begin(), self->sparse_column_starts.end(),
                SUNSparseMatrix_IndexPointers(jac));
      std::copy(self->sparse_row_indices.begin(), self->sparse_row_indices.end(), SUNSparseMatrix_IndexValues(jac));
    }
    ++self->jacobian_reuses;
    return 0;
  }
  OdeStatus status = OdeStatus::Ok;
  try {
    if (self->settings.jacobian == JacobianMethod::ColoredDifferenceQuotient) {
      // CVODE's error weights and step scale the increments, as in its own DQ
      if (CVodeGetErrWeights(self->cvode, self->weights_vector) < 0) return -1;
      double step = 0;
      if (CVodeGetCurrentStep(self->cvode, &step) < 0) return -1;
      if (sparse) {
        status = self->quotient->calc(self->system, t, y_map, fy_map, self->weights, step,
                                      SUNSparseMatrix_Data(jac));
      } else {
        Eigen::Map<MatrixX> dense(SUNDenseMatrix_Data(jac), n, n);
        status = self->quotient->calcDense(self->system, t, y_map, fy_map, self->weights, step,
                                           dense);
      }
      self->own_jacobian_rhs += self->quotient->getGroupCount();
    } else if (sparse) {
      // Analytic into a dense scratch, gathered on the structure
      self->analytic_scratch.setZero();
      status = self->system.calcJacobian(t, y_map, fy_map, self->analytic_scratch);
      double* values = SUNSparseMatrix_Data(jac);
      for (int j = 0; j < n; ++j)
        for (sunindextype k = self->sparse_column_starts[static_cast<size_t>(j)];
             k < self->sparse_column_starts[static_cast<size_t>(j) + 1]; ++k)
          values[k] = self->analytic_scratch(
              static_cast<int>(self->sparse_row_indices[static_cast<size_t>(k)]), j);
    } else {
      Eigen::Map<MatrixX> dense(SUNDenseMatrix_Data(jac), n, n);
      dense.setZero();
      status = self->system.calcJacobian(t, y_map, fy_map, dense);
    }
  } catch (...) {
    if (!self->pending_exception) self->pending_exception = std::current_exception();
    return -1;
  }
  if (sparse) {
    // SUNMatZero cleared the structure too; restore it
    std::copy(self->sparse_column_starts.begin(), self->sparse_column_starts.end(),
              SUNSparseMatrix_IndexPointers(jac));
    std::copy(self->sparse_row_indices.begin(), self->sparse_row_indices.end(),
              SUNSparseMatrix_IndexValues(jac));
  }
  if (status == OdeStatus::Ok && self->settings.reuse_jacobian_across_restarts) {
    self->saved_jacobian.assign(values, values + count);
    self->saved_jacobian_step = self->totalSteps();
  }
  return toCvodeStatus(status);
}

int CvodeIntegrator::Impl::projection(realtype t, N_Vector y, N_Vector correction,
                                      realtype tolerance, N_Vector error, void* data) {
  auto* self = static_cast<Impl*>(data);
  const int n = self->n;
  Eigen::Map<const VectorX> y_map(N_VGetArrayPointer(y), n);
  Eigen::Map<VectorX> correction_map(N_VGetArrayPointer(correction), n);
  Eigen::Map<VectorX> error_map(error ? N_VGetArrayPointer(error) : nullptr, error ? n : 0);
  try {
    return toCvodeStatus(self->system.project(t, y_map, correction_map, tolerance, error_map));
  } catch (...) {
    if (!self->pending_exception) self->pending_exception = std::current_exception();
    return -1;
  }
}

void CvodeIntegrator::Impl::errorHandler(int code, const char* module, const char* function,
                                         char* message, void* data) {
  auto* self = static_cast<Impl*>(data);
  if (code == CV_WARNING) return;  // warnings are not failures; failures carry their own
  self->cvode_message = std::string(module ? module : "CVODE") + "." +
                        (function ? function : "?") + ": " + (message ? message : "");
}

IntegratorStatistics CvodeIntegrator::Impl::readCvodeCounters() const {
  IntegratorStatistics s;
  CVodeGetNumSteps(cvode, &s.steps);
  CVodeGetNumRhsEvals(cvode, &s.rhs_evaluations);
  CVodeGetNumJacEvals(cvode, &s.jacobian_evaluations);
  CVodeGetNumLinRhsEvals(cvode, &s.jacobian_rhs_evaluations);  // CVODE's own DQ only
  CVodeGetNumLinSolvSetups(cvode, &s.linear_solver_setups);
  CVodeGetNumNonlinSolvIters(cvode, &s.newton_iterations);
  CVodeGetNumNonlinSolvConvFails(cvode, &s.newton_convergence_failures);
  CVodeGetNumErrTestFails(cvode, &s.error_test_failures);
  if (system.hasProjection()) {
    CVodeGetNumProjEvals(cvode, &s.projection_evaluations);
    CVodeGetNumProjFails(cvode, &s.projection_failures);
  }
  CVodeGetLastOrder(cvode, &s.last_order);
  CVodeGetLastStep(cvode, &s.last_step);
  return s;
}

void CvodeIntegrator::Impl::foldCounters() {
  const IntegratorStatistics current = readCvodeCounters();
  folded.steps += current.steps;
  folded.rhs_evaluations += current.rhs_evaluations;
  folded.jacobian_evaluations += current.jacobian_evaluations;
  folded.jacobian_rhs_evaluations += current.jacobian_rhs_evaluations;
  folded.linear_solver_setups += current.linear_solver_setups;
  folded.newton_iterations += current.newton_iterations;
  folded.newton_convergence_failures += current.newton_convergence_failures;
  folded.error_test_failures += current.error_test_failures;
  folded.projection_evaluations += current.projection_evaluations;
  folded.projection_failures += current.projection_failures;
  if (current.steps > 0) {
    folded.last_order = current.last_order;
    folded.last_step = current.last_step;
  }
}

void CvodeIntegrator::Impl::fail(int flag, double t_fail) {
  failed = true;
  t = t_fail;  // CVODE left the last successful step's y in y_vector (= state)

  std::string message = "CVODE failed at t = " + detail::formatNumber(t_fail) + " s with " +
                        cvodeFlagName(flag);
  if (!cvode_message.empty()) message += " (" + cvode_message + ")";

  if (!std::isnan(unrecoverable_rhs_time))
    message += "; f(t, y) failed for good at t = " + detail::formatNumber(unrecoverable_rhs_time) + " s";
  // the system's own exception, if it threw
  if (pending_exception) {
    std::exception_ptr pending = pending_exception;
    pending_exception = nullptr;
    try {
      std::rethrow_exception(pending);
    } catch (const SimulationError& error) {
      message += "; the system failed: " + std::string(error.what());
    }
    // any other exception type propagates unchanged
  }
  if (nonfinite_component >= 0)
    message += "; f(t, y) was not finite in " + system.getComponentName(nonfinite_component) +
               " at t = " + detail::formatNumber(nonfinite_time) + " s";
  // the system's own explanation (e.g. a singular mass matrix), at the last good state
  try {
    const std::string diagnosis = system.diagnoseFailure(t_fail, state);
    if (!diagnosis.empty()) message += "; " + diagnosis;
  } catch (const std::exception& error) {
    message += "; diagnosing the failure failed: " + std::string(error.what());
  }

  // the components with the largest weighted local error: the ones failing the step
  // (none before a first step: at CV_FIRST_RHSFUNC_ERR CVODE has no estimate to report)
  if (flag != CV_FIRST_RHSFUNC_ERR && CVodeGetEstLocalErrors(cvode, errors_vector) >= 0 &&
      CVodeGetErrWeights(cvode, weights_vector) >= 0) {
    VectorX weighted = (local_errors.array() * weights.array()).abs();
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    const int shown = std::max(0, std::min(settings.reported_components, n));
    std::partial_sort(order.begin(), order.begin() + shown, order.end(), [&](int a, int b) {
      return weighted[a] > weighted[b] || (std::isnan(weighted[a]) && !std::isnan(weighted[b]));
    });
    int listed = 0;
    for (int k = 0; k < shown; ++k) {
      const int i = order[static_cast<size_t>(k)];
      if (!(weighted[i] != 0)) continue;  // zero: no estimate, or not this component
      message += listed++ ? "," : "; largest weighted local errors:";
      message += " " + system.getComponentName(i) + " = " +
                 detail::formatNumber(state[i]) + " (error " +
                 detail::formatNumber(local_errors[i]) + ", weighted " +
                 detail::formatNumber(weighted[i]) + ")";
    }
  }
  message += "; jacobian = " + jacobianMethodName(settings.jacobian);
  throw SimulationError(message);
}

void CvodeIntegrator::Impl::emit(double t_output, const OutputCallback& on_output) {
  if (system.hasProjection() && settings.project_outputs) {
    // CVODE's default projection tolerance (epsProj = 0.1 in the weighted RMS norm)
    constexpr double kOutputProjectionTolerance = 0.1;
    output_correction.setZero();
    Eigen::Map<VectorX> no_error(nullptr, 0);
    const OdeStatus status =
        system.project(t_output, state, output_correction, kOutputProjectionTolerance, no_error);
    if (status != OdeStatus::Ok)
      throw SimulationError("projection of the output state at t = " +
                            detail::formatNumber(t_output) + " s failed");
    state += output_correction;
  }
  if (on_output) on_output(t_output, state);
}

void CvodeIntegrator::Impl::deliverOutputs(std::vector<double>::const_iterator& it,
                                           std::vector<double>::const_iterator end,
                                           double up_to, const OutputCallback& on_output) {
  for (; it != end && *it <= up_to; ++it) emit(*it, on_output);
}

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const CvodeSettings& settings)
    : m_impl(std::make_unique<Impl>(system, settings)) {}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reinitialize(double t, const ConstVectorRef& y) {
  Impl& impl = *m_impl;
  MYO_DEMAND(y.size() == impl.n, "CvodeIntegrator::reinitialize: state size differs from the system's");
  // the step CVODE would have taken next, for the restart's first step
  double next_step = 0;
  if (impl.initialized && impl.settings.restart_step_fraction > 0) CVodeGetCurrentStep(impl.cvode, &next_step);
  if (impl.initialized) impl.foldCounters();
  impl.state = y;
  impl.check(CVodeReInit(impl.cvode, t, impl.y_vector), "CVodeReInit");
  // else the settings' first step (0 asks CVODE to estimate it)
  impl.check(CVodeSetInitStep(impl.cvode, next_step > 0 ? impl.settings.restart_step_fraction * next_step
                                                         : impl.settings.initial_step),
             "CVodeSetInitStep");
  impl.offer_saved_jacobian = impl.settings.reuse_jacobian_across_restarts && impl.saved_jacobian_step >= 0;
  impl.t = t;
  impl.initialized = true;
  impl.failed = false;
  impl.pending_exception = nullptr;
  impl.nonfinite_component = -1;
  impl.unrecoverable_rhs_time = std::numeric_limits<double>::quiet_NaN();
  impl.cvode_message.clear();
  ++impl.reinitializations;
}

void CvodeIntegrator::advanceTo(double t_stop, const std::vector<double>& output_times,
                                const OutputCallback& on_output) {
  Impl& impl = *m_impl;
  MYO_DEMAND(impl.initialized, "CvodeIntegrator::advanceTo before reinitialize()");
  MYO_DEMAND(!impl.failed, "CvodeIntegrator::advanceTo after a failure without reinitialize()");
  MYO_DEMAND(t_stop >= impl.t, "CvodeIntegrator::advanceTo: t_stop is behind the current time");
  const auto start = std::chrono::steady_clock::now();
  struct WallClock {  // adds the elapsed time however advanceTo ends
    double& total;
    std::chrono::steady_clock::time_point start;
    ~WallClock() {
      total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } wall_clock{impl.wall_time, start};

  const double roundoff = timeRoundoff(impl.t, t_stop);
  auto it = std::upper_bound(output_times.begin(), output_times.end(), impl.t + roundoff);
  const auto end = output_times.end();

  // an interval below CVODE's resolution: nothing to integrate
  if (t_stop - impl.t <= roundoff) {
    impl.t = t_stop;
    impl.deliverOutputs(it, end, t_stop + roundoff, on_output);
    return;
  }

  // One internal step at a time toward t_stop, and the outputs that fall in each step from
  // CVODE's dense output (CVodeGetDky) without stopping there: the steps CVODE takes depend
  // on t_stop (a boundary or the end) and the tolerances only, never on the output times
  // (CV_NORMAL toward each output would let the first output bound CVODE's initial step).
  // CVODE reads tout only on its first call after a (re)start, to bound its initial step:
  // the step limit (else the stop time) gives it a scale that does not depend on outputs
  impl.check(CVodeSetStopTime(impl.cvode, t_stop), "CVodeSetStopTime");
  const realtype tout = impl.settings.max_step > 0 ? std::min(t_stop, impl.t + impl.settings.max_step) : t_stop;
  realtype t_returned = impl.t;
  long steps_since_output = 0;
  for (;;) {
    const int flag = CVode(impl.cvode, tout, impl.y_vector, &t_returned, CV_ONE_STEP);
    if (flag < 0) impl.fail(flag, t_returned);
    impl.t = t_returned;
    const bool at_stop = flag == CV_TSTOP_RETURN || t_returned >= t_stop - roundoff;
    bool emitted = false;
    for (; it != end && *it < t_stop - roundoff && *it <= t_returned; ++it) {
      impl.check(CVodeGetDky(impl.cvode, *it, 0, impl.y_vector), "CVodeGetDky");
      impl.emit(*it, on_output);
      emitted = true;
    }
    if (at_stop) break;
    steps_since_output = emitted ? 0 : steps_since_output + 1;
    if (steps_since_output > impl.settings.max_steps) {
      impl.check(CVodeGetDky(impl.cvode, t_returned, 0, impl.y_vector), "CVodeGetDky");
      impl.fail(CV_TOO_MUCH_WORK, t_returned);
    }
  }
  // the state at the stop time itself (the outputs above overwrote y_vector)
  impl.check(CVodeGetDky(impl.cvode, t_stop, 0, impl.y_vector), "CVodeGetDky");
  impl.t = t_stop;
  impl.deliverOutputs(it, end, t_stop + roundoff, on_output);
}

void CvodeIntegrator::integrate(double t0, const ConstVectorRef& y0, double t_end,
                                const std::vector<double>& output_times,
                                const std::vector<double>& boundary_times,
                                const OutputCallback& on_output,
                                const BoundaryCallback& on_boundary) {
  MYO_DEMAND(t_end >= t0, "CvodeIntegrator::integrate: t_end < t0");
  MYO_DEMAND(std::is_sorted(output_times.begin(), output_times.end()) &&
                 std::is_sorted(boundary_times.begin(), boundary_times.end()),
             "CvodeIntegrator::integrate: output and boundary times must be sorted");
  Impl& impl = *m_impl;
  reinitialize(t0, y0);

  // outputs at t0 itself
  const double roundoff0 = timeRoundoff(t0, t0);
  auto it = std::lower_bound(output_times.begin(), output_times.end(), t0 - roundoff0);
  impl.deliverOutputs(it, output_times.end(), t0 + roundoff0, on_output);

  for (double boundary : boundary_times) {
    // boundaries outside (t, t_end), and duplicates, are no boundaries
    const double roundoff = timeRoundoff(boundary, t_end);
    if (boundary <= impl.t + roundoff || boundary >= t_end - roundoff) continue;
    advanceTo(boundary, output_times, on_output);
    impl.boundary_state = impl.state;
    if (on_boundary) on_boundary(boundary, impl.boundary_state);
    MYO_DEMAND(impl.boundary_state.size() == impl.n, "BoundaryCallback resized the state");
    reinitialize(boundary, impl.boundary_state);
  }
  advanceTo(t_end, output_times, on_output);
}

double CvodeIntegrator::getTime() const { return m_impl->t; }

const VectorX& CvodeIntegrator::getState() const { return m_impl->state; }

IntegratorStatistics CvodeIntegrator::getStatistics() const {
  const Impl& impl = *m_impl;
  IntegratorStatistics s = impl.folded;
  if (impl.initialized) {
    const IntegratorStatistics current = impl.readCvodeCounters();
    s.steps += current.steps;
    s.rhs_evaluations += current.rhs_evaluations;
    s.jacobian_evaluations += current.jacobian_evaluations;
    s.jacobian_rhs_evaluations += current.jacobian_rhs_evaluations;
    s.linear_solver_setups += current.linear_solver_setups;
    s.newton_iterations += current.newton_iterations;
    s.newton_convergence_failures += current.newton_convergence_failures;
    s.error_test_failures += current.error_test_failures;
    s.projection_evaluations += current.projection_evaluations;
    s.projection_failures += current.projection_failures;
    if (current.steps > 0) {
      s.last_order = current.last_order;
      s.last_step = current.last_step;
    }
  }
  s.jacobian_rhs_evaluations += impl.own_jacobian_rhs;
  // CVODE counts its requests; the ones answered with a saved Jacobian computed none
  s.jacobian_reuses = impl.jacobian_reuses;
  s.jacobian_evaluations -= impl.jacobian_reuses;
  s.reinitializations = impl.reinitializations;
  s.wall_time = impl.wall_time;
  return s;
}

int CvodeIntegrator::getJacobianGroupCount() const {
  const Impl& impl = *m_impl;
  switch (impl.settings.jacobian) {
    case JacobianMethod::CvodeDifferenceQuotient: return impl.n;
    case JacobianMethod::ColoredDifferenceQuotient: return impl.quotient->getGroupCount();
    case JacobianMethod::Analytic: return 0;
  }
  return 0;
}

const CvodeSettings& CvodeIntegrator::getSettings() const { return m_impl->settings; }

bool CvodeIntegrator::isSparseKluAvailable() {
#ifdef MYOSPACE_HAVE_KLU
  return true;
#else
  return false;
#endif
}

std::vector<double> CvodeIntegrator::makeUniformTimes(double t0, double t_end, double rate) {
  MYO_DEMAND(rate > 0 && t_end >= t0, "makeUniformTimes: need rate > 0 and t_end >= t0");
  constexpr double kSampleSlack = 1e-9;  // a sample this close (in periods) to t_end counts
  const long count = static_cast<long>(std::floor((t_end - t0) * rate + kSampleSlack));
  std::vector<double> times;
  times.reserve(static_cast<size_t>(count) + 1);
  for (long k = 0; k <= count; ++k) times.push_back(std::min(t0 + static_cast<double>(k) / rate, t_end));
  return times;
}

}  // namespace myospace
