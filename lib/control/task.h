#pragma once
/// @file task.h
/// Tasks: functions x(q) of the configuration that the controller drives (De Sapio et
/// al. 2005, Sect. 4), their Jacobians J = dx/dq (Eq 19, in u space) and bias
/// accelerations Jdot u, and stacks of tasks at strict priority levels.
///
/// Task kinds:
/// - StationTask: 1-3 chosen ground axes of a body point's position (m).
/// - OrientationTask: a body's orientation (3 angular components, rad). x is the
///   rotation vector (axis times angle) of R_GB. The task "velocity" is the angular
///   velocity w_GB in ground (J = the angular Jacobian), and the error between x and a
///   desired x_d is the rotation vector of R_GB R_d^T in ground (R_GB = exp(e) R_d), not
///   x - x_d. For small errors e_dot = w - w_d.
/// - CenterOfMassTask: 1-3 ground axes of the whole-body centre of mass (m).
/// - CoordinateTask: one scalar generalized coordinate (rad or m); J selects its u.
/// All are evaluated at a Skeleton's working state (Position stage for x and J,
/// Velocity stage for xdot and Jdot u).
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion. The Visual Computer 21(5):289-302.
/// doi:10.1007/s00371-005-0297-6

#include <memory>
#include <string>
#include <vector>

#include "common/math.h"
#include "skeleton/skeleton.h"

namespace myospace {

/// What a task computes at a state, in caller-owned buffers (sized by the TaskStack).
struct TaskKinematics {
  VectorX x;        ///< task coordinates (m or rad; orientation: rotation vector).
  VectorX xdot;     ///< J u (m/s or rad/s; orientation: angular velocity in ground).
  MatrixX J;        ///< m x nu Jacobian (Eq 19).
  VectorX bias;     ///< Jdot u (m/s^2 or rad/s^2), the task acceleration at u_dot = 0.
  MatrixX scratch;  ///< 3 x nu work space for the skeleton's Jacobians.

  /// Sizes the buffers for a task of dimension m on nu generalized speeds.
  void resize(int m, int nu);
};

/// A task: a function of the configuration with its derivatives (see the file comment).
class Task {
 public:
  virtual ~Task() = default;
  /// The user's name of the task (for outputs and messages).
  const std::string& getName() const { return m_name; }
  /// m, the number of task coordinates.
  virtual int getDimension() const = 0;
  /// x, xdot, J and Jdot u at the skeleton's working state. @pre kin sized by resize().
  virtual void calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const = 0;
  /// The task error e = x (-) x_desired (m entries): x - x_desired for vector tasks.
  virtual void calcError(const VectorX& x, const VectorX& x_desired, Eigen::Ref<VectorX> e) const;
  /// x (+) delta: the point reached from x along delta (x + delta for vector tasks); the
  /// inverse of calcError: calcError(compose(x_d, e), x_d) = e.
  virtual VectorX compose(const VectorX& x, const VectorX& delta) const;
  /// A short name per task coordinate, for output columns (<task>.actual_<name>): "x", "y",
  /// "z" for ground axes; the default is "1" .. "m".
  virtual std::vector<std::string> getCoordinateNames() const;

 protected:
  explicit Task(std::string name) : m_name(std::move(name)) {}

 private:
  std::string m_name;
};

/// Position of a body point along 1-3 ground axes.
class StationTask : public Task {
 public:
  /// @param body model body index (0 = ground, i+1 = Model::bodies()[i]).
  /// @param point_in_body m, in the body frame.
  /// @param axes ground axes (0 = x, 1 = y, 2 = z), 1-3 distinct, in the order of x.
  /// @throws InputError for bad axes or a body index out of range.
  StationTask(std::string name, const Skeleton& skeleton, int body, Vec3 point_in_body,
              std::vector<int> axes = {0, 1, 2});
  /// The same for a named model station (Model::stations()).
  /// @throws InputError if the station does not exist.
  static std::shared_ptr<StationTask> fromStation(const Skeleton& skeleton,
                                                  const std::string& station,
                                                  std::vector<int> axes = {0, 1, 2});
  int getDimension() const override { return static_cast<int>(m_axes.size()); }
  void calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const override;
  std::vector<std::string> getCoordinateNames() const override;

 private:
  int m_body;
  Vec3 m_point;
  std::vector<int> m_axes;
};

/// Orientation of a body in ground (3 angular components).
class OrientationTask : public Task {
 public:
  /// @param body model body index (not ground). @throws InputError if out of range.
  OrientationTask(std::string name, const Skeleton& skeleton, int body);
  int getDimension() const override { return 3; }
  void calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const override;
  /// e = log(R(x) R(x_d)^T), rotation vector in ground.
  void calcError(const VectorX& x, const VectorX& x_desired, Eigen::Ref<VectorX> e) const override;
  /// log(exp(delta) R(x)).
  VectorX compose(const VectorX& x, const VectorX& delta) const override;
  std::vector<std::string> getCoordinateNames() const override { return {"rx", "ry", "rz"}; }

 private:
  int m_body;
};

/// Whole-body centre of mass along 1-3 ground axes.
class CenterOfMassTask : public Task {
 public:
  /// @throws InputError for bad axes.
  CenterOfMassTask(std::string name, std::vector<int> axes = {0, 1, 2});
  int getDimension() const override { return static_cast<int>(m_axes.size()); }
  void calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const override;
  std::vector<std::string> getCoordinateNames() const override;

 private:
  std::vector<int> m_axes;
};

/// One scalar generalized coordinate.
class CoordinateTask : public Task {
 public:
  /// @param coordinate model coordinate index. @throws InputError if out of range or a
  /// rotation of a ball, ellipsoid or free joint (no scalar q).
  CoordinateTask(std::string name, const Skeleton& skeleton, int coordinate);
  int getDimension() const override { return 1; }
  void calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const override;
  std::vector<std::string> getCoordinateNames() const override { return {"value"}; }

 private:
  int m_coordinate;
  int m_u_index;
};

/// Rotation matrix of a rotation vector (axis times angle, rad) and back (angle in [0, pi]).
Eigen::Matrix3d rotationFromVector(const Vec3& rotation_vector);
Vec3 rotationVectorFromMatrix(const Eigen::Matrix3d& R);

/// Tasks at strict priority levels (0 = highest). Tasks of one level are stacked into
/// one task vector: x, J (m x nu) and Jdot u are the concatenations, in the order added.
class TaskStack {
 public:
  /// @param priority level, >= 0; levels need not be contiguous (they are sorted).
  void addTask(std::shared_ptr<const Task> task, int priority = 0);
  int getNumLevels() const { return static_cast<int>(m_levels.size()); }
  /// Tasks of level index k (0 = highest priority present), in stacking order.
  const std::vector<std::shared_ptr<const Task>>& getLevelTasks(int k) const { return m_levels[k].tasks; }
  /// Stacked dimension of level k, and of all levels together.
  int getLevelDimension(int k) const { return m_levels[k].dimension; }
  int getDimension() const;
  /// Row offset of task `t` of level k in that level's stacked vector.
  int getTaskOffset(int k, int t) const { return m_levels[k].offsets[t]; }

 private:
  struct Level {
    int priority = 0;
    std::vector<std::shared_ptr<const Task>> tasks;
    std::vector<int> offsets;
    int dimension = 0;
  };
  std::vector<Level> m_levels;
};

}  // namespace myospace
