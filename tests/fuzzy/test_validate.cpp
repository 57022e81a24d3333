// fuzzy::validate: one test per error class, asserting the JSON pointer and
// the named value; detail::resolve_rules on a small spec; fuzzy::infer_type.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fuzzy/engine_spec.hpp>
#include <fuzzy/error.hpp>

#include "../../fuzzy/src/resolved.hpp"

namespace {

using fuzzy::EngineSpec;
using fuzzy::Hedge;
using fuzzy::InputVariable;
using fuzzy::OutputVariable;
using fuzzy::RuleBlock;
using fuzzy::RuleTable;
using fuzzy::Shape;
using fuzzy::Term;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using Kind = fuzzy::RuleExpression::Kind;

constexpr double k_inf = std::numeric_limits<double>::infinity();
constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

Term term(std::string name, Shape shape, std::vector<double> params, double height = 1.0) {
  return Term{std::move(name), shape, std::move(params), height};
}

InputVariable input(std::string name, double min, double max, std::vector<Term> terms) {
  InputVariable v;
  v.name = std::move(name);
  v.min = min;
  v.max = max;
  v.terms = std::move(terms);
  return v;
}

OutputVariable output(std::string name, double min, double max, std::vector<Term> terms) {
  OutputVariable v;
  v.name = std::move(name);
  v.min = min;
  v.max = max;
  v.terms = std::move(terms);
  return v;
}

// A valid Mamdani tipper: service (poor, good, excellent), food (rancid,
// delicious) -> tip (cheap, average, generous).
EngineSpec tipper() {
  EngineSpec s;
  s.name = "tipper";
  s.inputs.push_back(
      input("service", 0, 10,
            {term("poor", Shape::triangle, {0, 0, 5}), term("good", Shape::triangle, {0, 5, 10}),
             term("excellent", Shape::triangle, {5, 10, 10})}));
  s.inputs.push_back(input("food", 0, 10,
                           {term("rancid", Shape::trapezoid, {0, 0, 1, 3}),
                            term("delicious", Shape::trapezoid, {7, 9, 10, 10})}));
  s.outputs.push_back(output(
      "tip", 0, 30,
      {term("cheap", Shape::triangle, {0, 5, 10}), term("average", Shape::triangle, {10, 15, 20}),
       term("generous", Shape::triangle, {20, 25, 30})}));
  RuleBlock block;
  block.name = "main";
  block.rules = {
      "if service is poor or food is rancid then tip is cheap",
      "if service is good then tip is average",
      "if service is excellent or food is delicious then tip is generous",
  };
  s.rule_blocks.push_back(block);
  return s;
}

// A table spec: d (Safe, Close, Danger) x alpha (L, R) -> v (Low, Medium, High).
EngineSpec table_spec() {
  EngineSpec s;
  s.inputs.push_back(
      input("d", 0, 10,
            {term("Safe", Shape::ramp, {3, 10}), term("Close", Shape::triangle, {0, 3, 6}),
             term("Danger", Shape::ramp, {3, 0})}));
  s.inputs.push_back(
      input("alpha", -3, 3, {term("L", Shape::ramp, {0, -3}), term("R", Shape::ramp, {0, 3})}));
  s.outputs.push_back(output(
      "v", 0, 1,
      {term("Low", Shape::triangle, {0, 0, 0.5}), term("Medium", Shape::triangle, {0, 0.5, 1}),
       term("High", Shape::triangle, {0.5, 1, 1})}));
  RuleTable table;
  table.rows = "d";
  table.columns = "alpha";
  table.output = "v";
  table.row_terms = {"Safe", "Close", "Danger"};
  table.column_terms = {"L", "R"};
  table.cells = {{"High", "High"}, {"Medium", "Medium"}, {"Low", "Low"}};
  RuleBlock block;
  block.tables.push_back(table);
  s.rule_blocks.push_back(block);
  return s;
}

// The message validate throws, or "no error".
std::string error_of(const EngineSpec& spec) {
  try {
    fuzzy::validate(spec);
  } catch (const fuzzy::Error& e) {
    return e.what();
  }
  return "no error";
}

// Asserts that validate fails at `pointer` with a message containing `fragment`.
void expect_error(const EngineSpec& spec, const std::string& pointer, const std::string& fragment) {
  EXPECT_THAT(error_of(spec), AllOf(StartsWith(pointer + ": "), HasSubstr(fragment)));
}

TEST(Validate, ValidSpecsPass) {
  EXPECT_EQ(error_of(tipper()), "no error");
  EXPECT_EQ(error_of(table_spec()), "no error");
}

TEST(Validate, AtLeastOneOutput) {
  EngineSpec s = tipper();
  s.outputs.clear();
  s.rule_blocks.clear();
  EXPECT_EQ(error_of(s), "/outputs: a rulebase needs at least one output variable");
}

TEST(Validate, VariableNamesAreIdentifiers) {
  EngineSpec s = tipper();
  s.inputs[1].name = "my food";
  EXPECT_EQ(error_of(s),
            "/inputs/1/name: invalid variable name 'my food' (names are [A-Za-z_][A-Za-z0-9_.]*)");
  s.inputs[1].name = "";
  expect_error(s, "/inputs/1/name", "invalid variable name ''");
  s.inputs[1].name = "2food";
  expect_error(s, "/inputs/1/name", "'2food'");
  s = tipper();
  s.outputs[0].name = "then";
  EXPECT_EQ(error_of(s),
            "/outputs/0/name: 'then' is a keyword of the rule language and cannot name a variable");
  s.outputs[0].name = "very";
  expect_error(s, "/outputs/0/name", "'very' is a keyword");
}

TEST(Validate, DuplicateVariableNames) {
  EngineSpec s = tipper();
  s.inputs[1].name = "service";
  EXPECT_EQ(error_of(s), "/inputs/1/name: duplicate variable name 'service' (also /inputs/0/name)");
  s = tipper();
  s.outputs[0].name = "food";
  EXPECT_EQ(error_of(s), "/outputs/0/name: duplicate variable name 'food' (also /inputs/1/name)");
  s = tipper();
  s.outputs.push_back(s.outputs[0]);
  EXPECT_EQ(error_of(s), "/outputs/1/name: duplicate variable name 'tip' (also /outputs/0/name)");
}

TEST(Validate, Ranges) {
  EngineSpec s = tipper();
  s.inputs[0].min = 5;
  s.inputs[0].max = 5;
  EXPECT_EQ(error_of(s), "/inputs/0/range: empty or inverted range [5, 5]");
  s.inputs[0].min = 10;
  s.inputs[0].max = 0.5;
  EXPECT_EQ(error_of(s), "/inputs/0/range: empty or inverted range [10, 0.5]");
  s.inputs[0].min = 0;
  s.inputs[0].max = k_inf;
  EXPECT_EQ(error_of(s), "/inputs/0/range: range must be finite, got [0, inf]");
  s.inputs[0].min = k_nan;
  s.inputs[0].max = 1;
  expect_error(s, "/inputs/0/range", "[nan, 1]");
  s = tipper();
  s.outputs[0].min = 30;
  s.outputs[0].max = 0;
  EXPECT_EQ(error_of(s), "/outputs/0/range: empty or inverted range [30, 0]");
  s.outputs[0].min = -k_inf;
  expect_error(s, "/outputs/0/range", "[-inf, 0]");
}

TEST(Validate, TermNames) {
  EngineSpec s = tipper();
  s.inputs[0].terms[2].name = "poor";
  EXPECT_EQ(error_of(s),
            "/inputs/0/terms/2/name: duplicate term name 'poor' (also /inputs/0/terms/0/name)");
  s = tipper();
  s.inputs[1].terms[1].name = "any";
  EXPECT_EQ(error_of(s),
            "/inputs/1/terms/1/name: 'any' is a keyword of the rule language and cannot name a "
            "term");
  s = tipper();
  s.outputs[0].terms[1].name = "so-so";
  expect_error(s, "/outputs/0/terms/1/name", "invalid term name 'so-so'");
  // The same term name on two variables is fine.
  s = tipper();
  s.inputs[1].terms[0].name = "poor";
  s.rule_blocks[0].rules[0] = "if service is poor or food is poor then tip is cheap";
  EXPECT_EQ(error_of(s), "no error");
}

TEST(Validate, TermParamsGoThroughCheckParams) {
  EngineSpec s = tipper();
  s.inputs[0].terms[1].params = {5, 2, 7};
  // check_params' documented message follows the pointer.
  expect_error(s, "/inputs/0/terms/1/params", "[5, 2, 7]");
  EXPECT_THAT(error_of(s), HasSubstr("triangle"));
  s = tipper();
  s.inputs[1].terms[0].params = {0, 1};
  expect_error(s, "/inputs/1/terms/0/params", "trapezoid");
  s = tipper();
  s.outputs[0].terms[2].params = {30, 25, 20};
  expect_error(s, "/outputs/0/terms/2/params", "[30, 25, 20]");
}

TEST(Validate, LinearTermsTakeOneCoefficientPerInputPlusOne) {
  EngineSpec s = tipper();
  OutputVariable ts = output("rate", 0, 1, {term("lin", Shape::linear, {0.1, 0.2, 0.3})});
  ts.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  s.outputs.push_back(ts);
  EXPECT_EQ(error_of(s), "no error");  // two inputs: 2 + 1 coefficients
  s.outputs[1].terms[0].params = {0.1, 0.2};
  expect_error(s, "/outputs/1/terms/0/params", "linear");
}

TEST(Validate, LinearTermsOnlyOnOutputs) {
  EngineSpec s = tipper();
  s.inputs[1].terms[1] = term("lin", Shape::linear, {1, 2, 3});
  expect_error(s, "/inputs/1/terms/1/shape", "'linear'");
}

TEST(Validate, LinearTermsNeedAWeightedDefuzzifier) {
  EngineSpec s = tipper();
  s.outputs[0].terms[0] = term("cheap", Shape::linear, {1, 2, 3});
  expect_error(s, "/outputs/0/terms/0/shape", "'centroid'");
}

TEST(Validate, Height) {
  EngineSpec s = tipper();
  s.inputs[0].terms[1].height = 0;
  EXPECT_EQ(error_of(s), "/inputs/0/terms/1/height: height must be in (0, 1], got 0");
  s.inputs[0].terms[1].height = 1.5;
  EXPECT_EQ(error_of(s), "/inputs/0/terms/1/height: height must be in (0, 1], got 1.5");
  s.inputs[0].terms[1].height = k_nan;
  expect_error(s, "/inputs/0/terms/1/height", "got nan");
  s.inputs[0].terms[1].height = 0.25;
  s.outputs[0].terms[0].height = -1;
  expect_error(s, "/outputs/0/terms/0/height", "got -1");
  s.outputs[0].terms[0].height = 1;
  EXPECT_EQ(error_of(s), "no error");
}

TEST(Validate, IntegralDefuzzifiersNeedAnAggregation) {
  EngineSpec s = tipper();
  s.outputs[0].aggregation = std::nullopt;
  s.outputs[0].defuzzifier = fuzzy::Defuzzifier::bisector;
  EXPECT_EQ(error_of(s),
            "/outputs/0/aggregation: defuzzifier 'bisector' needs an aggregation s-norm, got none");
}

TEST(Validate, Resolution) {
  EngineSpec s = tipper();
  s.outputs[0].resolution = 0;
  EXPECT_EQ(error_of(s), "/outputs/0/resolution: resolution must be in [1, 10000000], got 0");
  s.outputs[0].resolution = 10'000'001;
  expect_error(s, "/outputs/0/resolution", "got 10000001");
  s.outputs[0].resolution = -5;
  expect_error(s, "/outputs/0/resolution", "got -5");
  s.outputs[0].resolution = 1;
  EXPECT_EQ(error_of(s), "no error");
  s.outputs[0].resolution = 10'000'000;
  EXPECT_EQ(error_of(s), "no error");
}

TEST(Validate, Default) {
  EngineSpec s = tipper();
  s.outputs[0].default_value = k_inf;
  expect_error(s, "/outputs/0/default", "got inf");
  s.outputs[0].default_value = -k_inf;
  expect_error(s, "/outputs/0/default", "got -inf");
  s.outputs[0].default_value = k_nan;
  EXPECT_EQ(error_of(s), "no error");
  s.outputs[0].default_value = 12.5;
  EXPECT_EQ(error_of(s), "no error");
}

// An output `z` with a weighted defuzzifier and the given terms, on tipper.
EngineSpec weighted(std::vector<Term> terms, fuzzy::WeightedType type) {
  EngineSpec s = tipper();
  OutputVariable z = output("z", 0, 10, std::move(terms));
  z.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  z.aggregation = std::nullopt;
  z.weighted_type = type;
  s.outputs.push_back(z);
  return s;
}

TEST(Validate, WeightedDefuzzifiersNeedTakagiSugenoOrMonotonicTerms) {
  using fuzzy::WeightedType;
  const Term constant = term("c", Shape::constant, {5});
  const Term ramp = term("r", Shape::ramp, {0, 10});
  const Term triangle = term("t", Shape::triangle, {0, 5, 10});
  const Term sigmoid = term("s", Shape::sigmoid, {5, 1});

  EXPECT_EQ(
      error_of(weighted({constant, term("c2", Shape::constant, {7})}, WeightedType::automatic)),
      "no error");
  EXPECT_EQ(error_of(weighted({ramp, sigmoid}, WeightedType::automatic)), "no error");
  EXPECT_EQ(error_of(weighted({ramp, sigmoid}, WeightedType::tsukamoto)), "no error");
  EXPECT_EQ(error_of(weighted({constant}, WeightedType::takagi_sugeno)), "no error");

  expect_error(weighted({ramp, triangle}, WeightedType::automatic), "/outputs/1/terms/1/shape",
               "got 'triangle'");
  expect_error(weighted({ramp, constant}, WeightedType::automatic), "/outputs/1/terms/1/shape",
               "cannot mix a 'constant' term");
  // A shape that fits neither kind is reported before a mix.
  expect_error(weighted({constant, ramp, triangle}, WeightedType::automatic),
               "/outputs/1/terms/2/shape", "got 'triangle'");
  EXPECT_EQ(error_of(weighted({constant, sigmoid}, WeightedType::automatic)),
            "/outputs/1/terms/0/shape: defuzzifier 'weighted-average' cannot mix a 'constant' "
            "term with the monotonic (Tsukamoto) term at /outputs/1/terms/1/shape ('sigmoid'); "
            "use one kind, or set weighted_type");
  expect_error(weighted({constant, ramp}, WeightedType::takagi_sugeno), "/outputs/1/terms/1/shape",
               "got 'ramp'");
  expect_error(weighted({ramp, constant}, WeightedType::tsukamoto), "/outputs/1/terms/1/shape",
               "got 'constant'");
}

TEST(Validate, Activation) {
  EngineSpec s = tipper();
  s.rule_blocks[0].activation.kind = fuzzy::Activation::Kind::highest;
  s.rule_blocks[0].activation.count = 0;
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/activation/count: activation 'highest' needs a rule count >= 1, got 0");
  s.rule_blocks[0].activation.kind = fuzzy::Activation::Kind::first;
  s.rule_blocks[0].activation.count = -2;
  expect_error(s, "/rule_blocks/0/activation/count", "got -2");
  s.rule_blocks[0].activation.kind = fuzzy::Activation::Kind::general;  // count unused
  EXPECT_EQ(error_of(s), "no error");
  s.rule_blocks[0].activation.kind = fuzzy::Activation::Kind::threshold;
  s.rule_blocks[0].activation.threshold = k_nan;
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/activation/threshold: activation threshold must be a finite number, "
            "got nan");
}

TEST(Validate, RuleSyntaxErrorsKeepTheirPosition) {
  EngineSpec s = tipper();
  s.rule_blocks[0].rules[1] = "when service is good then tip is average";
  EXPECT_EQ(error_of(s), "/rule_blocks/0/rules/1: 1:1: expected 'if', got 'when'");
  s.rule_blocks[0].rules[1] = "if service is good then tip is average with 2";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/1: 1:45: rule weight must be a number in [0, 1], got '2'");
}

TEST(Validate, AntecedentsMayNameOutputs) {
  // fuzzylite's chained engines: an output in an antecedent reads the degree
  // its term was activated to by the rules before.
  EngineSpec s = tipper();
  s.rule_blocks[0].rules[2] = "if tip is cheap then tip is generous";
  EXPECT_EQ(error_of(s), "no error");
  s.rule_blocks[0].rules[2] = "if tip is stingy then tip is generous";
  EXPECT_EQ(error_of(s).substr(0, 54), "/rule_blocks/0/rules/2: 1:11: unknown term 'stingy' of");
}

TEST(Validate, UnknownAntecedentVariable) {
  EngineSpec s = tipper();
  s.rule_blocks[0].rules[0] = "if servce is poor then tip is cheap";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/0: 1:4: unknown variable 'servce' (inputs: service, food); did "
            "you mean 'service'?");
  s.rule_blocks[0].rules[0] = "if service is poor and\n  temperature is hot then tip is cheap";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/0: 2:3: unknown variable 'temperature' (inputs: service, food)");
}

TEST(Validate, UnknownAntecedentTerm) {
  EngineSpec s = tipper();
  //                           12345678901234567890123
  s.rule_blocks[0].rules[1] = "if food is rancid or service is hot then tip is cheap";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/1: 1:33: unknown term 'hot' of 'service' (terms: poor, good, "
            "excellent)");
  s.rule_blocks[0].rules[1] = "if service is very god then tip is cheap";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/1: 1:20: unknown term 'god' of 'service' (terms: poor, good, "
            "excellent); did you mean 'good'?");
  // `any` needs no term.
  s.rule_blocks[0].rules[1] = "if service is any then tip is cheap";
  EXPECT_EQ(error_of(s), "no error");
}

TEST(Validate, ConsequentsNameOutputs) {
  EngineSpec s = tipper();
  s.rule_blocks[0].rules[0] = "if service is poor then food is rancid";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/0: 1:25: 'food' is an input; consequents name output variables");
  s.rule_blocks[0].rules[0] = "if service is poor then tips is cheap";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/0: 1:25: unknown output variable 'tips' (outputs: tip); did you "
            "mean 'tip'?");
  s.rule_blocks[0].rules[0] = "if service is poor then tip is cheap and tip is very lavish";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/rules/0: 1:54: unknown term 'lavish' of 'tip' (terms: cheap, average, "
            "generous)");
}

TEST(Validate, LaterBlocksAndDisabledBlocksAreChecked) {
  EngineSpec s = tipper();
  RuleBlock extra;
  extra.enabled = false;
  extra.rules = {"if food is delicious then tip is generous", "if food is tasty then tip is cheap"};
  s.rule_blocks.push_back(extra);
  expect_error(s, "/rule_blocks/1/rules/1", "unknown term 'tasty' of 'food'");
}

TEST(Validate, TableRowsAndColumnsAreDistinctInputs) {
  EngineSpec s = table_spec();
  s.rule_blocks[0].tables[0].rows = "dist";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/rows: unknown variable 'dist' (inputs: d, alpha)");
  s = table_spec();
  s.rule_blocks[0].tables[0].columns = "v";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/columns: 'v' is an output; a table's columns name an input "
            "variable");
  s = table_spec();
  s.rule_blocks[0].tables[0].columns = "d";
  expect_error(s, "/rule_blocks/0/tables/0/columns", "rows and columns are both 'd'");
}

TEST(Validate, TableOutputIsAnOutput) {
  EngineSpec s = table_spec();
  s.rule_blocks[0].tables[0].output = "alpha";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/output: 'alpha' is an input; a table's output names an "
            "output variable");
  s.rule_blocks[0].tables[0].output = "speed";
  expect_error(s, "/rule_blocks/0/tables/0/output", "unknown output variable 'speed'");
}

TEST(Validate, TableColumnTerms) {
  EngineSpec s = table_spec();
  s.rule_blocks[0].tables[0].column_terms[1] = "Right";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/column_terms/1: unknown term 'Right' of 'alpha' (terms: L, "
            "R)");
  s.rule_blocks[0].tables[0].column_terms[1] = "L";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/column_terms/1: duplicate column term 'L' (also "
            "/rule_blocks/0/tables/0/column_terms/0)");
}

TEST(Validate, TableRowTerms) {
  EngineSpec s = table_spec();
  s.rule_blocks[0].tables[0].row_terms[1] = "Near";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/cells/Near: unknown term 'Near' of 'd' (terms: Safe, Close, "
            "Danger)");
  s.rule_blocks[0].tables[0].row_terms[1] = "Safe";
  EXPECT_EQ(error_of(s), "/rule_blocks/0/tables/0/cells/Safe: duplicate row term 'Safe'");
  // A row term is a JSON object key: '/' and '~' are escaped in the pointer.
  s.rule_blocks[0].tables[0].row_terms[1] = "a/b~c";
  expect_error(s, "/rule_blocks/0/tables/0/cells/a~1b~0c", "unknown term 'a/b~c'");
}

TEST(Validate, TableSizes) {
  EngineSpec s = table_spec();
  s.rule_blocks[0].tables[0].cells[0] = {"High", "High", "High", "High", "High"};
  s.rule_blocks[0].tables[0].column_terms = {"L", "R"};
  EXPECT_EQ(error_of(s), "/rule_blocks/0/tables/0/cells/Safe: 5 cells for 2 column terms");
  s.rule_blocks[0].tables[0].cells[0] = {"High"};
  EXPECT_EQ(error_of(s), "/rule_blocks/0/tables/0/cells/Safe: 1 cell for 2 column terms");
  s = table_spec();
  s.rule_blocks[0].tables[0].cells.pop_back();
  EXPECT_EQ(error_of(s), "/rule_blocks/0/tables/0/cells: 2 rows of cells for 3 row terms");
}

TEST(Validate, TableCellsAreOutputTerms) {
  EngineSpec s = table_spec();
  s.rule_blocks[0].tables[0].cells[1][1] = "Hgh";
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/cells/Close/1: unknown term 'Hgh' of 'v' (terms: Low, "
            "Medium, High); did you mean 'High'?");
  s.rule_blocks[0].tables[0].cells[1][1] = "";  // an empty cell is no rule
  EXPECT_EQ(error_of(s), "no error");
}

TEST(Validate, TableWeight) {
  EngineSpec s = table_spec();
  s.rule_blocks[0].tables[0].weight = 1.5;
  EXPECT_EQ(error_of(s),
            "/rule_blocks/0/tables/0/weight: table weight must be a number in [0, 1], got 1.5");
}

// ---------------------------------------------------------------- resolve

using fuzzy::detail::resolve_rules;
using fuzzy::detail::ResolvedExpression;
using fuzzy::detail::ResolvedRule;

// "(and 0:1 (or 1:not.0 0:any))": input:hedges.term-index.
std::string sexpr(const ResolvedExpression& e) {
  if (e.kind == Kind::proposition) {
    std::string out = std::to_string(e.prop.variable) + ":";
    for (Hedge h : e.prop.hedges) {
      out += h == Hedge::not_   ? "not."
             : h == Hedge::very ? "very."
             : h == Hedge::any  ? "any"
                                : "?.";
    }
    return e.prop.term ? out + std::to_string(*e.prop.term) : out;
  }
  std::string out = e.kind == Kind::conjunction ? "(and" : "(or";
  for (const ResolvedExpression& operand : e.operands) out += " " + sexpr(operand);
  return out + ")";
}

EngineSpec resolve_spec() {
  EngineSpec s = table_spec();
  s.outputs.push_back(
      output("w", 0, 1,
             {term("Slow", Shape::triangle, {0, 0, 1}), term("Fast", Shape::triangle, {0, 1, 1})}));
  RuleBlock& b0 = s.rule_blocks[0];
  b0.rules = {
      "if d is Danger and alpha is not R or d is any then v is very High and w is Fast with 0.5",
      "if alpha is L then w is Slow",
  };
  // Row and column terms in another order than the variables' terms, one empty cell.
  RuleTable& table = b0.tables[0];
  table.row_terms = {"Danger", "Safe"};
  table.column_terms = {"R", "L"};
  table.cells = {{"Low", ""}, {"High", "Medium"}};
  table.weight = 0.75;
  RuleBlock b1;
  b1.enabled = false;
  b1.rules = {"if d is Safe then v is Low"};
  RuleBlock b2;
  b2.rules = {"if d is Close then w is Slow"};
  s.rule_blocks.push_back(b1);
  s.rule_blocks.push_back(b2);
  return s;
}

TEST(ResolveRules, IndicesOrderAndTableExpansion) {
  const EngineSpec s = resolve_spec();
  const std::vector<ResolvedRule> rules = resolve_rules(s);
  ASSERT_EQ(rules.size(), 6u);  // 2 rules + 3 cells of block 0, block 1 disabled, 1 rule of block 2

  // d = input 0 (Safe 0, Close 1, Danger 2); alpha = input 1 (L 0, R 1);
  // v = output 0 (Low 0, Medium 1, High 2); w = output 1 (Slow 0, Fast 1).
  EXPECT_EQ(rules[0].block, 0u);
  EXPECT_EQ(rules[0].text, s.rule_blocks[0].rules[0]);
  EXPECT_EQ(sexpr(rules[0].antecedent), "(or (and 0:2 1:not.1) 0:any)");
  ASSERT_EQ(rules[0].consequents.size(), 2u);
  EXPECT_EQ(rules[0].consequents[0].output, 0u);
  EXPECT_EQ(rules[0].consequents[0].hedges, std::vector<Hedge>{Hedge::very});
  EXPECT_EQ(rules[0].consequents[0].term, 2u);
  EXPECT_EQ(rules[0].consequents[1].output, 1u);
  EXPECT_TRUE(rules[0].consequents[1].hedges.empty());
  EXPECT_EQ(rules[0].consequents[1].term, 1u);
  EXPECT_EQ(rules[0].weight, 0.5);

  EXPECT_EQ(sexpr(rules[1].antecedent), "1:0");
  EXPECT_EQ(rules[1].consequents[0].output, 1u);
  EXPECT_EQ(rules[1].consequents[0].term, 0u);
  EXPECT_EQ(rules[1].weight, 1.0);

  // The table, row by row, the empty cell skipped.
  EXPECT_EQ(rules[2].text, "if d is Danger and alpha is R then v is Low with 0.75");
  EXPECT_EQ(sexpr(rules[2].antecedent), "(and 0:2 1:1)");
  EXPECT_EQ(rules[2].consequents[0].output, 0u);
  EXPECT_EQ(rules[2].consequents[0].term, 0u);
  EXPECT_EQ(rules[2].weight, 0.75);
  EXPECT_EQ(rules[3].text, "if d is Safe and alpha is R then v is High with 0.75");
  EXPECT_EQ(sexpr(rules[3].antecedent), "(and 0:0 1:1)");
  EXPECT_EQ(rules[3].consequents[0].term, 2u);
  EXPECT_EQ(rules[4].text, "if d is Safe and alpha is L then v is Medium with 0.75");
  EXPECT_EQ(sexpr(rules[4].antecedent), "(and 0:0 1:0)");
  EXPECT_EQ(rules[4].consequents[0].term, 1u);
  for (std::size_t i = 2; i <= 4; ++i) {
    EXPECT_EQ(rules[i].block, 0u);
    ASSERT_EQ(rules[i].consequents.size(), 1u);
    EXPECT_TRUE(rules[i].consequents[0].hedges.empty());
  }

  // Block 1 is disabled: the next rule is block 2's.
  EXPECT_EQ(rules[5].block, 2u);
  EXPECT_EQ(rules[5].text, "if d is Close then w is Slow");
  EXPECT_EQ(sexpr(rules[5].antecedent), "0:1");
}

TEST(ResolveRules, ValidatesFirst) {
  EngineSpec s = resolve_spec();
  s.rule_blocks[2].rules[0] = "if d is Far then w is Slow";
  try {
    (void)resolve_rules(s);
    ADD_FAILURE() << "no error";
  } catch (const fuzzy::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/rule_blocks/2/rules/0: 1:9: unknown term 'Far' of 'd' (terms: Safe, Close, "
              "Danger)");
  }
}

TEST(ResolveRules, LongChainIsResolved) {
  EngineSpec s = tipper();
  std::string text = "if service is poor";
  for (int i = 1; i < 4096; ++i) text += i % 2 == 0 ? " and service is good" : " or food is rancid";
  s.rule_blocks[0].rules[0] = text + " then tip is cheap";
  const std::vector<ResolvedRule> rules = resolve_rules(s);
  ASSERT_EQ(rules.size(), 3u);
  // Count the propositions without recursion.
  std::size_t propositions = 0;
  std::vector<const ResolvedExpression*> stack = {&rules[0].antecedent};
  while (!stack.empty()) {
    const ResolvedExpression* e = stack.back();
    stack.pop_back();
    if (e->kind == Kind::proposition) {
      ++propositions;
    } else {
      for (const ResolvedExpression& operand : e->operands) stack.push_back(&operand);
    }
  }
  EXPECT_EQ(propositions, 4096u);
}

// ------------------------------------------------------------- infer_type

TEST(InferType, ClassicEngines) {
  EngineSpec s = tipper();
  EXPECT_EQ(fuzzy::infer_type(s), "Mamdani");
  s.rule_blocks[0].implication = fuzzy::TNorm::algebraic_product;
  EXPECT_EQ(fuzzy::infer_type(s), "Larsen");
  s.rule_blocks[0].enabled = false;  // no enabled block targets tip: plain Mamdani
  EXPECT_EQ(fuzzy::infer_type(s), "Mamdani");

  EngineSpec ts = weighted({term("c", Shape::constant, {5}), term("l", Shape::linear, {1, 2, 3})},
                           fuzzy::WeightedType::automatic);
  ts.outputs.erase(ts.outputs.begin());
  EXPECT_EQ(fuzzy::infer_type(ts), "Takagi-Sugeno");

  EngineSpec tsukamoto =
      weighted({term("r", Shape::ramp, {0, 10})}, fuzzy::WeightedType::automatic);
  tsukamoto.outputs.erase(tsukamoto.outputs.begin());
  EXPECT_EQ(fuzzy::infer_type(tsukamoto), "Tsukamoto");
  tsukamoto.outputs[0].weighted_type = fuzzy::WeightedType::takagi_sugeno;
  EXPECT_EQ(fuzzy::infer_type(tsukamoto), "Takagi-Sugeno");  // the declared type wins
}

TEST(InferType, HybridAndUnknown) {
  EngineSpec s = weighted({term("c", Shape::constant, {5})}, fuzzy::WeightedType::automatic);
  EXPECT_EQ(fuzzy::infer_type(s), "hybrid");  // tip is Mamdani, z Takagi-Sugeno
  s.outputs[1].enabled = false;
  EXPECT_EQ(fuzzy::infer_type(s), "Mamdani");
  s.outputs[0].enabled = false;
  EXPECT_EQ(fuzzy::infer_type(s), "unknown");
  s.outputs.clear();
  EXPECT_EQ(fuzzy::infer_type(s), "unknown");
}

TEST(InferType, LarsenPerOutput) {
  // Two integral outputs: one targeted by a product block, one by a minimum block.
  EngineSpec s = tipper();
  s.outputs.push_back(output("mood", 0, 1, {term("happy", Shape::triangle, {0, 1, 1})}));
  s.rule_blocks[0].implication = fuzzy::TNorm::algebraic_product;
  RuleBlock b;
  b.rules = {"if food is delicious then mood is happy"};
  s.rule_blocks.push_back(b);
  EXPECT_EQ(error_of(s), "no error");
  EXPECT_EQ(fuzzy::infer_type(s), "hybrid");  // Larsen (tip) and Mamdani (mood)
  s.rule_blocks[1].implication = fuzzy::TNorm::algebraic_product;
  EXPECT_EQ(fuzzy::infer_type(s), "Larsen");
}

}  // namespace
