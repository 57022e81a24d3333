// The FIS and FCL readers and writers: MATLAB's parameter orders, rule
// indices and hedge codes, IEC FCL's syntax, located errors, and what each
// format refuses to write.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/interop.hpp>

namespace {

using fuzzy::Shape;
using fuzzy::Term;

constexpr const char* k_fis = R"(% a MATLAB file
[System]
Name='tip'
Type='mamdani'
NumInputs=2
NumOutputs=1
NumRules=3
AndMethod='prod'
OrMethod='probor'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='bisector'

[Input1]
Name='service quality'
Range=[0 10]
NumMFs=2
MF1='poor':'gaussmf',[1.5 0]
MF2='good':'gbellmf',[2 4 10]

[Input2]
Name='food'
Range=[0 10]
NumMFs=2
MF1='rancid':'sigmf',[-3 4]
MF2='tasty':'gauss2mf',[1 6 2 9]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=2
MF1='low':'trimf',[0 5 10]
MF2='high':'dsigmf',[5 15 5 25]

[Rules]
1 1, 1 (1) : 2
-2 1.2, 2 (0.5) : 1
2.05 0, 2 (1) : 1
)";

TEST(FisRead, MatlabOrdersIndicesAndHedges) {
  const fuzzy::EngineSpec s = fuzzy::from_fis(k_fis, "tip.fis");
  EXPECT_EQ(s.name, "tip");
  EXPECT_EQ(s.inputs[0].name, "servicequality");  // made an identifier, as fuzzylite does
  // gaussmf [sigma c], gbellmf [a b c], sigmf [a c], gauss2mf [s1 c1 s2 c2], dsigmf [a1 c1 a2 c2].
  EXPECT_EQ(s.inputs[0].terms[0], (Term{"poor", Shape::gaussian, {0, 1.5}, 1.0}));
  EXPECT_EQ(s.inputs[0].terms[1], (Term{"good", Shape::bell, {10, 2, 4}, 1.0}));
  EXPECT_EQ(s.inputs[1].terms[0], (Term{"rancid", Shape::sigmoid, {4, -3}, 1.0}));
  EXPECT_EQ(s.inputs[1].terms[1], (Term{"tasty", Shape::gaussian_product, {6, 1, 9, 2}, 1.0}));
  EXPECT_EQ(s.outputs[0].terms[1], (Term{"high", Shape::sigmoid_difference, {15, 5, 5, 25}, 1.0}));
  EXPECT_EQ(s.outputs[0].defuzzifier, fuzzy::Defuzzifier::bisector);
  EXPECT_EQ(s.outputs[0].aggregation, fuzzy::SNorm::maximum);
  EXPECT_EQ(s.outputs[0].resolution, 100);
  ASSERT_EQ(s.rule_blocks.size(), 1u);
  const fuzzy::RuleBlock& b = s.rule_blocks[0];
  EXPECT_EQ(b.conjunction, fuzzy::TNorm::algebraic_product);
  EXPECT_EQ(b.disjunction, fuzzy::SNorm::algebraic_sum);
  ASSERT_EQ(b.rules.size(), 3u);
  EXPECT_EQ(b.rules[0], "if servicequality is poor or food is rancid then tip is low");
  EXPECT_EQ(b.rules[1],
            "if servicequality is not good and food is very rancid then tip is high "
            "with 0.5");
  EXPECT_EQ(b.rules[2], "if servicequality is somewhat good then tip is high");
  // Written back and read again: the same spec.
  EXPECT_EQ(fuzzy::from_fis(fuzzy::to_fis(s)), s);
}

std::string fis_error(int line, const std::string& text) {
  std::string s = k_fis;
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = s.find('\n', start) + 1;
  s.replace(start, s.find('\n', start) - start, text);
  try {
    (void)fuzzy::from_fis(s, "tip.fis");
  } catch (const fuzzy::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FisErrors, NameTheFileLineAndText) {
  EXPECT_EQ(fis_error(36, "1 1 1, 1 (1) : 2"),
            "tip.fis:36: expected 2 input indices, got 3 '1 1 1, 1 (1) : 2'");
  EXPECT_EQ(fis_error(36, "3 1, 1 (1) : 2"),
            "tip.fis:36: term index 3 out of range (1 to 2) '3 1, 1 (1) : 2'");
  EXPECT_EQ(fis_error(36, "1 1, 1 (1) : 3"),
            "tip.fis:36: expected the connective 1 (and) or 2 (or), got '3' '1 1, 1 (1) : 3'");
  EXPECT_EQ(fis_error(36, "1.7 1, 1 (1) : 2"),
            "tip.fis:36: no hedge has the code 0.7 '1.7 1, 1 (1) : 2'");
  EXPECT_EQ(fis_error(36, "0 0, 1 (1) : 2"),
            "tip.fis:36: a rule needs an input index other than 0 '0 0, 1 (1) : 2'");
  EXPECT_EQ(fis_error(19, "MF2='good':'bellmf',[2 4 10]").substr(0, 57),
            "tip.fis:19: unknown membership function 'bellmf' (trimf, ");
  EXPECT_EQ(fis_error(32, "MF1='low':'trimf',[0 10 5]"),
            "tip.fis:32: triangle needs a <= b <= c, got [0, 10, 5] 'MF1='low':'trimf',[0 10 5]'");
  EXPECT_EQ(fis_error(11, "AggMethod='maximum'").substr(0, 46),
            "tip.fis:11: unknown s-norm 'maximum' (max, pro");
  EXPECT_EQ(fis_error(16, "Range=[0 10"), "tip.fis:16: expected [numbers] 'Range=[0 10'");
}

TEST(FisWrite, RefusesWhatFisCannotHold) {
  fuzzy::EngineSpec s = fuzzy::from_fis(k_fis);
  s.rule_blocks[0].rules[0] =
      "if servicequality is poor and (food is rancid or food is tasty) "
      "then tip is low";
  EXPECT_THROW((void)fuzzy::to_fis(s), fuzzy::Error);
  s = fuzzy::from_fis(k_fis);
  s.rule_blocks.push_back(s.rule_blocks[0]);
  s.rule_blocks[1].conjunction = fuzzy::TNorm::minimum;
  EXPECT_THROW((void)fuzzy::to_fis(s), fuzzy::Error);
  s = fuzzy::from_fis(k_fis);
  s.rule_blocks[0].rules[0] = "if servicequality is seldom poor then tip is very low";
  const std::string text = fuzzy::to_fis(s);
  EXPECT_NE(text.find("\n1.01 0, 1.2 (1) : 1\n"), std::string::npos) << text;
}

constexpr const char* k_fcl = R"((* an IEC 61131-7 file *)
FUNCTION_BLOCK fan

VAR_INPUT
  temp : REAL; (* degrees *)
END_VAR

VAR_OUTPUT
  speed : REAL;
END_VAR

FUZZIFY temp
  TERM cold := (0, 1) (20, 0);
  TERM hot := (10, 0) (30, 1);
END_FUZZIFY

DEFUZZIFY speed
  RANGE := (0 .. 100);
  TERM slow := Triangle 0 0 50;
  TERM fast := Triangle 50 100 100 0.5;
  METHOD : COG;
  DEFAULT := 0 | NC;
  LOCK : RANGE;
END_DEFUZZIFY

RULEBLOCK main
  AND : MIN;
  ACT : PROD;
  ACCU : BSUM;
  RULE 1 : IF temp IS cold THEN speed IS slow;
  RULE 2 : IF temp IS NOT cold AND temp IS VERY hot THEN speed IS fast WITH 0.8;
END_RULEBLOCK

END_FUNCTION_BLOCK
)";

TEST(FclRead, IecSyntax) {
  const fuzzy::EngineSpec s = fuzzy::from_fcl(k_fcl, "fan.fcl");
  EXPECT_EQ(s.name, "fan");
  // No RANGE: the span of the points.
  EXPECT_EQ(s.inputs[0].min, 0);
  EXPECT_EQ(s.inputs[0].max, 30);
  EXPECT_EQ(s.inputs[0].terms[0], (Term{"cold", Shape::discrete, {0, 1, 20, 0}, 1.0}));
  EXPECT_EQ(s.outputs[0].terms[1], (Term{"fast", Shape::triangle, {50, 100, 100}, 0.5}));
  EXPECT_EQ(s.outputs[0].default_value, 0);
  EXPECT_TRUE(s.outputs[0].lock_previous);
  EXPECT_TRUE(s.outputs[0].lock_range);
  EXPECT_EQ(s.outputs[0].aggregation, fuzzy::SNorm::bounded_sum);  // ACCU of the rule block
  EXPECT_EQ(s.rule_blocks[0].implication, fuzzy::TNorm::algebraic_product);
  EXPECT_EQ(s.rule_blocks[0].rules[1],
            "if temp is not cold and temp is very hot then speed is fast with 0.8");
  EXPECT_EQ(fuzzy::from_fcl(fuzzy::to_fcl(s)), s);
  // An engine that runs: temp = 5 fires only rule 1 (cold = 0.75).
  const fuzzy::Engine e(s);
  EXPECT_GT(e.evaluate(std::vector<double>{5})[0], 0.0);
}

std::string fcl_error(int line, const std::string& text) {
  std::string s = k_fcl;
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = s.find('\n', start) + 1;
  s.replace(start, s.find('\n', start) - start, text);
  try {
    (void)fuzzy::from_fcl(s, "fan.fcl");
  } catch (const fuzzy::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FclErrors, NameTheFileLineAndText) {
  EXPECT_EQ(fcl_error(12, "FUZZIFY tmp"),
            "fan.fcl:12: 'tmp' is not declared in VAR_INPUT 'FUZZIFY tmp'");
  EXPECT_EQ(fcl_error(21, "  METHOD : CENTROID;"),
            "fan.fcl:21: unknown METHOD 'CENTROID' (COG, COA, LM, RM, MM, COGS, COGSS) "
            "'METHOD : CENTROID'");
  EXPECT_EQ(fcl_error(22, "  DEFAULT := zero;"),
            "fan.fcl:22: expected a number, got 'zero' 'DEFAULT := zero'");
  EXPECT_EQ(fcl_error(20, "  TERM fast := Triangel 50 100 100;").substr(0, 42),
            "fan.fcl:20: unknown term class 'Triangel' ");
  EXPECT_EQ(fcl_error(31, "  RULE 2 : IF temp IS warm THEN speed IS fast;"),
            "fan.fcl:31: 1:12: unknown term 'warm' of 'temp' (terms: cold, hot) "
            "'RULE 2 : IF temp IS warm THEN speed IS fast'");
  EXPECT_EQ(fcl_error(32, "  RULE 3 : IF temp IS hot THEN speed IS fast;").substr(0, 51),
            "fan.fcl:34: unknown key 'END_FUNCTION_BLOCK' in RUL");
  EXPECT_EQ(fcl_error(4, "VAR_IN"),
            "fan.fcl:4: unknown block 'VAR_IN' (VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, "
            "RULEBLOCK) 'VAR_IN'");
}

}  // namespace
