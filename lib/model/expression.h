#pragma once
/// @file expression.h
/// Arithmetic expressions of force laws (docs/model-format.md, `<coordinate_expression>`,
/// `<point_expression>`; OpenSim's ExpressionBasedCoordinateForce and
/// ExpressionBasedPointToPointForce, which use Lepton). Parsed once, when the model is
/// built, into a postfix program that evaluate() runs at every right-hand side without
/// allocating.
///
/// Syntax (Lepton's, without its ";"-separated subexpressions):
///   expression := term (("+" | "-") term)*
///   term       := unary (("*" | "/") unary)*
///   unary      := "-" unary | power           (-x^2 is -(x^2), as Lepton)
///   power      := primary ("^" unary)?        (right associative: 2^3^2 = 2^9)
///   primary    := number | variable | function "(" expression ("," expression)* ")"
///                 | "(" expression ")"
/// Numbers are decimal (digits, at most one point, an optional exponent: "1.5e-3"); no
/// sign, hexadecimal, inf or nan. Variables are the names the caller allows. Functions
/// (arity): sqrt exp log sin cos tan sec csc cot asin acos atan sinh cosh tanh erf erfc
/// abs square cube recip step delta (1), min max atan2 pow (2); step(x) = 1 for x >= 0
/// else 0 and delta(x) = 1 for x = 0 else 0 (Lepton). atan2 and pow are not Lepton's
/// (OpenSim 4.6 refuses them; parse()'s lepton_only does too). Whitespace separates tokens. Limits: 4096 characters and
/// 32 levels of nesting (parentheses, function calls, unary minus, "^").

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace myospace {

/// A syntax error: what() is `"TEXT" at character N: PROBLEM` (N 1-based; TEXT shortened
/// around N when long).
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(const std::string& message, int position) : std::runtime_error(message), m_position(position) {}
  /// 1-based character of the problem (text length + 1: at the end).
  int position() const { return m_position; }

 private:
  int m_position;
};

class Expression {
 public:
  static constexpr int kMaxLength = 4096;
  static constexpr int kMaxNesting = 32;

  /// The constant 0.
  Expression();
  /// Parses `text` over `variables` (their order is evaluate()'s argument order). With
  /// `lepton_only`, atan2 and pow are unknown functions, as in OpenSim 4.6 (for .osim files).
  /// @throws ExpressionError for a syntax error, an unknown name, a wrong argument count.
  static Expression parse(const std::string& text, const std::vector<std::string>& variables,
                          bool lepton_only = false);

  /// The value at `values` (one per variable, in parse()'s order). Never throws; IEEE
  /// results (log(-1) is NaN, 1/0 is inf).
  double evaluate(const double* values) const;
  double evaluate(std::initializer_list<double> values) const { return evaluate(values.begin()); }

  const std::string& text() const { return m_text; }
  int numVariables() const { return m_num_variables; }

  enum class Op : unsigned char;
  struct Instruction {
    Op op;
    int variable;  // Load: index into the values
    double value;  // Constant
  };

 private:
  friend class ExpressionParser;
  std::string m_text;
  int m_num_variables = 0;
  std::vector<Instruction> m_code;
  int m_stack_size = 1;
};

}  // namespace myospace
