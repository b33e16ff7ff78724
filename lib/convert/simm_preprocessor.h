#pragma once
/// @file simm_preprocessor.h
/// SIMM's preprocessor (acpp, a C preprocessor with a `{expression}` extension), as SIMM
/// runs it over every joint and muscle file before parsing, but keeping the origin
/// (file:line) of every output line so that errors can name the source line.
///
/// What it does (see ../shared/docs/simm-format.md section 1):
/// - `/* ... */` comments are removed (they may span lines; `//` is not a comment);
///   a backslash at the end of a line joins the next one;
/// - `#define NAME body` (object-like, the body may be several tokens), `#undef NAME`;
///   macros are expanded in the text (not inside "strings"), rescanned, never recursively
///   into themselves (C rules). Function-like macros are refused (none are used by SIMM
///   models), naming the line;
/// - `#if EXPR`, `#ifdef`, `#ifndef`, `#elif EXPR`, `#else`, `#endif` with C integer
///   expressions (`defined NAME`, `defined(NAME)`, undefined names are 0, operators
///   ! ~ * / % + - << >> < <= > >= == != & ^ | && || ?: and parentheses);
/// - `#include "file"` (or <file>) relative to the directory of the including file;
/// - `{ expression }` after macro expansion is evaluated as C floating-point arithmetic
///   (+ - * / and parentheses, innermost braces first) and replaced by its value printed
///   as C's "%f" (six decimals), exactly as SIMM does (so `{0.0006 * 75.0}` becomes
///   `0.045000`; SIMM loses that precision too).
/// Output lines correspond one to one to source lines (a directive or a skipped line
/// becomes an empty line), so line-oriented SIMM keywords keep working.
///
/// Errors (InputError, "file:line: <preprocessor>: ...") for: unterminated comments,
/// unbalanced conditionals (#else/#elif/#endif without #if, #if without #endif, naming the
/// opening line), malformed #if expressions, unknown directives, missing include files,
/// include loops, `#error`, and unevaluable `{}` expressions.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "common/error.h"

namespace myospace {

/// One preprocessed line and where it came from.
struct SimmLine {
  std::string text;
  SourceLocation where;
};

struct SimmPreprocessorOptions {
  /// Macros defined before the file is read (as `-D NAME=VALUE`); the value may be empty.
  std::map<std::string, std::string> defines;
  /// Deepest #include nesting accepted.
  int max_include_depth = 32;
  /// Most bytes of included files per top-level file, each inclusion counted (a file that
  /// includes a large one many times would otherwise multiply it without bound).
  std::size_t max_included_bytes = std::size_t{256} << 20;
};

/// The output of preprocessing one top-level file (with its includes spliced in).
struct SimmPreprocessed {
  std::vector<SimmLine> lines;
  /// Macros that decided conditionals, with their values ("(undefined)" if not defined),
  /// in the order first consulted: which branches of the file were taken.
  std::vector<std::pair<std::string, std::string>> condition_macros;
  /// Files read (the top-level file first, then includes), absolute or as given.
  std::vector<std::string> files;
  /// Number of `{}` expressions whose printed six-decimal value differs from the exact
  /// value by more than 1e-9 relative (precision SIMM loses too).
  int rounded_expressions = 0;
};

/// Preprocesses `path`.
/// @throws InputError naming file:line for anything malformed, or if the file cannot be read.
SimmPreprocessed preprocessSimmFile(const std::string& path, const SimmPreprocessorOptions& options = {});

/// Preprocesses text as if it were the file `path` (includes resolve relative to its directory).
SimmPreprocessed preprocessSimmText(const std::string& text, const std::string& path,
                                    const SimmPreprocessorOptions& options = {});

}  // namespace myospace
