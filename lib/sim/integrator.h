#pragma once
/// @file integrator.h
/// What the simulation asks of an integrator of an OdeSystem (ode_system.h), whichever
/// method it uses: integrate from (t0, y0) to t_end with outputs at given times, stopping
/// exactly at boundary times (input discontinuities, control updates) and letting a
/// callback change the state and the inputs there; counters of the work done.
///
/// Two implementations:
/// - CvodeIntegrator (cvode_integrator.h): CVODE's variable-order BDF with Newton
///   iterations and error control; every boundary restarts it (order 1, new history).
/// - RosenbrockIntegrator (rosenbrock_integrator.h): a two-stage linearly implicit
///   (Rosenbrock-W) method of order 2 with an embedded error estimate, steps aligned with
///   the boundaries and one Jacobian kept for many steps; a boundary costs nothing.
/// No SUNDIALS type appears here.

#include <functional>
#include <vector>

#include "common/math.h"
#include "sim/ode_system.h"

namespace myospace {

/// Work counters, cumulative since construction (across restarts).
struct IntegratorStatistics {
  long steps = 0;                        ///< internal steps taken (accepted).
  long rhs_evaluations = 0;              ///< f evaluations by steps and Newton iterations.
  long jacobian_evaluations = 0;         ///< Jacobians computed.
  long jacobian_reuses = 0;              ///< restarts that reused the last Jacobian instead.
  long jacobian_rhs_evaluations = 0;     ///< f evaluations spent on difference quotients.
  long linear_solver_setups = 0;         ///< factorisations of I - gamma J (or I - gamma h J).
  long newton_iterations = 0;            ///< nonlinear (Newton) iterations (none in a Rosenbrock method).
  long newton_convergence_failures = 0;  ///< Newton iterations that did not converge.
  long error_test_failures = 0;          ///< steps rejected by the local error test.
  long projection_evaluations = 0;       ///< calls of OdeSystem::project().
  long projection_failures = 0;          ///< projection failures.
  long reinitializations = 0;            ///< restarts at boundaries (the start included).
  double wall_time = 0;                  ///< s spent integrating.
  int last_order = 0;                    ///< order of the last step's method.
  double last_step = 0;                  ///< s, size of the last step.

  /// All f evaluations: rhs_evaluations + jacobian_rhs_evaluations.
  long getTotalRhsEvaluations() const { return rhs_evaluations + jacobian_rhs_evaluations; }
};

/// Receives the state at an output time. y is valid only during the call.
using OutputCallback = std::function<void(double t, const VectorX& y)>;
/// Called at a boundary time with the state reached (left limit); may change the state
/// (an impulse) and whatever inputs the system reads. Integration goes on from there.
using BoundaryCallback = std::function<void(double t, VectorX& y)>;

/// An integrator of an OdeSystem (see the file comment).
class Integrator {
 public:
  virtual ~Integrator() = default;

  /// Integrates from (t0, y0) to t_end: emits on_output at every output time in
  /// [t0, t_end], and at every boundary time b in (t0, t_end) stops exactly at b, emits
  /// the outputs up to b, calls on_boundary(b, y) and goes on from (b, y). So
  /// discontinuities of inputs at the boundaries are never stepped across.
  /// @pre output_times and boundary_times sorted ascending.
  /// @throws SimulationError on a numerical failure (naming the time and the state
  ///   components concerned); the outputs already delivered stand.
  virtual void integrate(double t0, const ConstVectorRef& y0, double t_end,
                         const std::vector<double>& output_times,
                         const std::vector<double>& boundary_times, const OutputCallback& on_output,
                         const BoundaryCallback& on_boundary = nullptr) = 0;

  /// Current time, s.
  virtual double getTime() const = 0;
  /// Current state (size n).
  virtual const VectorX& getState() const = 0;
  /// Counters so far.
  virtual IntegratorStatistics getStatistics() const = 0;
};

}  // namespace myospace
