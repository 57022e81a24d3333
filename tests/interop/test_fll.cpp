// The FLL reader and writer: every property fuzzylite 6 writes, the mapping
// decisions of docs/interop.md, the exact text written, and located errors.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/interop.hpp>
#include <fuzzy/json.hpp>

namespace {

using fuzzy::Shape;

// Every section and property, in fuzzylite 6's FllExporter layout.
constexpr const char* k_full = R"(Engine: demo
description: every property
InputVariable: speed
  description: how fast
  enabled: true
  range: 0.000 10.000
  lock-range: true
  term: slow Triangle 0.000 0.000 5.000
  term: fast Trapezoid 2.000 5.000 10.000 10.000 0.500
  term: step Binary 5.000 inf
  term: dots Discrete 0.000 0.000 5.000 1.000 10.000 0.000 0.800
InputVariable: off
  enabled: false
  range: -1.000 1.000
  lock-range: false
  term: on Ramp -1.000 1.000
OutputVariable: power
  enabled: true
  range: 0.000 1.000
  lock-range: true
  aggregation: AlgebraicSum
  defuzzifier: Bisector 300
  default: 0.250
  lock-previous: true
  term: low Gaussian 0.000 0.200
  term: high SShape 0.500 1.000
OutputVariable: mode
  enabled: true
  range: 0.000 10.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  lock-previous: false
  term: a Constant 2.000
  term: b Linear 1.000 0.000 3.000
  term: c Function speed + 1
  term: Function Function 2 * speed
RuleBlock: main
  description: the rules
  enabled: true
  conjunction: AlgebraicProduct
  disjunction: BoundedSum
  implication: Minimum
  activation: Highest 2
  rule: if speed is slow and off is on then power is low
  rule: if speed is fast or speed is very step then power is high with 0.500
RuleBlock: second
  enabled: false
  conjunction: none
  disjunction: none
  implication: none
  activation: Threshold >= 0.300
  rule: if speed is dots then mode is a
)";

fuzzy::EngineSpec full() { return fuzzy::from_fll(k_full, "full.fll"); }

TEST(FllRead, EveryProperty) {
  const fuzzy::EngineSpec s = full();
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.description, "every property");
  EXPECT_EQ(s.compatibility, fuzzy::Compatibility::fuzzylite);
  ASSERT_EQ(s.inputs.size(), 2u);
  const fuzzy::InputVariable& speed = s.inputs[0];
  EXPECT_EQ(speed.description, "how fast");
  EXPECT_TRUE(speed.enabled);
  EXPECT_EQ(speed.min, 0);
  EXPECT_EQ(speed.max, 10);
  EXPECT_TRUE(speed.lock_range);
  ASSERT_EQ(speed.terms.size(), 4u);
  EXPECT_EQ(speed.terms[0], (fuzzy::Term{"slow", Shape::triangle, {0, 0, 5}, 1.0}));
  // A parameter beyond the shape's count is the height.
  EXPECT_EQ(speed.terms[1], (fuzzy::Term{"fast", Shape::trapezoid, {2, 5, 10, 10}, 0.5}));
  // An infinite direction becomes a finite one on the same side.
  EXPECT_EQ(speed.terms[2], (fuzzy::Term{"step", Shape::binary, {5, 6}, 1.0}));
  // Discrete: an odd count ends with the height.
  EXPECT_EQ(speed.terms[3], (fuzzy::Term{"dots", Shape::discrete, {0, 0, 5, 1, 10, 0}, 0.8}));
  EXPECT_FALSE(s.inputs[1].enabled);

  const fuzzy::OutputVariable& power = s.outputs[0];
  EXPECT_TRUE(power.lock_range);
  EXPECT_EQ(power.aggregation, fuzzy::SNorm::algebraic_sum);
  EXPECT_EQ(power.defuzzifier, fuzzy::Defuzzifier::bisector);
  EXPECT_EQ(power.resolution, 300);
  EXPECT_EQ(power.default_value, 0.25);
  EXPECT_TRUE(power.lock_previous);
  EXPECT_EQ(power.terms[1], (fuzzy::Term{"high", Shape::s_shape, {0.5, 1}, 1.0}));

  const fuzzy::OutputVariable& mode = s.outputs[1];
  EXPECT_EQ(mode.defuzzifier, fuzzy::Defuzzifier::weighted_sum);
  EXPECT_EQ(mode.weighted_type, fuzzy::WeightedType::takagi_sugeno);
  EXPECT_EQ(mode.resolution, std::nullopt);
  EXPECT_EQ(mode.aggregation, std::nullopt);  // fuzzylite 6's weighted defuzzifiers ignore it
  EXPECT_TRUE(std::isnan(mode.default_value));
  EXPECT_EQ(mode.terms[1], (fuzzy::Term{"b", Shape::linear, {1, 0, 3}, 1.0}));
  EXPECT_EQ(mode.terms[2].shape, Shape::function);
  EXPECT_EQ(mode.terms[2].expression, "speed + 1");
  EXPECT_EQ(mode.terms[3].name, "Function");
  EXPECT_EQ(mode.terms[3].expression, "2 * speed");

  ASSERT_EQ(s.rule_blocks.size(), 2u);
  const fuzzy::RuleBlock& main = s.rule_blocks[0];
  EXPECT_EQ(main.name, "main");
  EXPECT_EQ(main.description, "the rules");
  EXPECT_EQ(main.conjunction, fuzzy::TNorm::algebraic_product);
  EXPECT_EQ(main.disjunction, fuzzy::SNorm::bounded_sum);
  EXPECT_EQ(main.activation.kind, fuzzy::Activation::Kind::highest);
  EXPECT_EQ(main.activation.count, 2);
  EXPECT_EQ(main.rules[1], "if speed is fast or speed is very step then power is high with 0.500");
  const fuzzy::RuleBlock& second = s.rule_blocks[1];
  EXPECT_FALSE(second.enabled);
  // none: the spec's defaults.
  EXPECT_EQ(second.conjunction, fuzzy::TNorm::minimum);
  EXPECT_EQ(second.disjunction, fuzzy::SNorm::maximum);
  EXPECT_EQ(second.implication, fuzzy::TNorm::minimum);
  EXPECT_EQ(second.activation.kind, fuzzy::Activation::Kind::threshold);
  EXPECT_EQ(second.activation.comparison, fuzzy::Activation::Comparison::greater_equal);
  EXPECT_EQ(second.activation.threshold, 0.3);
}

TEST(FllRead, DefaultsObsoleteKeysAndComments) {
  const fuzzy::EngineSpec s = fuzzy::from_fll(R"(# a comment line
Engine: old   # trailing comment
InputVariable: x
  range: 0 1
  term: a Ramp 0 1
OutputVariable: y
  range: 0 1
  accumulation: Maximum
  defuzzifier: Centroid
  lock-valid: true
  term: b Triangle 0 0.5 1
RuleBlock:
  activation: Minimum
  activation: First 2 0.25
  rule: if x is a then y is b
)");
  EXPECT_EQ(s.name, "old");
  EXPECT_EQ(s.outputs[0].aggregation, fuzzy::SNorm::maximum);
  EXPECT_EQ(s.outputs[0].resolution, 100);  // fuzzylite's default
  EXPECT_TRUE(s.outputs[0].lock_previous);
  EXPECT_EQ(s.rule_blocks[0].implication, fuzzy::TNorm::minimum);  // fuzzylite 5's activation
  EXPECT_EQ(s.rule_blocks[0].activation.kind, fuzzy::Activation::Kind::first);
  EXPECT_EQ(s.rule_blocks[0].activation.count, 2);
  EXPECT_EQ(s.rule_blocks[0].activation.threshold, 0.25);

  // The exact option drops fuzzylite's sampling and conventions.
  fuzzy::ImportOptions exact;
  exact.exact = true;
  const fuzzy::EngineSpec e = fuzzy::from_fll(fuzzy::to_fll(s), "<fll>", exact);
  EXPECT_EQ(e.outputs[0].resolution, std::nullopt);
  EXPECT_EQ(e.compatibility, fuzzy::Compatibility::exact);
}

TEST(FllWrite, FuzzyliteLayout) {
  fuzzy::EngineSpec s;
  s.name = "tiny";
  fuzzy::InputVariable x;
  x.name = "x";
  x.min = 0;
  x.max = 2.5;
  x.terms = {fuzzy::Term{"lo", Shape::ramp, {2.5, 0}, 1.0},
             fuzzy::Term{"hi", Shape::bell, {2, 0.5, 3}, 0.75}};
  fuzzy::OutputVariable y;
  y.name = "y";
  y.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  y.aggregation.reset();
  y.terms = {fuzzy::Term{"c", Shape::constant, {4}, 0.5},
             fuzzy::Term{"f", Shape::function, {}, 1.0, "x / 2"}};
  fuzzy::OutputVariable z;
  z.name = "z";
  z.resolution = 50;
  z.terms = {fuzzy::Term{"t", Shape::triangle, {0, 0.5, 1}, 1.0}};
  fuzzy::RuleBlock b;
  b.name = "rules";
  b.rules = {"if x is lo then y is c", "if x is hi or x is lo then z is t"};
  fuzzy::RuleBlock tsk;
  tsk.rules = {"if x is hi then y is f"};
  s.inputs = {x};
  s.outputs = {y, z};
  s.rule_blocks = {b, tsk};
  EXPECT_EQ(fuzzy::to_fll(s), R"(Engine: tiny
InputVariable: x
  enabled: true
  range: 0 2.5
  lock-range: false
  term: lo Ramp 2.5 0
  term: hi Bell 2 0.5 3 0.75
OutputVariable: y
  enabled: true
  range: 0 1
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage Automatic
  default: nan
  lock-previous: false
  term: c Constant 2
  term: f Function x / 2
OutputVariable: z
  enabled: true
  range: 0 1
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 50
  default: nan
  lock-previous: false
  term: t Triangle 0 0.5 1
RuleBlock: rules
  enabled: true
  conjunction: none
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if x is lo then y is c
  rule: if x is hi or x is lo then z is t
RuleBlock: 
  enabled: true
  conjunction: none
  disjunction: none
  implication: none
  activation: General
  rule: if x is hi then y is f
)");
}

TEST(FllRoundTrip, SpecFllSpec) {
  const fuzzy::EngineSpec s = full();
  EXPECT_EQ(fuzzy::from_fll(fuzzy::to_fll(s)), s);
  EXPECT_EQ(fuzzy::from_fll(fuzzy::to_fll(fuzzy::from_json(fuzzy::to_json(s)))), s);
}

std::string error_of(const std::string& text) {
  try {
    (void)fuzzy::from_fll(text, "e.fll");
  } catch (const fuzzy::Error& e) {
    return e.what();
  }
  return "no error";
}

constexpr const char* k_small = R"(Engine: e
InputVariable: x
  range: 0 1
  term: a Ramp 0 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  term: b Triangle 0 0.5 1
RuleBlock:
  rule: if x is a then y is b
)";

// k_small with line `line` (1-based) replaced.
std::string small_with(int line, const std::string& text) {
  std::string s = k_small;
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = s.find('\n', start) + 1;
  const std::size_t end = s.find('\n', start);
  return s.replace(start, end - start, text);
}

TEST(FllErrors, NameTheFileLineAndText) {
  EXPECT_EQ(error_of(k_small), "no error");
  EXPECT_EQ(error_of(small_with(3, "  range 0 1")), "e.fll:3: expected 'key: value' 'range 0 1'");
  EXPECT_EQ(error_of(small_with(3, "  range: 0")), "e.fll:3: expected 'range: min max' 'range: 0'");
  EXPECT_EQ(error_of(small_with(3, "  range: 0 one")),
            "e.fll:3: expected a number, got 'one' 'range: 0 one'");
  EXPECT_EQ(error_of(small_with(3, "  colour: red")),
            "e.fll:3: unknown key 'colour' in InputVariable (keys: description, enabled, range, "
            "lock-range, term) 'colour: red'");
  EXPECT_EQ(error_of(small_with(3, "  enabled: yes")),
            "e.fll:3: expected true or false 'enabled: yes'");
  EXPECT_EQ(error_of(small_with(1, "name: e")),
            "e.fll:1: unexpected key 'name' before the first section (InputVariable, "
            "OutputVariable or RuleBlock) 'name: e'");
  const std::string cls = error_of(small_with(4, "  term: a Rampe 0 1"));
  EXPECT_EQ(cls.substr(0, 48), "e.fll:4: unknown term class 'Rampe' (classes: Tr");
  EXPECT_EQ(cls.substr(cls.size() - 19), "'term: a Rampe 0 1'");
  EXPECT_EQ(error_of(small_with(7, "  aggregation: Max")).substr(0, 38),
            "e.fll:7: unknown s-norm 'Max' (none, M");
  EXPECT_EQ(error_of(small_with(8, "  defuzzifier: Centroid 0.5")),
            "e.fll:8: resolution must be an integer in [1, 10000000] 'defuzzifier: Centroid 0.5'");
  EXPECT_EQ(error_of(small_with(8, "  defuzzifier: WeightedAverage Sugeno")),
            "e.fll:8: unknown weighted type 'Sugeno' (Automatic, TakagiSugeno, Tsukamoto) "
            "'defuzzifier: WeightedAverage Sugeno'");
  EXPECT_EQ(error_of(small_with(10, "RuleBlock:\n  activation: Highest zero")),
            "e.fll:11: expected a number, got 'zero' 'activation: Highest zero'");
  EXPECT_EQ(error_of(small_with(10, "RuleBlock:\n  activation: Highest 0")),
            "e.fll:11: expected a rule count >= 1, got '0' 'activation: Highest 0'");
  // Validation errors land on the line of the element.
  EXPECT_EQ(error_of(small_with(9, "  term: b Triangle 0 1 0.5")),
            "e.fll:9: triangle needs a <= b <= c, got [0, 1, 0.5] 'term: b Triangle 0 1 0.5'");
  EXPECT_EQ(error_of(small_with(3, "  range: 1 0")),
            "e.fll:3: empty or inverted range [1, 0] 'range: 1 0'");
  EXPECT_EQ(error_of(small_with(11, "  rule: if x is c then y is b")),
            "e.fll:11: 1:9: unknown term 'c' of 'x' (terms: a); did you mean 'a'? "
            "'rule: if x is c then y is b'");
  EXPECT_EQ(error_of(small_with(11, "  rule: if x a then y is b")),
            "e.fll:11: 1:6: expected 'is' after 'x', got 'a' 'rule: if x a then y is b'");
  EXPECT_EQ(error_of(small_with(7, "  aggregation: none")),
            "e.fll:7: defuzzifier 'centroid' needs an aggregation s-norm, got none "
            "'aggregation: none'");
  EXPECT_EQ(error_of(small_with(4, "  term: a Function x +")),
            "e.fll:4: column 4: expected a number, a name or '(' at the end "
            "'term: a Function x +'");
  EXPECT_EQ(error_of(small_with(2, "InputVariable: x-1")).substr(0, 36),
            "e.fll:2: invalid variable name 'x-1'");
}

TEST(FllFiles, LoadAndSaveEveryFormatByExtension) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fuzzynav_fll_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const fuzzy::EngineSpec s = full();
  fuzzy::save(s, dir / "a.fll");
  EXPECT_EQ(fuzzy::load(dir / "a.fll"), s);
  fuzzy::save(s, dir / "a.json");
  EXPECT_EQ(fuzzy::load(dir / "a.json"), s);
  fuzzy::save(s, dir / "b.txt", fuzzy::Format::fll);
  EXPECT_EQ(fuzzy::load(dir / "b.txt", fuzzy::Format::fll), s);
  EXPECT_THROW((void)fuzzy::load(dir / "b.txt"), fuzzy::Error);  // no format
  // A file that cannot be written leaves nothing behind.
  EXPECT_THROW(fuzzy::save(s, dir / "missing" / "c.fll"), fuzzy::Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  // Errors start with the path.
  {
    std::ofstream bad(dir / "bad.fll");
    bad << "Engine: bad\nInputVariable: x\n  range: 1 0\nOutputVariable: y\n";
  }
  try {
    (void)fuzzy::load(dir / "bad.fll");
    ADD_FAILURE() << "no error";
  } catch (const fuzzy::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "bad.fll").string() + ":3: empty or inverted range [1, 0] 'range: 1 0'");
  }
  std::size_t left = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    left += entry.path().filename().string().find(".tmp") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(left, 0u);
  std::filesystem::remove_all(dir);
}

TEST(Formats, NamesAndExtensions) {
  EXPECT_EQ(fuzzy::format_from_path("a/b.FLL"), fuzzy::Format::fll);
  EXPECT_EQ(fuzzy::format_from_path("b.fis"), fuzzy::Format::fis);
  EXPECT_EQ(fuzzy::format_from_path("b.fcl"), fuzzy::Format::fcl);
  EXPECT_EQ(fuzzy::format_from_path("b.json"), fuzzy::Format::json);
  EXPECT_EQ(fuzzy::format_from_path("b.txt"), std::nullopt);
  EXPECT_EQ(fuzzy::format_from_path("fll"), std::nullopt);
  for (const auto f :
       {fuzzy::Format::json, fuzzy::Format::fll, fuzzy::Format::fis, fuzzy::Format::fcl}) {
    EXPECT_EQ(fuzzy::format_from_string(fuzzy::to_string(f)), f);
  }
}

}  // namespace
