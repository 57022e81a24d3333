// Engine semantics, checked against hand calculations written out below.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>

namespace {

using fuzzy::Activation;
using fuzzy::Defuzzifier;
using fuzzy::Engine;
using fuzzy::EngineSpec;
using fuzzy::InputVariable;
using fuzzy::OutputVariable;
using fuzzy::RuleBlock;
using fuzzy::Shape;
using fuzzy::Term;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf = std::numeric_limits<double>::infinity();

Term term(std::string name, Shape shape, std::vector<double> params, double height = 1.0) {
  return Term{std::move(name), shape, std::move(params), height};
}

InputVariable input(std::string name, double lo, double hi, std::vector<Term> terms) {
  InputVariable v;
  v.name = std::move(name);
  v.min = lo;
  v.max = hi;
  v.terms = std::move(terms);
  return v;
}

OutputVariable output(std::string name, double lo, double hi, Defuzzifier d,
                      std::vector<Term> terms) {
  OutputVariable v;
  v.name = std::move(name);
  v.min = lo;
  v.max = hi;
  v.defuzzifier = d;
  if (!fuzzy::is_integral(d)) v.aggregation.reset();
  v.terms = std::move(terms);
  return v;
}

RuleBlock block(std::vector<std::string> rules) {
  RuleBlock b;
  b.name = "rules";
  b.rules = std::move(rules);
  return b;
}

// x in [0, 10]: "low" falls from 1 at 0 to 0 at 10, "high" rises likewise,
// so at x the degrees are 1 - x/10 and x/10.
EngineSpec ramp_inputs() {
  EngineSpec s;
  s.name = "t";
  s.inputs.push_back(input(
      "x", 0, 10,
      {term("low", Shape::triangle, {0, 0, 10}), term("high", Shape::triangle, {0, 10, 10})}));
  return s;
}

double eval1(const Engine& e, double x) { return e.evaluate(std::vector<double>{x})[0]; }

TEST(Engine, MamdaniCentroidOfClippedRightTriangle) {
  // Output term "s" = triangle(0, 0, 10): mu(y) = 1 - y/10 on [0, 10].
  // Clipped at d: mu_d(y) = min(d, 1 - y/10); the kink is at y_k = 10(1 - d).
  //   area   = d * y_k + integral_{y_k}^{10} (1 - y/10) dy = d y_k + 5 d^2
  //   moment = d y_k^2 / 2 + [y^2/2 - y^3/30]_{y_k}^{10}
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 0, 10})}));
  s.rule_blocks.push_back(block({"if x is low then y is s"}));
  const Engine e(s);
  for (double x : {0.0, 2.0, 5.0, 7.5, 9.0}) {
    const double d = 1.0 - x / 10.0;
    const double yk = 10.0 * (1.0 - d);
    const double area = d * yk + 5.0 * d * d;
    const auto prim = [](double y) { return y * y / 2.0 - y * y * y / 30.0; };
    const double moment = d * yk * yk / 2.0 + prim(10.0) - prim(yk);
    EXPECT_NEAR(eval1(e, x), moment / area, 1e-12) << "x = " << x;
  }
}

TEST(Engine, LarsenScalesTheTermSoTheCentroidStaysAtTheTriangleCentroid) {
  // Product implication scales triangle(1, 2, 6): its centroid (1+2+6)/3 = 3
  // does not depend on the degree.
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid, {term("t", Shape::triangle, {1, 2, 6})}));
  s.rule_blocks.push_back(block({"if x is low then y is t"}));
  s.rule_blocks[0].implication = fuzzy::TNorm::algebraic_product;
  const Engine e(s);
  EXPECT_EQ(e.type(), "Larsen");
  EXPECT_NEAR(eval1(e, 3.0), 3.0, 1e-12);
  EXPECT_NEAR(eval1(e, 8.0), 3.0, 1e-12);
}

TEST(Engine, BisectorAndMaximaOnHandCases) {
  EngineSpec s = ramp_inputs();
  // Unclipped right triangle (0,0,10) (degree 1 at x = 0): half of area 5 is
  // reached where y - y^2/20 = 2.5, i.e. y = 10 - sqrt(50).
  s.outputs.push_back(
      output("b", 0, 10, Defuzzifier::bisector, {term("s", Shape::triangle, {0, 0, 10})}));
  // triangle(0, 5, 10) clipped at 0.5 (x = 5) is a plateau on [2.5, 7.5].
  for (auto [name, d] : {std::pair{"som", Defuzzifier::smallest_of_maximum},
                         std::pair{"lom", Defuzzifier::largest_of_maximum},
                         std::pair{"mom", Defuzzifier::mean_of_maximum}}) {
    s.outputs.push_back(output(name, 0, 10, d, {term("m", Shape::triangle, {0, 5, 10})}));
  }
  s.rule_blocks.push_back(block({"if x is low then b is s", "if x is low then som is m",
                                 "if x is low then lom is m", "if x is low then mom is m"}));
  const Engine e(s);
  EXPECT_NEAR(e.evaluate(std::vector<double>{0.0})[0], 10.0 - std::sqrt(50.0), 1e-12);
  const std::vector<double> y = e.evaluate(std::vector<double>{5.0});
  EXPECT_NEAR(y[1], 2.5, 1e-12);
  EXPECT_NEAR(y[2], 7.5, 1e-12);
  EXPECT_NEAR(y[3], 5.0, 1e-12);
}

EngineSpec sugeno(Activation activation) {
  // Four rules with strengths 0.2, 0.8, 0.8 (via x), 0.5 (constant rule
  // "x is any" with weight 0.5), to constant outputs 10, 20, 30, 40.
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(output("z", 0, 100, Defuzzifier::weighted_average,
                             {term("a", Shape::constant, {10}), term("b", Shape::constant, {20}),
                              term("c", Shape::constant, {30}), term("d", Shape::constant, {40})}));
  RuleBlock b = block({"if x is low then z is a", "if x is high then z is b",
                       "if x is high then z is c", "if x is any then z is d with 0.5"});
  b.activation = activation;
  s.rule_blocks.push_back(b);
  return s;
}

TEST(Engine, TakagiSugenoWeightedAverageAndActivationMethods) {
  const double x = 8.0;  // low = 0.2, high = 0.8
  const auto z = [&](Activation a) { return eval1(Engine(sugeno(a)), x); };
  Activation a;
  EXPECT_NEAR(z(a), (0.2 * 10 + 0.8 * 20 + 0.8 * 30 + 0.5 * 40) / (0.2 + 0.8 + 0.8 + 0.5), 1e-12);
  a.kind = Activation::Kind::first;
  a.count = 2;
  a.threshold = 0.3;  // skips the 0.2 rule: rules 2 and 3
  EXPECT_NEAR(z(a), 25.0, 1e-12);
  a.kind = Activation::Kind::last;
  a.count = 1;
  a.threshold = 0.0;  // rule 4 alone
  EXPECT_NEAR(z(a), 40.0, 1e-12);
  a.kind = Activation::Kind::highest;
  a.count = 1;  // ties go to the earlier rule: rule 2
  EXPECT_NEAR(z(a), 20.0, 1e-12);
  a.count = 3;  // rules 2, 3 and 4
  EXPECT_NEAR(z(a), (0.8 * 20 + 0.8 * 30 + 0.5 * 40) / 2.1, 1e-12);
  a.kind = Activation::Kind::lowest;
  a.count = 2;  // rules 1 and 4
  EXPECT_NEAR(z(a), (0.2 * 10 + 0.5 * 40) / 0.7, 1e-12);
  a.kind = Activation::Kind::threshold;
  a.comparison = Activation::Comparison::less;
  a.threshold = 0.6;  // rules 1 and 4
  EXPECT_NEAR(z(a), (0.2 * 10 + 0.5 * 40) / 0.7, 1e-12);
  a.kind = Activation::Kind::proportional;  // normalising keeps the average
  EXPECT_NEAR(z(a), (0.2 * 10 + 0.8 * 20 + 0.8 * 30 + 0.5 * 40) / 2.3, 1e-12);
}

TEST(Engine, WeightedSumAndHedges) {
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("z", 0, 100, Defuzzifier::weighted_sum, {term("a", Shape::constant, {10})}));
  s.rule_blocks.push_back(block(
      {"if x is very low then z is a", "if x is not high and x is somewhat high then z is a"}));
  const Engine e(s);
  const double lo = 0.4, hi = 0.6;  // x = 6
  EXPECT_NEAR(eval1(e, 6.0), 10.0 * (lo * lo + std::min(1.0 - hi, std::sqrt(hi))), 1e-12);
}

TEST(Engine, FirstOrderTakagiSugeno) {
  EngineSpec s;
  s.name = "tsk1";
  s.inputs.push_back(input("a", 0, 1, {term("any_a", Shape::rectangle, {0, 1})}));
  s.inputs.push_back(input("b", 0, 1, {term("any_b", Shape::rectangle, {0, 1})}));
  s.outputs.push_back(output("z", -10, 10, Defuzzifier::weighted_average,
                             {term("plane", Shape::linear, {2.0, -3.0, 0.5})}));
  s.rule_blocks.push_back(block({"if a is any_a and b is any_b then z is plane"}));
  const Engine e(s);
  EXPECT_EQ(e.type(), "Takagi-Sugeno");
  EXPECT_NEAR(e.evaluate(std::vector<double>{0.25, 0.5})[0], 2 * 0.25 - 3 * 0.5 + 0.5, 1e-12);
}

TEST(Engine, TsukamotoInvertsMonotonicTerms) {
  // Rising ramp(0, 10) at w gives z = 10 w; falling ramp(10, 0) gives 10 (1 - w).
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("z", 0, 10, Defuzzifier::weighted_average,
             {term("up", Shape::ramp, {0, 10}), term("down", Shape::ramp, {10, 0})}));
  s.rule_blocks.push_back(block({"if x is low then z is up", "if x is high then z is down"}));
  const Engine e(s);
  EXPECT_EQ(e.type(), "Tsukamoto");
  const double w1 = 0.7, w2 = 0.3;  // x = 3
  EXPECT_NEAR(eval1(e, 3.0), (w1 * 10 * w1 + w2 * 10 * (1 - w2)) / (w1 + w2), 1e-12);
}

TEST(Engine, NaNInputsFireNothingThatMentionsThem) {
  EngineSpec s = ramp_inputs();
  s.inputs.push_back(input("u", 0, 1, {term("on", Shape::rectangle, {0, 1})}));
  s.outputs.push_back(output("z", 0, 100, Defuzzifier::weighted_average,
                             {term("a", Shape::constant, {10}), term("b", Shape::constant, {50})}));
  s.outputs[0].default_value = -1.0;
  s.rule_blocks.push_back(block({"if x is not low then z is a", "if u is on then z is b"}));
  const Engine e(s);
  // x NaN: "not low" would be 1 - NaN; the rule must not fire at all.
  EXPECT_NEAR(e.evaluate(std::vector<double>{k_nan, 0.5})[0], 50.0, 1e-12);
  EXPECT_EQ(e.evaluate(std::vector<double>{k_nan, k_nan})[0], -1.0);
  const fuzzy::Explanation ex = e.explain(std::vector<double>{k_nan, 0.5});
  EXPECT_TRUE(std::isnan(ex.memberships[0][0]));
  EXPECT_EQ(ex.rules[0].strength, 0.0);
  EXPECT_FALSE(ex.rules[0].activated);
  EXPECT_TRUE(ex.rules[1].activated);
}

TEST(Engine, DefaultWhenNoRuleFiresIsNaNUnlessDeclared) {
  EngineSpec s = ramp_inputs();
  s.inputs[0].terms[1] = term("mid", Shape::triangle, {4, 5, 6});
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 5, 10})}));
  s.outputs.push_back(
      output("w", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 5, 10})}));
  s.outputs[1].default_value = 3.5;
  s.rule_blocks.push_back(block({"if x is mid then y is s and w is s"}));
  const Engine e(s);
  const std::vector<double> none = e.evaluate(std::vector<double>{1.0});
  EXPECT_TRUE(std::isnan(none[0]));
  EXPECT_EQ(none[1], 3.5);
  EXPECT_NEAR(e.evaluate(std::vector<double>{5.0})[0], 5.0, 1e-12);
}

TEST(Engine, LockRangeClampsInputsAndOutputs) {
  EngineSpec s = ramp_inputs();
  s.inputs[0].lock_range = true;
  s.outputs.push_back(output("z", 0, 25, Defuzzifier::weighted_sum,
                             {term("a", Shape::constant, {20}), term("b", Shape::constant, {20})}));
  s.outputs[0].lock_range = true;
  s.rule_blocks.push_back(block({"if x is high then z is a", "if x is high then z is b"}));
  const Engine e(s);
  // x = 30 clamps to 10: high = 1, sum = 40, clamped to 25.
  EXPECT_EQ(eval1(e, 30.0), 25.0);
  EXPECT_EQ(eval1(e, k_inf), 25.0);
  EXPECT_EQ(e.explain(std::vector<double>{30.0}).inputs[0], 10.0);
  // x = 2.5: high = 0.25, sum 10.
  EXPECT_NEAR(eval1(e, 2.5), 10.0, 1e-12);
}

TEST(Engine, InfiniteInputsWithoutLockGiveFiniteOrDefault) {
  EngineSpec s = ramp_inputs();
  s.inputs[0].terms.push_back(term("far", Shape::sigmoid, {5, 2}));
  s.inputs[0].terms.push_back(term("bell", Shape::gaussian, {5, 2}));
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 5, 10})}));
  s.rule_blocks.push_back(
      block({"if x is far then y is s", "if x is bell then y is s", "if x is low then y is s"}));
  const Engine e(s);
  EXPECT_NEAR(eval1(e, k_inf), 5.0, 1e-12);   // sigmoid -> 1
  EXPECT_TRUE(std::isnan(eval1(e, -k_inf)));  // nothing fires
  EXPECT_NEAR(eval1(e, 1e308), 5.0, 1e-12);
}

TEST(Engine, SeveralBlocksWithTheirOwnOperators) {
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(output("z", 0, 100, Defuzzifier::weighted_average,
                             {term("a", Shape::constant, {10}), term("b", Shape::constant, {30})}));
  RuleBlock b1 = block({"if x is low and x is high then z is a"});  // min(0.3, 0.7) = 0.3
  RuleBlock b2 = block({"if x is low and x is high then z is b"});  // 0.3 * 0.7 = 0.21
  b2.name = "second";
  b2.conjunction = fuzzy::TNorm::algebraic_product;
  s.rule_blocks = {b1, b2};
  const Engine e(s);
  EXPECT_NEAR(eval1(e, 7.0), (0.3 * 10 + 0.21 * 30) / 0.51, 1e-12);
}

TEST(Engine, RuleTablesExpandToRules) {
  EngineSpec s = ramp_inputs();
  s.inputs.push_back(input(
      "u", 0, 10,
      {term("low", Shape::triangle, {0, 0, 10}), term("high", Shape::triangle, {0, 10, 10})}));
  s.outputs.push_back(output("z", 0, 100, Defuzzifier::weighted_average,
                             {term("a", Shape::constant, {10}), term("b", Shape::constant, {20}),
                              term("c", Shape::constant, {40})}));
  fuzzy::RuleTable t;
  t.rows = "x";
  t.columns = "u";
  t.output = "z";
  t.row_terms = {"low", "high"};
  t.column_terms = {"low", "high"};
  t.cells = {{"a", "b"}, {"", "c"}};  // (high, low) has no rule
  RuleBlock b;
  b.tables.push_back(t);
  s.rule_blocks.push_back(b);
  const Engine e(s);
  const double xl = 0.8, xh = 0.2, ul = 0.4, uh = 0.6;  // x = 2, u = 6
  const double w1 = std::min(xl, ul), w2 = std::min(xl, uh), w3 = std::min(xh, uh);
  EXPECT_NEAR(e.evaluate(std::vector<double>{2, 6})[0],
              (w1 * 10 + w2 * 20 + w3 * 40) / (w1 + w2 + w3), 1e-12);
  EXPECT_EQ(e.explain(std::vector<double>{2, 6}).rules.size(), 3u);
}

TEST(NamedInputs, MapsNamesToIndicesAndReportsEveryMistake) {
  EngineSpec s = ramp_inputs();
  s.inputs.push_back(input("y", 0, 1, {term("mid", Shape::triangle, {0, 0.5, 1})}));
  s.inputs.push_back(input("z", 0, 1, {term("mid", Shape::triangle, {0, 0.5, 1})}));
  s.outputs.push_back(
      output("out", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 0, 10})}));
  s.rule_blocks.push_back(block({"if x is low then out is s"}));
  const Engine e(s);
  const auto message = [](const auto& f) {
    try {
      f();
    } catch (const fuzzy::Error& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  fuzzy::NamedInputs named(e);
  EXPECT_EQ(named.claim("z"), 2u);
  EXPECT_TRUE(named.given(2));
  EXPECT_FALSE(named.given(0));
  EXPECT_FALSE(named.given(7));
  EXPECT_EQ(message([&] { named.claim("w"); }), "unknown input 'w' (inputs: x, y, z)");
  EXPECT_EQ(message([&] { named.claim("z"); }), "input 'z' given more than once");
  EXPECT_EQ(message([&] { named.require_all(); }), "missing inputs 'x', 'y'");
  EXPECT_EQ(named.claim("x"), 0u);
  EXPECT_EQ(message([&] { named.require_all(); }), "missing input 'y'");
  EXPECT_EQ(named.claim("y"), 1u);
  EXPECT_EQ(message([&] { named.require_all(); }), "no error");
}

TEST(Engine, BatchEqualsScalarAtAnyThreadCount) {
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid,
             {term("s", Shape::triangle, {0, 0, 10}), term("g", Shape::gaussian, {7, 1.5})}));
  s.rule_blocks.push_back(block({"if x is low then y is s", "if x is high then y is g"}));
  const Engine e(s);
  Eigen::MatrixXd in(257, 1);
  for (Eigen::Index i = 0; i < in.rows(); ++i) in(i, 0) = 10.0 * static_cast<double>(i) / 256.0;
  const Eigen::MatrixXd one = e.evaluate_batch(in, 1);
  const Eigen::MatrixXd three = e.evaluate_batch(in, 3);
  for (Eigen::Index i = 0; i < in.rows(); ++i) {
    const double scalar = eval1(e, in(i, 0));
    EXPECT_EQ(one(i, 0), scalar);
    EXPECT_EQ(three(i, 0), scalar);
  }
  Eigen::MatrixXd bad(3, 2);
  EXPECT_THROW((void)e.evaluate_batch(bad, 1), fuzzy::Error);
}

TEST(Engine, ExplainReportsMembershipsStrengthsAndSets) {
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid,
             {term("s", Shape::triangle, {0, 0, 10}), term("t", Shape::triangle, {0, 10, 10})}));
  s.rule_blocks.push_back(block({"if x is low then y is s", "if x is high then y is t with 0.5"}));
  const Engine e(s);
  const fuzzy::Explanation ex = e.explain(std::vector<double>{4.0}, 11);
  ASSERT_EQ(ex.memberships.size(), 1u);
  EXPECT_NEAR(ex.memberships[0][0], 0.6, 1e-15);
  EXPECT_NEAR(ex.memberships[0][1], 0.4, 1e-15);
  ASSERT_EQ(ex.rules.size(), 2u);
  EXPECT_NEAR(ex.rules[0].strength, 0.6, 1e-15);
  EXPECT_NEAR(ex.rules[1].strength, 0.2, 1e-15);
  ASSERT_EQ(ex.sets[0].activated.size(), 2u);
  ASSERT_EQ(ex.sets[0].x.size(), 11u);
  // At y = 9: max(min(0.6, 0.1), min(0.2, 0.9)) = 0.2.
  EXPECT_NEAR(ex.sets[0].membership[9], 0.2, 1e-15);
  EXPECT_EQ(ex.outputs[0], e.evaluate(std::vector<double>{4.0})[0]);
}

TEST(Engine, InvalidSpecsThrowAtConstruction) {
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 0, 10})}));
  s.rule_blocks.push_back(block({"if x is lowest then y is s"}));
  EXPECT_THROW(Engine{s}, fuzzy::Error);
}

TEST(Engine, WrongSizesGiveNaNNotACrash) {
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 0, 10})}));
  s.rule_blocks.push_back(block({"if x is low then y is s"}));
  const Engine e(s);
  std::vector<double> out(1, 0.0);
  e.evaluate(std::span<const double>(), out);
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_THROW((void)e.evaluate(std::vector<double>{1.0, 2.0}), fuzzy::Error);
}

TEST(Engine, SameTermFromBlocksWithDifferentImplicationsIsExact) {
  // Output term s = triangle(0, 0, 10), i.e. mu(y) = 1 - y/10. Block A clips
  // it at 0.3 (minimum); block B scales it by 0.5 (product), with 20 equal
  // rules. mu(y) = max(min(0.3, 1 - y/10), 0.5 (1 - y/10)):
  //   [0, 4]: 0.5 (1 - y/10);  [4, 7]: 0.3;  [7, 10]: 1 - y/10.
  //   area   = 1.6 + 0.9 + 0.45 = 2.95
  //   moment = 0.5 (8 - 64/30) + 0.3 (49 - 16)/2 + (51/2 - 657/30)
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("y", 0, 10, Defuzzifier::centroid, {term("s", Shape::triangle, {0, 0, 10})}));
  RuleBlock a = block({"if x is low then y is s with 0.6"});  // 0.6 x 0.5 = 0.3
  RuleBlock b = block(std::vector<std::string>(20, "if x is low then y is s"));
  b.name = "product";
  b.implication = fuzzy::TNorm::algebraic_product;
  s.rule_blocks = {a, b};
  const double moment = 0.5 * (8.0 - 64.0 / 30.0) + 0.3 * 33.0 / 2.0 + (25.5 - 657.0 / 30.0);
  EXPECT_NEAR(eval1(Engine(s), 5.0), moment / 2.95, 1e-12);
}

TEST(Engine, WeightedMergeIgnoresTheImplication) {
  // With an aggregation, activations of one term combine (maximum) whatever
  // their block's implication: lo = max(0.5, 0.5), hi = 0.5, so z = 50.
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(
      output("z", 0, 100, Defuzzifier::weighted_average,
             {term("lo", Shape::constant, {0}), term("hi", Shape::constant, {100})}));
  s.outputs[0].aggregation = fuzzy::SNorm::maximum;
  RuleBlock a = block({"if x is low then z is lo", "if x is low then z is hi"});
  RuleBlock b = block({"if x is low then z is lo"});
  b.name = "product";
  b.implication = fuzzy::TNorm::algebraic_product;
  s.rule_blocks = {a, b};
  EXPECT_NEAR(eval1(Engine(s), 5.0), 50.0, 1e-12);
}

TEST(Engine, PropositionsOnDisabledInputsAreZero) {
  // As fuzzylite: 0 whatever the hedges, so "not low" does not fire either.
  EngineSpec s = ramp_inputs();
  s.inputs[0].enabled = false;
  s.outputs.push_back(
      output("z", 0, 100, Defuzzifier::weighted_average, {term("a", Shape::constant, {10})}));
  s.outputs[0].default_value = -1.0;
  s.rule_blocks.push_back(block({"if x is not low then z is a", "if x is low then z is a"}));
  EXPECT_EQ(eval1(Engine(s), 3.0), -1.0);
}

TEST(Engine, RangeWhoseWidthOverflowsIsRejected) {
  EngineSpec s = ramp_inputs();
  s.outputs.push_back(output("y", -1.7e308, 1.7e308, Defuzzifier::centroid,
                             {term("s", Shape::triangle, {0, 0.5, 1})}));
  s.rule_blocks.push_back(block({"if x is low then y is s"}));
  try {
    Engine e(s);
    ADD_FAILURE() << "accepted";
  } catch (const fuzzy::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/outputs/0/range"), std::string::npos) << e.what();
  }
}

}  // namespace
