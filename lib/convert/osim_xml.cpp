/// @file osim_xml.cpp
/// OpenSim XML property access, diagnostics, functions and rotations (see osim_xml.h).

#include "convert/osim_xml.h"

#include "common/decimal.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <Eigen/Geometry>

namespace myospace::osim {
namespace {

std::string trim(const char* text) {
  if (text == nullptr) return "";
  std::string s(text);
  const size_t begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const size_t end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

// display and bookkeeping elements: no effect on dynamics, not carried over
const char* const kDisplayOnly[] = {
    "Appearance", "attached_geometry", "VisibleObject", "FrameGeometry", "Mesh", "Brick",
    "Sphere", "Cylinder", "Ellipsoid", "Arrow", "Cone", "LineGeometry", "Torus", "geometry",
    "display_preference", "color", "opacity", "representation", "visible", "SurfaceProperties",
    "show_axes", "show_normals", "scale_factors", "geometry_files", "material_name",
    "VisibleProperties", "DisplayGeometry", "GeometrySet", "default_color", "texture_file",
    "transform", "credits", "publications", "socket_frame", "frame_geometry", "mesh_file",
    "input_transform", "display_radius", "groups", "ObjectGroup", "members"};

}  // namespace

bool isDisplayOnly(const char* tag) {
  for (const char* t : kDisplayOnly)
    if (std::strcmp(t, tag) == 0) return true;
  return false;
}

std::string OsimNode::name() const {
  const char* n = m_element->Attribute("name");
  return n ? n : "";
}

std::string OsimNode::label() const {
  const char* n = m_element->Attribute("name");
  return n ? "<" + std::string(tag()) + " name=\"" + n + "\">" : "<" + std::string(tag()) + ">";
}

void OsimNode::fail(const std::string& message) const { throw InputError(where(), label(), message); }

std::string OsimNode::text() const { return trim(m_element->GetText()); }

std::vector<OsimNode> OsimNode::children() const {
  std::vector<OsimNode> out;
  for (const tinyxml2::XMLElement* e = m_element->FirstChildElement(); e; e = e->NextSiblingElement())
    out.push_back(wrap(e));
  return out;
}

std::optional<OsimNode> OsimNode::child(const char* tag) const {
  if (const tinyxml2::XMLElement* e = m_element->FirstChildElement(tag)) return wrap(e);
  if (m_defaults != nullptr && m_element->Parent() != m_defaults)
    if (const tinyxml2::XMLElement* d = m_defaults->FirstChildElement(m_element->Name()))
      if (const tinyxml2::XMLElement* e = d->FirstChildElement(tag)) return wrap(e);
  return std::nullopt;
}

bool OsimNode::has(const char* tag) const {
  const std::optional<OsimNode> c = child(tag);
  return c && (!c->text().empty() || c->element()->FirstChildElement() != nullptr);
}

std::vector<OsimNode> OsimNode::objects(const char* set_tag) const {
  std::vector<OsimNode> out;
  const tinyxml2::XMLElement* set = m_element->FirstChildElement(set_tag);
  if (set == nullptr) return out;
  if (const tinyxml2::XMLElement* objects = set->FirstChildElement("objects"))
    for (const tinyxml2::XMLElement* e = objects->FirstChildElement(); e; e = e->NextSiblingElement())
      out.push_back(wrap(e));
  return out;
}

std::string OsimNode::string(const char* tag, const std::string& default_value) const {
  const std::optional<OsimNode> c = child(tag);
  return c ? c->text() : default_value;
}

std::vector<double> OsimNode::ownNumbers(int count) const {
  const std::string s = text();
  std::vector<double> values;
  const char* p = s.c_str();
  while (*p != '\0') {
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    const bool separated = end != p && (*end == '\0' || *end == ' ' || *end == '\t' || *end == '\r' || *end == '\n');
    if (!separated || !isDecimalNumberText(p, end)) fail("\"" + s + "\" is not a list of decimal numbers");
    if (!std::isfinite(v)) fail("\"" + s + "\" holds a non-finite number");
    if (std::fabs(v) > kMaxInputMagnitude)
      fail("\"" + s + "\" holds " + std::string(p, static_cast<const char*>(end)) + ": implausible (|value| > 1e12; no quantity of a model is that large in SI units)");
    values.push_back(v);
    p = end;
  }
  if (count >= 0 && static_cast<int>(values.size()) != count)
    fail("\"" + s + "\" has " + std::to_string(values.size()) + " numbers; expected " + std::to_string(count));
  if (count < 0 && values.empty()) fail("is empty; expected numbers");
  return values;
}

std::vector<double> OsimNode::numbers(const char* tag, int count) const {
  const std::optional<OsimNode> c = child(tag);
  if (!c) fail(std::string("missing property <") + tag + ">");
  return c->ownNumbers(count);
}

double OsimNode::number(const char* tag, double default_value) const {
  if (!has(tag)) return default_value;
  return child(tag)->ownNumbers(1)[0];
}

double OsimNode::requireNumber(const char* tag) const { return numbers(tag, 1)[0]; }

Vec3 OsimNode::vec3(const char* tag, const Vec3& default_value) const {
  if (!has(tag)) return default_value;
  const std::vector<double> v = child(tag)->ownNumbers(3);
  return Vec3(v[0], v[1], v[2]);
}

bool OsimNode::flag(const char* tag, bool default_value) const {
  if (!has(tag)) return default_value;
  const std::optional<OsimNode> c = child(tag);
  const std::string t = c->text();
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  c->fail("\"" + t + "\" is not true or false");
}

// ---------------------------------------------------------------------------------------

void Diagnostics::unrepresentable(const OsimNode& node, const std::string& what) {
  unrepresentable(node.where(), node.label(), what + " (left out)");
}

void Diagnostics::unrepresentable(const SourceLocation& where, const std::string& element, const std::string& what) {
  if (!m_options.lenient) throw InputError(where, element, what);
  if (m_report) m_report->warnings.push_back(where.prefix() + element + ": " + what);
}

void Diagnostics::warn(const OsimNode& node, const std::string& what) {
  if (m_report) m_report->warnings.push_back(node.where().prefix() + node.label() + ": " + what);
}

void Diagnostics::note(const OsimNode& node, const std::string& what) {
  if (m_report) m_report->notes.push_back(node.where().prefix() + node.label() + ": " + what);
}

void Diagnostics::note(const std::string& what) {
  if (m_report) m_report->notes.push_back(what);
}

void Diagnostics::checkChildren(const OsimNode& node, const std::vector<const char*>& known) {
  for (const OsimNode& c : node.children()) {
    bool ok = isDisplayOnly(c.tag());
    for (const char* k : known) ok = ok || std::strcmp(k, c.tag()) == 0;
    if (!ok) unrepresentable(c, std::string("unrecognised element in ") + node.label());
  }
}

// ---------------------------------------------------------------------------------------
// functions

namespace {
const char* const kKnownFunctions[] = {"Constant", "LinearFunction", "SimmSpline", "NaturalCubicSpline",
                                       "PiecewiseLinearFunction", "PolynomialFunction",
                                       "MultiplierFunction"};
// OpenSim function classes this reader does not convert (recognised to give a clear error)
const char* const kOtherFunctions[] = {"GCVSpline", "StepFunction", "Sine", "PiecewiseConstantFunction",
                                       "ExpressionBasedFunction", "SigmoidFunction",
                                       "MultivariatePolynomialFunction", "FunctionAdapter"};
}  // namespace

bool isFunctionTag(const char* tag) {
  for (const char* t : kKnownFunctions)
    if (std::strcmp(t, tag) == 0) return true;
  for (const char* t : kOtherFunctions)
    if (std::strcmp(t, tag) == 0) return true;
  return false;
}

Function readFunction(const OsimNode& node) {
  const std::string tag = node.tag();
  if (tag == "Constant") return Function::constant(node.requireNumber("value"));
  if (tag == "LinearFunction") {
    const std::vector<double> c = node.numbers("coefficients", 2);
    return Function::linear(c[0], c[1]);
  }
  if (tag == "PolynomialFunction") return Function::polynomial(node.numbers("coefficients"));
  if (tag == "MultiplierFunction") {
    const std::optional<OsimNode> inner = node.child("function");
    if (!inner) node.fail("missing property <function>");
    return readFunctionProperty(*inner).scaled(node.number("scale", 1.0));
  }
  if (tag == "SimmSpline" || tag == "NaturalCubicSpline" || tag == "PiecewiseLinearFunction") {
    std::vector<double> x = node.numbers("x"), y = node.numbers("y");
    if (tag == "PiecewiseLinearFunction") return Function::piecewiseLinear(std::move(x), std::move(y), node.where());
    // OpenSim's NaturalCubicSpline class computes SIMM's spline (its NaturalCubicSpline.cpp
    // is a copy of SimmSpline's algorithm; checked against OpenSim 4.6): Function::simmSpline
    return Function::simmSpline(std::move(x), std::move(y), node.where());
  }
  node.fail("function class " + tag +
            " is not supported; supported: Constant, LinearFunction, SimmSpline, NaturalCubicSpline, "
            "PiecewiseLinearFunction, PolynomialFunction, MultiplierFunction");
}

Function readFunctionProperty(const OsimNode& property) {
  const std::vector<OsimNode> children = property.children();
  if (children.size() != 1)
    property.fail("holds " + std::to_string(children.size()) + " elements; expected one function");
  return readFunction(children[0]);
}

// ---------------------------------------------------------------------------------------
// rotations

Eigen::Matrix3d rotationFromXyz(const Vec3& a) {
  return (Eigen::AngleAxisd(a.x(), Vec3::UnitX()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(a.z(), Vec3::UnitZ()))
      .toRotationMatrix();
}

Vec3 xyzFromRotation(const Eigen::Matrix3d& R) {
  // R = Rx(a) Ry(b) Rz(c): R(0,2) = sin b, R(1,2) = -sin a cos b, R(2,2) = cos a cos b,
  // R(0,1) = -cos b sin c, R(0,0) = cos b cos c
  const double b = std::asin(std::max(-1.0, std::min(1.0, R(0, 2))));
  if (std::abs(R(0, 2)) < 1 - 1e-12) {
    return Vec3(std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0)));
  }
  // gimbal lock: only a + c (or a - c) is defined; take c = 0
  return Vec3(std::atan2(R(2, 1), R(1, 1)), b, 0.0);
}

}  // namespace myospace::osim
