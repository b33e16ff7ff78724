#pragma once
/// @file osim_xml.h
/// Reading OpenSim's XML serialisation (.osim): objects are elements whose tag is the
/// class name and whose properties are child elements holding text ("<mass>2.5</mass>",
/// "<location>0 0.1 0</location>"). OsimNode gives typed property reads whose errors name
/// file, line, element and the bad text; it also applies the file's <defaults> section
/// (OpenSim 1.x-3.x: a property missing on an object comes from the default object of the
/// same class). Diagnostics turns "cannot represent" into an InputError, or with
/// ConvertOptions::lenient into a warning. Internal to lib/convert (exposes tinyxml2).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "common/error.h"
#include "common/math.h"
#include "convert/convert.h"
#include "common/function.h"

namespace myospace::osim {

/// One element of a parsed .osim document.
class OsimNode {
 public:
  /// @param defaults the <defaults> element of the document (may be null).
  OsimNode(const tinyxml2::XMLElement* element, const std::string* file,
           const tinyxml2::XMLElement* defaults)
      : m_element(element), m_file(file), m_defaults(defaults) {}

  const char* tag() const { return m_element->Name(); }
  std::string name() const;  ///< the name attribute (empty when absent)
  int line() const { return m_element->GetLineNum(); }
  SourceLocation where() const { return {*m_file, line()}; }
  const std::string& file() const { return *m_file; }
  /// `<Tag name="x">`, or `<Tag>`.
  std::string label() const;
  [[noreturn]] void fail(const std::string& message) const;

  /// The element's own text, trimmed.
  std::string text() const;
  /// All element children, in order.
  std::vector<OsimNode> children() const;
  /// The first child with this tag; else the same property of this class's object in
  /// <defaults>; else none.
  std::optional<OsimNode> child(const char* tag) const;
  /// The property is present and not empty (OpenSim writes an unset optional property as
  /// an empty element, "<curviness></curviness>").
  bool has(const char* tag) const;
  /// The children of the <objects> element of a Set child (`set_tag`), or none.
  std::vector<OsimNode> objects(const char* set_tag) const;

  // typed properties: the child's text parsed; the *default* variants return the value
  // when the property is absent. Errors: "file:line: <Tag name="x">: <prop> = "abc" is not a number".
  std::string string(const char* tag, const std::string& default_value) const;
  double number(const char* tag, double default_value) const;
  double requireNumber(const char* tag) const;
  Vec3 vec3(const char* tag, const Vec3& default_value) const;
  /// Space-separated finite numbers; count >= 0 demands exactly that many.
  std::vector<double> numbers(const char* tag, int count = -1) const;
  bool flag(const char* tag, bool default_value) const;
  /// The text of this element parsed as numbers.
  std::vector<double> ownNumbers(int count = -1) const;

  const tinyxml2::XMLElement* element() const { return m_element; }

 private:
  OsimNode wrap(const tinyxml2::XMLElement* e) const { return OsimNode(e, m_file, m_defaults); }

  const tinyxml2::XMLElement* m_element;
  const std::string* m_file;
  const tinyxml2::XMLElement* m_defaults;
};

/// Where unrepresentable content goes: an InputError (strict) or a warning (lenient).
class Diagnostics {
 public:
  Diagnostics(const ConvertOptions& options, ConversionReport* report) : m_options(options), m_report(report) {}

  /// Strict: throws InputError "file:line: <Tag name="x">: what". Lenient: adds the same
  /// text (with " (left out)") to the report's warnings.
  void unrepresentable(const OsimNode& node, const std::string& what);
  /// The same for an element already converted (`element` as "<Body name="x">").
  void unrepresentable(const SourceLocation& where, const std::string& element, const std::string& what);
  /// A warning that does not leave anything out ("file:line: <Tag>: what").
  void warn(const OsimNode& node, const std::string& what);
  /// An informational note ("file:line: <Tag>: text").
  void note(const OsimNode& node, const std::string& what);
  void note(const std::string& what);
  bool lenient() const { return m_options.lenient; }
  const ConvertOptions& options() const { return m_options; }

  /// Fails (or warns) for every child of `node` whose tag is neither in `known` nor a
  /// display-only or bookkeeping element (Appearance, attached_geometry, ...).
  void checkChildren(const OsimNode& node, const std::vector<const char*>& known);

 private:
  ConvertOptions m_options;
  ConversionReport* m_report;
};

/// True for elements that only affect display or GUI bookkeeping (never dynamics).
bool isDisplayOnly(const char* tag);

/// Reads an OpenSim Function object (Constant, LinearFunction, SimmSpline,
/// NaturalCubicSpline, PiecewiseLinearFunction, PolynomialFunction, MultiplierFunction).
/// @throws InputError for other function classes or malformed values.
Function readFunction(const OsimNode& node);
/// The single function held by a property element (`<x_location>`, `<function>`,
/// `<coupled_coordinates_function>`, ...).
Function readFunctionProperty(const OsimNode& property);
/// True if `tag` names a function class this reader knows or OpenSim has.
bool isFunctionTag(const char* tag);

/// Rotation matrix of body-fixed X-Y-Z angles (R = Rx Ry Rz) and back.
Eigen::Matrix3d rotationFromXyz(const Vec3& angles);
Vec3 xyzFromRotation(const Eigen::Matrix3d& rotation);

}  // namespace myospace::osim
