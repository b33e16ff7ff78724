#pragma once
/// @file cvode_integrator.h
/// A generic stiff integrator over CVODE (SUNDIALS 6): variable-order BDF with Newton
/// iterations, optional projection onto a constraint manifold, integration to boundary
/// times that are never stepped across (input discontinuities), output at arbitrary
/// times by CVODE's dense output, counters, and failures turned into SimulationError
/// messages that name the time, the CVODE flag and the worst state components.
///
/// Jacobian strategies (CvodeSettings::jacobian) for the Newton matrix I - gamma J:
/// - CvodeDifferenceQuotient: CVODE's internal dense difference quotient; n right-hand
///   side evaluations per Jacobian. The baseline, needs nothing from the system.
/// - ColoredDifferenceQuotient: the same difference quotient (same increments), but
///   structurally orthogonal columns of the system's JacobianPattern are perturbed
///   together (Curtis, Powell & Reid 1974), so one evaluation per column group.
///   The number of groups can never be smaller than the largest number of nonzeros in a
///   row. In a musculoskeletal plant the accelerations u' read every q, u and every
///   fibre length l_M (through the tendon forces) but no activation (with elastic
///   tendons), so colouring reaches 2 nu + r_e groups instead of n = 2 nu + 2 r_e: it
///   pairs each activation column with another muscle's fibre-length column. It pays
///   off most when every row is sparse (banded or block systems: a handful of groups).
/// - Analytic: the system's calcJacobian() (which may itself combine analytic blocks
///   with difference quotients of cheaper sub-functions).
///
/// Linear solvers (CvodeSettings::linear_solver): Dense (SUNDIALS' dense LU, O(n^3) per
/// factorisation) or SparseKlu (KLU on the system's pattern plus the diagonal, with
/// fill-reducing ordering; requires a pattern and a Jacobian method other than
/// CvodeDifferenceQuotient).
///
/// Which to pick (measured with bench/cvode_bench.cpp on a plant-shaped system: 30
/// degrees of freedom and 144 two-state muscles, n = 348, f ~ 60-100 us, rtol 1e-6, 1 s
/// of motion: ~1100 steps, ~200 factorisations, ~20 Jacobians; wall times on the shared,
/// loaded 2-core machine, so compare them with each other only):
///   CvodeDifferenceQuotient + Dense    ~10 s    (348 f per Jacobian)
///   ColoredDifferenceQuotient + Dense  ~10 s    (204 f per Jacobian)
///   ColoredDifferenceQuotient + KLU    ~1.5 s
///   Analytic (structured) + Dense      ~11 s    (60 f + per-muscle work per Jacobian)
///   Analytic (structured) + KLU        ~1.2 s   (~1.0 s with jacobian_update_interval
///                                                200 and max_gamma_change 1)
/// SUNDIALS' dense LU is unblocked and costs ~50 ms per factorisation at n = 348 here
/// (Eigen's blocked LU ~17 ms, KLU on the arrow pattern ~2-4 ms): at n ~ 100..500 the
/// factorisations, not the Jacobians, dominate a dense solve. So for the plant: declare
/// the pattern, supply the structured Jacobian (q, u columns by differences, muscle
/// columns from each muscle alone and M^-1 L^T df_T), and use SparseKlu. KLU wins 2.5x
/// at n = 100 (10 dof, 40 muscles) and ~14x at n = 500 (40 dof, 210 muscles).
///
/// The header exposes no SUNDIALS type. One integrator per simulation; not thread-safe.
///
/// References:
/// - Hindmarsh et al. (2005), "SUNDIALS: Suite of nonlinear and differential/algebraic
///   equation solvers", ACM TOMS 31(3):363-396, doi:10.1145/1089014.1089020.
/// - Curtis, Powell, Reid (1974), J. Inst. Maths Applics 13:117-119 (column groups).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/math.h"
#include "sim/integrator.h"
#include "sim/ode_system.h"

namespace myospace {

/// How the Newton iteration's Jacobian is formed (see the file comment).
enum class JacobianMethod {
  CvodeDifferenceQuotient,    ///< CVODE's internal dense difference quotient (n evaluations).
  ColoredDifferenceQuotient,  ///< one evaluation per column group of the system's pattern.
  Analytic,                   ///< OdeSystem::calcJacobian().
};

/// Linear solver of the Newton iteration.
enum class LinearSolverKind {
  Dense,      ///< SUNDIALS dense LU with partial pivoting.
  SparseKlu,  ///< KLU sparse LU (SuiteSparse) on the system's Jacobian pattern.
};

/// Integrator settings. Times in s; tolerances in the units of each state component.
struct CvodeSettings {
  double relative_tolerance = 1e-6;  ///< dimensionless, > 0.
  double absolute_tolerance = 1e-8;  ///< scalar atol, used when no vector is given.
  /// Per-component atol (size n); overrides OdeSystem::getAbsoluteTolerances(), which
  /// overrides the scalar.
  VectorX absolute_tolerances;
  double initial_step = 0;  ///< s; 0 lets CVODE estimate it.
  double max_step = 0;      ///< s; 0 = unlimited.
  double min_step = 0;      ///< s; 0 = none.
  int max_order = 5;        ///< BDF order limit, 1..5.
  long max_steps = 20000;   ///< max internal steps to reach one output or stop time.
  int max_error_test_failures = 7;    ///< per step (CVODE default).
  int max_convergence_failures = 10;  ///< per step (CVODE default).
  /// Max steps between Jacobian evaluations (CVodeSetJacEvalFrequency; CVODE's default
  /// 51). The Newton matrix is refactored with the current gamma in between. A larger
  /// value saves Jacobians where they are expensive and the dynamics change slowly.
  long jacobian_update_interval = 51;
  /// Max steps between refactorisations of I - gamma J (CVodeSetLSetupFrequency;
  /// CVODE's default 20).
  long linear_setup_interval = 20;
  /// After a restart (reinitialize()), answer CVODE's first Jacobian request with the last
  /// Jacobian computed, if it is younger than jacobian_update_interval steps: CVODE's own
  /// reuse rule, kept across restarts. A restart forgets the BDF history, not the system;
  /// where restarts come every few steps (control updates with their zero-order hold) this
  /// saves one Jacobian per restart (the 3 s reach at 200 Hz: 600 Jacobians -> 13, wall
  /// 0.22 -> 0.09 s, same accuracy). A Newton failure still gets a fresh one. Off by
  /// default: after a large input step the old Jacobian costs Newton iterations; the
  /// simulation turns it on for its control updates.
  bool reuse_jacobian_across_restarts = false;
  /// After a restart, start with this fraction of the step CVODE would have taken next
  /// (CVodeGetCurrentStep before the restart) instead of CVODE's own estimate, which costs
  /// about two right-hand sides per restart and starts far below the step the solution
  /// allows. 0 (default): CVODE's estimate. The restart is at order 1, whose error at a
  /// given step is larger than the previous order's: measured on the reach (600 restarts),
  /// 0.25 keeps the hand within 1.2e-6 m of CVODE's estimate's accuracy against a 1e-10 run
  /// (1.82e-5 against 1.70e-5 m) with 26% fewer right-hand sides; 0.5 and 1 took more
  /// rejected steps and were 3x less accurate. A first step beyond the next boundary is
  /// cut to it by the stop time.
  double restart_step_fraction = 0;
  /// Refactor I - gamma J when gamma = h * (BDF coefficient) changed by more than this
  /// fraction since the last factorisation (CVodeSetDeltaGammaMaxLSetup; CVODE's default
  /// 0.3). Larger: fewer factorisations, more Newton iterations (bench: 1.0 saves ~15%
  /// with KLU on the plant-shaped system).
  double max_gamma_change = 0.3;
  JacobianMethod jacobian = JacobianMethod::CvodeDifferenceQuotient;
  LinearSolverKind linear_solver = LinearSolverKind::Dense;
  /// Also project the local error estimate onto the manifold (CVodeSetProjErrEst).
  bool project_error_estimate = true;
  /// Project output states too: CVODE's dense output is a polynomial between steps and
  /// leaves the manifold there by about the local error (only with a projection).
  bool project_outputs = true;
  /// How many state components the failure message names (largest weighted error).
  int reported_components = 3;
};

/// CVODE BDF/Newton integrator of an OdeSystem. See the file comment.
class CvodeIntegrator : public Integrator {
 public:
  /// Sets up CVODE for the system (which must outlive the integrator).
  /// @throws InputError for inconsistent settings (tolerances <= 0, a sparse solver
  ///   without a pattern, an Analytic method without calcJacobian, ...).
  CvodeIntegrator(OdeSystem& system, const CvodeSettings& settings = CvodeSettings());
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// (Re)starts the integration at (t, y): CVODE forgets its history (order 1, new
  /// initial step). Call it after any change of the system's inputs that makes f
  /// discontinuous in t, or after changing y.
  /// @pre y.size() == system size.
  void reinitialize(double t, const ConstVectorRef& y);

  /// Integrates from getTime() to exactly t_stop without stepping past it (CVODE stop
  /// time), keeping CVODE's history (no restart). Calls on_output for every time of
  /// output_times (sorted ascending) in (getTime(), t_stop], with y from CVODE's dense
  /// output: CVODE takes one step at a time toward t_stop (CV_ONE_STEP) and the outputs
  /// inside each step are interpolated (CVodeGetDky), so the steps do not depend on the
  /// output times. settings.max_steps bounds the steps between two outputs.
  /// @pre reinitialize() was called, t_stop >= getTime().
  /// @throws SimulationError on CVODE failure; the state and time stay at the last
  ///   successful step and outputs already delivered stand. Call reinitialize() before
  ///   going on.
  void advanceTo(double t_stop, const std::vector<double>& output_times = {},
                 const OutputCallback& on_output = nullptr);

  /// Integrates from (t0, y0) to t_end: restarts at t0, emits on_output at every output
  /// time in [t0, t_end], and at every boundary time b in (t0, t_end) stops exactly at b,
  /// emits outputs up to b, calls on_boundary(b, y) and restarts from (b, y). So
  /// discontinuities of inputs at the boundaries are never stepped across.
  /// @pre output_times and boundary_times sorted ascending.
  /// @throws SimulationError as advanceTo().
  void integrate(double t0, const ConstVectorRef& y0, double t_end,
                 const std::vector<double>& output_times,
                 const std::vector<double>& boundary_times, const OutputCallback& on_output,
                 const BoundaryCallback& on_boundary = nullptr) override;

  /// Current time, s (after the last advanceTo, or of the last successful step).
  double getTime() const override;
  /// Current state (size n).
  const VectorX& getState() const override;
  /// Counters so far.
  IntegratorStatistics getStatistics() const override;
  /// Number of f evaluations one ColoredDifferenceQuotient Jacobian costs (column
  /// groups), or n for the other methods' difference quotients, 0 for Analytic.
  int getJacobianGroupCount() const;
  const CvodeSettings& getSettings() const;
  /// True if this build has the KLU sparse solver (LinearSolverKind::SparseKlu).
  static bool isSparseKluAvailable();

  /// Times t0, t0 + 1/rate, ... up to t_end (included when within 1e-9 of a sample),
  /// computed as t0 + k / rate (no accumulated round-off).
  /// @pre rate > 0 (1/s), t_end >= t0.
  static std::vector<double> makeUniformTimes(double t0, double t_end, double rate);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myospace
