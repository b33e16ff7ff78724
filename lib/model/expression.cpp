/// @file expression.cpp
/// The expression parser (recursive descent, bounded nesting) and the postfix evaluator
/// (expression.h). Constant subexpressions are folded at parse time.

#include "model/expression.h"

#include <cctype>
#include <cmath>
#include <cstring>

#include "common/decimal.h"
#include "common/error.h"

namespace myospace {

enum class Expression::Op : unsigned char {
  Constant, Load,  // push
  Negate, Sqrt, Exp, Log, Sin, Cos, Tan, Sec, Csc, Cot, Asin, Acos, Atan, Sinh, Cosh, Tanh, Erf, Erfc,
  Abs, Square, Cube, Recip, Step, Delta,  // one argument
  Add, Subtract, Multiply, Divide, Power, Min, Max, Atan2  // two arguments
};

namespace {

using Op = Expression::Op;

constexpr int kMaxStack = 256;  // evaluate()'s fixed stack; parse() checks the program fits

bool isBinary(Op op) { return op >= Op::Add; }

struct FunctionName {
  const char* name;
  Op op;
  int arity;
};

const FunctionName kFunctions[] = {
    {"sqrt", Op::Sqrt, 1},   {"exp", Op::Exp, 1},     {"log", Op::Log, 1},     {"sin", Op::Sin, 1},
    {"cos", Op::Cos, 1},     {"tan", Op::Tan, 1},     {"sec", Op::Sec, 1},     {"csc", Op::Csc, 1},
    {"cot", Op::Cot, 1},     {"asin", Op::Asin, 1},   {"acos", Op::Acos, 1},   {"atan", Op::Atan, 1},
    {"sinh", Op::Sinh, 1},   {"cosh", Op::Cosh, 1},   {"tanh", Op::Tanh, 1},   {"erf", Op::Erf, 1},
    {"erfc", Op::Erfc, 1},   {"abs", Op::Abs, 1},     {"square", Op::Square, 1}, {"cube", Op::Cube, 1},
    {"recip", Op::Recip, 1}, {"step", Op::Step, 1},   {"delta", Op::Delta, 1}, {"min", Op::Min, 2},
    {"max", Op::Max, 2},     {"atan2", Op::Atan2, 2}, {"pow", Op::Power, 2},
};

double apply1(Op op, double x) {
  switch (op) {
    case Op::Negate: return -x;
    case Op::Sqrt: return std::sqrt(x);
    case Op::Exp: return std::exp(x);
    case Op::Log: return std::log(x);
    case Op::Sin: return std::sin(x);
    case Op::Cos: return std::cos(x);
    case Op::Tan: return std::tan(x);
    case Op::Sec: return 1.0 / std::cos(x);
    case Op::Csc: return 1.0 / std::sin(x);
    case Op::Cot: return 1.0 / std::tan(x);
    case Op::Asin: return std::asin(x);
    case Op::Acos: return std::acos(x);
    case Op::Atan: return std::atan(x);
    case Op::Sinh: return std::sinh(x);
    case Op::Cosh: return std::cosh(x);
    case Op::Tanh: return std::tanh(x);
    case Op::Erf: return std::erf(x);
    case Op::Erfc: return std::erfc(x);
    case Op::Abs: return std::fabs(x);
    case Op::Square: return x * x;
    case Op::Cube: return x * x * x;
    case Op::Recip: return 1.0 / x;
    case Op::Step: return x >= 0.0 ? 1.0 : 0.0;   // Lepton: 1 at x >= 0
    case Op::Delta: return x == 0.0 ? 1.0 : 0.0;  // Lepton: 1 at x = 0
    default: return std::nan("");
  }
}

double apply2(Op op, double a, double b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Subtract: return a - b;
    case Op::Multiply: return a * b;
    case Op::Divide: return a / b;
    case Op::Power: return std::pow(a, b);
    case Op::Min: return std::fmin(a, b);
    case Op::Max: return std::fmax(a, b);
    case Op::Atan2: return std::atan2(a, b);
    default: return std::nan("");
  }
}

bool isNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// `text` quoted, shortened to a window around `at` (0-based) when long
std::string excerpt(const std::string& text, size_t at) {
  constexpr size_t kWindow = 30;
  if (text.size() <= 2 * kWindow) return "\"" + text + "\"";
  const size_t begin = at > kWindow ? at - kWindow : 0;
  const size_t end = std::min(text.size(), begin + 2 * kWindow);
  return std::string(begin > 0 ? "\"..." : "\"") + text.substr(begin, end - begin) + (end < text.size() ? "...\"" : "\"");
}

}  // namespace

/// Recursive descent over the text, emitting postfix code; every recursion passes through
/// unary(), which bounds the nesting.
class ExpressionParser {
 public:
  ExpressionParser(const std::string& text, const std::vector<std::string>& variables, bool lepton_only)
      : m_text(text), m_variables(variables), m_lepton_only(lepton_only) {}

  Expression run() {
    if (m_text.size() > static_cast<size_t>(Expression::kMaxLength))
      fail(Expression::kMaxLength, "longer than " + std::to_string(Expression::kMaxLength) + " characters");
    for (size_t i = 0; i < m_text.size(); ++i)
      if (m_text[i] == ';') fail(i, "\";\" subexpressions are not supported");
    skipSpace();
    if (m_pos == m_text.size()) fail(m_pos, "empty expression");
    expression();
    if (m_pos != m_text.size()) fail(m_pos, "unexpected " + found());
    Expression e;
    e.m_text = m_text;
    e.m_num_variables = static_cast<int>(m_variables.size());
    e.m_code = std::move(m_code);
    e.m_stack_size = m_max_depth;
    return e;
  }

 private:
  [[noreturn]] void fail(size_t at, const std::string& problem) const {
    throw ExpressionError(excerpt(m_text, at) + " at character " + std::to_string(at + 1) + ": " + problem,
                          static_cast<int>(at + 1));
  }

  char peek() const { return m_pos < m_text.size() ? m_text[m_pos] : '\0'; }
  void skipSpace() {
    while (m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
  }
  // the token at m_pos, for messages
  std::string found() const {
    if (m_pos >= m_text.size()) return "end of expression";
    size_t end = m_pos + 1;
    if (isNameChar(m_text[m_pos]))
      while (end < m_text.size() && isNameChar(m_text[end])) ++end;
    return "\"" + m_text.substr(m_pos, std::min<size_t>(end - m_pos, 20)) + "\"";
  }

  void expression() {  // term (("+" | "-") term)*
    term();
    for (char c = peek(); c == '+' || c == '-'; c = peek()) {
      ++m_pos;
      skipSpace();
      term();
      emit(c == '+' ? Op::Add : Op::Subtract);
    }
  }

  void term() {  // unary (("*" | "/") unary)*
    unary();
    for (char c = peek(); c == '*' || c == '/'; c = peek()) {
      ++m_pos;
      skipSpace();
      unary();
      emit(c == '*' ? Op::Multiply : Op::Divide);
    }
  }

  void unary() {  // "-" unary | power
    if (++m_nesting > Expression::kMaxNesting)
      fail(m_pos, "nested more than " + std::to_string(Expression::kMaxNesting) + " levels deep");
    if (peek() == '-') {
      ++m_pos;
      skipSpace();
      unary();
      emit(Op::Negate);
    } else {
      power();
    }
    --m_nesting;
  }

  void power() {  // primary ("^" unary)?
    primary();
    if (peek() == '^') {
      ++m_pos;
      skipSpace();
      unary();
      emit(Op::Power);
    }
  }

  void primary() {
    const size_t start = m_pos;
    const char c = peek();
    if (isDigit(c) || c == '.') {
      number();
    } else if (isNameStart(c)) {
      while (m_pos < m_text.size() && isNameChar(m_text[m_pos])) ++m_pos;
      const std::string name = m_text.substr(start, m_pos - start);
      skipSpace();
      if (peek() == '(') call(name, start);
      else variable(name, start);
    } else if (c == '(') {
      ++m_pos;
      skipSpace();
      expression();
      if (peek() != ')') fail(m_pos, "expected \")\" to close the \"(\" at character " + std::to_string(start + 1) +
                                         ", found " + found());
      ++m_pos;
    } else {
      fail(m_pos, "expected a number, a variable, a function or \"(\", found " + found());
    }
    skipSpace();
  }

  // Lepton's number token: digits and at most one ".", then an optional exponent
  void number() {
    const size_t start = m_pos;
    while (isDigit(peek())) ++m_pos;
    if (peek() == '.') {
      ++m_pos;
      while (isDigit(peek())) ++m_pos;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++m_pos;
      if (peek() == '+' || peek() == '-') ++m_pos;
      while (isDigit(peek())) ++m_pos;
    }
    const std::string token = m_text.substr(start, m_pos - start);
    double value = 0;
    if (!parseDecimal(token, value))
      fail(start, "\"" + token + "\" is not a decimal number (digits, at most one point, an optional exponent)");
    if (isNameChar(peek())) fail(m_pos, "unexpected " + found() + " after the number \"" + token + "\"");
    push({Op::Constant, 0, value});
  }

  void variable(const std::string& name, size_t start) {
    for (size_t i = 0; i < m_variables.size(); ++i)
      if (m_variables[i] == name) return push({Op::Load, static_cast<int>(i), 0.0});
    std::string allowed;
    for (const std::string& v : m_variables) allowed += (allowed.empty() ? "" : ", ") + v;
    fail(start, "unknown variable \"" + name + "\" (the variables are " + (allowed.empty() ? "none" : allowed) +
                    "; a function needs \"(\")");
  }

  void call(const std::string& name, size_t start) {
    const FunctionName* f = nullptr;
    for (const FunctionName& k : kFunctions)
      if (name == k.name) f = &k;
    if (f == nullptr) fail(start, "unknown function \"" + name + "\"");
    if (m_lepton_only && (f->op == Op::Atan2 || f->op == Op::Power))
      fail(start, "unknown function \"" + name + "\" (not one of OpenSim's Lepton functions; use x^y for pow)");
    ++m_pos;  // "("
    skipSpace();
    int count = 0;
    for (;;) {
      expression();
      ++count;
      if (peek() != ',') break;
      ++m_pos;
      skipSpace();
    }
    if (peek() != ')') fail(m_pos, "expected \",\" or \")\" in the arguments of " + name + "(), found " + found());
    ++m_pos;
    if (count != f->arity)
      fail(start, name + "() takes " + std::to_string(f->arity) + " argument" + (f->arity == 1 ? "" : "s") +
                      ", given " + std::to_string(count));
    emit(f->op);
  }

  void push(const Expression::Instruction& in) {
    m_code.push_back(in);
    if (++m_depth > m_max_depth) m_max_depth = m_depth;
    if (m_max_depth > kMaxStack) fail(m_pos, "too complex (more than " + std::to_string(kMaxStack) + " pending values)");
  }

  // emits an operation on the top one or two values; constants are folded
  void emit(Op op) {
    const size_t n = m_code.size();
    if (isBinary(op)) {
      --m_depth;
      if (n >= 2 && m_code[n - 1].op == Op::Constant && m_code[n - 2].op == Op::Constant) {
        m_code[n - 2].value = apply2(op, m_code[n - 2].value, m_code[n - 1].value);
        m_code.pop_back();
        return;
      }
      // x^2 and x^3 as products, as Lepton's optimize() makes them (pow is slower)
      if (op == Op::Power && n >= 1 && m_code[n - 1].op == Op::Constant &&
          (m_code[n - 1].value == 2.0 || m_code[n - 1].value == 3.0)) {
        const Op product = m_code[n - 1].value == 2.0 ? Op::Square : Op::Cube;
        m_code.pop_back();
        m_code.push_back({product, 0, 0.0});
        return;
      }
    } else if (n >= 1 && m_code[n - 1].op == Op::Constant) {
      m_code[n - 1].value = apply1(op, m_code[n - 1].value);
      return;
    }
    m_code.push_back({op, 0, 0.0});
  }

  const std::string& m_text;
  const std::vector<std::string>& m_variables;
  bool m_lepton_only;
  size_t m_pos = 0;
  int m_nesting = 0;
  int m_depth = 0, m_max_depth = 0;
  std::vector<Expression::Instruction> m_code;
};

Expression::Expression() : m_code{{Op::Constant, 0, 0.0}} {}

Expression Expression::parse(const std::string& text, const std::vector<std::string>& variables,
                             bool lepton_only) {
  return ExpressionParser(text, variables, lepton_only).run();
}

double Expression::evaluate(const double* values) const {
  double stack[kMaxStack];
  int top = -1;  // index of the top value
  for (const Instruction& in : m_code) {
    switch (in.op) {
      case Op::Constant: stack[++top] = in.value; break;
      case Op::Load: stack[++top] = values[in.variable]; break;
      case Op::Add: --top, stack[top] += stack[top + 1]; break;
      case Op::Subtract: --top, stack[top] -= stack[top + 1]; break;
      case Op::Multiply: --top, stack[top] *= stack[top + 1]; break;
      case Op::Divide: --top, stack[top] /= stack[top + 1]; break;
      default:
        if (isBinary(in.op)) --top, stack[top] = apply2(in.op, stack[top], stack[top + 1]);
        else stack[top] = apply1(in.op, stack[top]);
    }
  }
  return stack[0];
}

}  // namespace myospace
