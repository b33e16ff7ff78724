/// @file actuator_xml.cpp
/// Native XML for actuators (see actuator_xml.h, docs/model-format.md).

#include "io/actuator_xml.h"

#include <cmath>
#include <cstring>
#include <string>

namespace myospace {
namespace {

std::string num(double v) { return detail::formatNumber(v); }
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

const ActuatorKind kKinds[] = {ActuatorKind::Coordinate, ActuatorKind::Torque, ActuatorKind::Point,
                               ActuatorKind::Path, ActuatorKind::PathSpring};

Actuator readActuator(const xml::Element& e) {
  Actuator a;
  a.source = e.where();
  for (ActuatorKind k : kKinds)
    if (std::strcmp(e.tag(), actuatorKindName(k)) == 0) a.kind = k;
  std::vector<std::string> allowed = {"name", "applies_force"};
  if (actuatorHasControl(a.kind)) allowed.insert(allowed.end(), {"optimal_force", "min_control", "max_control"});
  switch (a.kind) {
    case ActuatorKind::Coordinate: allowed.push_back("coordinate"); break;
    case ActuatorKind::Torque: allowed.insert(allowed.end(), {"body_a", "body_b", "axis", "torque_is_global"}); break;
    case ActuatorKind::Point:
      allowed.insert(allowed.end(), {"body", "point", "point_is_global", "direction", "force_is_global"});
      break;
    case ActuatorKind::Path: break;
    case ActuatorKind::PathSpring: allowed.insert(allowed.end(), {"resting_length", "stiffness", "dissipation"}); break;
  }
  e.allowAttributes(allowed);
  a.name = e.requireString("name");
  a.applies_force = e.boolean("applies_force", true);
  if (actuatorHasControl(a.kind)) {
    a.optimal_force = e.number("optimal_force", a.optimal_force);
    a.min_control = e.number("min_control", a.min_control);
    a.max_control = e.number("max_control", a.max_control);
  }
  const bool has_path = a.kind == ActuatorKind::Path || a.kind == ActuatorKind::PathSpring;
  if (has_path) {
    e.children({"path"});
    const std::optional<xml::Element> path = e.optionalChild("path");
    if (!path) e.fail("missing required element <path>");
    a.path = readPathElement(*path);
  } else {
    e.children({});
  }
  switch (a.kind) {
    case ActuatorKind::Coordinate: a.coordinate = e.requireString("coordinate"); break;
    case ActuatorKind::Torque:
      a.body_a = e.requireString("body_a");
      a.body_b = e.string("body_b", "");
      a.axis = e.vec3("axis", a.axis);
      a.torque_is_global = e.boolean("torque_is_global", a.torque_is_global);
      break;
    case ActuatorKind::Point:
      a.body = e.requireString("body");
      a.point = e.vec3("point", a.point);
      a.point_is_global = e.boolean("point_is_global", a.point_is_global);
      a.direction = e.vec3("direction", a.direction);
      a.force_is_global = e.boolean("force_is_global", a.force_is_global);
      break;
    case ActuatorKind::Path: break;
    case ActuatorKind::PathSpring:
      a.resting_length = e.requireNumber("resting_length");
      a.stiffness = e.requireNumber("stiffness");
      a.dissipation = e.requireNumber("dissipation");
      break;
  }
  return a;
}

}  // namespace

void readActuators(const xml::Element& actuators, std::vector<Actuator>& out) {
  actuators.allowAttributes({});
  for (const xml::Element& e : actuators.children({"coordinate_actuator", "torque_actuator", "point_actuator",
                                                   "path_actuator", "path_spring"}))
    out.push_back(readActuator(e));
}

void writeActuators(tinyxml2::XMLPrinter& printer, const std::vector<Actuator>& actuators) {
  if (actuators.empty()) return;
  auto attribute = [&](const char* name, const std::string& value) { printer.PushAttribute(name, value.c_str()); };
  auto flag = [&](const char* name, bool value) { attribute(name, value ? "true" : "false"); };
  printer.OpenElement("actuators");
  for (const Actuator& a : actuators) {
    printer.OpenElement(actuatorKindName(a.kind));
    attribute("name", a.name);
    if (actuatorHasControl(a.kind)) {
      attribute("optimal_force", num(a.optimal_force));
      if (std::isfinite(a.min_control)) attribute("min_control", num(a.min_control));
      if (std::isfinite(a.max_control)) attribute("max_control", num(a.max_control));
    }
    if (!a.applies_force) flag("applies_force", false);
    switch (a.kind) {
      case ActuatorKind::Coordinate: attribute("coordinate", a.coordinate); break;
      case ActuatorKind::Torque:
        attribute("body_a", a.body_a);
        if (!a.body_b.empty()) attribute("body_b", a.body_b);
        attribute("axis", vec(a.axis));
        flag("torque_is_global", a.torque_is_global);
        break;
      case ActuatorKind::Point:
        attribute("body", a.body);
        attribute("point", vec(a.point));
        flag("point_is_global", a.point_is_global);
        attribute("direction", vec(a.direction));
        flag("force_is_global", a.force_is_global);
        break;
      case ActuatorKind::Path: break;
      case ActuatorKind::PathSpring:
        attribute("resting_length", num(a.resting_length));
        attribute("stiffness", num(a.stiffness));
        attribute("dissipation", num(a.dissipation));
        break;
    }
    if (a.kind == ActuatorKind::Path || a.kind == ActuatorKind::PathSpring) writePathElement(printer, a.path);
    printer.CloseElement();
  }
  printer.CloseElement();
}

}  // namespace myospace
