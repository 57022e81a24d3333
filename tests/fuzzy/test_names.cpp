// The name lists and lookups front ends use: names_of / parse_name for the enumerations,
// term_names / term_index, Engine::input_names / output_names. The expected lists are the
// names of the JSON format as docs/json-format.md spells them.

#include <gtest/gtest.h>

#include "common/error_of.hpp"

#include <string>
#include <utility>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/names.hpp>

namespace {

using Names = std::vector<std::string>;

/// The message of the fuzzy::Error that `f` throws.
template <typename F>
std::string error_of(F&& f) {
  return fuzzynav_test::error_of<fuzzy::Error>(std::forward<F>(f));
}

TEST(Names, ListEveryValueInTheFormatsSpelling) {
  EXPECT_EQ(fuzzy::names_of<fuzzy::Activation::Kind>(),
            (Names{"general", "first", "last", "highest", "lowest", "proportional", "threshold"}));
  EXPECT_EQ(fuzzy::names_of<fuzzy::Activation::Comparison>(),
            (Names{"<", "<=", "==", "!=", ">=", ">"}));
  EXPECT_EQ(fuzzy::names_of<fuzzy::WeightedType>(),
            (Names{"automatic", "takagi-sugeno", "tsukamoto"}));
  EXPECT_EQ(fuzzy::names_of<fuzzy::Compatibility>(), (Names{"exact", "fuzzylite"}));
  EXPECT_EQ(fuzzy::names_of<fuzzy::Format>(), (Names{"json", "fll", "fis", "fcl"}));
  EXPECT_EQ(fuzzy::names_of<fuzzy::Hedge>(),
            (Names{"not", "very", "somewhat", "extremely", "seldom", "any"}));
  EXPECT_EQ(fuzzy::names_of<fuzzy::Defuzzifier>(),
            (Names{"centroid", "bisector", "mean-of-maximum", "smallest-of-maximum",
                   "largest-of-maximum", "weighted-average", "weighted-sum"}));
  EXPECT_EQ(fuzzy::names_of<fuzzy::TNorm>().size(), 7U);
  EXPECT_EQ(fuzzy::names_of<fuzzy::SNorm>().size(), 9U);
  const Names shapes = fuzzy::names_of<fuzzy::Shape>();
  ASSERT_EQ(shapes.size(), 21U);
  EXPECT_EQ(shapes.front(), "triangle");
  EXPECT_EQ(shapes[1], "trapezoid");
}

TEST(Names, ParseNameReadsEveryListedName) {
  for (const std::string& n : fuzzy::names_of<fuzzy::Shape>()) {
    EXPECT_EQ(fuzzy::to_string(fuzzy::parse_name<fuzzy::Shape>(n)), n);
  }
  for (const std::string& n : fuzzy::names_of<fuzzy::SNorm>()) {
    EXPECT_EQ(fuzzy::to_string(fuzzy::parse_name<fuzzy::SNorm>(n)), n);
  }
  EXPECT_EQ(fuzzy::parse_name<fuzzy::Activation::Comparison>(">="),
            fuzzy::Activation::Comparison::greater_equal);
  EXPECT_EQ(fuzzy::parse_name<fuzzy::Format>("fis"), fuzzy::Format::fis);
  EXPECT_EQ(fuzzy::parse_name<fuzzy::TNorm>("minimum"), fuzzy::TNorm::minimum);
}

TEST(Names, ParseNameListsTheValidNames) {
  EXPECT_EQ(error_of([] { (void)fuzzy::parse_name<fuzzy::Format>("xml"); }),
            "unknown format 'xml' (formats: json, fll, fis, fcl)");
  EXPECT_EQ(error_of([] { (void)fuzzy::parse_name<fuzzy::Compatibility>("strict"); }),
            "unknown compatibility 'strict' (compatibilities: exact, fuzzylite)");
  EXPECT_EQ(error_of([] { (void)fuzzy::parse_name<fuzzy::WeightedType>("TSK"); }),
            "unknown weighted type 'TSK' (weighted types: automatic, takagi-sugeno, tsukamoto)");
  EXPECT_EQ(error_of([] { (void)fuzzy::parse_name<fuzzy::Activation::Comparison>("=<"); }),
            "unknown comparison '=<' (comparisons: <, <=, ==, !=, >=, >)");
  EXPECT_EQ(error_of([] {
              (void)fuzzy::parse_name<fuzzy::Shape>("Triangle");
            }).rfind("unknown shape 'Triangle' (shapes: triangle, trapezoid, ", 0),
            0U);
  EXPECT_EQ(error_of([] { (void)fuzzy::parse_name<fuzzy::Activation::Kind>(""); }),
            "unknown activation '' (activations: general, first, last, highest, lowest, "
            "proportional, threshold)");
}

fuzzy::EngineSpec two_by_one() {
  fuzzy::EngineSpec s;
  s.name = "t";
  for (const char* name : {"service", "food"}) {
    fuzzy::InputVariable v;
    v.name = name;
    v.min = 0;
    v.max = 10;
    v.terms = {{"poor", fuzzy::Shape::triangle, {0, 0, 10}},
               {"good", fuzzy::Shape::triangle, {0, 10, 10}}};
    s.inputs.push_back(v);
  }
  fuzzy::OutputVariable o;
  o.name = "tip";
  o.min = 0;
  o.max = 30;
  o.terms = {{"cheap", fuzzy::Shape::triangle, {0, 5, 10}},
             {"average", fuzzy::Shape::triangle, {10, 15, 20}},
             {"generous", fuzzy::Shape::triangle, {20, 25, 30}}};
  s.outputs.push_back(o);
  fuzzy::RuleBlock b;
  b.rules = {"if service is poor then tip is cheap"};
  s.rule_blocks.push_back(b);
  return s;
}

TEST(Names, TermsByName) {
  const fuzzy::EngineSpec s = two_by_one();
  EXPECT_EQ(fuzzy::term_names(s.inputs[1]), (Names{"poor", "good"}));
  EXPECT_EQ(fuzzy::term_names(s.outputs[0]), (Names{"cheap", "average", "generous"}));
  EXPECT_EQ(fuzzy::term_index(s.inputs[0], "good"), 1U);
  EXPECT_EQ(fuzzy::term_index(s.outputs[0], "cheap"), 0U);
  EXPECT_EQ(fuzzy::term_index(s.outputs[0], "generous"), 2U);
  EXPECT_EQ(error_of([&] { (void)fuzzy::term_index(s.inputs[1], "bad"); }),
            "unknown term 'bad' of 'food' (terms: poor, good)");
  EXPECT_EQ(error_of([&] { (void)fuzzy::term_index(s.outputs[0], "Cheap"); }),
            "unknown term 'Cheap' of 'tip' (terms: cheap, average, generous)");
  fuzzy::InputVariable empty;
  empty.name = "e";
  EXPECT_TRUE(fuzzy::term_names(empty).empty());
  EXPECT_EQ(error_of([&] { (void)fuzzy::term_index(empty, "x"); }),
            "unknown term 'x' of 'e' (terms: )");
}

TEST(Names, EngineVariableNamesInColumnOrder) {
  const fuzzy::Engine e(two_by_one());
  EXPECT_EQ(e.input_names(), (Names{"service", "food"}));
  EXPECT_EQ(e.output_names(), (Names{"tip"}));
}

}  // namespace
