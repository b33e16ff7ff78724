#pragma once
/// @file simm_lexer.h
/// The token layer of SIMM files over preprocessed lines (simm_preprocessor.h): words
/// separated by blanks (space, tab, CR, LF), with the few line-oriented reads SIMM makes
/// ("rest of the line" for names, markers and path points) and SIMM's number syntax.
/// Every token knows its file:line.

#include <string>
#include <vector>

#include "common/error.h"
#include "convert/simm_preprocessor.h"

namespace myospace {

/// A blank-separated word and where it is.
struct SimmToken {
  std::string text;
  SourceLocation where;
};

class SimmLexer {
 public:
  /// `file` names the input in "unexpected end of file" messages.
  SimmLexer(const std::vector<SimmLine>& lines, std::string file);

  /// True when only blanks remain.
  bool atEnd();
  /// The next word without consuming it (empty at the end).
  std::string peek();
  /// Consumes the next word. @throws InputError at the end of the file, naming `expected`.
  SimmToken next(const std::string& expected);
  /// The rest of the current line (after the last word consumed), trimmed of blanks at
  /// both ends; moves to the start of the next line.
  std::string restOfLine();
  /// The whole next non-blank line (skipping blank lines), trimmed, and where it is; moves
  /// past it. @throws InputError at the end of the file, naming `expected`.
  SimmToken nextLine(const std::string& expected);
  /// Skips the rest of the current line.
  void skipLine() { restOfLine(); }
  /// Where the last consumed word was (or the end of the file).
  const SourceLocation& where() const { return m_last; }
  /// Where the next word is (or the end of the file).
  SourceLocation nextWhere();

 private:
  void skipBlanks();
  const std::vector<SimmLine>& m_lines;
  std::string m_file;
  size_t m_line = 0, m_column = 0;
  SourceLocation m_last;
};

/// Parses a SIMM number (C "%lg": 1e-3, -.5, +2). Fortran-style 'd' exponents (1.0d-3)
/// are refused with a message (SIMM would read them wrongly).
/// @throws InputError at `where` for `element`, naming `what` and the text.
double parseSimmNumber(const std::string& text, const SourceLocation& where, const std::string& element,
                       const std::string& what);

/// SIMM yes/no values: yes|no|on|off|true|false (any case). @throws InputError otherwise.
bool parseSimmBool(const std::string& text, const SourceLocation& where, const std::string& element,
                   const std::string& what);

/// "<tag name="name">" for error messages.
std::string simmElement(const std::string& tag, const std::string& name);

}  // namespace myospace
