#include "control/task.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "common/error.h"

namespace myospace {
namespace {

void checkAxes(const std::string& task, const std::vector<int>& axes) {
  if (axes.empty() || axes.size() > 3)
    throw InputError("task \"" + task + "\": " + std::to_string(axes.size()) +
                     " axes; must be 1 to 3");
  for (size_t i = 0; i < axes.size(); ++i) {
    if (axes[i] < 0 || axes[i] > 2)
      throw InputError("task \"" + task + "\": axis " + std::to_string(axes[i]) +
                       "; must be 0 (x), 1 (y) or 2 (z)");
    for (size_t k = 0; k < i; ++k)
      if (axes[k] == axes[i])
        throw InputError("task \"" + task + "\": axis " + std::to_string(axes[i]) +
                         " given twice");
  }
}

void checkBody(const std::string& task, const Skeleton& skeleton, int body, bool allow_ground) {
  const int num_bodies = static_cast<int>(skeleton.model().bodies().size());
  if (body < (allow_ground ? 0 : 1) || body > num_bodies)
    throw InputError("task \"" + task + "\": body index " + std::to_string(body) +
                     "; must be in [" + (allow_ground ? "0" : "1") + ", " +
                     std::to_string(num_bodies) + "]");
}

// rows `axes` of a 3-row quantity
void selectRows(const std::vector<int>& axes, const MatrixX& full, Eigen::Ref<MatrixX> out) {
  for (size_t i = 0; i < axes.size(); ++i) out.row(i) = full.row(axes[i]);
}
void selectEntries(const std::vector<int>& axes, const Vec3& full, Eigen::Ref<VectorX> out) {
  for (size_t i = 0; i < axes.size(); ++i) out(i) = full(axes[i]);
}

}  // namespace

void TaskKinematics::resize(int m, int nu) {
  x.setZero(m);
  xdot.setZero(m);
  J.setZero(m, nu);
  bias.setZero(m);
  scratch.setZero(3, nu);
}

void Task::calcError(const VectorX& x, const VectorX& x_desired, Eigen::Ref<VectorX> e) const {
  e = x - x_desired;
}

VectorX Task::compose(const VectorX& x, const VectorX& delta) const { return x + delta; }

std::vector<std::string> Task::getCoordinateNames() const {
  std::vector<std::string> names;
  for (int i = 1; i <= getDimension(); ++i) names.push_back(std::to_string(i));
  return names;
}

namespace {
std::vector<std::string> axisNames(const std::vector<int>& axes) {
  std::vector<std::string> names;
  for (int axis : axes) names.push_back(axis == 0 ? "x" : axis == 1 ? "y" : "z");
  return names;
}
}  // namespace

std::vector<std::string> StationTask::getCoordinateNames() const { return axisNames(m_axes); }
std::vector<std::string> CenterOfMassTask::getCoordinateNames() const { return axisNames(m_axes); }

Eigen::Matrix3d rotationFromVector(const Vec3& v) {
  const double angle = v.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

Vec3 rotationVectorFromMatrix(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// ---- StationTask

StationTask::StationTask(std::string name, const Skeleton& skeleton, int body, Vec3 point_in_body,
                         std::vector<int> axes)
    : Task(std::move(name)), m_body(body), m_point(point_in_body), m_axes(std::move(axes)) {
  checkAxes(getName(), m_axes);
  checkBody(getName(), skeleton, m_body, false);
}

std::shared_ptr<StationTask> StationTask::fromStation(const Skeleton& skeleton,
                                                      const std::string& station,
                                                      std::vector<int> axes) {
  const Model& model = skeleton.model();
  const int index = model.findStationIndex(station);
  if (index < 0) throw InputError("station task: no station named \"" + station + "\"");
  const Station& s = model.stations()[index];
  return std::make_shared<StationTask>(station, skeleton, model.findBodyIndex(s.body), s.location,
                                       std::move(axes));
}

void StationTask::calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const {
  selectEntries(m_axes, skeleton.calcStationPosition(m_body, m_point), kin.x);
  selectEntries(m_axes, skeleton.calcStationVelocity(m_body, m_point), kin.xdot);
  skeleton.calcStationJacobian(m_body, m_point, kin.scratch);
  selectRows(m_axes, kin.scratch, kin.J);
  selectEntries(m_axes, skeleton.calcStationBiasAcceleration(m_body, m_point), kin.bias);
}

// ---- OrientationTask

OrientationTask::OrientationTask(std::string name, const Skeleton& skeleton, int body)
    : Task(std::move(name)), m_body(body) {
  checkBody(getName(), skeleton, m_body, false);
}

void OrientationTask::calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const {
  kin.x = rotationVectorFromMatrix(skeleton.bodyPose(m_body).R_GB);
  kin.xdot = skeleton.calcBodyAngularVelocity(m_body);
  skeleton.calcBodyAngularJacobian(m_body, kin.J);
  kin.bias = skeleton.calcBodyAngularBiasAcceleration(m_body);
}

void OrientationTask::calcError(const VectorX& x, const VectorX& x_desired,
                                Eigen::Ref<VectorX> e) const {
  // R = exp(e) R_d, e in ground
  e = rotationVectorFromMatrix(rotationFromVector(x) * rotationFromVector(x_desired).transpose());
}

VectorX OrientationTask::compose(const VectorX& x, const VectorX& delta) const {
  return rotationVectorFromMatrix(rotationFromVector(delta) * rotationFromVector(x));
}

// ---- CenterOfMassTask

CenterOfMassTask::CenterOfMassTask(std::string name, std::vector<int> axes)
    : Task(std::move(name)), m_axes(std::move(axes)) {
  checkAxes(getName(), m_axes);
}

void CenterOfMassTask::calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const {
  selectEntries(m_axes, skeleton.calcCenterOfMass(), kin.x);
  skeleton.calcCenterOfMassJacobian(kin.scratch);
  selectRows(m_axes, kin.scratch, kin.J);
  kin.xdot.noalias() = kin.J * skeleton.u();
  selectEntries(m_axes, skeleton.calcCenterOfMassBiasAcceleration(), kin.bias);
}

// ---- CoordinateTask

CoordinateTask::CoordinateTask(std::string name, const Skeleton& skeleton, int coordinate)
    : Task(std::move(name)), m_coordinate(coordinate), m_u_index(-1) {
  const int count = skeleton.model().numCoordinates();
  if (coordinate < 0 || coordinate >= count)
    throw InputError("task \"" + getName() + "\": coordinate index " + std::to_string(coordinate) +
                     "; must be in [0, " + std::to_string(count - 1) + "]");
  if (skeleton.coordinateQIndex(coordinate) < 0)
    throw InputError("task \"" + getName() + "\": coordinate \"" +
                     skeleton.model().coordinateNames()[coordinate] +
                     "\" is a rotation of a ball, ellipsoid or free joint (no scalar q); use an "
                     "orientation task");
  m_u_index = skeleton.coordinateUIndex(coordinate);
}

void CoordinateTask::calcKinematics(const Skeleton& skeleton, TaskKinematics& kin) const {
  // scalar coordinates have q_dot = u, so J = e_u^T and Jdot u = 0
  kin.x(0) = skeleton.coordinateValue(m_coordinate);
  kin.xdot(0) = skeleton.u()(m_u_index);
  kin.J.setZero();
  kin.J(0, m_u_index) = 1.0;
  kin.bias(0) = 0.0;
}

// ---- TaskStack

void TaskStack::addTask(std::shared_ptr<const Task> task, int priority) {
  MYO_DEMAND(task != nullptr, "TaskStack::addTask: null task");
  if (priority < 0)
    throw InputError("task \"" + task->getName() + "\": priority " + std::to_string(priority) +
                     "; must be >= 0");
  auto it = std::find_if(m_levels.begin(), m_levels.end(),
                         [&](const Level& level) { return level.priority >= priority; });
  if (it == m_levels.end() || it->priority != priority) {
    Level level;
    level.priority = priority;
    it = m_levels.insert(it, std::move(level));
  }
  it->offsets.push_back(it->dimension);
  it->dimension += task->getDimension();
  it->tasks.push_back(std::move(task));
}

int TaskStack::getDimension() const {
  int m = 0;
  for (const Level& level : m_levels) m += level.dimension;
  return m;
}

}  // namespace myospace
