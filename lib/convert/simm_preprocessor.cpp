/// @file simm_preprocessor.cpp
/// SIMM's C preprocessor with `{}` evaluation, line-preserving (see simm_preprocessor.h).

#include "convert/simm_preprocessor.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace myospace {
namespace {

const char* const kElement = "<preprocessor>";

[[noreturn]] void fail(const SourceLocation& where, const std::string& message) {
  throw InputError(where, kElement, message);
}

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// end of a C pp-number starting at i (digits, letters, '.', '_', and e+/e-/p+/p-)
size_t skipPpNumber(const std::string& s, size_t i) {
  while (i < s.size()) {
    const char c = s[i];
    if ((c == '+' || c == '-') && i > 0 && (s[i - 1] == 'e' || s[i - 1] == 'E' || s[i - 1] == 'p' || s[i - 1] == 'P')) {
      ++i;
    } else if (isIdentChar(c) || c == '.') {
      ++i;
    } else {
      break;
    }
  }
  return i;
}

// end of a string or character literal starting at i (quote at s[i]); unterminated: end of line
size_t skipLiteral(const std::string& s, size_t i) {
  const char quote = s[i++];
  while (i < s.size() && s[i] != quote) {
    if (s[i] == '\\' && i + 1 < s.size()) ++i;
    ++i;
  }
  return i < s.size() ? i + 1 : i;
}

// nesting of parentheses and unary operators in one #if or {} expression: far beyond any
// real file, well within the stack (each level is a few frames of a few hundred bytes)
constexpr int kMaxExpressionNesting = 256;
// an included or top-level SIMM file: the largest shared one is ~1 MB
constexpr std::uintmax_t kMaxSimmFileBytes = 64u << 20;


// an expression quoted in a message: its first 60 characters
std::string shortened(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 60) + "... (" + std::to_string(text.size()) + " characters)";
}

struct Macro {
  std::string body;
  SourceLocation where;
};

// ---- integer expressions of #if (C rules, long long arithmetic) ----
class IfExpression {
 public:
  IfExpression(const std::string& text, const SourceLocation& where) : m_s(text), m_where(where) {}

  long long evaluate() {
    const long long v = conditional();
    skipSpace();
    if (m_i != m_s.size()) error("unexpected \"" + m_s.substr(m_i) + "\"");
    return v;
  }

 private:
  [[noreturn]] void error(const std::string& what) {
    fail(m_where, "#if expression \"" + shortened(trim(m_s)) + "\": " + what);
  }
  void skipSpace() {
    while (m_i < m_s.size() && isSpace(m_s[m_i])) ++m_i;
  }
  bool accept(const char* op) {
    skipSpace();
    const size_t n = std::char_traits<char>::length(op);
    if (m_s.compare(m_i, n, op) != 0) return false;
    // do not take "<" from "<<" or "<=", "&" from "&&", etc.
    if (n == 1 && m_i + 1 < m_s.size()) {
      const char next = m_s[m_i + 1];
      const char c = op[0];
      if ((c == '<' || c == '>') && (next == c || next == '=')) return false;
      if ((c == '&' || c == '|') && next == c) return false;
      if ((c == '!' || c == '=') && next == '=') return false;
    }
    if (n == 2 && (std::string(op) == "<<" || std::string(op) == ">>") && m_i + 2 < m_s.size() && m_s[m_i + 2] == '=')
      return false;
    m_i += n;
    return true;
  }
  // checked C arithmetic: an overflow is an error naming the operation, not undefined
  // behaviour (which traps as SIGFPE for LLONG_MIN / -1)
  long long add(long long a, long long b) {
    long long r;
    if (__builtin_add_overflow(a, b, &r)) overflow(a, "+", b);
    return r;
  }
  long long subtract(long long a, long long b) {
    long long r;
    if (__builtin_sub_overflow(a, b, &r)) overflow(a, "-", b);
    return r;
  }
  long long multiply(long long a, long long b) {
    long long r;
    if (__builtin_mul_overflow(a, b, &r)) overflow(a, "*", b);
    return r;
  }
  long long shiftLeft(long long a, long long b) {
    if (b < 0 || b >= 63 || a < 0 || a > (std::numeric_limits<long long>::max() >> b)) overflow(a, "<<", b);
    return a << b;
  }
  long long shiftRight(long long a, long long b) {
    if (b < 0 || b >= 64) overflow(a, ">>", b);
    return a >> b;
  }
  [[noreturn]] void overflow(long long a, const char* op, long long b) {
    error(std::to_string(a) + " " + op + " " + std::to_string(b) + " is outside the range of long long (" +
          std::to_string(std::numeric_limits<long long>::min()) + " to " +
          std::to_string(std::numeric_limits<long long>::max()) + ")");
  }
  // parentheses, '?:' and unary operators recurse: bounded, so deep nesting is an error,
  // not a stack overflow
  struct Nesting {
    explicit Nesting(IfExpression& e) : m_e(e) {
      if (++m_e.m_depth > kMaxExpressionNesting)
        m_e.error("nests deeper than " + std::to_string(kMaxExpressionNesting) + " levels");
    }
    ~Nesting() { --m_e.m_depth; }
    IfExpression& m_e;
  };
  long long conditional() {
    const Nesting nesting(*this);
    const long long c = logicalOr();
    if (accept("?")) {
      const long long a = conditional();
      if (!accept(":")) error("missing ':' of '?:'");
      const long long b = conditional();
      return c ? a : b;
    }
    return c;
  }
  long long logicalOr() {
    long long v = logicalAnd();
    while (accept("||")) {
      const long long r = logicalAnd();
      v = (v || r) ? 1 : 0;
    }
    return v;
  }
  long long logicalAnd() {
    long long v = bitOr();
    while (accept("&&")) {
      const long long r = bitOr();
      v = (v && r) ? 1 : 0;
    }
    return v;
  }
  long long bitOr() {
    long long v = bitXor();
    while (accept("|")) v |= bitXor();
    return v;
  }
  long long bitXor() {
    long long v = bitAnd();
    while (accept("^")) v ^= bitAnd();
    return v;
  }
  long long bitAnd() {
    long long v = equality();
    while (accept("&")) v &= equality();
    return v;
  }
  long long equality() {
    long long v = relational();
    for (;;) {
      if (accept("==")) v = (v == relational());
      else if (accept("!=")) v = (v != relational());
      else return v;
    }
  }
  long long relational() {
    long long v = shift();
    for (;;) {
      if (accept("<=")) v = (v <= shift());
      else if (accept(">=")) v = (v >= shift());
      else if (accept("<")) v = (v < shift());
      else if (accept(">")) v = (v > shift());
      else return v;
    }
  }
  long long shift() {
    long long v = additive();
    for (;;) {
      if (accept("<<")) v = shiftLeft(v, additive());
      else if (accept(">>")) v = shiftRight(v, additive());
      else return v;
    }
  }
  long long additive() {
    long long v = multiplicative();
    for (;;) {
      if (accept("+")) v = add(v, multiplicative());
      else if (accept("-")) v = subtract(v, multiplicative());
      else return v;
    }
  }
  long long multiplicative() {
    long long v = unary();
    for (;;) {
      if (accept("*")) {
        v = multiply(v, unary());
      } else if (accept("/") || accept("%")) {
        const bool divide = m_s[m_i - 1] == '/';
        const long long r = unary();
        if (r == 0) error("division by zero");
        if (r == -1 && v == std::numeric_limits<long long>::min()) overflow(v, divide ? "/" : "%", r);
        v = divide ? v / r : v % r;
      } else {
        return v;
      }
    }
  }
  long long unary() {
    if (accept("!")) {
      const Nesting nesting(*this);
      return !unary();
    }
    if (accept("~")) {
      const Nesting nesting(*this);
      return ~unary();
    }
    if (accept("-")) {
      const Nesting nesting(*this);
      return subtract(0, unary());
    }
    if (accept("+")) {
      const Nesting nesting(*this);
      return unary();
    }
    return primary();
  }
  long long primary() {
    skipSpace();
    if (accept("(")) {
      const long long v = conditional();
      if (!accept(")")) error("missing ')'");
      return v;
    }
    if (m_i < m_s.size() && isDigit(m_s[m_i])) {
      const size_t end = skipPpNumber(m_s, m_i);
      std::string number = m_s.substr(m_i, end - m_i);
      m_i = end;
      while (!number.empty() && (number.back() == 'u' || number.back() == 'U' || number.back() == 'l' || number.back() == 'L'))
        number.pop_back();
      char* stop = nullptr;
      errno = 0;
      const long long v = std::strtoll(number.c_str(), &stop, 0);
      if (stop == number.c_str() || *stop != '\0')
        error("\"" + number + "\" is not an integer (C #if allows integers only)");
      if (errno == ERANGE) error("\"" + number + "\" is outside the range of long long");
      return v;
    }
    if (m_i < m_s.size() && m_s[m_i] == '\'') {
      const size_t end = skipLiteral(m_s, m_i);
      const std::string literal = m_s.substr(m_i, end - m_i);
      m_i = end;
      if (literal.size() == 3) return static_cast<unsigned char>(literal[1]);
      error("character literal " + literal + " is not supported");
    }
    if (m_i < m_s.size() && isIdentStart(m_s[m_i])) {
      // an identifier left after macro expansion is 0 (C rule)
      while (m_i < m_s.size() && isIdentChar(m_s[m_i])) ++m_i;
      return 0;
    }
    if (m_i >= m_s.size()) error("ends early");
    error("unexpected \"" + m_s.substr(m_i) + "\"");
  }

  const std::string& m_s;
  SourceLocation m_where;
  size_t m_i = 0;
  int m_depth = 0;
};

// ---- floating-point expressions of {} ----
class BraceExpression {
 public:
  BraceExpression(const std::string& text, const SourceLocation& where) : m_s(text), m_where(where) {}

  double evaluate() {
    const double v = additive();
    skipSpace();
    if (m_i != m_s.size()) error("unexpected \"" + m_s.substr(m_i) + "\"");
    if (!std::isfinite(v)) error("the value overflows (" + std::to_string(v) + ")");
    return v;
  }

 private:
  [[noreturn]] void error(const std::string& what) {
    fail(m_where, "{" + shortened(trim(m_s)) + "}: " + what);
  }
  void skipSpace() {
    while (m_i < m_s.size() && isSpace(m_s[m_i])) ++m_i;
  }
  bool accept(char c) {
    skipSpace();
    if (m_i < m_s.size() && m_s[m_i] == c) {
      ++m_i;
      return true;
    }
    return false;
  }
  double additive() {
    double v = multiplicative();
    for (;;) {
      if (accept('+')) v += multiplicative();
      else if (accept('-')) v -= multiplicative();
      else return v;
    }
  }
  double multiplicative() {
    double v = unary();
    for (;;) {
      if (accept('*')) {
        v *= unary();
      } else if (accept('/')) {
        const double r = unary();
        if (r == 0) error("division by zero");
        v /= r;
      } else {
        return v;
      }
    }
  }
  double unary() {
    if (++m_depth > kMaxExpressionNesting)
      error("nests deeper than " + std::to_string(kMaxExpressionNesting) + " levels");
    const double v = accept('-') ? -unary() : accept('+') ? unary() : primary();
    --m_depth;
    return v;
  }
  double primary() {
    skipSpace();
    if (accept('(')) {
      const double v = additive();
      if (!accept(')')) error("missing ')'");
      return v;
    }
    if (m_i < m_s.size() && (isDigit(m_s[m_i]) || m_s[m_i] == '.')) {
      const size_t end = skipPpNumber(m_s, m_i);
      const std::string number = m_s.substr(m_i, end - m_i);
      m_i = end;
      char* stop = nullptr;
      const double v = std::strtod(number.c_str(), &stop);
      if (stop == number.c_str() || *stop != '\0') {
        if (number.find_first_of("dD") != std::string::npos)
          error("\"" + number + "\" has a Fortran-style 'd' exponent; write it with 'e'");
        error("\"" + number + "\" is not a number");
      }
      return v;
    }
    if (m_i < m_s.size() && isIdentStart(m_s[m_i])) {
      const size_t start = m_i;
      while (m_i < m_s.size() && isIdentChar(m_s[m_i])) ++m_i;
      error("\"" + m_s.substr(start, m_i - start) + "\" is not a defined macro or a number");
    }
    if (m_i >= m_s.size()) error("ends early");
    error("unexpected \"" + m_s.substr(m_i) + "\"");
  }

  const std::string& m_s;
  SourceLocation m_where;
  size_t m_i = 0;
  int m_depth = 0;
};

struct Conditional {
  bool parent_active = true;  // the enclosing region is active
  bool active = false;        // the current branch is being output
  bool taken = false;         // some branch of this #if was taken
  bool seen_else = false;
  SourceLocation opened;
};

class Preprocessor {
 public:
  explicit Preprocessor(const SimmPreprocessorOptions& options) : m_options(options) {
    for (const auto& [name, value] : options.defines) m_macros[name] = Macro{value, SourceLocation{"<command line>", 0}};
  }

  SimmPreprocessed run(const std::string& text, const std::string& path) {
    processText(text, path, 0);
    return std::move(m_out);
  }

  static std::string readFile(const std::string& path, const SourceLocation& included_from) {
    auto refuse = [&](const std::string& why) -> void {
      if (included_from.file.empty()) throw InputError("SIMM file \"" + path + "\": " + why);
      fail(included_from, "#include \"" + path + "\": " + why);
    };
    // a directory ("."), a FIFO or a device (/dev/zero) is no file to read: refused before
    // opening, so nothing blocks or reads without end
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) refuse("cannot open it (no such file)");
    if (!std::filesystem::is_regular_file(status))
      refuse(std::string("is not a regular file (") +
             (std::filesystem::is_directory(status) ? "a directory" : "a FIFO, socket or device") + ")");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxSimmFileBytes)
      refuse("is " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxSimmFileBytes) +
             " a SIMM file may have");
    std::ifstream in(path, std::ios::binary);
    if (!in) refuse("cannot open it");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  // physical lines -> logical lines (backslash splicing, comments removed), numbered
  struct Logical {
    std::string text;
    int line = 0;
    int physical_lines = 1;
  };

  std::vector<Logical> splitLines(const std::string& text, const std::string& path) {
    // physical lines
    std::vector<std::string> physical;
    {
      std::string current;
      for (char c : text) {
        if (c == '\n') {
          physical.push_back(current);
          current.clear();
        } else {
          current += c == '\r' ? ' ' : c;  // CRLF files: CR is whitespace
        }
      }
      if (!current.empty()) physical.push_back(current);
    }
    // splice backslash-newline
    std::vector<Logical> spliced;
    for (size_t i = 0; i < physical.size(); ++i) {
      Logical l{physical[i], static_cast<int>(i) + 1, 1};
      while (!l.text.empty() && trim(l.text).size() > 0 && trim(l.text).back() == '\\' && i + 1 < physical.size()) {
        std::string t = l.text;
        while (!t.empty() && isSpace(t.back())) t.pop_back();
        t.pop_back();  // the backslash
        l.text = t + physical[++i];
        ++l.physical_lines;
      }
      spliced.push_back(l);
    }
    // remove /* */ comments (may span lines); literals protect their contents
    bool in_comment = false;
    SourceLocation comment_start;
    for (Logical& l : spliced) {
      std::string out;
      const std::string& s = l.text;
      size_t i = 0;
      while (i < s.size()) {
        if (in_comment) {
          if (s.compare(i, 2, "*/") == 0) {
            in_comment = false;
            out += ' ';
            i += 2;
          } else {
            ++i;
          }
        } else if (s.compare(i, 2, "/*") == 0) {
          in_comment = true;
          comment_start = SourceLocation{path, l.line};
          i += 2;
        } else if (s[i] == '"') {
          const size_t end = skipLiteral(s, i);
          out += s.substr(i, end - i);
          i = end;
        } else {
          out += s[i++];
        }
      }
      l.text = out;
    }
    if (in_comment) fail(comment_start, "comment \"/*\" is not closed before the end of the file");
    return spliced;
  }

  bool active() const { return m_stack.empty() || m_stack.back().active; }

  void consult(const std::string& name) {
    for (const auto& entry : m_out.condition_macros)
      if (entry.first == name) return;
    const auto it = m_macros.find(name);
    m_out.condition_macros.emplace_back(name, it == m_macros.end() ? "(undefined)" : trim(it->second.body));
  }

  // macro expansion of a text fragment, C rescanning rules
  std::string expand(const std::string& s, std::set<std::string>& disabled, const SourceLocation& where,
                     int depth = 0) {
    if (depth > 200) fail(where, "macro expansion nests deeper than 200 levels");
    std::string out;
    size_t i = 0;
    while (i < s.size()) {
      const char c = s[i];
      if (c == '"' || c == '\'') {
        const size_t end = skipLiteral(s, i);
        out += s.substr(i, end - i);
        i = end;
      } else if (isDigit(c) || (c == '.' && i + 1 < s.size() && isDigit(s[i + 1]))) {
        const size_t end = skipPpNumber(s, i);
        out += s.substr(i, end - i);
        i = end;
      } else if (isIdentStart(c)) {
        size_t end = i;
        while (end < s.size() && isIdentChar(s[end])) ++end;
        const std::string name = s.substr(i, end - i);
        const auto it = m_macros.find(name);
        if (it != m_macros.end() && !disabled.count(name)) {
          disabled.insert(name);
          out += expand(it->second.body, disabled, where, depth + 1);
          disabled.erase(name);
        } else {
          out += name;
        }
        i = end;
      } else {
        out += c;
        ++i;
      }
    }
    return out;
  }

  // {} evaluation, innermost first, printed as C "%f"
  std::string evaluateBraces(std::string s, const SourceLocation& where) {
    for (;;) {
      const size_t close = s.find('}');
      const size_t first_open = s.find('{');
      if (close == std::string::npos) {
        if (first_open != std::string::npos) fail(where, "\"{\" is not closed on this line");
        return s;
      }
      const size_t open = s.rfind('{', close);
      if (open == std::string::npos) fail(where, "\"}\" without a matching \"{\"");
      const std::string inner = s.substr(open + 1, close - open - 1);
      const double value = BraceExpression(inner, where).evaluate();
      char printed[64];
      std::snprintf(printed, sizeof printed, "%f", value);
      const double reread = std::strtod(printed, nullptr);
      if (std::fabs(reread - value) > 1e-9 * std::max(std::fabs(value), 1e-300)) ++m_out.rounded_expressions;
      s = s.substr(0, open) + printed + s.substr(close + 1);
    }
  }

  // #if / #elif expression: defined() first, then macros, then integer evaluation
  bool evaluateCondition(const std::string& expr, const SourceLocation& where) {
    std::string replaced;
    size_t i = 0;
    while (i < expr.size()) {
      if (isIdentStart(expr[i])) {
        size_t end = i;
        while (end < expr.size() && isIdentChar(expr[end])) ++end;
        const std::string word = expr.substr(i, end - i);
        if (word == "defined") {
          size_t j = end;
          while (j < expr.size() && isSpace(expr[j])) ++j;
          const bool paren = j < expr.size() && expr[j] == '(';
          if (paren) ++j;
          while (j < expr.size() && isSpace(expr[j])) ++j;
          size_t name_end = j;
          while (name_end < expr.size() && isIdentChar(expr[name_end])) ++name_end;
          if (name_end == j) fail(where, "#if: \"defined\" needs a macro name");
          const std::string name = expr.substr(j, name_end - j);
          j = name_end;
          if (paren) {
            while (j < expr.size() && isSpace(expr[j])) ++j;
            if (j >= expr.size() || expr[j] != ')') fail(where, "#if: \"defined(" + name + "\" misses ')'");
            ++j;
          }
          consult(name);
          replaced += m_macros.count(name) ? " 1 " : " 0 ";
          i = j;
        } else {
          consult(word);
          replaced += word;
          i = end;
        }
      } else if (isDigit(expr[i])) {
        const size_t end = skipPpNumber(expr, i);
        replaced += expr.substr(i, end - i);
        i = end;
      } else {
        replaced += expr[i++];
      }
    }
    std::set<std::string> disabled;
    const std::string expanded = expand(replaced, disabled, where);
    if (trim(expanded).empty()) fail(where, "#if with no expression");
    return IfExpression(expanded, where).evaluate() != 0;
  }

  static std::string directiveName(const std::string& rest, size_t& after) {
    size_t i = 0;
    while (i < rest.size() && isSpace(rest[i])) ++i;
    size_t end = i;
    while (end < rest.size() && isIdentChar(rest[end])) ++end;
    after = end;
    return rest.substr(i, end - i);
  }

  void directive(const std::string& line_text, const SourceLocation& where, const std::string& path, int depth) {
    const size_t hash = line_text.find('#');
    const std::string rest = line_text.substr(hash + 1);
    size_t after = 0;
    const std::string name = directiveName(rest, after);
    const std::string argument = trim(rest.substr(after));

    // conditionals are tracked even in skipped regions
    if (name == "if" || name == "ifdef" || name == "ifndef") {
      Conditional c;
      c.parent_active = active();
      c.opened = where;
      if (c.parent_active) {
        bool value = false;
        if (name == "if") {
          value = evaluateCondition(argument, where);
        } else {
          size_t end = 0;
          while (end < argument.size() && isIdentChar(argument[end])) ++end;
          const std::string macro = argument.substr(0, end);
          if (macro.empty()) fail(where, "#" + name + " needs a macro name");
          consult(macro);
          value = m_macros.count(macro) > 0;
          if (name == "ifndef") value = !value;
        }
        c.active = value;
        c.taken = value;
      }
      m_stack.push_back(c);
      return;
    }
    if (name == "elif" || name == "else" || name == "endif") {
      if (m_stack.empty()) fail(where, "#" + name + " without a matching #if");
      Conditional& c = m_stack.back();
      if (name == "endif") {
        m_stack.pop_back();
        return;
      }
      if (c.seen_else)
        fail(where, "#" + name + " after #else (the #if is at " + c.opened.prefix() + "...)");
      if (name == "else") {
        c.seen_else = true;
        c.active = c.parent_active && !c.taken;
        c.taken = c.taken || c.active;
      } else {
        if (c.parent_active && !c.taken) {
          c.active = evaluateCondition(argument, where);
          c.taken = c.active;
        } else {
          c.active = false;
        }
      }
      return;
    }
    if (!active()) return;  // everything else in a skipped region is ignored

    if (name.empty()) return;  // null directive
    if (name == "define") {
      size_t i = 0;
      while (i < argument.size() && isIdentChar(argument[i])) ++i;
      const std::string macro = argument.substr(0, i);
      if (macro.empty() || !isIdentStart(macro[0])) fail(where, "#define needs a macro name, got \"" + argument + "\"");
      if (i < argument.size() && argument[i] == '(')
        fail(where, "#define " + macro + "(...): function-like macros are not supported by this reader");
      m_macros[macro] = Macro{trim(argument.substr(i)), where};
      return;
    }
    if (name == "undef") {
      m_macros.erase(trim(argument));
      return;
    }
    if (name == "include") {
      std::string file = argument;
      if (file.size() >= 2 && ((file.front() == '"' && file.back() == '"') || (file.front() == '<' && file.back() == '>'))) {
        file = file.substr(1, file.size() - 2);
      } else {
        fail(where, "#include needs \"file\" or <file>, got \"" + argument + "\"");
      }
      const std::string resolved = !file.empty() && file[0] == '/' ? file : directoryOf(path) + "/" + file;
      if (depth + 1 > m_options.max_include_depth)
        fail(where, "#include \"" + file + "\": nested deeper than " + std::to_string(m_options.max_include_depth) +
                        " files (an include loop?)");
      const std::string included = readFile(resolved, where);
      m_total_bytes += included.size();
      if (m_total_bytes > m_options.max_included_bytes)
        fail(where, "#include \"" + file + "\": the included files, each inclusion counted, exceed " +
                        std::to_string(m_options.max_included_bytes) + " bytes");
      processText(included, resolved, depth + 1);
      return;
    }
    if (name == "error") fail(where, "#error " + argument);
    if (name == "pragma" || name == "ident" || name == "line" || name == "warning") return;
    fail(where, "unknown preprocessor directive \"#" + name + "\"");
  }

  void processText(const std::string& text, const std::string& path, int depth) {
    m_out.files.push_back(path);
    const size_t stack_depth = m_stack.size();
    const std::vector<Logical> lines = splitLines(text, path);
    for (const Logical& l : lines) {
      const SourceLocation where{path, l.line};
      const std::string trimmed = trim(l.text);
      if (!trimmed.empty() && trimmed[0] == '#') {
        directive(trimmed, where, path, depth);
        m_out.lines.push_back(SimmLine{"", where});
      } else if (!active()) {
        m_out.lines.push_back(SimmLine{"", where});
      } else {
        std::set<std::string> disabled;
        const std::string expanded = expand(l.text, disabled, where);
        m_out.lines.push_back(SimmLine{evaluateBraces(expanded, where), where});
      }
      for (int extra = 1; extra < l.physical_lines; ++extra)
        m_out.lines.push_back(SimmLine{"", SourceLocation{path, l.line + extra}});
    }
    if (m_stack.size() > stack_depth)
      fail(m_stack.back().opened, "#if without a matching #endif before the end of " + path);
  }

  SimmPreprocessorOptions m_options;
  std::map<std::string, Macro> m_macros;
  std::uintmax_t m_total_bytes = 0;  // bytes of the included files so far
  std::vector<Conditional> m_stack;
  SimmPreprocessed m_out;
};

}  // namespace

SimmPreprocessed preprocessSimmText(const std::string& text, const std::string& path,
                                    const SimmPreprocessorOptions& options) {
  return Preprocessor(options).run(text, path);
}

SimmPreprocessed preprocessSimmFile(const std::string& path, const SimmPreprocessorOptions& options) {
  return preprocessSimmText(Preprocessor::readFile(path, SourceLocation{}), path, options);
}

}  // namespace myospace
