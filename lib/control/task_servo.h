#pragma once
/// @file task_servo.h
/// Task servos: the desired task acceleration f* of one task (De Sapio et al. 2005,
/// Sect. 5.1, Eq 28-30 and 38), and the desired trajectories they track.
///
/// For a desired motion x_d(t) with velocity xdot_d and acceleration xddot_d,
///   f* = xddot_d - K_x e - K_v (xdot - xdot_d),   e = x (-) x_d   (Task::calcError)
/// which for a fixed target x_o (xdot_d = xddot_d = 0) is Eq 30/38,
///   f* = -K_x (x - x_o) - K_v xdot.
/// With f = Lambda f* + mu + p (Eq 31/37) on an exact model the closed-loop task error
/// obeys e'' + K_v e' + K_x e = 0 (for orientation tasks with the angular velocity in
/// place of e', exact to first order in e).
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion. The Visual Computer 21(5):289-302.
/// doi:10.1007/s00371-005-0297-6. Flash T, Hogan N (1985) The coordination of arm
/// movements: an experimentally confirmed mathematical model. J Neurosci 5(7):1688-1703
/// (minimum-jerk profile).

#include <memory>

#include "control/task.h"

namespace myospace {

/// Servo gains K_x (1/s^2) and K_v (1/s), m x m (acceleration per unit error).
struct ServoGains {
  MatrixX stiffness;  ///< K_x, 1/s^2.
  MatrixX damping;    ///< K_v, 1/s.

  /// K_x = kx I, K_v = kv I. @throws InputError for negative or non-finite gains.
  static ServoGains scalar(int dimension, double kx, double kv);
  /// K_x = kx I, K_v = 2 sqrt(kx) I (critically damped). @throws InputError if kx < 0.
  static ServoGains criticallyDamped(int dimension, double kx);
};

/// The desired motion of one task: x_d(t), xdot_d(t), xddot_d(t).
class TaskTrajectory {
 public:
  virtual ~TaskTrajectory() = default;
  /// @param t s. Outputs are sized by the implementation (the task dimension).
  virtual void evaluate(double t, VectorX& x_desired, VectorX& xdot_desired,
                        VectorX& xddot_desired) const = 0;
};

/// A fixed target x_o (Eq 28-30): zero desired velocity and acceleration.
class FixedTarget : public TaskTrajectory {
 public:
  explicit FixedTarget(VectorX target) : m_target(std::move(target)) {}
  void evaluate(double t, VectorX& x_desired, VectorX& xdot_desired,
                VectorX& xddot_desired) const override;

 private:
  VectorX m_target;
};

/// A minimum-jerk point-to-point move from x_0 to x_1 over [t_0, t_1] (Flash & Hogan
/// 1985): x_d = x_0 (+) s(tau) D with D = x_1 (-) x_0, tau = (t - t_0)/(t_1 - t_0) clamped
/// to [0, 1] and s = 10 tau^3 - 15 tau^4 + 6 tau^5; xdot_d = s' D, xddot_d = s'' D. For an
/// orientation task this is the rotation about one fixed axis (a geodesic), for which
/// s' D is exactly the angular velocity.
class MinimumJerkMove : public TaskTrajectory {
 public:
  /// @throws InputError unless end_time > start_time and start, end have the task's size.
  MinimumJerkMove(std::shared_ptr<const Task> task, VectorX start, VectorX end, double start_time,
                  double end_time);
  void evaluate(double t, VectorX& x_desired, VectorX& xdot_desired,
                VectorX& xddot_desired) const override;

 private:
  std::shared_ptr<const Task> m_task;
  VectorX m_start, m_displacement;
  double m_t0, m_t1;
};

/// The servo of one task: gains and trajectory (see file comment).
class TaskServo {
 public:
  /// @throws InputError if the gains' or trajectory's size does not match the task.
  TaskServo(std::shared_ptr<const Task> task, ServoGains gains,
            std::shared_ptr<const TaskTrajectory> trajectory);
  const Task& getTask() const { return *m_task; }
  const std::shared_ptr<const Task>& getTaskPointer() const { return m_task; }
  const ServoGains& getGains() const { return m_gains; }
  const TaskTrajectory& getTrajectory() const { return *m_trajectory; }

  /// f* = xddot_d - K_x e - K_v (xdot - xdot_d) at time t (s), task state x, xdot.
  void calcDesiredAcceleration(double t, const VectorX& x, const VectorX& xdot,
                               Eigen::Ref<VectorX> desired_acceleration) const;
  /// The task error e = x (-) x_d(t).
  VectorX calcError(double t, const VectorX& x) const;

 private:
  std::shared_ptr<const Task> m_task;
  ServoGains m_gains;
  std::shared_ptr<const TaskTrajectory> m_trajectory;
  mutable VectorX m_x_d, m_xdot_d, m_xddot_d, m_error;
};

}  // namespace myospace
