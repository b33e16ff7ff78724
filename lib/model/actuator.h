#pragma once
/// @file actuator.h
/// Actuators and path springs of a model (docs/model-format.md, `<actuators>`): the
/// non-muscle force elements of OpenSim 4 that the native format holds, with OpenSim's
/// parameters, defaults and force laws (opensim-core: CoordinateActuator, TorqueActuator,
/// PointActuator, PathActuator, PathSpring).
///
/// Each actuator but the path spring takes a control c (a scenario signal, like a
/// muscle's excitation; 0 when none is given, as in OpenSim without a controller) and
/// produces actuation a = c * optimal_force. Like OpenSim in forward dynamics, the control
/// is not clamped to [min_control, max_control]: those bounds are for control solvers.
/// - coordinate: generalized force a (N m or N) on the coordinate's generalized speed.
/// - torque: torque a * axis/|axis| on body_a (axis in ground when torque_is_global, else
///   in body_a's frame) and its opposite on body_b.
/// - point: force a * direction/|direction| on `body` at `point` (direction in ground when
///   force_is_global, else in the body frame; point in the body frame, or, when
///   point_is_global, the body point that is at that ground position at the current state).
/// - path: tension a (N, > 0 shortens) along the path, generalized force -L(q)^T a, with
///   L = dl/dq the path's Jacobian (the muscles' machinery, skeleton/muscle_path.h).
/// - path_spring (no control): tension = stiffness * stretch * (1 + dissipation * l_dot),
///   stretch = max(l - resting_length, 0), along its path like a path actuator.
/// Plain data; validated by Model (validateActuators()).

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/math.h"
#include "model/model.h"

namespace myospace {

enum class ActuatorKind { Coordinate, Torque, Point, Path, PathSpring };

/// The native element name: coordinate_actuator, torque_actuator, point_actuator,
/// path_actuator, path_spring.
const char* actuatorKindName(ActuatorKind kind);
/// OpenSim's class name: CoordinateActuator, ..., PathSpring.
const char* actuatorOpenSimClass(ActuatorKind kind);
/// Whether the kind takes a control (all but the path spring).
inline bool actuatorHasControl(ActuatorKind kind) { return kind != ActuatorKind::PathSpring; }

/// One actuator (or path spring). Fields a kind does not use keep their defaults.
struct Actuator {
  std::string name;
  ActuatorKind kind = ActuatorKind::Coordinate;
  /// N m (coordinate on a rotational coordinate, torque) or N: actuation per unit control.
  double optimal_force = 1;
  /// Control bounds for control solvers (not applied in forward simulation, as OpenSim).
  double min_control = -std::numeric_limits<double>::infinity();
  double max_control = std::numeric_limits<double>::infinity();
  /// false: kept, produces no force (OpenSim appliesForce = false).
  bool applies_force = true;
  // coordinate
  std::string coordinate;
  // torque
  std::string body_a, body_b;  ///< body_b empty: the torque acts on body_a alone
  Vec3 axis = Vec3::UnitZ();
  bool torque_is_global = true;
  // point
  std::string body;
  Vec3 point = Vec3::Zero();  ///< m, body frame (ground when point_is_global)
  bool point_is_global = false;
  Vec3 direction = Vec3::UnitX();
  bool force_is_global = false;
  // path, path_spring
  MusclePath path;
  // path_spring
  double resting_length = 0;  ///< m
  double stiffness = 0;       ///< N/m
  double dissipation = 0;     ///< s/m
  SourceLocation source;
};

/// Validates `model`'s actuators against the rest of the model (names unique among
/// muscles and actuators, bodies and coordinates exist, finite parameters, axis and
/// direction nonzero, stiffness and resting length >= 0, paths as muscle paths) and
/// returns the index by name. Called by Model's constructor.
/// @throws InputError naming file:line, element and bad value.
std::map<std::string, int> validateActuators(const Model& model);

}  // namespace myospace
