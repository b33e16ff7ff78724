/// @file actuator_forces.cpp
/// Generalized forces of actuators and path springs (see actuator_forces.h).

#include "sim/actuator_forces.h"

#include <algorithm>
#include <cmath>

namespace myospace {

ActuatorForces::ActuatorForces(const Model& model, const Skeleton& skeleton) : m_model(model), m_skeleton(skeleton) {
  const std::vector<Actuator>& actuators = model.actuators();
  const int n = size(), nu = skeleton.nu();
  m_path_row.assign(n, -1);
  m_u_index.assign(n, -1);
  m_body_a.assign(n, -1);
  m_body_b.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    const Actuator& a = actuators[i];
    switch (a.kind) {
      case ActuatorKind::Coordinate: {
        const int c = model.findCoordinateIndex(a.coordinate);
        MYO_DEMAND(c >= 0, "a validated model's coordinate actuator names a coordinate");
        m_u_index[i] = skeleton.coordinateUIndex(c);
        if (m_u_index[i] < 0)
          throw InputError(a.source, "<coordinate_actuator name=\"" + a.name + "\">",
                           "coordinate = \"" + a.coordinate + "\" has no generalized speed to act on");
        break;
      }
      case ActuatorKind::Torque:
        m_body_a[i] = model.findBodyIndex(a.body_a);
        m_body_b[i] = a.body_b.empty() ? -1 : model.findBodyIndex(a.body_b);
        break;
      case ActuatorKind::Point:
        m_body_a[i] = model.findBodyIndex(a.body);
        break;
      case ActuatorKind::Path:
      case ActuatorKind::PathSpring:
        m_path_row[i] = static_cast<int>(m_path_list.size());
        m_path_list.push_back(&a.path);
        break;
    }
  }
  if (!m_path_list.empty()) m_paths = std::make_unique<MusclePaths>(skeleton, m_path_list);
  m_held = VectorX::Zero(n);
  m_controls = VectorX::Zero(n);
  m_forces = VectorX::Zero(n);
  m_tension = VectorX::Zero(static_cast<Eigen::Index>(m_path_list.size()));
  m_path_tau = VectorX::Zero(nu);
  m_scratch_tau = VectorX::Zero(nu);
  m_jacobian = MatrixX::Zero(3, nu);
}

ActuatorForces::~ActuatorForces() = default;

void ActuatorForces::setHeldControls(const VectorX& controls) {
  MYO_DEMAND(controls.size() == size(), "one control per actuator");
  m_held = controls;
  m_control_function = nullptr;
}

void ActuatorForces::addGeneralizedForces(double t, bool positions_changed, VectorX& tau) {
  if (empty()) return;
  if (m_control_function)
    m_control_function(t, m_controls);
  else
    m_controls = m_held;
  for (size_t k = 0; k < m_override_index.size(); ++k) m_controls[m_override_index[k]] = m_override_value[k];
  if (m_paths) {
    if (positions_changed)
      m_paths->update();
    else
      m_paths->updateSpeeds();
  }
  const std::vector<Actuator>& actuators = m_model.actuators();
  for (int i = 0; i < size(); ++i) {
    const Actuator& a = actuators[i];
    double force = 0;
    if (a.kind == ActuatorKind::PathSpring) {
      const int row = m_path_row[i];
      const double stretch = std::max(m_paths->getLengths()[row] - a.resting_length, 0.0);
      force = a.stiffness * stretch * (1 + a.dissipation * m_paths->getLengtheningSpeeds()[row]);
    } else {
      force = m_controls[i] * a.optimal_force;
    }
    if (!a.applies_force) force = 0;
    m_forces[i] = force;
    if (m_path_row[i] >= 0) m_tension[m_path_row[i]] = force;
    if (force != 0) addNonPathForce(i, force, tau);
  }
  if (m_paths) {
    // -L^T tension, as a muscle's tendon force (Eq 3)
    tau.noalias() -= m_paths->getMuscleJacobian().transpose() * m_tension;
  }
}

void ActuatorForces::addNonPathForce(int i, double force, VectorX& tau) {
  const Actuator& a = m_model.actuators()[i];
  switch (a.kind) {
    case ActuatorKind::Coordinate:
      tau[m_u_index[i]] += force;
      break;
    case ActuatorKind::Torque: {
      Vec3 torque = force * a.axis.normalized();
      if (!a.torque_is_global && m_body_a[i] > 0) torque = m_skeleton.bodyPose(m_body_a[i]).R_GB * torque;
      for (int side = 0; side < 2; ++side) {
        const int body = side == 0 ? m_body_a[i] : m_body_b[i];
        if (body <= 0) continue;  // ground, or no body_b
        m_skeleton.calcBodyAngularJacobian(body, m_jacobian);
        tau.noalias() += (side == 0 ? 1.0 : -1.0) * (m_jacobian.transpose() * torque);
      }
      break;
    }
    case ActuatorKind::Point: {
      const int body = m_body_a[i];
      if (body <= 0) break;  // on ground: no effect on the system
      const BodyPose pose = m_skeleton.bodyPose(body);
      Vec3 direction = a.direction.normalized();
      if (!a.force_is_global) direction = pose.R_GB * direction;
      // a ground point: the body point that is there now (OpenSim's point_is_global)
      const Vec3 point = a.point_is_global ? Vec3(pose.R_GB.transpose() * (a.point - pose.p_GB)) : a.point;
      m_skeleton.calcStationJacobian(body, point, m_jacobian);
      tau.noalias() += m_jacobian.transpose() * (force * direction);
      break;
    }
    case ActuatorKind::Path:
    case ActuatorKind::PathSpring:
      break;  // paths: -L^T tension, by the caller
  }
}

void ActuatorForces::setControlOverrides(const std::vector<int>& actuators, const VectorX& controls) {
  MYO_DEMAND(static_cast<int>(actuators.size()) == controls.size(), "one control per overridden actuator");
  m_override_index = actuators;
  m_override_value.assign(controls.data(), controls.data() + controls.size());
}

void ActuatorForces::calcControlGains(const std::vector<int>& actuators, MatrixX& gains) {
  const int nu = m_skeleton.nu();
  gains.setZero(nu, static_cast<Eigen::Index>(actuators.size()));
  if (m_paths) m_paths->update();
  for (size_t k = 0; k < actuators.size(); ++k) {
    const int i = actuators[k];
    const Actuator& a = m_model.actuators()[i];
    MYO_DEMAND(actuatorHasControl(a.kind), "calcControlGains: a path spring takes no control");
    if (!a.applies_force) continue;
    auto column = gains.col(static_cast<Eigen::Index>(k));
    if (a.kind == ActuatorKind::Path) {
      // -L^T per unit tension, times optimal_force per unit control
      column = -a.optimal_force * m_paths->getMuscleJacobian().row(m_path_row[i]).transpose();
    } else {
      m_scratch_tau.setZero(nu);
      addNonPathForce(i, a.optimal_force, m_scratch_tau);
      column = m_scratch_tau;
    }
  }
}

double ActuatorForces::pathLength(int actuator) const {
  const int row = m_path_row[static_cast<size_t>(actuator)];
  return row < 0 ? 0.0 : m_paths->getLengths()[row];
}

double ActuatorForces::pathLengtheningSpeed(int actuator) const {
  const int row = m_path_row[static_cast<size_t>(actuator)];
  return row < 0 ? 0.0 : m_paths->getLengtheningSpeeds()[row];
}

std::string ActuatorForces::describeNonFinite() const {
  const std::vector<Actuator>& actuators = m_model.actuators();
  for (int i = 0; i < size(); ++i) {
    const Actuator& a = actuators[i];
    const std::string who = "actuator \"" + a.name + "\" (" + actuatorKindName(a.kind) + ")";
    if (actuatorHasControl(a.kind) && !std::isfinite(m_controls[i]))
      return who + ": control = " + detail::formatNumber(m_controls[i]);
    if (m_path_row[i] >= 0 && !std::isfinite(pathLength(i)))
      return who + ": path length = " + detail::formatNumber(pathLength(i)) + " m";
    if (m_path_row[i] >= 0 && !std::isfinite(pathLengtheningSpeed(i)))
      return who + ": path lengthening speed = " + detail::formatNumber(pathLengtheningSpeed(i)) + " m/s";
    if (!std::isfinite(m_forces[i]))
      return who + ": " + (m_path_row[i] >= 0 ? "tension" : "force") + " = " + detail::formatNumber(m_forces[i]);
  }
  return std::string();
}

}  // namespace myospace
