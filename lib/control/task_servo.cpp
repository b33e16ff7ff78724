#include "control/task_servo.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace {

ServoGains ServoGains::scalar(int dimension, double kx, double kv) {
  if (!(kx >= 0) || !(kv >= 0) || !std::isfinite(kx) || !std::isfinite(kv))
    throw InputError("servo gains: stiffness = " + detail::formatNumber(kx) + " 1/s^2, damping = " +
                     detail::formatNumber(kv) + " 1/s; both must be finite and >= 0");
  ServoGains gains;
  gains.stiffness = kx * MatrixX::Identity(dimension, dimension);
  gains.damping = kv * MatrixX::Identity(dimension, dimension);
  return gains;
}

ServoGains ServoGains::criticallyDamped(int dimension, double kx) {
  if (!(kx >= 0))
    throw InputError("servo gains: stiffness = " + detail::formatNumber(kx) + " 1/s^2; must be >= 0");
  return scalar(dimension, kx, 2.0 * std::sqrt(kx));
}

void FixedTarget::evaluate(double /*t*/, VectorX& x_desired, VectorX& xdot_desired,
                           VectorX& xddot_desired) const {
  x_desired = m_target;
  xdot_desired.setZero(m_target.size());
  xddot_desired.setZero(m_target.size());
}

MinimumJerkMove::MinimumJerkMove(std::shared_ptr<const Task> task, VectorX start, VectorX end,
                                 double start_time, double end_time)
    : m_task(std::move(task)), m_start(std::move(start)), m_t0(start_time), m_t1(end_time) {
  MYO_DEMAND(m_task != nullptr, "MinimumJerkMove: null task");
  const int m = m_task->getDimension();
  if (m_start.size() != m || end.size() != m)
    throw InputError("minimum-jerk move of task \"" + m_task->getName() + "\": start and end need " +
                     std::to_string(m) + " values, got " + std::to_string(m_start.size()) + " and " +
                     std::to_string(end.size()));
  if (!(end_time > start_time))
    throw InputError("minimum-jerk move of task \"" + m_task->getName() + "\": end time " +
                     detail::formatNumber(end_time) + " s must be after start time " +
                     detail::formatNumber(start_time) + " s");
  m_displacement.resize(m);
  m_task->calcError(end, m_start, m_displacement);
}

void MinimumJerkMove::evaluate(double t, VectorX& x_desired, VectorX& xdot_desired,
                               VectorX& xddot_desired) const {
  const double duration = m_t1 - m_t0;
  const double tau = std::clamp((t - m_t0) / duration, 0.0, 1.0);
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  // s = 10 tau^3 - 15 tau^4 + 6 tau^5 and its time derivatives (zero outside [t0, t1])
  const double s = tau3 * (10 - 15 * tau + 6 * tau2);
  const bool moving = t > m_t0 && t < m_t1;
  const double s_dot = moving ? 30 * tau2 * (1 - 2 * tau + tau2) / duration : 0.0;
  const double s_ddot = moving ? 60 * tau * (1 - 3 * tau + 2 * tau2) / (duration * duration) : 0.0;
  x_desired = m_task->compose(m_start, s * m_displacement);
  xdot_desired = s_dot * m_displacement;
  xddot_desired = s_ddot * m_displacement;
}

TaskServo::TaskServo(std::shared_ptr<const Task> task, ServoGains gains,
                     std::shared_ptr<const TaskTrajectory> trajectory)
    : m_task(std::move(task)), m_gains(std::move(gains)), m_trajectory(std::move(trajectory)) {
  MYO_DEMAND(m_task != nullptr && m_trajectory != nullptr, "TaskServo: null task or trajectory");
  const int m = m_task->getDimension();
  auto bad = [&](const std::string& what, long rows, long cols) {
    throw InputError("servo of task \"" + m_task->getName() + "\": " + what + " is " +
                     std::to_string(rows) + " x " + std::to_string(cols) + "; the task has " +
                     std::to_string(m) + " coordinates");
  };
  if (m_gains.stiffness.rows() != m || m_gains.stiffness.cols() != m)
    bad("stiffness K_x", m_gains.stiffness.rows(), m_gains.stiffness.cols());
  if (m_gains.damping.rows() != m || m_gains.damping.cols() != m)
    bad("damping K_v", m_gains.damping.rows(), m_gains.damping.cols());
  m_trajectory->evaluate(0.0, m_x_d, m_xdot_d, m_xddot_d);
  if (m_x_d.size() != m || m_xdot_d.size() != m || m_xddot_d.size() != m)
    bad("the target", m_x_d.size(), 1);
  m_error.setZero(m);
}

void TaskServo::calcDesiredAcceleration(double t, const VectorX& x, const VectorX& xdot,
                                        Eigen::Ref<VectorX> desired_acceleration) const {
  m_trajectory->evaluate(t, m_x_d, m_xdot_d, m_xddot_d);
  m_task->calcError(x, m_x_d, m_error);
  // f* = xddot_d - K_x e - K_v (xdot - xdot_d)   (Eq 30/38 with feed-forward)
  desired_acceleration = m_xddot_d;
  desired_acceleration.noalias() -= m_gains.stiffness * m_error;
  desired_acceleration.noalias() -= m_gains.damping * (xdot - m_xdot_d);
}

VectorX TaskServo::calcError(double t, const VectorX& x) const {
  m_trajectory->evaluate(t, m_x_d, m_xdot_d, m_xddot_d);
  VectorX e(m_task->getDimension());
  m_task->calcError(x, m_x_d, e);
  return e;
}

}  // namespace myospace
