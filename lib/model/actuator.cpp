/// @file actuator.cpp
/// Actuator kinds' names and the validation of a model's actuators (model/actuator.h).

#include "model/actuator.h"

#include <cmath>
#include <set>

namespace myospace {
namespace {

std::string quote(const std::string& s) { return "\"" + s + "\""; }
std::string num(double v) { return detail::formatNumber(v); }

class ActuatorValidator {
 public:
  explicit ActuatorValidator(const Model& model) : m_model(model) {}

  std::map<std::string, int> run() {
    std::map<std::string, int> index;
    const std::vector<Actuator>& actuators = m_model.actuators();
    for (size_t i = 0; i < actuators.size(); ++i) {
      const Actuator& a = actuators[i];
      m_where = a.source;
      m_element = "<" + std::string(actuatorKindName(a.kind)) + " name=" + quote(a.name) + ">";
      if (a.name.empty()) fail("name is empty");
      if (m_model.findMuscleIndex(a.name) >= 0)
        fail("a muscle with this name is already defined (muscles and actuators share one name space, as "
             "OpenSim's ForceSet)");
      if (!index.emplace(a.name, static_cast<int>(i)).second) fail("an actuator with this name is already defined");
      check(a);
    }
    return index;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw InputError(m_where, m_element, message); }

  void finite(const char* field, double v, const char* unit) const {
    if (!std::isfinite(v)) fail(std::string(field) + " = " + num(v) + unit + ": must be finite");
  }
  void finite(const char* field, const Vec3& v) const {
    if (!v.allFinite()) fail(std::string(field) + ": must be finite");
  }
  void nonzero(const char* field, const Vec3& v) const {
    finite(field, v);
    if (!(v.norm() > 0)) fail(std::string(field) + " = \"0 0 0\": must be a nonzero vector (it is normalised)");
  }
  void body(const char* field, const std::string& name) const {
    if (m_model.findBodyIndex(name) < 0) fail(std::string(field) + " = " + quote(name) + " is not a body");
  }

  // a coordinate that has a scalar value (via and moving points depend on it)
  void scalarCoordinate(const SourceLocation& w, const std::string& e, const std::string& field,
                        const std::string& name) const {
    const int c = m_model.findCoordinateIndex(name);
    if (c < 0) throw InputError(w, e, field + " = " + quote(name) + " is not a coordinate");
    for (const Joint& j : m_model.joints())
      for (size_t k = 0; k < j.coordinates.size(); ++k)
        if (j.coordinates[k].name == name &&
            isQuaternionCoordinate(j.kind, static_cast<int>(k)))
          throw InputError(w, e, field + " = " + quote(name) + " is a rotational coordinate of " +
                                     jointKindName(j.kind) + " joint " + quote(j.name) +
                                     " (a quaternion), which has no scalar value to depend on");
  }

  void path(const Actuator& a) const {
    const std::vector<PathPoint>& points = a.path.points;
    if (points.size() < 2)
      fail("path has " + std::to_string(points.size()) + " point(s); needs at least 2 (its two ends)");
    for (size_t pi = 0; pi < points.size(); ++pi) {
      const PathPoint& p = points[pi];
      const char* tag = p.kind == PathPointKind::Fixed ? "fixed_point"
                        : p.kind == PathPointKind::Via ? "via_point"
                                                       : "moving_point";
      const std::string pe = p.name.empty() ? std::string("<") + tag + ">"
                                            : std::string("<") + tag + " name=" + quote(p.name) + ">";
      const SourceLocation& w = p.source.line > 0 || !p.source.file.empty() ? p.source : a.source;
      if (m_model.findBodyIndex(p.body) < 0) throw InputError(w, pe, "body = " + quote(p.body) + " is not a body");
      if (!p.location.allFinite()) throw InputError(w, pe, "location: must be finite");
      if (p.kind == PathPointKind::Via) {
        if (pi == 0 || pi + 1 == points.size())
          throw InputError(w, pe, std::string("a via point cannot be the ") + (pi == 0 ? "first" : "last") +
                                      " point of " + quote(a.name) + "'s path; the path ends must always be active");
        scalarCoordinate(w, pe, "coordinate", p.coordinate);
        if (!std::isfinite(p.range_min) || !std::isfinite(p.range_max) || p.range_min > p.range_max)
          throw InputError(w, pe, "range = " + quote(num(p.range_min) + " " + num(p.range_max)) +
                                      ": must be finite with min <= max");
      }
      if (p.kind == PathPointKind::Moving)
        for (int k = 0; k < 3; ++k)
          if (!p.moving_coordinate[k].empty())
            scalarCoordinate(w, pe, std::string(1, "xyz"[k]) + " coordinate", p.moving_coordinate[k]);
    }
    const int count = static_cast<int>(points.size());
    for (const PathWrap& wrap : a.path.wraps) {
      const SourceLocation& w = wrap.source.line > 0 || !wrap.source.file.empty() ? wrap.source : a.source;
      const std::string we = "<wrap object=" + quote(wrap.wrap_object) + ">";
      if (a.path.interpolation != PathInterpolation::Straight)
        throw InputError(w, we, "wraps a catmull_rom path; wrapping is defined for straight paths");
      bool found = false;
      for (const WrapObject& o : m_model.data().wrap_objects) found = found || o.name == wrap.wrap_object;
      if (!found) throw InputError(w, we, "object = " + quote(wrap.wrap_object) + " is not a wrap object");
      const bool whole = wrap.range_begin == -1 && wrap.range_end == -1;
      if (!whole && !(wrap.range_begin >= 1 && wrap.range_begin <= wrap.range_end && wrap.range_end <= count))
        throw InputError(w, we, "range = \"" + std::to_string(wrap.range_begin) + " " +
                                    std::to_string(wrap.range_end) + "\": must be -1 -1 or 1 <= begin <= end <= " +
                                    std::to_string(count));
    }
  }

  void check(const Actuator& a) const {
    if (actuatorHasControl(a.kind)) {
      finite("optimal_force", a.optimal_force, "");
      if (std::isnan(a.min_control) || std::isnan(a.max_control) || a.min_control > a.max_control)
        fail("min_control = " + num(a.min_control) + ", max_control = " + num(a.max_control) +
             ": min must be <= max");
    }
    switch (a.kind) {
      case ActuatorKind::Coordinate:
        if (m_model.findCoordinateIndex(a.coordinate) < 0)
          fail("coordinate = " + quote(a.coordinate) + " is not a coordinate");
        break;
      case ActuatorKind::Torque:
        body("body_a", a.body_a);
        if (!a.body_b.empty()) body("body_b", a.body_b);
        if (a.body_a == a.body_b) fail("body_a = body_b = " + quote(a.body_a) + ": the torques would cancel");
        nonzero("axis", a.axis);
        break;
      case ActuatorKind::Point:
        body("body", a.body);
        finite("point", a.point);
        nonzero("direction", a.direction);
        break;
      case ActuatorKind::PathSpring:
        finite("resting_length", a.resting_length, " m");
        if (!(a.resting_length >= 0)) fail("resting_length = " + num(a.resting_length) + " m; must be >= 0");
        finite("stiffness", a.stiffness, " N/m");
        if (!(a.stiffness >= 0)) fail("stiffness = " + num(a.stiffness) + " N/m; must be >= 0");
        finite("dissipation", a.dissipation, " s/m");
        if (!(a.dissipation >= 0)) fail("dissipation = " + num(a.dissipation) + " s/m; must be >= 0");
        path(a);
        break;
      case ActuatorKind::Path:
        path(a);
        break;
    }
  }

  const Model& m_model;
  SourceLocation m_where;
  std::string m_element;
};

}  // namespace

const char* actuatorKindName(ActuatorKind kind) {
  switch (kind) {
    case ActuatorKind::Coordinate: return "coordinate_actuator";
    case ActuatorKind::Torque: return "torque_actuator";
    case ActuatorKind::Point: return "point_actuator";
    case ActuatorKind::Path: return "path_actuator";
    case ActuatorKind::PathSpring: return "path_spring";
  }
  return "actuator";
}

const char* actuatorOpenSimClass(ActuatorKind kind) {
  switch (kind) {
    case ActuatorKind::Coordinate: return "CoordinateActuator";
    case ActuatorKind::Torque: return "TorqueActuator";
    case ActuatorKind::Point: return "PointActuator";
    case ActuatorKind::Path: return "PathActuator";
    case ActuatorKind::PathSpring: return "PathSpring";
  }
  return "Actuator";
}

std::map<std::string, int> validateActuators(const Model& model) { return ActuatorValidator(model).run(); }

}  // namespace myospace
