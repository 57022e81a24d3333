// The engine features fuzzylite's engines need: output variables in
// antecedents (chained engines), lock-previous with caller-held state, and
// Compatibility::fuzzylite (firing threshold, consequent hedge carry-over,
// fuzzylite's Tsukamoto formulas). Expected values are hand calculations or,
// for the Tsukamoto formulas, values printed by libfuzzylite 6.0 itself.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>

namespace {

using fuzzy::Shape;
using fuzzy::Term;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

fuzzy::OutputVariable weighted(std::string name, std::vector<Term> terms) {
  fuzzy::OutputVariable o;
  o.name = std::move(name);
  o.min = -100;
  o.max = 100;
  o.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  o.aggregation.reset();
  o.terms = std::move(terms);
  return o;
}

// x in [0, 1] with lo = 1 - x and hi = x.
fuzzy::InputVariable input_x() {
  fuzzy::InputVariable x;
  x.name = "x";
  x.terms = {Term{"lo", Shape::ramp, {1, 0}, 1.0}, Term{"hi", Shape::ramp, {0, 1}, 1.0}};
  return x;
}

fuzzy::EngineSpec chained(std::vector<std::string> rules) {
  fuzzy::EngineSpec s;
  s.name = "chained";
  s.inputs = {input_x()};
  s.outputs = {
      weighted("A", {Term{"a0", Shape::constant, {0}, 1.0}, Term{"a1", Shape::constant, {1}, 1.0}}),
      weighted("B",
               {Term{"b0", Shape::constant, {0}, 1.0}, Term{"b1", Shape::constant, {10}, 1.0}})};
  fuzzy::RuleBlock block;
  block.rules = std::move(rules);
  s.rule_blocks = {block};
  return s;
}

TEST(ChainedEngines, AnOutputInAnAntecedentReadsTheDegreeSoFar) {
  const fuzzy::Engine e(
      chained({"if x is hi then A is a1", "if A is a1 then B is b1", "if x is lo then B is b0"}));
  // x = 0.3: A's a1 is activated to 0.3; B = (0.3 * 10 + 0.7 * 0) / (0.3 + 0.7).
  const std::vector<double> out = e.evaluate(std::vector<double>{0.3});
  EXPECT_DOUBLE_EQ(out[0], 1.0);
  EXPECT_DOUBLE_EQ(out[1], 3.0);
  // Hedges apply to that degree: very -> 0.09; B = 0.09 * 10 / (0.09 + 0.7).
  const fuzzy::Engine hedged(chained(
      {"if x is hi then A is a1", "if A is very a1 then B is b1", "if x is lo then B is b0"}));
  EXPECT_DOUBLE_EQ(hedged.evaluate(std::vector<double>{0.3})[1], 0.9 / 0.79);
  // Before any rule activates a1 its degree is 0: B reads nothing from it.
  const fuzzy::Engine early(
      chained({"if A is a1 then B is b1", "if x is hi then A is a1", "if x is lo then B is b0"}));
  EXPECT_DOUBLE_EQ(early.evaluate(std::vector<double>{0.3})[1], 0.0);
  // Two activations of one term without aggregation add up (fuzzylite's
  // Aggregated::activationDegree): 0.3 + 0.3 = 0.6; B = 0.6 * 10 / (0.6 + 0.7).
  const fuzzy::Engine twice(chained({"if x is hi then A is a1", "if x is hi then A is a1",
                                     "if A is a1 then B is b1", "if x is lo then B is b0"}));
  EXPECT_DOUBLE_EQ(twice.evaluate(std::vector<double>{0.3})[1], 6.0 / 1.3);
}

TEST(ChainedEngines, LaterBlocksSeeEarlierBlocks) {
  fuzzy::EngineSpec s = chained({"if x is hi then A is a1"});
  fuzzy::RuleBlock second;
  second.activation.kind = fuzzy::Activation::Kind::highest;
  second.rules = {"if A is a1 then B is b1", "if x is lo then B is b0"};
  s.rule_blocks.push_back(second);
  // x = 0.8: a1 = 0.8 > lo = 0.2: highest keeps only the first rule; B = 10.
  EXPECT_DOUBLE_EQ(fuzzy::Engine(s).evaluate(std::vector<double>{0.8})[1], 10.0);
  EXPECT_DOUBLE_EQ(fuzzy::Engine(s).evaluate(std::vector<double>{0.1})[1], 0.0);
}

TEST(LockPrevious, TheCallerCarriesTheState) {
  fuzzy::EngineSpec s = chained({"if x is hi then A is a1", "if x is hi then B is b1"});
  s.inputs[0].terms[1].params = {0.5, 1};  // hi = 0 below 0.5
  s.outputs[0].lock_previous = true;
  s.outputs[1].default_value = -1;
  s.outputs[1].lock_previous = false;
  const fuzzy::Engine e(s);
  std::vector<double> out(2, k_nan);
  e.evaluate(std::vector<double>{0.2}, out, out);
  EXPECT_TRUE(std::isnan(out[0]));  // nothing fired, nothing before: the default
  EXPECT_EQ(out[1], -1.0);
  e.evaluate(std::vector<double>{0.9}, out, out);
  EXPECT_EQ(out[0], 1.0);
  EXPECT_EQ(out[1], 10.0);
  e.evaluate(std::vector<double>{0.2}, out, out);
  EXPECT_EQ(out[0], 1.0);   // kept
  EXPECT_EQ(out[1], -1.0);  // no lock-previous: the default
  // The stateless call ignores lock-previous.
  EXPECT_TRUE(std::isnan(e.evaluate(std::vector<double>{0.2})[0]));
  // Separate previous and output arrays; a size mismatch gives NaN.
  const std::vector<double> previous{7.0, 7.0};
  std::vector<double> fresh(2);
  e.evaluate(std::vector<double>{0.2}, previous, fresh);
  EXPECT_EQ(fresh[0], 7.0);
  EXPECT_EQ(fresh[1], -1.0);
  e.evaluate(std::vector<double>{0.2}, std::vector<double>{7.0}, fresh);
  EXPECT_TRUE(std::isnan(fresh[0]));
}

TEST(FuzzyliteCompatibility, FiringThreshold) {
  // x = 1 - 4e-7: lo = 4e-7 fires in fuzzynav, not in fuzzylite (below 1e-6).
  fuzzy::EngineSpec s = chained({"if x is hi then A is a1", "if x is lo then A is a0"});
  const double x = 1 - 4e-7;
  const double exact = fuzzy::Engine(s).evaluate(std::vector<double>{x})[0];
  EXPECT_DOUBLE_EQ(exact, x / (x + (1 - x)));
  s.compatibility = fuzzy::Compatibility::fuzzylite;
  EXPECT_EQ(fuzzy::Engine(s).evaluate(std::vector<double>{x})[0], 1.0);
  // Rules at 1e-6 and above fire in both.
  EXPECT_NEAR(fuzzy::Engine(s).evaluate(std::vector<double>{1 - 2e-6})[0], 1 - 2e-6, 1e-15);
}

TEST(FuzzyliteCompatibility, ConsequentHedgesCarryOver) {
  fuzzy::EngineSpec s =
      chained({"if x is hi then A is very a1 and B is b1", "if x is lo then B is b0"});
  // fuzzynav: B's b1 weighs 0.3; fuzzylite: very(0.3) = 0.09 carries over to B.
  EXPECT_DOUBLE_EQ(fuzzy::Engine(s).evaluate(std::vector<double>{0.3})[1], 3.0);
  s.compatibility = fuzzy::Compatibility::fuzzylite;
  EXPECT_DOUBLE_EQ(fuzzy::Engine(s).evaluate(std::vector<double>{0.3})[1], 0.9 / 0.79);
}

// One output with one monotonic term, activated to w = x.
double tsukamoto(Term term, double w, double min, double max, fuzzy::Compatibility c) {
  fuzzy::EngineSpec s;
  s.name = "tsukamoto";
  fuzzy::InputVariable x;
  x.name = "x";
  x.terms = {Term{"w", Shape::ramp, {0, 1}, 1.0}};
  fuzzy::OutputVariable z = weighted("z", {term});
  z.min = min;
  z.max = max;
  z.weighted_type = fuzzy::WeightedType::tsukamoto;
  fuzzy::RuleBlock b;
  b.rules = {"if x is w then z is " + term.name};
  s.inputs = {x};
  s.outputs = {z};
  s.rule_blocks = {b};
  s.compatibility = c;
  return fuzzy::Engine(s).evaluate(std::vector<double>{w})[0];
}

TEST(FuzzyliteCompatibility, TsukamotoFormulas) {
  constexpr auto fl = fuzzy::Compatibility::fuzzylite;
  constexpr auto exact = fuzzy::Compatibility::exact;
  // Values printed by libfuzzylite 6.0 (Term::tsukamoto(w, 0, 1)).
  const Term z{"z", Shape::z_shape, {0.3, 0.6}, 1.0};
  EXPECT_NEAR(tsukamoto(z, 0.1, 0, 1, fl), 0.667082039, 1e-9);
  EXPECT_NEAR(tsukamoto(z, 0.3, 0, 1, fl), 0.477482393, 1e-9);
  EXPECT_NEAR(tsukamoto(z, 0.9, 0, 1, fl), 0.367082039, 1e-9);
  const Term s{"s", Shape::s_shape, {0.0, 0.25}, 1.0};
  EXPECT_NEAR(tsukamoto(s, 0.1, 0, 1, fl), 0.0559016994, 1e-9);
  EXPECT_NEAR(tsukamoto(s, 0.9, 0, 1, fl), 0.305901699, 1e-9);
  const Term c{"c", Shape::concave, {0.5, 0.4}, 1.0};
  EXPECT_NEAR(tsukamoto(c, 0.3, 0, 1, fl), 0.4, 1e-9);
  EXPECT_NEAR(tsukamoto(c, 0.7, 0, 1, fl), 0.7, 1e-9);
  const Term r{"r", Shape::ramp, {0.6, 0.4}, 1.0};
  EXPECT_NEAR(tsukamoto(r, 0.1, 0, 1, fl), 0.58, 1e-12);
  const Term g{"g", Shape::sigmoid, {0.5, -30}, 1.0};
  EXPECT_NEAR(tsukamoto(g, 0.1, 0.02, 1, fl), 0.573240819, 1e-9);
  // fuzzynav's exact inverses: membership(z) = w. The z-shape (0.3, 0.6) is
  // 2 ((x - 0.6) / 0.3)^2 on its lower half: w = 0.1 at 0.6 - 0.3 sqrt(0.05).
  EXPECT_NEAR(tsukamoto(z, 0.1, 0, 1, exact), 0.6 - 0.3 * std::sqrt(0.05), 1e-12);
  // The s-shape (0, 0.25) is 1 - 2 ((x - 0.25) / 0.25)^2 on its upper half.
  EXPECT_NEAR(tsukamoto(s, 0.9, 0, 1, exact), 0.25 - 0.25 * std::sqrt(0.05), 1e-12);
}

}  // namespace
