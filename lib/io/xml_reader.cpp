/// @file xml_reader.cpp
/// Strict typed access to tinyxml2 elements, with file:line error messages.

#include "io/xml_reader.h"

#include "common/decimal.h"
#include "common/input_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace myospace::xml {
namespace {

std::string joinTags(const std::vector<std::string>& tags, bool brackets) {
  std::string out;
  for (const std::string& tag : tags) {
    if (!out.empty()) out += ", ";
    out += brackets ? std::string("<") + tag + ">" : std::string(tag);
  }
  return out.empty() ? "(none)" : out;
}

bool isBlank(const char* text) {
  for (; text && *text; ++text)
    if (!std::isspace(static_cast<unsigned char>(*text))) return false;
  return true;
}

// parses one number token; returns false if it is not entirely a number
// (decimal only: hexadecimal is not a number of the formats; "inf" and "nan" parse, so
// that the finiteness check names them "must be finite")
bool parseNumber(const std::string& token, double& value) {
  if (token.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || errno == ERANGE) return false;
  return !std::isfinite(value) || isDecimalNumberText(token.data(), token.data() + token.size());
}

std::vector<std::string> splitWhitespace(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> tokens;
  for (std::string token; in >> token;) tokens.push_back(token);
  return tokens;
}

}  // namespace

std::string Element::label() const {
  const char* name = m_element->Attribute("name");
  if (name == nullptr) return std::string("<") + tag() + ">";
  return std::string("<") + tag() + " name=\"" + name + "\">";
}

void Element::fail(const std::string& message) const { throw InputError(where(), label(), message); }

std::vector<std::pair<std::string, std::string>> Element::attributes() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const tinyxml2::XMLAttribute* a = m_element->FirstAttribute(); a; a = a->Next()) out.emplace_back(a->Name(), a->Value());
  return out;
}

void Element::allowAttributes(std::initializer_list<const char*> allowed) const {
  allowAttributes(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Element::allowAttributes(const std::vector<std::string>& allowed) const {
  for (const tinyxml2::XMLAttribute* a = m_element->FirstAttribute(); a; a = a->Next()) {
    bool known = false;
    for (const std::string& name : allowed) known = known || name == a->Name();
    if (!known) {
      std::string list;
      for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
      fail(std::string("unknown attribute \"") + a->Name() + "\"; allowed: " + (list.empty() ? "(none)" : list));
    }
  }
  for (const tinyxml2::XMLNode* n = m_element->FirstChild(); n; n = n->NextSibling())
    if (const tinyxml2::XMLText* text = n->ToText(); text && !isBlank(text->Value()))
      fail(std::string("unexpected text \"") + text->Value() + "\"; values go in attributes");
}

std::string Element::requireString(const char* attribute) const {
  const char* value = m_element->Attribute(attribute);
  if (value == nullptr) fail(std::string("missing required attribute \"") + attribute + "\"");
  return value;
}

std::string Element::string(const char* attribute, const std::string& default_value) const {
  const char* value = m_element->Attribute(attribute);
  return value == nullptr ? default_value : std::string(value);
}

std::vector<double> Element::requireNumbers(const char* attribute, int count) const {
  const std::string text = requireString(attribute);
  const std::vector<std::string> tokens = splitWhitespace(text);
  if (count >= 0 && static_cast<int>(tokens.size()) != count)
    fail(std::string(attribute) + " = \"" + text + "\": expected " + std::to_string(count) +
         (count == 1 ? " number" : " space-separated numbers") + ", got " + std::to_string(tokens.size()));
  if (count < 0 && tokens.empty()) fail(std::string(attribute) + " = \"" + text + "\": expected at least one number");
  std::vector<double> values(tokens.size());
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string shown = tokens.size() == 1 ? std::string("") : "[" + std::to_string(i) + "]";
    if (!parseNumber(tokens[i], values[i]))
      fail(std::string(attribute) + shown + " = \"" + tokens[i] + "\" is not a number");
    if (!std::isfinite(values[i]))
      fail(std::string(attribute) + shown + " = " + tokens[i] + ": must be finite");
    if (std::fabs(values[i]) > kMaxInputMagnitude)
      fail(std::string(attribute) + shown + " = " + tokens[i] + ": implausible (|value| > 1e12; no quantity of "
           "the format is that large in SI units)");
  }
  return values;
}

double Element::requireNumber(const char* attribute) const { return requireNumbers(attribute, 1)[0]; }

double Element::number(const char* attribute, double default_value) const {
  return has(attribute) ? requireNumber(attribute) : default_value;
}

Vec3 Element::requireVec3(const char* attribute) const {
  const std::vector<double> v = requireNumbers(attribute, 3);
  return Vec3(v[0], v[1], v[2]);
}

Vec3 Element::vec3(const char* attribute, const Vec3& default_value) const {
  return has(attribute) ? requireVec3(attribute) : default_value;
}

bool Element::boolean(const char* attribute, bool default_value) const {
  if (!has(attribute)) return default_value;
  return requireWord<bool>(attribute, "a boolean", {{"true", true}, {"false", false}});
}

std::vector<Element> Element::children(std::initializer_list<const char*> allowed) const {
  return children(std::vector<std::string>(allowed.begin(), allowed.end()));
}

std::vector<Element> Element::children(const std::vector<std::string>& allowed) const {
  std::vector<Element> out;
  for (const tinyxml2::XMLElement* c = m_element->FirstChildElement(); c; c = c->NextSiblingElement()) {
    bool known = false;
    for (const std::string& tag : allowed) known = known || tag == c->Name();
    Element child(c, m_file);
    if (!known)
      throw InputError(child.where(), label(),
                       std::string("unknown element <") + c->Name() + ">; allowed here: " +
                           joinTags(allowed, true));
    out.push_back(child);
  }
  return out;
}

std::optional<Element> Element::optionalChild(const char* tag) const {
  const tinyxml2::XMLElement* first = m_element->FirstChildElement(tag);
  if (first == nullptr) return std::nullopt;
  if (const tinyxml2::XMLElement* second = first->NextSiblingElement(tag))
    throw InputError(Element(second, m_file).where(), label(),
                     std::string("<") + tag + "> appears more than once (first at line " +
                         std::to_string(first->GetLineNum()) + ")");
  return Element(first, m_file);
}

Document::Document(const std::string& text, std::string file_name)
    : m_file(std::make_unique<std::string>(std::move(file_name))) {
  if (m_document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr() is "Error=NAME ErrorID=N (0xN) Line number=L: detail"; keep NAME and detail
    std::string message = std::string("malformed XML: ") + m_document.ErrorName();
    const std::string detail = m_document.ErrorStr() ? m_document.ErrorStr() : "";
    const size_t line_label = detail.find("Line number=");
    const size_t colon = line_label == std::string::npos ? std::string::npos : detail.find(": ", line_label);
    if (colon != std::string::npos) message += " (" + detail.substr(colon + 2) + ")";
    throw InputError(SourceLocation{*m_file, m_document.ErrorLineNum()}, "", message);
  }
}

Element Document::root(const char* root_tag) const {
  const tinyxml2::XMLElement* root = m_document.RootElement();
  if (root == nullptr) throw InputError(SourceLocation{*m_file, 0}, "", "no root element");
  if (std::strcmp(root->Name(), root_tag) != 0)
    throw InputError(SourceLocation{*m_file, root->GetLineNum()}, "",
                     std::string("root element is <") + root->Name() + ">; expected <" + root_tag + ">");
  return Element(root, m_file.get());
}

std::string readTextFile(const std::string& path, const char* what) { return readInputFile(path, what); }

}  // namespace myospace::xml
