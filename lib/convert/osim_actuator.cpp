/// @file osim_actuator.cpp
/// OpenSim .osim reader, the non-muscle actuators of the ForceSet (and of the Model's
/// <components>, where Moco-era files keep forces): CoordinateActuator, TorqueActuator,
/// PointActuator, PathActuator and PathSpring, with OpenSim 4.x's defaults where the file
/// omits a property (opensim-core constructProperties, checked with opensim 4.6's dump()):
/// - every actuator: appliesForce true, min_control -inf, max_control +inf, optimal_force 1;
/// - CoordinateActuator: coordinate (required);
/// - TorqueActuator: bodyA (required), bodyB (none), axis 0 0 1, torque_is_global true;
/// - PointActuator: body (required), point 0 0 0, point_is_global false, direction 1 0 0,
///   force_is_global false;
/// - PathActuator: GeometryPath;
/// - PathSpring: GeometryPath, resting_length, stiffness, dissipation (OpenSim's defaults
///   are NaN, so required).

#include <cmath>
#include <cstring>
#include <limits>

#include "convert/osim_reader.h"

namespace myospace::osim {
namespace {

// an OpenSim control bound: a number, or "Inf", "-Inf"
double controlBound(const OsimNode& node, const char* tag, double default_value) {
  const std::string text = node.string(tag, "");
  if (text.empty()) return default_value;
  if (text == "Inf" || text == "inf" || text == "+Inf") return std::numeric_limits<double>::infinity();
  if (text == "-Inf" || text == "-inf") return -std::numeric_limits<double>::infinity();
  return node.number(tag, default_value);
}

}  // namespace

bool OsimReader::isActuatorClass(const std::string& tag) {
  return tag == "CoordinateActuator" || tag == "TorqueActuator" || tag == "PointActuator" || tag == "PathActuator" ||
         tag == "PathSpring";
}

std::vector<OsimNode> OsimReader::forceObjects(const OsimNode& model) const {
  std::vector<OsimNode> forces = model.objects("ForceSet");
  // OpenSim 4 (Moco) models add forces with Model::addComponent: <Model><components>
  if (const std::optional<OsimNode> components = model.child("components"))
    if (components->element()->Parent() == model.element())
      for (const OsimNode& c : components->children()) forces.push_back(c);
  return forces;
}

void OsimReader::readActuator(const OsimNode& node) {
  const std::string tag = node.tag();
  Actuator a;
  a.name = node.name();
  a.source = node.where();
  if (a.name.empty()) node.fail("an actuator needs a name");
  const std::string owner = "/forceset/" + a.name;
  std::vector<const char*> known = {"appliesForce", "isDisabled", "components"};
  if (tag != "PathSpring") known.insert(known.end(), {"min_control", "max_control", "optimal_force"});
  if (tag == "CoordinateActuator") {
    a.kind = ActuatorKind::Coordinate;
    known.push_back("coordinate");
  } else if (tag == "TorqueActuator") {
    a.kind = ActuatorKind::Torque;
    known.insert(known.end(), {"bodyA", "bodyB", "axis", "torque_is_global"});
  } else if (tag == "PointActuator") {
    a.kind = ActuatorKind::Point;
    known.insert(known.end(), {"body", "point", "point_is_global", "direction", "force_is_global"});
  } else if (tag == "PathActuator") {
    a.kind = ActuatorKind::Path;
    known.push_back("GeometryPath");
  } else {
    a.kind = ActuatorKind::PathSpring;
    known.insert(known.end(), {"GeometryPath", "resting_length", "stiffness", "dissipation"});
  }
  m_diag.checkChildren(node, known);
  if (const std::optional<OsimNode> components = node.child("components"))
    if (!components->children().empty())
      m_diag.unrepresentable(*components, "subcomponents of an actuator are not represented");

  a.applies_force = node.has("appliesForce") ? node.flag("appliesForce", true) : !node.flag("isDisabled", false);
  if (!a.applies_force) m_diag.note(node, "appliesForce = false: kept, applies no force");
  if (actuatorHasControl(a.kind)) {
    a.optimal_force = node.number("optimal_force", 1.0);
    a.min_control = controlBound(node, "min_control", -std::numeric_limits<double>::infinity());
    a.max_control = controlBound(node, "max_control", std::numeric_limits<double>::infinity());
  }

  // a body named by a property (a name or a component path), which must be a body frame
  auto body = [&](const char* property) -> std::string {
    const std::optional<OsimNode> p = node.child(property);
    if (!p || p->text().empty() || p->text() == "Unassigned") node.fail(std::string("missing property <") + property + ">");
    const ResolvedFrame frame = resolveFrame(p->text(), owner, *p);
    if (!frame.offset.position.isZero(0) || !frame.offset.orientation.isZero(0))
      p->fail(std::string(property) + " = \"" + p->text() + "\" is an offset frame; OpenSim's " + tag + " acts on a body");
    return frame.body;
  };
  switch (a.kind) {
    case ActuatorKind::Coordinate: {
      const std::optional<OsimNode> c = node.child("coordinate");
      if (!c || c->text().empty() || c->text() == "Unassigned") node.fail("missing property <coordinate>");
      a.coordinate = resolveCoordinate(c->text(), owner, *c);
      break;
    }
    case ActuatorKind::Torque:
      a.body_a = body("bodyA");
      if (node.has("bodyB") && node.string("bodyB", "") != "Unassigned") a.body_b = body("bodyB");
      a.axis = node.vec3("axis", Vec3::UnitZ());
      a.torque_is_global = node.flag("torque_is_global", true);
      break;
    case ActuatorKind::Point:
      a.body = body("body");
      a.point = node.vec3("point", Vec3::Zero());
      a.point_is_global = node.flag("point_is_global", false);
      a.direction = node.vec3("direction", Vec3::UnitX());
      a.force_is_global = node.flag("force_is_global", false);
      break;
    case ActuatorKind::PathSpring:
      for (const char* required : {"resting_length", "stiffness", "dissipation"})
        if (!node.has(required) || node.string(required, "") == "NaN")
          node.fail(std::string("missing property <") + required + "> (OpenSim's default is NaN)");
      a.resting_length = node.number("resting_length", 0);
      a.stiffness = node.number("stiffness", 0);
      a.dissipation = node.number("dissipation", 0);
      [[fallthrough]];
    case ActuatorKind::Path: {
      const std::optional<OsimNode> path = node.child("GeometryPath");
      if (!path) node.fail("missing property <GeometryPath>");
      // the muscles' path reader (osim_muscle.cpp), through a muscle that carries the path
      Muscle carrier;
      carrier.name = a.name;
      carrier.source = a.source;
      readPath(node, *path, owner + "/" + (path->name().empty() ? "geometrypath" : path->name()), carrier);
      a.path = std::move(carrier.path);
      break;
    }
  }
  if (a.kind == ActuatorKind::Torque && a.body_a == a.body_b)
    node.fail("bodyA = bodyB = \"" + a.body_a + "\": the torque and its reaction cancel");
  if ((a.kind == ActuatorKind::Torque && a.axis.norm() == 0) || (a.kind == ActuatorKind::Point && a.direction.norm() == 0))
    node.fail(std::string(a.kind == ActuatorKind::Torque ? "axis" : "direction") + " = 0 0 0");
  m_data.actuators.push_back(std::move(a));
}

bool canMoveActuatorsToParent(const ModelData& d, const std::string& name, bool identity) {
  if (identity) return true;
  for (const Actuator& a : d.actuators)
    for (const PathPoint& p : a.path.points)
      if (p.body == name && p.kind == PathPointKind::Moving) return false;
  return true;
}

void moveActuatorsToParent(ModelData& d, const std::string& name, const std::string& parent, const Eigen::Matrix3d& R,
                           const Vec3& t) {
  for (Actuator& a : d.actuators) {
    if (a.body_a == name) {
      a.body_a = parent;
      if (!a.torque_is_global) a.axis = R * a.axis;
    }
    if (a.body_b == name) a.body_b = parent;  // the reaction: the same ground vector
    if (a.body == name) {
      a.body = parent;
      if (!a.point_is_global) a.point = R * a.point + t;
      if (!a.force_is_global) a.direction = R * a.direction;
    }
    for (PathPoint& p : a.path.points)
      if (p.body == name) {
        p.body = parent;
        if (p.kind != PathPointKind::Moving) p.location = R * p.location + t;
      }
  }
}

}  // namespace myospace::osim
