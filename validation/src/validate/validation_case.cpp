/// @file validation_case.cpp
/// The validation case file reader (strict, with file:line errors).

#include "validate/validation_case.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

#include <tinyxml2.h>

#include "io/xml_reader.h"  // readTextFile

namespace myospace::validate {
namespace {

bool parseFinite(const std::string& token, double& value) {
  if (token.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && errno != ERANGE && std::isfinite(value);
}

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& word : words) out += (out.empty() ? "" : ", ") + word;
  return out;
}

// an element's attributes, copied out of the document; text content is an error
Attributes collectAttributes(const tinyxml2::XMLElement* element, const std::string& file) {
  std::map<std::string, std::string> values;
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) values[a->Name()] = a->Value();
  Attributes attributes(element->Name(), std::move(values), SourceLocation{file, element->GetLineNum()});
  for (const tinyxml2::XMLNode* n = element->FirstChild(); n; n = n->NextSibling())
    if (const tinyxml2::XMLText* text = n->ToText()) {
      const std::string content = text->Value();
      if (content.find_first_not_of(" \t\r\n") != std::string::npos)
        attributes.fail("unexpected text \"" + content + "\"; values go in attributes");
    }
  return attributes;
}

// child elements, each tag allowed at most once
std::map<std::string, const tinyxml2::XMLElement*> collectChildren(const tinyxml2::XMLElement* element,
                                                                   const Attributes& parent,
                                                                   const std::vector<std::string>& allowed,
                                                                   const std::string& file) {
  std::map<std::string, const tinyxml2::XMLElement*> children;
  for (const tinyxml2::XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    const Attributes where = collectAttributes(child, file);
    bool known = false;
    for (const std::string& a : allowed) known = known || a == tag;
    if (!known) where.fail("unknown element <" + tag + "> in " + parent.label() + "; allowed: " + joinWords(allowed));
    if (children.count(tag)) where.fail("more than one <" + tag + "> in " + parent.label());
    children[tag] = child;
  }
  return children;
}

std::string fileStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind(".xml");
  if (dot != std::string::npos && dot + 4 == name.size()) name.erase(dot);
  return name;
}

MetricSpec readMetric(const Attributes& e) {
  e.allow({"kind", "columns", "x_min", "x_max", "tolerance", "floor", "mode", "reason"});
  MetricSpec m;
  m.where = e.where();
  const std::string kind = e.requireWord("kind", {"max_abs", "rms", "relative", "max_ratio"});
  m.kind = kind == "max_abs" ? MetricKind::MaxAbs
           : kind == "rms"   ? MetricKind::Rms
           : kind == "relative" ? MetricKind::Relative
                                : MetricKind::MaxRatio;
  m.columns = e.words("columns", {});
  m.x_min = e.number("x_min", -1e300);
  m.x_max = e.number("x_max", 1e300);
  if (m.x_min > m.x_max)
    e.fail("x_min = " + detail::formatNumber(m.x_min) + " exceeds x_max = " + detail::formatNumber(m.x_max));
  m.mode = e.has("mode") && e.requireWord("mode", {"pass_fail", "report_only"}) == "report_only" ? CaseMode::ReportOnly
                                                                                                 : CaseMode::PassFail;
  m.has_tolerance = e.has("tolerance");
  if (m.has_tolerance) {
    m.tolerance = e.requireNumber("tolerance");
    if (!(m.tolerance > 0)) e.fail("tolerance = " + detail::formatNumber(m.tolerance) + "; must be > 0");
  } else if (m.mode == CaseMode::PassFail) {
    e.fail("missing required attribute \"tolerance\" (mode pass_fail)");
  }
  m.floor = e.number("floor", 0.0);
  if (m.floor < 0) e.fail("floor = " + detail::formatNumber(m.floor) + "; must be >= 0");
  if (e.has("floor") && m.kind != MetricKind::Relative) e.fail("floor applies to kind=\"relative\" only");
  m.reason = e.string("reason", "");
  if (m.mode == CaseMode::PassFail && m.reason.empty())
    e.fail("missing required attribute \"reason\": say why the tolerance is what it is");
  return m;
}

}  // namespace

Attributes::Attributes(std::string tag, std::map<std::string, std::string> values, SourceLocation where)
    : m_tag(std::move(tag)), m_values(std::move(values)), m_where(std::move(where)) {}

std::string Attributes::label() const {
  const auto kind = m_values.find("kind");
  if (kind != m_values.end()) return "<" + m_tag + " kind=\"" + kind->second + "\">";
  return "<" + m_tag + ">";
}

void Attributes::fail(const std::string& message) const { throw InputError(m_where, label(), message); }

void Attributes::allow(const std::vector<std::string>& allowed) const {
  for (const auto& [name, value] : m_values) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == name;
    if (!known) fail("unknown attribute \"" + name + "\"; allowed: " + (allowed.empty() ? "(none)" : joinWords(allowed)));
  }
}

std::string Attributes::requireString(const std::string& name) const {
  const auto it = m_values.find(name);
  if (it == m_values.end()) fail("missing required attribute \"" + name + "\"");
  return it->second;
}

std::string Attributes::string(const std::string& name, const std::string& default_value) const {
  return has(name) ? requireString(name) : default_value;
}

double Attributes::requireNumber(const std::string& name) const {
  const std::string text = requireString(name);
  double value = 0;
  if (!parseFinite(text, value)) fail(name + " = \"" + text + "\" is not a finite number");
  return value;
}

double Attributes::number(const std::string& name, double default_value) const {
  return has(name) ? requireNumber(name) : default_value;
}

std::vector<double> Attributes::requireNumbers(const std::string& name) const {
  const std::string text = requireString(name);
  std::vector<double> values;
  for (const std::string& word : splitWords(text)) {
    double value = 0;
    if (!parseFinite(word, value)) fail(name + " = \"" + text + "\": \"" + word + "\" is not a finite number");
    values.push_back(value);
  }
  if (values.empty()) fail(name + " is empty; give at least one number");
  return values;
}

std::vector<std::string> Attributes::requireWords(const std::string& name) const {
  std::vector<std::string> words = splitWords(requireString(name));
  if (words.empty()) fail(name + " is empty; give at least one word");
  return words;
}

std::vector<std::string> Attributes::words(const std::string& name, const std::vector<std::string>& default_value) const {
  return has(name) ? requireWords(name) : default_value;
}

std::string Attributes::requireWord(const std::string& name, const std::vector<std::string>& allowed) const {
  const std::string text = requireString(name);
  for (const std::string& word : allowed)
    if (text == word) return text;
  fail(name + " = \"" + text + "\" is not allowed; allowed: " + joinWords(allowed));
}

const char* metricKindName(MetricKind kind) {
  switch (kind) {
    case MetricKind::MaxAbs: return "max_abs";
    case MetricKind::Rms: return "rms";
    case MetricKind::Relative: return "relative";
    case MetricKind::MaxRatio: return "max_ratio";
  }
  return "?";
}

std::string resolveCasePath(const std::string& path, const std::string& root) {
  if (path.empty() || path[0] == '/') return path;
  return root + "/" + path;
}

ValidationCase readValidationCase(const std::string& path, const std::string& root) {
  const std::string text = xml::readTextFile(path, "validation case");
  tinyxml2::XMLDocument document;
  if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(SourceLocation{path, document.ErrorLineNum()}.prefix() + "malformed XML: " + document.ErrorStr());
  const tinyxml2::XMLElement* root_element = document.RootElement();
  if (root_element == nullptr) throw InputError(path + ": empty XML document");
  const Attributes top = collectAttributes(root_element, path);
  if (std::string(root_element->Name()) != "validation_case")
    top.fail("root element must be <validation_case>");
  top.allow({"version", "title", "description"});
  if (top.requireString("version") != "1") top.fail("version = \"" + top.requireString("version") + "\"; supported: 1");

  ValidationCase c;
  c.file = path;
  c.name = fileStem(path);
  c.title = top.requireString("title");
  c.description = top.string("description", "");

  const auto children = collectChildren(root_element, top, {"computation", "reference", "metric"}, path);
  for (const char* required : {"computation", "reference", "metric"})
    if (!children.count(required)) top.fail(std::string("missing <") + required + ">");

  // the computation: its attributes are checked by the kind that reads them
  const tinyxml2::XMLElement* computation = children.at("computation");
  c.computation = collectAttributes(computation, path);
  c.kind = c.computation.requireString("kind");
  const auto computation_children = collectChildren(computation, c.computation, {"muscle"}, path);
  if (computation_children.count("muscle")) c.muscle = collectAttributes(computation_children.at("muscle"), path);

  const Attributes reference = collectAttributes(children.at("reference"), path);
  reference.allow({"file", "source", "details", "label"});
  c.reference.where = reference.where();
  c.reference.file = reference.string("file", "");
  c.reference.resolved_file = resolveCasePath(c.reference.file, root);
  c.reference.source = reference.requireString("source");
  c.reference.details = reference.string("details", "");
  c.reference.label = reference.string("label", "");
  collectChildren(children.at("reference"), reference, {}, path);

  const Attributes metric = collectAttributes(children.at("metric"), path);
  c.metric = readMetric(metric);
  collectChildren(children.at("metric"), metric, {}, path);
  return c;
}

}  // namespace myospace::validate
