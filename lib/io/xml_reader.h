#pragma once
/// @file xml_reader.h
/// Strict access to tinyxml2 elements for the native formats (model, scenario): typed
/// attribute reads whose errors name file, line, element and the bad text; unknown
/// attributes and child elements are errors. Internal to lib/io (not a public header of
/// the toolkit: it exposes tinyxml2).

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <tinyxml2.h>

#include "common/error.h"
#include "common/math.h"

namespace myospace::xml {

/// One element of a parsed document and the file it came from.
class Element {
 public:
  Element(const tinyxml2::XMLElement* element, const std::string* file)
      : m_element(element), m_file(file) {}

  const char* tag() const { return m_element->Name(); }
  int line() const { return m_element->GetLineNum(); }
  SourceLocation where() const { return {*m_file, line()}; }
  /// `<tag name="x">`, or `<tag>` when the element has no name attribute.
  std::string label() const;
  /// @throws InputError "file:line: <tag name="x">: message".
  [[noreturn]] void fail(const std::string& message) const;

  /// Fails on any attribute not in `allowed` (listing the allowed ones) and on text content.
  void allowAttributes(std::initializer_list<const char*> allowed) const;
  void allowAttributes(const std::vector<std::string>& allowed) const;
  bool has(const char* attribute) const { return m_element->Attribute(attribute) != nullptr; }
  /// Every attribute, name and value, in document order.
  std::vector<std::pair<std::string, std::string>> attributes() const;

  std::string requireString(const char* attribute) const;
  std::string string(const char* attribute, const std::string& default_value) const;
  /// A finite number ("mass = "abc" is not a number", "mass = nan: must be finite").
  double requireNumber(const char* attribute) const;
  double number(const char* attribute, double default_value) const;
  /// Exactly three space-separated finite numbers.
  Vec3 requireVec3(const char* attribute) const;
  Vec3 vec3(const char* attribute, const Vec3& default_value) const;
  /// Space-separated finite numbers; `count` >= 0 demands exactly that many, -1 any
  /// number >= 1.
  std::vector<double> requireNumbers(const char* attribute, int count = -1) const;
  /// "true" or "false".
  bool boolean(const char* attribute, bool default_value) const;

  /// One of the words in `words` (what names the kind of value in the error message).
  template <typename Enum>
  Enum requireWord(const char* attribute, const char* what,
                   const std::vector<std::pair<const char*, Enum>>& words) const {
    const std::string text = requireString(attribute);
    for (const auto& [word, value] : words)
      if (text == word) return value;
    std::string allowed;
    for (const auto& entry : words) allowed += std::string(allowed.empty() ? "" : ", ") + entry.first;
    fail(std::string(attribute) + " = \"" + text + "\" is not " + what + "; allowed: " + allowed);
  }
  template <typename Enum>
  Enum word(const char* attribute, const char* what,
            const std::vector<std::pair<const char*, Enum>>& words, Enum default_value) const {
    return has(attribute) ? requireWord(attribute, what, words) : default_value;
  }

  /// All child elements, in order; a tag not in `allowed` is an error naming the allowed tags.
  std::vector<Element> children(std::initializer_list<const char*> allowed) const;
  std::vector<Element> children(const std::vector<std::string>& allowed) const;
  /// The child with this tag if present; more than one is an error.
  std::optional<Element> optionalChild(const char* tag) const;

 private:
  const tinyxml2::XMLElement* m_element;
  const std::string* m_file;
};

/// A parsed document; keeps the file name alive for its Elements.
class Document {
 public:
  /// @throws InputError "file:line: malformed XML: ..." with tinyxml2's description.
  Document(const std::string& text, std::string file_name);
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  /// The root element, which must have tag `root_tag`.
  Element root(const char* root_tag) const;
  const std::string& file() const { return *m_file; }

 private:
  std::unique_ptr<std::string> m_file;
  tinyxml2::XMLDocument m_document;
};

/// Reads a whole file. @throws InputError "path: cannot open ...: reason".
std::string readTextFile(const std::string& path, const char* what);

}  // namespace myospace::xml
