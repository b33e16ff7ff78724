/// @file osim_model.cpp
/// OpenSim .osim reader: the document, frames and socket paths, bodies, joints with their
/// coordinates, constraints, markers and wrap objects (muscles: osim_muscle.cpp).
///
/// Formats: OpenSim 4.x (Version 40000+: JointSet with PhysicalOffsetFrames and socket
/// paths) and the older layout (Version < 40000: each joint nested in its child body with
/// parent_body, location_in_parent, orientation_in_parent, location, orientation; bodies and
/// coordinates named directly; a <defaults> section).
/// Reference: OpenSim 4.x API documentation and source (opensim-org/opensim-core):
/// Coordinate, CustomJoint/SpatialTransform/TransformAxis, PhysicalOffsetFrame,
/// CoordinateCouplerConstraint, WeldConstraint, PointConstraint, Marker, WrapObject.

#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "convert/convert.h"
#include "convert/osim_reader.h"
#include "io/xml_reader.h"

namespace myospace {
namespace osim {
namespace {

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

std::string num(double v) { return detail::formatNumber(v); }
std::string vecText(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

// the principal moments are >= 0 and satisfy the triangle inequality (round-off allowance
// 1e-9 of the trace, as the Model's validation)
bool isPhysicalInertia(const Vec3& moments, const Vec3& products) {
  Eigen::Matrix3d I;
  I << moments.x(), products.x(), products.y(), products.x(), moments.y(), products.z(), products.y(),
      products.z(), moments.z();
  const Vec3 principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double slack = 1e-9 * std::abs(moments.sum());
  for (int k = 0; k < 3; ++k)
    if (principal[k] < -slack || principal[k] > principal[(k + 1) % 3] + principal[(k + 2) % 3] + slack) return false;
  return true;
}

bool isIdentity(const FrameOffset& f) { return f.position.isZero(0) && f.orientation.isZero(0); }

// frame `local` given in frame `parent` (both on the same body): the composition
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

// A rigid transform (rotation R, translation t): x_parent = R x_child + t.
struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 apply(const Vec3& x) const { return R * x + t; }
};

Transform toTransform(const FrameOffset& f) { return {rotationFromXyz(f.orientation), f.position}; }

FrameOffset transformFrame(const Transform& X, const FrameOffset& f, bool identity_rotation) {
  FrameOffset out;
  out.position = X.apply(f.position);
  out.orientation = identity_rotation ? f.orientation : xyzFromRotation(X.R * rotationFromXyz(f.orientation));
  return out;
}

Eigen::Matrix3d inertiaMatrix(const Body& b) {
  Eigen::Matrix3d I;
  I << b.inertia_moments.x(), b.inertia_products.x(), b.inertia_products.y(), b.inertia_products.x(),
      b.inertia_moments.y(), b.inertia_products.z(), b.inertia_products.y(), b.inertia_products.z(),
      b.inertia_moments.z();
  return I;
}

// inertia of a point mass m at d from the reference point: m (|d|^2 E - d d^T)
Eigen::Matrix3d pointInertia(double m, const Vec3& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

// Adds `child` (whose frame is X in the parent's frame) to `parent`: the composite rigid
// body's mass, centre of mass and inertia about it, in the parent's frame.
void addRigidly(Body& parent, const Body& child, const Eigen::Matrix3d& R, const Vec3& t) {
  const double m = parent.mass + child.mass;
  if (m == 0) return;
  const Vec3 child_com = R * child.mass_center + t;
  const Vec3 com = (parent.mass * parent.mass_center + child.mass * child_com) / m;
  const Eigen::Matrix3d I = inertiaMatrix(parent) + pointInertia(parent.mass, parent.mass_center - com) +
                            R * inertiaMatrix(child) * R.transpose() + pointInertia(child.mass, child_com - com);
  parent.mass = m;
  parent.mass_center = com;
  parent.inertia_moments = I.diagonal();
  parent.inertia_products = Vec3(I(0, 1), I(0, 2), I(1, 2));
}

// Merges into its parent each body that a weld joint attaches to the parent and that a
// myospace body cannot hold: a massless one (mass 0, inertia 0), which OpenSim allows (a
// weld has no mobility), or one whose inertia is not physical (which Simbody accepts as
// part of a composite). The parent becomes the composite rigid body (exactly the dynamics
// of the welded pair); everything on the merged body (stations, path points, wrap objects,
// frames of other joints and constraints) is re-expressed in the parent's frame. Returns
// the merged bodies.
std::vector<Body> mergeWeldedBodies(ModelData& d) {
  std::vector<Body> merged;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t ji = 0; ji < d.joints.size(); ++ji) {
      const Joint& weld = d.joints[ji];
      if (weld.kind != JointKind::Weld) continue;
      size_t bi = 0;
      while (bi < d.bodies.size() && d.bodies[bi].name != weld.child_body) ++bi;
      if (bi == d.bodies.size()) continue;
      const Body& body = d.bodies[bi];
      const bool massless = body.mass == 0 && body.inertia_moments.isZero(0) && body.inertia_products.isZero(0);
      if (!massless && isPhysicalInertia(body.inertia_moments, body.inertia_products)) continue;
      const std::string name = body.name, parent = weld.parent_body;
      // X_PB = X_PF X_BM^-1 (the weld makes M coincide with F)
      const Transform F = toTransform(weld.frame_in_parent), M = toTransform(weld.frame_in_child);
      Transform X;
      X.R = F.R * M.R.transpose();
      X.t = F.t - X.R * M.t;
      const bool no_rotation = weld.frame_in_parent.orientation.isZero(0) && weld.frame_in_child.orientation.isZero(0);
      const bool identity = no_rotation && X.t.isZero(0);
      // moving path points on the body cannot be re-expressed unless the transform is identity
      bool movable = true;
      for (const Muscle& m : d.muscles)
        for (const PathPoint& p : m.path.points)
          movable = movable && !(p.body == name && p.kind == PathPointKind::Moving && !identity);
      movable = movable && canMoveActuatorsToParent(d, name, identity);  // osim_actuator.cpp
      if (!movable) continue;
      moveActuatorsToParent(d, name, parent, X.R, X.t);
      for (Joint& j : d.joints)
        if (j.parent_body == name) {
          j.parent_body = parent;
          j.frame_in_parent = transformFrame(X, j.frame_in_parent, no_rotation);
        }
      for (Station& s : d.stations)
        if (s.body == name) {
          s.body = parent;
          s.location = X.apply(s.location);
        }
      for (Muscle& m : d.muscles)
        for (PathPoint& p : m.path.points)
          if (p.body == name) {
            p.body = parent;
            if (p.kind != PathPointKind::Moving) p.location = X.apply(p.location);
          }
      for (WrapObject& w : d.wrap_objects)
        if (w.body == name) {
          w.body = parent;
          w.frame = transformFrame(X, w.frame, no_rotation);
        }
      for (WeldConstraint& w : d.welds) {
        if (w.body1 == name) w.body1 = parent, w.frame1 = transformFrame(X, w.frame1, no_rotation);
        if (w.body2 == name) w.body2 = parent, w.frame2 = transformFrame(X, w.frame2, no_rotation);
      }
      for (PointConstraint& p : d.points) {
        if (p.body1 == name) p.body1 = parent, p.point1 = X.apply(p.point1);
        if (p.body2 == name) p.body2 = parent, p.point2 = X.apply(p.point2);
      }
      moveLineDistanceAndForces(d, name, parent, X.R, X.t);  // osim_forces.cpp
      if (parent != "ground")
        for (Body& p : d.bodies)
          if (p.name == parent) addRigidly(p, d.bodies[bi], X.R, X.t);
      merged.push_back(d.bodies[bi]);
      d.joints.erase(d.joints.begin() + static_cast<long>(ji));
      d.bodies.erase(d.bodies.begin() + static_cast<long>(bi));
      changed = true;
      break;
    }
  }
  return merged;
}

struct JointKindInfo {
  const char* tag;
  JointKind kind;
  int coordinates;  // -1: custom
};
const JointKindInfo kJointKinds[] = {
    {"WeldJoint", JointKind::Weld, 0},       {"PinJoint", JointKind::Pin, 1},
    {"SliderJoint", JointKind::Slider, 1},   {"UniversalJoint", JointKind::Universal, 2},
    {"BallJoint", JointKind::Ball, 3},       {"PlanarJoint", JointKind::Planar, 3},
    {"FreeJoint", JointKind::Free, 6},       {"CustomJoint", JointKind::Custom, -1},
    {"GimbalJoint", JointKind::Custom, 3},   {"ScapulothoracicJoint", JointKind::Scapulothoracic, 4},
    {"EllipsoidJoint", JointKind::Ellipsoid, 3}};

const char* const kAxisNames[6] = {"rotation1", "rotation2", "rotation3",
                                   "translation1", "translation2", "translation3"};

}  // namespace

// ---------------------------------------------------------------------------------------
// document

OsimReader::OsimReader(const std::string& file, const ConvertOptions& options, ConversionReport* report)
    : m_file(file), m_diag(options, report) {}

ModelData OsimReader::read() {
  const std::string text = xml::readTextFile(m_file, "OpenSim model file");
  m_document = std::make_unique<tinyxml2::XMLDocument>();
  if (m_document->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(m_file + ":" + std::to_string(m_document->ErrorLineNum()) +
                     ": malformed XML: " + m_document->ErrorStr());
  const tinyxml2::XMLElement* root = m_document->RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "OpenSimDocument") != 0)
    throw InputError(m_file + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                     ": the root element is <" + (root ? root->Name() : "") +
                     ">; an OpenSim model file has <OpenSimDocument>");
  if (root->QueryIntAttribute("Version", &m_version) != tinyxml2::XML_SUCCESS)
    throw InputError(m_file + ":" + std::to_string(root->GetLineNum()) +
                     ": <OpenSimDocument>: missing or non-integer Version attribute");
  const tinyxml2::XMLElement* model = root->FirstChildElement("Model");
  if (model == nullptr)
    throw InputError(m_file + ":" + std::to_string(root->GetLineNum()) +
                     ": <OpenSimDocument>: no <Model> element");
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement())
    if (e != model)
      throw InputError(m_file + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() +
                       ">: unexpected element in <OpenSimDocument> (one <Model> expected)");
  m_defaults = model->FirstChildElement("defaults");
  readModel(OsimNode(model, &m_file, m_defaults));
  return std::move(m_data);
}

void OsimReader::checkUnits(const OsimNode& model) {
  const std::string length = model.string("length_units", "meters");
  if (length != "meters" && length != "m" && length != "meter")
    model.child("length_units")->fail("length_units = \"" + length + "\"; only meters are supported");
  const std::string force = model.string("force_units", "N");
  if (force != "N" && force != "Newtons" && force != "newtons")
    model.child("force_units")->fail("force_units = \"" + force + "\"; only N is supported");
}

void OsimReader::readModel(const OsimNode& model) {
  m_diag.checkChildren(model, {"Ground", "gravity", "length_units", "force_units", "BodySet", "JointSet",
                               "ConstraintSet", "ForceSet", "MarkerSet", "ContactGeometrySet",
                               "ControllerSet", "ProbeSet", "ComponentSet", "defaults", "AnalysisSet", "components",
                               "assembly_accuracy", "credits", "publications"});
  m_data.name = model.name();
  m_data.source = model.where();
  checkUnits(model);
  m_data.gravity = model.vec3("gravity", Vec3(0, -9.80665, 0));

  // ground and bodies, and the frames they carry
  m_bodies.insert("/ground");
  if (const std::optional<OsimNode> ground = model.child("Ground")) {
    m_diag.checkChildren(*ground, {"components", "WrapObjectSet", "frame_geometry"});
    registerFrames(*ground, "/ground", "components");
  }
  const std::vector<OsimNode> bodies = model.objects("BodySet");
  for (const OsimNode& b : bodies) {
    if (std::strcmp(b.tag(), "Body") != 0) {
      b.fail(std::string("unsupported body class ") + b.tag() + " (only Body)");
    }
    if (b.name() == "ground") continue;  // older files list ground as a body
    m_bodies.insert("/bodyset/" + b.name());
    registerFrames(b, "/bodyset/" + b.name(), "components");
  }
  for (const OsimNode& b : bodies)
    if (b.name() != "ground") readBody(b);

  // joints: 4.x JointSet (register frames and coordinates first), or nested in bodies
  const std::vector<OsimNode> joints = model.objects("JointSet");
  for (const OsimNode& j : joints) {
    const std::string path = "/jointset/" + j.name();
    registerFrames(j, path, "frames");
    if (const std::optional<OsimNode> coordinates = j.child("coordinates"))
      for (const OsimNode& c : coordinates->children()) {
        m_coordinate_paths[path + "/" + c.name()] = c.name();
        m_coordinate_names.insert(c.name());
      }
  }
  for (const OsimNode& j : joints) readJoint(j, "");
  for (const OsimNode& b : bodies)
    if (const std::optional<OsimNode> nested = b.child("Joint"))
      for (const OsimNode& j : nested->children()) readJoint(j, b.name());

  // wrap objects on ground and bodies
  if (const std::optional<OsimNode> ground = model.child("Ground")) readWrapObjects(*ground, "ground");
  for (const OsimNode& b : bodies) readWrapObjects(b, b.name() == "ground" ? "ground" : b.name());

  for (const OsimNode& c : model.objects("ConstraintSet")) readConstraint(c);
  for (const OsimNode& m : model.objects("MarkerSet")) readMarker(m);
  readForces(model);

  for (const Body& b : mergeWeldedBodies(m_data))
    m_diag.note(b.source.prefix() + "<Body name=\"" + b.name + "\">: " +
                (b.mass == 0 ? "massless body" : "body with a non-physical inertia " + vecText(b.inertia_moments) +
                                                     " " + vecText(b.inertia_products) + " kg m^2") +
                " welded to its parent: merged into the parent (the composite rigid body)");
  // a non-physical inertia that could not be merged: used as given where Simbody accepts
  // it, as OpenSim 4.6 does (Body::getInertia returns the file's values). Where Simbody's
  // own test rejects it (Debian's Simbody enforces the test that OpenSim's release build
  // compiles out), OpenSim's fallback for an inertia SimTK::Inertia rejects: a sphere with
  // diag = |(Ixx, Iyy, Izz)| / sqrt(3), lenient only (it is not the model OpenSim 4.6 runs)
  for (Body& b : m_data.bodies)
    if (!isPhysicalInertia(b.inertia_moments, b.inertia_products)) {
      if (isSimbodyValidInertia(b.inertia_moments, b.inertia_products)) {
        b.allow_nonphysical_inertia = true;
        m_diag.note(b.source.prefix() + "<Body name=\"" + b.name + "\">: inertia " + vecText(b.inertia_moments) + " " +
                    vecText(b.inertia_products) +
                    " kg m^2 is not physical (its principal moments fail the triangle inequality) but passes Simbody's "
                    "test: used as given, as OpenSim 4.6 does (allow_nonphysical_inertia)");
        continue;
      }
      // held rigid to its parent (every coordinate of its joint locked): the skeleton carries
      // what Simbody refuses on the parent, exactly (docs/model-format.md)
      bool rigid = false;
      for (const Joint& j : m_data.joints)
        if (j.child_body == b.name) {
          rigid = true;
          for (const Coordinate& c : j.coordinates) rigid = rigid && c.locked;
        }
      if (rigid) {
        b.allow_nonphysical_inertia = true;
        m_diag.note(b.source.prefix() + "<Body name=\"" + b.name + "\">: inertia " + vecText(b.inertia_moments) + " " +
                    vecText(b.inertia_products) +
                    " kg m^2 is not physical and fails Simbody's inertia test; its joint is locked, so it is used "
                    "as given, as OpenSim 4.6 does (allow_nonphysical_inertia: the skeleton carries the part "
                    "Simbody refuses on the parent)");
        continue;
      }
      const double diag = b.inertia_moments.norm() / std::sqrt(3.0);
      m_diag.unrepresentable(b.source, "<Body name=\"" + b.name + "\">",
                             "inertia " + vecText(b.inertia_moments) + " " + vecText(b.inertia_products) +
                                 " kg m^2 is not physical and fails Simbody's inertia test (OpenSim 4.6's release "
                                 "build uses it as given; Debian's Simbody refuses it); lenient: OpenSim's fallback "
                                 "sphere " + num(diag) + " " + num(diag) + " " + num(diag) + " 0 0 0");
      b.inertia_moments = Vec3::Constant(diag);
      b.inertia_products.setZero();
    }

  checkContactGeometry(model);  // osim_forces.cpp
  unrepresentableObjects(model, "ControllerSet", "controllers are not represented (the scenario gives excitations)");
  readProbes(model);  // convert/osim_probes.cpp
  unrepresentableObjects(model, "ComponentSet", "components of this kind are not represented");
  unrepresentableObjects(model, "AnalysisSet", "analyses are not represented");
  if (model.has("defaults"))
    m_diag.note(*model.child("defaults"), "default objects applied to properties the objects omit");
}

void OsimReader::unrepresentableObjects(const OsimNode& model, const char* set_tag, const char* what) {
  for (const OsimNode& o : model.objects(set_tag)) m_diag.unrepresentable(o, what);
}

// ---------------------------------------------------------------------------------------
// frames and socket paths

void OsimReader::registerFrames(const OsimNode& owner_node, const std::string& owner_path, const char* set_tag) {
  const std::optional<OsimNode> set = owner_node.child(set_tag);
  if (!set || set->element()->Parent() != owner_node.element()) return;
  for (const OsimNode& f : set->children()) {
    const std::string path = owner_path + "/" + f.name();
    if (std::strcmp(f.tag(), "PhysicalOffsetFrame") == 0) {
      m_offset_frames[path] = PendingFrame{f.element(), path};
      registerFrames(f, path, "components");
    } else {
      m_diag.unrepresentable(f, std::string("component ") + f.tag() + " in <" + set_tag + "> is not represented");
    }
  }
}

std::string OsimReader::normalisePath(const std::string& path, const std::string& owner) const {
  const std::string full = !path.empty() && path[0] == '/' ? path : owner + "/" + path;
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(full);
  while (std::getline(in, part, '/')) {
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
      continue;
    }
    parts.push_back(part);
  }
  std::string out;
  for (const std::string& p : parts) out += "/" + p;
  return out.empty() ? "/" : out;
}

ResolvedFrame OsimReader::resolveFrame(const std::string& path, const std::string& owner, const OsimNode& node) {
  if (path.empty()) node.fail("empty frame name");
  std::string key = normalisePath(path, owner);
  // older files (and some 4.x sockets) name bodies directly
  if (!m_bodies.count(key) && !m_offset_frames.count(key)) {
    const std::string name = lastComponent(path);
    std::vector<std::string> candidates;
    if (name == "ground") candidates.push_back("/ground");
    for (const std::string& b : m_bodies)
      if (lastComponent(b) == name && b != "/ground") candidates.push_back(b);
    for (const auto& [p, f] : m_offset_frames)
      if (lastComponent(p) == name) candidates.push_back(p);
    if (candidates.size() != 1)
      node.fail("frame \"" + path + "\" is not a body or frame of the model" +
                (candidates.size() > 1 ? " (ambiguous name)" : "") + " (resolved as \"" + key + "\")");
    key = candidates[0];
  }
  if (m_bodies.count(key)) return ResolvedFrame{key == "/ground" ? "ground" : lastComponent(key), FrameOffset{}};
  if (const auto done = m_resolved.find(key); done != m_resolved.end()) return done->second;
  const PendingFrame& pending = m_offset_frames.at(key);
  const OsimNode frame(pending.element, &m_file, m_defaults);
  if (++m_resolve_depth > 64) frame.fail("frames form a cycle");
  m_diag.checkChildren(frame, {"socket_parent", "translation", "orientation", "components", "WrapObjectSet"});
  const std::string parent_path = frame.string("socket_parent", "");
  if (parent_path.empty()) frame.fail("missing property <socket_parent>");
  const ResolvedFrame parent = resolveFrame(parent_path, pending.path, frame);
  FrameOffset local;
  local.position = frame.vec3("translation", Vec3::Zero());
  local.orientation = frame.vec3("orientation", Vec3::Zero());
  const ResolvedFrame out{parent.body, compose(parent.offset, local)};
  --m_resolve_depth;
  m_resolved[key] = out;
  return out;
}

ResolvedFrame OsimReader::resolvePointFrame(const OsimNode& node, const std::string& owner) {
  ResolvedFrame frame;
  if (const std::optional<OsimNode> socket = node.child("socket_parent_frame"))
    frame = resolveFrame(socket->text(), owner, *socket);
  else if (const std::optional<OsimNode> body = node.child("body"))
    frame = resolveFrame(body->text(), owner, *body);
  else if (const std::optional<OsimNode> parent = node.child("socket_parent"))
    frame = resolveFrame(parent->text(), owner, *parent);
  else
    node.fail("missing property <socket_parent_frame> (or <body>)");
  const Vec3 location = node.vec3("location", Vec3::Zero());
  ResolvedFrame out;
  out.body = frame.body;
  out.offset.position = frame.offset.orientation.isZero(0)
                            ? Vec3(frame.offset.position + location)
                            : Vec3(frame.offset.position + rotationFromXyz(frame.offset.orientation) * location);
  return out;
}

std::string OsimReader::resolveCoordinate(const std::string& path, const std::string& owner, const OsimNode& node) {
  if (path.empty()) node.fail("empty coordinate name");
  if (path.find('/') != std::string::npos) {
    const std::string key = normalisePath(path, owner);
    if (const auto it = m_coordinate_paths.find(key); it != m_coordinate_paths.end()) return it->second;
  }
  const std::string name = lastComponent(path);
  if (m_coordinate_names.count(name)) return name;
  node.fail("coordinate \"" + path + "\" is not a coordinate of the model");
}

// ---------------------------------------------------------------------------------------
// bodies

void OsimReader::readBody(const OsimNode& b) {
  m_diag.checkChildren(b, {"mass", "mass_center", "inertia", "inertia_xx", "inertia_yy", "inertia_zz",
                           "inertia_xy", "inertia_xz", "inertia_yz", "WrapObjectSet", "components",
                           "Joint", "ContactGeometrySet"});
  Body body;
  body.name = b.name();
  body.source = b.where();
  if (body.name.empty()) b.fail("a body needs a name");
  body.mass = b.number("mass", 0.0);
  body.mass_center = b.vec3("mass_center", Vec3::Zero());
  if (b.has("inertia")) {
    const std::vector<double> i = b.numbers("inertia", 6);  // Ixx Iyy Izz Ixy Ixz Iyz
    body.inertia_moments = Vec3(i[0], i[1], i[2]);
    body.inertia_products = Vec3(i[3], i[4], i[5]);
  } else {
    body.inertia_moments = Vec3(b.number("inertia_xx", 0), b.number("inertia_yy", 0), b.number("inertia_zz", 0));
    body.inertia_products = Vec3(b.number("inertia_xy", 0), b.number("inertia_xz", 0), b.number("inertia_yz", 0));
  }
  if (!b.has("mass")) m_diag.note(b, "no <mass>: OpenSim's default 0 kg");
  // a massless body with inertia: zero inertia (OpenSim's Body::getInertia() does the same)
  const bool nonzero_inertia = !body.inertia_moments.isZero(0) || !body.inertia_products.isZero(0);
  if (body.mass == 0 && nonzero_inertia) {
    m_diag.warn(b, "massless body with nonzero inertia: inertia set to zero (as OpenSim does)");
    body.inertia_moments.setZero();
    body.inertia_products.setZero();
  }
  m_data.bodies.push_back(std::move(body));
}

void OsimReader::readWrapObjects(const OsimNode& owner, const std::string& body) {
  for (const OsimNode& w : owner.objects("WrapObjectSet")) {
    WrapObject wrap;
    wrap.name = w.name();
    wrap.body = body;
    wrap.source = w.where();
    const std::string tag = w.tag();
    std::vector<const char*> known = {"active", "xyz_body_rotation", "translation", "quadrant", "socket_frame"};
    if (tag == "WrapCylinder") {
      wrap.kind = WrapKind::Cylinder;
      wrap.dimensions = Vec3(w.requireNumber("radius"), w.number("length", 1.0), 0);
      known.insert(known.end(), {"radius", "length"});
    } else if (tag == "WrapSphere") {
      wrap.kind = WrapKind::Sphere;
      wrap.dimensions = Vec3(w.requireNumber("radius"), 0, 0);
      known.push_back("radius");
    } else if (tag == "WrapEllipsoid") {
      wrap.kind = WrapKind::Ellipsoid;
      wrap.dimensions = w.vec3("dimensions", Vec3(-1, -1, -1));
      if (!w.has("dimensions")) w.fail("missing property <dimensions>");
      known.push_back("dimensions");
    } else if (tag == "WrapTorus") {
      wrap.kind = WrapKind::Torus;
      wrap.dimensions = Vec3(w.requireNumber("inner_radius"), w.requireNumber("outer_radius"), 0);
      known.insert(known.end(), {"inner_radius", "outer_radius"});
    } else {
      m_diag.unrepresentable(w, "wrap object class " + tag +
                                    " is not represented (WrapCylinder, WrapSphere, WrapEllipsoid, WrapTorus are)");
      m_dropped_wraps.insert(wrap.name);
      continue;
    }
    m_diag.checkChildren(w, known);
    wrap.active = w.flag("active", true);
    wrap.frame.orientation = w.vec3("xyz_body_rotation", Vec3::Zero());
    wrap.frame.position = w.vec3("translation", Vec3::Zero());
    std::string quadrant = w.string("quadrant", "all");
    for (char& c : quadrant) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (quadrant == "x" || quadrant == "y" || quadrant == "z") quadrant = "+" + quadrant;
    const char* const kQuadrants[] = {"all", "+x", "-x", "+y", "-y", "+z", "-z"};
    bool ok = false;
    for (const char* q : kQuadrants) ok = ok || quadrant == q;
    if (!ok) w.child("quadrant")->fail("quadrant = \"" + w.string("quadrant", "") + "\" is not a quadrant");
    wrap.quadrant = quadrant;
    m_data.wrap_objects.push_back(std::move(wrap));
  }
}

// ---------------------------------------------------------------------------------------
// joints

void OsimReader::readJoint(const OsimNode& node, const std::string& nested_child_body) {
  const JointKindInfo* info = nullptr;
  for (const JointKindInfo& k : kJointKinds)
    if (std::strcmp(k.tag, node.tag()) == 0) info = &k;
  if (info == nullptr)
    node.fail(std::string("unsupported joint type ") + node.tag() +
              "; supported: WeldJoint, PinJoint, SliderJoint, UniversalJoint, BallJoint, PlanarJoint, "
              "FreeJoint, CustomJoint, GimbalJoint, ScapulothoracicJoint, EllipsoidJoint");
  Joint j;
  j.name = node.name();
  j.kind = info->kind;
  j.source = node.where();
  const std::string path = "/jointset/" + j.name;
  std::vector<OsimNode> coordinates;
  if (nested_child_body.empty()) {
    m_diag.checkChildren(node, {"socket_parent_frame", "socket_child_frame", "coordinates", "frames",
                                "SpatialTransform", "components", "thoracic_ellipsoid_radii_x_y_z", "radii_x_y_z",
                                "scapula_winging_axis_origin", "scapula_winging_axis_direction"});
    const std::optional<OsimNode> parent = node.child("socket_parent_frame");
    const std::optional<OsimNode> child = node.child("socket_child_frame");
    if (!parent) node.fail("missing property <socket_parent_frame>");
    if (!child) node.fail("missing property <socket_child_frame>");
    const ResolvedFrame f = resolveFrame(parent->text(), path, *parent);
    const ResolvedFrame m = resolveFrame(child->text(), path, *child);
    j.parent_body = f.body;
    j.frame_in_parent = f.offset;
    j.child_body = m.body;
    j.frame_in_child = m.offset;
    if (const std::optional<OsimNode> c = node.child("coordinates")) coordinates = c->children();
  } else {
    m_diag.checkChildren(node, {"parent_body", "location_in_parent", "orientation_in_parent", "location",
                                "orientation", "CoordinateSet", "reverse", "SpatialTransform",
                                "thoracic_ellipsoid_radii_x_y_z", "scapula_winging_axis_origin",
                                "scapula_winging_axis_direction", "radii_x_y_z"});
    const std::optional<OsimNode> parent = node.child("parent_body");
    if (!parent) node.fail("missing property <parent_body>");
    j.parent_body = resolveFrame(parent->text(), "/", *parent).body;
    j.child_body = nested_child_body;
    j.frame_in_parent.position = node.vec3("location_in_parent", Vec3::Zero());
    j.frame_in_parent.orientation = node.vec3("orientation_in_parent", Vec3::Zero());
    j.frame_in_child.position = node.vec3("location", Vec3::Zero());
    j.frame_in_child.orientation = node.vec3("orientation", Vec3::Zero());
    coordinates = node.objects("CoordinateSet");
    for (const OsimNode& c : coordinates) m_coordinate_names.insert(c.name());
  }
  if (node.flag("reverse", false))
    node.child("reverse")->fail("reverse = true (a joint defined child to parent) is not supported");
  if (info->coordinates >= 0 && static_cast<int>(coordinates.size()) != info->coordinates)
    node.fail(std::string("a ") + info->tag + " has " + std::to_string(info->coordinates) +
              " coordinates; this one has " + std::to_string(coordinates.size()));
  readCoordinates(node, j, coordinates);
  if (std::strcmp(info->tag, "GimbalJoint") == 0) {
    // body-fixed X-Y-Z rotations: a custom joint with rotations about x, y, z
    for (int a = 0; a < 6; ++a) {
      j.spatial[a].axis = Vec3::Unit(a % 3);
      j.spatial[a].coordinate = a < 3 ? j.coordinates[a].name : "";
      j.spatial[a].function = a < 3 ? Function::linear(1.0, 0.0) : Function::constant(0.0);
    }
  } else if (j.kind == JointKind::Custom) {
    const std::optional<OsimNode> transform = node.child("SpatialTransform");
    if (!transform) node.fail("a CustomJoint needs a <SpatialTransform>");
    readSpatialTransform(node, *transform, j);
  } else if (j.kind == JointKind::Scapulothoracic) {
    readScapulothoracic(node, coordinates, j);
  } else if (j.kind == JointKind::Ellipsoid) {
    // OpenSim's EllipsoidJoint: MobilizedBody::Ellipsoid with radii_x_y_z (m; default NaN,
    // so required); its coordinates rx, ry, rz are the body-fixed X-Y-Z angles of R_FM
    // (OpenSim's Euler-angle q) and their speeds the mobilizer's u, w_FM in F (rad/s), the
    // same as a ball joint's: the native ellipsoid joint holds R_FM as a quaternion
    const std::optional<OsimNode> radii = node.child("radii_x_y_z");
    if (!radii) node.fail("missing property <radii_x_y_z> (OpenSim's default is NaN)");
    j.ellipsoid_radii = node.vec3("radii_x_y_z", Vec3::Zero());
    if (!(j.ellipsoid_radii.minCoeff() > 0))
      radii->fail("radii_x_y_z = " + vecText(j.ellipsoid_radii) + "; each radius must be > 0");
  }
  // motion types: fixed by the kind, or (custom) from the axes that use the coordinate
  for (size_t i = 0; i < j.coordinates.size(); ++i) {
    Coordinate& c = j.coordinates[i];
    if (j.kind == JointKind::Custom) {
      bool rotates = false, translates = false;
      for (int a = 0; a < 6; ++a)
        if (j.spatial[a].coordinate == c.name) (a < 3 ? rotates : translates) = true;
      c.motion = rotates && translates ? MotionType::Coupled
                 : translates          ? MotionType::Translational
                                       : MotionType::Rotational;
    } else if (j.kind == JointKind::Slider || (j.kind == JointKind::Planar && i > 0) ||
               (j.kind == JointKind::Free && i >= 3)) {
      c.motion = MotionType::Translational;
    } else {
      c.motion = MotionType::Rotational;
    }
    const bool quaternion = isQuaternionCoordinate(j.kind, static_cast<int>(i));
    if (quaternion && c.clamped) {
      c.clamped = false;
      m_diag.note(OsimNode(coordinates[i]), "clamped = true dropped: a ball, ellipsoid or free rotation is a quaternion "
                                            "(clamping has no effect on dynamics in OpenSim either)");
    }
  }
  m_data.joints.push_back(std::move(j));
}

void OsimReader::readCoordinates(const OsimNode& joint, Joint& j, const std::vector<OsimNode>& coordinates) {
  (void)joint;
  for (const OsimNode& c : coordinates) {
    if (std::strcmp(c.tag(), "Coordinate") != 0) c.fail("expected a <Coordinate>");
    m_diag.checkChildren(c, {"motion_type", "default_value", "default_speed_value", "initial_value", "range",
                             "clamped", "locked", "prescribed_function", "prescribed",
                             "is_free_to_satisfy_constraints", "restraint_function", "min_restraint_function",
                             "max_restraint_function", "restraint_active", "dynamic_range", "keys"});
    Coordinate coordinate;
    coordinate.name = c.name();
    coordinate.source = c.where();
    if (coordinate.name.empty()) c.fail("a coordinate needs a name");
    coordinate.default_value = c.number("default_value", 0.0);
    coordinate.default_speed = c.number("default_speed_value", 0.0);
    const std::vector<double> range = c.has("range") ? c.numbers("range", 2) : std::vector<double>{-10.0, 10.0};
    coordinate.range_min = range[0];
    coordinate.range_max = range[1];
    coordinate.clamped = c.flag("clamped", false);
    coordinate.locked = c.flag("locked", false);
    const bool prescribed_function = c.has("prescribed_function") && !c.child("prescribed_function")->children().empty();
    const bool prescribed = c.has("prescribed") ? c.flag("prescribed", false) : (m_version < 40000 && prescribed_function);
    if (prescribed) m_diag.unrepresentable(c, "a prescribed coordinate (prescribed motion) is not represented");
    if (c.has("initial_value") && c.number("initial_value", 0.0) != coordinate.default_value)
      m_diag.note(c, "initial_value (deprecated) ignored; default_value used");
    if (c.flag("restraint_active", false))
      m_diag.unrepresentable(c, "restraint functions (restraint_active = true) are not represented");
    j.coordinates.push_back(std::move(coordinate));
  }
}

// ScapulothoracicJoint: its properties (OpenSim's defaults: radii NaN, so required;
// winging origin 0 0 and direction 0), and the first three coordinates' speeds turned into
// angle rates (OpenSim's speeds there are the angular velocity of its Ellipsoid mobilizer)
void OsimReader::readScapulothoracic(const OsimNode& node, const std::vector<OsimNode>& coordinates, Joint& j) {
  ScapulothoracicParameters& p = j.scapulothoracic;
  const std::optional<OsimNode> radii = node.child("thoracic_ellipsoid_radii_x_y_z");
  if (!radii) node.fail("missing property <thoracic_ellipsoid_radii_x_y_z> (OpenSim's default is NaN)");
  p.ellipsoid_radii = node.vec3("thoracic_ellipsoid_radii_x_y_z", Vec3::Zero());
  p.source = radii->where();
  if (!(p.ellipsoid_radii.minCoeff() > 0))
    radii->fail("thoracic_ellipsoid_radii_x_y_z = " + vecText(p.ellipsoid_radii) + "; each radius must be > 0");
  if (node.has("scapula_winging_axis_origin")) {
    const std::vector<double> origin = node.numbers("scapula_winging_axis_origin", 2);
    p.winging_axis_origin = {origin[0], origin[1]};
  }
  p.winging_axis_direction = node.number("scapula_winging_axis_direction", 0.0);
  // OpenSim: w (in its ellipsoid frame) = [x, Rx(a) y, Rx(a) Ry(e) z] (da, de, dr)
  const Vec3 w(j.coordinates[0].default_speed, j.coordinates[1].default_speed, j.coordinates[2].default_speed);
  if (!w.isZero(0)) {
    const double a = j.coordinates[0].default_value, e = j.coordinates[1].default_value;
    Eigen::Matrix3d axes;
    axes.col(0) = Vec3::UnitX();
    axes.col(1) = Vec3(0, std::cos(a), std::sin(a));
    axes.col(2) = Vec3(std::sin(e), -std::sin(a) * std::cos(e), std::cos(a) * std::cos(e));
    if (std::abs(std::cos(e)) < 1e-9)
      OsimNode(coordinates[1]).fail("default_speed_value of a ScapulothoracicJoint at elevation +-pi/2: the "
                                    "angular velocity has no unique angle rates");
    const Vec3 rates = axes.colPivHouseholderQr().solve(w);
    for (int k = 0; k < 3; ++k) j.coordinates[k].default_speed = rates[k];
    m_diag.note(node, "default_speed_value of the first three coordinates (OpenSim: angular velocity " +
                          vecText(w) + " rad/s of the ellipsoid mobilizer) converted to angle rates " +
                          vecText(rates) + " rad/s");
  }
}

void OsimReader::readSpatialTransform(const OsimNode& joint, const OsimNode& transform, Joint& j) {
  std::array<bool, 6> seen{};
  for (const OsimNode& axis : transform.children()) {
    if (std::strcmp(axis.tag(), "TransformAxis") != 0) {
      if (!isDisplayOnly(axis.tag())) axis.fail("expected a <TransformAxis> in <SpatialTransform>");
      continue;
    }
    int index = -1;
    for (int a = 0; a < 6; ++a)
      if (axis.name() == kAxisNames[a]) index = a;
    if (index < 0) axis.fail("a TransformAxis is named rotation1..3 or translation1..3");
    if (seen[index]) axis.fail("axis " + axis.name() + " appears twice");
    seen[index] = true;
    SpatialAxis& s = j.spatial[index];
    Vec3 direction = axis.vec3("axis", Vec3::Unit(index % 3));
    const double norm = direction.norm();
    if (!(norm > 1e-12)) axis.fail("axis = 0 0 0");
    direction /= norm;
    s.axis = direction;
    const std::vector<std::string> names = splitWords(axis.string("coordinates", ""));
    if (names.size() > 1)
      axis.fail("an axis driven by several coordinates (" + axis.string("coordinates", "") +
                ") is not supported; one coordinate per axis");
    s.coordinate.clear();
    if (names.size() == 1) {
      bool found = false;
      for (const Coordinate& c : j.coordinates) found = found || c.name == names[0];
      if (!found) axis.fail("coordinate \"" + names[0] + "\" is not a coordinate of joint \"" + j.name + "\"");
      s.coordinate = names[0];
    }
    // the function: <function> holding one (1.x-3.x), or a function element itself (4.x)
    std::optional<Function> function;
    for (const OsimNode& c : axis.children()) {
      if (std::strcmp(c.tag(), "function") == 0) {
        if (!c.children().empty()) function = readFunctionProperty(c);
      } else if (isFunctionTag(c.tag())) {
        function = readFunction(c);
      } else if (std::strcmp(c.tag(), "coordinates") != 0 && std::strcmp(c.tag(), "axis") != 0 &&
                 !isDisplayOnly(c.tag())) {
        c.fail(std::string("unrecognised element in ") + axis.label());
      }
    }
    if (!function) {
      function = s.coordinate.empty() ? Function::constant(0.0) : Function::linear(1.0, 0.0);
      if (!s.coordinate.empty()) m_diag.note(axis, "no function: identity used");
    }
    s.function = *function;
  }
  for (int a = 0; a < 6; ++a)
    if (!seen[a]) {
      j.spatial[a].axis = Vec3::Unit(a % 3);
      j.spatial[a].coordinate.clear();
      j.spatial[a].function = Function::constant(0.0);
    }
  (void)joint;
}

// ---------------------------------------------------------------------------------------
// constraints and markers

void OsimReader::readConstraint(const OsimNode& c) {
  const std::string tag = c.tag();
  const std::string path = "/constraintset/" + c.name();
  const bool enforced = c.has("isEnforced") ? c.flag("isEnforced", true) : !c.flag("isDisabled", false);
  if (!enforced) {
    m_diag.note(c, "not enforced (isEnforced = false / isDisabled = true): left out, as OpenSim ignores it");
    return;
  }
  if (tag == "CoordinateCouplerConstraint") {
    m_diag.checkChildren(c, {"isEnforced", "isDisabled", "coupled_coordinates_function",
                             "independent_coordinate_names", "dependent_coordinate_name", "scale_factor"});
    CoordinateCouplerConstraint k;
    k.name = c.name();
    k.source = c.where();
    const std::vector<std::string> independent = splitWords(c.string("independent_coordinate_names", ""));
    if (independent.size() != 1) {
      m_diag.unrepresentable(c, "independent_coordinate_names = \"" + c.string("independent_coordinate_names", "") +
                                    "\": a coupler with " + std::to_string(independent.size()) +
                                    " independent coordinates is not represented (exactly one is)");
      return;
    }
    const std::optional<OsimNode> dependent = c.child("dependent_coordinate_name");
    if (!dependent) c.fail("missing property <dependent_coordinate_name>");
    k.independent = resolveCoordinate(independent[0], path, *c.child("independent_coordinate_names"));
    k.dependent = resolveCoordinate(dependent->text(), path, *dependent);
    const std::optional<OsimNode> function = c.child("coupled_coordinates_function");
    if (!function) c.fail("missing property <coupled_coordinates_function>");
    k.function = readFunctionProperty(*function);
    const double scale = c.number("scale_factor", 1.0);
    if (scale != 1.0) k.function = k.function.scaled(scale);
    m_data.couplers.push_back(std::move(k));
  } else if (tag == "WeldConstraint") {
    m_diag.checkChildren(c, {"isEnforced", "isDisabled", "socket_frame1", "socket_frame2", "frames", "body_1",
                             "body_2", "location_body_1", "orientation_body_1", "location_body_2",
                             "orientation_body_2"});
    registerFrames(c, path, "frames");
    WeldConstraint w;
    w.name = c.name();
    w.source = c.where();
    if (c.has("socket_frame1")) {
      const ResolvedFrame f1 = resolveFrame(c.string("socket_frame1", ""), path, *c.child("socket_frame1"));
      if (!c.has("socket_frame2")) c.fail("missing property <socket_frame2>");
      const ResolvedFrame f2 = resolveFrame(c.string("socket_frame2", ""), path, *c.child("socket_frame2"));
      w.body1 = f1.body;
      w.frame1 = f1.offset;
      w.body2 = f2.body;
      w.frame2 = f2.offset;
    } else {
      if (!c.has("body_1") || !c.has("body_2")) c.fail("missing property <body_1> or <body_2>");
      w.body1 = resolveFrame(c.string("body_1", ""), "/", *c.child("body_1")).body;
      w.body2 = resolveFrame(c.string("body_2", ""), "/", *c.child("body_2")).body;
      w.frame1.position = c.vec3("location_body_1", Vec3::Zero());
      w.frame1.orientation = c.vec3("orientation_body_1", Vec3::Zero());
      w.frame2.position = c.vec3("location_body_2", Vec3::Zero());
      w.frame2.orientation = c.vec3("orientation_body_2", Vec3::Zero());
    }
    m_data.welds.push_back(std::move(w));
  } else if (tag == "PointConstraint") {
    m_diag.checkChildren(c, {"isEnforced", "isDisabled", "socket_body_1", "socket_body_2", "body_1", "body_2",
                             "location_body_1", "location_body_2"});
    PointConstraint p;
    p.name = c.name();
    p.source = c.where();
    const char* b1 = c.has("socket_body_1") ? "socket_body_1" : "body_1";
    const char* b2 = c.has("socket_body_2") ? "socket_body_2" : "body_2";
    if (!c.has(b1) || !c.has(b2)) c.fail("missing property <socket_body_1> or <socket_body_2>");
    const ResolvedFrame f1 = resolveFrame(c.string(b1, ""), path, *c.child(b1));
    const ResolvedFrame f2 = resolveFrame(c.string(b2, ""), path, *c.child(b2));
    if (!isIdentity(f1.offset) || !isIdentity(f2.offset)) c.fail("point constraint bodies must be bodies, not offset frames");
    p.body1 = f1.body;
    p.body2 = f2.body;
    p.point1 = c.vec3("location_body_1", Vec3::Zero());
    p.point2 = c.vec3("location_body_2", Vec3::Zero());
    m_data.points.push_back(std::move(p));
  } else if (!readLineOrDistanceConstraint(c)) {  // osim_forces.cpp
    m_diag.unrepresentable(c, "constraint class " + tag +
                                  " is not represented (CoordinateCouplerConstraint, WeldConstraint, "
                                  "PointConstraint, PointOnLineConstraint, ConstantDistanceConstraint are)");
  }
}

void OsimReader::readMarker(const OsimNode& marker) {
  if (std::strcmp(marker.tag(), "Marker") != 0) {
    m_diag.unrepresentable(marker, std::string("marker class ") + marker.tag() + " is not represented");
    return;
  }
  m_diag.checkChildren(marker, {"socket_parent_frame", "body", "location", "fixed"});
  const ResolvedFrame where = resolvePointFrame(marker, "/markerset/" + marker.name());
  Station s;
  s.name = marker.name();
  s.body = where.body;
  s.location = where.offset.position;
  s.source = marker.where();
  m_data.stations.push_back(std::move(s));
}

}  // namespace osim

ModelData convertOsim(const std::string& osim_file, const ConvertOptions& options, ConversionReport* report) {
  return convertOsim(osim_file, options, report, nullptr);
}

ModelData convertOsim(const std::string& osim_file, const ConvertOptions& options, ConversionReport* report,
                      OsimInitialState* initial_state) {
  osim::OsimReader reader(osim_file, options, report);
  ModelData data = reader.read();
  if (initial_state) initial_state->activations = reader.defaultActivations();
  if (options.ignore_wrapping) stripWrapping(data, report);
  return data;
}

}  // namespace myospace
