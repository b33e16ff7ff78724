// The force-law expression evaluator (model/expression.h): values against closed forms,
// Lepton's precedence and associativity, constant folding, errors with their positions,
// the nesting and length bounds on hostile input.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "model/expression.h"

using namespace myospace;
using Catch::Matchers::Contains;

namespace {

// read at run time, so that the compiler's correctly rounded constant folding of sin(0.7)
// cannot differ from the library's sin in the last bit
volatile double g_q = 0.7, g_qdot = -1.3;

double eval(const std::string& text, double q = 0.7, double qdot = -1.3) {
  return Expression::parse(text, {"q", "qdot"}).evaluate({q, qdot});
}

// the error position of `text`, 0 if it parses
int errorAt(const std::string& text) {
  try {
    Expression::parse(text, {"q", "qdot"});
  } catch (const ExpressionError& e) {
    return e.position();
  }
  return 0;
}

}  // namespace

TEST_CASE("expressions evaluate to their closed forms") {
  const double q = g_q, qdot = g_qdot;
  // the same operations in C++: results agree to the last bit (one rounding per operation)
  CHECK(eval("-10*q-0.5*qdot") == -10 * q - 0.5 * qdot);
  CHECK(eval("q*q*q - qdot/4 + 1e-3") == q * q * q - qdot / 4 + 1e-3);
  CHECK(eval("sqrt(q) + exp(qdot) + log(q)") == std::sqrt(q) + std::exp(qdot) + std::log(q));
  CHECK(eval("sin(q)*cos(qdot) - tan(q)") == std::sin(q) * std::cos(qdot) - std::tan(q));
  CHECK(eval("asin(q) + acos(q) + atan(qdot)") == std::asin(q) + std::acos(q) + std::atan(qdot));
  CHECK(eval("sinh(q) - cosh(qdot) * tanh(q)") == std::sinh(q) - std::cosh(qdot) * std::tanh(q));
  CHECK(eval("sec(q) + csc(q) + cot(q)") == 1 / std::cos(q) + 1 / std::sin(q) + 1 / std::tan(q));
  CHECK(eval("erf(q) + erfc(qdot)") == std::erf(q) + std::erfc(qdot));
  CHECK(eval("abs(qdot) + square(qdot) + cube(q) + recip(qdot)") ==
        std::fabs(qdot) + qdot * qdot + q * q * q + 1 / qdot);
  CHECK(eval("min(q, qdot) + 10*max(q, qdot)") == qdot + 10 * q);
  CHECK(eval("atan2(q, qdot)") == std::atan2(q, qdot));
  CHECK(eval("pow(q, 2.5)") == std::pow(q, 2.5));
  CHECK(eval("q^2.5") == std::pow(q, 2.5));
  CHECK(eval("q^2 + qdot^3") == q * q + qdot * qdot * qdot);  // products, as Lepton's optimize()
  // Lepton's step and delta: 1 at x >= 0 and at x = 0
  CHECK(eval("step(q)") == 1);
  CHECK(eval("step(qdot)") == 0);
  CHECK(eval("step(q)", 0.0) == 1);
  CHECK(eval("delta(q)", 0.0) == 1);
  CHECK(eval("delta(q)") == 0);
  // numbers: decimal with a point and an exponent
  CHECK(eval(".5 + 5. + 2.5e-1 + 1E2 + 3e+0") == 0.5 + 5.0 + 0.25 + 100 + 3);
  // IEEE results, never an exception at evaluation
  CHECK(std::isnan(eval("log(-1)")));
  CHECK(eval("1/(q-q)") == std::numeric_limits<double>::infinity());
  // whitespace separates tokens
  CHECK(eval("  -10 *\tq\n - 0.5 * qdot ") == -10 * q - 0.5 * qdot);
  // the default expression is the constant 0
  CHECK(Expression().evaluate(nullptr) == 0);
}

TEST_CASE("expressions follow Lepton's precedence and associativity") {
  CHECK(eval("1 + 2*3") == 7);
  CHECK(eval("(1 + 2)*3") == 9);
  CHECK(eval("8/4/2") == 1);        // left associative
  CHECK(eval("8 - 4 - 2") == 2);    // left associative
  CHECK(eval("2^3^2") == 512);      // right associative: 2^(3^2)
  CHECK(eval("-2^2") == -4);        // unary minus below ^: -(2^2)
  CHECK(eval("2^-1") == 0.5);       // a negative exponent
  CHECK(eval("2^-3^2") == std::pow(2.0, -9.0));
  CHECK(eval("2*-3") == -6);
  CHECK(eval("2--3") == 5);
  CHECK(eval("--q") == 0.7);
  CHECK(eval("-q*qdot") == -0.7 * -1.3);
  CHECK(eval("2*3^2") == 18);
  CHECK(eval("max(1, 2) ^ 2") == 4);
}

TEST_CASE("constant subexpressions are folded at parse time") {
  const Expression folded = Expression::parse("2*3 + sin(0) - (4 - 1)^2", {"x"});
  CHECK(folded.evaluate({123.0}) == -3);
  const Expression linear = Expression::parse("-10*x", {"x"});
  CHECK(linear.evaluate({2.0}) == -20);
  CHECK(linear.text() == "-10*x");
  CHECK(linear.numVariables() == 1);
}

TEST_CASE("expression errors name the text, the position and the problem") {
  CHECK_THROWS_WITH(Expression::parse("-10*q-", {"q", "qdot"}),
                    Contains("\"-10*q-\" at character 7: expected a number, a variable, a function or \"(\", found "
                             "end of expression"));
  CHECK_THROWS_WITH(Expression::parse("x + 1", {"q", "qdot"}),
                    Contains("at character 1: unknown variable \"x\" (the variables are q, qdot"));
  CHECK_THROWS_WITH(Expression::parse("foo(q)", {"q"}), Contains("at character 1: unknown function \"foo\""));
  CHECK_THROWS_WITH(Expression::parse("q + pow(q)", {"q"}),
                    Contains("at character 5: pow() takes 2 arguments, given 1"));
  CHECK_THROWS_WITH(Expression::parse("sin(q, q)", {"q"}), Contains("sin() takes 1 argument, given 2"));
  CHECK_THROWS_WITH(Expression::parse("(q + 1", {"q"}),
                    Contains("at character 7: expected \")\" to close the \"(\" at character 1"));
  CHECK_THROWS_WITH(Expression::parse("q)", {"q"}), Contains("at character 2: unexpected \")\""));
  CHECK_THROWS_WITH(Expression::parse("2e", {"q"}), Contains("\"2e\" is not a decimal number"));
  CHECK_THROWS_WITH(Expression::parse("", {"q"}), Contains("empty expression"));
  CHECK_THROWS_WITH(Expression::parse("q;a=1", {"q"}), Contains("\";\" subexpressions are not supported"));
  CHECK_THROWS_WITH(Expression::parse("+q", {"q"}), Contains("at character 1: expected a number"));
  CHECK(errorAt("2q") == 2);        // no implicit multiplication
  CHECK(errorAt("q 2") == 3);       // two values side by side
  CHECK(errorAt("1.2.3") == 4);
  CHECK(errorAt("0x1F") == 2);      // no hexadecimal
  CHECK(errorAt("inf") == 1);       // not a number: an unknown variable
  CHECK(errorAt("sin()") == 5);
  CHECK(errorAt("q @ 1") == 3);
  CHECK(errorAt("q * * 2") == 5);
  // OpenSim's Lepton has no atan2 and no pow: refused when asked for Lepton's functions only
  CHECK_THROWS_WITH(Expression::parse("1 + atan2(q, 1)", {"q"}, /*lepton_only=*/true),
                    Contains("at character 5: unknown function \"atan2\" (not one of OpenSim's Lepton functions"));
  CHECK_THROWS_WITH(Expression::parse("pow(q, 2)", {"q"}, true), Contains("unknown function \"pow\""));
  CHECK(Expression::parse("q^2 + sqrt(q)", {"q"}, true).evaluate({4.0}) == 18);
}

TEST_CASE("hostile expressions fail fast at the nesting and length bounds") {
  // 32 levels parse, 33 do not; a deep input stops at the 33rd level
  const std::string ok = std::string(31, '(') + "q" + std::string(31, ')');
  CHECK(eval(ok) == 0.7);
  CHECK(errorAt(std::string(33, '(') + "q" + std::string(33, ')')) == 33);
  CHECK_THROWS_WITH(Expression::parse(std::string(4000, '('), {"q"}), Contains("nested more than 32 levels deep"));
  CHECK_THROWS_WITH(Expression::parse(std::string(4000, '-') + "q", {"q"}), Contains("nested more than 32 levels"));
  CHECK_THROWS_WITH(Expression::parse("2" + std::string(4000, '^') + "2", {"q"}), Contains("expected a number"));
  std::string powers = "q";
  for (int i = 0; i < 40; ++i) powers += "^q";
  CHECK_THROWS_WITH(Expression::parse(powers, {"q"}), Contains("nested more than 32 levels"));
  // long flat sums are fine (no recursion per term); longer than 4096 characters is refused
  std::string sum = "q";
  while (sum.size() < 4000) sum += "+q";
  CHECK(Expression::parse(sum, {"q"}).evaluate({1.0}) == static_cast<double>((sum.size() + 1) / 2));
  CHECK_THROWS_WITH(Expression::parse(sum + sum, {"q"}), Contains("longer than 4096 characters"));
  // a long text is quoted shortened around the problem
  CHECK_THROWS_WITH(Expression::parse(sum + "+", {"q"}), Contains("+q+q+\" at character 4003: expected a number"));
}
