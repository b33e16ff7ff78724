// SIMM bothlegs: BothLegs.jnt + BothLegs.msl converted by convertSimm() agree with
// BothLegs.osim, the OpenSim model they were exported from (OpenSim 1.9, SimmFileWriter).
//
// The .osim is read here by a minimal, independent reader (tinyxml2; only what BothLegs
// uses: Body, CustomJoint with frames and SpatialTransform, LinearFunction, Constant,
// NaturalCubicSpline = SimmSpline, CoordinateCouplerConstraint, Schutte1993Muscle with
// PathPoint and ConditionalPathPoint) straight into a native model, so the comparison does
// not go through the SIMM converter's order/axis logic.
//
// Known, named differences between the two files (simm-format.md section 8 and SOURCE.txt):
// - SimmFileWriter printed joint-file numbers with C "%lf" (six decimals) in SIMM units
//   (degrees for angles and for spline abscissae of rotational gencoords), the .osim has
//   eight decimals in radians. The reference model therefore rounds the .osim's numbers as
//   the writer did; with that, transforms agree to 1e-9. Without it they differ by the
//   rounding (about 1e-6), which is checked too.
// - All segments have mass 0 in both files; native bodies get the placeholder mass.
// - clamped: the .jnt says yes, the .osim false.
// - activation1/activation2/damping and the force-velocity curve are in the .osim muscles
//   but were not written to the .msl.
// - The patella's coupled coordinates are named after the .jnt dof (tp_r1) by the
//   converter and tp_r3 in the .osim (the writer renumbered the rotation); compared by role.

#include <tinyxml2.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "convert/convert.h"
#include "convert/simm_build.h"
#include "convert/simm_files.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// the task's agreement tolerances: transforms 1e-9 m / 1e-9 rad, paths 1e-6 m
constexpr double kPoseTolerance = 1e-9;
constexpr double kPathTolerance = 1e-6;
// without emulating the writer's six decimals: each printed number is off by <= 5e-7 in
// SIMM units; chained over up to five joints (and degrees -> radians) the poses stay
// within this bound
constexpr double kUnroundedPoseBound = 2e-5;
// muscle parameters: the .osim has eight decimals, the .msl twelve
constexpr double kParameterTolerance = 5e-9;
constexpr int kPoses = 20;
constexpr double kDegree = kPi / 180.0;

const char* const kJnt = "models/simm/bothlegs/BothLegs.jnt";
const char* const kMsl = "models/simm/bothlegs/BothLegs.msl";
const char* const kOsim = "models/simm/bothlegs/BothLegs.osim";

// what SimmFileWriter's "%lf" leaves of a number
double printed(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%f", v);
  return std::strtod(text, nullptr);
}

std::vector<double> numbers(const tinyxml2::XMLElement* e) {
  std::vector<double> v;
  if (!e || !e->GetText()) return v;
  std::istringstream in(e->GetText());
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

double number(const tinyxml2::XMLElement* parent, const char* child) {
  const std::vector<double> v = numbers(parent->FirstChildElement(child));
  REQUIRE(v.size() == 1);
  return v[0];
}

Vec3 vec3(const tinyxml2::XMLElement* parent, const char* child) {
  const std::vector<double> v = numbers(parent->FirstChildElement(child));
  REQUIRE(v.size() == 3);
  return Vec3(v[0], v[1], v[2]);
}

std::string text(const tinyxml2::XMLElement* parent, const char* child) {
  const tinyxml2::XMLElement* e = parent->FirstChildElement(child);
  if (!e || !e->GetText()) return "";
  std::istringstream in(e->GetText());
  std::string s;
  in >> s;
  return s;
}

struct Rounding {
  bool enabled = true;
  double length(double v) const { return enabled ? printed(v) : v; }
  double angle(double v) const { return enabled ? printed(v / kDegree) * kDegree : v; }
};

// a function of an .osim <function> (or coupled_coordinates_function) element; x in the
// coordinate's unit, y in the axis' unit (rotational flags choose the writer's rounding)
Function readFunction(const tinyxml2::XMLElement* holder, bool x_rotational, bool y_rotational, const Rounding& r) {
  const tinyxml2::XMLElement* f = holder->FirstChildElement();
  REQUIRE(f != nullptr);
  const std::string kind = f->Name();
  if (kind == "Constant") return Function::constant(y_rotational ? r.angle(number(f, "value")) : r.length(number(f, "value")));
  if (kind == "LinearFunction") {
    const std::vector<double> c = numbers(f->FirstChildElement("coefficients"));
    REQUIRE(c.size() == 2);
    return Function::linear(c[0], c[1]);
  }
  REQUIRE(kind == "NaturalCubicSpline");  // OpenSim 1.9's name of SIMM's spline (SimmSpline)
  std::vector<double> x = numbers(f->FirstChildElement("x")), y = numbers(f->FirstChildElement("y"));
  for (double& v : x) v = x_rotational ? r.angle(v) : r.length(v);
  for (double& v : y) v = y_rotational ? r.angle(v) : r.length(v);
  if (x.size() == 2) {
    const double slope = (y[1] - y[0]) / (x[1] - x[0]);
    return Function::linear(slope, y[0] - slope * x[0]);
  }
  return Function::simmSpline(x, y);
}

struct OsimMuscle {
  double max_force = 0, optimal_fiber_length = 0, tendon_slack_length = 0, pennation = 0, vmax = 0;
  double activation1 = 0, activation2 = 0, damping = 0;
  bool has_force_velocity_curve = false;
};

struct OsimReference {
  ModelData data;
  std::map<std::string, double> raw_mass;
  std::map<std::string, bool> raw_clamped;
  std::map<std::string, OsimMuscle> muscles;
};

// The .osim as a native model (masses replaced by the converter's placeholder so that a
// Skeleton can be built; poses and paths do not depend on masses).
OsimReference readOsim(const std::string& path, const Rounding& r) {
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile(path.c_str()) == tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* model = doc.FirstChildElement("OpenSimDocument")->FirstChildElement("Model");
  REQUIRE(model != nullptr);
  OsimReference ref;
  ModelData& d = ref.data;
  d.name = model->Attribute("name");
  std::map<std::string, bool> rotational;  // coordinate -> motion
  const tinyxml2::XMLElement* bodies = model->FirstChildElement("BodySet")->FirstChildElement("objects");
  // coordinate motions first (functions' abscissae need them)
  for (const auto* b = bodies->FirstChildElement("Body"); b; b = b->NextSiblingElement("Body")) {
    const auto* joint = b->FirstChildElement("Joint");
    const auto* custom = joint ? joint->FirstChildElement("CustomJoint") : nullptr;
    if (!custom) continue;
    const auto* coords = custom->FirstChildElement("CoordinateSet")->FirstChildElement("objects");
    for (const auto* c = coords->FirstChildElement("Coordinate"); c; c = c->NextSiblingElement("Coordinate"))
      rotational[c->Attribute("name")] = text(c, "motion_type") == "rotational";
  }
  for (const auto* b = bodies->FirstChildElement("Body"); b; b = b->NextSiblingElement("Body")) {
    const std::string name = b->Attribute("name");
    ref.raw_mass[name] = number(b, "mass");
    if (name == "ground") continue;
    Body body;
    body.name = name;
    body.mass = kSimmKinematicPlaceholderMass;
    body.inertia_moments = Vec3::Constant(kSimmKinematicPlaceholderInertia);
    d.bodies.push_back(body);
    const auto* custom = b->FirstChildElement("Joint")->FirstChildElement("CustomJoint");
    REQUIRE(custom != nullptr);
    REQUIRE(text(custom, "reverse") == "false");
    Joint j;
    j.name = custom->Attribute("name");
    j.kind = JointKind::Custom;
    j.parent_body = text(custom, "parent_body");
    j.child_body = name;
    const Vec3 lp = vec3(custom, "location_in_parent"), lc = vec3(custom, "location");
    for (int i = 0; i < 3; ++i) {
      j.frame_in_parent.position[i] = r.length(lp[i]);
      j.frame_in_child.position[i] = r.length(lc[i]);
    }
    j.frame_in_parent.orientation = vec3(custom, "orientation_in_parent");
    j.frame_in_child.orientation = vec3(custom, "orientation");
    const auto* coords = custom->FirstChildElement("CoordinateSet")->FirstChildElement("objects");
    for (const auto* c = coords->FirstChildElement("Coordinate"); c; c = c->NextSiblingElement("Coordinate")) {
      Coordinate k;
      k.name = c->Attribute("name");
      k.motion = rotational[k.name] ? MotionType::Rotational : MotionType::Translational;
      const std::vector<double> range = numbers(c->FirstChildElement("range"));
      k.range_min = rotational[k.name] ? r.angle(range[0]) : r.length(range[0]);
      k.range_max = rotational[k.name] ? r.angle(range[1]) : r.length(range[1]);
      k.default_value = number(c, "default_value");
      ref.raw_clamped[k.name] = text(c, "clamped") == "true";
      j.coordinates.push_back(k);
    }
    int index = 0;
    const auto* st = custom->FirstChildElement("SpatialTransform");
    for (const auto* a = st->FirstChildElement("TransformAxis"); a; a = a->NextSiblingElement("TransformAxis"), ++index) {
      REQUIRE(index < 6);
      SpatialAxis& axis = j.spatial[index];
      Vec3 v = vec3(a, "axis");
      for (int i = 0; i < 3; ++i) v[i] = r.length(v[i]);  // axis components printed with %lf too
      axis.axis = v.normalized();
      axis.coordinate = text(a, "coordinates");
      const bool x_rot = axis.coordinate.empty() ? false : rotational[axis.coordinate];
      axis.function = readFunction(a->FirstChildElement("function"), x_rot, index < 3, r);
    }
    d.joints.push_back(j);
  }
  const auto* constraints = model->FirstChildElement("ConstraintSet")->FirstChildElement("objects");
  for (const auto* c = constraints->FirstChildElement("CoordinateCouplerConstraint"); c;
       c = c->NextSiblingElement("CoordinateCouplerConstraint")) {
    CoordinateCouplerConstraint k;
    k.name = c->Attribute("name");
    k.independent = text(c, "independent_coordinate_names");
    k.dependent = text(c, "dependent_coordinate_name");
    k.function = readFunction(c->FirstChildElement("coupled_coordinates_function"), rotational[k.independent],
                              rotational[k.dependent], r);
    d.couplers.push_back(k);
  }
  const auto* forces = model->FirstChildElement("ForceSet")->FirstChildElement("objects");
  for (const auto* m = forces->FirstChildElement("Schutte1993Muscle"); m; m = m->NextSiblingElement("Schutte1993Muscle")) {
    Muscle muscle;
    muscle.name = m->Attribute("name");
    const auto* points = m->FirstChildElement("GeometryPath")->FirstChildElement("PathPointSet")->FirstChildElement("objects");
    for (const auto* p = points->FirstChildElement(); p; p = p->NextSiblingElement()) {
      PathPoint point;
      point.name = p->Attribute("name");
      point.body = text(p, "body");
      point.location = vec3(p, "location");
      if (std::string(p->Name()) == "ConditionalPathPoint") {
        point.kind = PathPointKind::Via;
        point.coordinate = text(p, "coordinate");
        const std::vector<double> range = numbers(p->FirstChildElement("range"));
        point.range_min = std::min(range[0], range[1]);
        point.range_max = std::max(range[0], range[1]);
      } else {
        REQUIRE(std::string(p->Name()) == "PathPoint");
      }
      muscle.path.points.push_back(point);
    }
    OsimMuscle o;
    o.max_force = number(m, "max_isometric_force");
    o.optimal_fiber_length = number(m, "optimal_fiber_length");
    o.tendon_slack_length = number(m, "tendon_slack_length");
    o.pennation = number(m, "pennation_angle");
    o.vmax = number(m, "max_contraction_velocity");
    o.activation1 = number(m, "activation1");
    o.activation2 = number(m, "activation2");
    o.damping = number(m, "damping");
    o.has_force_velocity_curve = m->FirstChildElement("force_velocity_curve") != nullptr;
    ref.muscles[muscle.name] = o;
    muscle.parameters.max_isometric_force = o.max_force;
    muscle.parameters.optimal_fiber_length = o.optimal_fiber_length;
    muscle.parameters.tendon_slack_length = o.tendon_slack_length;
    muscle.parameters.pennation_angle_at_optimal = o.pennation;
    d.muscles.push_back(muscle);
  }
  return ref;
}

ModelData convertBothLegs(ConversionReport& report) {
  ConvertOptions options;
  options.lenient = true;  // all segments are massless (see the file comment)
  return convertSimm(myospace::test::sharedPath(kJnt), myospace::test::sharedPath(kMsl), options, &report);
}

// q for a model: independent coordinates from `values`, dependent ones from the couplers
VectorX poseQ(const Model& model, const Skeleton& skeleton, const std::map<std::string, double>& values) {
  VectorX q = skeleton.defaultQ();
  std::map<std::string, double> all = values;
  for (const CoordinateCouplerConstraint& k : model.data().couplers) all[k.dependent] = k.function.calcValue(values.at(k.independent));
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const auto it = all.find(model.coordinateNames()[c]);
    REQUIRE(it != all.end());
    q[skeleton.coordinateQIndex(c)] = it->second;
  }
  return q;
}

// angle of a^T b, accurate for small angles (quaternion vector part, not acos of the trace)
double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(Eigen::Matrix3d(a.transpose() * b))).angle();
}

struct Comparison {
  double position = 0, rotation = 0, length = 0, moment_arm = 0;
  int bodies = 0, muscles = 0, moment_arms = 0;
};

Comparison compare(const Model& converted, const Model& reference, int poses) {
  Skeleton sc(converted), sr(reference);
  MusclePaths pc(sc), pr(sr);
  std::set<std::string> dependent;
  for (const CoordinateCouplerConstraint& k : reference.data().couplers) dependent.insert(k.dependent);
  std::vector<int> independent;
  for (int c = 0; c < reference.numCoordinates(); ++c)
    if (!dependent.count(reference.coordinateNames()[c])) independent.push_back(c);
  std::mt19937 random(20260001);
  Comparison out;
  for (int pose = 0; pose < poses; ++pose) {
    std::map<std::string, double> values;
    for (int c : independent) {
      const Coordinate& k = reference.coordinate(c);
      values[k.name] = std::uniform_real_distribution<double>(k.range_min, k.range_max)(random);
    }
    sc.setState(poseQ(converted, sc, values), VectorX::Zero(sc.nu()));
    sr.setState(poseQ(reference, sr, values), VectorX::Zero(sr.nu()));
    REQUIRE(sc.calcConstraintErrors().cwiseAbs().maxCoeff() < 1e-12);
    for (int b = 1; b <= static_cast<int>(reference.bodies().size()); ++b) {
      const int bc = converted.findBodyIndex(reference.bodies()[b - 1].name);
      REQUIRE(bc > 0);
      const BodyPose a = sc.bodyPose(bc), e = sr.bodyPose(b);
      out.position = std::max(out.position, (a.p_GB - e.p_GB).norm());
      out.rotation = std::max(out.rotation, rotationAngle(a.R_GB, e.R_GB));
      ++out.bodies;
    }
    pc.updatePositions();
    pr.updatePositions();
    for (int m = 0; m < static_cast<int>(reference.muscles().size()); ++m) {
      const int mc = converted.findMuscleIndex(reference.muscles()[m].name);
      REQUIRE(mc >= 0);
      out.length = std::max(out.length, std::fabs(pc.getLengths()[mc] - pr.getLengths()[m]));
      ++out.muscles;
      for (int c : independent) {
        const int cc = converted.findCoordinateIndex(reference.coordinateNames()[c]);
        REQUIRE(cc >= 0);
        out.moment_arm = std::max(out.moment_arm, std::fabs(pc.getMomentArm(mc, cc) - pr.getMomentArm(m, c)));
        ++out.moment_arms;
      }
    }
  }
  return out;
}

}  // namespace

TEST_CASE("BothLegs.jnt and .msl reproduce BothLegs.osim's joint transforms, muscle lengths and moment arms") {
  MYO_REQUIRE_SHARED(kOsim);
  ConversionReport report;
  const Model converted(convertBothLegs(report));
  const OsimReference reference = readOsim(myospace::test::sharedPath(kOsim), Rounding{});
  const Model osim(reference.data);
  REQUIRE(converted.bodies().size() == 13);
  REQUIRE(converted.joints().size() == 13);
  REQUIRE(converted.muscles().size() == 93);
  REQUIRE(converted.data().couplers.size() == 8);
  REQUIRE(converted.numCoordinates() == 25);

  const Comparison c = compare(converted, osim, kPoses);
  INFO("max body position difference " << c.position << " m, rotation " << c.rotation << " rad over " << c.bodies
                                       << " body poses; muscle length " << c.length << " m over " << c.muscles
                                       << ", moment arm " << c.moment_arm << " m over " << c.moment_arms);
  CHECK(c.bodies == kPoses * 13);
  CHECK(c.muscles == kPoses * 93);
  CHECK(c.position < kPoseTolerance);
  CHECK(c.rotation < kPoseTolerance);
  CHECK(c.length < kPathTolerance);
  CHECK(c.moment_arm < kPathTolerance);
}

TEST_CASE("BothLegs without emulating the writer's six decimals differs from the .osim only by that rounding") {
  MYO_REQUIRE_SHARED(kOsim);
  ConversionReport report;
  const Model converted(convertBothLegs(report));
  Rounding none;
  none.enabled = false;
  const Model osim(readOsim(myospace::test::sharedPath(kOsim), none).data);
  const Comparison c = compare(converted, osim, kPoses);
  INFO("unrounded: position " << c.position << " m, rotation " << c.rotation << " rad, length " << c.length
                              << " m, moment arm " << c.moment_arm << " m");
  // the rounding is visible (so the emulation above matters) but bounded by it
  CHECK(c.position > kPoseTolerance);
  CHECK(c.position < kUnroundedPoseBound);
  CHECK(c.rotation < kUnroundedPoseBound);
  CHECK(c.length < kUnroundedPoseBound);
}

TEST_CASE("BothLegs muscle parameters agree with the .osim, and the known differences are as documented") {
  MYO_REQUIRE_SHARED(kOsim);
  ConversionReport report;
  const ModelData converted = convertBothLegs(report);
  const OsimReference reference = readOsim(myospace::test::sharedPath(kOsim), Rounding{});
  REQUIRE(converted.muscles.size() == reference.muscles.size());
  int via_points = 0;
  for (const Muscle& m : converted.muscles) {
    INFO(m.name);
    REQUIRE(reference.muscles.count(m.name) == 1);
    const OsimMuscle& o = reference.muscles.at(m.name);
    const MuscleParameters& p = m.parameters;
    CHECK(std::fabs(p.max_isometric_force - o.max_force) < kParameterTolerance * std::max(1.0, o.max_force));
    CHECK(std::fabs(p.optimal_fiber_length - o.optimal_fiber_length) < kParameterTolerance);
    CHECK(std::fabs(p.tendon_slack_length - o.tendon_slack_length) < kParameterTolerance);
    CHECK(std::fabs(p.pennation_angle_at_optimal - o.pennation) < kParameterTolerance);
    CHECK(p.max_contraction_velocity == o.vmax);
    // named difference: activation1/2 and damping were not written to the .msl, so the
    // converter used OpenSim's Schutte defaults (7.667, 1.459854) with timescale 0.1
    CHECK(o.activation1 == 0.01);
    CHECK(o.activation2 == 0.04);
    CHECK(p.activation_time_constant == Approx(0.1 / (7.667 + 1.459854)).epsilon(1e-12));
    CHECK(p.deactivation_time_constant == Approx(0.1 / 1.459854).epsilon(1e-12));
    // named difference: the .osim muscles carry a force-velocity curve, the .msl has none
    CHECK(o.has_force_velocity_curve);
    CHECK(p.family == MuscleFamily::Thelen2003);
    for (const PathPoint& point : m.path.points) via_points += point.kind == PathPointKind::Via ? 1 : 0;
  }
  CHECK(via_points == 16);
}

TEST_CASE("BothLegs bodies: masses, mass centres and inertias agree with the .osim (all zero; placeholders named)") {
  MYO_REQUIRE_SHARED(kOsim);
  std::vector<std::string> warnings;
  const SimmJointFile jnt = readSimmJointFile(myospace::test::sharedPath(kJnt), false, warnings);
  const OsimReference reference = readOsim(myospace::test::sharedPath(kOsim), Rounding{});
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile(myospace::test::sharedPath(kOsim).c_str()) == tinyxml2::XML_SUCCESS);
  int compared = 0;
  for (const SimmSegment& s : jnt.segments) {
    INFO(s.name);
    REQUIRE(reference.raw_mass.count(s.name) == 1);
    CHECK(s.mass == reference.raw_mass.at(s.name));
    CHECK(s.mass_center.isZero());
    CHECK(s.inertia.isZero());
    ++compared;
  }
  CHECK(compared == 14);
  // inertias in the .osim: every inertia_* is zero too
  int inertia_values = 0;
  for (const auto* e = doc.RootElement()->FirstChildElement("Model")->FirstChildElement("BodySet")
                           ->FirstChildElement("objects")->FirstChildElement("Body");
       e; e = e->NextSiblingElement("Body"))
    for (const char* k : {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"}) {
      CHECK(number(e, k) == 0.0);
      ++inertia_values;
    }
  CHECK(inertia_values == 14 * 6);
  // named difference: native bodies need mass > 0, so the converted model has placeholders,
  // and the report says so (a warning: a kinematic model, every segment massless)
  ConversionReport report;
  const ModelData converted = convertBothLegs(report);
  for (const Body& b : converted.bodies) CHECK(b.mass == kSimmKinematicPlaceholderMass);
  bool placeholder_warned = false;
  for (const std::string& w : report.warnings) placeholder_warned |= w.find("kinematic SIMM model") != std::string::npos;
  CHECK(placeholder_warned);
}

TEST_CASE("BothLegs coordinates: ranges and defaults agree with the .osim; clamped differs as documented") {
  MYO_REQUIRE_SHARED(kOsim);
  ConversionReport report;
  const Model converted(convertBothLegs(report));
  const OsimReference reference = readOsim(myospace::test::sharedPath(kOsim), Rounding{});
  const Model osim(reference.data);
  std::set<std::string> dependent;
  for (const CoordinateCouplerConstraint& k : reference.data.couplers) dependent.insert(k.dependent);
  int compared = 0;
  for (int c = 0; c < osim.numCoordinates(); ++c) {
    const Coordinate& e = osim.coordinate(c);
    if (dependent.count(e.name)) continue;
    INFO(e.name);
    const int cc = converted.findCoordinateIndex(e.name);
    REQUIRE(cc >= 0);
    const Coordinate& a = converted.coordinate(cc);
    CHECK(a.motion == e.motion);
    CHECK(std::fabs(a.range_min - e.range_min) < kPoseTolerance);
    CHECK(std::fabs(a.range_max - e.range_max) < kPoseTolerance);
    CHECK(a.default_value == e.default_value);
    CHECK(a.clamped);                            // .jnt: clamped yes
    CHECK_FALSE(reference.raw_clamped.at(e.name));  // .osim: clamped false
    ++compared;
  }
  CHECK(compared == 17);
  // the 8 patella couplers: same independent coordinate and the same function values
  REQUIRE(converted.data().couplers.size() == reference.data.couplers.size());
  for (const CoordinateCouplerConstraint& k : reference.data.couplers) {
    // tp_r3 (osim) is the .jnt's tp r1 (the writer renumbered the patella rotation)
    std::string name = k.dependent;
    if (name == "tp_r3") name = "tp_r1";
    if (name == "ltp_r3") name = "ltp_r1";
    bool found = false;
    for (const CoordinateCouplerConstraint& a : converted.data().couplers) {
      if (a.dependent != name) continue;
      found = true;
      CHECK(a.independent == k.independent);
      for (double x = -2.0; x <= 0.0; x += 0.25) CHECK(std::fabs(a.function.calcValue(x) - k.function.calcValue(x)) < kPoseTolerance);
    }
    CHECK(found);
  }
}

TEST_CASE("BothLegs.osim imported by convertOsim agrees with the SIMM conversion up to the .jnt's six decimals") {
  MYO_REQUIRE_SHARED(kOsim);
  ConversionReport simm_report, osim_report;
  const Model converted(convertBothLegs(simm_report));
  ConvertOptions options;
  options.lenient = true;
  ModelData osim_data = convertOsim(myospace::test::sharedPath(kOsim), options, &osim_report);
  // the OpenSim importer's own choice for massless bodies is not under test here
  for (Body& b : osim_data.bodies)
    if (!(b.mass > 0)) {
      b.mass = kSimmKinematicPlaceholderMass;
      b.inertia_moments = Vec3::Constant(kSimmKinematicPlaceholderInertia);
    }
  const Model imported(osim_data);
  const Comparison c = compare(converted, imported, kPoses);
  INFO("convertOsim vs convertSimm: position " << c.position << " m, rotation " << c.rotation << " rad, length "
                                             << c.length << " m, moment arm " << c.moment_arm << " m");
  CHECK(c.bodies == kPoses * 13);
  CHECK(c.muscles == kPoses * 93);
  CHECK(c.position < kUnroundedPoseBound);
  CHECK(c.rotation < kUnroundedPoseBound);
  CHECK(c.length < kUnroundedPoseBound);
  CHECK(c.moment_arm < kUnroundedPoseBound);
}
