/// @file osim_forces.cpp
/// OpenSim forces other than muscles and the point-on-line and constant-distance
/// constraints, read into the native model (docs/convert-osim.md):
/// CoordinateLimitForce, SpringGeneralizedForce, PointToPointSpring, BushingForce,
/// HuntCrossleyForce and SmoothSphereHalfSpaceForce with the ContactSphere and
/// ContactHalfSpace of the ContactGeometrySet, ExpressionBasedCoordinateForce,
/// ExpressionBasedPointToPointForce, PointOnLineConstraint, ConstantDistanceConstraint. Properties an object omits take
/// OpenSim 4's defaults (constructProperties of each class, opensim-core); OpenSim's
/// degrees (CoordinateLimitForce on rotational coordinates) become radians.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

#include "convert/osim_reader.h"
#include "model/expression.h"

namespace myospace {
namespace osim {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;  // SimTK_DEGREE_TO_RADIAN

std::string num(double v) { return detail::formatNumber(v); }

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

std::string lastComponent(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// frame `local` given in frame `parent` on the same body (exact when parent has no rotation)
FrameOffset compose(const FrameOffset& parent, const FrameOffset& local) {
  if (parent.orientation.isZero(0)) {
    FrameOffset out = local;
    out.position = parent.position + local.position;
    return out;
  }
  const Eigen::Matrix3d R = rotationFromXyz(parent.orientation);
  FrameOffset out;
  out.position = parent.position + R * local.position;
  out.orientation = local.orientation.isZero(0) ? parent.orientation
                                                : xyzFromRotation(R * rotationFromXyz(local.orientation));
  return out;
}

bool isIdentity(const FrameOffset& f) { return f.position.isZero(0) && f.orientation.isZero(0); }

// OpenSim's Lepton expression property: OpenSim removes every whitespace character before
// parsing ("1 0" is 10); checked here so that the error names the property's line
std::string readExpression(const OsimNode& force, const std::vector<std::string>& variables) {
  std::string text = force.string("expression", "0.0");  // OpenSim's default
  text.erase(std::remove_if(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) != 0; }),
             text.end());
  try {
    Expression::parse(text, variables, /*lepton_only=*/true);  // OpenSim 4.6's functions only
  } catch (const ExpressionError& e) {
    (force.has("expression") ? *force.child("expression") : force).fail(std::string("expression ") + e.what());
  }
  return text;
}

bool applies(const OsimNode& node) {
  return node.has("appliesForce") ? node.flag("appliesForce", true) : !node.flag("isDisabled", false);
}

}  // namespace

bool OsimReader::isPassiveForce(const std::string& tag) {
  return tag == "CoordinateLimitForce" || tag == "SpringGeneralizedForce" || tag == "PointToPointSpring" ||
         tag == "BushingForce" || tag == "HuntCrossleyForce" || tag == "ExpressionBasedCoordinateForce" ||
         tag == "ExpressionBasedPointToPointForce" || tag == "SmoothSphereHalfSpaceForce";
}

// the body a socket (4.x) or body property (older) names; OpenSim applies these elements'
// points in the frame's base body (PhysicalFrame::getMobilizedBody()), not in the frame
std::string OsimReader::socketBody(const OsimNode& node, const char* socket, const char* older,
                                   const std::string& owner) {
  const char* tag = node.has(socket) ? socket : older;
  if (!node.has(tag)) node.fail(std::string("missing property <") + socket + ">");
  const std::optional<OsimNode> property = node.child(tag);
  const ResolvedFrame frame = resolveFrame(property->text(), owner, *property);
  if (!isIdentity(frame.offset))
    m_diag.note(*property, std::string(tag) + " names an offset frame; its points are taken in its body \"" +
                               frame.body + "\" (OpenSim applies them in the frame's base body)");
  return frame.body;
}

void OsimReader::readPassiveForce(const OsimNode& force, const OsimNode& model) {
  const std::string tag = force.tag();
  const std::string owner = "/forceset/" + force.name();
  if (!applies(force)) {
    m_diag.note(force, "appliesForce = false: left out, as OpenSim applies no force");
    return;
  }
  ForceElements& out = m_data.forces;
  if (tag == "CoordinateLimitForce") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "coordinate", "upper_stiffness", "upper_limit",
                                 "lower_stiffness", "lower_limit", "damping", "transition",
                                 "compute_dissipation_energy"});
    CoordinateLimitForce c;
    c.name = force.name();
    c.source = force.where();
    if (!force.has("coordinate")) force.fail("missing property <coordinate>");
    c.coordinate = resolveCoordinate(force.string("coordinate", ""), owner, *force.child("coordinate"));
    const Coordinate* coordinate = findCoordinate(c.coordinate);
    if (coordinate == nullptr) force.fail("coordinate \"" + c.coordinate + "\" is not a coordinate of the model");
    if (coordinate->motion == MotionType::Coupled) {
      m_diag.unrepresentable(force, "coordinate \"" + c.coordinate +
                                        "\" both rotates and translates; OpenSim's unit (degree or metre) is "
                                        "ambiguous for it");
      return;
    }
    // OpenSim: _w = deg-to-rad for rotational coordinates; limits w x, stiffness K / w,
    // damping c / w, transition w dq
    const double w = coordinate->motion == MotionType::Rotational ? kDegree : 1.0;
    c.upper_limit = w * force.number("upper_limit", 0.0);
    c.lower_limit = w * force.number("lower_limit", 0.0);
    c.upper_stiffness = force.number("upper_stiffness", 1.0) / w;
    c.lower_stiffness = force.number("lower_stiffness", 1.0) / w;
    c.damping = force.number("damping", 0.001) / w;
    c.transition = w * force.number("transition", 0.1);
    if (force.flag("compute_dissipation_energy", false))
      m_diag.note(force, "compute_dissipation_energy ignored (a reporting state, no effect on the dynamics)");
    out.coordinate_limits.push_back(std::move(c));
  } else if (tag == "SpringGeneralizedForce") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "coordinate", "stiffness", "rest_length",
                                 "viscosity"});
    CoordinateSpring c;
    c.name = force.name();
    c.source = force.where();
    if (!force.has("coordinate")) force.fail("missing property <coordinate>");
    c.coordinate = resolveCoordinate(force.string("coordinate", ""), owner, *force.child("coordinate"));
    c.stiffness = force.number("stiffness", 0.0);
    c.rest_value = force.number("rest_length", 0.0);
    c.viscosity = force.number("viscosity", 0.0);
    out.coordinate_springs.push_back(std::move(c));
  } else if (tag == "PointToPointSpring") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "socket_body1", "socket_body2", "body1", "body2",
                                 "point1", "point2", "stiffness", "rest_length"});
    PointSpring s;
    s.name = force.name();
    s.source = force.where();
    s.body1 = socketBody(force, "socket_body1", "body1", owner);
    s.body2 = socketBody(force, "socket_body2", "body2", owner);
    s.point1 = force.vec3("point1", Vec3::Zero());
    s.point2 = force.vec3("point2", Vec3::Zero());
    s.stiffness = force.number("stiffness", 1.0);
    s.rest_length = force.number("rest_length", 0.0);
    out.point_springs.push_back(std::move(s));
  } else if (tag == "BushingForce") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "socket_frame1", "socket_frame2", "frames",
                                 "rotational_stiffness", "translational_stiffness", "rotational_damping",
                                 "translational_damping", "body_1", "body_2", "location_body_1",
                                 "orientation_body_1", "location_body_2", "orientation_body_2"});
    registerFrames(force, owner, "frames");
    Bushing b;
    b.name = force.name();
    b.source = force.where();
    if (force.has("socket_frame1") || force.has("socket_frame2")) {
      if (!force.has("socket_frame1") || !force.has("socket_frame2"))
        force.fail("missing property <socket_frame1> or <socket_frame2>");
      // frame.findTransformInBaseFrame(), as OpenSim gives Force::LinearBushing
      const ResolvedFrame f1 = resolveFrame(force.string("socket_frame1", ""), owner, *force.child("socket_frame1"));
      const ResolvedFrame f2 = resolveFrame(force.string("socket_frame2", ""), owner, *force.child("socket_frame2"));
      b.body1 = f1.body;
      b.frame1 = f1.offset;
      b.body2 = f2.body;
      b.frame2 = f2.offset;
    } else {
      // OpenSim 3.x: bodies and the frames' location and orientation in them
      if (!force.has("body_1") || !force.has("body_2")) force.fail("missing property <socket_frame1> or <body_1>");
      b.body1 = resolveFrame(force.string("body_1", ""), "/", *force.child("body_1")).body;
      b.body2 = resolveFrame(force.string("body_2", ""), "/", *force.child("body_2")).body;
      b.frame1.position = force.vec3("location_body_1", Vec3::Zero());
      b.frame1.orientation = force.vec3("orientation_body_1", Vec3::Zero());
      b.frame2.position = force.vec3("location_body_2", Vec3::Zero());
      b.frame2.orientation = force.vec3("orientation_body_2", Vec3::Zero());
    }
    b.rotational_stiffness = force.vec3("rotational_stiffness", Vec3::Zero());
    b.translational_stiffness = force.vec3("translational_stiffness", Vec3::Zero());
    b.rotational_damping = force.vec3("rotational_damping", Vec3::Zero());
    b.translational_damping = force.vec3("translational_damping", Vec3::Zero());
    out.bushings.push_back(std::move(b));
  } else if (tag == "HuntCrossleyForce") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "HuntCrossleyForce::ContactParametersSet",
                                 "contact_parameters", "transition_velocity"});
    ContactForce c;
    c.name = force.name();
    c.source = force.where();
    c.transition_velocity = force.number("transition_velocity", 0.01);
    std::vector<OsimNode> parameters = force.objects("HuntCrossleyForce::ContactParametersSet");
    if (parameters.empty()) parameters = force.objects("contact_parameters");
    for (const OsimNode& p : parameters) {
      if (std::strcmp(p.tag(), "HuntCrossleyForce::ContactParameters") != 0)
        p.fail("expected a <HuntCrossleyForce::ContactParameters>");
      m_diag.checkChildren(p, {"geometry", "stiffness", "dissipation", "static_friction", "dynamic_friction",
                               "viscous_friction"});
      for (const std::string& geometry : splitWords(p.string("geometry", ""))) {
        ContactSurface s = readContactGeometry(model, geometry, p);
        s.stiffness = p.number("stiffness", 0.0);
        s.dissipation = p.number("dissipation", 0.0);
        s.static_friction = p.number("static_friction", 0.0);
        s.dynamic_friction = p.number("dynamic_friction", 0.0);
        s.viscous_friction = p.number("viscous_friction", 0.0);
        c.surfaces.push_back(std::move(s));
      }
    }
    out.contacts.push_back(std::move(c));
  } else if (tag == "ExpressionBasedCoordinateForce") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "coordinate", "expression"});
    CoordinateExpression c;
    c.name = force.name();
    c.source = force.where();
    if (!force.has("coordinate")) force.fail("missing property <coordinate>");
    c.coordinate = resolveCoordinate(force.string("coordinate", ""), owner, *force.child("coordinate"));
    c.expression = readExpression(force, {"q", "qdot"});  // q in rad or m, as Coordinate::getValue
    out.coordinate_expressions.push_back(std::move(c));
  } else if (tag == "ExpressionBasedPointToPointForce") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "body1", "body2", "point1", "point2", "expression"});
    PointExpression p;
    p.name = force.name();
    p.source = force.where();
    // body1, body2: a frame's path from the model or a body's name; OpenSim takes the points
    // in the frame's base body, as for the sockets of the other point forces
    p.body1 = socketBody(force, "body1", "body1", "/");
    p.body2 = socketBody(force, "body2", "body2", "/");
    p.point1 = force.vec3("point1", Vec3::Zero());
    p.point2 = force.vec3("point2", Vec3::Zero());
    p.expression = readExpression(force, {"d", "ddot"});
    out.point_expressions.push_back(std::move(p));
  } else if (tag == "SmoothSphereHalfSpaceForce") {
    m_diag.checkChildren(force, {"appliesForce", "isDisabled", "socket_sphere", "socket_half_space", "stiffness",
                                 "dissipation", "static_friction", "dynamic_friction", "viscous_friction",
                                 "transition_velocity", "constant_contact_force", "hertz_smoothing",
                                 "hunt_crossley_smoothing", "force_visualization_radius",
                                 "force_visualization_scale_factor"});
    SmoothContact c;
    c.name = force.name();
    c.source = force.where();
    // the sockets' ContactSphere and ContactHalfSpace (sphere: its centre X_BF location;
    // half space: X_BF X_FP, as OpenSim's extendAddToSystem)
    auto surface = [&](const char* socket, ContactShape shape) {
      if (!force.has(socket)) force.fail(std::string("missing property <") + socket + ">");
      const OsimNode property = *force.child(socket);
      const ContactSurface g = readContactGeometry(model, property.text(), property);
      if (g.shape != shape)
        property.fail(std::string(socket) + " = \"" + property.text() + "\" is a " +
                      (g.shape == ContactShape::Sphere ? "ContactSphere" : "ContactHalfSpace") + "; expected a " +
                      (shape == ContactShape::Sphere ? "ContactSphere" : "ContactHalfSpace"));
      SmoothContactSurface s;
      s.name = g.name;
      s.body = g.body;
      s.frame = g.frame;
      s.radius = g.radius;
      s.source = g.source;
      return s;
    };
    c.sphere = surface("socket_sphere", ContactShape::Sphere);
    c.half_space = surface("socket_half_space", ContactShape::HalfSpace);
    // OpenSim 4.6's constructProperties
    c.stiffness = force.number("stiffness", 1.0);
    c.dissipation = force.number("dissipation", 0.0);
    c.static_friction = force.number("static_friction", 0.0);
    c.dynamic_friction = force.number("dynamic_friction", 0.0);
    c.viscous_friction = force.number("viscous_friction", 0.0);
    c.transition_velocity = force.number("transition_velocity", 0.01);
    c.constant_contact_force = force.number("constant_contact_force", 1e-5);
    c.hertz_smoothing = force.number("hertz_smoothing", 300.0);
    c.hunt_crossley_smoothing = force.number("hunt_crossley_smoothing", 50.0);
    out.smooth_contacts.push_back(std::move(c));
  }
}

// a ContactGeometry of the model's ContactGeometrySet, named (or by a path ending in its name)
ContactSurface OsimReader::readContactGeometry(const OsimNode& model, const std::string& name,
                                               const OsimNode& where) {
  const std::string wanted = lastComponent(name);
  for (const OsimNode& g : model.objects("ContactGeometrySet")) {
    if (g.name() != wanted) continue;
    m_used_contact_geometry.insert(g.name());
    const std::string tag = g.tag();
    const std::string owner = "/contactgeometryset/" + g.name();
    ContactSurface s;
    s.name = g.name();
    s.source = g.where();
    if (tag == "ContactSphere") {
      m_diag.checkChildren(g, {"socket_frame", "body_name", "location", "orientation", "radius"});
      s.shape = ContactShape::Sphere;
      s.radius = g.number("radius", 0.0);
    } else if (tag == "ContactHalfSpace") {
      m_diag.checkChildren(g, {"socket_frame", "body_name", "location", "orientation"});
      s.shape = ContactShape::HalfSpace;
    } else {
      g.fail("contact geometry class " + tag + " is not represented (ContactSphere, ContactHalfSpace are)");
    }
    const char* frame_tag = g.has("socket_frame") ? "socket_frame" : "body_name";
    if (!g.has(frame_tag)) g.fail("missing property <socket_frame>");
    const ResolvedFrame frame = resolveFrame(g.string(frame_tag, ""), owner, *g.child(frame_tag));
    FrameOffset local;
    local.position = g.vec3("location", Vec3::Zero());
    local.orientation = g.vec3("orientation", Vec3::Zero());
    s.body = frame.body;
    s.frame = compose(frame.offset, local);  // X_BP = X_BF X_FP, as OpenSim
    return s;
  }
  where.fail("geometry \"" + name + "\" is not in the model's ContactGeometrySet");
}

// the ContactGeometrySet's members no HuntCrossleyForce uses: no effect in OpenSim either
void OsimReader::checkContactGeometry(const OsimNode& model) {
  for (const OsimNode& g : model.objects("ContactGeometrySet")) {
    const std::string tag = g.tag();
    if (tag != "ContactSphere" && tag != "ContactHalfSpace") {
      m_diag.unrepresentable(g, "contact geometry class " + tag + " is not represented (ContactSphere, "
                                "ContactHalfSpace are)");
      continue;
    }
    if (!m_used_contact_geometry.count(g.name()))
      m_diag.note(g, "no HuntCrossleyForce or SmoothSphereHalfSpaceForce uses this contact geometry: left out (it "
                     "applies no force)");
  }
}

bool OsimReader::readLineOrDistanceConstraint(const OsimNode& c) {
  const std::string tag = c.tag();
  const std::string owner = "/constraintset/" + c.name();
  if (tag == "PointOnLineConstraint") {
    m_diag.checkChildren(c, {"isEnforced", "isDisabled", "socket_line_body", "socket_follower_body", "line_body",
                             "follower_body", "line_direction_vec", "point_on_line", "point_on_follower"});
    PointOnLineConstraint p;
    p.name = c.name();
    p.source = c.where();
    p.line_body = socketBody(c, "socket_line_body", "line_body", owner);
    p.follower_body = socketBody(c, "socket_follower_body", "follower_body", owner);
    p.line_direction = c.vec3("line_direction_vec", Vec3::Zero());
    if (!(p.line_direction.norm() > 0))
      c.fail("line_direction_vec = 0 0 0 (OpenSim's default): the line needs a direction");
    p.point_on_line = c.vec3("point_on_line", Vec3::Zero());
    p.point_on_follower = c.vec3("point_on_follower", Vec3::Zero());
    m_data.points_on_line.push_back(std::move(p));
    return true;
  }
  if (tag == "ConstantDistanceConstraint") {
    m_diag.checkChildren(c, {"isEnforced", "isDisabled", "socket_body_1", "socket_body_2", "body_1", "body_2",
                             "location_body_1", "location_body_2", "constant_distance"});
    ConstantDistanceConstraint d;
    d.name = c.name();
    d.source = c.where();
    d.body1 = socketBody(c, "socket_body_1", "body_1", owner);
    d.body2 = socketBody(c, "socket_body_2", "body_2", owner);
    d.point1 = c.vec3("location_body_1", Vec3::Zero());
    d.point2 = c.vec3("location_body_2", Vec3::Zero());
    if (!c.has("constant_distance")) c.fail("missing property <constant_distance> (OpenSim's default is NaN)");
    d.distance = c.number("constant_distance", 0.0);
    if (!(d.distance > 0)) c.child("constant_distance")->fail("constant_distance = " + num(d.distance) + "; must be > 0");
    m_data.constant_distances.push_back(std::move(d));
    return true;
  }
  return false;
}

void moveLineDistanceAndForces(ModelData& d, const std::string& from, const std::string& to,
                               const Eigen::Matrix3d& R, const Vec3& t) {
  for (PointOnLineConstraint& c : d.points_on_line) {
    if (c.line_body == from) {
      c.line_body = to;
      c.point_on_line = R * c.point_on_line + t;
      c.line_direction = R * c.line_direction;
    }
    if (c.follower_body == from) c.follower_body = to, c.point_on_follower = R * c.point_on_follower + t;
  }
  for (ConstantDistanceConstraint& c : d.constant_distances) {
    if (c.body1 == from) c.body1 = to, c.point1 = R * c.point1 + t;
    if (c.body2 == from) c.body2 = to, c.point2 = R * c.point2 + t;
  }
  moveForceElementsToBody(d.forces, from, to, R, t);
}

}  // namespace osim
}  // namespace myospace
