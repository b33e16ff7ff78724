#include "view/view_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include <sstream>

#include "control/task.h"
#include "sim/scenario_controller.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"

namespace myospace {

void appendJsonNumber(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  // trim trailing zeros (and a bare point); "-0" becomes "0"
  std::string s(buffer);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  out += s;
}

void appendJsonString(std::string& out, const std::string& value) {
  out += '"';
  for (char c : value) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", u);
      out += buffer;
    } else if (c == '<') {
      out += "\\u003c";  // never "</script>" inside the page's inline data
    } else {
      out += c;
    }
  }
  out += '"';
}

namespace {

constexpr int kMetres = 4;     // 1e-4 m
constexpr int kRotation = 4;   // quaternion components
constexpr int kActivation = 3;
constexpr int kForce = 3;      // N

Eigen::Matrix3d bodyFixedXYZ(const Vec3& angles) {
  return (Eigen::AngleAxisd(angles[0], Vec3::UnitX()) * Eigen::AngleAxisd(angles[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(angles[2], Vec3::UnitZ()))
      .toRotationMatrix();
}

void appendVec(std::string& out, const Vec3& v, int decimals) {
  for (int k = 0; k < 3; ++k) {
    if (k) out += ',';
    appendJsonNumber(out, v[k], decimals);
  }
}

void appendQuaternion(std::string& out, const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;  // one of the two signs, always the same
  // three.js order: x, y, z, w
  appendJsonNumber(out, q.x(), kRotation);
  out += ',';
  appendJsonNumber(out, q.y(), kRotation);
  out += ',';
  appendJsonNumber(out, q.z(), kRotation);
  out += ',';
  appendJsonNumber(out, q.w(), kRotation);
}


struct Shape {
  enum Kind { Capsule, Sphere, WrapCylinder, WrapSphere, WrapEllipsoid, WrapTorus } kind = Sphere;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // capsule ends; sphere centre in a
  double radius = 0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // wrap surface frame in the body
  Vec3 dimensions = Vec3::Zero();
};

// a wrap of a muscle path: its surface frame on a body and the surface
struct WrapRef {
  int body = -1;
  Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();
  Vec3 p_BS = Vec3::Zero();
  WrapKind kind = WrapKind::Cylinder;
  Vec3 dimensions = Vec3::Zero();
};

}  // namespace

struct ViewScene::Impl {
  const Model& model;
  Skeleton skeleton;
  MusclePaths paths;
  std::vector<ViewTask> tasks;
  std::vector<std::vector<Shape>> shapes;      // per model body index (0 = ground)
  std::vector<std::vector<WrapRef>> wraps;     // per muscle, per path wrap
  VectorX zero_u;

  Impl(const Model& m, const std::vector<TaskSpec>& specs) : model(m), skeleton(m), paths(skeleton) {
    zero_u = VectorX::Zero(skeleton.nu());
    for (const TaskSpec& t : specs) {
      ViewTask v;
      v.name = t.name;
      v.kind = t.kind;
      // the task as the controller builds it (its kind's factory): its coordinates' names
      const std::shared_ptr<const Task> task = buildTask(t, skeleton);
      const std::vector<std::string> names = task->getCoordinateNames();
      for (const std::string& n : names)
        if (n == "x" || n == "y" || n == "z") v.axes.push_back(n[0] - 'x');
      if (v.axes.size() != names.size()) v.axes.clear();
      const auto attribute = [&](const char* key) {
        const auto it = t.attributes.find(key);
        return it == t.attributes.end() ? std::string() : it->second;
      };
      if (t.kind == "station") {
        const int s = model.findStationIndex(attribute("station"));
        if (s >= 0) {
          v.body = model.findBodyIndex(model.stations()[static_cast<size_t>(s)].body);
          v.point = model.stations()[static_cast<size_t>(s)].location;
        } else if (!attribute("body").empty()) {
          v.body = model.findBodyIndex(attribute("body"));
          std::istringstream in(attribute("point"));
          Vec3 p = Vec3::Zero();
          if (in >> p[0] >> p[1] >> p[2]) v.point = p;
        }
      }
      tasks.push_back(v);
    }
    buildShapes();
    buildWraps();
  }

  double characteristicLength() const {
    double longest = 0;
    for (const Joint& j : model.joints()) longest = std::max(longest, j.frame_in_parent.position.norm());
    return longest > 0 ? longest : 0.3;
  }

  void buildShapes() {
    const size_t n = model.bodies().size() + 1;
    shapes.assign(n, {});
    const double scale = characteristicLength();
    auto radiusOf = [&](double length) { return std::clamp(0.07 * length, 0.004, 0.04 * std::max(scale, 0.1)); };
    // joint centres: M's origin in the child, F's origin in the parent
    // at the default pose (a custom joint's translation functions, an ellipsoid joint's
    // surface point move the joint centre away from F's origin)
    std::vector<Vec3> own_centre(n, Vec3::Zero());
    std::vector<std::vector<Vec3>> child_centres(n);
    skeleton.setState(skeleton.defaultQ(), zero_u);
    for (const Joint& j : model.joints()) {
      const int parent = model.findBodyIndex(j.parent_body);
      const int child = model.findBodyIndex(j.child_body);
      if (child > 0) own_centre[static_cast<size_t>(child)] = j.frame_in_child.position;
      if (parent < 0 || child <= 0) continue;
      const BodyPose P = skeleton.bodyPose(parent), C = skeleton.bodyPose(child);
      const Vec3 centre_G = C.p_GB + C.R_GB * j.frame_in_child.position;
      child_centres[static_cast<size_t>(parent)].push_back(P.R_GB.transpose() * (centre_G - P.p_GB));
    }
    for (size_t b = 0; b < n; ++b) {
      if (b == 0) {
        for (const Vec3& c : child_centres[0]) shapes[0].push_back({Shape::Sphere, c, c, radiusOf(scale) * 1.2});
        continue;
      }
      const Vec3 origin = own_centre[b];
      double longest = 0;
      for (const Vec3& c : child_centres[b]) {
        const double length = (c - origin).norm();
        longest = std::max(longest, length);
        if (length > 1e-4) shapes[b].push_back({Shape::Capsule, origin, c, radiusOf(length)});
      }
      if (child_centres[b].empty()) {
        const Body& body = model.bodies()[b - 1];
        const Vec3 end = origin + 2.0 * (body.mass_center - origin);
        const double length = (end - origin).norm();
        if (length > 1e-3)
          shapes[b].push_back({Shape::Capsule, origin, end, radiusOf(length)});
        else
          shapes[b].push_back({Shape::Sphere, origin, origin, std::max(0.02, 0.05 * std::cbrt(std::max(body.mass, 0.0)))});
        longest = length;
      }
      shapes[b].push_back({Shape::Sphere, origin, origin, radiusOf(longest > 0 ? longest : scale) * 1.3});
    }
    for (const WrapObject& w : model.data().wrap_objects) {
      const int body = model.findBodyIndex(w.body);
      if (body < 0) continue;
      Shape s;
      s.kind = w.kind == WrapKind::Cylinder  ? Shape::WrapCylinder
               : w.kind == WrapKind::Sphere  ? Shape::WrapSphere
               : w.kind == WrapKind::Ellipsoid ? Shape::WrapEllipsoid
                                               : Shape::WrapTorus;
      s.a = w.frame.position;
      s.R = bodyFixedXYZ(w.frame.orientation);
      s.dimensions = w.dimensions;
      shapes[static_cast<size_t>(body)].push_back(s);
    }
  }

  void buildWraps() {
    const ModelData& data = model.data();
    for (const Muscle& m : model.muscles()) {
      std::vector<WrapRef> refs;
      for (const PathWrap& pw : m.path.wraps) {
        WrapRef r;
        for (const WrapObject& w : data.wrap_objects)
          if (w.name == pw.wrap_object) {
            r.body = model.findBodyIndex(w.body);
            r.R_BS = bodyFixedXYZ(w.frame.orientation);
            r.p_BS = w.frame.position;
            r.kind = w.kind;
            r.dimensions = w.dimensions;
          }
        refs.push_back(r);
      }
      wraps.push_back(refs);
    }
  }

  void setPositions(const VectorX& q) {
    MYO_DEMAND(q.size() == skeleton.nq(), "ViewScene: q size");
    skeleton.setState(q, zero_u);
  }

  // points of the arc from tangent point t1 to t2 (ground) over wrap `r`, ends excluded
  void appendArc(const WrapRef& r, const Vec3& t1_G, const Vec3& t2_G, std::vector<Vec3>& out) const {
    if (r.body < 0 || r.kind == WrapKind::Torus) return;
    const BodyPose pose = skeleton.bodyPose(r.body);
    const Eigen::Matrix3d R_GS = pose.R_GB * r.R_BS;
    const Vec3 p_GS = pose.p_GB + pose.R_GB * r.p_BS;
    const Vec3 s1 = R_GS.transpose() * (t1_G - p_GS), s2 = R_GS.transpose() * (t2_G - p_GS);
    constexpr int kSamples = 12;
    if (r.kind == WrapKind::Cylinder) {
      const double a1 = std::atan2(s1.y(), s1.x());
      double da = std::atan2(s2.y(), s2.x()) - a1;
      while (da > M_PI) da -= 2 * M_PI;
      while (da < -M_PI) da += 2 * M_PI;
      const double radius = r.dimensions[0];
      for (int k = 1; k < kSamples; ++k) {
        const double f = static_cast<double>(k) / kSamples;
        const double a = a1 + f * da;
        const Vec3 s(radius * std::cos(a), radius * std::sin(a), s1.z() + f * (s2.z() - s1.z()));
        out.push_back(p_GS + R_GS * s);
      }
      return;
    }
    // sphere, ellipsoid: the great circle of the unit sphere, mapped by the radii
    const Vec3 radii = r.kind == WrapKind::Sphere ? Vec3::Constant(r.dimensions[0]) : r.dimensions;
    if (!(radii.minCoeff() > 0)) return;
    const Vec3 u1 = s1.cwiseQuotient(radii).normalized(), u2 = s2.cwiseQuotient(radii).normalized();
    const double angle = std::acos(std::clamp(u1.dot(u2), -1.0, 1.0));
    if (angle < 1e-6) return;
    for (int k = 1; k < kSamples; ++k) {
      const double f = static_cast<double>(k) / kSamples;
      const Vec3 u = (std::sin((1 - f) * angle) * u1 + std::sin(f * angle) * u2) / std::sin(angle);
      out.push_back(p_GS + R_GS * u.cwiseProduct(radii));
    }
  }
};

ViewScene::ViewScene(const Model& model, const std::vector<TaskSpec>& tasks)
    : m_impl(std::make_unique<Impl>(model, tasks)) {}
ViewScene::~ViewScene() = default;

const Model& ViewScene::model() const { return m_impl->model; }
int ViewScene::nq() const { return m_impl->skeleton.nq(); }
const std::vector<ViewTask>& ViewScene::tasks() const { return m_impl->tasks; }

VectorX ViewScene::positionsFromCoordinates(const std::vector<double>& values) const {
  const Skeleton& sk = m_impl->skeleton;
  const Model& model = m_impl->model;
  VectorX q = sk.defaultQ();
  MYO_DEMAND(static_cast<int>(values.size()) == model.numCoordinates(), "ViewScene: coordinate values size");
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const int qi = sk.coordinateQIndex(c);
    if (qi >= 0) q[qi] = values[static_cast<size_t>(c)];
  }
  // ball, ellipsoid and free rotations: three coordinates, X-Y-Z body-fixed, to a
  // quaternion (scalar first) at the q before the joint's first translation
  for (const Joint& j : model.joints()) {
    if (j.kind != JointKind::Ball && j.kind != JointKind::Ellipsoid && j.kind != JointKind::Free) continue;
    if (j.coordinates.size() < 3) continue;
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = model.findCoordinateIndex(j.coordinates[static_cast<size_t>(k)].name);
    if (c[0] < 0 || sk.coordinateQIndex(c[0]) >= 0) continue;
    // the quaternion's q index: Simbody puts it first in the joint's q; the u index of
    // the first rotation is the first of the joint's u, and q and u start together for a
    // joint whose earlier joints are all scalar. Find it from the translations instead when
    // present (free: quaternion just before them), else from the u index offset.
    int q0 = -1;
    if (j.kind == JointKind::Free && j.coordinates.size() >= 4) {
      const int t = model.findCoordinateIndex(j.coordinates[3].name);
      if (t >= 0 && sk.coordinateQIndex(t) >= 4) q0 = sk.coordinateQIndex(t) - 4;
    }
    if (q0 < 0) {
      // the number of extra q (quaternion components beyond u) of the joints before this one
      int extra = 0;
      const int u0 = sk.coordinateUIndex(c[0]);
      for (const Joint& other : model.joints()) {
        if (&other == &j) continue;
        if (other.kind != JointKind::Ball && other.kind != JointKind::Ellipsoid && other.kind != JointKind::Free) continue;
        if (other.coordinates.empty()) continue;
        const int oc = model.findCoordinateIndex(other.coordinates[0].name);
        if (oc >= 0 && sk.coordinateQIndex(oc) < 0 && sk.coordinateUIndex(oc) < u0) ++extra;
      }
      q0 = u0 + extra;
    }
    if (q0 < 0 || q0 + 3 >= q.size()) continue;
    const Eigen::Quaterniond quat(bodyFixedXYZ(Vec3(values[static_cast<size_t>(c[0])], values[static_cast<size_t>(c[1])],
                                                    values[static_cast<size_t>(c[2])])));
    q[q0] = quat.w();
    q[q0 + 1] = quat.x();
    q[q0 + 2] = quat.y();
    q[q0 + 3] = quat.z();
  }
  return q;
}

Vec3 ViewScene::pointPosition(const VectorX& q, int body, const Vec3& point) {
  Impl& im = *m_impl;
  im.setPositions(q);
  return im.skeleton.calcStationPosition(body, point);
}

std::string ViewScene::sceneJson() const {
  const Impl& im = *m_impl;
  const Model& model = im.model;
  std::string out = "{\"model\":";
  appendJsonString(out, model.name());
  out += ",\"bodies\":[";
  for (size_t b = 0; b < im.shapes.size(); ++b) {
    if (b) out += ',';
    out += "{\"name\":";
    appendJsonString(out, b == 0 ? std::string("ground") : model.bodies()[b - 1].name);
    out += ",\"shapes\":[";
    for (size_t k = 0; k < im.shapes[b].size(); ++k) {
      const Shape& s = im.shapes[b][k];
      if (k) out += ',';
      static const char* kinds[] = {"capsule", "sphere", "wrap_cylinder", "wrap_sphere", "wrap_ellipsoid", "wrap_torus"};
      out += "{\"kind\":\"";
      out += kinds[s.kind];
      out += "\",\"a\":[";
      appendVec(out, s.a, kMetres);
      out += "]";
      if (s.kind == Shape::Capsule) {
        out += ",\"b\":[";
        appendVec(out, s.b, kMetres);
        out += "]";
      }
      if (s.kind == Shape::Capsule || s.kind == Shape::Sphere) {
        out += ",\"r\":";
        appendJsonNumber(out, s.radius, kMetres);
      } else {
        out += ",\"quat\":[";
        appendQuaternion(out, s.R);
        out += "],\"dims\":[";
        appendVec(out, s.dimensions, kMetres);
        out += "]";
      }
      out += "}";
    }
    out += "]}";
  }
  out += "],\"muscles\":[";
  for (size_t i = 0; i < model.muscles().size(); ++i) {
    if (i) out += ',';
    appendJsonString(out, model.muscles()[i].name);
  }
  out += "],\"stations\":[";
  for (size_t i = 0; i < model.stations().size(); ++i) {
    if (i) out += ',';
    appendJsonString(out, model.stations()[i].name);
  }
  out += "],\"tasks\":[";
  for (size_t i = 0; i < im.tasks.size(); ++i) {
    const ViewTask& t = im.tasks[i];
    if (i) out += ',';
    out += "{\"name\":";
    appendJsonString(out, t.name);
    out += ",\"kind\":";
    appendJsonString(out, t.kind);
    out += ",\"axes\":[";
    for (size_t k = 0; k < t.axes.size(); ++k) {
      if (k) out += ',';
      out += std::to_string(t.axes[k]);
    }
    out += "]}";
  }
  // a length scale for the page (camera distance, marker sizes): the model's extent
  out += "],\"scale\":";
  appendJsonNumber(out, im.characteristicLength(), kMetres);
  out += ",\"gravity\":[";
  appendVec(out, model.data().gravity, 4);
  out += "]}";
  return out;
}

std::string ViewScene::frameJson(const ViewInstant& instant) {
  Impl& im = *m_impl;
  const Model& model = im.model;
  im.setPositions(instant.q);
  im.paths.updatePositions();
  std::string out = "{\"t\":";
  appendJsonNumber(out, instant.time, 6);
  out += ",\"b\":[";
  for (size_t b = 1; b <= model.bodies().size(); ++b) {
    const BodyPose pose = im.skeleton.bodyPose(static_cast<int>(b));
    if (b > 1) out += ',';
    appendVec(out, pose.p_GB, kMetres);
    out += ',';
    appendQuaternion(out, pose.R_GB);
  }
  out += "],\"m\":[";
  std::vector<Vec3> points;
  for (int i = 0; i < im.paths.numMuscles(); ++i) {
    points.clear();
    const int n = im.paths.getNumPathNodes(i);
    for (int k = 0; k < n; ++k) {
      points.push_back(im.paths.getPathNode(i, k));
      const int w = im.paths.getPathNodeWrap(i, k);
      if (w >= 0 && k + 1 < n && im.paths.getPathNodeWrap(i, k + 1) == w)
        im.appendArc(im.wraps[static_cast<size_t>(i)][static_cast<size_t>(w)], im.paths.getPathNode(i, k),
                     im.paths.getPathNode(i, k + 1), points);
    }
    if (i) out += ',';
    out += '[';
    for (size_t k = 0; k < points.size(); ++k) {
      if (k) out += ',';
      appendVec(out, points[k], kMetres);
    }
    out += ']';
  }
  out += "],\"a\":[";
  for (size_t i = 0; i < model.muscles().size(); ++i) {
    if (i) out += ',';
    appendJsonNumber(out, i < instant.activation.size() ? instant.activation[i] : 0.0, kActivation);
  }
  out += "],\"s\":[";
  for (size_t i = 0; i < model.stations().size(); ++i) {
    const Station& s = model.stations()[i];
    if (i) out += ',';
    appendVec(out, im.skeleton.calcStationPosition(model.findBodyIndex(s.body), s.location), kMetres);
  }
  out += "],\"g\":[";
  for (size_t i = 0; i < instant.targets.size(); ++i) {
    if (i) out += ',';
    out += '[';
    appendVec(out, instant.targets[i], kMetres);
    out += ']';
  }
  out += "],\"f\":[";
  for (size_t i = 0; i < instant.forces.size(); ++i) {
    const ViewInstant::Force& f = instant.forces[i];
    const Vec3 at = f.body > 0 ? Vec3(im.skeleton.calcStationPosition(f.body, f.point)) : f.point;
    if (i) out += ',';
    out += '[';
    appendVec(out, at, kMetres);
    out += ',';
    appendVec(out, f.force, kForce);
    out += ']';
  }
  out += "]}";
  return out;
}

}  // namespace myospace
