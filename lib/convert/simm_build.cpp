/// @file simm_build.cpp
/// SIMM joint and muscle file contents -> native ModelData (see simm_build.h and
/// docs/convert-simm.md for the rules).
///
/// References:
/// - ../shared/docs/simm-format.md (SIMM 4.x/5.x grammar and OpenSim's SIMM import rules).
/// - Delp SL, Loan JP (1995) A graphics-based software system to develop and analyze models
///   of musculoskeletal structures. Comput Biol Med 25(1):21-34 (SIMM).
/// - Schutte LM (1992) Using musculoskeletal models to explore strategies for improving
///   performance in electrical stimulation-induced leg cycle ergometry. PhD thesis,
///   Stanford (the activation law of SIMM's muscle model 4, as OpenSim's
///   Schutte1993Muscle_Deprecated: da/dt = (u - a)(c1 u + c2)/timescale if u >= a,
///   (u - a) c2/timescale otherwise).
/// - Thelen DG (2003) J Biomech Eng 125(1):70-77 (the native muscle family used).

#include "convert/simm_build.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include "convert/simm_lexer.h"
#include "muscle/thelen2003_curves.h"

namespace myospace {
namespace {

constexpr double kDegree = kPi / 180.0;
constexpr double kStandardGravity = 9.80665;  // m/s^2, SIMM's and OpenSim's g
// identity-function test of simm-format.md 5.5 (SIMM compares with this tolerance)
constexpr double kIdentityTolerance = 1e-9;
// SIMM curve vs native Thelen (2003) curve: largest normalised-force difference accepted
// as "the same curve" (5 % of F_iso: the scatter of published curve fits).
constexpr double kCurveTolerance = 0.05;
// range of the dependent coordinates that couplers drive (OpenSim's SIMM import value)
constexpr double kDependentRange = 99999.9;
// inertia matrices must be symmetric to this, relative to their largest entry
constexpr double kInertiaSymmetryTolerance = 1e-9;
// step functions (not native) become ramps this fraction of each knot interval wide
constexpr double kStepRampFraction = 1e-6;

const char* const kDofNames[6] = {"tx", "ty", "tz", "r1", "r2", "r3"};

std::string quote(const std::string& s) { return "\"" + s + "\""; }
std::string num(double v) { return detail::formatNumber(v); }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string baseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// A rigid transform: x_parent = R x_child + p.
struct Xform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 p = Vec3::Zero();
  Xform operator*(const Xform& o) const { return Xform{R * o.R, p + R * o.p}; }
  Xform inverse() const { return Xform{R.transpose(), -(R.transpose() * p)}; }
};

/// Body-fixed X-Y-Z angles (a, b, c) with R = Rx(a) Ry(b) Rz(c).
Vec3 bodyFixedXyz(const Eigen::Matrix3d& R) {
  const double s = std::clamp(R(0, 2), -1.0, 1.0);
  const double b = std::asin(s);
  if (std::fabs(s) < 1.0 - 1e-12) return Vec3(std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0)));
  // gimbal lock: only a + c (or a - c) is defined; put it all in a
  return Vec3(std::atan2(R(2, 1), R(1, 1)), b, 0.0);
}

FrameOffset toFrame(const Xform& x) {
  FrameOffset f;
  f.position = x.p;
  f.orientation = bodyFixedXyz(x.R);
  return f;
}

bool isIdentityFunction(const SimmFunction& f) {
  if (f.x.size() != 2 || f.type == SimmFunction::Type::Step) return false;
  const double dx = f.x[1] - f.x[0];
  if (dx == 0) return false;
  const double slope = (f.y[1] - f.y[0]) / dx;
  const bool on_diagonal = std::fabs(f.x[0] - f.y[0]) <= kIdentityTolerance * std::max(1.0, std::fabs(f.x[0]));
  return on_diagonal && (std::fabs(slope - 1.0) <= kIdentityTolerance || std::fabs(slope + 1.0) <= kIdentityTolerance);
}

bool sameTable(const SimmFunction& a, const SimmFunction& b) { return a.type == b.type && a.x == b.x && a.y == b.y; }

struct GencoordInfo {
  const SimmGencoord* gencoord = nullptr;
  bool used = false;
  bool rotational = true;
  int owner_joint = -1;  // SIMM joint index holding the primary dof
  int owner_dof = -1;
};

/// One factor of a SIMM joint transform.
struct Element {
  bool rotation = false;
  Vec3 axis = Vec3::UnitX();  // unit, in the frame reached so far
  bool variable = false;
  double value = 0;  // constant amount, rad or m
  int dof = 0;       // 0..5 = tx..r3
};

Xform elementTransform(const Element& e) {
  Xform x;
  if (e.rotation) x.R = Eigen::AngleAxisd(e.value, e.axis).toRotationMatrix();
  else x.p = e.axis * e.value;
  return x;
}

/// Lenient-mode issues that repeat over muscles, reported once with the muscle names.
struct Aggregate {
  SourceLocation where;
  std::string first;
  std::vector<std::string> others;
  std::string tag = "muscle";
};

class Builder {
 public:
  Builder(const SimmJointFile& jnt, const SimmMuscleFile* msl, const ConvertOptions& options, ConversionReport& report)
      : m_jnt(jnt), m_msl(msl), m_options(options), m_report(report) {}

  ModelData build() {
    m_data.name = m_jnt.name.empty() ? baseName(m_jnt.path) : m_jnt.name;
    m_data.source = SourceLocation{m_jnt.path, 0};
    units();
    gravity();
    functionCollisions();
    tree();
    classifyGencoords();
    flushAggregates();
    bodies();
    joints();
    checkMasslessCoordinates();
    stations();
    wrapObjects();
    if (m_msl) muscles();
    summary();
    if (m_options.ignore_wrapping) stripWrapping(m_data, &m_report);
    return std::move(m_data);
  }

 private:
  // ---- reporting ----
  void issue(const SourceLocation& where, const std::string& element, const std::string& message) {
    if (!m_options.lenient) throw InputError(where, element, message);
    m_report.warnings.push_back(where.prefix() + element + ": " + message);
  }
  void note(const std::string& text) { m_report.notes.push_back(text); }
  void muscleIssue(const SourceLocation& where, const std::string& muscle, const std::string& message) {
    aggregateIssue(where, "muscle", muscle, message);
  }
  /// An issue that may repeat over many elements: in lenient mode one warning naming them all.
  void aggregateIssue(const SourceLocation& where, const std::string& tag, const std::string& name,
                      const std::string& message) {
    if (!m_options.lenient) throw InputError(where, simmElement(tag, name), message);
    const std::string key = tag + "\n" + message;
    auto it = m_aggregates.find(key);
    if (it == m_aggregates.end()) {
      m_aggregate_order.push_back(key);
      m_aggregates[key] = Aggregate{where, name, {}, tag};
    } else {
      it->second.others.push_back(name);
    }
  }
  void flushAggregates() {
    for (const std::string& key : m_aggregate_order) {
      const Aggregate& a = m_aggregates.at(key);
      m_report.warnings.push_back(a.where.prefix() + simmElement(a.tag, a.first) + ": " + key.substr(key.find('\n') + 1) +
                                  listNames(a, a.tag));
    }
    m_aggregate_order.clear();
    m_aggregates.clear();
  }
  void muscleNote(const std::string& muscle, const std::string& message) {
    auto it = m_note_aggregates.find(message);
    if (it == m_note_aggregates.end()) {
      m_note_order.push_back(message);
      m_note_aggregates[message] = Aggregate{SourceLocation{}, muscle, {}};
    } else {
      it->second.others.push_back(muscle);
    }
  }
  static std::string listNames(const Aggregate& a, const std::string& tag) {
    if (a.others.empty()) return "";
    std::string s = " (also " + std::to_string(a.others.size()) + " other " + tag + (a.others.size() > 1 ? "s" : "") + ": ";
    for (size_t i = 0; i < a.others.size() && i < 8; ++i) s += (i ? ", " : "") + a.others[i];
    if (a.others.size() > 8) s += ", ...";
    return s + ")";
  }

  // ---- units and gravity ----
  void units() {
    const std::string u = lower(m_jnt.length_units);
    if (u.empty() || u == "m" || u == "meters" || u == "meter" || u == "metres" || u == "metre") {
      m_length = 1.0;
    } else if (u == "mm" || u == "millimeters" || u == "millimeter" || u == "millimetres" || u == "millimetre") {
      m_length = 1e-3;
    } else if (u == "cm" || u == "centimeters" || u == "centimeter" || u == "centimetres" || u == "centimetre") {
      m_length = 1e-2;
    } else {
      issue(m_jnt.length_units_where, "<length_units>",
            "\"" + m_jnt.length_units + "\" is not a length unit this converter knows (m, cm, mm); read as metres");
    }
    if (m_length != 1.0)
      note(m_jnt.length_units_where.prefix() + "length_units " + m_jnt.length_units +
           ": lengths, translations, points and inertias converted to metres (SIMM itself never rescales)");
    const std::string f = lower(m_jnt.force_units);
    if (!(f.empty() || f == "n" || f == "newtons" || f == "newton"))
      issue(SourceLocation{m_jnt.path, 0}, "<force_units>",
            "\"" + m_jnt.force_units + "\" is not newtons; forces are read as N");
  }

  void gravity() {
    const std::string g = lower(m_jnt.gravity);
    Vec3 d = Vec3::Zero();
    if (g == "x" || g == "+x") d = Vec3::UnitX();
    else if (g == "-x") d = -Vec3::UnitX();
    else if (g == "y" || g == "+y") d = Vec3::UnitY();
    else if (g == "-y") d = -Vec3::UnitY();
    else if (g == "z" || g == "+z") d = Vec3::UnitZ();
    else if (g == "-z") d = -Vec3::UnitZ();
    else if (g == "zero" || g == "none") d = Vec3::Zero();
    else
      throw InputError(m_jnt.gravity_where, "<gravity>",
                       "\"" + m_jnt.gravity + "\"; must be X, +X, -X, Y, -Y, Z, -Z, zero or none");
    m_data.gravity = kStandardGravity * d;
  }

  // ---- functions ----
  void functionCollisions() {
    if (!m_msl) return;
    for (const auto& [number, f] : m_msl->functions) {
      const auto it = m_jnt.functions.find(number);
      if (it == m_jnt.functions.end()) continue;
      if (sameTable(it->second, f)) {
        note(f.where.prefix() + "function f" + std::to_string(number) + " is defined in both files with the same table");
        continue;
      }
      issue(f.where, simmElement("function", "f" + std::to_string(number)),
            "defined in the muscle file and, differently, in the joint file (" + it->second.where.prefix() +
                "...): SIMM shares one function namespace, so the muscle file's table replaces the joint "
                "file's for the joints too; this converter does the same");
      m_msl_overrides.insert(number);
    }
  }

  const SimmFunction& jointFunction(int number, const SourceLocation& where, const std::string& element) {
    if (m_msl && m_msl_overrides.count(number)) return m_msl->functions.at(number);
    const auto it = m_jnt.functions.find(number);
    if (it == m_jnt.functions.end())
      throw InputError(where, element, "function f" + std::to_string(number) + " is not defined in the joint file");
    return it->second;
  }

  const SimmFunction& muscleFunction(int number, const SourceLocation& where, const std::string& element) {
    if (m_msl) {
      const auto it = m_msl->functions.find(number);
      if (it != m_msl->functions.end()) return it->second;
    }
    const auto it = m_jnt.functions.find(number);
    if (it == m_jnt.functions.end())
      throw InputError(where, element, "function f" + std::to_string(number) + " is not defined in the muscle or joint file");
    return it->second;
  }

  /// The native function g(x) = y_scale f(x / x_scale), i.e. knots scaled.
  Function convertFunction(const SimmFunction& f, double x_scale, double y_scale, const std::string& element) {
    std::vector<double> x(f.x.size()), y(f.y.size());
    for (size_t i = 0; i < x.size(); ++i) {
      x[i] = f.x[i] * x_scale;
      y[i] = f.y[i] * y_scale;
    }
    const std::string name = "f" + std::to_string(f.number);
    if (f.type != SimmFunction::Type::Step && x.size() == 2) {
      // a two-point spline or linear function is the straight line (SIMM extrapolates linearly)
      if (x[1] == x[0]) throw InputError(f.where, simmElement("function", name), "two points with the same x");
      const double slope = (y[1] - y[0]) / (x[1] - x[0]);
      return Function::linear(slope, y[0] - slope * x[0]);
    }
    switch (f.type) {
      case SimmFunction::Type::NaturalCubic:
        return Function::simmSpline(x, y, f.where);
      case SimmFunction::Type::Linear:
        return Function::piecewiseLinear(x, y, f.where);
      case SimmFunction::Type::Gcv:
        if (!m_gcv_reported.count(f.number)) {
          m_gcv_reported.insert(f.number);
          issue(f.where, simmElement("function", name),
                "GCV spline (an interpolating quintic in SIMM and OpenSim) has no native counterpart; used SIMM's "
                "cubic spline through the same knots (used by " + element + ")");
        }
        return Function::simmSpline(x, y, f.where);
      case SimmFunction::Type::Step: {
        if (!m_step_reported.count(f.number)) {
          m_step_reported.insert(f.number);
          issue(f.where, simmElement("function", name),
                "step function has no native counterpart; used a piecewise-linear function that ramps between "
                "steps over " + num(kStepRampFraction) + " of each interval (used by " + element + ")");
        }
        std::vector<double> sx, sy;
        for (size_t i = 0; i < x.size(); ++i) {
          sx.push_back(x[i]);
          sy.push_back(y[i]);
          if (i + 1 < x.size()) {
            sx.push_back(x[i + 1] - kStepRampFraction * (x[i + 1] - x[i]));
            sy.push_back(y[i]);
          }
        }
        sx.push_back(x.back() + (x.back() - x[x.size() - 2]));
        sy.push_back(y.back());
        return Function::piecewiseLinear(sx, sy, f.where);
      }
    }
    return Function::constant(0);
  }

  // ---- the tree of segments ----
  void tree() {
    if (m_jnt.segments.empty()) throw InputError(SourceLocation{m_jnt.path, 0}, "<" + baseName(m_jnt.path) + ">", "no segments");
    m_ground = m_jnt.segments.front().name;
    for (const SimmSegment& s : m_jnt.segments)
      if (s.name == "ground") m_ground = "ground";
    if (m_ground != "ground")
      note(m_jnt.segments.front().where.prefix() + "segment " + quote(m_ground) +
           " is the first segment and there is no segment \"ground\": it is the ground (as in SIMM)");
    for (const SimmSegment& s : m_jnt.segments) m_segment_index[s.name] = &s - m_jnt.segments.data();
    for (const SimmJoint& j : m_jnt.joints)
      for (const std::string* seg : {&j.parent, &j.child})
        if (!m_segment_index.count(*seg))
          throw InputError(j.where, simmElement("joint", j.name),
                           "segments: " + quote(*seg) + " is not a segment of the joint file");
    // grow the tree from ground in file order; a joint met child-first is inverted
    m_joint_status.assign(m_jnt.joints.size(), JointStatus::Pending);
    std::set<std::string> reached{m_ground};
    for (bool progress = true; progress;) {
      progress = false;
      for (size_t ji = 0; ji < m_jnt.joints.size(); ++ji) {
        if (m_joint_status[ji] != JointStatus::Pending) continue;
        const SimmJoint& j = m_jnt.joints[ji];
        const bool parent_in = reached.count(j.parent) > 0, child_in = reached.count(j.child) > 0;
        if (parent_in && !child_in) {
          m_joint_status[ji] = JointStatus::Forward;
          reached.insert(j.child);
          progress = true;
        } else if (child_in && !parent_in) {
          m_joint_status[ji] = JointStatus::Reversed;
          reached.insert(j.parent);
          progress = true;
        }
      }
    }
    for (size_t ji = 0; ji < m_jnt.joints.size(); ++ji) {
      const SimmJoint& j = m_jnt.joints[ji];
      if (j.parent == j.child)
        throw InputError(j.where, simmElement("joint", j.name), "segments: parent and child are both " + quote(j.parent));
      if (m_joint_status[ji] == JointStatus::Reversed)
        note(j.where.prefix() + simmElement("joint", j.name) + ": runs from " + quote(j.parent) + " to " +
             quote(j.child) + " but the tree from ground reaches " + quote(j.child) +
             " first; written as the exactly inverted joint from " + quote(j.child) + " to " + quote(j.parent));
      if (m_joint_status[ji] == JointStatus::Pending) {
        if (reached.count(j.parent) && reached.count(j.child)) {
          m_joint_status[ji] = JointStatus::Dropped;
          issue(j.where, simmElement("joint", j.name),
                "closes a kinematic loop (" + quote(j.parent) + " and " + quote(j.child) +
                    " are already connected to ground by other joints); loop-closing joints are not converted");
        }
      }
    }
    for (const SimmSegment& s : m_jnt.segments) {
      if (reached.count(s.name)) continue;
      issue(s.where, simmElement("segment", s.name), "is not connected to the ground segment " + quote(m_ground) +
                                                         " by any joint; left out with everything on it");
      m_dropped_segments.insert(s.name);
    }
    for (size_t ji = 0; ji < m_jnt.joints.size(); ++ji)
      if (m_joint_status[ji] == JointStatus::Pending) m_joint_status[ji] = JointStatus::Dropped;
  }

  std::string bodyName(const std::string& segment) const { return segment == m_ground ? "ground" : segment; }

  // ---- gencoords: which joint owns each, rotational or translational ----
  void classifyGencoords() {
    for (const SimmGencoord& g : m_jnt.gencoords) m_gencoords[g.name].gencoord = &g;
    auto kept = [&](size_t ji) {
      return m_joint_status[ji] == JointStatus::Forward || m_joint_status[ji] == JointStatus::Reversed;
    };
    // every reference resolves; the primary dof is the first identity function of it
    for (size_t ji = 0; ji < m_jnt.joints.size(); ++ji) {
      const SimmJoint& j = m_jnt.joints[ji];
      for (int d = 0; d < 6; ++d) {
        const SimmDof& dof = j.dofs[d];
        if (!dof.is_function) continue;
        const std::string e = simmElement("joint", j.name);
        const auto it = m_gencoords.find(dof.gencoord);
        if (it == m_gencoords.end())
          throw InputError(dof.where, e, std::string(kDofNames[d]) + ": gencoord " + quote(dof.gencoord) + " is not defined");
        const SimmFunction& f = jointFunction(dof.function, dof.where, e);
        if (!kept(ji)) continue;
        GencoordInfo& info = it->second;
        const bool identity = isIdentityFunction(f);
        if (!info.used || (!m_owner_is_identity[dof.gencoord] && identity)) {
          // the first dof using it, until the first identity function of it
          info.owner_joint = static_cast<int>(ji);
          info.owner_dof = d;
          m_owner_is_identity[dof.gencoord] = identity;
        }
        info.used = true;
      }
    }
    for (auto& [name, info] : m_gencoords) {
      if (!info.used) continue;
      if (m_owner_is_identity[name]) {
        info.rotational = info.owner_dof >= 3;
      } else {
        info.rotational = false;
        for (size_t ji = 0; ji < m_jnt.joints.size(); ++ji)
          for (int d = 3; d < 6; ++d)
            if (kept(ji) && m_jnt.joints[ji].dofs[d].is_function && m_jnt.joints[ji].dofs[d].gencoord == name)
              info.rotational = true;
      }
    }
    // SIMM-dynamics-only gencoord properties, once per gencoord
    for (const SimmGencoord& g : m_jnt.gencoords) {
      if (!m_gencoords[g.name].used) continue;
      const std::string e = simmElement("gencoord", g.name);
      if (g.pd_stiffness != 0)
        aggregateIssue(g.where, "gencoord", g.name,
                       "pd_stiffness (the PD restoring term of SIMM's dynamics) is not represented; left out");
      for (const auto& [restraint, where] : g.restraints)
        aggregateIssue(where, "gencoord", g.name,
                       restraint.substr(0, restraint.find(' ')) +
                           " (a restoring force of SIMM's dynamics, a function of the gencoord) is not represented; left out");
      if (g.wrap) note(g.where.prefix() + e + ": \"wrap\" (periodic value in SIMM's GUI) is not represented");
    }
    std::vector<std::string> unused;
    for (const SimmGencoord& g : m_jnt.gencoords)
      if (!m_gencoords[g.name].used) unused.push_back(g.name);
    if (!unused.empty()) {
      std::string list;
      for (const std::string& n : unused) list += (list.empty() ? "" : ", ") + n;
      note(m_jnt.path + ": gencoords used by no joint, left out (they move nothing): " + list);
    }
  }

  double gencoordScale(const std::string& name) const {
    return m_gencoords.at(name).rotational ? kDegree : m_length;
  }

  // ---- bodies ----
  void bodies() {
    double total_mass = 0;
    for (const SimmSegment& s : m_jnt.segments)
      if (s.name != m_ground && !m_dropped_segments.count(s.name)) total_mass += std::max(s.mass, 0.0);
    m_kinematic = total_mass == 0;
    m_placeholder_mass = m_kinematic ? kSimmKinematicPlaceholderMass : kSimmPlaceholderMass;
    m_placeholder_inertia = m_kinematic ? kSimmKinematicPlaceholderInertia : kSimmPlaceholderInertia;
    for (const SimmSegment& s : m_jnt.segments) {
      if (s.name == m_ground || m_dropped_segments.count(s.name)) continue;
      const std::string e = simmElement("segment", s.name);
      Body b;
      b.name = s.name;
      b.source = s.where;
      b.mass = s.mass;
      b.mass_center = s.mass_center * m_length;
      const Eigen::Matrix3d I = s.inertia * m_length * m_length;
      const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
      if ((I - I.transpose()).cwiseAbs().maxCoeff() > kInertiaSymmetryTolerance * scale)
        issue(s.where, e, "inertia matrix is not symmetric; used its upper triangle (xy, xz, yz)");
      Eigen::Matrix3d symmetric = I;
      symmetric(1, 0) = I(0, 1);
      symmetric(2, 0) = I(0, 2);
      symmetric(2, 1) = I(1, 2);
      if (s.mass > 0) symmetric = physicalInertia(symmetric, s.where, e);
      b.inertia_moments = Vec3(symmetric(0, 0), symmetric(1, 1), symmetric(2, 2));
      b.inertia_products = Vec3(symmetric(0, 1), symmetric(0, 2), symmetric(1, 2));
      if (!(s.mass > 0)) {
        if (s.mass < 0) throw InputError(s.where, e, "mass = " + num(s.mass) + " kg; must be >= 0");
        m_massless.push_back(s.name);
        b.mass = m_placeholder_mass;
        b.mass_center = Vec3::Zero();
        b.inertia_moments = Vec3::Constant(m_placeholder_inertia);
        b.inertia_products = Vec3::Zero();
        if (I.cwiseAbs().maxCoeff() > 0 || s.mass_center.norm() > 0)
          note(s.where.prefix() + e + ": mass 0 with a non-zero inertia or mass centre; both replaced by the placeholder");
      }
      m_body_mass[s.name] = s.mass;
      m_data.bodies.push_back(std::move(b));
    }
  }

  /// A symmetric inertia whose principal moments violate the triangle inequality (not a
  /// rigid body) is an issue; leniently its largest principal moment is reduced to the sum
  /// of the other two (the flat-plate limit).
  Eigen::Matrix3d physicalInertia(const Eigen::Matrix3d& I, const SourceLocation& where, const std::string& e) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I);
    Vec3 moments = solver.eigenvalues();  // ascending
    const double tolerance = kInertiaSymmetryTolerance * std::max(moments.cwiseAbs().sum(), 1e-300);
    if (moments[0] >= -tolerance && moments[0] + moments[1] >= moments[2] - tolerance) return I;
    const std::string text = num(moments[0]) + " " + num(moments[1]) + " " + num(moments[2]);
    if (moments[0] < -tolerance)
      throw InputError(where, e, "inertia has a negative principal moment (" + text + " kg m^2)");
    moments[2] = moments[0] + moments[1];
    issue(where, e, "inertia (principal moments " + text +
                        " kg m^2) violates the triangle inequality, so it is not a rigid body's; the largest "
                        "principal moment was reduced to the sum of the other two, " + num(moments[2]));
    return solver.eigenvectors() * moments.asDiagonal() * solver.eigenvectors().transpose();
  }

  // ---- joints ----
  Coordinate gencoordCoordinate(const GencoordInfo& info) {
    const SimmGencoord& g = *info.gencoord;
    const double scale = info.rotational ? kDegree : m_length;
    Coordinate c;
    c.name = g.name;
    c.motion = info.rotational ? MotionType::Rotational : MotionType::Translational;
    c.range_min = g.range_min * scale;
    c.range_max = g.range_max * scale;
    double initial = g.default_value;
    if (initial < g.range_min || initial > g.range_max) {
      initial = (0.0 >= g.range_min && 0.0 <= g.range_max) ? 0.0 : g.range_min;
      note(g.where.prefix() + simmElement("gencoord", g.name) + ": default_value " + num(g.default_value) +
           " is outside the range [" + num(g.range_min) + ", " + num(g.range_max) + "]; SIMM starts at " + num(initial) +
           ", and so does the native coordinate");
    }
    c.default_value = initial * scale;
    c.clamped = g.clamped;
    c.locked = g.locked;
    c.source = g.where;
    return c;
  }

  void joints() {
    for (size_t ji = 0; ji < m_jnt.joints.size(); ++ji)
      if (m_joint_status[ji] == JointStatus::Forward || m_joint_status[ji] == JointStatus::Reversed)
        m_data.joints.push_back(buildJoint(ji, m_joint_status[ji] == JointStatus::Reversed));
  }

  Joint buildJoint(size_t ji, bool reversed) {
    const SimmJoint& j = m_jnt.joints[ji];
    const std::string e = simmElement("joint", j.name);
    Joint joint;
    joint.name = j.name;
    joint.source = j.where;
    joint.parent_body = bodyName(reversed ? j.child : j.parent);
    joint.child_body = bodyName(reversed ? j.parent : j.child);

    // SIMM's sequence of elementary transforms, identity constants dropped
    std::vector<Element> sequence;
    for (int entry : j.order) {
      if (entry == 0) {
        // translations commute: constants first, so that they join the frames
        for (int pass = 0; pass < 2; ++pass)
          for (int k = 0; k < 3; ++k) {
            const SimmDof& d = j.dofs[k];
            if (d.is_function != (pass == 1)) continue;
            Element el;
            el.rotation = false;
            el.axis = Vec3::Unit(k);
            el.variable = d.is_function;
            el.value = d.constant * m_length;
            el.dof = k;
            sequence.push_back(el);
          }
      } else {
        const int k = entry - 1;
        const SimmDof& d = j.dofs[3 + k];
        Element el;
        el.rotation = true;
        el.variable = d.is_function;
        el.value = d.constant * kDegree;
        el.dof = 3 + k;
        if (el.variable || el.value != 0) {
          if (!j.axis_given[k])
            throw InputError(d.where, e, "axis" + std::to_string(k + 1) + " is not given but r" + std::to_string(k + 1) +
                                             " is not a constant 0");
          const double norm = j.axes[k].norm();
          if (!(norm > 0) || !std::isfinite(norm))
            throw InputError(j.axis_where[k], e, "axis" + std::to_string(k + 1) + " has no direction");
          el.axis = j.axes[k] / norm;
        }
        sequence.push_back(el);
      }
    }
    sequence.erase(std::remove_if(sequence.begin(), sequence.end(),
                                  [](const Element& el) { return !el.variable && el.value == 0; }),
                   sequence.end());
    if (reversed) {
      // X^-1 = E_n^-1 ... E_1^-1, and each inverse is the same amount about the negated axis
      std::reverse(sequence.begin(), sequence.end());
      for (Element& el : sequence) el.axis = -el.axis;
    }
    int first = -1, last = -1;
    for (int i = 0; i < static_cast<int>(sequence.size()); ++i)
      if (sequence[i].variable) {
        if (first < 0) first = i;
        last = i;
      }
    if (first < 0) {
      Xform total;
      for (const Element& el : sequence) total = total * elementTransform(el);
      joint.kind = JointKind::Weld;
      joint.frame_in_parent = toFrame(total);
      return joint;
    }
    Xform prefix, suffix;
    for (int i = 0; i < first; ++i) prefix = prefix * elementTransform(sequence[i]);
    for (int i = last + 1; i < static_cast<int>(sequence.size()); ++i) suffix = suffix * elementTransform(sequence[i]);
    joint.kind = JointKind::Custom;
    joint.frame_in_parent = toFrame(prefix);
    joint.frame_in_child = toFrame(suffix.inverse());

    // the varying part: translations (along F's axes) then rotations
    bool seen_rotation = false;
    std::vector<const Element*> rotations;
    std::array<const Element*, 3> translations{nullptr, nullptr, nullptr};
    for (int i = first; i <= last; ++i) {
      const Element& el = sequence[i];
      if (el.rotation) {
        seen_rotation = true;
        rotations.push_back(&el);
      } else {
        if (seen_rotation)
          throw InputError(j.order_where.line ? j.order_where : j.where, e,
                           std::string("order ") + orderText(j) + ": translation " + kDofNames[el.dof] +
                               (el.variable ? " (a function)" : " = " + num(el.value) + " m") +
                               " comes after a rotation that changes with a gencoord, and before another "
                               "changing dof; a native custom joint (translations in the parent frame, then "
                               "rotations) cannot express that (OpenSim's SIMM import refuses it too)");
        translations[el.dof] = &el;
      }
    }
    std::vector<std::string> coordinate_order;
    auto assign = [&](SpatialAxis& axis, const Element& el) {
      axis.axis = el.axis;
      if (!el.variable) {
        axis.coordinate.clear();
        axis.function = Function::constant(el.value);
        return;
      }
      const SimmDof& d = j.dofs[el.dof];
      const std::string role = e + " " + kDofNames[el.dof];
      const SimmFunction& f = jointFunction(d.function, d.where, e);
      const GencoordInfo& info = m_gencoords.at(d.gencoord);
      const Function native =
          convertFunction(f, gencoordScale(d.gencoord), el.rotation ? kDegree : m_length, role);
      std::string coordinate;
      if (info.owner_joint == static_cast<int>(ji)) {
        coordinate = d.gencoord;
        axis.function = native;
        if (std::find(coordinate_order.begin(), coordinate_order.end(), coordinate) == coordinate_order.end())
          joint.coordinates.push_back(gencoordCoordinate(info));
      } else {
        // another joint owns the gencoord: a dependent coordinate coupled to it
        coordinate = j.name + "_" + kDofNames[el.dof];
        axis.function = Function::linear(1.0, 0.0);
        Coordinate c;
        c.name = coordinate;
        c.motion = el.rotation ? MotionType::Rotational : MotionType::Translational;
        c.range_min = -kDependentRange;
        c.range_max = kDependentRange;
        c.clamped = false;
        const Coordinate independent = gencoordCoordinate(info);
        c.default_value = native.calcValue(independent.default_value);
        c.source = d.where;
        joint.coordinates.push_back(c);
        CoordinateCouplerConstraint k;
        k.name = coordinate + "_con";
        k.dependent = coordinate;
        k.independent = d.gencoord;
        k.function = native;
        k.source = d.where;
        m_data.couplers.push_back(k);
      }
      axis.coordinate = coordinate;
      coordinate_order.push_back(coordinate);
    };
    std::array<bool, 3> rotation_live{false, false, false};
    for (size_t r = 0; r < rotations.size(); ++r) {
      assign(joint.spatial[r], *rotations[r]);
      rotation_live[r] = true;
    }
    for (int t = 0; t < 3; ++t) {
      SpatialAxis& axis = joint.spatial[3 + t];
      if (translations[t]) {
        assign(axis, *translations[t]);
      } else {
        axis.axis = Vec3::Unit(t);
        axis.coordinate.clear();
        axis.function = Function::constant(0);
      }
    }
    // unused rotations: a direction independent of the others (SIMM lets them share an axis)
    for (int r = 0; r < 3; ++r) {
      if (rotation_live[r]) continue;
      SpatialAxis& axis = joint.spatial[r];
      axis.coordinate.clear();
      axis.function = Function::constant(0);
      std::vector<Vec3> others;
      for (int o = 0; o < 3; ++o)
        if (o != r && (rotation_live[o] || o < r)) others.push_back(joint.spatial[o].axis);
      std::vector<Vec3> candidates;
      if (others.size() == 2 && others[0].cross(others[1]).norm() > 1e-6)
        candidates.push_back(others[0].cross(others[1]).normalized());
      candidates.push_back(Vec3::UnitX());
      candidates.push_back(Vec3::UnitY());
      candidates.push_back(Vec3::UnitZ());
      axis.axis = candidates.back();
      for (const Vec3& c : candidates) {
        bool independent = true;
        for (const Vec3& o : others)
          if (c.cross(o).norm() < 0.1) independent = false;
        if (independent) {
          axis.axis = c;
          break;
        }
      }
    }
    return joint;
  }

  static std::string orderText(const SimmJoint& j) {
    std::string s;
    for (int entry : j.order) s += (s.empty() ? "" : " ") + std::string(entry == 0 ? "t" : "r" + std::to_string(entry));
    return s;
  }

  // coordinates whose motion moves only massless SIMM segments have no dynamics
  void checkMasslessCoordinates() {
    if (m_massless.empty()) return;
    std::map<std::string, std::vector<std::string>> children;
    for (const Joint& j : m_data.joints) children[j.parent_body].push_back(j.child_body);
    std::function<double(const std::string&)> subtreeMass = [&](const std::string& body) {
      double m = m_body_mass.count(body) ? m_body_mass.at(body) : 0.0;
      for (const std::string& c : children[body]) m += subtreeMass(c);
      return m;
    };
    std::set<std::string> dependent;
    for (const CoordinateCouplerConstraint& k : m_data.couplers) dependent.insert(k.dependent);
    std::vector<std::string> singular;
    for (const Joint& j : m_data.joints) {
      bool independent = false;
      for (const Coordinate& c : j.coordinates)
        if (!dependent.count(c.name) && !c.locked) independent = true;
      if (independent && subtreeMass(j.child_body) == 0) singular.push_back(j.name);
    }
    std::string bodies;
    for (const std::string& b : m_massless) bodies += (bodies.empty() ? "" : ", ") + b;
    const std::string placeholder = "a placeholder mass of " + num(m_placeholder_mass) + " kg and inertia " +
                                    num(m_placeholder_inertia) + " kg m^2";
    if (m_kinematic) {
      issue(SourceLocation{m_jnt.path, 0}, "<" + baseName(m_jnt.path) + ">",
            "every segment has mass 0 (a kinematic SIMM model, whose dynamics are undefined); native bodies need "
            "mass > 0, so each gets " + placeholder + ": simulated motion of this model is not physiological");
    } else if (!singular.empty()) {
      std::string list;
      for (const std::string& n : singular) list += (list.empty() ? "" : ", ") + n;
      issue(SourceLocation{m_jnt.path, 0}, "<" + baseName(m_jnt.path) + ">",
            "joints " + list + " move only segments of mass 0, so their coordinates have no inertia (SIMM's own "
            "dynamics would be singular too); native bodies need mass > 0, and the massless segments (" + bodies +
            ") get " + placeholder + ", which then decides how those coordinates move");
    } else {
      note(m_jnt.path + ": segments of mass 0 (" + bodies + ") get " + placeholder +
           " (native bodies need mass > 0); each carries massive segments or is rigidly attached, so the "
           "placeholder changes the dynamics negligibly");
    }
  }

  // ---- markers -> stations ----
  void stations() {
    std::map<std::string, const SimmMarker*> seen;
    for (const SimmSegment& s : m_jnt.segments) {
      if (m_dropped_segments.count(s.name)) continue;
      for (const SimmMarker& m : s.markers) {
        Station st;
        st.name = m.name;
        st.body = bodyName(s.name);
        st.location = m.location * m_length;
        st.source = m.where;
        const auto it = seen.find(m.name);
        if (it != seen.end()) {
          st.name = m.name + "_" + s.name;
          issue(m.where, simmElement("marker", m.name),
                "a marker of this name is already on another segment (" + it->second->where.prefix() +
                    "...); station names are unique, so this one is named " + quote(st.name));
        }
        seen[m.name] = &m;
        m_data.stations.push_back(std::move(st));
      }
    }
    if (!m_data.stations.empty())
      note(m_jnt.path + ": " + std::to_string(m_data.stations.size()) +
           " markers became stations (marker weights and the fixed flag are IK settings and are not kept)");
  }

  void wrapObjects() {
    for (const SimmWrapObject& w : m_jnt.wrap_objects) {
      const std::string e = simmElement("wrapobject", w.name);
      if (m_wrap_objects.count(w.name))
        throw InputError(w.where, e, "wrap object defined twice (first at " + m_wrap_objects.at(w.name)->where.prefix() + "...)");
      m_wrap_objects[w.name] = &w;
      WrapObject o;
      o.name = w.name;
      o.source = w.where;
      const std::string segment = w.segment.empty() ? m_jnt.segments.front().name : w.segment;
      if (!m_segment_index.count(segment))
        throw InputError(w.where, e, "segment " + quote(segment) + " is not defined");
      if (m_dropped_segments.count(segment))
        throw InputError(w.where, e, "segment " + quote(segment) + " was left out (not connected to ground)");
      o.body = bodyName(segment);
      const std::vector<double>& r = w.radius;
      auto radii = [&](size_t count, std::vector<double> defaults) {
        if (!r.empty() && r.size() != count)
          throw InputError(w.where, e, "a " + w.type + " needs " + std::to_string(count) + " radius value(s), got " +
                                           std::to_string(r.size()));
        return r.empty() ? defaults : r;
      };
      if (w.type == "sphere") {
        o.kind = WrapKind::Sphere;
        o.dimensions = Vec3(radii(1, {0.05})[0], 0, 0);
      } else if (w.type == "cylinder") {
        o.kind = WrapKind::Cylinder;
        o.dimensions = Vec3(radii(1, {0.05})[0], w.height, 0);
      } else if (w.type == "ellipsoid") {
        o.kind = WrapKind::Ellipsoid;
        const std::vector<double> v = radii(3, {0.05, 0.1, 0.05});
        o.dimensions = Vec3(v[0], v[1], v[2]);
      } else {
        o.kind = WrapKind::Torus;
        const std::vector<double> v = radii(2, {0.05, 0.1});
        o.dimensions = Vec3(v[0], v[1], 0);
      }
      o.dimensions *= m_length;
      for (int i = 0; i < 3; ++i)
        if (o.dimensions[i] < 0 || (o.dimensions[i] == 0 && (i == 0 || (i == 1 && o.kind != WrapKind::Sphere) ||
                                                             (i == 2 && o.kind == WrapKind::Ellipsoid))))
          throw InputError(w.where, e, "radius/height must be > 0");
      o.frame.position = w.translation * m_length;
      o.frame.orientation = bodyFixedXyz(w.rotation);
      o.quadrant = w.quadrant;
      o.active = w.active;
      m_data.wrap_objects.push_back(o);
    }
    if (!m_data.wrap_objects.empty())
      note(m_jnt.path + ": " + std::to_string(m_data.wrap_objects.size()) +
           " wrap objects kept in the model");
    for (const auto& [name, where] : m_jnt.constraint_objects)
      note(where.prefix() + simmElement("constraintobject", name) +
           ": SIMM constraint objects are IK-solver surfaces; not converted (OpenSim's import drops them too)");
  }

  // ---- muscles ----
  static const SimmValue& inherited(const SimmValue& own, const SimmValue* fallback) {
    if (own.given || !fallback) return own;
    return *fallback;
  }

  void muscles() {
    const SimmMuscle* def = m_msl->default_muscle ? &*m_msl->default_muscle : nullptr;
    std::set<std::string> names;
    std::set<std::string> groups;
    for (const SimmMuscle& m : m_msl->muscles) {
      for (const std::string& g : m.groups) groups.insert(g);
      if (def && m.groups.empty())
        for (const std::string& g : def->groups) groups.insert(g);
      std::string name = m.name;
      if (!names.insert(name).second) {
        int n = 2;
        while (names.count(m.name + "_" + std::to_string(n))) ++n;
        name = m.name + "_" + std::to_string(n);
        names.insert(name);
        issue(m.where, simmElement("muscle", m.name),
              "a muscle of this name is already defined (SIMM allows it with a warning); this one is named " + quote(name));
      }
      m_data.muscles.push_back(buildMuscle(m, def, name));
    }
    if (!groups.empty()) {
      std::string list;
      for (const std::string& g : groups) list += (list.empty() ? "" : " ") + g;
      note(m_msl->path + ": muscle groups are not part of the native model; ignored: " + list +
           " (group names are single words in SIMM files; OpenSim's writer split multi-word names)");
    }
    flushAggregates();
    for (const std::string& message : m_note_order) {
      const Aggregate& a = m_note_aggregates.at(message);
      note(simmElement("muscle", a.first) + ": " + message + listNames(a, "muscle"));
    }
  }

  Muscle buildMuscle(const SimmMuscle& m, const SimmMuscle* def, const std::string& name) {
    const std::string e = simmElement("muscle", m.name);
    Muscle muscle;
    muscle.name = name;
    muscle.source = m.where;
    // the path first: its errors are hard ones
    if (m.points.size() < 2)
      throw InputError(m.where, e, "path has " + std::to_string(m.points.size()) +
                                       " point(s); a muscle needs at least an origin and an insertion");
    for (size_t i = 0; i < m.points.size(); ++i) muscle.path.points.push_back(buildPoint(m, i));
    for (const SimmWrapReference& w : m.wraps) {
      const auto it = m_wrap_objects.find(w.name);
      if (it == m_wrap_objects.end()) {
        issue(w.where, e, "wrapobject " + quote(w.name) +
                              " is not defined in the joint file (SIMM ignores it with a warning); left out");
        continue;
      }
      PathWrap pw;
      pw.wrap_object = w.name;
      pw.method = w.method.empty() ? it->second->method : w.method;
      pw.source = w.where;
      // SIMM: 1-based point indices, < 1 = unspecified, start > end means start = end - 1
      if (w.range_start >= 1 || w.range_end >= 1) {
        const int points = static_cast<int>(m.points.size());
        pw.range_end = w.range_end >= 1 ? std::min(w.range_end, points) : points;
        pw.range_begin = w.range_start >= 1 ? w.range_start : 1;
        if (pw.range_begin > pw.range_end) pw.range_begin = std::max(1, pw.range_end - 1);
      }
      muscle.path.wraps.push_back(pw);
    }

    MuscleParameters& p = muscle.parameters;
    p.family = MuscleFamily::Thelen2003;
    p.tendon = TendonModel::Elastic;

    auto value = [&](const SimmValue& own, const SimmValue* fallback) -> const SimmValue& {
      return inherited(own, def ? fallback : nullptr);
    };
    auto required = [&](const SimmValue& v, const char* what, double scale, double& out) {
      if (v.given) {
        out = v.value * scale;
        return;
      }
      const std::string message = std::string(what) + " is given neither by the muscle nor by the default muscle; "
                                  "used the native default " + num(out);
      muscleIssue(m.where, m.name, message);
    };
    required(value(m.max_force, def ? &def->max_force : nullptr), "max_force", 1.0, p.max_isometric_force);
    required(value(m.optimal_fiber_length, def ? &def->optimal_fiber_length : nullptr), "optimal_fiber_length",
             m_length, p.optimal_fiber_length);
    required(value(m.tendon_slack_length, def ? &def->tendon_slack_length : nullptr), "tendon_slack_length",
             m_length, p.tendon_slack_length);
    const SimmValue& pennation = value(m.pennation_angle, def ? &def->pennation_angle : nullptr);
    if (pennation.given) p.pennation_angle_at_optimal = pennation.value * kDegree;
    else muscleNote(m.name, "pennation_angle not given; 0");
    const SimmValue& vmax = value(m.max_contraction_velocity, def ? &def->max_contraction_velocity : nullptr);
    if (vmax.given) p.max_contraction_velocity = vmax.value;
    else muscleNote(m.name, "max_contraction_velocity not given; " + num(p.max_contraction_velocity) + " optimal fibre lengths/s");

    auto dynamic = [&](const std::string& key) -> const SimmValue* {
      const auto it = m.dynamic.find(key);
      if (it != m.dynamic.end()) return &it->second;
      if (def) {
        const auto d = def->dynamic.find(key);
        if (d != def->dynamic.end()) return &d->second;
      }
      return nullptr;
    };
    const SimmValue& model_value = value(m.muscle_model, def ? &def->muscle_model : nullptr);
    int model = model_value.given ? static_cast<int>(model_value.value) : 4;
    if (model_value.given && (model_value.value != model || (model != 1 && model != 2 && model != 4 && model != 9))) {
      muscleIssue(model_value.where, m.name,
                  "muscle_model " + num(model_value.value) +
                      " is not one this converter knows (1, 2 Delp; 4 Schutte; 9 Thelen); treated as 4 (Schutte), as "
                      "OpenSim's SIMM import does");
      model = 4;
    }
    std::set<std::string> consumed{"muscle_density", "max_isometric_stress"};
    if (model == 9) {
      // SIMM's Thelen (2003) model: parametric curves and Thelen's activation law
      p.activation_law = ActivationLaw::Thelen2003;
      auto set = [&](const char* key, double& out) {
        consumed.insert(key);
        if (const SimmValue* v = dynamic(key)) out = v->value;
      };
      set("activation_time_constant", p.activation_time_constant);
      set("deactivation_time_constant", p.deactivation_time_constant);
      set("Af", p.thelen.force_velocity_shape);
      set("Flen", p.thelen.max_lengthening_force);
      set("FmaxTendonStrain", p.thelen.tendon_strain_at_max_force);
      set("FmaxMuscleStrain", p.thelen.fiber_strain_at_max_passive);
      set("KshapeActive", p.thelen.active_force_length_width);
      set("KshapePassive", p.thelen.passive_force_length_shape);
      consumed.insert("Vmax");
      consumed.insert("Vmax0");
      consumed.insert("damping");
      consumed.insert("timescale");
      if (const SimmValue* v = dynamic("Vmax")) {
        if (vmax.given && vmax.value != v->value)
          muscleIssue(v->where, m.name, "Vmax = " + num(v->value) + " differs from max_contraction_velocity = " +
                                            num(vmax.value) + "; used Vmax (Thelen's maximum contraction velocity)");
        p.max_contraction_velocity = v->value;
      }
      if (const SimmValue* v = dynamic("Vmax0"))
        if (v->value != p.max_contraction_velocity)
          muscleIssue(v->where, m.name,
                      "Vmax0 = " + num(v->value) + " (maximum contraction velocity at low activation) differs from Vmax = " +
                          num(p.max_contraction_velocity) +
                          "; the native Thelen (2003) muscle has one activation-independent v_max, Vmax was used");
      if (const SimmValue* v = dynamic("damping"))
        if (v->value != 0)
          muscleIssue(v->where, m.name, "damping = " + num(v->value) +
                                            " (fibre damping) is not part of the native Thelen (2003) muscle; left out");
      for (int c = 0; c < 4; ++c)
        if (resolveCurve(m, def, c))
          muscleNote(m.name, std::string("muscle_model 9 (Thelen 2003) uses its parametric curves; the ") + kSimmCurveNames[c] +
                                 " table (used by SIMM's static tools only) is not kept");
    } else {
      // Schutte (4) and Delp (1, 2): curve-based Hill models; native Thelen (2003) curves
      consumed.insert("timescale");
      consumed.insert("activation1");
      consumed.insert("activation2");
      consumed.insert("damping");
      const SimmValue* ts = dynamic("timescale");
      const SimmValue* a1 = dynamic("activation1");
      const SimmValue* a2 = dynamic("activation2");
      // OpenSim's Schutte1993Muscle_Deprecated defaults where SIMM leaves them undefined
      const double timescale = ts ? ts->value : 0.1, c1 = a1 ? a1->value : 7.667, c2 = a2 ? a2->value : 1.459854;
      if (!(timescale > 0) || !(c2 > 0) || !(c1 + c2 > 0))
        throw InputError(ts ? ts->where : m.where, e,
                         "timescale = " + num(timescale) + ", activation1 = " + num(c1) + ", activation2 = " + num(c2) +
                             ": the activation time constants timescale/(activation1 + activation2) and "
                             "timescale/activation2 must be positive");
      p.activation_law = ActivationLaw::Paper2005;
      p.activation_time_constant = timescale / (c1 + c2);
      p.deactivation_time_constant = timescale / c2;
      if (!a1 || !a2 || !ts)
        muscleNote(m.name, std::string("timescale/activation1/activation2 not all given; OpenSim's Schutte defaults ") +
                               "(0.1, 7.667, 1.459854) used for the missing ones");
      muscleIssue(ts ? ts->where : m.where, m.name,
                  "SIMM muscle_model " + std::to_string(model) +
                      " activation, da/dt = (u - a)(activation1 u + activation2)/timescale, is approximated by "
                      "the paper's law with the same time constants at u = 1 and u = 0 (tau_a = " +
                      num(p.activation_time_constant) + " s, tau_d = " + num(p.deactivation_time_constant) +
                      " s); in between the two differ");
      if (const SimmValue* d = dynamic("damping"))
        if (d->value != 0)
          muscleIssue(d->where, m.name, "damping = " + num(d->value) + " (Schutte's fibre damping) is not represented");
      for (int c = 0; c < 4; ++c) compareCurve(m, def, c);
    }
    if (const SimmValue* v = dynamic("mass"))
      if (v->value != 0)
        muscleIssue(v->where, m.name, "mass = " + num(v->value) + " (muscle mass) is not represented");
    for (const auto* source : {&m.dynamic, def ? &def->dynamic : nullptr}) {
      if (!source) continue;
      for (const auto& [key, v] : *source) {
        if (consumed.count(key) || (source != &m.dynamic && m.dynamic.count(key))) continue;
        if (key == "mass") continue;
        muscleIssue(v.where, m.name, "dynamic parameter " + key + " = " + num(v.value) +
                                         " has no counterpart in the native muscle; left out");
      }
    }
    if (m.has_excitation) muscleNote(m.name, "excitation patterns are scenario input, not model content; not kept");

    return muscle;
  }

  PathPoint buildPoint(const SimmMuscle& m, size_t i) {
    const SimmPathPoint& sp = m.points[i];
    const std::string e = simmElement("muscle", m.name);
    const std::string which = "path point " + std::to_string(i + 1);
    PathPoint p;
    p.name = m.name + "-P" + std::to_string(i + 1);
    p.source = sp.where;
    if (!m_segment_index.count(sp.segment))
      throw InputError(sp.where, e, which + ": segment " + quote(sp.segment) + " is not defined in the joint file");
    if (m_dropped_segments.count(sp.segment))
      throw InputError(sp.where, e, which + ": segment " + quote(sp.segment) + " was left out (not connected to ground)");
    p.body = bodyName(sp.segment);
    bool moving = false;
    for (int a = 0; a < 3; ++a) {
      const SimmDof& c = sp.coordinates[a];
      if (!c.is_function) {
        p.location[a] = c.constant * m_length;
        continue;
      }
      moving = true;
      requireUsedGencoord(c.gencoord, sp.where, e, which);
      const SimmFunction& f = muscleFunction(c.function, sp.where, e);
      p.moving_coordinate[a] = c.gencoord;
      p.moving_function[a] = convertFunction(f, gencoordScale(c.gencoord), m_length, e + " " + which);
      p.location[a] = p.moving_function[a].calcValue(0.0);
    }
    p.kind = moving ? PathPointKind::Moving : PathPointKind::Fixed;
    if (sp.via) {
      requireUsedGencoord(sp.range_gencoord, sp.where, e, which);
      if (moving) {
        issue(sp.where, e, which + " is both a moving point and a via point (range " + sp.range_gencoord +
                               "); a native point is one or the other; kept as a moving point that is always active");
      } else {
        p.kind = PathPointKind::Via;
        p.coordinate = sp.range_gencoord;
        const double scale = gencoordScale(sp.range_gencoord);
        p.range_min = sp.range_min * scale;
        p.range_max = sp.range_max * scale;
      }
    }
    return p;
  }

  void requireUsedGencoord(const std::string& name, const SourceLocation& where, const std::string& e,
                           const std::string& which) {
    const auto it = m_gencoords.find(name);
    if (it == m_gencoords.end())
      throw InputError(where, e, which + ": gencoord " + quote(name) + " is not defined in the joint file");
    if (!it->second.used)
      throw InputError(where, e, which + ": gencoord " + quote(name) + " moves no joint (it was left out)");
  }

  /// The curve a muscle uses (own, else the default muscle's), as a function table.
  std::optional<SimmFunction> resolveCurve(const SimmMuscle& m, const SimmMuscle* def, int c) {
    const SimmCurve* curve = m.curves[c].given ? &m.curves[c] : (def && def->curves[c].given ? &def->curves[c] : nullptr);
    if (!curve) return std::nullopt;
    if (curve->function >= 0) return muscleFunction(curve->function, curve->where, simmElement("muscle", m.name));
    SimmFunction f;
    f.number = -1;
    f.type = SimmFunction::Type::NaturalCubic;
    f.x = curve->x;
    f.y = curve->y;
    f.where = curve->where;
    return f;
  }

  void compareCurve(const SimmMuscle& m, const SimmMuscle* def, int c) {
    const std::optional<SimmFunction> table = resolveCurve(m, def, c);
    if (!table) {
      muscleNote(m.name, std::string(kSimmCurveNames[c]) + " not given; the native Thelen (2003) curve is used");
      return;
    }
    // the deviation of this table from the native curve (cached per table)
    std::string key = std::to_string(c) + ":";
    for (size_t i = 0; i < table->x.size(); ++i) key += num(table->x[i]) + "," + num(table->y[i]) + ";";
    auto it = m_curve_deviation.find(key);
    if (it == m_curve_deviation.end()) {
      const Function f = table->x.size() == 2
                             ? convertFunction(*table, 1.0, 1.0, "curve")
                             : (table->type == SimmFunction::Type::Linear ? Function::piecewiseLinear(table->x, table->y, table->where)
                                                                          : Function::simmSpline(table->x, table->y, table->where));
      const Thelen2003Curves thelen{ThelenCurveParameters{}};
      // physiological ranges: tendon strain to F_iso, fibre lengths of the plateau and
      // passive rise, velocities from -v_max to v_max
      const double lo[4] = {0.0, 0.5, 1.0, -1.0};
      const double hi[4] = {ThelenCurveParameters{}.tendon_strain_at_max_force, 1.5, 1.0 + ThelenCurveParameters{}.fiber_strain_at_max_passive, 1.0};
      double worst = 0, at = lo[c];
      constexpr int kSamples = 200;
      for (int s = 0; s <= kSamples; ++s) {
        const double x = lo[c] + (hi[c] - lo[c]) * s / kSamples;
        double native = 0;
        switch (c) {
          case 0: native = thelen.calcTendonForceLength(1.0 + x).value; break;
          case 1: native = thelen.calcActiveForceLength(x).value; break;
          case 2: native = thelen.calcPassiveForceLength(x).value; break;
          case 3: native = thelen.calcForceVelocity(x, 1.0).value; break;
        }
        const double d = std::fabs(f.calcValue(x) - native);
        if (d > worst) {
          worst = d;
          at = x;
        }
      }
      it = m_curve_deviation.emplace(key, std::make_pair(worst, at)).first;
    }
    const auto [worst, at] = it->second;
    static const char* kAbscissa[4] = {"tendon strain", "l/l_opt", "l/l_opt", "v/v_max"};
    const std::string where = table->number >= 0 ? "f" + std::to_string(table->number) : "inline table";
    const std::string message = std::string(kSimmCurveNames[c]) + " (" + where +
                                ") differs from the native Thelen (2003) curve by up to " + num(std::round(worst * 1e4) / 1e4) +
                                " (normalised force, at " + kAbscissa[c] + " = " + num(std::round(at * 1e4) / 1e4) +
                                "); the native curve is used";
    if (worst > kCurveTolerance) muscleIssue(table->where, m.name, message);
    else muscleNote(m.name, std::string(kSimmCurveNames[c]) + " agrees with the native Thelen (2003) curve within " + num(kCurveTolerance));
  }

  void summary() {
    std::map<std::string, int> ignored = m_jnt.ignored;
    if (m_msl)
      for (const auto& [k, n] : m_msl->ignored) ignored[k] += n;
    if (!ignored.empty()) {
      std::string list;
      for (const auto& [k, n] : ignored) list += (list.empty() ? "" : ", ") + k + " x" + std::to_string(n);
      note("display, bone, IK-solver and other non-mechanical SIMM content skipped: " + list);
    }
    for (const SimmPreprocessed* pre : {&m_jnt.preprocessed, m_msl ? &m_msl->preprocessed : nullptr}) {
      if (!pre) continue;
      const std::string file = pre->files.empty() ? "" : pre->files.front();
      if (!pre->condition_macros.empty()) {
        std::string list;
        for (const auto& [name, v] : pre->condition_macros) list += (list.empty() ? "" : ", ") + name + "=" + v;
        note(file + ": preprocessor conditionals were decided by " + list);
      }
      if (pre->rounded_expressions > 0)
        note(file + ": " + std::to_string(pre->rounded_expressions) +
             " {expression} values were rounded to six decimals, as SIMM does");
      for (size_t i = 1; i < pre->files.size(); ++i) note(file + ": included " + pre->files[i]);
    }
    for (const std::string& n : m_jnt.notes) note(n);
    if (m_msl)
      for (const std::string& n : m_msl->notes) note(n);
    if (m_msl && !m_msl->muscles.empty())
      note(m_msl->path + ": " + std::to_string(m_msl->muscles.size()) +
           " muscles converted to the native Thelen (2003) family with elastic tendons (the native format has "
           "no tabulated curves)");
  }

  enum class JointStatus { Pending, Forward, Reversed, Dropped };

  const SimmJointFile& m_jnt;
  const SimmMuscleFile* m_msl;
  const ConvertOptions& m_options;
  ConversionReport& m_report;
  ModelData m_data;
  double m_length = 1.0;
  std::string m_ground;
  std::map<std::string, size_t> m_segment_index;
  std::set<std::string> m_dropped_segments;
  std::vector<JointStatus> m_joint_status;
  std::map<std::string, GencoordInfo> m_gencoords;
  std::map<std::string, bool> m_owner_is_identity;
  std::set<int> m_msl_overrides, m_gcv_reported, m_step_reported;
  std::vector<std::string> m_massless;
  bool m_kinematic = false;
  double m_placeholder_mass = kSimmPlaceholderMass, m_placeholder_inertia = kSimmPlaceholderInertia;
  std::map<std::string, double> m_body_mass;
  std::map<std::string, const SimmWrapObject*> m_wrap_objects;
  std::map<std::string, Aggregate> m_aggregates, m_note_aggregates;
  std::vector<std::string> m_aggregate_order, m_note_order;
  std::map<std::string, std::pair<double, double>> m_curve_deviation;
};

}  // namespace

ModelData buildSimmModel(const SimmJointFile& joints, const SimmMuscleFile* muscles, const ConvertOptions& options,
                         ConversionReport& report) {
  return Builder(joints, muscles, options, report).build();
}

}  // namespace myospace
