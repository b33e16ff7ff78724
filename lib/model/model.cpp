/// @file model.cpp
/// Model validation (everything a user can get wrong in a model file) and lookup tables.

#include "model/model.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <set>
#include <sstream>

#include "model/model_probes.h"
#include "muscle/musculotendon.h"

namespace myospace {
namespace {

// An axis of a custom joint must be a unit vector to this relative accuracy (readers of
// other formats normalise; a typo such as "0 0 2" is caught).
constexpr double kUnitAxisTolerance = 1e-6;
// Rotation (translation) axes that carry coordinates must span their number of
// dimensions: the smallest singular value of the stacked unit axes must exceed this.
constexpr double kAxisIndependenceTolerance = 1e-6;
// Inertia checks allow round-off relative to the trace (values written with 17 digits
// and inertias transformed from other frames stay valid).
constexpr double kInertiaRelativeTolerance = 1e-9;

std::string quote(const std::string& s) { return "\"" + s + "\""; }
std::string num(double v) { return detail::formatNumber(v); }
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string element(const std::string& tag, const std::string& name) {
  return "<" + tag + " name=" + quote(name) + ">";
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& elem, const std::string& message) {
  throw InputError(where, elem, message);
}

void requireFinite(const SourceLocation& w, const std::string& e, const char* field, double v,
                   const char* unit = "") {
  if (!std::isfinite(v))
    fail(w, e, std::string(field) + " = " + num(v) + unit + ": must be finite");
}

void requireFinite(const SourceLocation& w, const std::string& e, const char* field, const Vec3& v) {
  if (!v.allFinite()) fail(w, e, std::string(field) + " = " + quote(vec(v)) + ": must be finite");
}

void requirePositive(const SourceLocation& w, const std::string& e, const char* field, double v,
                     const char* unit) {
  requireFinite(w, e, field, v, unit);
  if (!(v > 0)) fail(w, e, std::string(field) + " = " + num(v) + unit + "; must be > 0");
}

void requireNonNegative(const SourceLocation& w, const std::string& e, const char* field, double v,
                        const char* unit) {
  requireFinite(w, e, field, v, unit);
  if (!(v >= 0)) fail(w, e, std::string(field) + " = " + num(v) + unit + "; must be >= 0");
}

// lo <= v < hi, or lo <= v <= hi when hi_inclusive
void requireInRange(const SourceLocation& w, const std::string& e, const char* field, double v,
                    double lo, double hi, bool hi_inclusive, const char* unit,
                    const std::string& range_text) {
  requireFinite(w, e, field, v, unit);
  const bool ok = v >= lo && (hi_inclusive ? v <= hi : v < hi);
  if (!ok) fail(w, e, std::string(field) + " = " + num(v) + unit + "; must be in " + range_text);
}

// Plausibility ranges (docs/model-format.md): beyond them a value is a typing or unit
// error, and left in it would overflow or stall a run rather than be refused here.
constexpr double kMaxExtent = 1e3;         // m: positions, mass centres, path points
constexpr double kMaxBodyMass = 1e6;       // kg
constexpr double kMaxInertia = 1e6;        // kg m^2
constexpr double kMaxMuscleForce = 1e6;    // N (human muscles reach ~1e4)
constexpr double kMaxMuscleLength = 10;    // m: optimal fibre and tendon slack lengths
constexpr double kMaxContractionVelocity = 1e3;  // optimal fibre lengths/s
constexpr double kMinTimeConstant = 1e-4, kMaxTimeConstant = 10;  // s: activation dynamics

void requireExtent(const SourceLocation& w, const std::string& e, const char* field, const Vec3& v) {
  requireFinite(w, e, field, v);
  if (v.cwiseAbs().maxCoeff() > kMaxExtent)
    fail(w, e, std::string(field) + " = " + quote(vec(v)) + " m: implausible (beyond 1000 m)");
}

void requireAtMost(const SourceLocation& w, const std::string& e, const char* field, double v, double bound,
                   const char* unit) {
  if (v > bound) fail(w, e, std::string(field) + " = " + num(v) + unit + ": implausible (more than " + num(bound) + unit + ")");
}

void checkFunction(const SourceLocation& w, const std::string& e, const std::string& role,
                   const Function& f) {
  for (double c : f.coefficients())
    if (!std::isfinite(c))
      fail(w, e, role + ": <" + functionKindName(f.kind()) + "> coefficient " + num(c) +
                     ": must be finite");
  if (f.kind() == FunctionKind::Polynomial && f.coefficients().empty())
    fail(w, e, role + ": <polynomial> has no coefficients");
  // knot functions were checked when built (Function::piecewiseLinear etc.)
}

void checkFrame(const SourceLocation& w, const std::string& e, const std::string& which,
                const FrameOffset& frame) {
  if (!frame.position.allFinite())
    fail(w, e, which + " position = " + quote(vec(frame.position)) + ": must be finite");
  if (frame.position.cwiseAbs().maxCoeff() > kMaxExtent)
    fail(w, e, which + " position = " + quote(vec(frame.position)) + " m: implausible (beyond 1000 m)");
  if (!frame.orientation.allFinite())
    fail(w, e, which + " orientation = " + quote(vec(frame.orientation)) + ": must be finite");
}

}  // namespace

bool isSimbodyValidInertia(const Vec3& m, const Vec3& p) {
  if (!m.allFinite() || !p.allFinite()) return false;
  if (!(m.minCoeff() >= 0)) return false;
  const double slop = std::max(m.sum(), 1.0) * 1e-14;  // SimTK's getSignificant() scale
  if (!(m[0] + m[1] + slop >= m[2] && m[0] + m[2] + slop >= m[1] && m[1] + m[2] + slop >= m[0])) return false;
  return m[0] + slop >= std::abs(2 * p[2]) && m[1] + slop >= std::abs(2 * p[1]) && m[2] + slop >= std::abs(2 * p[0]);
}

namespace {

void checkBody(const Body& b) {
  const std::string e = element("body", b.name);
  // mass 0 is a massless body (a frame with no inertia, as OpenSim allows); whether the
  // assembled mass matrix stays positive definite is checked by the Skeleton
  requireNonNegative(b.source, e, "mass", b.mass, " kg");
  requireAtMost(b.source, e, "mass", b.mass, kMaxBodyMass, " kg");
  requireExtent(b.source, e, "mass_center", b.mass_center);
  requireFinite(b.source, e, "inertia moments", b.inertia_moments);
  requireAtMost(b.source, e, "largest inertia moment", b.inertia_moments.maxCoeff(), kMaxInertia, " kg m^2");
  requireFinite(b.source, e, "inertia products", b.inertia_products);
  const Vec3& m = b.inertia_moments;
  const Vec3& p = b.inertia_products;
  if (b.mass == 0 && (!m.isZero(0) || !p.isZero(0)))
    fail(b.source, e,
         "mass = 0 kg with inertia moments = " + quote(vec(m)) + ", products = " + quote(vec(p)) +
             " kg m^2: a massless body has no inertia (give it mass > 0 or inertia 0 0 0)");
  // an inertia used as given (an imported .osim body's): Simbody's own test
  // an inertia used as given (an imported .osim body's). One that fails Simbody's own test
  // is allowed only on a joint that holds the body rigid to its parent (checkCarriedInertias)
  if (b.allow_nonphysical_inertia) return;
  for (int i = 0; i < 3; ++i)
    if (m[i] < 0)
      fail(b.source, e, "inertia moments = " + quote(vec(m)) + " kg m^2: moments must be >= 0");
  const double tolerance = kInertiaRelativeTolerance * std::max(m.sum(), 1e-300);
  // triangle inequality on the moments about the given axes
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (m[j] + m[k] < m[i] - tolerance)
      fail(b.source, e,
           "inertia moments = " + quote(vec(m)) +
               " kg m^2 violate the triangle inequality (each moment must be <= the sum of "
               "the other two)");
  }
  // the full matrix (products are its off-diagonal entries) must be a physical inertia:
  // principal moments >= 0 and satisfying the triangle inequality
  Eigen::Matrix3d inertia;
  inertia << m[0], p[0], p[1], p[0], m[1], p[2], p[1], p[2], m[2];
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const bool triangle = principal[0] + principal[1] >= principal[2] - tolerance;
  if (principal[0] < -tolerance || !triangle)
    fail(b.source, e,
         "inertia moments = " + quote(vec(m)) + ", products = " + quote(vec(p)) +
             " kg m^2 are not a physical inertia (principal moments " + quote(vec(principal)) +
             " must be >= 0 and satisfy the triangle inequality; allow_nonphysical_inertia=\"true\" uses it as "
             "given, as OpenSim does)");
}

// expected motion of each coordinate of a built-in joint kind
std::vector<MotionType> expectedMotions(JointKind kind) {
  using M = MotionType;
  switch (kind) {
    case JointKind::Weld: return {};
    case JointKind::Pin: return {M::Rotational};
    case JointKind::Slider: return {M::Translational};
    case JointKind::Universal: return {M::Rotational, M::Rotational};
    case JointKind::Ball: return {M::Rotational, M::Rotational, M::Rotational};
    case JointKind::Planar: return {M::Rotational, M::Translational, M::Translational};
    case JointKind::Free:
      return {M::Rotational, M::Rotational, M::Rotational, M::Translational, M::Translational,
              M::Translational};
    case JointKind::Custom: return {};
    case JointKind::Scapulothoracic:
      return {M::Rotational, M::Rotational, M::Rotational, M::Rotational};
    case JointKind::Ellipsoid: return {M::Rotational, M::Rotational, M::Rotational};
  }
  return {};
}

const char* motionName(MotionType m) {
  switch (m) {
    case MotionType::Rotational: return "rotational";
    case MotionType::Translational: return "translational";
    case MotionType::Coupled: return "coupled";
  }
  return "unknown";
}

// a ball/ellipsoid/free joint's rotational coordinates are a quaternion in Simbody, not scalars
bool isQuaternionCoordinate(const Joint& joint, int index) { return myospace::isQuaternionCoordinate(joint.kind, index); }

void checkCoordinate(const Joint& joint, int index) {
  const Coordinate& c = joint.coordinates[index];
  const std::string e = element("coordinate", c.name);
  const char* unit = c.motion == MotionType::Translational ? " m" : (c.motion == MotionType::Rotational ? " rad" : "");
  requireFinite(c.source, e, "default_value", c.default_value, unit);
  requireFinite(c.source, e, "default_speed", c.default_speed);
  requireFinite(c.source, e, "range min", c.range_min, unit);
  requireFinite(c.source, e, "range max", c.range_max, unit);
  if (c.range_min > c.range_max)
    fail(c.source, e,
         "range = " + quote(num(c.range_min) + " " + num(c.range_max)) +
             ": min must be <= max");
  if (c.clamped && (c.default_value < c.range_min || c.default_value > c.range_max))
    fail(c.source, e,
         "default_value = " + num(c.default_value) + unit + " is outside the range [" +
             num(c.range_min) + ", " + num(c.range_max) + "] of a clamped coordinate");
  const std::vector<MotionType> expected = expectedMotions(joint.kind);
  if (joint.kind != JointKind::Custom && c.motion != expected[index])
    fail(c.source, e,
         std::string("motion = ") + quote(motionName(c.motion)) + ", but coordinate " +
             std::to_string(index + 1) + " of a " + jointKindName(joint.kind) + " joint is " +
             motionName(expected[index]));
  if (isQuaternionCoordinate(joint, index) && c.clamped)
    fail(c.source, e,
         std::string("clamped = true: the rotation of a ") + jointKindName(joint.kind) +
             " joint is a quaternion and cannot be clamped per coordinate");
}

void checkCustomAxes(const Joint& joint, const std::string& e) {
  static const char* kAxisNames[6] = {"rotation1", "rotation2", "rotation3",
                                      "translation1", "translation2", "translation3"};
  std::set<std::string> own;
  for (const Coordinate& c : joint.coordinates) own.insert(c.name);
  std::set<std::string> used;
  for (int a = 0; a < 6; ++a) {
    const SpatialAxis& axis = joint.spatial[a];
    const std::string role = kAxisNames[a];
    if (!axis.axis.allFinite())
      fail(joint.source, e, role + " axis = " + quote(vec(axis.axis)) + ": must be finite");
    if (std::fabs(axis.axis.norm() - 1.0) > kUnitAxisTolerance)
      fail(joint.source, e,
           role + " axis = " + quote(vec(axis.axis)) + " has length " + num(axis.axis.norm()) +
               "; must be a unit vector");
    checkFunction(joint.source, e, role, axis.function);
    if (!axis.coordinate.empty()) {
      if (!own.count(axis.coordinate))
        fail(joint.source, e,
             role + " coordinate = " + quote(axis.coordinate) + " is not a coordinate of this joint");
      used.insert(axis.coordinate);
    }
  }
  for (const Coordinate& c : joint.coordinates)
    if (!used.count(c.name))
      fail(c.source, element("coordinate", c.name),
           "is not used by any spatial axis of custom joint " + quote(joint.name) +
               "; it would have no effect");
  // the axes that move must be independent (rotations among themselves, translations too)
  for (int group = 0; group < 2; ++group) {
    Eigen::Matrix3d stacked = Eigen::Matrix3d::Zero();
    int rows = 0;
    for (int a = 3 * group; a < 3 * group + 3; ++a)
      if (!joint.spatial[a].coordinate.empty()) stacked.row(rows++) = joint.spatial[a].axis.transpose();
    if (rows < 2) continue;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked.topRows(rows));
    if (svd.singularValues()[rows - 1] < kAxisIndependenceTolerance)
      fail(joint.source, e,
           std::string(group == 0 ? "rotation" : "translation") +
               " axes that carry coordinates are linearly dependent; each must add a new direction");
  }
}

// the thoracic ellipsoid and the winging axis of a scapulothoracic joint
void checkScapulothoracic(const Joint& joint, const std::string& e) {
  const ScapulothoracicParameters& p = joint.scapulothoracic;
  const SourceLocation& w = p.source.file.empty() && p.source.line == 0 ? joint.source : p.source;
  requireFinite(w, e, "ellipsoid_radii", p.ellipsoid_radii);
  if (!(p.ellipsoid_radii.minCoeff() > 0))
    fail(w, e, "ellipsoid_radii = " + quote(vec(p.ellipsoid_radii)) + " m; each must be > 0");
  requireFinite(w, e, "winging_axis_origin x", p.winging_axis_origin[0], " m");
  requireFinite(w, e, "winging_axis_origin y", p.winging_axis_origin[1], " m");
  requireFinite(w, e, "winging_axis_direction", p.winging_axis_direction, " rad");
}

// a muscle family's parameter checks report at the muscle's file, line and element
class MuscleParameterReport final : public ParameterReport {
 public:
  MuscleParameterReport(const SourceLocation& where, const std::string& element) : m_where(where), m_element(element) {}
  [[noreturn]] void fail(const std::string& message) const override { myospace::fail(m_where, m_element, message); }

 private:
  const SourceLocation& m_where;
  const std::string& m_element;
};

void checkMuscleParameters(const MuscleParameters& p, const SourceLocation& w, const std::string& e) {
  requirePositive(w, e, "max_isometric_force", p.max_isometric_force, " N");
  requireAtMost(w, e, "max_isometric_force", p.max_isometric_force, kMaxMuscleForce, " N");
  requirePositive(w, e, "optimal_fiber_length", p.optimal_fiber_length, " m");
  requireAtMost(w, e, "optimal_fiber_length", p.optimal_fiber_length, kMaxMuscleLength, " m");
  requireAtMost(w, e, "tendon_slack_length", p.tendon_slack_length, kMaxMuscleLength, " m");
  requireAtMost(w, e, "max_contraction_velocity", p.max_contraction_velocity, kMaxContractionVelocity,
                " optimal fiber lengths/s");
  for (const auto& [name, tau] : {std::pair<const char*, double>{"activation_time_constant", p.activation_time_constant},
                                  {"deactivation_time_constant", p.deactivation_time_constant}})
    if (std::isfinite(tau) && tau > 0 && (tau < kMinTimeConstant || tau > kMaxTimeConstant))
      fail(w, e, std::string(name) + " = " + num(tau) + " s: implausible (outside [1e-4, 10] s)");
  // a stiff tendon may have zero length (no tendon: OpenSim accepts it with
  // ignore_tendon_compliance); an elastic one needs a slack length to strain
  if (p.tendon == TendonModel::Stiff)
    requireInRange(w, e, "tendon_slack_length", p.tendon_slack_length, 0.0, 1e300, true, " m",
                   "[0, inf) for a stiff tendon");
  else
    requirePositive(w, e, "tendon_slack_length", p.tendon_slack_length, " m");
  requireInRange(w, e, "pennation_angle_at_optimal", p.pennation_angle_at_optimal, 0.0, kPi / 2, false,
                 " rad", "[0, pi/2)");
  requirePositive(w, e, "max_contraction_velocity", p.max_contraction_velocity, " optimal fiber lengths/s");
  requirePositive(w, e, "activation_time_constant", p.activation_time_constant, " s");
  requirePositive(w, e, "deactivation_time_constant", p.deactivation_time_constant, " s");
  requireInRange(w, e, "minimum_activation", p.minimum_activation, 0.0, 1.0, false, "", "[0, 1)");
  requirePositive(w, e, "max_pennation_angle", p.max_pennation_angle, " rad");
  if (!(p.max_pennation_angle < kPi / 2))
    fail(w, e, "max_pennation_angle = " + num(p.max_pennation_angle) + " rad; must be < pi/2");
  if (!(p.max_pennation_angle > p.pennation_angle_at_optimal))
    fail(w, e, "max_pennation_angle = " + num(p.max_pennation_angle) +
                   " rad; must be > pennation_angle_at_optimal = " + num(p.pennation_angle_at_optimal) + " rad");
  // the one rule on a_min the muscle numerics rely on (muscle/musculotendon.h)
  const MuscleFamilyDefinition* family = findMuscleFamily(p.family.word());
  if (!family)
    fail(w, e, "family = " + quote(p.family.word()) + " is not a registered muscle family; allowed: " +
                   muscleFamilyWords());
  if (invertsForceVelocity(p) && !(p.minimum_activation >= kMinimumActivationWithoutDamping))
    fail(w, e, "minimum_activation = " + num(p.minimum_activation) + "; an elastic-tendon " + p.family.word() +
                   " muscle" + family->undampedClause(p) + " needs >= " + num(kMinimumActivationWithoutDamping) +
                   ": its fibre velocity inverts the force-velocity curve, which is singular at zero activation" +
                   family->dampingRemedy(p));

  // each family's parameter element (every muscle may carry any; muscle_family.h)
  const MuscleParameterReport report(w, e);
  for (const MuscleFamilyDefinition* f : muscleFamilies()) f->validate(p, report);

}


// Lookup tables a valid model answers from.
struct ModelIndex {
  std::vector<std::string> coordinate_names;
  std::vector<CoordinateRef> coordinate_refs;
  std::map<std::string, int> coordinate_index, body_index, joint_index, muscle_index, station_index,
      joint_of_body;
  std::vector<int> joint_order;
};

// Checks a ModelData section by section and fills the index; throws at the first error.
class Validator {
 public:
  Validator(const ModelData& data, ModelIndex& index) : m_data(data), m_index(index) {}

  void run() {
    requireFinite(m_data.source, element("myospace_model", m_data.name), "gravity", m_data.gravity);
    checkBodies();
    checkJoints();
    checkCarriedInertias();
    checkTopology();
    checkConstraints();
    checkStations();
    checkWrapObjects();
    checkMuscles();
    validateForceElements(m_data);  // force_elements.cpp
  }

 private:
  bool bodyExists(const std::string& name) const { return m_index.body_index.count(name) > 0; }

  // names unique, physical mass properties
  void checkBodies() {
    m_index.body_index["ground"] = 0;
    for (size_t i = 0; i < m_data.bodies.size(); ++i) {
      const Body& b = m_data.bodies[i];
      if (b.name.empty()) fail(b.source, "<body>", "name is empty");
      if (b.name == "ground")
        fail(b.source, element("body", b.name), "\"ground\" is implicit and cannot be defined");
      if (!m_index.body_index.emplace(b.name, static_cast<int>(i) + 1).second)
        fail(b.source, element("body", b.name), "a body with this name is already defined");
      checkBody(b);
    }
  }

  // A body with allow_nonphysical_inertia whose inertia fails Simbody's test (which Simbody
  // cannot represent) must be held rigid to its parent, by a weld or with every coordinate of
  // its joint locked: the Skeleton then carries the part Simbody refuses on the parent, which
  // changes nothing in the motion (docs/model-format.md).
  void checkCarriedInertias() {
    for (const Body& b : m_data.bodies) {
      if (!b.allow_nonphysical_inertia || isSimbodyValidInertia(b.inertia_moments, b.inertia_products)) continue;
      const Joint* joint = nullptr;
      for (const Joint& j : m_data.joints)
        if (j.child_body == b.name) joint = &j;
      bool rigid = joint != nullptr;
      if (joint)
        for (const Coordinate& c : joint->coordinates) rigid = rigid && c.locked;
      if (!rigid)
        fail(b.source, element("body", b.name),
             "inertia moments = " + quote(vec(b.inertia_moments)) + ", products = " + quote(vec(b.inertia_products)) +
                 " kg m^2 fail Simbody's inertia test (moments >= 0 satisfying the triangle inequality, |2 Iyz| <= "
                 "Ixx, |2 Ixz| <= Iyy, |2 Ixy| <= Izz) even with allow_nonphysical_inertia; such an inertia is "
                 "allowed only on a body held rigid to its parent (a weld, or every coordinate of its joint " +
                 (joint ? quote(joint->name) + " " : std::string()) + "locked)");
    }
  }

  // names, bodies, coordinates
  void checkJoints() {
    for (size_t ji = 0; ji < m_data.joints.size(); ++ji) {
      const Joint& j = m_data.joints[ji];
      const std::string e = element("joint", j.name);
      if (j.name.empty()) fail(j.source, "<joint>", "name is empty");
      if (!m_index.joint_index.emplace(j.name, static_cast<int>(ji)).second)
        fail(j.source, e, "a joint with this name is already defined");
      if (!bodyExists(j.parent_body))
        fail(j.source, e, "parent_body = " + quote(j.parent_body) + " is not a body");
      if (!bodyExists(j.child_body))
        fail(j.source, e, "child_body = " + quote(j.child_body) + " is not a body");
      if (j.child_body == "ground")
        fail(j.source, e, "child_body = \"ground\": ground is fixed and cannot be moved by a joint");
      if (j.parent_body == j.child_body)
        fail(j.source, e, "parent_body = child_body = " + quote(j.child_body) + ": a body cannot be jointed to itself");
      checkFrame(j.source, e, "frame_in_parent", j.frame_in_parent);
      checkFrame(j.source, e, "frame_in_child", j.frame_in_child);
      const int count = static_cast<int>(j.coordinates.size());
      const int expected = jointKindCoordinateCount(j.kind);
      if (expected >= 0 && count != expected)
        fail(j.source, e,
             std::string("a ") + jointKindName(j.kind) + " joint has " + std::to_string(expected) +
                 " coordinate(s), but " + std::to_string(count) + " are given");
      if (j.kind == JointKind::Custom && (count < 1 || count > 6))
        fail(j.source, e, "a custom joint has 1 to 6 coordinates, but " + std::to_string(count) + " are given");
      for (int ci = 0; ci < count; ++ci) {
        const Coordinate& c = j.coordinates[ci];
        if (c.name.empty()) fail(c.source, "<coordinate>", "name is empty (in joint " + quote(j.name) + ")");
        if (!m_coordinate_by_name.emplace(c.name, &c).second)
          fail(c.source, element("coordinate", c.name), "a coordinate with this name is already defined");
        m_coordinate_owner[c.name] = {&j, ci};
        checkCoordinate(j, ci);
        m_index.coordinate_index[c.name] = static_cast<int>(m_index.coordinate_names.size());
        m_index.coordinate_names.push_back(c.name);
        m_index.coordinate_refs.push_back({static_cast<int>(ji), ci});
      }
      if (myospace::isQuaternionCoordinate(j.kind, 0)) {
        const bool first = j.coordinates[0].locked;
        for (int ci = 1; ci < 3; ++ci)
          if (j.coordinates[ci].locked != first)
            fail(j.coordinates[ci].source, element("coordinate", j.coordinates[ci].name),
                 std::string("locked = ") + (j.coordinates[ci].locked ? "true" : "false") +
                     ", but the joint's first rotational coordinate has locked = " +
                     (first ? "true" : "false") + ": a " + jointKindName(j.kind) +
                     " joint's rotation is locked as a whole");
      }
      if (j.kind == JointKind::Custom) checkCustomAxes(j, e);
      if (j.kind == JointKind::Scapulothoracic) checkScapulothoracic(j, e);
      if (j.kind == JointKind::Ellipsoid) {
        requireFinite(j.source, e, "ellipsoid_radii", j.ellipsoid_radii);
        if (!(j.ellipsoid_radii.minCoeff() > 0))
          fail(j.source, e, "ellipsoid_radii = " + quote(vec(j.ellipsoid_radii)) + " m; each must be > 0");
      }
    }

  }

  // every body moved by exactly one joint, a tree rooted at ground
  void checkTopology() {
    for (size_t ji = 0; ji < m_data.joints.size(); ++ji) {
      const Joint& j = m_data.joints[ji];
      const auto inserted = m_index.joint_of_body.emplace(j.child_body, static_cast<int>(ji));
      if (!inserted.second) {
        const Joint& first = m_data.joints[inserted.first->second];
        fail(j.source, element("joint", j.name),
             "child_body = " + quote(j.child_body) + " is already moved by joint " + quote(first.name) +
                 " (" + first.source.prefix() +
                 "...); every body has exactly one joint to its parent. To close a kinematic "
                 "loop use a <weld> or <point> constraint instead of a second joint");
      }
    }
    for (const Body& b : m_data.bodies)
      if (!m_index.joint_of_body.count(b.name))
        fail(b.source, element("body", b.name),
             "is not moved by any joint; every body needs exactly one joint to its parent (use a "
             "weld joint to fix it)");
    for (const Body& b : m_data.bodies) {
      // follow parents toward ground; more steps than bodies means a loop
      std::string current = b.name;
      for (size_t steps = 0; current != "ground"; ++steps) {
        const Joint& j = m_data.joints[m_index.joint_of_body.at(current)];
        if (steps > m_data.bodies.size())
          fail(j.source, element("joint", j.name),
               "joints form a loop that does not reach ground (through body " + quote(current) +
                   "); the joints must form a tree rooted at ground. To close a kinematic loop "
                   "use a <weld> or <point> constraint instead of a joint");
        current = j.parent_body;
      }
    }
    // parent before child: breadth-first from ground
    {
      std::vector<std::string> frontier{"ground"};
      while (!frontier.empty()) {
        std::vector<std::string> next;
        for (const std::string& parent : frontier)
          for (size_t ji = 0; ji < m_data.joints.size(); ++ji)
            if (m_data.joints[ji].parent_body == parent) {
              m_index.joint_order.push_back(static_cast<int>(ji));
              next.push_back(m_data.joints[ji].child_body);
            }
        frontier.swap(next);
      }
      MYO_DEMAND(m_index.joint_order.size() == m_data.joints.size(), "tree check missed a joint");
    }

  }

  void addConstraintName(const std::string& tag, const std::string& name, const SourceLocation& w) {
    if (name.empty()) fail(w, "<" + tag + ">", "name is empty");
    if (!m_constraint_names.insert(name).second)
      fail(w, element(tag, name), "a constraint with this name is already defined");
  }

  void checkConstraints() {
    std::map<std::string, std::string> coupled_by;  // dependent -> coupler name
    for (const CoordinateCouplerConstraint& k : m_data.couplers) {
      const std::string e = element("coupler", k.name);
      addConstraintName("coupler", k.name, k.source);
      for (const auto& [field, coordinate] :
           {std::pair<const char*, const std::string&>{"dependent", k.dependent},
            std::pair<const char*, const std::string&>{"independent", k.independent}}) {
        if (!m_coordinate_by_name.count(coordinate))
          fail(k.source, e, std::string(field) + " = " + quote(coordinate) + " is not a coordinate");
        const auto& owner = m_coordinate_owner.at(coordinate);
        if (isQuaternionCoordinate(*owner.first, owner.second))
          fail(k.source, e,
               std::string(field) + " = " + quote(coordinate) + " is a rotational coordinate of " +
                   jointKindName(owner.first->kind) + " joint " + quote(owner.first->name) +
                   " (a quaternion), which cannot be coupled");
      }
      if (k.dependent == k.independent)
        fail(k.source, e, "dependent = independent = " + quote(k.dependent) + ": a coordinate cannot be coupled to itself");
      if (m_coordinate_by_name.at(k.dependent)->locked)
        fail(k.source, e, "dependent = " + quote(k.dependent) + " is locked; a locked coordinate cannot also be coupled");
      if (!coupled_by.emplace(k.dependent, k.name).second)
        fail(k.source, e,
             "dependent = " + quote(k.dependent) + " is already the dependent of coupler " +
                 quote(coupled_by.at(k.dependent)) + "; a coordinate can be driven by one coupler only");
      checkFunction(k.source, e, "function", k.function);
    }
    for (const CoordinateCouplerConstraint& k : m_data.couplers) {
      // follow independent -> its own coupler; returning to the start is a cycle
      std::string current = k.independent;
      for (size_t steps = 0; coupled_by.count(current); ++steps) {
        if (current == k.dependent || steps > m_data.couplers.size())
          fail(k.source, element("coupler", k.name),
               "dependent = " + quote(k.dependent) +
                   " is part of a cycle of couplers (it depends on itself through " + quote(current) + ")");
        const std::string& via = coupled_by.at(current);
        for (const CoordinateCouplerConstraint& other : m_data.couplers)
          if (other.name == via) current = other.independent;
      }
    }
    for (const WeldConstraint& w : m_data.welds) {
      const std::string e = element("weld", w.name);
      addConstraintName("weld", w.name, w.source);
      if (!bodyExists(w.body1)) fail(w.source, e, "body1 = " + quote(w.body1) + " is not a body");
      if (!bodyExists(w.body2)) fail(w.source, e, "body2 = " + quote(w.body2) + " is not a body");
      if (w.body1 == w.body2) fail(w.source, e, "body1 = body2 = " + quote(w.body1) + ": a body cannot be welded to itself");
      checkFrame(w.source, e, "frame1", w.frame1);
      checkFrame(w.source, e, "frame2", w.frame2);
    }
    for (const PointConstraint& p : m_data.points) {
      const std::string e = element("point", p.name);
      addConstraintName("point", p.name, p.source);
      if (!bodyExists(p.body1)) fail(p.source, e, "body1 = " + quote(p.body1) + " is not a body");
      if (!bodyExists(p.body2)) fail(p.source, e, "body2 = " + quote(p.body2) + " is not a body");
      if (p.body1 == p.body2) fail(p.source, e, "body1 = body2 = " + quote(p.body1) + ": a body cannot be constrained to itself");
      requireFinite(p.source, e, "point1", p.point1);
      requireFinite(p.source, e, "point2", p.point2);
    }
    checkLineAndDistanceConstraints();
  }

  // point-on-line and constant-distance constraints (names optional, as in OpenSim)
  void checkLineAndDistanceConstraints() {
    auto label = [](const char* tag, const std::string& name) {
      return name.empty() ? std::string("<") + tag + ">" : element(tag, name);
    };
    for (const PointOnLineConstraint& c : m_data.points_on_line) {
      const std::string e = label("point_on_line", c.name);
      if (!c.name.empty()) addConstraintName("point_on_line", c.name, c.source);
      if (!bodyExists(c.line_body)) fail(c.source, e, "line_body = " + quote(c.line_body) + " is not a body");
      if (!bodyExists(c.follower_body))
        fail(c.source, e, "follower_body = " + quote(c.follower_body) + " is not a body");
      if (c.line_body == c.follower_body)
        fail(c.source, e, "line_body = follower_body = " + quote(c.line_body) + ": a body cannot be constrained to itself");
      requireFinite(c.source, e, "line_direction", c.line_direction);
      if (!(c.line_direction.norm() > 0))
        fail(c.source, e, "line_direction = " + quote(vec(c.line_direction)) + ": must be nonzero");
      requireFinite(c.source, e, "point_on_line", c.point_on_line);
      requireFinite(c.source, e, "point_on_follower", c.point_on_follower);
    }
    for (const ConstantDistanceConstraint& c : m_data.constant_distances) {
      const std::string e = label("constant_distance", c.name);
      if (!c.name.empty()) addConstraintName("constant_distance", c.name, c.source);
      if (!bodyExists(c.body1)) fail(c.source, e, "body1 = " + quote(c.body1) + " is not a body");
      if (!bodyExists(c.body2)) fail(c.source, e, "body2 = " + quote(c.body2) + " is not a body");
      if (c.body1 == c.body2)
        fail(c.source, e, "body1 = body2 = " + quote(c.body1) + ": a body cannot be constrained to itself");
      requireFinite(c.source, e, "point1", c.point1);
      requireFinite(c.source, e, "point2", c.point2);
      requirePositive(c.source, e, "distance", c.distance, " m");
    }
  }

  void checkStations() {
    for (size_t i = 0; i < m_data.stations.size(); ++i) {
      const Station& s = m_data.stations[i];
      const std::string e = element("station", s.name);
      if (s.name.empty()) fail(s.source, "<station>", "name is empty");
      if (!m_index.station_index.emplace(s.name, static_cast<int>(i)).second)
        fail(s.source, e, "a station with this name is already defined");
      if (!bodyExists(s.body)) fail(s.source, e, "body = " + quote(s.body) + " is not a body");
      requireExtent(s.source, e, "location", s.location);
    }

  }

  // names unique, on a body, with positive dimensions where the kind uses them
  void checkWrapObjects() {
    for (const WrapObject& o : m_data.wrap_objects) {
      const std::string e = element("wrap_object", o.name);
      if (o.name.empty()) fail(o.source, "<wrap_object>", "name is empty");
      if (!m_wrap_objects.insert(o.name).second)
        fail(o.source, e, "a wrap object with this name is already defined");
      if (!bodyExists(o.body)) fail(o.source, e, "body = " + quote(o.body) + " is not a body");
      checkFrame(o.source, e, "frame", o.frame);
      requireFinite(o.source, e, "dimensions", o.dimensions);
      // cylinder (radius, length), sphere (radius), ellipsoid (3 semi-axes), torus (inner, outer)
      const int used = o.kind == WrapKind::Sphere ? 1 : o.kind == WrapKind::Ellipsoid ? 3 : 2;
      for (int i = 0; i < used; ++i)
        if (!(o.dimensions[i] > 0))
          fail(o.source, e, "dimensions = " + quote(vec(o.dimensions)) + " m: component " + std::to_string(i + 1) +
                                " must be > 0");
    }
  }

  // a path's wraps name wrap objects and a range of its points
  void checkPathWraps(const Muscle& m) const {
    const int count = static_cast<int>(m.path.points.size());
    for (const PathWrap& wrap : m.path.wraps) {
      const SourceLocation& w = wrap.source.line > 0 || !wrap.source.file.empty() ? wrap.source : m.source;
      const std::string we = "<wrap object=" + quote(wrap.wrap_object) + ">";
      if (m.path.interpolation != PathInterpolation::Straight)
        fail(w, we, "wraps the catmull_rom path of muscle " + quote(m.name) +
                        "; wrapping is defined for straight paths (OpenSim's), use interpolation=\"straight\"");
      if (!m_wrap_objects.count(wrap.wrap_object))
        fail(w, we, "object = " + quote(wrap.wrap_object) + " is not a wrap object (in muscle " + quote(m.name) + ")");
      const bool whole = wrap.range_begin == -1 && wrap.range_end == -1;
      if (!whole && !(wrap.range_begin >= 1 && wrap.range_begin <= wrap.range_end && wrap.range_end <= count))
        fail(w, we,
             "range = \"" + std::to_string(wrap.range_begin) + " " + std::to_string(wrap.range_end) +
                 "\": must be -1 -1 (whole path) or 1 <= begin <= end <= " + std::to_string(count) +
                 " (the path points of muscle " + quote(m.name) + ")");
    }
  }

  // a coordinate that exists and has a scalar value (not a ball, ellipsoid or free rotation)
  void requireScalarCoordinate(const SourceLocation& w, const std::string& e, const std::string& field,
                               const std::string& name) const {
    if (!m_coordinate_by_name.count(name)) fail(w, e, field + " = " + quote(name) + " is not a coordinate");
    const auto& owner = m_coordinate_owner.at(name);
    if (isQuaternionCoordinate(*owner.first, owner.second))
      fail(w, e,
           field + " = " + quote(name) + " is a rotational coordinate of " +
               jointKindName(owner.first->kind) + " joint " + quote(owner.first->name) +
               " (a quaternion), which has no scalar value to depend on");
  }

  void checkMuscles() {
    for (size_t i = 0; i < m_data.muscles.size(); ++i) {
      const Muscle& m = m_data.muscles[i];
      const std::string e = element("muscle", m.name);
      if (m.name.empty()) fail(m.source, "<muscle>", "name is empty");
      if (!m_index.muscle_index.emplace(m.name, static_cast<int>(i)).second)
        fail(m.source, e, "a muscle with this name is already defined");
      checkMuscleParameters(m.parameters, m.source, e);
      const std::vector<PathPoint>& points = m.path.points;
      if (points.size() < 2)
        fail(m.source, e, "path has " + std::to_string(points.size()) + " point(s); needs at least 2 (origin and insertion)");
      for (size_t pi = 0; pi < points.size(); ++pi) {
        const PathPoint& p = points[pi];
        const char* tag = p.kind == PathPointKind::Fixed ? "fixed_point"
                          : p.kind == PathPointKind::Via ? "via_point" : "moving_point";
        const std::string pe = p.name.empty() ? std::string("<") + tag + ">" : element(tag, p.name);
        const SourceLocation& w = p.source.line > 0 || !p.source.file.empty() ? p.source : m.source;
        if (!bodyExists(p.body)) fail(w, pe, "body = " + quote(p.body) + " is not a body");
        requireExtent(w, pe, "location", p.location);
        if (p.kind == PathPointKind::Via) {
          if (pi == 0 || pi + 1 == points.size())
            fail(w, pe, std::string("a via point cannot be the ") + (pi == 0 ? "origin" : "insertion") +
                            " of muscle " + quote(m.name) + "; the path ends must always be active");
          requireScalarCoordinate(w, pe, "coordinate", p.coordinate);
          requireFinite(w, pe, "range min", p.range_min);
          requireFinite(w, pe, "range max", p.range_max);
          if (p.range_min > p.range_max)
            fail(w, pe, "range = " + quote(num(p.range_min) + " " + num(p.range_max)) + ": min must be <= max");
        }
        if (p.kind == PathPointKind::Moving) {
          static const char* kAxis[3] = {"x", "y", "z"};
          for (int a = 0; a < 3; ++a) {
            if (p.moving_coordinate[a].empty()) continue;
            requireScalarCoordinate(w, pe, std::string(kAxis[a]) + " coordinate", p.moving_coordinate[a]);
            checkFunction(w, pe, std::string(kAxis[a]), p.moving_function[a]);
          }
        }
      }
      checkPathWraps(m);
    }
  }

  const ModelData& m_data;
  ModelIndex& m_index;
  std::map<std::string, const Coordinate*> m_coordinate_by_name;
  std::map<std::string, std::pair<const Joint*, int>> m_coordinate_owner;
  std::set<std::string> m_constraint_names;
  std::set<std::string> m_wrap_objects;
};

}  // namespace

const char* jointKindName(JointKind kind) {
  switch (kind) {
    case JointKind::Weld: return "weld";
    case JointKind::Pin: return "pin";
    case JointKind::Slider: return "slider";
    case JointKind::Universal: return "universal";
    case JointKind::Ball: return "ball";
    case JointKind::Planar: return "planar";
    case JointKind::Free: return "free";
    case JointKind::Custom: return "custom";
    case JointKind::Scapulothoracic: return "scapulothoracic";
    case JointKind::Ellipsoid: return "ellipsoid";
  }
  return "unknown";
}

int jointKindCoordinateCount(JointKind kind) {
  switch (kind) {
    case JointKind::Weld: return 0;
    case JointKind::Pin: return 1;
    case JointKind::Slider: return 1;
    case JointKind::Universal: return 2;
    case JointKind::Ball: return 3;
    case JointKind::Planar: return 3;
    case JointKind::Free: return 6;
    case JointKind::Custom: return -1;
    case JointKind::Scapulothoracic: return 4;
    case JointKind::Ellipsoid: return 3;
  }
  return -1;
}

bool isQuaternionCoordinate(JointKind kind, int index) {
  const bool rotation3 = kind == JointKind::Ball || kind == JointKind::Ellipsoid || kind == JointKind::Free;
  return rotation3 && index >= 0 && index < 3;
}

Model::Model(ModelData data) {
  ModelIndex index;
  Validator(data, index).run();
  checkMetabolicsProbes(data);  // model/model_probes.cpp
  m_coordinate_names = std::move(index.coordinate_names);
  m_coordinate_refs = std::move(index.coordinate_refs);
  m_coordinate_index = std::move(index.coordinate_index);
  m_body_index = std::move(index.body_index);
  m_joint_index = std::move(index.joint_index);
  m_muscle_index = std::move(index.muscle_index);
  m_station_index = std::move(index.station_index);
  m_joint_of_body = std::move(index.joint_of_body);
  m_joint_order = std::move(index.joint_order);
  m_data = std::make_shared<const ModelData>(std::move(data));
  m_actuator_index = validateActuators(*this);  // model/actuator.cpp
}

const Coordinate& Model::coordinate(int index) const {
  MYO_DEMAND(index >= 0 && index < numCoordinates(), "coordinate index out of range");
  const CoordinateRef& ref = m_coordinate_refs[index];
  return m_data->joints[ref.joint].coordinates[ref.index];
}

namespace {
int findIn(const std::map<std::string, int>& map, const std::string& name) {
  const auto it = map.find(name);
  return it == map.end() ? -1 : it->second;
}
}  // namespace

int Model::findCoordinateIndex(const std::string& name) const { return findIn(m_coordinate_index, name); }
int Model::findBodyIndex(const std::string& name) const { return findIn(m_body_index, name); }
int Model::findJointIndex(const std::string& name) const { return findIn(m_joint_index, name); }
int Model::findMuscleIndex(const std::string& name) const { return findIn(m_muscle_index, name); }
int Model::findStationIndex(const std::string& name) const { return findIn(m_station_index, name); }
int Model::findActuatorIndex(const std::string& name) const { return findIn(m_actuator_index, name); }
int Model::findJointOfBody(const std::string& body) const { return findIn(m_joint_of_body, body); }

}  // namespace myospace
