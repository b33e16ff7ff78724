/// @file muscle_path.cpp
/// Muscle path geometry and the analytic muscle Jacobian (see muscle_path.h).
///
/// References:
/// - De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level control of
///   human motion: a methodology and framework for implementation. The Visual Computer
///   21(5):289-302. doi:10.1007/s00371-005-0284-4 (Eq 2, Fig 11).
/// - Catmull E, Rom R (1974) A class of local interpolating splines. In: Computer Aided
///   Geometric Design, Academic Press, pp 317-326 (uniform spline, tension 1/2).
/// Deviations: the paper leaves the spline's end conditions and length quadrature open;
/// we use reflected ghost end points and a fixed composite Gauss-Legendre rule.

#include "skeleton/muscle_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "common/error.h"

namespace myospace {
namespace {

// 16-point Gauss-Legendre rule on [-1, 1]: the non-negative nodes and their weights
// (Abramowitz & Stegun Table 25.4); the rule is symmetric.
constexpr int kGaussHalf = 8;
constexpr double kGaussNodes[kGaussHalf] = {
    0.0950125098376374402, 0.2816035507792589132, 0.4580167776572273863,
    0.6178762444026437484, 0.7554044083550030339, 0.8656312023878317439,
    0.9445750230732325761, 0.9894009349916499326};
constexpr double kGaussWeights[kGaussHalf] = {
    0.1894506104550684963, 0.1826034150449235889, 0.1691565193950025382,
    0.1495959888165767321, 0.1246289712555338721, 0.0951585116824927848,
    0.0622535239386478929, 0.0271524594117540949};
static_assert(kCatmullRomNodesPerPanel == 2 * kGaussHalf, "rule table is the 16-point rule");

// Catmull-Rom segment from its four control points: C'(t) = a + b t + c t^2.
struct SegmentTangent {
  Vec3 a, b, c;
};

SegmentTangent tangentCoefficients(const Vec3& q0, const Vec3& q1, const Vec3& q2, const Vec3& q3) {
  return {0.5 * (q2 - q0), 2.0 * q0 - 5.0 * q1 + 4.0 * q2 - q3,
          1.5 * (-q0 + 3.0 * q1 - 3.0 * q2 + q3)};
}

// Control points of segment k with reflected ghost ends (Q_{-1} = 2P_0 - P_1,
// Q_n = 2P_{n-1} - P_{n-2}).
void segmentControlPoints(const Vec3* p, int n, int k, Vec3& q0, Vec3& q1, Vec3& q2, Vec3& q3) {
  q1 = p[k];
  q2 = p[k + 1];
  q0 = k == 0 ? Vec3(2.0 * p[0] - p[1]) : p[k - 1];
  q3 = k + 2 < n ? p[k + 2] : Vec3(2.0 * p[n - 1] - p[n - 2]);
}

// The composite rule on [0, 1]: nodes t_q and weights w_q, built at compile time.
constexpr int kRuleSize = kCatmullRomPanels * kCatmullRomNodesPerPanel;
struct QuadratureRule {
  double t[kRuleSize];
  double w[kRuleSize];
};

constexpr QuadratureRule makeRule() {
  QuadratureRule rule{};
  const double panel_width = 1.0 / kCatmullRomPanels;
  for (int panel = 0; panel < kCatmullRomPanels; ++panel) {
    const double mid = (panel + 0.5) * panel_width;
    for (int node = 0; node < kCatmullRomNodesPerPanel; ++node) {
      const bool lower = node < kGaussHalf;
      const int h = lower ? kGaussHalf - 1 - node : node - kGaussHalf;
      const double x = lower ? -kGaussNodes[h] : kGaussNodes[h];
      rule.t[panel * kCatmullRomNodesPerPanel + node] = mid + 0.5 * panel_width * x;
      rule.w[panel * kCatmullRomNodesPerPanel + node] = 0.5 * panel_width * kGaussWeights[h];
    }
  }
  return rule;
}
constexpr QuadratureRule kRule = makeRule();

// Sum of (w / |C'|) t^m over the quadrature nodes, m = 0..4, and the length.
struct SegmentSums {
  double length = 0;
  double s[5] = {0, 0, 0, 0, 0};
};

SegmentSums integrateSegment(const SegmentTangent& tan) {
  const double ax = tan.a.x(), ay = tan.a.y(), az = tan.a.z();
  const double bx = tan.b.x(), by = tan.b.y(), bz = tan.b.z();
  const double cx = tan.c.x(), cy = tan.c.y(), cz = tan.c.z();
  double length = 0, s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (int q = 0; q < kRuleSize; ++q) {
    const double t = kRule.t[q], w = kRule.w[q];
    // C'(t) = a + t (b + t c), evaluated per component (no cancellation of squares)
    const double vx = ax + t * (bx + t * cx);
    const double vy = ay + t * (by + t * cy);
    const double vz = az + t * (bz + t * cz);
    const double speed = std::sqrt(vx * vx + vy * vy + vz * vz);
    length += w * speed;
    // a node exactly at a cusp (C' = 0) has no direction: it contributes no gradient
    const double f = speed > 0 ? w / speed : 0.0;
    const double t2 = t * t;
    s0 += f;
    s1 += f * t;
    s2 += f * t2;
    s3 += f * t2 * t;
    s4 += f * t2 * t2;
  }
  SegmentSums out;
  out.length = length;
  out.s[0] = s0;
  out.s[1] = s1;
  out.s[2] = s2;
  out.s[3] = s3;
  out.s[4] = s4;
  return out;
}

}  // namespace

double calcCatmullRomLength(const Vec3* points, int count, Vec3* gradient) {
  MYO_DEMAND(count >= 2, "a path needs at least two points");
  for (int j = 0; j < count; ++j) gradient[j].setZero();
  double length = 0;
  for (int k = 0; k + 1 < count; ++k) {
    Vec3 q0, q1, q2, q3;
    segmentControlPoints(points, count, k, q0, q1, q2, q3);
    const SegmentTangent tan = tangentCoefficients(q0, q1, q2, q3);
    const SegmentSums sums = integrateSegment(tan);
    length += sums.length;
    // dl/da = sum w C'/|C'|, dl/db = sum w t C'/|C'|, dl/dc = sum w t^2 C'/|C'|
    const double* s = sums.s;
    const Vec3 dl_da = s[0] * tan.a + s[1] * tan.b + s[2] * tan.c;
    const Vec3 dl_db = s[1] * tan.a + s[2] * tan.b + s[3] * tan.c;
    const Vec3 dl_dc = s[2] * tan.a + s[3] * tan.b + s[4] * tan.c;
    // chain rule through a, b, c to the control points
    const Vec3 dq0 = -0.5 * dl_da + 2.0 * dl_db - 1.5 * dl_dc;
    const Vec3 dq1 = -5.0 * dl_db + 4.5 * dl_dc;
    const Vec3 dq2 = 0.5 * dl_da + 4.0 * dl_db - 4.5 * dl_dc;
    const Vec3 dq3 = -dl_db + 1.5 * dl_dc;
    gradient[k] += dq1;
    gradient[k + 1] += dq2;
    // ghost points are reflections of the end points
    if (k == 0) {
      gradient[0] += 2.0 * dq0;
      gradient[1] -= dq0;
    } else {
      gradient[k - 1] += dq0;
    }
    if (k + 2 < count) {
      gradient[k + 2] += dq3;
    } else {
      gradient[count - 1] += 2.0 * dq3;
      gradient[count - 2] -= dq3;
    }
  }
  return length;
}

double calcCatmullRomLength(const std::vector<Vec3>& points, std::vector<Vec3>& gradient) {
  MYO_DEMAND(gradient.size() == points.size(), "gradient must be sized like points");
  return calcCatmullRomLength(points.data(), static_cast<int>(points.size()), gradient.data());
}

Vec3 calcCatmullRomPoint(const Vec3* points, int count, int segment, double t) {
  MYO_DEMAND(count >= 2 && segment >= 0 && segment + 1 < count, "segment out of range");
  Vec3 q0, q1, q2, q3;
  segmentControlPoints(points, count, segment, q0, q1, q2, q3);
  return 0.5 * (2.0 * q1 + t * ((q2 - q0) + t * ((2.0 * q0 - 5.0 * q1 + 4.0 * q2 - q3) +
                                                 t * (-q0 + 3.0 * q1 - 3.0 * q2 + q3))));
}

double calcPolylineLength(const Vec3* points, int count, Vec3* gradient) {
  MYO_DEMAND(count >= 2, "a path needs at least two points");
  for (int j = 0; j < count; ++j) gradient[j].setZero();
  double length = 0;
  for (int k = 0; k + 1 < count; ++k) {
    const Vec3 d = points[k + 1] - points[k];
    const double segment = d.norm();
    length += segment;
    if (segment < kCoincidentPointDistance) continue;
    const Vec3 e = d / segment;
    gradient[k] -= e;
    gradient[k + 1] += e;
  }
  return length;
}

// ---------------------------------------------------------------------------------------

namespace {
std::vector<const MusclePath*> musclePathsOf(const Model& model) {
  std::vector<const MusclePath*> paths;
  for (const Muscle& m : model.muscles()) paths.push_back(&m.path);
  return paths;
}
}  // namespace

MusclePaths::MusclePaths(const Skeleton& skeleton) : MusclePaths(skeleton, musclePathsOf(skeleton.model())) {}

MusclePaths::MusclePaths(const Skeleton& skeleton, std::vector<const MusclePath*> paths)
    : m_skeleton(&skeleton), m_nu(skeleton.nu()), m_path_defs(std::move(paths)) {
  const int num_bodies = static_cast<int>(skeleton.model().bodies().size()) + 1;
  buildTree();
  std::vector<char> body_used(num_bodies, 0), column_needed(m_nu, 0);
  m_muscles.resize(m_path_defs.size());
  int offset = 0, node_offset = 0, wrap_offset = 0;
  for (int i = 0; i < numMuscles(); ++i) {
    const MusclePath& path = *m_path_defs[i];
    m_muscles[i].offset = offset;
    offset += static_cast<int>(path.points.size());
    buildMuscle(i, body_used, column_needed);
    if (path.wraps.empty()) continue;
    m_muscles[i].node_offset = node_offset;
    m_muscles[i].wrap_offset = wrap_offset;
    node_offset += static_cast<int>(path.points.size() + 2 * path.wraps.size());
    wrap_offset += static_cast<int>(path.wraps.size());
  }
  buildProbes(body_used, column_needed);
  // per muscle: the probes that provide some column its bodies move with
  std::vector<int> column_probe(m_nu, -1);
  for (size_t p = 0; p < m_probe_bodies.size(); ++p)
    for (int c : m_probe_columns[p]) column_probe[c] = static_cast<int>(p);
  for (MuscleDef& def : m_muscles) {
    for (const std::vector<int>& columns : def.body_columns)
      for (int c : columns) def.probes.push_back(column_probe[c]);
    std::sort(def.probes.begin(), def.probes.end());
    def.probes.erase(std::unique(def.probes.begin(), def.probes.end()), def.probes.end());
  }
  m_body_stamp.assign(num_bodies, 0);
  m_probe_stamp.assign(m_probe_bodies.size(), 0);
  allocateWorkspace(offset);
  m_nodes.assign(node_offset, Vec3::Zero());
  m_node_gradients.assign(node_offset, Vec3::Zero());
  m_node_refs.assign(node_offset, 0);
  m_num_nodes.assign(m_muscles.size(), 0);
  m_wrap_geometry.assign(wrap_offset, WrapGeometry{});
  m_tangent_points.assign(2 * static_cast<size_t>(wrap_offset), Vec3::Zero());
  m_wrap_order.assign(wrap_offset, 0);
  m_wrap_results.assign(wrap_offset, WrapStatus::NoWrap);
  m_wrap_cache.assign(static_cast<size_t>(wrap_offset) * kWrapCacheEntries, WrapCacheEntry{});
  m_wrap_cache_next.assign(wrap_offset, 0);
}

const WrapGeometry& MusclePaths::cachedWrap(int wrap_index, const WrapDef& wrap, const Vec3& p1, const Vec3& p2) {
  WrapCacheEntry* entries = &m_wrap_cache[static_cast<size_t>(wrap_index) * kWrapCacheEntries];
  for (int k = 0; k < kWrapCacheEntries; ++k)
    if (entries[k].p1 == p1 && entries[k].p2 == p2) return entries[k].geometry;  // NaN never equal
  int& next = m_wrap_cache_next[wrap_index];
  WrapCacheEntry& entry = entries[next];
  next = (next + 1) % kWrapCacheEntries;
  entry.geometry = calcWrap(p1, p2, wrap.surface);
  entry.p1 = p1;
  entry.p2 = p2;
  return entry.geometry;
}

WrapSurface makeWrapSurface(const WrapObject& object, const PathWrap& wrap) {
  WrapSurface surface;
  switch (object.kind) {
    case WrapKind::Cylinder: surface.kind = WrapSurface::Kind::Cylinder; break;
    case WrapKind::Sphere: surface.kind = WrapSurface::Kind::Sphere; break;
    case WrapKind::Ellipsoid: surface.kind = WrapSurface::Kind::Ellipsoid; break;
    case WrapKind::Torus: surface.kind = WrapSurface::Kind::Torus; break;
  }
  surface.dimensions = object.dimensions;
  // quadrant words of the native format: all, +x, -x, +y, -y, +z, -z
  const std::string& q = object.quadrant;
  if (q.size() == 2 && (q[0] == '+' || q[0] == '-') && q[1] >= 'x' && q[1] <= 'z') {
    surface.quadrant_axis = q[1] - 'x';
    surface.quadrant_sign = q[0] == '+' ? 1 : -1;
  }
  surface.method = wrap.method == "midpoint" ? WrapMethod::Midpoint
                   : wrap.method == "axial"  ? WrapMethod::Axial
                                             : WrapMethod::Hybrid;
  return surface;
}

bool MusclePaths::isOnChain(int ancestor, int body) const {
  for (int b = body; b >= 0; b = m_parent_body[b])
    if (b == ancestor) return true;
  return false;
}

void MusclePaths::buildTree() {
  // each body's parent and the u columns of the joint that moves it
  const Model& model = m_skeleton->model();
  const int num_bodies = static_cast<int>(model.bodies().size()) + 1;
  m_parent_body.assign(num_bodies, -1);
  m_body_own_columns.assign(num_bodies, {});
  m_body_own_coordinates.assign(num_bodies, {});
  for (int b = 1; b < num_bodies; ++b) {
    const int j = model.findJointOfBody(model.bodies()[b - 1].name);
    MYO_DEMAND(j >= 0, "a validated model moves every body by a joint");
    const Joint& joint = model.joints()[j];
    m_parent_body[b] = model.findBodyIndex(joint.parent_body);
    for (const Coordinate& c : joint.coordinates) {
      const int coordinate = model.findCoordinateIndex(c.name);
      m_body_own_coordinates[b].push_back(coordinate);
      const int u = m_skeleton->coordinateUIndex(coordinate);
      if (u >= 0) m_body_own_columns[b].push_back(u);
    }
  }
}

void MusclePaths::buildMuscle(int i, std::vector<char>& body_used, std::vector<char>& column_needed) {
  const Model& model = m_skeleton->model();
  const MusclePath& muscle_path = *m_path_defs[i];
  MuscleDef& def = m_muscles[i];
  def.interpolation = muscle_path.interpolation;
  // Model validation accepts only scalar coordinates for via and moving points
  auto scalarCoordinate = [&](const std::string& name) {
    const int c = model.findCoordinateIndex(name);
    MYO_DEMAND(c >= 0 && m_skeleton->coordinateQIndex(c) >= 0,
               "a validated model's path points depend on scalar coordinates");
    def.crossed_coordinates.push_back(c);
    return c;
  };

  // point definitions and the distinct bodies they lie on
  for (size_t k = 0; k < muscle_path.points.size(); ++k) {
    const PathPoint& p = muscle_path.points[k];
    PointDef pd;
    pd.model_index = static_cast<int>(k);
    pd.body = model.findBodyIndex(p.body);
    MYO_DEMAND(pd.body >= 0, "a validated model resolves path point bodies");
    pd.kind = p.kind;
    pd.location = p.location;
    if (p.kind == PathPointKind::Via) {
      pd.via_coordinate = scalarCoordinate(p.coordinate);
      pd.range_min = p.range_min;
      pd.range_max = p.range_max;
    }
    for (int a = 0; a < 3 && p.kind == PathPointKind::Moving; ++a) {
      if (p.moving_coordinate[a].empty()) continue;
      pd.moving_coordinate[a] = scalarCoordinate(p.moving_coordinate[a]);
      pd.moving_u[a] = m_skeleton->coordinateUIndex(pd.moving_coordinate[a]);
      pd.moving_function[a] = p.moving_function[a];
      def.columns.push_back(pd.moving_u[a]);
    }
    auto it = std::find(def.bodies.begin(), def.bodies.end(), pd.body);
    pd.body_slot = static_cast<int>(it - def.bodies.begin());
    if (it == def.bodies.end()) def.bodies.push_back(pd.body);
    body_used[pd.body] = 1;
    def.points.push_back(std::move(pd));
  }

  // wraps: each surface's body joins the path's bodies (its tangent points lie on it)
  const int num_points = static_cast<int>(muscle_path.points.size());
  for (const PathWrap& w : muscle_path.wraps) {
    const auto& objects = model.data().wrap_objects;
    const auto object = std::find_if(objects.begin(), objects.end(),
                                     [&](const WrapObject& o) { return o.name == w.wrap_object; });
    MYO_DEMAND(object != objects.end(), "a validated model resolves wrap objects");
    WrapDef wd;
    wd.object = static_cast<int>(object - objects.begin());
    wd.surface = makeWrapSurface(*object, w);
    wd.surface.refine_tangents = muscle_path.wraps.size() > 1;  // OpenSim's !singleWrap
    wd.active = object->active;
    wd.body = model.findBodyIndex(object->body);
    MYO_DEMAND(wd.body >= 0, "a validated model resolves wrap object bodies");
    const Vec3& o = object->frame.orientation;  // body-fixed X-Y-Z
    wd.R_BS = (Eigen::AngleAxisd(o[0], Vec3::UnitX()) * Eigen::AngleAxisd(o[1], Vec3::UnitY()) *
               Eigen::AngleAxisd(o[2], Vec3::UnitZ()))
                  .toRotationMatrix();
    wd.p_BS = object->frame.position;
    // OpenSim's range: 1-based, inclusive; below 1 means the path's first or last point
    wd.range_begin = w.range_begin < 1 ? 0 : w.range_begin - 1;
    wd.range_end = w.range_end < 1 ? num_points - 1 : w.range_end - 1;
    auto it = std::find(def.bodies.begin(), def.bodies.end(), wd.body);
    wd.body_slot = static_cast<int>(it - def.bodies.begin());
    if (it == def.bodies.end()) def.bodies.push_back(wd.body);
    body_used[wd.body] = 1;
    def.wraps.push_back(wd);
  }

  // crossed joints: on the chain of some, but not all, of the path's bodies; each body
  // gets the u columns of the crossed joints on its chain
  const int num_bodies = static_cast<int>(m_parent_body.size());
  std::vector<char> crossed(num_bodies, 0);
  for (int x = 1; x < num_bodies; ++x) {
    size_t count = 0;
    for (int b : def.bodies) count += isOnChain(x, b) ? 1 : 0;
    crossed[x] = count > 0 && count < def.bodies.size();
    if (crossed[x])
      for (int c : m_body_own_coordinates[x]) def.crossed_coordinates.push_back(c);
  }
  def.body_columns.assign(def.bodies.size(), {});
  for (size_t s = 0; s < def.bodies.size(); ++s) {
    for (int x = def.bodies[s]; x > 0; x = m_parent_body[x]) {
      if (!crossed[x]) continue;
      for (int u : m_body_own_columns[x]) {
        def.body_columns[s].push_back(u);
        def.columns.push_back(u);
        column_needed[u] = 1;
      }
    }
  }
  auto sortUnique = [](std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  sortUnique(def.columns);
  sortUnique(def.crossed_coordinates);
}

void MusclePaths::buildProbes(const std::vector<char>& body_used, const std::vector<char>& column_needed) {
  // probe bodies: used bodies that are not ancestors of another used body; each needed
  // column is taken from the first probe whose chain contains it
  const int num_bodies = static_cast<int>(m_parent_body.size());
  std::vector<char> column_assigned(m_nu, 0);
  for (int b = 1; b < num_bodies; ++b) {
    if (!body_used[b]) continue;
    bool is_ancestor = false;
    for (int d = 1; d < num_bodies && !is_ancestor; ++d)
      if (d != b && body_used[d] && isOnChain(b, d)) is_ancestor = true;
    if (is_ancestor) continue;
    std::vector<int> columns;
    for (int x = b; x > 0; x = m_parent_body[x]) {
      for (int u : m_body_own_columns[x]) {
        if (!column_needed[u] || column_assigned[u]) continue;
        columns.push_back(u);
        column_assigned[u] = 1;
      }
    }
    if (columns.empty()) continue;  // a probe that provides nothing is not queried
    m_probe_bodies.push_back(b);
    m_probe_columns.push_back(std::move(columns));
  }
  for (int u = 0; u < m_nu; ++u)
    MYO_DEMAND(!column_needed[u] || column_assigned[u], "every needed column has a probe");
  for (int b = 0; b < num_bodies; ++b)
    if (body_used[b]) m_used_bodies.push_back(b);
}

void MusclePaths::allocateWorkspace(int num_points) {
  size_t max_bodies = 0;
  for (const MuscleDef& def : m_muscles) max_bodies = std::max(max_bodies, def.bodies.size());
  m_poses.assign(m_parent_body.size(), BodyPose{});
  m_angular_columns = MatrixX::Zero(3, m_nu);
  m_linear_columns = MatrixX::Zero(3, m_nu);
  m_jacobian_scratch_angular = MatrixX::Zero(3, m_nu);
  m_jacobian_scratch_linear = MatrixX::Zero(3, m_nu);
  m_points.assign(num_points, Vec3::Zero());
  m_gradients.assign(num_points, Vec3::Zero());
  m_active_defs.assign(num_points, 0);
  m_moving_terms.assign(3 * static_cast<size_t>(num_points), Vec3::Zero());
  m_num_active.assign(m_muscles.size(), 0);
  m_body_moments.assign(max_bodies, Vec3::Zero());
  m_body_forces.assign(max_bodies, Vec3::Zero());
  m_lengths = VectorX::Zero(numMuscles());
  m_speeds = VectorX::Zero(numMuscles());
  m_jacobian = MatrixX::Zero(numMuscles(), m_nu);
}

void MusclePaths::updateSpatialColumns(size_t p) {
  // for each u_c: angular velocity w_c of the subtree it moves, and the velocity v_c of
  // that subtree's point at the ground origin (v(O_D) = v_c + w_c x p_GD)
  const int body = m_probe_bodies[p];
  m_skeleton->calcBodyAngularJacobian(body, m_jacobian_scratch_angular);
  m_skeleton->calcStationJacobian(body, Vec3::Zero(), m_jacobian_scratch_linear);
  const Vec3& origin = m_poses[body].p_GB;
  for (int c : m_probe_columns[p]) {
    const Vec3 w = m_jacobian_scratch_angular.col(c);
    const Vec3 v_origin = m_jacobian_scratch_linear.col(c);
    m_angular_columns.col(c) = w;
    m_linear_columns.col(c) = v_origin - w.cross(origin);
  }
}

void MusclePaths::updatePositions() {
  for (int b : m_used_bodies) m_poses[b] = m_skeleton->bodyPose(b);
  for (size_t p = 0; p < m_probe_bodies.size(); ++p) updateSpatialColumns(p);
  for (int i = 0; i < numMuscles(); ++i) updateMuscle(i);
}

void MusclePaths::updatePositions(const std::vector<int>& muscles) {
  // only the poses and probes the listed muscles use (each once: a stamp per state marks
  // what is already fresh); what updateMuscle reads is then exactly what a full update
  // would have given it
  if (++m_stamp == 0) {  // wrapped round: no entry may look fresh
    std::fill(m_body_stamp.begin(), m_body_stamp.end(), 0u);
    std::fill(m_probe_stamp.begin(), m_probe_stamp.end(), 0u);
    m_stamp = 1;
  }
  for (int i : muscles) {
    MYO_DEMAND(i >= 0 && i < numMuscles(), "MusclePaths::updatePositions: muscle index out of range");
    for (int b : m_muscles[i].bodies) {
      if (m_body_stamp[b] == m_stamp) continue;
      m_body_stamp[b] = m_stamp;
      m_poses[b] = m_skeleton->bodyPose(b);
    }
  }
  for (int i : muscles) {
    for (int p : m_muscles[i].probes) {
      if (m_probe_stamp[p] == m_stamp) continue;
      m_probe_stamp[p] = m_stamp;
      const int body = m_probe_bodies[p];  // its origin is needed too
      if (m_body_stamp[body] != m_stamp) {
        m_body_stamp[body] = m_stamp;
        m_poses[body] = m_skeleton->bodyPose(body);
      }
      updateSpatialColumns(static_cast<size_t>(p));
    }
  }
  for (int i : muscles) updateMuscle(i);
}

void MusclePaths::updateMuscle(int i) {
  const int n = collectActivePoints(i);
  if (m_muscles[i].wraps.empty())
    updateStraightMuscle(i, n);
  else
    updateWrappedMuscle(i, n);
}

// Step (1): the active points in ground; moving points also give R_GB e_axis f'(q_c).
int MusclePaths::collectActivePoints(int i) {
  const MuscleDef& def = m_muscles[i];
  const int base = def.offset;
  int n = 0;
  for (size_t k = 0; k < def.points.size(); ++k) {
    const PointDef& pd = def.points[k];
    if (pd.kind == PathPointKind::Via) {
      const double q = m_skeleton->coordinateValue(pd.via_coordinate);
      if (q < pd.range_min || q > pd.range_max) continue;
    }
    const BodyPose& pose = m_poses[pd.body];
    Vec3 local = pd.location;
    if (pd.kind == PathPointKind::Moving) {
      for (int a = 0; a < 3; ++a) {
        if (pd.moving_coordinate[a] < 0) continue;
        const FunctionValue f =
            pd.moving_function[a].calcDerivatives(m_skeleton->coordinateValue(pd.moving_coordinate[a]));
        local[a] = f.value;
        m_moving_terms[3 * static_cast<size_t>(base + n) + a] = pose.R_GB.col(a) * f.d1;
      }
    }
    m_points[base + n] = pose.R_GB * local + pose.p_GB;
    m_active_defs[base + n] = static_cast<int>(k);
    ++n;
  }
  m_num_active[i] = n;
  MYO_DEMAND(n >= 2, "a validated path has two always-active ends");
  return n;
}

void MusclePaths::updateStraightMuscle(int i, int n) {
  const MuscleDef& def = m_muscles[i];
  const Vec3* points = &m_points[def.offset];
  Vec3* gradient = &m_gradients[def.offset];
  m_lengths[i] = def.interpolation == PathInterpolation::CatmullRom
                     ? calcCatmullRomLength(points, n, gradient)
                     : calcPolylineLength(points, n, gradient);
  // active point k is node k
  accumulateJacobianRow(i, points, gradient, nullptr, n);
}

void MusclePaths::updateWrappedMuscle(int i, int n) {
  const int count = applyWraps(i, n);
  m_num_nodes[i] = count;
  m_lengths[i] = nodeLengthAndGradients(i, count);
  const MuscleDef& def = m_muscles[i];
  accumulateJacobianRow(i, &m_nodes[def.node_offset], &m_node_gradients[def.node_offset],
                        &m_node_refs[def.node_offset], count);
}

Vec3 MusclePaths::surfacePoint(const WrapDef& wrap, const Vec3& p_G) const {
  // p_S = R_BS^T (R_GB^T (p_G - p_GB) - p_BS)
  const BodyPose& pose = m_poses[wrap.body];
  return wrap.R_BS.transpose() * (pose.R_GB.transpose() * (p_G - pose.p_GB) - wrap.p_BS);
}

Vec3 MusclePaths::groundPoint(const WrapDef& wrap, const Vec3& p_S) const {
  const BodyPose& pose = m_poses[wrap.body];
  return pose.R_GB * (wrap.R_BS * p_S + wrap.p_BS) + pose.p_GB;
}

void MusclePaths::removeWrapNodes(int i, int w, int& count) {
  int* refs = &m_node_refs[m_muscles[i].node_offset];
  Vec3* nodes = &m_nodes[m_muscles[i].node_offset];
  const int first = -1 - 2 * w;
  for (int j = 0; j < count; ++j) {
    if (refs[j] != first) continue;
    for (int k = j; k + 2 < count; ++k) {
      refs[k] = refs[k + 2];
      nodes[k] = nodes[k + 2];
    }
    count -= 2;
    return;
  }
}

// Step (2): OpenSim 4.6's wrap loop (GeometryPath::applyWrapObjects semantics, see the
// header): returns the node count of the wrapped path.
int MusclePaths::applyWraps(int i, int n) {
  const MuscleDef& def = m_muscles[i];
  const int num_wraps = static_cast<int>(def.wraps.size());
  int* refs = &m_node_refs[def.node_offset];
  Vec3* nodes = &m_nodes[def.node_offset];
  int* order = &m_wrap_order[def.wrap_offset];
  WrapStatus* result = &m_wrap_results[def.wrap_offset];
  WrapGeometry* geometry = &m_wrap_geometry[def.wrap_offset];
  Vec3* tangents = &m_tangent_points[2 * static_cast<size_t>(def.wrap_offset)];
  const int* active_defs = &m_active_defs[def.offset];
  for (int k = 0; k < n; ++k) {
    refs[k] = k;
    nodes[k] = m_points[def.offset + k];
  }
  int count = n;
  for (int w = 0; w < num_wraps; ++w) {
    order[w] = w;
    geometry[w] = WrapGeometry{};
  }
  auto isTangent = [](int ref) { return ref < 0; };
  auto wrapOf = [](int ref) { return (-1 - ref) / 2; };

  const int iterations = num_wraps < 2 ? 1 : kWrapLoopMaxIterations;
  double last_length = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < iterations; ++pass) {
    for (int slot = 0; slot < num_wraps; ++slot) {
      const int w = order[slot];
      const WrapDef& wrap = def.wraps[w];
      result[slot] = WrapStatus::NoWrap;
      removeWrapNodes(i, w, count);
      geometry[w] = WrapGeometry{};
      if (!wrap.active) continue;
      // the first and last active points within the wrap's range, as nodes
      int start = -1, end = -1;
      for (int j = 0; j < count; ++j) {
        if (isTangent(refs[j])) continue;
        const int model_index = def.points[active_defs[refs[j]]].model_index;
        if (model_index < wrap.range_begin || model_index > wrap.range_end) continue;
        if (start < 0) start = j;
        end = j;
      }
      if (start < 0) return count;  // OpenSim stops wrapping the path here
      // the segment to wrap: the first one the surface cuts, else the least lengthening
      int best = -1;
      WrapGeometry best_geometry;
      double min_change = std::numeric_limits<double>::infinity();
      for (int j = start; j < end; ++j) {
        const int a = refs[j], b = refs[j + 1];
        if (isTangent(a) && isTangent(b) && def.wraps[wrapOf(a)].object == def.wraps[wrapOf(b)].object) continue;
        const Vec3 p1 = surfacePoint(wrap, nodes[j]);
        const Vec3 p2 = surfacePoint(wrap, nodes[j + 1]);
        const WrapGeometry g = cachedWrap(def.wrap_offset + w, wrap, p1, p2);
        result[slot] = g.status;
        if (g.status == WrapStatus::MandatoryWrap) {
          best = j;
          best_geometry = g;
          break;
        }
        if (g.status == WrapStatus::Wrapped) {
          const double change = (g.t1 - p1).norm() + g.arc_length + (p2 - g.t2).norm() - (p2 - p1).norm();
          if (change < min_change) {
            min_change = change;
            best = j;
            best_geometry = g;
          }
        }
      }
      if (best < 0) continue;
      geometry[w] = best_geometry;
      // insert t1, t2 after node `best`
      for (int k = count - 1; k > best; --k) {
        refs[k + 2] = refs[k];
        nodes[k + 2] = nodes[k];
      }
      count += 2;
      tangents[2 * w] = groundPoint(wrap, best_geometry.t1);
      tangents[2 * w + 1] = groundPoint(wrap, best_geometry.t2);
      refs[best + 1] = -1 - 2 * w;
      refs[best + 2] = -2 - 2 * w;
      nodes[best + 1] = tangents[2 * w];
      nodes[best + 2] = tangents[2 * w + 1];
    }
    if (iterations == 1) break;
    const double length = nodeLengthAndGradients(i, count);
    if (std::abs(length - last_length) < kWrapLoopLengthTolerance) break;
    last_length = length;
    if (pass == 0 && result[0] == WrapStatus::NoWrap && result[1] == WrapStatus::InsideRadius) {
      // the first wrap missed and the second found a point inside: swap them and retry
      // (the first wrap of the path, not of the order, loses its tangent points)
      order[0] = 1;
      order[1] = 0;
      removeWrapNodes(i, 0, count);
    }
  }
  return count;
}

// Length of the node path (straight segments plus each wrap's arc between its own two
// tangent points) and dl/dnode for the straight segments: the arc is internal to the
// surface's body (virtual power, see the header).
double MusclePaths::nodeLengthAndGradients(int i, int count) {
  const MuscleDef& def = m_muscles[i];
  const int* refs = &m_node_refs[def.node_offset];
  const Vec3* nodes = &m_nodes[def.node_offset];
  Vec3* gradient = &m_node_gradients[def.node_offset];
  const WrapGeometry* geometry = &m_wrap_geometry[def.wrap_offset];
  for (int j = 0; j < count; ++j) gradient[j].setZero();
  double length = 0;
  for (int j = 0; j + 1 < count; ++j) {
    const int a = refs[j], b = refs[j + 1];
    if (a < 0 && b == a - 1 && (-1 - a) % 2 == 0) {  // t1 then t2 of one wrap
      length += geometry[(-1 - a) / 2].arc_length;
      continue;
    }
    const Vec3 d = nodes[j + 1] - nodes[j];
    const double segment = d.norm();
    length += segment;
    if (segment < kCoincidentPointDistance) continue;
    const Vec3 e = d / segment;
    gradient[j] -= e;
    gradient[j + 1] += e;
  }
  return length;
}

// Step (3): L row i from the gradients at the nodes: per body the wrench of the gradient
// "forces" about the ground origin (sum P x g, sum g), then L_ic = w_c . M + v_c . F over
// the crossed columns (Eq 2). `refs` null: node k is active point k.
void MusclePaths::accumulateJacobianRow(int i, const Vec3* nodes, const Vec3* gradients, const int* refs,
                                        int count) {
  const MuscleDef& def = m_muscles[i];
  const int base = def.offset;
  for (int c : def.columns) m_jacobian(i, c) = 0;
  const size_t num_slots = def.bodies.size();
  for (size_t s = 0; s < num_slots; ++s) {
    m_body_moments[s].setZero();
    m_body_forces[s].setZero();
  }
  for (int j = 0; j < count; ++j) {
    const int ref = refs ? refs[j] : j;
    if (ref < 0) {  // a tangent point, fixed on its surface's body
      const int slot = def.wraps[(-1 - ref) / 2].body_slot;
      m_body_moments[slot] += nodes[j].cross(gradients[j]);
      m_body_forces[slot] += gradients[j];
      continue;
    }
    const PointDef& pd = def.points[m_active_defs[base + ref]];
    m_body_moments[pd.body_slot] += nodes[j].cross(gradients[j]);
    m_body_forces[pd.body_slot] += gradients[j];
    if (pd.kind != PathPointKind::Moving) continue;
    // a moving point also moves in its body: g . R_GB f'(q_c) on u_c
    for (int a = 0; a < 3; ++a)
      if (pd.moving_u[a] >= 0)
        m_jacobian(i, pd.moving_u[a]) +=
            gradients[j].dot(m_moving_terms[3 * static_cast<size_t>(base + ref) + a]);
  }
  for (size_t s = 0; s < num_slots; ++s) {
    const Vec3& moment = m_body_moments[s];
    const Vec3& force = m_body_forces[s];
    for (int c : def.body_columns[s])
      m_jacobian(i, c) += m_angular_columns.col(c).dot(moment) + m_linear_columns.col(c).dot(force);
  }
}

void MusclePaths::updateSpeeds() {
  // l_dot = L u over the columns each row can be non-zero in
  const VectorX& u = m_skeleton->u();
  for (int i = 0; i < numMuscles(); ++i) {
    double speed = 0;
    for (int c : m_muscles[i].columns) speed += m_jacobian(i, c) * u[c];
    m_speeds[i] = speed;
  }
}

double MusclePaths::getMomentArm(int muscle, int coordinate) const {
  MYO_DEMAND(muscle >= 0 && muscle < numMuscles(), "muscle index out of range");
  const int u = m_skeleton->coordinateUIndex(coordinate);
  MYO_DEMAND(u >= 0, "coordinate has no u index");
  return -m_jacobian(muscle, u);
}

int MusclePaths::getNumActivePoints(int muscle) const {
  MYO_DEMAND(muscle >= 0 && muscle < numMuscles(), "muscle index out of range");
  return m_num_active[muscle];
}

const Vec3& MusclePaths::getActivePoint(int muscle, int k) const {
  MYO_DEMAND(k >= 0 && k < getNumActivePoints(muscle), "active point index out of range");
  return m_points[m_muscles[muscle].offset + k];
}

int MusclePaths::getActivePointIndex(int muscle, int k) const {
  MYO_DEMAND(k >= 0 && k < getNumActivePoints(muscle), "active point index out of range");
  return m_muscles[muscle].points[m_active_defs[m_muscles[muscle].offset + k]].model_index;
}

bool MusclePaths::hasWraps(int muscle) const {
  MYO_DEMAND(muscle >= 0 && muscle < numMuscles(), "muscle index out of range");
  return !m_muscles[muscle].wraps.empty();
}

int MusclePaths::getNumPathNodes(int muscle) const {
  return hasWraps(muscle) ? m_num_nodes[muscle] : m_num_active[muscle];
}

const Vec3& MusclePaths::getPathNode(int muscle, int k) const {
  MYO_DEMAND(k >= 0 && k < getNumPathNodes(muscle), "path node index out of range");
  return hasWraps(muscle) ? m_nodes[m_muscles[muscle].node_offset + k] : m_points[m_muscles[muscle].offset + k];
}

int MusclePaths::getPathNodeWrap(int muscle, int k) const {
  MYO_DEMAND(k >= 0 && k < getNumPathNodes(muscle), "path node index out of range");
  if (!hasWraps(muscle)) return -1;
  const int ref = m_node_refs[m_muscles[muscle].node_offset + k];
  return ref < 0 ? (-1 - ref) / 2 : -1;
}

const WrapGeometry& MusclePaths::getWrapGeometry(int muscle, int w) const {
  MYO_DEMAND(muscle >= 0 && muscle < numMuscles(), "muscle index out of range");
  MYO_DEMAND(w >= 0 && w < static_cast<int>(m_muscles[muscle].wraps.size()), "wrap index out of range");
  return m_wrap_geometry[m_muscles[muscle].wrap_offset + w];
}

bool MusclePaths::crosses(int muscle, int coordinate) const {
  MYO_DEMAND(muscle >= 0 && muscle < numMuscles(), "muscle index out of range");
  const std::vector<int>& c = m_muscles[muscle].crossed_coordinates;
  return std::binary_search(c.begin(), c.end(), coordinate);
}

std::vector<int> MusclePaths::findMusclesCrossing(int coordinate) const {
  std::vector<int> out;
  for (int i = 0; i < numMuscles(); ++i)
    if (crosses(i, coordinate)) out.push_back(i);
  return out;
}

MomentArmSweep calcMomentArmSweep(Skeleton& skeleton, MusclePaths& paths, int coordinate,
                                  const VectorX& base_q, const std::vector<double>& values) {
  MYO_DEMAND(&paths.skeleton() == &skeleton, "paths must be bound to this skeleton");
  MYO_DEMAND(base_q.size() == skeleton.nq(), "base_q must have nq entries");
  const Model& model = skeleton.model();
  MYO_DEMAND(coordinate >= 0 && coordinate < model.numCoordinates(), "coordinate out of range");
  const int qi = skeleton.coordinateQIndex(coordinate);
  if (qi < 0)
    throw InputError(model.coordinate(coordinate).source,
                     "<coordinate name=\"" + model.coordinateNames()[coordinate] + "\">",
                     "is a ball, ellipsoid or free joint rotation; moment arms need a scalar coordinate");

  MomentArmSweep sweep;
  sweep.coordinate = coordinate;
  sweep.values = values;
  sweep.muscles = paths.findMusclesCrossing(coordinate);
  const int num_values = static_cast<int>(values.size());
  const int num_muscles = static_cast<int>(sweep.muscles.size());
  sweep.lengths = MatrixX::Zero(num_values, num_muscles);
  sweep.moment_arms = MatrixX::Zero(num_values, num_muscles);

  // sweep, then restore the working state
  const VectorX saved_q = skeleton.q();
  const VectorX saved_u = skeleton.u();
  VectorX q = base_q;
  const VectorX zero_u = VectorX::Zero(skeleton.nu());
  for (int v = 0; v < num_values; ++v) {
    q[qi] = values[v];
    skeleton.setState(q, zero_u);
    paths.updatePositions();
    for (int m = 0; m < num_muscles; ++m) {
      sweep.lengths(v, m) = paths.getLengths()[sweep.muscles[m]];
      sweep.moment_arms(v, m) = paths.getMomentArm(sweep.muscles[m], coordinate);
    }
  }
  skeleton.setState(saved_q, saved_u);
  paths.update();
  return sweep;
}

}  // namespace myospace
