/// @file model_xml.cpp
/// Native XML model format: reader (strict, line numbers kept) and writer (round-trip
/// numbers). The format is documented element by element in docs/model-format.md; the
/// mapping tables below are the single place where XML names meet struct fields, except a
/// muscle family's parameter element, which its family reads and writes
/// (muscle/muscle_family.h; lib/muscle/families/).

#include "io/model_xml.h"

#include <cstring>

#include "common/atomic_file.h"
#include "io/forces_xml.h"
#include "io/actuator_xml.h"
#include "io/probe_xml.h"
#include "io/wrap_xml.h"
#include "io/xml_reader.h"
#include "muscle/muscle_family.h"

namespace myospace {
namespace {

using xml::Element;

// ---------------------------------------------------------------------------------------
// mapping tables: enumeration words and numeric muscle parameters

const std::vector<std::pair<const char*, JointKind>> kJointKinds = {
    {"weld", JointKind::Weld},   {"pin", JointKind::Pin},       {"slider", JointKind::Slider},
    {"universal", JointKind::Universal}, {"ball", JointKind::Ball}, {"planar", JointKind::Planar},
    {"free", JointKind::Free},   {"custom", JointKind::Custom},
    {"scapulothoracic", JointKind::Scapulothoracic}, {"ellipsoid", JointKind::Ellipsoid}};
const std::vector<std::pair<const char*, MotionType>> kMotions = {
    {"rotational", MotionType::Rotational}, {"translational", MotionType::Translational},
    {"coupled", MotionType::Coupled}};
const std::vector<std::pair<const char*, ActivationLaw>> kActivationLaws = {
    {"thelen2003", ActivationLaw::Thelen2003}, {"paper2005", ActivationLaw::Paper2005},
    {"schutte1993", ActivationLaw::Schutte1993}};
const std::vector<std::pair<const char*, TendonModel>> kTendons = {
    {"elastic", TendonModel::Elastic}, {"stiff", TendonModel::Stiff}};
const std::vector<std::pair<const char*, PathInterpolation>> kInterpolations = {
    {"straight", PathInterpolation::Straight}, {"catmull_rom", PathInterpolation::CatmullRom}};

template <typename Enum>
const char* wordOf(const std::vector<std::pair<const char*, Enum>>& words, Enum value) {
  for (const auto& [word, v] : words)
    if (v == value) return word;
  MYO_DEMAND(false, "enumeration value missing from its XML table");
  return "";
}

template <typename Struct>
struct NumberField {
  const char* attribute;
  double Struct::*member;
};

// <muscle> attributes (required ones are listed in kRequiredMuscleFields)
const std::vector<NumberField<MuscleParameters>> kMuscleFields = {
    {"max_isometric_force", &MuscleParameters::max_isometric_force},
    {"optimal_fiber_length", &MuscleParameters::optimal_fiber_length},
    {"tendon_slack_length", &MuscleParameters::tendon_slack_length},
    {"pennation_angle_at_optimal", &MuscleParameters::pennation_angle_at_optimal},
    {"max_contraction_velocity", &MuscleParameters::max_contraction_velocity},
    {"activation_time_constant", &MuscleParameters::activation_time_constant},
    {"deactivation_time_constant", &MuscleParameters::deactivation_time_constant},
    {"minimum_activation", &MuscleParameters::minimum_activation},
    {"max_pennation_angle", &MuscleParameters::max_pennation_angle}};
}  // namespace

const std::vector<MuscleNumberAttribute>& muscleNumberAttributes() {
  static const std::vector<MuscleNumberAttribute> attributes = [] {
    std::vector<MuscleNumberAttribute> out;
    for (const NumberField<MuscleParameters>& f : kMuscleFields) out.push_back({f.attribute, f.member});
    return out;
  }();
  return attributes;
}

namespace {

const char* const kRequiredMuscleFields[] = {"max_isometric_force", "optimal_fiber_length",
                                             "tendon_slack_length"};

const char* const kAxisTags[6] = {"rotation1", "rotation2", "rotation3",
                                  "translation1", "translation2", "translation3"};

// built-in joint kinds fix the motion of each coordinate
MotionType builtInMotion(JointKind kind, int index) {
  switch (kind) {
    case JointKind::Slider: return MotionType::Translational;
    case JointKind::Planar: return index == 0 ? MotionType::Rotational : MotionType::Translational;
    case JointKind::Free: return index < 3 ? MotionType::Rotational : MotionType::Translational;
    default: return MotionType::Rotational;
  }
}

// ---------------------------------------------------------------------------------------
// reading

Function readFunctionOfKind(const Element& e) {
  const std::string tag = e.tag();
  if (tag == "constant") {
    e.allowAttributes({"value", "clamp"});
    return Function::constant(e.requireNumber("value"));
  }
  if (tag == "linear") {
    e.allowAttributes({"slope", "intercept", "clamp"});
    return Function::linear(e.requireNumber("slope"), e.number("intercept", 0.0));
  }
  if (tag == "polynomial") {
    e.allowAttributes({"coefficients", "clamp"});
    return Function::polynomial(e.requireNumbers("coefficients"));
  }
  e.allowAttributes({"x", "y", "clamp"});
  std::vector<double> x = e.requireNumbers("x"), y = e.requireNumbers("y");
  if (tag == "piecewise_linear") return Function::piecewiseLinear(std::move(x), std::move(y), e.where());
  if (tag == "natural_cubic_spline") return Function::naturalCubicSpline(std::move(x), std::move(y), e.where());
  return Function::simmSpline(std::move(x), std::move(y), e.where());
}

// a function element; `clamp="lo hi"`: the value's argument is clamped (Function::clampedArgument)
Function readFunction(const Element& e) {
  const Function f = readFunctionOfKind(e);
  if (!e.has("clamp")) return f;
  const std::vector<double> clamp = e.requireNumbers("clamp", 2);
  if (!(clamp[0] <= clamp[1])) e.fail("clamp = \"" + e.requireString("clamp") + "\": needs lo <= hi");
  return f.clampedArgument(clamp[0], clamp[1]);
}

// the single function child of `parent`; `fallback` when absent (or an error if null)
Function readFunctionChild(const Element& parent, const std::optional<Function>& fallback) {
  const std::vector<Element> children = parent.children(
      {"constant", "linear", "piecewise_linear", "natural_cubic_spline", "simm_spline", "polynomial"});
  if (children.size() > 1)
    throw InputError(children[1].where(), parent.label(),
                     "has more than one function (the first is <" + std::string(children[0].tag()) +
                         "> at line " + std::to_string(children[0].line()) + ")");
  if (children.empty()) {
    if (!fallback)
      parent.fail("needs a function child: one of <constant>, <linear>, <piecewise_linear>, "
                  "<natural_cubic_spline>, <simm_spline>, <polynomial>");
    return *fallback;
  }
  return readFunction(children[0]);
}

FrameOffset readFrame(const Element& e) {
  e.allowAttributes({"position", "orientation"});
  FrameOffset frame;
  frame.position = e.vec3("position", Vec3::Zero());
  frame.orientation = e.vec3("orientation", Vec3::Zero());
  return frame;
}

FrameOffset readOptionalFrame(const Element& parent, const char* tag) {
  const std::optional<Element> e = parent.optionalChild(tag);
  return e ? readFrame(*e) : FrameOffset{};
}

Body readBody(const Element& e) {
  e.allowAttributes({"name", "mass", "mass_center", "inertia", "inertia_products", "allow_nonphysical_inertia"});
  e.children({});
  Body b;
  b.source = e.where();
  b.name = e.requireString("name");
  b.mass = e.requireNumber("mass");
  b.mass_center = e.vec3("mass_center", Vec3::Zero());
  b.inertia_moments = e.requireVec3("inertia");
  b.inertia_products = e.vec3("inertia_products", Vec3::Zero());
  b.allow_nonphysical_inertia = e.boolean("allow_nonphysical_inertia", false);
  return b;
}

Coordinate readCoordinate(const Element& e, std::optional<MotionType>& motion) {
  e.allowAttributes({"name", "motion", "default_value", "default_speed", "range", "clamped", "locked"});
  e.children({});
  Coordinate c;
  c.source = e.where();
  c.name = e.requireString("name");
  if (e.has("motion")) motion = e.requireWord("motion", "a motion type", kMotions);
  c.default_value = e.number("default_value", 0.0);
  c.default_speed = e.number("default_speed", 0.0);
  if (e.has("range")) {
    const std::vector<double> range = e.requireNumbers("range", 2);
    c.range_min = range[0];
    c.range_max = range[1];
  }
  c.clamped = e.boolean("clamped", false);
  c.locked = e.boolean("locked", false);
  return c;
}

SpatialAxis readSpatialAxis(const Element& e, const Joint& joint) {
  e.allowAttributes({"axis", "coordinate"});
  SpatialAxis axis;
  axis.axis = e.requireVec3("axis");
  axis.coordinate = e.string("coordinate", "");
  if (!axis.coordinate.empty()) {
    bool found = false;
    for (const Coordinate& c : joint.coordinates) found = found || c.name == axis.coordinate;
    if (!found)
      e.fail("coordinate = \"" + axis.coordinate + "\" is not a coordinate of joint \"" + joint.name + "\"");
  }
  // identity for a coordinate-driven axis, 0 for a constant one
  const Function fallback = axis.coordinate.empty() ? Function::constant(0.0) : Function::linear(1.0, 0.0);
  axis.function = readFunctionChild(e, fallback);
  return axis;
}

// <scapulothoracic>: the thoracic ellipsoid and the winging axis (values checked by Model)
ScapulothoracicParameters readScapulothoracic(const Element& e) {
  e.allowAttributes({"ellipsoid_radii", "winging_axis_origin", "winging_axis_direction"});
  e.children({});
  ScapulothoracicParameters p;
  p.source = e.where();
  p.ellipsoid_radii = e.requireVec3("ellipsoid_radii");
  if (!(p.ellipsoid_radii.minCoeff() > 0))
    e.fail("ellipsoid_radii = \"" + e.requireString("ellipsoid_radii") + "\" m; each must be > 0");
  if (e.has("winging_axis_origin")) {
    const std::vector<double> origin = e.requireNumbers("winging_axis_origin", 2);
    p.winging_axis_origin = {origin[0], origin[1]};
  }
  p.winging_axis_direction = e.number("winging_axis_direction", 0.0);
  return p;
}

Joint readJoint(const Element& e) {
  Joint j;
  j.source = e.where();
  j.kind = e.requireWord("kind", "a joint kind", kJointKinds);
  if (j.kind == JointKind::Ellipsoid)
    e.allowAttributes({"name", "kind", "parent", "child", "radii"});
  else
    e.allowAttributes({"name", "kind", "parent", "child"});
  j.name = e.requireString("name");
  if (j.kind == JointKind::Ellipsoid) {
    // m, the ellipsoid's semi-axes along F's x, y, z (finite and > 0: checked by Model)
    j.ellipsoid_radii = e.requireVec3("radii");
    if (!(j.ellipsoid_radii.minCoeff() > 0))
      e.fail("radii = \"" + e.requireString("radii") + "\" m; each must be > 0");
  }
  j.parent_body = e.requireString("parent");
  j.child_body = e.requireString("child");
  const bool custom = j.kind == JointKind::Custom;
  const bool scapulothoracic = j.kind == JointKind::Scapulothoracic;
  std::vector<Element> children =
      custom ? e.children({"frame_in_parent", "frame_in_child", "coordinate", "rotation1", "rotation2",
                           "rotation3", "translation1", "translation2", "translation3"})
      : scapulothoracic ? e.children({"frame_in_parent", "frame_in_child", "coordinate", "scapulothoracic"})
                        : e.children({"frame_in_parent", "frame_in_child", "coordinate"});
  j.frame_in_parent = readOptionalFrame(e, "frame_in_parent");
  j.frame_in_child = readOptionalFrame(e, "frame_in_child");
  std::vector<std::optional<MotionType>> motions;
  for (const Element& c : children)
    if (std::strcmp(c.tag(), "coordinate") == 0) {
      motions.emplace_back();
      j.coordinates.push_back(readCoordinate(c, motions.back()));
    }
  if (custom) {
    // omitted axes: unit x, y, z for rotation/translation 1, 2, 3, contributing nothing
    for (int a = 0; a < 6; ++a) {
      j.spatial[a].axis = Vec3::Unit(a % 3);
      j.spatial[a].coordinate.clear();
      j.spatial[a].function = Function::constant(0.0);
      if (const std::optional<Element> axis = e.optionalChild(kAxisTags[a]))
        j.spatial[a] = readSpatialAxis(*axis, j);
    }
  }
  if (scapulothoracic) {
    const std::optional<Element> geometry = e.optionalChild("scapulothoracic");
    if (!geometry)
      e.fail("a scapulothoracic joint needs a <scapulothoracic ellipsoid_radii=\"rx ry rz\"/> child");
    j.scapulothoracic = readScapulothoracic(*geometry);
  }
  // motion: given, or fixed by the kind, or (custom) what the axes that use it do
  for (size_t i = 0; i < j.coordinates.size(); ++i) {
    Coordinate& c = j.coordinates[i];
    if (motions[i]) {
      c.motion = *motions[i];
    } else if (!custom) {
      c.motion = builtInMotion(j.kind, static_cast<int>(i));
    } else {
      bool rotates = false, translates = false;
      for (int a = 0; a < 6; ++a)
        if (j.spatial[a].coordinate == c.name) (a < 3 ? rotates : translates) = true;
      c.motion = rotates && translates ? MotionType::Coupled
                 : translates          ? MotionType::Translational
                                       : MotionType::Rotational;
    }
  }
  return j;
}

CoordinateCouplerConstraint readCoupler(const Element& e) {
  e.allowAttributes({"name", "dependent", "independent"});
  CoordinateCouplerConstraint k;
  k.source = e.where();
  k.name = e.requireString("name");
  k.dependent = e.requireString("dependent");
  k.independent = e.requireString("independent");
  k.function = readFunctionChild(e, std::nullopt);
  return k;
}

WeldConstraint readWeld(const Element& e) {
  e.allowAttributes({"name", "body1", "body2"});
  e.children({"frame1", "frame2"});
  WeldConstraint w;
  w.source = e.where();
  w.name = e.requireString("name");
  w.body1 = e.requireString("body1");
  w.body2 = e.requireString("body2");
  w.frame1 = readOptionalFrame(e, "frame1");
  w.frame2 = readOptionalFrame(e, "frame2");
  return w;
}

PointConstraint readPoint(const Element& e) {
  e.allowAttributes({"name", "body1", "body2", "point1", "point2"});
  e.children({});
  PointConstraint p;
  p.source = e.where();
  p.name = e.requireString("name");
  p.body1 = e.requireString("body1");
  p.body2 = e.requireString("body2");
  p.point1 = e.vec3("point1", Vec3::Zero());
  p.point2 = e.vec3("point2", Vec3::Zero());
  return p;
}

Station readStation(const Element& e) {
  e.allowAttributes({"name", "body", "location"});
  e.children({});
  Station s;
  s.source = e.where();
  s.name = e.requireString("name");
  s.body = e.requireString("body");
  s.location = e.requireVec3("location");
  return s;
}

PathPoint readPathPoint(const Element& e) {
  PathPoint p;
  p.source = e.where();
  const std::string tag = e.tag();
  if (tag == "fixed_point") {
    e.allowAttributes({"name", "body", "location"});
    e.children({});
    p.kind = PathPointKind::Fixed;
  } else if (tag == "via_point") {
    e.allowAttributes({"name", "body", "location", "coordinate", "range"});
    e.children({});
    p.kind = PathPointKind::Via;
    p.coordinate = e.requireString("coordinate");
    const std::vector<double> range = e.requireNumbers("range", 2);
    p.range_min = range[0];
    p.range_max = range[1];
  } else {
    e.allowAttributes({"name", "body", "location"});
    e.children({"x", "y", "z"});
    p.kind = PathPointKind::Moving;
    static const char* kAxes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
      if (const std::optional<Element> axis = e.optionalChild(kAxes[a])) {
        axis->allowAttributes({"coordinate"});
        p.moving_coordinate[a] = axis->requireString("coordinate");
        p.moving_function[a] = readFunctionChild(*axis, std::nullopt);
      }
  }
  p.name = e.string("name", "");
  p.body = e.requireString("body");
  p.location = p.kind == PathPointKind::Moving ? e.vec3("location", Vec3::Zero()) : e.requireVec3("location");
  return p;
}

}  // namespace

MusclePath readPathElement(const xml::Element& path) {
  MusclePath out;
  path.allowAttributes({"interpolation"});
  out.interpolation = path.word("interpolation", "a path interpolation", kInterpolations, PathInterpolation::Straight);
  for (const Element& point : path.children({"fixed_point", "via_point", "moving_point", "wrap"})) {
    if (std::strcmp(point.tag(), "wrap") == 0)
      out.wraps.push_back(readPathWrap(point));  // io/wrap_xml.cpp
    else
      out.points.push_back(readPathPoint(point));
  }
  return out;
}

namespace {

template <typename Struct>
void readNumberFields(const Element& e, const std::vector<NumberField<Struct>>& fields, Struct& out) {
  for (const NumberField<Struct>& f : fields)
    if (e.has(f.attribute)) out.*(f.member) = e.requireNumber(f.attribute);
}

template <typename Struct>
std::vector<std::string> attributeNames(const std::vector<NumberField<Struct>>& fields,
                                        std::vector<std::string> names = {}) {
  for (const NumberField<Struct>& f : fields) names.push_back(f.attribute);
  return names;
}

// a muscle family's parameter element, as the family reads it (muscle/muscle_family.h)
class ElementParameterSource final : public ParameterSource {
 public:
  explicit ElementParameterSource(const Element& e) : m_e(e) {}
  bool has(const char* attribute) const override { return m_e.has(attribute); }
  double number(const char* attribute) const override { return m_e.requireNumber(attribute); }
  bool hasFunction(const char* child) const override { return m_e.optionalChild(child).has_value(); }
  Function function(const char* child) const override {
    const std::optional<Element> c = m_e.optionalChild(child);
    if (!c) m_e.fail(std::string("missing element <") + child + ">");
    c->allowAttributes({});
    return readFunctionChild(*c, std::nullopt);
  }
  [[noreturn]] void fail(const std::string& message) const override { m_e.fail(message); }

 private:
  const Element& m_e;
};

// the registered families, by their XML word
std::vector<std::pair<const char*, MuscleFamily>> familyWords() {
  std::vector<std::pair<const char*, MuscleFamily>> words;
  for (const MuscleFamilyDefinition* f : muscleFamilies()) words.emplace_back(f->family().word(), f->family());
  return words;
}

Muscle readMuscle(const Element& e) {
  const std::vector<const MuscleFamilyDefinition*> families = muscleFamilies();
  std::vector<std::string> children;
  for (const MuscleFamilyDefinition* f : families)
    if (f->parameterElement()) children.push_back(f->parameterElement());
  children.push_back("path");
  e.allowAttributes(attributeNames(kMuscleFields, {"name", "family", "activation_law", "tendon", "applies_force"}));
  e.children(children);
  Muscle m;
  m.source = e.where();
  m.name = e.requireString("name");
  MuscleParameters& p = m.parameters;
  p.family = e.word("family", "a muscle family", familyWords(), p.family);
  p.activation_law = e.word("activation_law", "an activation law", kActivationLaws, p.activation_law);
  p.tendon = e.word("tendon", "a tendon model", kTendons, p.tendon);
  for (const char* required : kRequiredMuscleFields) e.requireString(required);
  readNumberFields(e, kMuscleFields, p);
  m.applies_force = e.boolean("applies_force", true);
  // each family's element, read by the family
  for (const MuscleFamilyDefinition* f : families) {
    if (!f->parameterElement()) continue;
    const std::optional<Element> block = e.optionalChild(f->parameterElement());
    if (!block) continue;
    block->allowAttributes(f->parameterAttributes());
    block->children(f->parameterFunctions());
    const std::shared_ptr<const FamilyParameters> before = p.family_parameters;
    f->readParameters(ElementParameterSource(*block), p);
    // a type-erased block belongs to the muscle's own family
    if (p.family_parameters != before && !(f->family() == p.family))
      block->fail(std::string("<") + f->parameterElement() + "> belongs to family " + f->family().word() +
                  ", but this muscle has family = " + p.family.word());
  }
  const std::optional<Element> path = e.optionalChild("path");
  if (!path) e.fail("missing required element <path>");
  m.path = readPathElement(*path);
  return m;
}

ModelData readModelData(const xml::Document& document) {
  const Element root = document.root("myospace_model");
  root.allowAttributes({"version", "name"});
  const std::string version = root.requireString("version");
  if (version != std::to_string(kModelXmlVersion))
    root.fail("version = \"" + version + "\" is not supported; this library reads version " +
              std::to_string(kModelXmlVersion));
  ModelData d;
  d.source = root.where();
  d.name = root.string("name", "");
  root.children({"gravity", "bodies", "joints", "constraints", "stations", "wrap_objects", "muscles", "forces", "actuators", "probes"});
  if (const std::optional<Element> gravity = root.optionalChild("gravity")) {
    gravity->allowAttributes({"value"});
    gravity->children({});
    d.gravity = gravity->requireVec3("value");
  }
  if (const std::optional<Element> bodies = root.optionalChild("bodies")) {
    bodies->allowAttributes({});
    for (const Element& e : bodies->children({"body"})) d.bodies.push_back(readBody(e));
  }
  if (const std::optional<Element> joints = root.optionalChild("joints")) {
    joints->allowAttributes({});
    for (const Element& e : joints->children({"joint"})) d.joints.push_back(readJoint(e));
  }
  if (const std::optional<Element> constraints = root.optionalChild("constraints")) {
    constraints->allowAttributes({});
    for (const Element& e :
         constraints->children({"coupler", "weld", "point", "point_on_line", "constant_distance"})) {
      const std::string tag = e.tag();
      if (tag == "coupler") d.couplers.push_back(readCoupler(e));
      else if (tag == "weld") d.welds.push_back(readWeld(e));
      else if (tag == "point_on_line") d.points_on_line.push_back(readPointOnLine(e));  // io/forces_xml.cpp
      else if (tag == "constant_distance") d.constant_distances.push_back(readConstantDistance(e));
      else d.points.push_back(readPoint(e));
    }
  }
  if (const std::optional<Element> stations = root.optionalChild("stations")) {
    stations->allowAttributes({});
    for (const Element& e : stations->children({"station"})) d.stations.push_back(readStation(e));
  }
  if (const std::optional<Element> wraps = root.optionalChild("wrap_objects"))
    readWrapObjects(*wraps, d.wrap_objects);  // io/wrap_xml.cpp
  if (const std::optional<Element> muscles = root.optionalChild("muscles")) {
    muscles->allowAttributes({});
    for (const Element& e : muscles->children({"muscle"})) d.muscles.push_back(readMuscle(e));
  }
  if (const std::optional<Element> forces = root.optionalChild("forces"))
    readForceElements(*forces, d.forces);  // io/forces_xml.cpp
  if (const std::optional<Element> actuators = root.optionalChild("actuators"))
    readActuators(*actuators, d.actuators);  // io/actuator_xml.cpp
  if (const std::optional<Element> probes = root.optionalChild("probes"))
    readProbes(*probes, d.probes);  // io/probe_xml.cpp
  return d;
}


// ---------------------------------------------------------------------------------------
// writing

std::string num(double v) { return detail::formatNumber(v); }
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string list(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + num(v);
  return out;
}

class Writer {
 public:
  Writer() : m_owned(nullptr, false), m_printer(m_owned) {}
  explicit Writer(tinyxml2::XMLPrinter& printer) : m_owned(nullptr, false), m_printer(printer) {}
  void open(const char* tag) { m_printer.OpenElement(tag); }
  void close() { m_printer.CloseElement(); }
  void attribute(const char* name, const std::string& value) { m_printer.PushAttribute(name, value.c_str()); }
  void attribute(const char* name, double value) { attribute(name, num(value)); }
  void attribute(const char* name, const Vec3& value) { attribute(name, vec(value)); }
  void attribute(const char* name, bool value) { attribute(name, std::string(value ? "true" : "false")); }
  void comment(const std::string& text) { m_printer.PushComment(text.c_str()); }
  std::string text() const { return m_printer.CStr(); }
  tinyxml2::XMLPrinter& printer() { return m_printer; }

  void function(const Function& f) {
    open(functionKindName(f.kind()));
    switch (f.kind()) {
      case FunctionKind::Constant: attribute("value", f.coefficients()[0]); break;
      case FunctionKind::Linear:
        attribute("slope", f.coefficients()[0]);
        attribute("intercept", f.coefficients()[1]);
        break;
      case FunctionKind::Polynomial: attribute("coefficients", list(f.coefficients())); break;
      case FunctionKind::PiecewiseLinear:
      case FunctionKind::NaturalCubicSpline:
      case FunctionKind::SimmSpline:
        attribute("x", list(f.x()));
        attribute("y", list(f.y()));
        break;
    }
    if (f.hasClampedArgument()) attribute("clamp", num(f.argumentMin()) + " " + num(f.argumentMax()));
    close();
  }

  void frame(const char* tag, const FrameOffset& frame) {
    if (frame.position.isZero(0) && frame.orientation.isZero(0)) return;
    open(tag);
    attribute("position", frame.position);
    attribute("orientation", frame.orientation);
    close();
  }

  void joint(const Joint& j) {
    open("joint");
    attribute("name", j.name);
    attribute("kind", std::string(jointKindName(j.kind)));
    attribute("parent", j.parent_body);
    attribute("child", j.child_body);
    if (j.kind == JointKind::Ellipsoid) attribute("radii", j.ellipsoid_radii);
    frame("frame_in_parent", j.frame_in_parent);
    frame("frame_in_child", j.frame_in_child);
    for (const Coordinate& c : j.coordinates) {
      open("coordinate");
      attribute("name", c.name);
      attribute("motion", std::string(wordOf(kMotions, c.motion)));
      attribute("default_value", c.default_value);
      attribute("default_speed", c.default_speed);
      attribute("range", num(c.range_min) + " " + num(c.range_max));
      attribute("clamped", c.clamped);
      attribute("locked", c.locked);
      close();
    }
    if (j.kind == JointKind::Custom)
      for (int a = 0; a < 6; ++a) {
        const SpatialAxis& axis = j.spatial[a];
        open(kAxisTags[a]);
        attribute("axis", axis.axis);
        if (!axis.coordinate.empty()) attribute("coordinate", axis.coordinate);
        function(axis.function);
        close();
      }
    if (j.kind == JointKind::Scapulothoracic) {
      const ScapulothoracicParameters& p = j.scapulothoracic;
      open("scapulothoracic");
      attribute("ellipsoid_radii", p.ellipsoid_radii);
      attribute("winging_axis_origin", num(p.winging_axis_origin[0]) + " " + num(p.winging_axis_origin[1]));
      attribute("winging_axis_direction", p.winging_axis_direction);
      close();
    }
    close();
  }

  // a family's parameter element: opened at the first value, numbers before functions
  class FamilyElementSink final : public ParameterSink {
   public:
    FamilyElementSink(Writer& writer, const char* tag) : m_writer(writer), m_tag(tag) {}
    void number(const char* attribute, double value) override {
      MYO_DEMAND(!m_functions, "a muscle family wrote a number after a function");
      open();
      m_writer.attribute(attribute, value);
    }
    void function(const char* child, const Function& f) override {
      open();
      m_functions = true;
      m_writer.open(child);
      m_writer.function(f);
      m_writer.close();
    }
    void finish() {
      if (m_open) m_writer.close();
    }

   private:
    void open() {
      if (!m_open) m_writer.open(m_tag);
      m_open = true;
    }
    Writer& m_writer;
    const char* m_tag;
    bool m_open = false, m_functions = false;
  };

  void muscle(const Muscle& m) {
    const MuscleParameters& p = m.parameters;
    open("muscle");
    attribute("name", m.name);
    attribute("family", std::string(p.family.word()));
    attribute("activation_law", std::string(wordOf(kActivationLaws, p.activation_law)));
    attribute("tendon", std::string(wordOf(kTendons, p.tendon)));
    for (const NumberField<MuscleParameters>& f : kMuscleFields) attribute(f.attribute, p.*(f.member));
    if (!m.applies_force) attribute("applies_force", false);  // attributes before any child
    // each family's element, written by the family (none when it writes nothing)
    for (const MuscleFamilyDefinition* f : muscleFamilies()) {
      if (!f->parameterElement()) continue;
      FamilyElementSink sink(*this, f->parameterElement());
      f->writeParameters(p, sink);
      sink.finish();
    }
    path(m.path);
    close();
  }

  void path(const MusclePath& path) {
    open("path");
    attribute("interpolation", std::string(wordOf(kInterpolations, path.interpolation)));
    for (const PathPoint& point : path.points) pathPoint(point);
    for (const PathWrap& wrap : path.wraps) writePathWrap(m_printer, wrap);  // io/wrap_xml.cpp
    close();
  }

  void pathPoint(const PathPoint& p) {
    static const char* kAxes[3] = {"x", "y", "z"};
    open(p.kind == PathPointKind::Fixed ? "fixed_point" : p.kind == PathPointKind::Via ? "via_point" : "moving_point");
    if (!p.name.empty()) attribute("name", p.name);
    attribute("body", p.body);
    attribute("location", p.location);
    if (p.kind == PathPointKind::Via) {
      attribute("coordinate", p.coordinate);
      attribute("range", num(p.range_min) + " " + num(p.range_max));
    }
    if (p.kind == PathPointKind::Moving)
      for (int a = 0; a < 3; ++a) {
        if (p.moving_coordinate[a].empty()) continue;
        open(kAxes[a]);
        attribute("coordinate", p.moving_coordinate[a]);
        function(p.moving_function[a]);
        close();
      }
    close();
  }

 private:
  tinyxml2::XMLPrinter m_owned;
  tinyxml2::XMLPrinter& m_printer;
};

}  // namespace

void writePathElement(tinyxml2::XMLPrinter& printer, const MusclePath& path) { Writer(printer).path(path); }

ModelData parseModelDataXml(const std::string& text, const std::string& file_name_for_messages) {
  const xml::Document document(text, file_name_for_messages);
  return readModelData(document);
}

Model parseModelXml(const std::string& text, const std::string& file_name_for_messages) {
  return Model(parseModelDataXml(text, file_name_for_messages));
}

Model readModelXml(const std::string& path) {
  return parseModelXml(xml::readTextFile(path, "model file"), path);
}

std::string modelDataToXml(const ModelData& d) {
  Writer w;
  w.open("myospace_model");
  w.attribute("version", std::to_string(kModelXmlVersion));
  w.attribute("name", d.name);
  w.comment(" myospace native model (docs/model-format.md). SI units, radians. ");
  w.open("gravity");
  w.attribute("value", d.gravity);
  w.close();
  w.open("bodies");
  for (const Body& b : d.bodies) {
    w.open("body");
    w.attribute("name", b.name);
    w.attribute("mass", b.mass);
    w.attribute("mass_center", b.mass_center);
    w.attribute("inertia", b.inertia_moments);
    w.attribute("inertia_products", b.inertia_products);
    if (b.allow_nonphysical_inertia) w.attribute("allow_nonphysical_inertia", true);
    w.close();
  }
  w.close();
  w.open("joints");
  for (const Joint& j : d.joints) w.joint(j);
  w.close();
  if (!d.couplers.empty() || !d.welds.empty() || !d.points.empty() || !d.points_on_line.empty() ||
      !d.constant_distances.empty()) {
    w.open("constraints");
    for (const CoordinateCouplerConstraint& k : d.couplers) {
      w.open("coupler");
      w.attribute("name", k.name);
      w.attribute("dependent", k.dependent);
      w.attribute("independent", k.independent);
      w.function(k.function);
      w.close();
    }
    for (const WeldConstraint& k : d.welds) {
      w.open("weld");
      w.attribute("name", k.name);
      w.attribute("body1", k.body1);
      w.attribute("body2", k.body2);
      w.frame("frame1", k.frame1);
      w.frame("frame2", k.frame2);
      w.close();
    }
    for (const PointConstraint& k : d.points) {
      w.open("point");
      w.attribute("name", k.name);
      w.attribute("body1", k.body1);
      w.attribute("body2", k.body2);
      w.attribute("point1", k.point1);
      w.attribute("point2", k.point2);
      w.close();
    }
    writeLineAndDistanceConstraints(w.printer(), d);  // io/forces_xml.cpp
    w.close();
  }
  if (!d.stations.empty()) {
    w.open("stations");
    for (const Station& s : d.stations) {
      w.open("station");
      w.attribute("name", s.name);
      w.attribute("body", s.body);
      w.attribute("location", s.location);
      w.close();
    }
    w.close();
  }
  writeWrapObjects(w.printer(), d.wrap_objects);  // io/wrap_xml.cpp
  if (!d.muscles.empty()) {
    w.open("muscles");
    for (const Muscle& m : d.muscles) w.muscle(m);
    w.close();
  }
  writeForceElements(w.printer(), d.forces);  // io/forces_xml.cpp
  writeActuators(w.printer(), d.actuators);  // io/actuator_xml.cpp
  writeProbes(w.printer(), d.probes);  // io/probe_xml.cpp
  w.close();
  return w.text();
}

std::string modelToXml(const Model& model) { return modelDataToXml(model.data()); }

void writeModelXml(const Model& model, const std::string& path) {
  writeFileAtomically(path, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + modelToXml(model));
}

}  // namespace myospace
