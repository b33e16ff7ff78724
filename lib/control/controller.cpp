#include "control/controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/error.h"

namespace myospace {

TaskController::TaskController(Skeleton& skeleton, TaskControllerOptions options,
                               MuscleActuation* muscles, ReserveActuation* reserves)
    : m_skeleton(skeleton), m_options(std::move(options)), m_muscles(muscles), m_reserves(reserves) {
  if (m_options.mode == ActuationMode::Muscles && m_muscles == nullptr)
    throw InputError("task controller: muscle actuation needs a muscle model");
  if (!(m_options.gradient_step > 0))
    throw InputError("task controller: gradient step = " +
                     detail::formatNumber(m_options.gradient_step) + "; must be > 0");
  if (m_muscles != nullptr) {
    const int r = m_muscles->getNumMuscles();
    if (m_options.mode == ActuationMode::Muscles && r == 0)
      throw InputError("task controller: muscle actuation on a model without muscles");
    if (m_options.effort_weights.size() == 0) m_options.effort_weights = VectorX::Ones(r);
    if (m_options.effort_weights.size() != r)
      throw InputError("task controller: " + std::to_string(m_options.effort_weights.size()) +
                       " effort weights for " + std::to_string(r) + " muscles");
    for (int i = 0; i < r; ++i)
      if (!(m_options.effort_weights(i) > 0) || !std::isfinite(m_options.effort_weights(i)))
        throw InputError("task controller: effort weight " + std::to_string(i) + " = " +
                         detail::formatNumber(m_options.effort_weights(i)) + "; must be > 0");
  }
  if (m_reserves != nullptr) {
    if (m_options.mode != ActuationMode::Muscles)
      throw InputError("task controller: reserve actuators go with muscle actuation");
    const int m = m_reserves->getNumActuators();
    const VectorX &lower = m_reserves->getMinimumControls(), &upper = m_reserves->getMaximumControls(),
                  &weights = m_reserves->getWeights();
    MYO_DEMAND(lower.size() == m && upper.size() == m && weights.size() == m,
               "ReserveActuation returned bounds or weights of the wrong size");
    for (int j = 0; j < m; ++j) {
      if (!std::isfinite(lower[j]) || !std::isfinite(upper[j]) || !(lower[j] <= upper[j]))
        throw InputError("task controller: reserve actuator " + std::to_string(j) + " has control bounds [" +
                         detail::formatNumber(lower[j]) + ", " + detail::formatNumber(upper[j]) +
                         "]; they must be finite with min <= max");
      if (!(weights[j] > 0) || !std::isfinite(weights[j]))
        throw InputError("task controller: reserve actuator " + std::to_string(j) + " effort weight = " +
                         detail::formatNumber(weights[j]) + "; must be > 0");
    }
  }
}

void TaskController::addTask(std::shared_ptr<const Task> task, ServoGains gains,
                             std::shared_ptr<const TaskTrajectory> trajectory, int priority) {
  MYO_DEMAND(m_operational_space == nullptr, "TaskController::addTask after compute()");
  m_servos.emplace_back(task, std::move(gains), std::move(trajectory));
  m_stack.addTask(std::move(task), priority);
  m_servo_priority.push_back(priority);
}

void TaskController::setPosturePotential(PosturePotential potential, PostureGradient gradient) {
  m_potential = std::move(potential);
  m_potential_gradient = std::move(gradient);
}

void TaskController::finalize() {
  m_operational_space =
      std::make_unique<OperationalSpace>(m_stack, m_skeleton, m_options.operational_space);
  // each servo's level and row offset: levels are the sorted distinct priorities, and a
  // level stacks its tasks in the order they were added
  std::vector<int> priorities = m_servo_priority;
  std::sort(priorities.begin(), priorities.end());
  priorities.erase(std::unique(priorities.begin(), priorities.end()), priorities.end());
  std::vector<int> count(priorities.size(), 0);
  for (size_t s = 0; s < m_servos.size(); ++s) {
    const int level = static_cast<int>(
        std::lower_bound(priorities.begin(), priorities.end(), m_servo_priority[s]) -
        priorities.begin());
    m_servo_slot.emplace_back(level, m_stack.getTaskOffset(level, count[level]++));
  }
  const int nu = m_skeleton.nu();
  m_output.desired_task_accelerations.resize(m_stack.getNumLevels());
  for (int k = 0; k < m_stack.getNumLevels(); ++k)
    m_output.desired_task_accelerations[k].setZero(m_stack.getLevelDimension(k));
  m_gradient.setZero(nu);
  if (m_options.mode == ActuationMode::Muscles) {
    // the unknowns: the r activations, then the m reserve controls
    const int r = m_muscles->getNumMuscles();
    const int m = m_reserves != nullptr ? m_reserves->getNumActuators() : 0;
    m_activation_solver = std::make_unique<ActivationSolver>(nu, r + m, m_options.activation_solver);
    m_lower.resize(r + m);
    m_upper.resize(r + m);
    m_weights.resize(r + m);
    m_lower.head(r) = m_muscles->getMinimumActivations();
    m_upper.head(r).setOnes();
    m_weights.head(r) = m_options.effort_weights;
    if (m > 0) {
      m_lower.tail(m) = m_reserves->getMinimumControls();
      m_upper.tail(m) = m_reserves->getMaximumControls();
      m_weights.tail(m) = m_reserves->getWeights();
    }
    m_K_all.setZero(nu, r + m);
    m_solution.setZero(r + m);
    m_output.activations.setZero(r);
    m_output.reserve_controls.setZero(m);
  }
}

namespace {
// adds the wall time from construction to the next lap() (or destruction) to a counter
class Lap {
 public:
  explicit Lap(double& total) : m_total(&total), m_start(std::chrono::steady_clock::now()) {}
  ~Lap() { lap(nullptr); }
  void lap(double* next) {
    const auto now = std::chrono::steady_clock::now();
    if (m_total) *m_total += std::chrono::duration<double>(now - m_start).count();
    m_total = next;
    m_start = now;
  }

 private:
  double* m_total;
  std::chrono::steady_clock::time_point m_start;
};
}  // namespace

const ControlOutput& TaskController::compute(double t) {
  if (m_operational_space == nullptr) finalize();
  OperationalSpace& os = *m_operational_space;
  m_u = m_skeleton.u();
  Lap lap(m_profile.posture_gradient);

  // posture potential gradient first: it moves the skeleton and puts it back
  if (m_potential && m_options.posture.stiffness != 0) {
    // a gradient held from an earlier compute() is kept until its period is over
    constexpr double kTimeRoundoff = 1e-9;  // s: update times are sums of periods
    if (!(t < m_gradient_time + m_options.posture_gradient_period - kTimeRoundoff) || t < m_gradient_time) {
      if (m_potential_gradient)
        m_potential_gradient(m_skeleton, m_options.gradient_step, m_gradient);
      else
        calcPotentialGradient(m_potential, m_skeleton, m_options.gradient_step, m_gradient);
      m_gradient_time = t;
    }
  } else {
    m_gradient.setZero(m_skeleton.nu());
  }

  // operational-space dynamics and the servos' f* (Eq 38)
  lap.lap(&m_profile.operational_space);
  os.update(m_skeleton);
  for (size_t s = 0; s < m_servos.size(); ++s) {
    const auto [level, offset] = m_servo_slot[s];
    const TaskKinematics& kin = os.getLevel(level).kin;
    const int m = m_servos[s].getTask().getDimension();
    const VectorX x = kin.x.segment(offset, m), xdot = kin.xdot.segment(offset, m);
    m_servos[s].calcDesiredAcceleration(
        t, x, xdot, m_output.desired_task_accelerations[level].segment(offset, m));
  }
  // Gamma = sum_k J_{k|prec}^T f_k + N^T Gamma_p (Eq 36, 37, 39)
  os.calcTaskTorque(m_output.desired_task_accelerations, m_output.task_forces,
                    m_output.task_torque);
  calcPostureTorque(m_options.posture, m_gradient, m_u, m_posture);
  if (m_options.posture.inertial_damping) {  // -K_d A u in place of -K_d u
    m_posture.noalias() += m_options.posture.damping * m_u;
    os.multiplyByMassMatrix(m_u, m_Au);
    m_posture.noalias() -= m_options.posture.damping * m_Au;
  }
  if (m_options.posture_gravity_compensation) m_posture += os.getGravity();
  os.projectPostureTorque(m_posture, m_output.posture_torque);
  m_output.torque = m_output.task_torque + m_output.posture_torque;
  m_output.task_singular = false;
  for (int k = 0; k < os.getNumLevels(); ++k)
    m_output.task_singular = m_output.task_singular || os.getLevel(k).isSingular();

  if (m_options.mode == ActuationMode::IdealTorque) {
    m_output.achieved_torque = m_output.torque;
    m_output.torque_shortfall = 0;
    return m_output;
  }
  // activations realising Gamma = Gamma_P + K_Gamma a (Eq 16)
  lap.lap(&m_profile.activation);
  m_muscles->calcActivationGains(m_skeleton, m_K, m_K_passive);
  MYO_DEMAND(m_K.rows() == m_skeleton.nu() && m_K.cols() == m_muscles->getNumMuscles() &&
                 m_K_passive.size() == m_skeleton.nu(),
             "MuscleActuation returned gains of the wrong size");
  m_target = m_output.torque - m_K_passive;
  // a non-finite torque (the state or the gains out of every range) is a numerical
  // failure of the run, not of the activation solver's preconditions
  for (int i = 0; i < m_target.size(); ++i)
    if (!std::isfinite(m_target[i]) || !m_K.row(i).allFinite())
      throw SimulationError("controller at t = " + detail::formatNumber(t) + " s: the torque to realise on dof " +
                            std::to_string(i) + " is " + detail::formatNumber(m_output.torque[i]) +
                            " with muscle torque " + detail::formatNumber(m_K_passive[i]) +
                            (m_K.row(i).allFinite() ? std::string() : " and non-finite muscle gains"));
  const int r = m_muscles->getNumMuscles();
  const int m = static_cast<int>(m_output.reserve_controls.size());
  // Gamma = Gamma_P + [K_Gamma G] [a; c]
  m_K_all.leftCols(r) = m_K;
  if (m > 0) {
    m_reserves->calcControlGains(m_skeleton, m_G);
    MYO_DEMAND(m_G.rows() == m_skeleton.nu() && m_G.cols() == m, "ReserveActuation returned gains of the wrong size");
    m_K_all.rightCols(m) = m_G;
  }
  if (os.getNumConstraintEquations() == 0) {
    m_output.activation_report =
        m_activation_solver->solve(m_K_all, m_target, m_weights, m_lower, m_upper, m_solution);
  } else {
    // torques in range(G^T) move nothing (the constraints carry them; operational_space.h):
    // match Gamma on the orthogonal complement, Z (K a - target) = 0 with Z's rows an
    // orthonormal basis of null(G)
    m_constraint_qr.compute(os.getConstraintJacobian().transpose());
    const int free = m_skeleton.nu() - static_cast<int>(m_constraint_qr.rank());
    m_Q = m_constraint_qr.householderQ();  // same size each update: no reallocation
    m_Z.noalias() = m_Q.rightCols(free).transpose();
    if (free == 0) {  // the constraints fix every dof: no torque to realise
      m_solution = m_lower;
      m_output.activation_report = ActivationSolverReport();
      m_output.activations = m_solution.head(r);
      m_output.reserve_controls = m_solution.tail(m);
      m_output.achieved_torque = m_K_passive + m_K_all * m_solution;
      m_output.torque_shortfall = 0;
      return m_output;
    }
    if (!m_constrained_solver || m_constrained_solver->numRows() != free)
      m_constrained_solver = std::make_unique<ActivationSolver>(free, r + m, m_options.activation_solver);
    m_K_free.noalias() = m_Z * m_K_all;
    m_target_free.noalias() = m_Z * m_target;
    m_output.activation_report =
        m_constrained_solver->solve(m_K_free, m_target_free, m_weights, m_lower, m_upper, m_solution);
  }
  m_output.activations = m_solution.head(r);
  m_output.reserve_controls = m_solution.tail(m);
  m_output.achieved_torque = m_K_passive + m_K_all * m_solution;
  m_output.torque_shortfall = m_output.activation_report.shortfall;
  return m_output;
}

}  // namespace myospace
