#pragma once
/// @file rosenbrock_integrator.h
/// A linearly implicit integrator for closed-loop runs: ROS2, the two-stage Rosenbrock-W
/// method of Verwer et al. (1999), with an embedded first-order error estimate, steps
/// aligned with the boundaries (control updates), and one Jacobian and one factorisation
/// of W = I - gamma h J kept for many steps.
///
/// One step of size h from (t, y), with f0 = f(t, y) and f_t = df/dt there:
///   W k1 = f0 + gamma h f_t
///   W k2 = f(t + h, y + h k1) - 2 k1 - gamma h f_t
///   y+   = y + 3/2 h k1 + 1/2 h k2          (order 2)
///   e    = y+ - (y + h k1) = h/2 (k1 + k2)  (the error of the order-1 solution)
/// with gamma = 1 + 1/sqrt(2) (L-stable when W holds the exact Jacobian). The order
/// conditions hold for any matrix in W (a W-method): the Jacobian may be old, or computed
/// at another step size, without losing the order; only stability and the error constant
/// depend on it. So the Jacobian is computed rarely: at the start, every
/// jacobian_update_interval steps, and after a rejected step when it is older than 20 steps
/// (or at the second rejection in a row); W is refactored only when the Jacobian changes or
/// the step moves by more than 10% from the step it was factored for.
///
/// f_t comes from a forward difference with the Jacobian; where f reads t at all (a
/// feed-forward signal, a prescribed motion) it is renewed at every step. Without it the
/// method loses its accuracy on stiff components forced in time (the Prothero-Robinson
/// problem); under a zero-order hold it is exactly zero.
///
/// The error estimate is not filtered through W^-1 (as some stiff codes do): on a stiff
/// component forced in time the filter hid errors 5e4 times the tolerance (tests).
///
/// Why it suits closed-loop runs: a control update with a zero-order hold makes f jump,
/// and a multistep method (CVODE's BDF) must restart there: its first steps are at order
/// 1 and short, and each restart refactors its Newton matrix. A one-step method has no
/// history to lose: at a boundary it goes on with the same step size, Jacobian and W, and
/// it never iterates (no Newton). What it gives up is order: at equal tolerance its error
/// is larger and its steps shorter than BDF's where the solution is smooth (measured on the
/// reach, the chain and Fig 9: docs/architecture.md).
///
/// Step size: the local error test is CVODE's (weighted RMS norm, weights 1 / (rtol |y| +
/// atol_i), accepted when <= 1); a rejected step shrinks h by 0.9 / sqrt(err) (at least
/// 1/5); after an accepted step h grows only where the estimate allows at least 1.5x (at
/// most 2x), so that it changes (and W is refactored) seldom. Every segment between two
/// boundaries is cut into equal steps of at most h, so the steps of a periodic schedule
/// repeat and W with them.
///
/// Between steps, outputs come from the cubic Hermite interpolant of (y, f) at both ends
/// (order 3, above the method's 2), projected onto the constraints when the system has
/// them; every accepted step is projected (OdeSystem::project).
///
/// References:
/// - Verwer, Spee, Blom, Hundsdorfer (1999), "A second-order Rosenbrock method applied to
///   photochemical dispersion problems", SIAM J. Sci. Comput. 20(4):1456-1480,
///   doi:10.1137/S1064827597326651 (ROS2, its W-method property, gamma).
/// - Hairer, Wanner (1996), Solving Ordinary Differential Equations II, Sect. IV.7
///   (Rosenbrock and W-methods, step size control).

#include <memory>
#include <vector>

#include "common/math.h"
#include "sim/integrator.h"
#include "sim/ode_system.h"

namespace myospace {

/// Settings of the Rosenbrock integrator. Times in s; tolerances in each state's units.
struct RosenbrockSettings {
  double relative_tolerance = 1e-4;  ///< dimensionless, > 0.
  double absolute_tolerance = 1e-4;  ///< scalar atol, used when no vector is given.
  /// Per-component atol (size n); overrides OdeSystem::getAbsoluteTolerances(), which
  /// overrides the scalar.
  VectorX absolute_tolerances;
  /// s, largest step (> 0), and the first step tried.
  double max_step = 0.01;
  /// s; a step that must shrink below it ends the run with a SimulationError. 0: 1e-12 s.
  double min_step = 0;
  /// Most steps between two outputs or boundaries.
  long max_steps = 100000;
  /// Most accepted steps between two Jacobians (> 0). The Jacobian is also renewed after a
  /// rejected step, when it is older than that step.
  long jacobian_update_interval = 100;
  /// Project interpolated output states onto the constraints (step ends are projected).
  bool project_outputs = true;
  /// How many state components a failure message names (largest weighted error).
  int reported_components = 3;
};

/// ROS2 integrator of an OdeSystem with a Jacobian pattern and calcJacobian() (KLU on the
/// pattern where the build has it, else a dense LU). See the file comment. One per
/// simulation; not thread-safe.
class RosenbrockIntegrator : public Integrator {
 public:
  /// @throws InputError for inconsistent settings (tolerances <= 0, max_step <= 0, a
  ///   system without calcJacobian(), ...).
  RosenbrockIntegrator(OdeSystem& system, const RosenbrockSettings& settings = RosenbrockSettings());
  ~RosenbrockIntegrator() override;
  RosenbrockIntegrator(const RosenbrockIntegrator&) = delete;
  RosenbrockIntegrator& operator=(const RosenbrockIntegrator&) = delete;

  void integrate(double t0, const ConstVectorRef& y0, double t_end, const std::vector<double>& output_times,
                 const std::vector<double>& boundary_times, const OutputCallback& on_output,
                 const BoundaryCallback& on_boundary = nullptr) override;
  double getTime() const override;
  const VectorX& getState() const override;
  IntegratorStatistics getStatistics() const override;
  const RosenbrockSettings& getSettings() const;

  /// gamma of ROS2: 1 + 1/sqrt(2).
  static double gamma();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myospace
