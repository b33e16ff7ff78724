#pragma once
/// @file simulation.h
/// The embedding API for running a scenario: build a Simulation from a Model and a
/// Scenario (read from XML or built in code), run it, and read the trajectory and the
/// integrator's counters from memory. This header exposes no Simbody or SUNDIALS type.
///
/// Run:
///  1. the initial state: coordinates and speeds from the scenario (else the model's
///     defaults), projected onto the constraints; activations from the scenario (else the
///     excitation at the start time); fibre lengths by static fibre-tendon equilibrium;
///  2. CVODE (BDF, Newton) from start to end, stopping and restarting at every input
///     discontinuity (excitation steps and corners, force windows);
///  3. rows at the output rate from CVODE's dense output, each handed to a TrajectorySink
///     (io/trajectory.h) as soon as it is computed: a file writer streams them to disk,
///     so a long run at a high rate holds no rows in memory; run() without a sink keeps
///     them in the Trajectory it returns.
/// A CVODE failure ends the run: the rows up to the failure are kept, the result is
/// marked incomplete and the failure message (time, CVODE flag, worst state components)
/// is in Trajectory::failure (the sink's end()).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/trajectory.h"
#include "model/model.h"
#include "model/scenario.h"

namespace myospace {

/// Work counters of one run.
struct RunStatistics {
  long steps = 0;                        ///< internal integrator steps
  long rhs_evaluations = 0;              ///< right-hand sides for steps and Newton iterations
  long jacobian_evaluations = 0;         ///< Jacobians formed
  long jacobian_rhs_evaluations = 0;     ///< right-hand sides spent on Jacobians
  long newton_iterations = 0;
  long newton_convergence_failures = 0;
  long error_test_failures = 0;
  long restarts = 0;                     ///< integration boundaries (restarts), the first included
  bool restarts_at_boundaries = true;    ///< false for ROS2, which goes on across its boundaries
  double wall_seconds = 0;               ///< wall time of the integration (with outputs and control updates)
  double simulated_seconds = 0;          ///< end - start reached
  /// Where the wall time went, s: right-hand sides (outside Jacobians) in the skeleton
  /// (state, torques, forward dynamics), the muscle paths (with wrapping) and the muscles;
  /// the Jacobians as a whole; the output rows (evaluation and the sink). The rest of
  /// wall_seconds is the integrator itself (the linear solves, Newton, error control).
  double skeleton_seconds = 0, paths_seconds = 0, muscles_seconds = 0, jacobian_seconds = 0, output_seconds = 0;
  /// The task-level controller's updates, s (zero without one): the posture gradient, the
  /// operational-space terms with the servos, the activation solve with the muscle gains,
  /// and the excitation synthesis; the plant evaluation an update starts with is counted
  /// in the plant's stages above.
  double posture_gradient_seconds = 0, operational_space_seconds = 0, activation_solve_seconds = 0,
         excitation_seconds = 0;
  double controlSeconds() const {
    return posture_gradient_seconds + operational_space_seconds + activation_solve_seconds + excitation_seconds;
  }

  /// One line for people: "steps 812, rhs 1650 (+ 240 for 12 Jacobians), ...".
  std::string summary() const;
  /// One line of time shares: "time: skeleton 31%, paths 22%, ...".
  std::string profile() const;
};

/// How a run handed to a sink ended.
struct RunOutcome {
  std::vector<std::string> columns;  ///< not including "time"
  size_t rows = 0;
  bool complete = true;  ///< false: stopped early, `failure` says why
  std::string failure;
};

/// Called after each output row: simulated time reached, end time, wall seconds so far.
using ProgressCallback = std::function<void(double t, double t_end, double wall_seconds)>;

class Simulation {
 public:
  /// Checks the scenario against the model (every muscle, coordinate, body and station
  /// it names must exist) and builds the plant and integrator.
  /// @throws InputError naming the scenario's file, line and element for a name the model
  ///   lacks or a value out of range.
  Simulation(const Model& model, const Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs the scenario. On a numerical failure the trajectory holds the rows up to it and
  /// is marked incomplete (complete == false, failure set); no exception.
  /// @throws SimulationError only if the initial state cannot be built (equilibrium).
  Trajectory run(const ProgressCallback& progress = nullptr);
  /// Runs the scenario handing the columns, each row as it is computed, and the outcome
  /// to `sink` (begin, addRow..., end; on a numerical failure end(false, why) after the
  /// rows up to it). Keeps no rows. An exception from the sink or the progress callback
  /// ends the run without end(), so a file sink leaves no file.
  /// @throws SimulationError only if the initial state cannot be built (equilibrium).
  RunOutcome run(TrajectorySink& sink, const ProgressCallback& progress = nullptr);

  // ---- stepping with live changes (myospace interactive) ----
  // The same simulation as run(), advanced by the caller: begin() builds the initial state
  // (as run() does) and stops at the start time; advanceTo(t) integrates on to t (never
  // beyond what was asked; the scenario's end time does not stop it), stopping at control
  // updates and force windows as run() does. Between calls the task goals can be changed
  // and forces added. A numerical failure throws SimulationError (the state stays at the
  // last time reached); begin() again starts over. Not to be mixed with run().

  /// Starts a stepped run at the scenario's start time.
  /// @throws SimulationError if the initial state cannot be built (equilibrium).
  void begin();
  /// Integrates from time() to t (> time()). @throws SimulationError on a CVODE failure.
  void advanceTo(double t);
  /// The simulated time reached, s.
  double time() const;
  /// Output columns of a stepped run (after begin(): with the controller's).
  const std::vector<std::string>& columns() const;
  /// The output row at time() (columns() order).
  void currentRow(std::vector<double>& row);
  /// The skeleton's generalized positions q at time() (Skeleton order, size nq).
  VectorX currentPositions() const;
  /// Control update period, s (0 without a controller or for a continuous one): a stepped
  /// run costs least when advanced by whole periods.
  double controlPeriod() const;
  /// The scenario task named `task`: from time() on it goes to `value` (its task
  /// coordinates) by a minimum-jerk move of `duration` s (0: a step).
  /// @throws InputError when there is no such task, or value has the wrong size or a
  ///   non-finite entry.
  void setTaskGoal(const std::string& task, const std::vector<double>& value, double duration);
  /// An external force for a window that starts at or after time(). Windows that ended
  /// before time() are dropped. @throws InputError for an unknown body or station, a
  ///   non-finite value, or a window that starts before time() or is empty.
  void addExternalForce(const ExternalForce& force);
  /// The external forces (scenario's and added ones) in effect: name, model body index,
  /// point in the body (m) and force in ground (N) at time().
  struct AppliedForce {
    std::string name;
    int body = 0;
    Vec3 point = Vec3::Zero(), force = Vec3::Zero();
  };
  std::vector<AppliedForce> currentForces() const;

  const RunStatistics& statistics() const;
  const Model& model() const;
  const Scenario& scenario() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myospace
