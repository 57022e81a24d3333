// The `function` term: its expression language (precedence, functions,
// comparisons), its variables inside an engine, and its located errors.
// Expected values are the same formulas written out in C++.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/term.hpp>

namespace {

using fuzzy::EngineSpec;
using fuzzy::Shape;
using fuzzy::Term;

Term function(std::string name, std::string expression) {
  Term t;
  t.name = std::move(name);
  t.shape = Shape::function;
  t.expression = std::move(expression);
  return t;
}

double f(const std::string& expression, double x = 0.0) {
  return fuzzy::membership(function("f", expression), x);
}

std::string error_of(const std::string& expression, std::vector<std::string> names = {}) {
  const auto problem = fuzzy::check_expression(expression, names);
  return problem ? *problem : "no error";
}

TEST(FunctionExpression, ArithmeticAndPrecedence) {
  EXPECT_DOUBLE_EQ(f("1 + 2 * 3"), 1 + 2 * 3);
  EXPECT_DOUBLE_EQ(f("(1 + 2) * 3"), (1 + 2) * 3);
  EXPECT_DOUBLE_EQ(f("10 / 4 - 1"), 10.0 / 4 - 1);
  EXPECT_DOUBLE_EQ(f("7 % 3"), std::fmod(7, 3));
  EXPECT_DOUBLE_EQ(f("-7.5 % 2"), std::fmod(-7.5, 2));
  EXPECT_DOUBLE_EQ(f("2 ^ 3 ^ 2"), std::pow(2, std::pow(3, 2)));  // right-associative
  EXPECT_DOUBLE_EQ(f("-2 ^ 2"), -std::pow(2, 2));                 // ^ binds tighter than -
  EXPECT_DOUBLE_EQ(f("2 ^ -1"), 0.5);
  EXPECT_DOUBLE_EQ(f("--3"), 3);
  EXPECT_DOUBLE_EQ(f("~3 + +4"), 1);
  EXPECT_DOUBLE_EQ(f("1.5e2 + .5 + 2E-1"), 150.7);
  EXPECT_DOUBLE_EQ(f("2 * x ^ 2 - 3 * x + 1", 1.5), 2 * 1.5 * 1.5 - 3 * 1.5 + 1);
  EXPECT_DOUBLE_EQ(f("x", -4.25), -4.25);
  EXPECT_DOUBLE_EQ(f("pi"), std::numbers::pi);
}

TEST(FunctionExpression, ComparisonsAndLogic) {
  EXPECT_EQ(f("x > 1", 2), 1.0);
  EXPECT_EQ(f("x > 1", 1), 0.0);
  EXPECT_EQ(f("x >= 1", 1), 1.0);
  EXPECT_EQ(f("x < 1", 1), 0.0);
  EXPECT_EQ(f("x <= 1", 1), 1.0);
  EXPECT_EQ(f("x == 2", 2), 1.0);
  EXPECT_EQ(f("x != 2", 2), 0.0);
  EXPECT_EQ(f("1 + 1 == 2"), 1.0);  // comparisons bind looser than arithmetic
  EXPECT_EQ(f("1 == 1 and 2 != 3"), 1.0);
  EXPECT_EQ(f("0 or 1"), 1.0);
  EXPECT_EQ(f("0 or 0"), 0.0);
  EXPECT_EQ(f("1 and 0 or 1"), 1.0);  // and binds tighter than or
  EXPECT_EQ(f("!(x > 1)", 2), 0.0);
  EXPECT_EQ(f("!0"), 1.0);
  // A piecewise definition by comparisons: 2x below 1, 3 - x above.
  const std::string piecewise = "(x < 1) * 2 * x + (x >= 1) * (3 - x)";
  EXPECT_DOUBLE_EQ(f(piecewise, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(f(piecewise, 2.5), 0.5);
  // fuzzylite's comparison functions.
  EXPECT_EQ(f("gt(3, 2) + ge(2, 2) + eq(1, 1) + neq(1, 2) + le(1, 1) + lt(0, 1)"), 6.0);
  EXPECT_EQ(f("gt(2, 3) + lt(1, 0)"), 0.0);
}

TEST(FunctionExpression, MathFunctions) {
  const double x = 0.7;
  EXPECT_DOUBLE_EQ(f("sin(x) + cos(x) + tan(x)", x), std::sin(x) + std::cos(x) + std::tan(x));
  EXPECT_DOUBLE_EQ(f("asin(x) + acos(x) + atan(x)", x), std::asin(x) + std::acos(x) + std::atan(x));
  EXPECT_DOUBLE_EQ(f("sinh(x) * cosh(x) / tanh(x)", x), std::sinh(x) * std::cosh(x) / std::tanh(x));
  EXPECT_DOUBLE_EQ(f("exp(x) + log(x) + log10(x) + log1p(x)", x),
                   std::exp(x) + std::log(x) + std::log10(x) + std::log1p(x));
  EXPECT_DOUBLE_EQ(f("asinh(x) + atanh(x) + acosh(1 + x)", x),
                   std::asinh(x) + std::atanh(x) + std::acosh(1 + x));
  EXPECT_DOUBLE_EQ(f("sqrt(16) + fabs(-2) + abs(-3)"), 4 + 2 + 3);
  EXPECT_DOUBLE_EQ(f("floor(-1.5) + ceil(-1.5) + round(2.5) + round(-2.5)"),
                   std::floor(-1.5) + std::ceil(-1.5) + 3 - 3);
  EXPECT_DOUBLE_EQ(f("pow(2, 10) + fmod(7, 4) + atan2(1, 1)"), 1024 + 3 + std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(f("min(3, -1) + max(3, -1)"), -1 + 3);
  EXPECT_DOUBLE_EQ(f("max(0, 1 - fabs(x - 5) / 2)", 4.5), 0.75);
}

TEST(FunctionExpression, NanAndDomainErrorsPropagate) {
  EXPECT_TRUE(std::isnan(f("sqrt(-1)")));
  EXPECT_TRUE(std::isnan(f("x + 1", std::nan(""))));
  EXPECT_TRUE(std::isinf(f("1 / 0")));
  EXPECT_TRUE(std::isnan(f("0 / 0")));
}

TEST(FunctionExpression, LocatedErrors) {
  EXPECT_EQ(error_of(""), "column 1: empty expression");
  EXPECT_EQ(error_of("   "), "column 4: empty expression");
  EXPECT_EQ(error_of("x + y"), "column 5: unknown variable (variables: x) 'y'");
  EXPECT_EQ(error_of("a * b", {"a"}), "column 5: unknown variable (variables: x, a) 'b'");
  EXPECT_EQ(error_of("x +"), "column 4: expected a number, a name or '(' at the end");
  EXPECT_EQ(error_of("(x + 1"), "column 7: expected ')' to close the '(' at column 1");
  EXPECT_EQ(error_of("x + 1)"), "column 6: unexpected text ')'");
  EXPECT_EQ(error_of("2 x"), "column 3: unexpected text 'x'");
  EXPECT_EQ(error_of("x # 2"), "column 3: unexpected text '# 2'");
  EXPECT_EQ(error_of("sin(x, 1)"), "column 1: sin takes 1 argument, got 2 'sin'");
  EXPECT_EQ(error_of("pow(2)"), "column 1: pow takes 2 arguments, got 1 'pow'");
  EXPECT_EQ(error_of("max(1 2)"), "column 7: expected ',' or ')' in the call of max '2)'");
  EXPECT_EQ(error_of("1.2.3"), "column 1: bad number '1.2.3'");
  const std::string unknown = error_of("1 + sine(x)");
  EXPECT_EQ(unknown.substr(0, 39), "column 5: unknown function (functions: ");
  EXPECT_NE(unknown.find("fabs"), std::string::npos);
  EXPECT_EQ(unknown.substr(unknown.size() - 7), " 'sine'");
  // Depth limits: deep nesting is an error, not a stack overflow.
  EXPECT_NE(error_of(std::string(1000, '(') + "1" + std::string(1000, ')')).find("too deeply"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(1000, '-') + "1").find("too deeply"), std::string::npos);
  std::string long_sum = "1";
  for (int i = 0; i < 100; ++i) long_sum = "1 + (" + long_sum + ")";
  EXPECT_NE(error_of(long_sum), "no error");
  std::string flat_sum = "1";
  for (int i = 0; i < 1000; ++i) flat_sum += " + 1";
  EXPECT_EQ(error_of(flat_sum), "no error");  // a long flat sum needs a stack of 2
  EXPECT_DOUBLE_EQ(f(flat_sum), 1001);
}

// An engine: y = sum of inputs through a function consequent, and an input
// term written as a function (a triangle 3..5..7).
EngineSpec engine_spec() {
  EngineSpec s;
  s.name = "functions";
  fuzzy::InputVariable a;
  a.name = "a";
  a.min = 0;
  a.max = 10;
  a.terms = {function("peak", "max(0, 1 - fabs(x - 5) / 2)"),
             Term{"any_a", Shape::ramp, {0, 10}, 1.0}};
  fuzzy::InputVariable b;
  b.name = "b";
  b.min = -1;
  b.max = 1;
  b.terms = {Term{"pos", Shape::ramp, {-1, 1}, 1.0}};
  fuzzy::OutputVariable y;
  y.name = "y";
  y.min = -100;
  y.max = 100;
  y.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  y.aggregation.reset();
  y.terms = {function("sum", "a + 10 * b")};
  fuzzy::OutputVariable z;
  z.name = "z";
  z.min = -100;
  z.max = 100;
  z.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  z.aggregation.reset();
  z.terms = {function("twice_y", "2 * y + x")};  // x: the activation degree
  s.inputs = {a, b};
  s.outputs = {y, z};
  fuzzy::RuleBlock block;
  block.rules = {"if a is peak then y is sum", "if b is pos then z is twice_y"};
  s.rule_blocks = {block};
  return s;
}

TEST(FunctionTerm, ReadsInputsEarlierOutputsAndTheDegree) {
  const fuzzy::Engine engine(engine_spec());
  // a = 4: peak = 0.5, y = 4 + 10 b; b = 0.2: pos = 0.6, z = 2 y + 0.6.
  const std::vector<double> out = engine.evaluate(std::vector<double>{4.0, 0.2});
  EXPECT_DOUBLE_EQ(out[0], 4 + 10 * 0.2);
  EXPECT_DOUBLE_EQ(out[1], 2 * (4 + 10 * 0.2) + 0.6);
  // The input function term is the triangle (3, 5, 7).
  for (double x : {2.0, 3.5, 5.0, 6.25, 8.0}) {
    const double triangle = x <= 3 || x >= 7 ? 0 : x < 5 ? (x - 3) / 2 : (7 - x) / 2;
    EXPECT_DOUBLE_EQ(engine.input_membership(0, 0, x), triangle) << x;
  }
  // a = 9 fires nothing: y falls back to its default, and z reads y = NaN.
  const std::vector<double> none = engine.evaluate(std::vector<double>{9.0, 0.2});
  EXPECT_TRUE(std::isnan(none[0]));
  EXPECT_TRUE(std::isnan(none[1]));
}

TEST(FunctionTerm, ValidationNamesTheTermAndColumn) {
  EngineSpec s = engine_spec();
  s.outputs[0].terms[0].expression = "a + 10 * c";
  try {
    fuzzy::validate(s);
    ADD_FAILURE() << "no error";
  } catch (const fuzzy::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/outputs/0/terms/0/expression: column 10: unknown variable (variables: x, a, b) "
              "'c'; an output term reads only the outputs declared before its own");
  }
  // An output reads only the outputs before it; an input term only the inputs.
  s = engine_spec();
  s.outputs[0].terms[0].expression = "z";
  EXPECT_THROW(fuzzy::validate(s), fuzzy::Error);
  s = engine_spec();
  s.inputs[0].terms[0].expression = "y + x";
  try {
    fuzzy::validate(s);
    ADD_FAILURE() << "no error";
  } catch (const fuzzy::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/inputs/0/terms/0/expression: column 1: unknown variable (variables: x, a, b) "
              "'y'; an input term reads only x and the inputs");
  }
  // Parameters or an expression on the wrong shape.
  s = engine_spec();
  s.outputs[0].terms[0].params = {1};
  EXPECT_THROW(fuzzy::validate(s), fuzzy::Error);
  s = engine_spec();
  s.inputs[0].terms[1].expression = "x";
  try {
    fuzzy::validate(s);
    ADD_FAILURE() << "no error";
  } catch (const fuzzy::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/inputs/0/terms/1/expression: only 'function' terms have an expression, this one "
              "is 'ramp'");
  }
}

}  // namespace
