// Hostile sizes and numbers (issue #7; the limits are in docs/limits.md): each
// input gets a located error within bounded time and memory, or well-defined
// results. The expected limits and positions are written out from the
// documented numbers, not read from the code.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/error_of.hpp"

#include <fuzzy/engine.hpp>
#include <fuzzy/engine_spec.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/interop.hpp>
#include <fuzzy/json.hpp>
#include <fuzzy/rule.hpp>
#include <fuzzy/term.hpp>

#include "targets.hpp"

namespace {

using fuzzy::EngineSpec;
using fuzzy::Shape;
using Clock = std::chrono::steady_clock;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf = std::numeric_limits<double>::infinity();
/// Generous: these tests take well under 2 s in release; Debug and ASan are slower.
constexpr double k_time_bound_s = 30.0;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The message of the fuzzy::Error `f` throws (fails the test if none).
template <typename F>
std::string error_of(F&& f) {
  return fuzzynav_test::error_of<fuzzy::Error>(std::forward<F>(f));
}

fuzzy::Term term(std::string name, Shape shape, std::vector<double> params) {
  fuzzy::Term t;
  t.name = std::move(name);
  t.shape = shape;
  t.params = std::move(params);
  return t;
}

// a in [0, 1] (lo, hi), b in [-1, 1] (x); o in [0, 1] (p, q, centroid); w (weighted).
EngineSpec small_spec() {
  EngineSpec spec;
  spec.name = "hostile";
  fuzzy::InputVariable a;
  a.name = "a";
  a.terms = {term("lo", Shape::triangle, {0, 0, 0.6}), term("hi", Shape::ramp, {0.3, 1})};
  fuzzy::InputVariable b;
  b.name = "b";
  b.min = -1;
  b.terms = {term("x", Shape::gaussian, {0, 0.4})};
  spec.inputs = {a, b};
  fuzzy::OutputVariable o;
  o.name = "o";
  o.terms = {term("p", Shape::triangle, {0, 0.25, 0.5}),
             term("q", Shape::trapezoid, {0.4, 0.6, 0.8, 1})};
  fuzzy::OutputVariable w;
  w.name = "w";
  w.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  w.aggregation = std::nullopt;
  w.terms = {term("p", Shape::constant, {0.2}), term("q", Shape::constant, {0.9})};
  spec.outputs = {o, w};
  fuzzy::RuleBlock block;
  block.name = "main";
  block.rules = {"if a is lo then o is p and w is p",
                 "if a is hi or b is x then o is q and w is q"};
  spec.rule_blocks = {block};
  return spec;
}

// Runs the fuzz harnesses' checks on a spec that loaded (engine, evaluation,
// JSON round trip); a broken property fails the test.
void expect_well_defined(const EngineSpec& spec, const std::string& what) {
  fuzz::set_throw_on_violation(true);
  try {
    fuzz::check_loaded_spec(spec, 42, what);
  } catch (const fuzz::Violation& v) {
    ADD_FAILURE() << what << ": " << v.message;
  }
  fuzz::set_throw_on_violation(false);
}

std::string repeat(std::string_view s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// ---------------------------------------------------------------------------
// Rules

TEST(HostileRules, ParenthesesNested100000DeepAreALocatedError) {
  const std::size_t depth = 100000;
  const std::string rule =
      "if " + std::string(depth, '(') + "a is lo" + std::string(depth, ')') + " then o is p";
  const auto start = Clock::now();
  // The 65th '(' is the first beyond the documented 64; the first is at column 4.
  EXPECT_EQ(error_of([&] { (void)fuzzy::parse_rule(rule); }),
            "1:68: nesting deeper than 64 parentheses");
  EngineSpec spec = small_spec();
  spec.rule_blocks[0].rules.push_back(rule);
  const std::string message = error_of([&] { fuzzy::validate(spec); });
  EXPECT_EQ(message.rfind("/rule_blocks/0/rules/2: 1:68: nesting deeper than 64", 0), 0U)
      << message;
  EXPECT_LT(message.size(), 300U);
  // The same rule in an FLL and an FCL file: located at its line.
  const std::string fll =
      "Engine: e\nInputVariable: a\n  range: 0 1\n  term: lo Triangle 0 0 1\n"
      "OutputVariable: o\n  range: 0 1\n  aggregation: Maximum\n  term: p Triangle 0 0.5 1\n"
      "RuleBlock: b\n  rule: " +
      rule + "\n";
  const std::string fll_message = error_of([&] { (void)fuzzy::from_fll(fll, "e.fll"); });
  EXPECT_EQ(fll_message.rfind("e.fll:10: ", 0), 0U) << fll_message.substr(0, 200);
  EXPECT_NE(fll_message.find("nesting deeper than 64 parentheses"), std::string::npos);
  const std::string fcl =
      "FUNCTION_BLOCK e\nVAR_INPUT\n  a : REAL;\nEND_VAR\nVAR_OUTPUT\n  o : REAL;\nEND_VAR\n"
      "FUZZIFY a\n  RANGE := (0 .. 1);\n  TERM lo := Triangle 0 0 1;\nEND_FUZZIFY\n"
      "DEFUZZIFY o\n  RANGE := (0 .. 1);\n  TERM p := Triangle 0 0.5 1;\n  METHOD : COG;\n"
      "  ACCU : MAX;\n"
      "END_DEFUZZIFY\nRULEBLOCK b\n  RULE 1 : " +
      rule + ";\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
  const std::string fcl_message = error_of([&] { (void)fuzzy::from_fcl(fcl, "e.fcl"); });
  EXPECT_EQ(fcl_message.rfind("e.fcl:19: ", 0), 0U) << fcl_message.substr(0, 200);
  EXPECT_NE(fcl_message.find("nesting deeper than 64 parentheses"), std::string::npos);
  EXPECT_LT(fll_message.size() + fcl_message.size(), 1000U);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileRules, SixtyFourParenthesesAreAccepted) {
  const std::string rule =
      "if " + std::string(64, '(') + "a is lo" + std::string(64, ')') + " then o is p";
  EngineSpec spec = small_spec();
  spec.rule_blocks[0].rules.push_back(rule);
  expect_well_defined(spec, "64 parentheses");
}

TEST(HostileRules, TenMegabyteRuleOfPropositionsStopsAtTheLimit) {
  // "if a is lo" then " and a is lo" until the text is 10 MB.
  const std::size_t n = 10'000'000 / 12;
  const std::string rule = "if a is lo" + repeat(" and a is lo", n) + " then o is p";
  ASSERT_GT(rule.size(), 10'000'000U);
  const auto start = Clock::now();
  // Proposition k >= 2 starts after "if a is lo" (10 chars), (k - 2) * 12 chars
  // and " and " (5): proposition 4097, the first beyond 4096, is at column
  // 10 + 4095 * 12 + 5 + 1.
  EXPECT_EQ(error_of([&] { (void)fuzzy::parse_rule(rule); }),
            "1:" + std::to_string(10 + 4095 * 12 + 5 + 1) +
                ": too many propositions in one rule (at most 4096)");
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileRules, TenMegabyteNameIsALocatedErrorWithAShortMessage) {
  const std::string name(10'000'000, 'v');
  const std::string rule = "if " + name + " is lo then o is p";
  const auto start = Clock::now();
  EngineSpec spec = small_spec();
  spec.rule_blocks[0].rules.push_back(rule);
  const std::string message = error_of([&] { fuzzy::validate(spec); });
  EXPECT_EQ(message.rfind("/rule_blocks/0/rules/2: 1:4: unknown variable 'vvvv", 0), 0U)
      << message.substr(0, 200);
  EXPECT_LT(message.size(), 400U);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileRules, TenMegabytesOfSpaceAroundARuleAreWellDefined) {
  const std::string pad(5'000'000, ' ');
  EngineSpec spec = small_spec();
  spec.rule_blocks[0].rules.push_back(pad + "if a is lo then o is q" + pad);
  const auto start = Clock::now();
  const fuzzy::Engine engine(spec);
  const std::vector<double> out = engine.evaluate(std::vector<double>{0.0, -1.0});
  EXPECT_TRUE(std::isfinite(out[0]));
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileRules, TooManyHedgesAreALocatedError) {
  // The 256th hedge is beyond the documented 255; hedge k starts at column 9 + 5 (k - 1).
  const std::string rule = "if a is " + repeat("very ", 100000) + "lo then o is p";
  EXPECT_EQ(error_of([&] { (void)fuzzy::parse_rule(rule); }),
            "1:" + std::to_string(9 + 5 * 255) + ": more than 255 hedges in one proposition");
}

// ---------------------------------------------------------------------------
// Term, rule and table counts

TEST(HostileCounts, HundredThousandTermsInOneVariableAreWellDefined) {
  const std::size_t n = 100000;
  EngineSpec spec = small_spec();
  fuzzy::InputVariable& a = spec.inputs[0];
  a.max = static_cast<double>(n + 1);
  a.terms.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<double>(i);
    a.terms.push_back(term("t" + std::to_string(i), Shape::triangle, {x, x + 0.5, x + 1}));
  }
  spec.rule_blocks[0].rules = {"if a is t0 then o is p and w is p",
                               "if a is t99999 then o is q and w is q"};
  const auto start = Clock::now();
  const fuzzy::Engine engine(spec);
  // At a = 0.5 only t0 fires (to degree 1): o is the centroid of p, 0.25.
  std::vector<double> out = engine.evaluate(std::vector<double>{0.5, 0.0});
  EXPECT_NEAR(out[0], 0.25, 1e-9);
  EXPECT_DOUBLE_EQ(out[1], 0.2);
  // At a = 99999.5 only t99999 fires: o is the centroid of the trapezoid
  // (0.4, 0.6, 0.8, 1), which is symmetric about 0.7.
  out = engine.evaluate(std::vector<double>{99999.5, 0.0});
  EXPECT_NEAR(out[0], 0.7, 1e-9);
  EXPECT_DOUBLE_EQ(out[1], 0.9);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileCounts, TenThousandTermsThroughJsonRoundTrip) {
  EngineSpec spec = small_spec();
  fuzzy::InputVariable& a = spec.inputs[0];
  a.max = 10001;
  a.terms.clear();
  for (int i = 0; i < 10000; ++i) {
    a.terms.push_back(term("t" + std::to_string(i), Shape::triangle, {1.0 * i, i + 0.5, i + 1.0}));
  }
  spec.rule_blocks[0].rules = {"if a is t0 then o is p and w is p",
                               "if a is t9999 then o is q and w is q"};
  const auto start = Clock::now();
  EXPECT_EQ(fuzzy::from_json(fuzzy::to_json(spec)), spec);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

// A rows x columns table over inputs a and b, every cell 'p'.
EngineSpec table_spec(std::size_t rows, std::size_t columns) {
  EngineSpec spec = small_spec();
  spec.inputs[0].max = static_cast<double>(rows + 1);
  spec.inputs[1].max = static_cast<double>(columns + 1);
  spec.inputs[0].terms.clear();
  spec.inputs[1].terms.clear();
  fuzzy::RuleTable table;
  table.rows = "a";
  table.columns = "b";
  table.output = "o";
  for (std::size_t i = 0; i < rows; ++i) {
    const auto x = static_cast<double>(i);
    spec.inputs[0].terms.push_back(
        term("r" + std::to_string(i), Shape::triangle, {x, x + 0.5, x + 1}));
    table.row_terms.push_back("r" + std::to_string(i));
    table.cells.emplace_back(columns, "p");
  }
  for (std::size_t j = 0; j < columns; ++j) {
    const auto x = static_cast<double>(j);
    spec.inputs[1].terms.push_back(
        term("c" + std::to_string(j), Shape::triangle, {x, x + 0.5, x + 1}));
    table.column_terms.push_back("c" + std::to_string(j));
  }
  spec.rule_blocks[0].rules.clear();
  spec.rule_blocks[0].tables = {table};
  return spec;
}

TEST(HostileCounts, AMillionCellTableIsALocatedErrorBeforeExpansion) {
  const EngineSpec spec = table_spec(1000, 1000);
  const auto start = Clock::now();
  EXPECT_EQ(error_of([&] { fuzzy::validate(spec); }),
            "/rule_blocks/0/tables/0: more than 65536 rules in the rulebase (written rules and "
            "table cells of every block; got at least 1000000)");
  // Counting needs no expansion: far faster than compiling the table.
  EXPECT_LT(seconds_since(start), k_time_bound_s / 10);
}

TEST(HostileCounts, A256By256TableIsAtTheLimitAndWorks) {
  const EngineSpec spec = table_spec(256, 256);
  const auto start = Clock::now();
  const fuzzy::Engine engine(spec);
  const std::vector<double> out = engine.evaluate(std::vector<double>{100.5, 7.5});
  // Only cell (r100, c7) fires, to degree 1: o is the centroid of p.
  EXPECT_NEAR(out[0], 0.25, 1e-9);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
  // One more rule crosses the limit, at the rule that crosses it.
  EngineSpec more = spec;
  more.rule_blocks.push_back(more.rule_blocks[0]);
  more.rule_blocks[1].tables.clear();
  more.rule_blocks[1].rules = {"if a is r0 then o is p"};
  EXPECT_EQ(error_of([&] {
              fuzzy::validate(more);
            }).rfind("/rule_blocks/1/rules/0: more than 65536 rules", 0),
            0U);
}

// ---------------------------------------------------------------------------
// Expressions of function terms

TEST(HostileExpressions, NestedHundredThousandDeepAreALocatedError) {
  const std::vector<std::string> names = {"a", "b"};
  const std::string deep = std::string(100000, '(') + "x" + std::string(100000, ')');
  EXPECT_EQ(fuzzy::check_expression(deep, names),
            std::optional<std::string>("column 1: expression longer than 4096 characters '" +
                                       std::string(20, '(') + "'"));
  // Within the length limit, nesting stops at 64 levels: the operand at the
  // top is one, and each '(' adds two (the group and the operand in it), so
  // 31 parentheses fit and the operand inside a 32nd (column 33) does not.
  const std::string nested = std::string(2000, '(') + "x" + std::string(2000, ')');
  EXPECT_EQ(fuzzy::check_expression(nested, names),
            std::optional<std::string>("column 33: expression nests too deeply (more than 64 "
                                       "levels)"));
  EXPECT_EQ(fuzzy::check_expression(std::string(31, '(') + "x" + std::string(31, ')'), names),
            std::nullopt);
  for (const std::string& text :
       {repeat("-", 4000) + "x", repeat("sin(", 500) + "x" + std::string(500, ')'),
        repeat("2^", 2000) + "2", repeat("!", 4000) + "x"}) {
    const std::optional<std::string> problem = fuzzy::check_expression(text, names);
    ASSERT_TRUE(problem.has_value()) << text.substr(0, 20);
    EXPECT_NE(problem->find("too deep"), std::string::npos) << *problem;
  }
  // A long flat sum stays within the operand stack: it is well-defined.
  EXPECT_EQ(fuzzy::check_expression("x" + repeat(" + x", 1000), names), std::nullopt);
}

TEST(HostileExpressions, DeepExpressionInAnEngineIsALocatedError) {
  EngineSpec spec = small_spec();
  fuzzy::Term f;
  f.name = "f";
  f.shape = Shape::function;
  f.expression = std::string(100000, '(') + "x" + std::string(100000, ')');
  spec.inputs[0].terms.push_back(f);
  const std::string message = error_of([&] { fuzzy::validate(spec); });
  EXPECT_EQ(message.rfind("/inputs/0/terms/2/expression: column 1: expression longer than 4096", 0),
            0U)
      << message;
  const std::string fll = "Engine: e\nInputVariable: a\n  range: 0 1\n  term: f Function " +
                          std::string(2000, '(') + "x" + std::string(2000, ')') +
                          "\nOutputVariable: o\n  range: 0 1\n  term: p Triangle 0 0.5 1\n";
  const std::string fll_message = error_of([&] { (void)fuzzy::from_fll(fll, "e.fll"); });
  EXPECT_EQ(fll_message.rfind("e.fll:4: column 33: expression nests too deeply", 0), 0U)
      << fll_message.substr(0, 200);
}

// ---------------------------------------------------------------------------
// Deep JSON

TEST(HostileJson, NestingAHundredThousandDeepIsALocatedError) {
  const std::size_t depth = 100'000;
  const auto start = Clock::now();
  const std::string arrays = std::string(depth, '[') + std::string(depth, ']');
  EXPECT_EQ(error_of([&] {
              (void)fuzzy::from_json(arrays);
            }).rfind("(root): expected an object, got [[[[...]]]]", 0),
            0U);
  // As the value of a field, and as an unterminated document.
  EXPECT_EQ(error_of([&] { (void)fuzzy::from_json("{\"name\": " + arrays + "}"); }),
            "/name: expected a string, got [[[[...]]]] (an array)");
  EXPECT_EQ(error_of([&] {
              (void)fuzzy::from_json(std::string(depth, '['));
            }).rfind("1:" + std::to_string(depth + 1) + ": malformed JSON", 0),
            0U);
  std::string objects;
  for (std::size_t i = 0; i < depth; ++i) objects += "{\"k\":";
  objects += "1" + std::string(depth, '}');
  EXPECT_EQ(error_of([&] { (void)fuzzy::from_json("{\"name\": " + objects + "}"); }),
            "/name: expected a string, got {\"k\": {\"k\": {\"k\": {...}}}} (an object)");
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileJson, ANulByteIsALocatedErrorNotTheEndOfTheText) {
  // nlohmann stops at a NUL byte: what follows it used to be ignored.
  const std::string text = fuzzy::to_json(small_spec());
  EXPECT_EQ(error_of([&] { (void)fuzzy::from_json(text + std::string(1, '\0') + "junk"); }),
            std::to_string(std::count(text.begin(), text.end(), '\n') + 1) +
                ":1: malformed JSON: a NUL byte (JSON text cannot contain one)");
}

// ---------------------------------------------------------------------------
// Numbers: 1e308, 1e-320 (subnormal), NaN and infinities in every numeric
// parameter position.

TEST(HostileNumbers, EveryNumericFieldOfASpec) {
  const std::vector<double> values = {1e308, -1e308, 1e-320, -1e-320, k_nan, k_inf, -k_inf};
  // Each entry: where the value goes, the JSON pointer an error must name.
  struct Field {
    std::string pointer;
    std::function<void(EngineSpec&, double)> set;
  };
  std::vector<Field> fields;
  const EngineSpec base = small_spec();
  for (std::size_t v = 0; v < 2; ++v) {
    const bool input = v == 0;
    const std::string at = input ? "/inputs/0" : "/outputs/0";
    fields.push_back({at + "/range", [=](EngineSpec& s, double x) {
                        (input ? s.inputs[0].min : s.outputs[0].min) = x;
                      }});
    fields.push_back({at + "/range", [=](EngineSpec& s, double x) {
                        (input ? s.inputs[0].max : s.outputs[0].max) = x;
                      }});
    const std::size_t terms = input ? base.inputs[0].terms.size() : base.outputs[0].terms.size();
    for (std::size_t t = 0; t < terms; ++t) {
      const std::size_t params =
          input ? base.inputs[0].terms[t].params.size() : base.outputs[0].terms[t].params.size();
      for (std::size_t k = 0; k < params; ++k) {
        fields.push_back(
            {at + "/terms/" + std::to_string(t) + "/params", [=](EngineSpec& s, double x) {
               (input ? s.inputs[0].terms[t] : s.outputs[0].terms[t]).params[k] = x;
             }});
      }
      fields.push_back(
          {at + "/terms/" + std::to_string(t) + "/height", [=](EngineSpec& s, double x) {
             (input ? s.inputs[0].terms[t] : s.outputs[0].terms[t]).height = x;
           }});
    }
  }
  fields.push_back({"/outputs/1/terms/0/params",
                    [](EngineSpec& s, double x) { s.outputs[1].terms[0].params[0] = x; }});
  fields.push_back(
      {"/outputs/0/default", [](EngineSpec& s, double x) { s.outputs[0].default_value = x; }});
  fields.push_back(
      {"/outputs/1/default", [](EngineSpec& s, double x) { s.outputs[1].default_value = x; }});
  fields.push_back({"/rule_blocks/0/activation/threshold", [](EngineSpec& s, double x) {
                      s.rule_blocks[0].activation = {fuzzy::Activation::Kind::threshold, 1, x,
                                                     fuzzy::Activation::Comparison::greater};
                    }});
  const auto start = Clock::now();
  int errors = 0;
  int loaded = 0;
  for (const Field& field : fields) {
    for (const double x : values) {
      EngineSpec spec = base;
      field.set(spec, x);
      const std::string what = field.pointer + " = " + std::to_string(x);
      try {
        fuzzy::validate(spec);
      } catch (const fuzzy::Error& e) {
        ++errors;
        EXPECT_EQ(std::string(e.what()).rfind(field.pointer + ": ", 0), 0U)
            << what << ": " << e.what();
        continue;
      }
      ++loaded;
      EXPECT_FALSE(std::isnan(x) && field.pointer.find("/params") != std::string::npos) << what;
      expect_well_defined(spec, what);
    }
  }
  // Every NaN and infinity is refused, except a NaN default (which means "none").
  EXPECT_GT(errors, 0);
  EXPECT_GT(loaded, 0);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

// A template with its numbers replaced one at a time by each of `values`: the
// result loads and is well-defined, or fails with a located error (`located`
// matches the message).
void replace_each_number(std::string_view format_name, const std::string& text,
                         const std::vector<std::string>& values, const std::regex& located,
                         const std::function<EngineSpec(const std::string&)>& load) {
  const std::regex number(
      R"((^|[^A-Za-z0-9_.])(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)(?![A-Za-z0-9_]))");
  ASSERT_NO_THROW((void)load(text)) << format_name << ": the template itself must load";
  const auto start = Clock::now();
  int positions = 0;
  int errors = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it) {
    const std::size_t at = static_cast<std::size_t>(it->position(2));
    const std::size_t length = static_cast<std::size_t>(it->length(2));
    ++positions;
    for (const std::string& value : values) {
      const std::string changed = text.substr(0, at) + value + text.substr(at + length);
      const std::string what = std::string(format_name) + " byte " + std::to_string(at) + " '" +
                               text.substr(at, length) + "' -> '" + value + "'";
      EngineSpec spec;
      try {
        spec = load(changed);
      } catch (const fuzzy::Error& e) {
        ++errors;
        EXPECT_TRUE(std::regex_search(e.what(), located)) << what << ": " << e.what();
        continue;
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not a fuzzy::Error: " << e.what();
        continue;
      }
      expect_well_defined(spec, what);
    }
  }
  EXPECT_GE(positions, 20) << format_name;
  EXPECT_GT(errors, 0) << format_name;
  EXPECT_LT(seconds_since(start), k_time_bound_s) << format_name;
}

const std::string k_json_template = R"({
  "name": "numbers",
  "inputs": [
    {"name": "a", "range": [0, 1], "lock_range": true,
     "terms": [{"name": "lo", "shape": "triangle", "params": [0, 0, 0.6], "height": 1},
               {"name": "hi", "shape": "bell", "params": [0.7, 0.2, 2], "height": 0.9}]},
    {"name": "b", "range": [-1, 1],
     "terms": [{"name": "x", "shape": "gaussian", "params": [0, 0.4]},
               {"name": "y", "shape": "discrete", "params": [-1, 0, 0, 1, 1, 0]}]}
  ],
  "outputs": [
    {"name": "o", "range": [0, 1], "default": 0.5, "resolution": 200,
     "terms": [{"name": "p", "shape": "triangle", "params": [0, 0.25, 0.5]},
               {"name": "q", "shape": "sigmoid", "params": [0.6, 20]}]},
    {"name": "w", "range": [0, 1], "defuzzifier": "weighted-average", "default": 0,
     "terms": [{"name": "p", "shape": "constant", "params": [0.2]},
               {"name": "q", "shape": "linear", "params": [0.5, -0.25, 0.1]}]}
  ],
  "rule_blocks": [
    {"name": "main", "activation": {"method": "first", "count": 2, "threshold": 0.1},
     "rules": ["if a is lo then o is p and w is p with 0.5",
               "if a is hi or b is x then o is q and w is q"],
     "tables": [{"rows": "a", "columns": "b", "output": "o", "column_terms": ["x", "y"],
                 "cells": {"lo": ["p", null], "hi": [null, "q"]}, "weight": 0.75}]}
  ]
}
)";

TEST(HostileNumbers, EveryNumberOfAJsonRulebase) {
  // JSON has no NaN or infinity: those are malformed JSON (line:column), and
  // 1e400 overflows the double range.
  replace_each_number("json", k_json_template,
                      {"1e308", "-1e308", "1e-320", "NaN", "Infinity", "-Infinity", "1e400"},
                      std::regex(R"(^(/[a-z_]+/|[0-9]+:[0-9]+: malformed JSON))"),
                      [](const std::string& t) { return fuzzy::from_json(t); });
}

const std::vector<std::string> k_foreign_values = {"1e308", "-1e308", "1e-320", "nan",
                                                   "inf",   "-inf",   "1e400"};

TEST(HostileNumbers, EveryNumberOfAnFllFile) {
  const std::string fll = R"(Engine: numbers
InputVariable: a
  enabled: true
  range: 0.000 1.000
  lock-range: true
  term: lo Triangle 0.000 0.000 0.600
  term: hi Bell 0.700 0.200 2.000 0.900
  term: d Discrete 0.000 1.000 0.500 0.000 1.000 1.000
InputVariable: b
  range: -1.000 1.000
  term: x Gaussian 0.000 0.400
  term: y Binary 0.000 1.000
OutputVariable: o
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: 0.500
  term: p Triangle 0.000 0.250 0.500
  term: q Sigmoid 0.600 20.000
OutputVariable: w
  range: 0.000 1.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.000
  term: p Constant 0.200
  term: q Linear 0.500 -0.250 0.100
RuleBlock: main
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: First 2 0.100
  rule: if a is lo then o is p and w is p with 0.500
  rule: if a is hi or b is x then o is q and w is q
RuleBlock: second
  activation: Threshold >= 0.250
  rule: if a is d and b is y then o is q with 0.750
)";
  replace_each_number("fll", fll, k_foreign_values, std::regex(R"(^numbers\.fll:[0-9]+: )"),
                      [](const std::string& t) { return fuzzy::from_fll(t, "numbers.fll"); });
}

TEST(HostileNumbers, EveryNumberOfAFisFile) {
  const std::string fis = R"([System]
Name='numbers'
Type='mamdani'
Version=2.0
NumInputs=2
NumOutputs=1
NumRules=3
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='a'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[0 0 0.6]
MF2='hi':'gbellmf',[0.2 2 0.7]

[Input2]
Name='b'
Range=[-1 1]
NumMFs=2
MF1='x':'gaussmf',[0.4 0]
MF2='y':'trapmf',[-1 -0.5 0.5 1]

[Output1]
Name='o'
Range=[0 1]
Default=0.5
NumMFs=2
MF1='p':'trimf',[0 0.25 0.5]
MF2='q':'sigmf',[20 0.6]

[Rules]
1 0, 1 (0.5) : 1
2 1, 2 (1) : 2
-1 2.2, 2 (0.75) : 1
)";
  replace_each_number("fis", fis, k_foreign_values, std::regex(R"(^numbers\.fis:[0-9]+: )"),
                      [](const std::string& t) { return fuzzy::from_fis(t, "numbers.fis"); });
}

TEST(HostileNumbers, EveryNumberOfAnFclFile) {
  const std::string fcl = R"(FUNCTION_BLOCK numbers

VAR_INPUT
  a: REAL;
  b: REAL;
END_VAR

VAR_OUTPUT
  o: REAL;
END_VAR

FUZZIFY a
  RANGE := (0.0 .. 1.0);
  TERM lo := Triangle 0 0 0.6;
  TERM hi := Bell 0.7 0.2 2;
  TERM d := (0, 1) (0.5, 0) (1, 1);
END_FUZZIFY

FUZZIFY b
  RANGE := (-1 .. 1);
  TERM x := Gaussian 0 0.4;
  TERM y := 0.5;
END_FUZZIFY

DEFUZZIFY o
  RANGE := (0 .. 1);
  TERM p := Triangle 0 0.25 0.5;
  TERM q := Sigmoid 0.6 20;
  METHOD : COG;
  DEFAULT := 0.5;
END_DEFUZZIFY

RULEBLOCK main
  AND : MIN;
  OR : MAX;
  ACT : MIN;
  ACCU : MAX;
  RULE 1 : IF a IS lo THEN o IS p WITH 0.5;
  RULE 2 : IF a IS hi OR b IS x THEN o IS q;
  RULE 3 : IF a IS d THEN o IS q WITH 0.75;
END_RULEBLOCK

END_FUNCTION_BLOCK
)";
  replace_each_number("fcl", fcl, k_foreign_values, std::regex(R"(^numbers\.fcl:[0-9]+: )"),
                      [](const std::string& t) { return fuzzy::from_fcl(t, "numbers.fcl"); });
}

TEST(HostileNumbers, AFisRuleIndexBeyondEveryIntegerIsALocatedError) {
  // Found by the fis fuzzer: the index reached a cast to size_t (undefined
  // behaviour for 1e123, inf and nan).
  const std::string head =
      "[System]\nName='r'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=1\n"
      "[Input1]\nName='a'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[0 0 1]\n"
      "MF2='hi':'trimf',[0 1 1]\n[Output1]\nName='o'\nRange=[0 1]\nNumMFs=1\n"
      "MF1='p':'trimf',[0 0.5 1]\n[Rules]\n";
  for (const std::string index : {"1e123", "inf", "-inf", "nan", "3"}) {
    const std::string message =
        error_of([&] { (void)fuzzy::from_fis(head + index + ", 1 (1) : 1\n", "r.fis"); });
    EXPECT_EQ(message.rfind("r.fis:19: term index ", 0), 0U) << index << ": " << message;
    EXPECT_NE(message.find("out of range (1 to 2)"), std::string::npos) << message;
  }
}

TEST(HostileNumbers, ATsukamotoSigmoidWithoutSlopeIsALocatedError) {
  // Found by the fll fuzzer: fuzzylite's inverse of a sigmoid divides by its
  // slope, and the output was infinite.
  EngineSpec spec = small_spec();
  fuzzy::OutputVariable& w = spec.outputs[1];
  w.weighted_type = fuzzy::WeightedType::tsukamoto;
  w.terms = {term("p", Shape::sigmoid, {0.5, 0.0}), term("q", Shape::ramp, {0, 1})};
  for (const double slope : {0.0, 1e-320, -1e-101}) {
    w.terms[0].params[1] = slope;
    EXPECT_EQ(error_of([&] { fuzzy::validate(spec); })
                  .rfind("/outputs/1/terms/0/params: a sigmoid read by Tsukamoto needs a slope of "
                         "magnitude >= 1e-100",
                         0),
              0U)
        << slope;
  }
  w.terms[0].params[1] = -1e-100;
  for (const fuzzy::Compatibility c :
       {fuzzy::Compatibility::exact, fuzzy::Compatibility::fuzzylite}) {
    spec.compatibility = c;
    expect_well_defined(spec, "slope -1e-100");
  }
}

// ---------------------------------------------------------------------------
// Files

TEST(HostileFiles, AFileBeyond64MiBIsRefusedWithoutReadingItAll) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fuzzynav-hostile-rulebase-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path big = dir / "big.json";
  { std::ofstream(big) << "{}"; }
  std::filesystem::resize_file(big, (std::uintmax_t{64} << 20U) + 1);  // sparse: instant
  const auto start = Clock::now();
  EXPECT_EQ(error_of([&] { (void)fuzzy::load_json(big); }),
            big.string() + ": file larger than 64 MiB (the limit of a rulebase file)");
  // At the limit the file is read, then refused as JSON: "{}" and NUL bytes.
  std::filesystem::resize_file(big, std::uintmax_t{64} << 20U);
  const std::string at_limit = error_of([&] { (void)fuzzy::load_json(big); });
  EXPECT_EQ(at_limit,
            big.string() + ": 1:3: malformed JSON: a NUL byte (JSON text cannot contain one)");
  std::filesystem::remove_all(dir);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileFiles, ADeviceThatNeverEndsIsRefused) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_FAIL() << "/dev/zero missing";
  const auto start = Clock::now();
  EXPECT_EQ(error_of([] { (void)fuzzy::load("/dev/zero", fuzzy::Format::fll); }),
            "/dev/zero: file larger than 64 MiB (the limit of a rulebase file)");
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

}  // namespace
