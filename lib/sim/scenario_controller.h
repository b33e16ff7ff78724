#pragma once
/// @file scenario_controller.h
/// The task-level controller of a scenario (ControllerSpec) wired to the plant: builds
/// the tasks, their via-target trajectories, the posture potential and the
/// TaskController (lib/control) from the scenario, and at each control update (an
/// integration boundary) computes the control at the plant's state and holds it until
/// the next update: joint torques in torque mode, or excitations in muscle mode (the
/// desired activations of the activation solve, reached over one control period by
/// inverting the activation dynamics).
///
/// Deviation from the paper: the posture torque includes gravity compensation
/// (Gamma_p = -K_p grad U_p - K_d qdot + g, then projected by N^T), so that gravity's
/// null-space part does not pull the posture away from the minimum of U_p; the task part
/// compensates gravity through p (Eq 24) as in the paper.

#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "model/scenario.h"
#include "sim/plant.h"

namespace myospace {

class Task;

/// The Task of a scenario task: built by its kind (control/task_kinds.h) on `skeleton`, its
/// gains and targets checked against its dimension. @throws InputError at the task element.
std::shared_ptr<const Task> buildTask(const TaskSpec& task, const Skeleton& skeleton);

class ScenarioController {
 public:
  /// @param y0 the initial plant state (tasks without targets hold their initial value).
  /// @throws InputError naming the scenario's element for a station, body, coordinate or
  ///   muscle the model lacks, or inconsistent gains.
  ScenarioController(const ControllerSpec& spec, MusculoskeletalPlant& plant, double start_time,
                     const VectorX& y0);
  ~ScenarioController();

  /// Control update times in (start, end): start + k / rate (none when continuous).
  std::vector<double> updateTimes(double start, double end) const;
  /// ControllerSpec::settle: y0 with the activations the controller asks for at (t, y0)
  /// and the fibres in equilibrium with them (three passes, each solve at the last state).
  VectorX settleActivations(double t, const VectorX& y0);
  /// Computes the control at (t, y) and holds it in the plant.
  void update(double t, const VectorX& y);

  /// Live goal changes (myospace interactive): the index of the task named `name` (in
  /// ControllerSpec::tasks order), -1 when there is none; its number of task coordinates.
  int findTask(const std::string& name) const;
  int taskDimension(int task) const;
  /// From `start` (s) on, task `task` goes to `value` (its task coordinates) by a
  /// minimum-jerk move of `duration` s (0: a step) from the target it had at `start`;
  /// goals of the scenario that start after `start` are dropped. Takes effect at the next
  /// update(). @pre 0 <= task < number of tasks, value.size() == taskDimension(task).
  void setTaskGoal(int task, double start, const VectorX& value, double duration);

  /// Wall seconds of the controller's computations so far (TaskController::Profile) and of
  /// its excitation synthesis.
  const TaskController::Profile& profile() const;
  double excitationSeconds() const;

  /// Output column names: per task T its coordinates (T.x, T.y, T.z; orientation T.rx,
  /// T.ry, T.rz; coordinate T.value), the targets (T.target_x, ...), T.error; then
  /// posture.effort, control.torque_shortfall, and M.desired_activation (muscle mode).
  const std::vector<std::string>& columns() const { return m_columns; }
  /// The output values at (t, y), in columns() order.
  void appendOutputs(double t, const VectorX& y, std::vector<double>& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  std::vector<std::string> m_columns;
};

}  // namespace myospace
