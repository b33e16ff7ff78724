/// @file force_elements.cpp
/// Validation of the passive force elements (force_elements.h) and their re-expression on
/// merged bodies.

#include "model/force_elements.h"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <set>

#include "model/expression.h"
#include "model/model.h"

namespace myospace {
namespace {

std::string quote(const std::string& s) { return "\"" + s + "\""; }
std::string num(double v) { return detail::formatNumber(v); }
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string element(const char* tag, const std::string& name) {
  return name.empty() ? std::string("<") + tag + ">" : std::string("<") + tag + " name=" + quote(name) + ">";
}

class ForceValidator {
 public:
  explicit ForceValidator(const ModelData& data) : m_data(data) {
    m_bodies.insert("ground");
    for (const Body& b : data.bodies) m_bodies.insert(b.name);
    for (const Joint& j : data.joints)
      for (size_t i = 0; i < j.coordinates.size(); ++i) {
        const bool quaternion = isQuaternionCoordinate(j.kind, static_cast<int>(i));
        m_coordinates[j.coordinates[i].name] = quaternion ? &j : nullptr;
        m_motion[j.coordinates[i].name] = j.coordinates[i].motion;
      }
  }

  void run() {
    const ForceElements& f = m_data.forces;
    for (const CoordinateLimitForce& c : f.coordinate_limits) checkLimit(c);
    for (const CoordinateSpring& c : f.coordinate_springs) checkSpring(c);
    for (const PointSpring& s : f.point_springs) checkPointSpring(s);
    for (const Bushing& b : f.bushings) checkBushing(b);
    for (const ContactForce& c : f.contacts) checkContact(c);
    for (const CoordinateExpression& c : f.coordinate_expressions) checkCoordinateExpression(c);
    for (const PointExpression& p : f.point_expressions) checkPointExpression(p);
    for (const SmoothContact& c : f.smooth_contacts) checkSmoothContact(c);
  }

 private:
  [[noreturn]] void fail(const SourceLocation& w, const std::string& e, const std::string& message) const {
    throw InputError(w, e, message);
  }
  void name(const SourceLocation& w, const std::string& e, const std::string& n) {
    if (!n.empty() && !m_names.insert(n).second) fail(w, e, "a force element with this name is already defined");
  }
  void finite(const SourceLocation& w, const std::string& e, const char* field, double v, const char* unit) const {
    if (!std::isfinite(v)) fail(w, e, std::string(field) + " = " + num(v) + unit + ": must be finite");
  }
  void finite(const SourceLocation& w, const std::string& e, const char* field, const Vec3& v) const {
    if (!v.allFinite()) fail(w, e, std::string(field) + " = " + quote(vec(v)) + ": must be finite");
  }
  void positive(const SourceLocation& w, const std::string& e, const char* field, double v, const char* unit,
                const char* why = "") const {
    finite(w, e, field, v, unit);
    if (!(v > 0)) fail(w, e, std::string(field) + " = " + num(v) + unit + "; must be > 0" + why);
  }
  void nonNegative(const SourceLocation& w, const std::string& e, const char* field, double v,
                   const char* unit) const {
    finite(w, e, field, v, unit);
    if (!(v >= 0)) fail(w, e, std::string(field) + " = " + num(v) + unit + "; must be >= 0");
  }
  void nonNegative(const SourceLocation& w, const std::string& e, const char* field, const Vec3& v,
                   const char* unit) const {
    finite(w, e, field, v);
    if (!(v.minCoeff() >= 0)) fail(w, e, std::string(field) + " = " + quote(vec(v)) + unit + "; each must be >= 0");
  }
  void body(const SourceLocation& w, const std::string& e, const char* field, const std::string& b) const {
    if (!m_bodies.count(b)) fail(w, e, std::string(field) + " = " + quote(b) + " is not a body");
  }
  void frame(const SourceLocation& w, const std::string& e, const char* which, const FrameOffset& f) const {
    if (!f.position.allFinite())
      fail(w, e, std::string(which) + " position = " + quote(vec(f.position)) + ": must be finite");
    if (!f.orientation.allFinite())
      fail(w, e, std::string(which) + " orientation = " + quote(vec(f.orientation)) + ": must be finite");
  }
  // a coordinate with a scalar value; returns its unit suffix
  const char* coordinate(const SourceLocation& w, const std::string& e, const std::string& c) const {
    const auto it = m_coordinates.find(c);
    if (it == m_coordinates.end()) fail(w, e, "coordinate = " + quote(c) + " is not a coordinate");
    if (it->second != nullptr)
      fail(w, e,
           "coordinate = " + quote(c) + " is a rotational coordinate of " + jointKindName(it->second->kind) +
               " joint " + quote(it->second->name) + " (a quaternion), which has no scalar value");
    const MotionType m = m_motion.at(c);
    return m == MotionType::Translational ? " m" : m == MotionType::Rotational ? " rad" : "";
  }

  void checkLimit(const CoordinateLimitForce& c) {
    const std::string e = element("coordinate_limit", c.name);
    name(c.source, e, c.name);
    coordinate(c.source, e, c.coordinate);
    finite(c.source, e, "upper_limit", c.upper_limit, "");
    finite(c.source, e, "lower_limit", c.lower_limit, "");
    if (!(c.lower_limit <= c.upper_limit))
      fail(c.source, e, "lower_limit = " + num(c.lower_limit) + " > upper_limit = " + num(c.upper_limit) +
                            "; must be <= upper_limit");
    // OpenSim's damping term divides by the stiffnesses (NaN at 0)
    positive(c.source, e, "upper_stiffness", c.upper_stiffness, "", " (the damping term is scaled by K(q) / stiffness)");
    positive(c.source, e, "lower_stiffness", c.lower_stiffness, "", " (the damping term is scaled by K(q) / stiffness)");
    nonNegative(c.source, e, "damping", c.damping, "");
    positive(c.source, e, "transition", c.transition, "");
  }

  void checkSpring(const CoordinateSpring& c) {
    const std::string e = element("coordinate_spring", c.name);
    name(c.source, e, c.name);
    coordinate(c.source, e, c.coordinate);
    nonNegative(c.source, e, "stiffness", c.stiffness, "");
    finite(c.source, e, "rest_value", c.rest_value, "");
    nonNegative(c.source, e, "viscosity", c.viscosity, "");
  }

  void checkPointSpring(const PointSpring& s) {
    const std::string e = element("point_spring", s.name);
    name(s.source, e, s.name);
    body(s.source, e, "body1", s.body1);
    body(s.source, e, "body2", s.body2);
    if (s.body1 == s.body2)
      fail(s.source, e, "body1 = body2 = " + quote(s.body1) + ": a spring needs two different bodies");
    finite(s.source, e, "point1", s.point1);
    finite(s.source, e, "point2", s.point2);
    nonNegative(s.source, e, "stiffness", s.stiffness, " N/m");
    nonNegative(s.source, e, "rest_length", s.rest_length, " m");
  }

  void checkBushing(const Bushing& b) {
    const std::string e = element("bushing", b.name);
    name(b.source, e, b.name);
    body(b.source, e, "body1", b.body1);
    body(b.source, e, "body2", b.body2);
    if (b.body1 == b.body2)
      fail(b.source, e, "body1 = body2 = " + quote(b.body1) + ": a bushing needs two different bodies");
    frame(b.source, e, "frame1", b.frame1);
    frame(b.source, e, "frame2", b.frame2);
    nonNegative(b.source, e, "rotational_stiffness", b.rotational_stiffness, " N m/rad");
    nonNegative(b.source, e, "translational_stiffness", b.translational_stiffness, " N/m");
    nonNegative(b.source, e, "rotational_damping", b.rotational_damping, " N m s/rad");
    nonNegative(b.source, e, "translational_damping", b.translational_damping, " N s/m");
  }

  void checkContact(const ContactForce& c) {
    const std::string e = element("contact", c.name);
    name(c.source, e, c.name);
    positive(c.source, e, "transition_velocity", c.transition_velocity, " m/s");
    if (c.surfaces.size() < 2)
      fail(c.source, e, "has " + std::to_string(c.surfaces.size()) +
                            " surface(s); contact needs at least 2 (<sphere>, <half_space>)");
    std::set<std::string> names;
    for (const ContactSurface& s : c.surfaces) {
      const SourceLocation& w = s.source.line > 0 || !s.source.file.empty() ? s.source : c.source;
      const std::string se = element(s.shape == ContactShape::Sphere ? "sphere" : "half_space", s.name);
      if (!s.name.empty() && !names.insert(s.name).second)
        fail(w, se, "a surface with this name is already in contact " + quote(c.name));
      body(w, se, "body", s.body);
      frame(w, se, "frame", s.frame);
      if (s.shape == ContactShape::Sphere) positive(w, se, "radius", s.radius, " m");
      // Simbody combines the surfaces' stiffnesses as E^(2/3) weights: 0 and 0 is 0/0
      positive(w, se, "stiffness", s.stiffness, " N/m^2", " (Simbody weights the surfaces by stiffness^(2/3))");
      nonNegative(w, se, "dissipation", s.dissipation, " s/m");
      nonNegative(w, se, "static_friction", s.static_friction, "");
      nonNegative(w, se, "dynamic_friction", s.dynamic_friction, "");
      nonNegative(w, se, "viscous_friction", s.viscous_friction, " s/m");
    }
    bool touchable = false;
    for (const ContactSurface& a : c.surfaces)
      for (const ContactSurface& b : c.surfaces)
        touchable = touchable || (&a != &b && a.body != b.body &&
                                  (a.shape == ContactShape::Sphere || b.shape == ContactShape::Sphere));
    if (!touchable)
      fail(c.source, e, "no two of its surfaces can touch (a sphere and another surface on different bodies)");
  }

  void expression(const SourceLocation& w, const std::string& e, const std::string& text,
                  const std::vector<std::string>& variables) const {
    try {
      Expression::parse(text, variables);
    } catch (const ExpressionError& error) {
      fail(w, e, std::string("expression ") + error.what());
    }
  }

  void checkCoordinateExpression(const CoordinateExpression& c) {
    const std::string e = element("coordinate_expression", c.name);
    name(c.source, e, c.name);
    coordinate(c.source, e, c.coordinate);
    expression(c.source, e, c.expression, {"q", "qdot"});
  }

  void checkPointExpression(const PointExpression& p) {
    const std::string e = element("point_expression", p.name);
    name(p.source, e, p.name);
    body(p.source, e, "body1", p.body1);
    body(p.source, e, "body2", p.body2);
    if (p.body1 == p.body2)
      fail(p.source, e, "body1 = body2 = " + quote(p.body1) + ": a point-to-point force needs two different bodies");
    finite(p.source, e, "point1", p.point1);
    finite(p.source, e, "point2", p.point2);
    expression(p.source, e, p.expression, {"d", "ddot"});
  }

  void checkSmoothContact(const SmoothContact& c) {
    const std::string e = element("smooth_contact", c.name);
    name(c.source, e, c.name);
    const SmoothContactSurface* surfaces[] = {&c.sphere, &c.half_space};
    for (const SmoothContactSurface* s : surfaces) {
      const SourceLocation& w = s->source.line > 0 || !s->source.file.empty() ? s->source : c.source;
      const std::string se = element(s == &c.sphere ? "sphere" : "half_space", s->name);
      body(w, se, "body", s->body);
      frame(w, se, "frame", s->frame);
    }
    positive(c.sphere.source.line > 0 ? c.sphere.source : c.source, element("sphere", c.sphere.name), "radius",
             c.sphere.radius, " m");
    if (c.sphere.body == c.half_space.body)
      fail(c.source, e, "the sphere and the half space are both on body " + quote(c.sphere.body) +
                            "; they cannot touch");
    nonNegative(c.source, e, "stiffness", c.stiffness, " N/m^2");
    nonNegative(c.source, e, "dissipation", c.dissipation, " s/m");
    nonNegative(c.source, e, "static_friction", c.static_friction, "");
    nonNegative(c.source, e, "dynamic_friction", c.dynamic_friction, "");
    nonNegative(c.source, e, "viscous_friction", c.viscous_friction, " s/m");
    positive(c.source, e, "transition_velocity", c.transition_velocity, " m/s");
    nonNegative(c.source, e, "constant_contact_force", c.constant_contact_force, "");
    positive(c.source, e, "hertz_smoothing", c.hertz_smoothing, " 1/m");
    positive(c.source, e, "hunt_crossley_smoothing", c.hunt_crossley_smoothing, " s/m");
  }

  const ModelData& m_data;
  std::set<std::string> m_bodies, m_names;
  std::map<std::string, const Joint*> m_coordinates;  // null: scalar
  std::map<std::string, MotionType> m_motion;
};

Eigen::Matrix3d rotation(const Vec3& o) {
  return (Eigen::AngleAxisd(o.x(), Vec3::UnitX()) * Eigen::AngleAxisd(o.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(o.z(), Vec3::UnitZ()))
      .toRotationMatrix();
}

// body-fixed X-Y-Z angles of R = Rx Ry Rz
Vec3 angles(const Eigen::Matrix3d& R) {
  const double y = std::asin(std::max(-1.0, std::min(1.0, R(0, 2))));
  const double x = std::atan2(-R(1, 2), R(2, 2));
  const double z = std::atan2(-R(0, 1), R(0, 0));
  return Vec3(x, y, z);
}

void moveFrame(FrameOffset& f, const Eigen::Matrix3d& R, const Vec3& t) {
  f.position = R * f.position + t;
  if (!R.isIdentity(0)) f.orientation = angles(R * rotation(f.orientation));
}

}  // namespace

void validateForceElements(const ModelData& data) { ForceValidator(data).run(); }

void moveForceElementsToBody(ForceElements& forces, const std::string& from, const std::string& to,
                             const Eigen::Matrix3d& R, const Vec3& t) {
  for (PointSpring& s : forces.point_springs) {
    if (s.body1 == from) s.body1 = to, s.point1 = R * s.point1 + t;
    if (s.body2 == from) s.body2 = to, s.point2 = R * s.point2 + t;
  }
  for (Bushing& b : forces.bushings) {
    if (b.body1 == from) b.body1 = to, moveFrame(b.frame1, R, t);
    if (b.body2 == from) b.body2 = to, moveFrame(b.frame2, R, t);
  }
  for (ContactForce& c : forces.contacts)
    for (ContactSurface& s : c.surfaces)
      if (s.body == from) s.body = to, moveFrame(s.frame, R, t);
  for (PointExpression& p : forces.point_expressions) {
    if (p.body1 == from) p.body1 = to, p.point1 = R * p.point1 + t;
    if (p.body2 == from) p.body2 = to, p.point2 = R * p.point2 + t;
  }
  for (SmoothContact& c : forces.smooth_contacts)
    for (SmoothContactSurface* s : {&c.sphere, &c.half_space})
      if (s->body == from) s->body = to, moveFrame(s->frame, R, t);
}

}  // namespace myospace
