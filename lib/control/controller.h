#pragma once
/// @file controller.h
/// The task-level controller of De Sapio et al. (2005), Sect. 5.3, Fig. 6:
///
///   Gamma   = sum_k J_{k|prec}^T f_k + N^T Gamma_p                  (Eq 36; one level:
///   f       = Lambda f* + mu + p                                      Eq 37)
///   f*      = xddot_d - K_x (x (-) x_d) - K_v (xdot - xdot_d)        (Eq 38 + feed-forward)
///   Gamma_p = -K_p grad U_p - K_d u  [+ g, optional]                 (Eq 39)
///
/// and then, in muscle mode, the activations that realise Gamma with the stiff-tendon
/// model Gamma = Gamma_P + K_Gamma a (Eq 16), by the lexicographic bounded least-squares /
/// minimum-effort solve of activation_solver.h; the torque the muscles fall short by is
/// reported. Reserve actuators (ReserveActuation), when given, join the muscles in that
/// solve: Gamma = Gamma_P + K_Gamma a + G c, with the effort sum w_i a_i^2 + sum w_j c_j^2.
/// In ideal-torque mode Gamma is the output.
///
/// The optional posture gravity compensation adds g to Gamma_p, so that the projected
/// sum J^T p + N^T g is the whole of g (the paper's Eq 39 has no such term: without it
/// gravity's null-space part is left to the posture servo).
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion. The Visual Computer 21(5):289-302.
/// doi:10.1007/s00371-005-0297-6

#include <Eigen/QR>
#include <limits>
#include <memory>
#include <vector>

#include "control/activation_solver.h"
#include "control/muscle_actuation.h"
#include "control/operational_space.h"
#include "control/posture.h"
#include "control/task_servo.h"

namespace myospace {

/// How the controller's torque reaches the skeleton.
enum class ActuationMode {
  IdealTorque,  ///< joint torques applied directly.
  Muscles,      ///< desired activations through the muscles' K_Gamma, Gamma_P.
};

/// Settings of TaskController.
struct TaskControllerOptions {
  ActuationMode mode = ActuationMode::IdealTorque;
  PostureGains posture;                        ///< K_p, K_d of Eq 39.
  bool posture_gravity_compensation = false;   ///< add g to Gamma_p (see file comment).
  double gradient_step = kPostureGradientStep; ///< central-difference step for grad U_p, rad or m.
  /// grad U_p is recomputed when this much time (s) has passed since it last was, and held
  /// in between (0: at every compute()). Its central differences cost 2 nu evaluations of
  /// U_p (each with the paths of the muscles crossing the perturbed coordinate): on the
  /// whole-body model (nu = 47, 158 wrapped muscles) ~11 ms, 1.1 s per simulated second at
  /// a 100 Hz update rate. The posture is the slowest, lowest-priority behaviour; the held
  /// gradient is still projected by the current N^T.
  double posture_gradient_period = 0;
  OperationalSpaceOptions operational_space;
  ActivationSolverOptions activation_solver;
  /// Effort weights w_i of the activation solve (size r; empty: all 1).
  VectorX effort_weights;
};

/// What one TaskController::compute() produced.
struct ControlOutput {
  VectorX torque;           ///< Gamma (nu), Eq 36: what the controller asks for.
  VectorX task_torque;      ///< sum_k J_{k|prec}^T f_k (nu).
  VectorX posture_torque;   ///< N^T Gamma_p (nu).
  std::vector<VectorX> desired_task_accelerations;  ///< f* per level.
  std::vector<VectorX> task_forces;                 ///< f per level (Eq 37).
  VectorX activations;      ///< desired activations (r; muscle mode).
  VectorX reserve_controls; ///< controls of the reserve actuators (m; muscle mode).
  VectorX achieved_torque;  ///< Gamma_P + K_Gamma a + G c (muscle mode), else = torque.
  /// |achieved_torque - torque|, N m; with constraints, of its part the constraints
  /// cannot carry (orthogonal to range(G^T), operational_space.h).
  double torque_shortfall = 0;
  bool task_singular = false;   ///< some level is rank deficient (operational_space.h).
  ActivationSolverReport activation_report;  ///< muscle mode.
};

/// The controller of Fig. 6. Holds tasks with their servos, a posture potential and the
/// solvers; reads (and for the posture gradient temporarily changes, then restores) the
/// skeleton's working state.
class TaskController {
 public:
  /// @param skeleton kept by reference (must outlive the controller).
  /// @param muscles required in muscle mode (kept by reference), else may be null.
  /// @param reserves optional reserve actuators used beside the muscles in muscle mode
  ///   (kept by reference).
  /// @throws InputError if muscle mode has no muscles, bad effort weights or bad reserve
  ///   bounds or weights.
  TaskController(Skeleton& skeleton, TaskControllerOptions options,
                 MuscleActuation* muscles = nullptr, ReserveActuation* reserves = nullptr);

  /// Adds a task with its servo at a priority level (0 highest). Before the first
  /// compute() only. @throws InputError for mismatched gains or trajectory.
  void addTask(std::shared_ptr<const Task> task, ServoGains gains,
               std::shared_ptr<const TaskTrajectory> trajectory, int priority = 0);
  /// The posture potential U_p (none: Gamma_p = -K_d u [+ g]), and optionally a function
  /// that computes its gradient faster than the generic central differences
  /// (calcPotentialGradient; e.g. makeMuscleEffortGradient).
  void setPosturePotential(PosturePotential potential, PostureGradient gradient = nullptr);

  /// The control at time t (s) at the skeleton's working state.
  /// @throws SimulationError from the operational-space update or the potentials.
  const ControlOutput& compute(double t);

  const ControlOutput& getOutput() const { return m_output; }
  /// Wall seconds spent in compute() so far, by part.
  struct Profile {
    double posture_gradient = 0;   ///< grad U_p by central differences
    double operational_space = 0;  ///< Eq 20-27, servos, task and posture torques
    double activation = 0;         ///< muscle gains and the activation solve
  };
  const Profile& getProfile() const { return m_profile; }
  const TaskStack& getTaskStack() const { return m_stack; }
  /// Available after the first compute().
  const OperationalSpace& getOperationalSpace() const { return *m_operational_space; }
  const std::vector<TaskServo>& getServos() const { return m_servos; }

 private:
  void finalize();

  Skeleton& m_skeleton;
  TaskControllerOptions m_options;
  MuscleActuation* m_muscles;
  ReserveActuation* m_reserves;
  TaskStack m_stack;
  std::vector<TaskServo> m_servos;
  std::vector<std::pair<int, int>> m_servo_slot;  // per servo: level index, row offset
  std::vector<int> m_servo_priority;
  PosturePotential m_potential;
  PostureGradient m_potential_gradient;
  std::unique_ptr<OperationalSpace> m_operational_space;
  std::unique_ptr<ActivationSolver> m_activation_solver;
  ControlOutput m_output;
  Profile m_profile;
  double m_gradient_time = -std::numeric_limits<double>::infinity();  // when grad U_p was computed
  VectorX m_q, m_u, m_Au, m_gradient, m_posture, m_K_passive, m_target, m_lower, m_upper, m_weights, m_solution;
  MatrixX m_K, m_G, m_K_all;
  // with constraints: the solve on null(G) (compute())
  Eigen::ColPivHouseholderQR<MatrixX> m_constraint_qr;
  std::unique_ptr<ActivationSolver> m_constrained_solver;
  MatrixX m_Q, m_Z, m_K_free;
  VectorX m_target_free;
};

}  // namespace myospace
