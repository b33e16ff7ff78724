#pragma once
/// @file actuator_forces.h
/// The generalized forces of a model's actuators and path springs (model/actuator.h) at
/// the Skeleton's working state, for the plant's right-hand side (sim/plant.h).
///
/// Per actuator, its force (`forces()`): the actuation c * optimal_force (N m or N; a path
/// actuator's tension, N) or a path spring's tension (N); 0 for one with applies_force =
/// false. Its generalized force, added to tau:
/// - coordinate: + force on the coordinate's generalized speed;
/// - torque: J_w,A^T T - J_w,B^T T with T = force * axis/|axis| in ground (turned from
///   body_a's frame when not torque_is_global) and J_w the bodies' angular Jacobians;
/// - point: J_p^T F with F = force * direction/|direction| in ground (turned from the
///   body frame when not force_is_global) and J_p the station Jacobian at the point;
/// - path, path_spring: -L^T tension, L the path's Jacobian (skeleton/muscle_path.h), as
///   for a muscle's tendon force (Eq 3).
/// Path spring (OpenSim PathSpring::getTension): tension = stiffness * max(l - l_rest, 0)
/// * (1 + dissipation * l_dot).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"

namespace myospace {

/// Controls at time t, one per actuator in Model::actuators() order (path springs' entries
/// unused), written into `controls`. Must not allocate.
using ControlFunction = std::function<void(double t, VectorX& controls)>;

class ActuatorForces {
 public:
  /// Keeps references to `model` and `skeleton`, which must outlive this object.
  ActuatorForces(const Model& model, const Skeleton& skeleton);
  ~ActuatorForces();

  int size() const { return static_cast<int>(m_model.actuators().size()); }
  bool empty() const { return size() == 0; }

  void setControlFunction(ControlFunction f) { m_control_function = std::move(f); }
  /// Holds these controls (size size()) until changed (replaces any function).
  void setHeldControls(const VectorX& controls);

  /// Controls that replace, for these actuators (indices into Model::actuators()), what the
  /// control function or the held controls give: the controller's reserve actuators.
  void setControlOverrides(const std::vector<int>& actuators, const VectorX& controls);
  /// The generalized force per unit control (N m or N) of each listed actuator at the
  /// Skeleton's working state, one column each (nu x actuators.size()): coordinate e_u
  /// optimal_force, torque and point J^T of the unit torque or force times optimal_force,
  /// path -L^T optimal_force (the paths are updated). 0 for applies_force = false. Path
  /// springs take no control (MYO_DEMAND).
  void calcControlGains(const std::vector<int>& actuators, MatrixX& gains);

  /// The actuators' forces at time t and the Skeleton's working state, their generalized
  /// forces added into `tau` (size nu). `positions_changed` false: only u changed since the
  /// last call (path geometry is kept, speeds recomputed). Allocates nothing.
  void addGeneralizedForces(double t, bool positions_changed, VectorX& tau);

  const VectorX& controls() const { return m_controls; }  ///< at the last call
  const VectorX& forces() const { return m_forces; }      ///< N m or N, at the last call
  /// Path lengths (m) and lengthening speeds (m/s) of the path actuators and springs, by
  /// actuator index (0 for other kinds), at the last call.
  double pathLength(int actuator) const;
  double pathLengtheningSpeed(int actuator) const;

  /// The first non-finite value of the last call (control, force, or generalized force
  /// contribution), as "actuator "x" (path_spring): tension = nan at ..."; empty if none.
  std::string describeNonFinite() const;

 private:
  const Model& m_model;
  const Skeleton& m_skeleton;
  std::vector<const MusclePath*> m_path_list;
  std::unique_ptr<MusclePaths> m_paths;  // path actuators' and springs' paths
  std::vector<int> m_path_row;            // per actuator: row in m_paths, or -1
  std::vector<int> m_u_index;             // coordinate actuators: their u
  std::vector<int> m_body_a, m_body_b;    // torque / point actuators' bodies (-1: none)
  void addNonPathForce(int actuator, double force, VectorX& tau);

  ControlFunction m_control_function;
  std::vector<int> m_override_index;
  std::vector<double> m_override_value;
  VectorX m_held, m_controls, m_forces, m_tension, m_path_tau, m_scratch_tau;
  MatrixX m_jacobian;
  std::vector<PointForce> m_point_force;
};

}  // namespace myospace
