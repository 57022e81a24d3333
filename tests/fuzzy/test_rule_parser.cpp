// The rule language parser: accepted forms checked against the AST, and every
// syntax error with its exact line:column.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fuzzy/error.hpp>
#include <fuzzy/rule.hpp>

namespace {

using fuzzy::Hedge;
using fuzzy::parse_rule;
using fuzzy::ParsedRule;
using fuzzy::Proposition;
using fuzzy::RuleExpression;
using fuzzy::SourcePos;
using Kind = fuzzy::RuleExpression::Kind;

// The hedge keywords, written out here rather than taken from the library.
std::string hedge_word(Hedge h) {
  switch (h) {
    case Hedge::not_:
      return "not";
    case Hedge::very:
      return "very";
    case Hedge::somewhat:
      return "somewhat";
    case Hedge::extremely:
      return "extremely";
    case Hedge::seldom:
      return "seldom";
    case Hedge::any:
      return "any";
  }
  return "?";
}

// An S-expression of the antecedent: "(and (or a:x b:y) c:very.z)", where a
// proposition is variable:hedge.hedge.term (no term after `any`).
std::string sexpr(const RuleExpression& e) {
  if (e.kind == Kind::proposition) {
    std::string out = e.proposition.variable + ":";
    for (Hedge h : e.proposition.hedges) out += hedge_word(h) + (h == Hedge::any ? "" : ".");
    return out + e.proposition.term;
  }
  EXPECT_EQ(e.operands.size(), 2u);
  std::string out = e.kind == Kind::conjunction ? "(and" : "(or";
  for (const RuleExpression& operand : e.operands) out += " " + sexpr(operand);
  return out + ")";
}

std::string sexpr(const std::string& text) { return sexpr(parse_rule(text).antecedent); }

// The message parse_rule throws, or "no error".
std::string error_of(const std::string& text) {
  try {
    (void)parse_rule(text);
  } catch (const fuzzy::Error& e) {
    return e.what();
  }
  return "no error";
}

SourcePos at(std::size_t line, std::size_t column) { return SourcePos{line, column}; }

// ---------------------------------------------------------------- accepted

TEST(RuleParser, SimpleRuleWithPositions) {
  //                                 1234567890123456789012
  const ParsedRule r = parse_rule("if x is a then y is b");
  ASSERT_EQ(r.antecedent.kind, Kind::proposition);
  const Proposition& p = r.antecedent.proposition;
  EXPECT_EQ(p.variable, "x");
  EXPECT_TRUE(p.hedges.empty());
  EXPECT_EQ(p.term, "a");
  EXPECT_EQ(p.variable_pos, at(1, 4));
  EXPECT_EQ(p.term_pos, at(1, 9));
  ASSERT_EQ(r.consequents.size(), 1u);
  EXPECT_EQ(r.consequents[0].variable, "y");
  EXPECT_TRUE(r.consequents[0].hedges.empty());
  EXPECT_EQ(r.consequents[0].term, "b");
  EXPECT_EQ(r.consequents[0].variable_pos, at(1, 16));
  EXPECT_EQ(r.consequents[0].term_pos, at(1, 21));
  EXPECT_EQ(r.weight, 1.0);
}

TEST(RuleParser, HedgesInWrittenOrder) {
  const ParsedRule r = parse_rule("if x is very not a then y is somewhat extremely b");
  EXPECT_EQ(r.antecedent.proposition.hedges, (std::vector<Hedge>{Hedge::very, Hedge::not_}));
  EXPECT_EQ(r.antecedent.proposition.term, "a");
  EXPECT_EQ(r.antecedent.proposition.term_pos, at(1, 18));
  ASSERT_EQ(r.consequents.size(), 1u);
  EXPECT_EQ(r.consequents[0].hedges, (std::vector<Hedge>{Hedge::somewhat, Hedge::extremely}));
  EXPECT_EQ(r.consequents[0].term, "b");
  EXPECT_EQ(sexpr("if x is seldom seldom a then y is b"), "x:seldom.seldom.a");
}

TEST(RuleParser, AnyNeedsNoTerm) {
  const ParsedRule r = parse_rule("if x is any then y is b");
  EXPECT_EQ(r.antecedent.proposition.hedges, std::vector<Hedge>{Hedge::any});
  EXPECT_EQ(r.antecedent.proposition.term, "");
  EXPECT_EQ(r.antecedent.proposition.term_pos, at(1, 9));  // the 'any' itself
  EXPECT_EQ(sexpr("if x is not any and z is c then y is b"), "(and x:not.any z:c)");
}

TEST(RuleParser, AndBindsTighterThanOr) {
  EXPECT_EQ(sexpr("if a is x or b is y and c is z then o is w"), "(or a:x (and b:y c:z))");
  EXPECT_EQ(sexpr("if a is x and b is y or c is z then o is w"), "(or (and a:x b:y) c:z)");
  EXPECT_EQ(sexpr("if a is x and b is y or c is z and d is v then o is w"),
            "(or (and a:x b:y) (and c:z d:v))");
}

TEST(RuleParser, ChainsAreLeftAssociative) {
  EXPECT_EQ(sexpr("if a is x and b is y and c is z then o is w"), "(and (and a:x b:y) c:z)");
  EXPECT_EQ(sexpr("if a is x or b is y or c is z then o is w"), "(or (or a:x b:y) c:z)");
}

TEST(RuleParser, ParenthesesGroup) {
  EXPECT_EQ(sexpr("if (a is x or b is y) and c is z then o is w"), "(and (or a:x b:y) c:z)");
  EXPECT_EQ(sexpr("if a is x and (b is y or c is z) then o is w"), "(and a:x (or b:y c:z))");
  EXPECT_EQ(sexpr("if ((a is x)) then o is w"), "a:x");
  // Parentheses need no surrounding spaces.
  EXPECT_EQ(sexpr("if(a is x)and(b is y)then o is w"), "(and a:x b:y)");
}

TEST(RuleParser, SeveralConsequents) {
  const ParsedRule r = parse_rule("if x is a then y is b and z is very c and w is d");
  ASSERT_EQ(r.consequents.size(), 3u);
  EXPECT_EQ(r.consequents[0].variable, "y");
  EXPECT_EQ(r.consequents[1].variable, "z");
  EXPECT_EQ(r.consequents[1].hedges, std::vector<Hedge>{Hedge::very});
  EXPECT_EQ(r.consequents[1].term, "c");
  EXPECT_EQ(r.consequents[1].variable_pos, at(1, 27));
  EXPECT_EQ(r.consequents[1].term_pos, at(1, 37));
  EXPECT_EQ(r.consequents[2].variable, "w");
  EXPECT_EQ(r.consequents[2].term, "d");
}

TEST(RuleParser, Weights) {
  const auto weight = [](const std::string& w) {
    return parse_rule("if x is a then y is b with " + w).weight;
  };
  EXPECT_EQ(weight("0.5"), 0.5);
  EXPECT_EQ(weight("1"), 1.0);
  EXPECT_EQ(weight("0"), 0.0);
  EXPECT_EQ(weight("1.0"), 1.0);
  EXPECT_EQ(weight(".25"), 0.25);
  EXPECT_EQ(weight("1."), 1.0);
  EXPECT_EQ(weight("+0.75"), 0.75);
  EXPECT_EQ(weight("5e-1"), 0.5);
  EXPECT_EQ(weight("2.5E-1"), 0.25);
  EXPECT_EQ(weight("1e+0"), 1.0);
  EXPECT_EQ(weight("0.1"), 0.1);
  EXPECT_EQ(weight("-0"), 0.0);
  EXPECT_EQ(parse_rule("if x is a then y is b and z is c with 0.5").consequents.size(), 2u);
}

TEST(RuleParser, NewlinesAndTabs) {
  const std::string text = "if x is a\n  and y is\tb\nthen z is c\n  with 0.5\n";
  const ParsedRule r = parse_rule(text);
  ASSERT_EQ(r.antecedent.kind, Kind::conjunction);
  const Proposition& y = r.antecedent.operands[1].proposition;
  EXPECT_EQ(y.variable, "y");
  EXPECT_EQ(y.variable_pos, at(2, 7));
  EXPECT_EQ(y.term_pos, at(2, 12));  // a tab counts as one column
  EXPECT_EQ(r.consequents[0].variable_pos, at(3, 6));
  EXPECT_EQ(r.consequents[0].term_pos, at(3, 11));
  EXPECT_EQ(r.weight, 0.5);
  // CR LF line ends.
  const ParsedRule crlf = parse_rule("if x is a\r\nthen y is b");
  EXPECT_EQ(crlf.consequents[0].variable_pos, at(2, 6));
}

TEST(RuleParser, ExtraSpaces) {
  const ParsedRule r = parse_rule("   if   x\t is  a    then  y  is   b   ");
  EXPECT_EQ(r.antecedent.proposition.variable_pos, at(1, 9));
  EXPECT_EQ(r.antecedent.proposition.term_pos, at(1, 16));
  EXPECT_EQ(r.consequents[0].term_pos, at(1, 35));
}

TEST(RuleParser, IdentifiersWithDigitsDotsUnderscoresAndCase) {
  const ParsedRule r = parse_rule("if _x.1 is a_2 then Y.z is B");
  EXPECT_EQ(r.antecedent.proposition.variable, "_x.1");
  EXPECT_EQ(r.antecedent.proposition.term, "a_2");
  EXPECT_EQ(r.consequents[0].variable, "Y.z");
  EXPECT_EQ(r.consequents[0].term, "B");
  // Keywords are lower case: other spellings are ordinary names.
  EXPECT_EQ(sexpr("if Is is Any and And is Very then Then is If"), "(and Is:Any And:Very)");
}

TEST(RuleParser, SixtyFourNestedParenthesesAreAccepted) {
  const std::string text = "if " + std::string(fuzzy::k_max_rule_depth, '(') + "x is a" +
                           std::string(fuzzy::k_max_rule_depth, ')') + " then y is b";
  EXPECT_EQ(sexpr(text), "x:a");
}

TEST(RuleParser, LongAndChainIsFine) {
  constexpr std::size_t n = 4096;  // the documented maximum of propositions
  std::string text = "if x0 is a";
  for (std::size_t i = 1; i < n; ++i) text += " and x" + std::to_string(i) + " is a";
  text += " then y is b";
  const ParsedRule r = parse_rule(text);
  // Walk the left spine: n - 1 conjunctions, the right operands in order.
  const RuleExpression* e = &r.antecedent;
  for (std::size_t i = n - 1; i > 0; --i) {
    ASSERT_EQ(e->kind, Kind::conjunction);
    ASSERT_EQ(e->operands[1].proposition.variable, "x" + std::to_string(i));
    e = &e->operands[0];
  }
  EXPECT_EQ(e->kind, Kind::proposition);
  EXPECT_EQ(e->proposition.variable, "x0");
}

// ------------------------------------------------------------------ errors

TEST(RuleParserError, MissingIf) {
  EXPECT_EQ(error_of(""), "1:1: expected 'if', got end of rule");
  EXPECT_EQ(error_of("   "), "1:4: expected 'if', got end of rule");
  EXPECT_EQ(error_of("when x is a then y is b"), "1:1: expected 'if', got 'when'");
  EXPECT_EQ(error_of("If x is a then y is b"),
            "1:1: expected 'if', got 'If' (keywords are lower case: 'if')");
  EXPECT_EQ(error_of("\n  x is a"), "2:3: expected 'if', got 'x'");
}

TEST(RuleParserError, BadVariable) {
  EXPECT_EQ(error_of("if and is a then y is b"), "1:4: expected a variable or '(', got 'and'");
  EXPECT_EQ(error_of("if x-1 is a then y is b"),
            "1:4: expected a variable or '(', got 'x-1' (names are [A-Za-z_][A-Za-z0-9_.]*)");
  EXPECT_EQ(error_of("if 1x is a then y is b"),
            "1:4: expected a variable or '(', got '1x' (names are [A-Za-z_][A-Za-z0-9_.]*)");
  EXPECT_EQ(error_of("if () then y is b"), "1:5: expected a variable or '(', got ')'");
  EXPECT_EQ(error_of("if then y is b"), "1:4: expected a variable or '(', got 'then'");
  EXPECT_EQ(error_of("if x is a and then y is b"), "1:15: expected a variable or '(', got 'then'");
  EXPECT_EQ(error_of("if x is a or"), "1:13: expected a variable or '(', got end of rule");
  // Control characters are shown as '?'.
  EXPECT_EQ(error_of("if x\x01 is a then y is b"),
            "1:4: expected a variable or '(', got 'x?' (names are [A-Za-z_][A-Za-z0-9_.]*)");
}

TEST(RuleParserError, MissingIs) {
  EXPECT_EQ(error_of("if x a then y is b"), "1:6: expected 'is' after 'x', got 'a'");
  EXPECT_EQ(error_of("if x"), "1:5: expected 'is' after 'x', got end of rule");
  EXPECT_EQ(error_of("if x is a then y b"), "1:18: expected 'is' after 'y', got 'b'");
  EXPECT_EQ(error_of("if x is a\n  and y cold then z is c"),
            "2:9: expected 'is' after 'y', got 'cold'");
}

TEST(RuleParserError, MissingTerm) {
  //                   123456789012345678
  EXPECT_EQ(error_of("if temperature is then y is b"),
            "1:19: expected a term after 'is', got 'then'");
  EXPECT_EQ(error_of("if x is very then y is b"), "1:14: expected a term after 'very', got 'then'");
  EXPECT_EQ(error_of("if x is"), "1:8: expected a term after 'is', got end of rule");
  EXPECT_EQ(error_of("if x is not   "), "1:15: expected a term after 'not', got end of rule");
  EXPECT_EQ(error_of("if x is ( then"), "1:9: expected a term after 'is', got '('");
  EXPECT_EQ(error_of("if x is a then y is"), "1:20: expected a term after 'is', got end of rule");
  EXPECT_EQ(error_of("if x is a then y is with 0.5"),
            "1:21: expected a term after 'is', got 'with'");
}

TEST(RuleParserError, UnknownHedge) {
  //                   123456789012
  EXPECT_EQ(error_of("if temp is vry cold then y is b"),
            "1:12: unknown hedge 'vry' before 'cold' (hedges: not, very, somewhat, extremely, "
            "seldom)");
  EXPECT_EQ(error_of("if temp is Very cold then y is b"),
            "1:12: unknown hedge 'Very' before 'cold' (hedges: not, very, somewhat, extremely, "
            "seldom); keywords are lower case");
  EXPECT_EQ(error_of("if x is a then y is vry b"),
            "1:21: unknown hedge 'vry' before 'b' (hedges: not, very, somewhat, extremely, "
            "seldom)");
}

TEST(RuleParserError, MissingConnective) {
  EXPECT_EQ(error_of("if x is a y is b then z is c"),
            "1:11: expected 'and', 'or' or 'then', got 'y'");
  EXPECT_EQ(error_of("if x is a And y is b then z is c"),
            "1:11: expected 'and', 'or' or 'then', got 'And' (keywords are lower case: 'and')");
  EXPECT_EQ(error_of("if x is a"), "1:10: expected 'and', 'or' or 'then', got end of rule");
  EXPECT_EQ(error_of("if x is a Then y is b"),
            "1:11: expected 'and', 'or' or 'then', got 'Then' (keywords are lower case: 'then')");
}

TEST(RuleParserError, AnyRules) {
  EXPECT_EQ(error_of("if x is any a then y is b"), "1:13: 'any' takes no term, got 'a'");
  EXPECT_EQ(error_of("if x is a then y is any"), "1:21: 'any' is allowed only in antecedents");
  EXPECT_EQ(error_of("if x is a then y is very any"), "1:26: 'any' is allowed only in antecedents");
}

TEST(RuleParserError, Parentheses) {
  EXPECT_EQ(error_of("if x is a) then y is b"), "1:10: unbalanced ')'");
  //                   123456789012345678901234567890
  EXPECT_EQ(error_of("if (x is a or y is b) and z is c) then o is w"), "1:33: unbalanced ')'");
  EXPECT_EQ(error_of("if (x is a then y is b"),
            "1:12: expected 'and', 'or' or ')' (closing the '(' at 1:4), got 'then'");
  EXPECT_EQ(error_of("if ((x is a) then y is b"),
            "1:14: expected 'and', 'or' or ')' (closing the '(' at 1:4), got 'then'");
  EXPECT_EQ(error_of("if (x is a"),
            "1:11: expected 'and', 'or' or ')' (closing the '(' at 1:4), got end of rule");
  EXPECT_EQ(error_of("if x is a then (y is b)"),
            "1:16: expected an output variable after 'then', got '('");
  EXPECT_EQ(error_of("if x is a then y is b)"),
            "1:22: expected 'and', 'with' or end of rule, got ')'");
}

TEST(RuleParserError, NestingTooDeep) {
  const std::size_t depth = fuzzy::k_max_rule_depth + 1;
  const std::string text =
      "if " + std::string(depth, '(') + "x is a" + std::string(depth, ')') + " then y is b";
  // The 65th '(' is at column 3 + 65.
  EXPECT_EQ(error_of(text), "1:68: nesting deeper than 64 parentheses");
  // Hostile input: a million '(' gives the same error, no stack overflow.
  EXPECT_EQ(error_of("if " + std::string(1'000'000, '(')),
            "1:68: nesting deeper than 64 parentheses");
}

TEST(RuleParserError, TooManyPropositions) {
  // 5000 propositions: the error points at the variable of the 4097th.
  std::string text = "if x is a";
  std::size_t column = 0;
  for (std::size_t i = 2; i <= 5000; ++i) {
    text += " or ";
    if (i == 4097) column = text.size() + 1;
    text += "x is a";
  }
  EXPECT_EQ(error_of(text + " then y is b"),
            "1:" + std::to_string(column) + ": too many propositions in one rule (at most 4096)");
}

TEST(RuleParserError, Consequents) {
  EXPECT_EQ(error_of("if x is a then"),
            "1:15: expected an output variable after 'then', got end "
            "of rule");
  EXPECT_EQ(error_of("if x is a then then"),
            "1:16: expected an output variable after 'then', got 'then'");
  EXPECT_EQ(error_of("if x is a then y is b and"),
            "1:26: expected an output variable after 'and', got end of rule");
  EXPECT_EQ(error_of("if x is a then y is b or z is c"),
            "1:23: consequents are joined with 'and', got 'or'");
  EXPECT_EQ(error_of("if x is a then y is b then z is c"),
            "1:23: expected 'and', 'with' or end of rule, got 'then'");
  EXPECT_EQ(error_of("if x is a then y is b z is c"),
            "1:23: expected 'and', 'with' or end of rule, got 'z'");
}

TEST(RuleParserError, Weights) {
  const std::string head = "if x is a then y is b with ";
  const std::string column = std::to_string(head.size() + 1);
  for (const std::string w : {"1.5", "-0.1", "abc", "nan", "inf", "NaN", "0x1p-1", "1e400", "1e",
                              "1..2", "0.5.", "e5", ".", "+", "--1", "1,5", "50%"}) {
    EXPECT_EQ(error_of(head + w),
              "1:" + column + ": rule weight must be a number in [0, 1], got '" + w + "'")
        << w;
  }
  EXPECT_EQ(error_of(head),
            "1:" + column + ": expected a rule weight in [0, 1] after 'with', got end of rule");
  EXPECT_EQ(error_of(head + "(0.5)"),
            "1:" + column + ": expected a rule weight in [0, 1] after 'with', got '('");
  //                   1234567890123456789012345678901
  EXPECT_EQ(error_of("if x is a then y is b with 0.5 extra"),
            "1:32: expected end of rule after the weight, got 'extra'");
  EXPECT_EQ(error_of("if x is a then y is b with 0.5 with 0.5"),
            "1:32: expected end of rule after the weight, got 'with'");
  EXPECT_EQ(error_of("if x is a then y is b\nwith\n  2"),
            "3:3: rule weight must be a number in [0, 1], got '2'");
}

TEST(RuleParserError, PositionJustPastTheEnd) {
  EXPECT_EQ(error_of("if x is a\nthen y is"), "2:10: expected a term after 'is', got end of rule");
  EXPECT_EQ(error_of("if x is a\nthen y is\n"), "3:1: expected a term after 'is', got end of rule");
  EXPECT_EQ(error_of("if x is a then y"), "1:17: expected 'is' after 'y', got end of rule");
}

TEST(RuleParserError, LongWordsAreShortened) {
  const std::string word(100, 'q');
  EXPECT_EQ(error_of("if x is a then y is b with " + word),
            "1:28: rule weight must be a number in [0, 1], got '" + std::string(40, 'q') + "...'");
}

TEST(RuleParserError, TooManyHedges) {
  std::string text = "if x is";
  for (int i = 0; i < 255; ++i) text += " not";
  EXPECT_EQ(parse_rule(text + " a then y is b").antecedent.proposition.hedges.size(), 255u);
  const std::size_t column = text.size() + 2;  // the 256th hedge
  EXPECT_EQ(error_of(text + " very a then y is b"),
            "1:" + std::to_string(column) + ": more than 255 hedges in one proposition");
}

// Random mutations of a valid rule (tokens replaced, inserted or deleted):
// parse_rule either succeeds or throws fuzzy::Error with a "line:column: "
// prefix that lies inside the text or just past its end.
TEST(RuleParserError, RandomInputNeverCrashes) {
  const std::vector<std::string> base = {"if", "x",    "is", "a",  "and",  "(",    "y",
                                         "is", "very", "b",  ")",  "then", "z",    "is",
                                         "c",  "and",  "w",  "is", "d",    "with", "0.5"};
  const std::vector<std::string> vocabulary = {
      "if", "is", "and", "or",  "then", "with", "not", "very",  "any", "x",
      "y",  "a",  "b",   "(",   ")",    "((",   "))",  "0.5",   "2",   "\n",
      "\t", "If", "x-1", "1e9", "..",   "é",    "",    "seldom"};
  std::mt19937 rng(20240611);  // fixed seed
  const auto uniform = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  std::size_t parsed = 0;
  for (int iteration = 0; iteration < 20000; ++iteration) {
    std::vector<std::string> tokens = base;
    const std::size_t mutations = uniform(4);
    for (std::size_t m = 0; m < mutations; ++m) {
      const std::size_t at = uniform(tokens.size() + 1);
      const std::string& word = vocabulary[uniform(vocabulary.size())];
      switch (uniform(3)) {
        case 0:
          tokens.insert(tokens.begin() + static_cast<std::ptrdiff_t>(at), word);
          break;
        case 1:
          if (at < tokens.size()) tokens[at] = word;
          break;
        default:
          if (at < tokens.size()) tokens.erase(tokens.begin() + static_cast<std::ptrdiff_t>(at));
          break;
      }
    }
    std::string text;
    for (const std::string& t : tokens) text += t + " ";
    try {
      (void)parse_rule(text);
      ++parsed;
    } catch (const fuzzy::Error& e) {
      const std::string message = e.what();
      std::size_t line = 0;
      std::size_t column = 0;
      char colon = 0;
      std::istringstream in(message);
      in >> line >> colon >> column;
      ASSERT_TRUE(in && colon == ':' && line >= 1 && column >= 1) << message;
      std::size_t lines = 1;
      for (char c : text) lines += c == '\n' ? 1 : 0;
      ASSERT_LE(line, lines) << message << " in [" << text << "]";
      ASSERT_LE(column, text.size() + 1) << message;
    }
  }
  EXPECT_GT(parsed, 1000u);  // the unmutated quarter at least
}

// ------------------------------------------------- activation and tables

TEST(ActivationNames, RoundTripAndSpelling) {
  using K = fuzzy::Activation::Kind;
  const std::vector<std::pair<K, std::string>> kinds = {
      {K::general, "general"},    {K::first, "first"},   {K::last, "last"},
      {K::highest, "highest"},    {K::lowest, "lowest"}, {K::proportional, "proportional"},
      {K::threshold, "threshold"}};
  for (const auto& [kind, name] : kinds) {
    EXPECT_EQ(fuzzy::to_string(kind), name);
    EXPECT_EQ(fuzzy::activation_from_string(name), kind);
  }
  EXPECT_EQ(fuzzy::activation_from_string("General"), std::nullopt);
  EXPECT_EQ(fuzzy::activation_from_string(""), std::nullopt);

  using C = fuzzy::Activation::Comparison;
  const std::vector<std::pair<C, std::string>> comparisons = {
      {C::less, "<"},       {C::less_equal, "<="},    {C::equal, "=="},
      {C::not_equal, "!="}, {C::greater_equal, ">="}, {C::greater, ">"}};
  for (const auto& [c, name] : comparisons) {
    EXPECT_EQ(fuzzy::to_string(c), name);
    EXPECT_EQ(fuzzy::comparison_from_string(name), c);
  }
  EXPECT_EQ(fuzzy::comparison_from_string("="), std::nullopt);
  EXPECT_EQ(fuzzy::comparison_from_string("=>"), std::nullopt);
}

TEST(RuleTableToRules, RowByRowSkippingEmptyCells) {
  fuzzy::RuleTable table;
  table.rows = "d";
  table.columns = "alpha";
  table.output = "v";
  table.row_terms = {"Safe", "Danger"};
  table.column_terms = {"PL", "NL", "Z"};
  table.cells = {{"High", "", "Medium"}, {"Low", "Low", ""}};
  EXPECT_EQ(table.to_rules(), (std::vector<std::string>{
                                  "if d is Safe and alpha is PL then v is High",
                                  "if d is Safe and alpha is Z then v is Medium",
                                  "if d is Danger and alpha is PL then v is Low",
                                  "if d is Danger and alpha is NL then v is Low",
                              }));
  table.weight = 0.25;
  EXPECT_EQ(table.to_rules().front(), "if d is Safe and alpha is PL then v is High with 0.25");
  table.weight = 0.1;
  const std::vector<std::string> rules = table.to_rules();
  EXPECT_EQ(rules.back(), "if d is Danger and alpha is NL then v is Low with 0.1");
  // Every generated rule parses back, with the table's weight.
  for (const std::string& rule : rules) EXPECT_EQ(parse_rule(rule).weight, 0.1);
  // A ragged table (validate rejects it) does not read out of bounds.
  table.cells = {{"High"}};
  EXPECT_EQ(table.to_rules().size(), 1u);
}

}  // namespace
