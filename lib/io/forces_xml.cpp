/// @file forces_xml.cpp
/// Native XML of the passive force elements and the point-on-line and constant-distance
/// constraints (docs/model-format.md, `<forces>`, `<constraints>`). Values are checked by
/// the Model (model/force_elements.cpp, model/model.cpp); here only the format.

#include "io/forces_xml.h"

#include <cstring>

namespace myospace {
namespace {

using xml::Element;

std::string num(double v) { return detail::formatNumber(v); }
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

FrameOffset readFrameChild(const Element& parent, const char* tag) {
  FrameOffset frame;
  if (const std::optional<Element> e = parent.optionalChild(tag)) {
    e->allowAttributes({"position", "orientation"});
    e->children({});
    frame.position = e->vec3("position", Vec3::Zero());
    frame.orientation = e->vec3("orientation", Vec3::Zero());
  }
  return frame;
}

CoordinateLimitForce readLimit(const Element& e) {
  e.allowAttributes({"name", "coordinate", "upper_limit", "lower_limit", "upper_stiffness", "lower_stiffness",
                     "damping", "transition"});
  e.children({});
  CoordinateLimitForce c;
  c.source = e.where();
  c.name = e.string("name", "");
  c.coordinate = e.requireString("coordinate");
  c.upper_limit = e.requireNumber("upper_limit");
  c.lower_limit = e.requireNumber("lower_limit");
  c.upper_stiffness = e.requireNumber("upper_stiffness");
  c.lower_stiffness = e.requireNumber("lower_stiffness");
  c.damping = e.number("damping", 0.0);
  c.transition = e.requireNumber("transition");
  return c;
}

CoordinateSpring readSpring(const Element& e) {
  e.allowAttributes({"name", "coordinate", "stiffness", "rest_value", "viscosity"});
  e.children({});
  CoordinateSpring c;
  c.source = e.where();
  c.name = e.string("name", "");
  c.coordinate = e.requireString("coordinate");
  c.stiffness = e.requireNumber("stiffness");
  c.rest_value = e.number("rest_value", 0.0);
  c.viscosity = e.number("viscosity", 0.0);
  return c;
}

PointSpring readPointSpring(const Element& e) {
  e.allowAttributes({"name", "body1", "body2", "point1", "point2", "stiffness", "rest_length"});
  e.children({});
  PointSpring s;
  s.source = e.where();
  s.name = e.string("name", "");
  s.body1 = e.requireString("body1");
  s.body2 = e.requireString("body2");
  s.point1 = e.vec3("point1", Vec3::Zero());
  s.point2 = e.vec3("point2", Vec3::Zero());
  s.stiffness = e.requireNumber("stiffness");
  s.rest_length = e.number("rest_length", 0.0);
  return s;
}

Bushing readBushing(const Element& e) {
  e.allowAttributes({"name", "body1", "body2", "rotational_stiffness", "translational_stiffness",
                     "rotational_damping", "translational_damping"});
  e.children({"frame1", "frame2"});
  Bushing b;
  b.source = e.where();
  b.name = e.string("name", "");
  b.body1 = e.requireString("body1");
  b.body2 = e.requireString("body2");
  b.frame1 = readFrameChild(e, "frame1");
  b.frame2 = readFrameChild(e, "frame2");
  b.rotational_stiffness = e.vec3("rotational_stiffness", Vec3::Zero());
  b.translational_stiffness = e.vec3("translational_stiffness", Vec3::Zero());
  b.rotational_damping = e.vec3("rotational_damping", Vec3::Zero());
  b.translational_damping = e.vec3("translational_damping", Vec3::Zero());
  return b;
}

ContactSurface readSurface(const Element& e) {
  const bool sphere = std::strcmp(e.tag(), "sphere") == 0;
  if (sphere)
    e.allowAttributes({"name", "body", "radius", "stiffness", "dissipation", "static_friction", "dynamic_friction",
                       "viscous_friction"});
  else
    e.allowAttributes({"name", "body", "stiffness", "dissipation", "static_friction", "dynamic_friction",
                       "viscous_friction"});
  e.children({"frame"});
  ContactSurface s;
  s.source = e.where();
  s.shape = sphere ? ContactShape::Sphere : ContactShape::HalfSpace;
  s.name = e.string("name", "");
  s.body = e.requireString("body");
  s.frame = readFrameChild(e, "frame");
  if (sphere) s.radius = e.requireNumber("radius");
  s.stiffness = e.requireNumber("stiffness");
  s.dissipation = e.number("dissipation", 0.0);
  s.static_friction = e.number("static_friction", 0.0);
  s.dynamic_friction = e.number("dynamic_friction", 0.0);
  s.viscous_friction = e.number("viscous_friction", 0.0);
  return s;
}

ContactForce readContact(const Element& e) {
  e.allowAttributes({"name", "transition_velocity"});
  ContactForce c;
  c.source = e.where();
  c.name = e.string("name", "");
  c.transition_velocity = e.number("transition_velocity", 0.01);
  for (const Element& s : e.children({"sphere", "half_space"})) c.surfaces.push_back(readSurface(s));
  return c;
}

CoordinateExpression readCoordinateExpression(const Element& e) {
  e.allowAttributes({"name", "coordinate", "expression"});
  e.children({});
  CoordinateExpression c;
  c.source = e.where();
  c.name = e.string("name", "");
  c.coordinate = e.requireString("coordinate");
  c.expression = e.requireString("expression");
  return c;
}

PointExpression readPointExpression(const Element& e) {
  e.allowAttributes({"name", "body1", "body2", "point1", "point2", "expression"});
  e.children({});
  PointExpression p;
  p.source = e.where();
  p.name = e.string("name", "");
  p.body1 = e.requireString("body1");
  p.body2 = e.requireString("body2");
  p.point1 = e.vec3("point1", Vec3::Zero());
  p.point2 = e.vec3("point2", Vec3::Zero());
  p.expression = e.requireString("expression");
  return p;
}

SmoothContactSurface readSmoothSurface(const Element& e, bool sphere) {
  if (sphere) e.allowAttributes({"name", "body", "radius"});
  else e.allowAttributes({"name", "body"});
  e.children({"frame"});
  SmoothContactSurface s;
  s.source = e.where();
  s.name = e.string("name", "");
  s.body = e.requireString("body");
  s.frame = readFrameChild(e, "frame");
  if (sphere) s.radius = e.requireNumber("radius");
  return s;
}

SmoothContact readSmoothContact(const Element& e) {
  e.allowAttributes({"name", "stiffness", "dissipation", "static_friction", "dynamic_friction", "viscous_friction",
                     "transition_velocity", "constant_contact_force", "hertz_smoothing",
                     "hunt_crossley_smoothing"});
  SmoothContact c;
  c.source = e.where();
  c.name = e.string("name", "");
  bool sphere = false, half_space = false;
  for (const Element& s : e.children({"sphere", "half_space"})) {
    const bool is_sphere = std::strcmp(s.tag(), "sphere") == 0;
    bool& seen = is_sphere ? sphere : half_space;
    if (seen) s.fail(std::string("a second <") + s.tag() + ">: a smooth contact has one sphere and one half space");
    seen = true;
    (is_sphere ? c.sphere : c.half_space) = readSmoothSurface(s, is_sphere);
  }
  if (!sphere || !half_space) e.fail(std::string("missing <") + (sphere ? "half_space" : "sphere") + ">");
  c.stiffness = e.requireNumber("stiffness");
  c.dissipation = e.number("dissipation", 0.0);
  c.static_friction = e.number("static_friction", 0.0);
  c.dynamic_friction = e.number("dynamic_friction", 0.0);
  c.viscous_friction = e.number("viscous_friction", 0.0);
  c.transition_velocity = e.number("transition_velocity", 0.01);
  c.constant_contact_force = e.number("constant_contact_force", 1e-5);
  c.hertz_smoothing = e.number("hertz_smoothing", 300.0);
  c.hunt_crossley_smoothing = e.number("hunt_crossley_smoothing", 50.0);
  return c;
}

class Printer {
 public:
  explicit Printer(tinyxml2::XMLPrinter& p) : m_p(p) {}
  void open(const char* tag) { m_p.OpenElement(tag); }
  void close() { m_p.CloseElement(); }
  void attr(const char* name, const std::string& value) { m_p.PushAttribute(name, value.c_str()); }
  void attr(const char* name, double value) { attr(name, num(value)); }
  void attr(const char* name, const Vec3& value) { attr(name, vec(value)); }
  void name(const std::string& n) {
    if (!n.empty()) attr("name", n);
  }
  void frame(const char* tag, const FrameOffset& f) {
    if (f.position.isZero(0) && f.orientation.isZero(0)) return;
    open(tag);
    attr("position", f.position);
    attr("orientation", f.orientation);
    close();
  }

 private:
  tinyxml2::XMLPrinter& m_p;
};

}  // namespace

void readForceElements(const Element& forces, ForceElements& out) {
  forces.allowAttributes({});
  for (const Element& e :
       forces.children({"coordinate_limit", "coordinate_spring", "point_spring", "bushing", "contact",
                        "coordinate_expression", "point_expression", "smooth_contact"})) {
    const std::string tag = e.tag();
    if (tag == "coordinate_limit") out.coordinate_limits.push_back(readLimit(e));
    else if (tag == "coordinate_spring") out.coordinate_springs.push_back(readSpring(e));
    else if (tag == "point_spring") out.point_springs.push_back(readPointSpring(e));
    else if (tag == "bushing") out.bushings.push_back(readBushing(e));
    else if (tag == "contact") out.contacts.push_back(readContact(e));
    else if (tag == "coordinate_expression") out.coordinate_expressions.push_back(readCoordinateExpression(e));
    else if (tag == "point_expression") out.point_expressions.push_back(readPointExpression(e));
    else out.smooth_contacts.push_back(readSmoothContact(e));
  }
}

PointOnLineConstraint readPointOnLine(const Element& e) {
  e.allowAttributes({"name", "line_body", "follower_body", "line_direction", "point_on_line", "point_on_follower"});
  e.children({});
  PointOnLineConstraint c;
  c.source = e.where();
  c.name = e.string("name", "");
  c.line_body = e.requireString("line_body");
  c.follower_body = e.requireString("follower_body");
  c.line_direction = e.requireVec3("line_direction");
  c.point_on_line = e.vec3("point_on_line", Vec3::Zero());
  c.point_on_follower = e.vec3("point_on_follower", Vec3::Zero());
  return c;
}

ConstantDistanceConstraint readConstantDistance(const Element& e) {
  e.allowAttributes({"name", "body1", "body2", "point1", "point2", "distance"});
  e.children({});
  ConstantDistanceConstraint c;
  c.source = e.where();
  c.name = e.string("name", "");
  c.body1 = e.requireString("body1");
  c.body2 = e.requireString("body2");
  c.point1 = e.vec3("point1", Vec3::Zero());
  c.point2 = e.vec3("point2", Vec3::Zero());
  c.distance = e.requireNumber("distance");
  return c;
}

void writeForceElements(tinyxml2::XMLPrinter& printer, const ForceElements& f) {
  if (f.empty()) return;
  Printer w(printer);
  w.open("forces");
  for (const CoordinateLimitForce& c : f.coordinate_limits) {
    w.open("coordinate_limit");
    w.name(c.name);
    w.attr("coordinate", c.coordinate);
    w.attr("upper_limit", c.upper_limit);
    w.attr("lower_limit", c.lower_limit);
    w.attr("upper_stiffness", c.upper_stiffness);
    w.attr("lower_stiffness", c.lower_stiffness);
    w.attr("damping", c.damping);
    w.attr("transition", c.transition);
    w.close();
  }
  for (const CoordinateSpring& c : f.coordinate_springs) {
    w.open("coordinate_spring");
    w.name(c.name);
    w.attr("coordinate", c.coordinate);
    w.attr("stiffness", c.stiffness);
    w.attr("rest_value", c.rest_value);
    w.attr("viscosity", c.viscosity);
    w.close();
  }
  for (const PointSpring& s : f.point_springs) {
    w.open("point_spring");
    w.name(s.name);
    w.attr("body1", s.body1);
    w.attr("body2", s.body2);
    w.attr("point1", s.point1);
    w.attr("point2", s.point2);
    w.attr("stiffness", s.stiffness);
    w.attr("rest_length", s.rest_length);
    w.close();
  }
  for (const Bushing& b : f.bushings) {
    w.open("bushing");
    w.name(b.name);
    w.attr("body1", b.body1);
    w.attr("body2", b.body2);
    w.attr("rotational_stiffness", b.rotational_stiffness);
    w.attr("translational_stiffness", b.translational_stiffness);
    w.attr("rotational_damping", b.rotational_damping);
    w.attr("translational_damping", b.translational_damping);
    w.frame("frame1", b.frame1);
    w.frame("frame2", b.frame2);
    w.close();
  }
  for (const ContactForce& c : f.contacts) {
    w.open("contact");
    w.name(c.name);
    w.attr("transition_velocity", c.transition_velocity);
    for (const ContactSurface& s : c.surfaces) {
      w.open(s.shape == ContactShape::Sphere ? "sphere" : "half_space");
      w.name(s.name);
      w.attr("body", s.body);
      if (s.shape == ContactShape::Sphere) w.attr("radius", s.radius);
      w.attr("stiffness", s.stiffness);
      w.attr("dissipation", s.dissipation);
      w.attr("static_friction", s.static_friction);
      w.attr("dynamic_friction", s.dynamic_friction);
      w.attr("viscous_friction", s.viscous_friction);
      w.frame("frame", s.frame);
      w.close();
    }
    w.close();
  }
  for (const CoordinateExpression& c : f.coordinate_expressions) {
    w.open("coordinate_expression");
    w.name(c.name);
    w.attr("coordinate", c.coordinate);
    w.attr("expression", c.expression);
    w.close();
  }
  for (const PointExpression& p : f.point_expressions) {
    w.open("point_expression");
    w.name(p.name);
    w.attr("body1", p.body1);
    w.attr("body2", p.body2);
    w.attr("point1", p.point1);
    w.attr("point2", p.point2);
    w.attr("expression", p.expression);
    w.close();
  }
  for (const SmoothContact& c : f.smooth_contacts) {
    w.open("smooth_contact");
    w.name(c.name);
    w.attr("stiffness", c.stiffness);
    w.attr("dissipation", c.dissipation);
    w.attr("static_friction", c.static_friction);
    w.attr("dynamic_friction", c.dynamic_friction);
    w.attr("viscous_friction", c.viscous_friction);
    w.attr("transition_velocity", c.transition_velocity);
    w.attr("constant_contact_force", c.constant_contact_force);
    w.attr("hertz_smoothing", c.hertz_smoothing);
    w.attr("hunt_crossley_smoothing", c.hunt_crossley_smoothing);
    w.open("sphere");
    w.name(c.sphere.name);
    w.attr("body", c.sphere.body);
    w.attr("radius", c.sphere.radius);
    w.frame("frame", c.sphere.frame);
    w.close();
    w.open("half_space");
    w.name(c.half_space.name);
    w.attr("body", c.half_space.body);
    w.frame("frame", c.half_space.frame);
    w.close();
    w.close();
  }
  w.close();
}

void writeLineAndDistanceConstraints(tinyxml2::XMLPrinter& printer, const ModelData& d) {
  Printer w(printer);
  for (const PointOnLineConstraint& c : d.points_on_line) {
    w.open("point_on_line");
    w.name(c.name);
    w.attr("line_body", c.line_body);
    w.attr("follower_body", c.follower_body);
    w.attr("line_direction", c.line_direction);
    w.attr("point_on_line", c.point_on_line);
    w.attr("point_on_follower", c.point_on_follower);
    w.close();
  }
  for (const ConstantDistanceConstraint& c : d.constant_distances) {
    w.open("constant_distance");
    w.name(c.name);
    w.attr("body1", c.body1);
    w.attr("body2", c.body2);
    w.attr("point1", c.point1);
    w.attr("point2", c.point2);
    w.attr("distance", c.distance);
    w.close();
  }
}

}  // namespace myospace
