/// @file simm_lexer.cpp
/// Words, lines and numbers of preprocessed SIMM files.

#include "convert/simm_lexer.h"

#include "common/decimal.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace myospace {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string trimBlanks(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && isBlank(s[b])) ++b;
  while (e > b && isBlank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

}  // namespace

std::string simmElement(const std::string& tag, const std::string& name) {
  return "<" + tag + " name=\"" + name + "\">";
}

SimmLexer::SimmLexer(const std::vector<SimmLine>& lines, std::string file)
    : m_lines(lines), m_file(std::move(file)) {
  m_last = SourceLocation{m_file, lines.empty() ? 0 : lines.front().where.line};
}

void SimmLexer::skipBlanks() {
  while (m_line < m_lines.size()) {
    const std::string& text = m_lines[m_line].text;
    while (m_column < text.size() && isBlank(text[m_column])) ++m_column;
    if (m_column < text.size()) return;
    ++m_line;
    m_column = 0;
  }
}

bool SimmLexer::atEnd() {
  skipBlanks();
  return m_line >= m_lines.size();
}

SourceLocation SimmLexer::nextWhere() {
  if (atEnd()) return m_lines.empty() ? SourceLocation{m_file, 0} : m_lines.back().where;
  return m_lines[m_line].where;
}

std::string SimmLexer::peek() {
  if (atEnd()) return "";
  const std::string& text = m_lines[m_line].text;
  size_t end = m_column;
  while (end < text.size() && !isBlank(text[end])) ++end;
  return text.substr(m_column, end - m_column);
}

SimmToken SimmLexer::next(const std::string& expected) {
  if (atEnd()) {
    const SourceLocation end = m_lines.empty() ? SourceLocation{m_file, 0} : m_lines.back().where;
    throw InputError(end, "<" + m_file.substr(m_file.find_last_of('/') + 1) + ">",
                     "unexpected end of file; expected " + expected);
  }
  const std::string& text = m_lines[m_line].text;
  size_t end = m_column;
  while (end < text.size() && !isBlank(text[end])) ++end;
  SimmToken token{text.substr(m_column, end - m_column), m_lines[m_line].where};
  m_column = end;
  m_last = token.where;
  return token;
}

std::string SimmLexer::restOfLine() {
  if (m_line >= m_lines.size()) return "";
  const std::string& text = m_lines[m_line].text;
  const std::string rest = m_column < text.size() ? text.substr(m_column) : std::string();
  ++m_line;
  m_column = 0;
  return trimBlanks(rest);
}

SimmToken SimmLexer::nextLine(const std::string& expected) {
  if (atEnd()) next(expected);  // throws
  const SourceLocation where = m_lines[m_line].where;
  m_last = where;
  return SimmToken{restOfLine(), where};
}

double parseSimmNumber(const std::string& text, const SourceLocation& where, const std::string& element,
                       const std::string& what) {
  const char* begin = text.c_str();
  char* stop = nullptr;
  const double value = std::strtod(begin, &stop);
  const bool parsed = stop != begin && *stop == '\0' && !text.empty();
  // strtod accepts "inf", "nan" and hex floats; SIMM's %lg does too, but a model must be finite
  bool plain = true;
  for (char c : text)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E'))
      plain = false;
  if (!parsed || !plain || !std::isfinite(value)) {
    // Fortran-style exponent: digits, optional point, d/D, exponent
    const size_t d = text.find_first_of("dD");
    if (d != std::string::npos && d > 0 && d + 1 < text.size()) {
      const std::string mantissa = text.substr(0, d);
      const std::string exponent = text.substr(d + 1);
      char* m_stop = nullptr;
      char* e_stop = nullptr;
      std::strtod(mantissa.c_str(), &m_stop);
      std::strtol(exponent.c_str(), &e_stop, 10);
      if (*m_stop == '\0' && *e_stop == '\0' && !mantissa.empty())
        throw InputError(where, element,
                         what + " = \"" + text + "\": Fortran-style 'd' exponent; write \"" + mantissa + "e" +
                             exponent + "\" (SIMM itself would silently read \"" + mantissa + "\")");
    }
    throw InputError(where, element, what + " = \"" + text + "\" is not a number");
  }
  if (std::fabs(value) > kMaxInputMagnitude)
    throw InputError(where, element, what + " = " + text + ": implausible (|value| > 1e12; no quantity of a model is that large)");
  return value;
}

bool parseSimmBool(const std::string& text, const SourceLocation& where, const std::string& element,
                   const std::string& what) {
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "yes" || lower == "on" || lower == "true") return true;
  if (lower == "no" || lower == "off" || lower == "false") return false;
  throw InputError(where, element, what + " = \"" + text + "\"; must be yes/no (or on/off, true/false)");
}

}  // namespace myospace
