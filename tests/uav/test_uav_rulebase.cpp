// The UAV avoidance rulebases (rules/uav_avoidance.json, rules/uav_avoidance_mamdani.json):
// their rule tables against a literal transcription of the paper's Tables 1 and 2, a few
// evaluations computed by hand from the documented parameters (docs/uav-rulebase.md), and the
// mirror symmetry alpha -> -alpha that the paper's tables have.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/json.hpp>

namespace {

constexpr double k_pi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// The paper's tables, transcribed literally: rows "In 1" = d (S, M, A, D), columns "In 2" =
// alpha (PL, PF, PH, NH, NF, NL), the abbreviations exactly as printed. (The text of the paper
// in ../shared/paper.md carries OCR artefacts: some H and O are the Cyrillic letters U+041D
// and U+041E. They are read as the Latin H and O that the column/term names make them.)
// ---------------------------------------------------------------------------------------------
constexpr std::array<const char*, 4> k_paper_rows = {"S", "M", "A", "D"};
constexpr std::array<const char*, 6> k_paper_columns = {"PL", "PF", "PH", "NH", "NF", "NL"};

// Table 1. Output Velocity Change
constexpr std::array<std::array<const char*, 6>, 4> k_table1 = {{
    {"H", "H", "M", "M", "H", "H"},  // S
    {"M", "M", "S", "S", "M", "M"},  // M
    {"S", "V", "V", "V", "V", "S"},  // A
    {"V", "V", "V", "V", "V", "V"},  // D
}};

// Table 2. Output Heading Angle Change
constexpr std::array<std::array<const char*, 6>, 4> k_table2 = {{
    {"PS", "O", "NS", "PS", "O", "NS"},    // S
    {"PS", "O", "NM", "PM", "O", "NS"},    // M
    {"O", "NS", "NL", "PL", "PS", "O"},    // A
    {"NS", "NM", "NL", "PL", "PM", "PS"},  // D
}};

// The paper's abbreviations -> the rulebase's term names.
const std::map<std::string, std::string> k_row_names = {
    {"S", "Safe"}, {"M", "Medium"}, {"A", "Alert"}, {"D", "Danger"}};
const std::map<std::string, std::string> k_speed_names = {
    {"H", "High"}, {"M", "Medium"}, {"S", "Slow"}, {"V", "VerySlow"}};
// Table 2's abbreviations are the term names themselves (O = "No Change").
const std::map<std::string, std::string> k_turn_names = {
    {"NL", "NL"}, {"NM", "NM"}, {"NS", "NS"}, {"O", "O"}, {"PS", "PS"}, {"PM", "PM"}, {"PL", "PL"}};

// The documented parameters (docs/uav-rulebase.md), written out again for the hand
// calculations below.
constexpr double k_very_slow = 15.0, k_slow = 30.0, k_medium = 45.0, k_high = 60.0;
constexpr double k_small = k_pi / 12.0, k_mid = k_pi / 6.0, k_large = k_pi / 4.0;

const char* const k_weighted_file = FUZZYNAV_RULES_DIR "/uav_avoidance.json";
const char* const k_mamdani_file = FUZZYNAV_RULES_DIR "/uav_avoidance_mamdani.json";

/// The table of `spec` whose output is `output`; fails the test when there is not exactly one.
const fuzzy::RuleTable* find_table(const fuzzy::EngineSpec& spec, const std::string& output) {
  const fuzzy::RuleTable* found = nullptr;
  int count = 0;
  for (const fuzzy::RuleBlock& block : spec.rule_blocks) {
    for (const fuzzy::RuleTable& table : block.tables) {
      if (table.output == output) {
        found = &table;
        ++count;
      }
    }
  }
  EXPECT_EQ(count, 1) << "tables for output " << output;
  return count == 1 ? found : nullptr;
}

/// Checks `table` against the transcribed `paper` table, cell for cell.
template <class Paper>
void expect_table_equals(const fuzzy::RuleTable& table, const Paper& paper,
                         const std::map<std::string, std::string>& cell_names) {
  EXPECT_EQ(table.rows, "d");
  EXPECT_EQ(table.columns, "alpha");
  EXPECT_EQ(table.weight, 1.0);
  ASSERT_EQ(table.column_terms.size(), k_paper_columns.size());
  for (std::size_t c = 0; c < k_paper_columns.size(); ++c) {
    EXPECT_EQ(table.column_terms[c], k_paper_columns[c]) << "column " << c;
  }
  ASSERT_EQ(table.row_terms.size(), k_paper_rows.size());
  ASSERT_EQ(table.cells.size(), k_paper_rows.size());
  for (std::size_t r = 0; r < k_paper_rows.size(); ++r) {
    const std::string& row_term = k_row_names.at(k_paper_rows[r]);
    const auto it = std::find(table.row_terms.begin(), table.row_terms.end(), row_term);
    ASSERT_NE(it, table.row_terms.end()) << "row " << row_term << " missing";
    const auto& cells = table.cells[static_cast<std::size_t>(it - table.row_terms.begin())];
    ASSERT_EQ(cells.size(), k_paper_columns.size()) << "row " << row_term;
    for (std::size_t c = 0; c < k_paper_columns.size(); ++c) {
      EXPECT_EQ(cells[c], cell_names.at(paper[r][c]))
          << "cell (" << k_paper_rows[r] << ", " << k_paper_columns[c] << ") of " << table.output;
    }
  }
}

class RulebaseFiles : public ::testing::TestWithParam<const char*> {};

TEST_P(RulebaseFiles, TablesAreThePapersCellForCell) {
  const fuzzy::EngineSpec spec = fuzzy::load_json(GetParam());
  ASSERT_EQ(spec.rule_blocks.size(), 1U);
  // Nothing but the two tables: the rulebase is exactly the paper's 2 x 24 rules.
  EXPECT_TRUE(spec.rule_blocks[0].rules.empty());
  EXPECT_EQ(spec.rule_blocks[0].tables.size(), 2U);
  EXPECT_EQ(spec.rule_blocks[0].conjunction, fuzzy::TNorm::minimum);
  const fuzzy::RuleTable* speed = find_table(spec, "v");
  const fuzzy::RuleTable* turn = find_table(spec, "dtheta");
  ASSERT_NE(speed, nullptr);
  ASSERT_NE(turn, nullptr);
  expect_table_equals(*speed, k_table1, k_speed_names);
  expect_table_equals(*turn, k_table2, k_turn_names);
}

TEST_P(RulebaseFiles, VariablesAndTermNames) {
  const fuzzy::EngineSpec spec = fuzzy::load_json(GetParam());
  ASSERT_EQ(spec.inputs.size(), 2U);
  ASSERT_EQ(spec.outputs.size(), 2U);
  auto names = [](const auto& variable) {
    std::vector<std::string> out;
    for (const auto& term : variable.terms) out.push_back(term.name);
    return out;
  };
  EXPECT_EQ(spec.inputs[0].name, "d");
  EXPECT_EQ(names(spec.inputs[0]), (std::vector<std::string>{"Danger", "Alert", "Medium", "Safe"}));
  EXPECT_EQ(spec.inputs[1].name, "alpha");
  EXPECT_EQ(names(spec.inputs[1]), (std::vector<std::string>{"NL", "NF", "NH", "PH", "PF", "PL"}));
  EXPECT_EQ(spec.outputs[0].name, "v");
  EXPECT_EQ(names(spec.outputs[0]),
            (std::vector<std::string>{"VerySlow", "Slow", "Medium", "High"}));
  EXPECT_EQ(spec.outputs[1].name, "dtheta");
  EXPECT_EQ(names(spec.outputs[1]),
            (std::vector<std::string>{"NL", "NM", "NS", "O", "PS", "PM", "PL"}));
}

TEST_P(RulebaseFiles, CompilesAndRoundTrips) {
  const fuzzy::EngineSpec spec = fuzzy::load_json(GetParam());
  const fuzzy::Engine engine(spec);
  EXPECT_EQ(engine.input_index("d"), 0U);
  EXPECT_EQ(engine.input_index("alpha"), 1U);
  EXPECT_EQ(engine.output_index("v"), 0U);
  EXPECT_EQ(engine.output_index("dtheta"), 1U);
  EXPECT_EQ(fuzzy::from_json(fuzzy::to_json(spec)), spec);
}

// The input terms are a partition: on [0, 300] the d terms sum to 1, and on each side of
// alpha = 0 the alpha terms sum to 1 (at 0 itself PH and NH are both 1). The anchors the paper
// names: Safe is fully true at 150 ft, Fit at +-pi/4.
TEST_P(RulebaseFiles, InputTermsPartitionTheirRanges) {
  const fuzzy::Engine engine(fuzzy::load_json(GetParam()));
  for (int i = 0; i <= 600; ++i) {
    const double d = 0.5 * i;
    double sum = 0.0;
    for (std::size_t t = 0; t < 4; ++t) sum += engine.input_membership(0, t, d);
    EXPECT_NEAR(sum, 1.0, 1e-12) << "d = " << d;
  }
  for (int i = -1000; i <= 1000; ++i) {
    if (i == 0) continue;
    const double alpha = k_pi * i / 1000.0;
    double sum = 0.0;
    for (std::size_t t = 0; t < 6; ++t) sum += engine.input_membership(1, t, alpha);
    EXPECT_NEAR(sum, 1.0, 1e-12) << "alpha = " << alpha;
  }
  EXPECT_EQ(engine.input_membership(0, 3, 150.0), 1.0);        // Safe
  EXPECT_EQ(engine.input_membership(0, 2, 150.0), 0.0);        // Medium
  EXPECT_EQ(engine.input_membership(1, 4, k_pi / 4.0), 1.0);   // PF
  EXPECT_EQ(engine.input_membership(1, 1, -k_pi / 4.0), 1.0);  // NF
  EXPECT_EQ(engine.input_membership(1, 3, 0.0), 1.0);          // PH
  EXPECT_EQ(engine.input_membership(1, 2, 0.0), 1.0);          // NH
  EXPECT_EQ(engine.input_membership(1, 2, 1e-9), 0.0);         // NH is the negative side only
  EXPECT_EQ(engine.input_membership(1, 5, k_pi / 2.0), 1.0);   // PL
  EXPECT_EQ(engine.input_membership(1, 5, k_pi), 1.0);         // PL, right behind
  EXPECT_EQ(engine.input_membership(1, 0, -k_pi), 1.0);        // NL, right behind
}

struct Expected {
  double d;
  double alpha;
  double v;
  double dtheta;
};

// Points where the Mamdani centroid equals the weighted average: one rule per output fires, or
// the fired sets are mirror images of each other about the weighted average. Values by hand:
// - (0, pi/4): only (Danger, PF): VerySlow, NM.
// - (150, -pi/4): only (Safe, NF): High, O.
// - (1000, pi): d locked to 300, only (Safe, PL): High, PS.
// - (125, 3pi/8): Medium = Safe = 1/2, PF = PL = 1/2: four rules at 1/2;
//   v = (45 + 45 + 60 + 60) / 4, dtheta = (0 + pi/12 + 0 + pi/12) / 4.
// - (0, 0): dead ahead, PH = NH = 1 with Danger: NL and PL at 1: dtheta = 0, v = VerySlow.
// - (75, -pi/2): Alert = Medium = 1/2, NL = 1: (Alert, NL) Slow, O and (Medium, NL) Medium, NS,
//   both at 1/2: v = (30 + 45) / 2, dtheta = (0 - pi/12) / 2.
const std::vector<Expected> k_exact_points = {
    {0.0, k_pi / 4.0, k_very_slow, -k_mid},
    {150.0, -k_pi / 4.0, k_high, 0.0},
    {1000.0, k_pi, k_high, k_small},
    {125.0, 3.0 * k_pi / 8.0, (2 * k_medium + 2 * k_high) / 4.0, (2 * k_small) / 4.0},
    {0.0, 0.0, k_very_slow, 0.0},
    {75.0, -k_pi / 2.0, (k_slow + k_medium) / 2.0, -k_small / 2.0},
};

TEST_P(RulebaseFiles, HandComputedPoints) {
  const fuzzy::Engine engine(fuzzy::load_json(GetParam()));
  for (const Expected& e : k_exact_points) {
    const std::vector<double> out = engine.evaluate(std::array{e.d, e.alpha});
    ASSERT_EQ(out.size(), 2U);
    EXPECT_NEAR(out[0], e.v, 1e-9) << "v at d = " << e.d << ", alpha = " << e.alpha;
    EXPECT_NEAR(out[1], e.dtheta, 1e-12) << "dtheta at d = " << e.d << ", alpha = " << e.alpha;
  }
}

// Deep in Danger with the obstacle at the Fit angle only cell (D, PF) of each table fires.
TEST_P(RulebaseFiles, OnlyTheCellsOfThePointFire) {
  const fuzzy::Engine engine(fuzzy::load_json(GetParam()));
  const fuzzy::Explanation ex = engine.explain(std::array{0.0, k_pi / 4.0});
  std::vector<std::string> fired;
  for (const auto& rule : ex.rules) {
    if (rule.strength > 0.0) {
      EXPECT_EQ(rule.strength, 1.0) << rule.text;
      EXPECT_TRUE(rule.activated) << rule.text;
      fired.push_back(rule.text);
    }
  }
  std::sort(fired.begin(), fired.end());
  EXPECT_EQ(fired, (std::vector<std::string>{
                       "if d is Danger and alpha is PF then dtheta is NM",
                       "if d is Danger and alpha is PF then v is VerySlow",
                   }));
}

// Sign convention: positive alpha = obstacle on the left; Table 2 (D, PH) = NL turns right,
// away from it, and the mirror case turns left.
TEST_P(RulebaseFiles, TurnsAwayFromAnObstacleAhead) {
  const fuzzy::Engine engine(fuzzy::load_json(GetParam()));
  for (const double d : {0.0, 20.0, 40.0, 60.0, 90.0}) {
    for (const double alpha : {0.01, 0.2, 0.5}) {
      EXPECT_LT(engine.evaluate(std::array{d, alpha})[1], 0.0) << d << ", " << alpha;
      EXPECT_GT(engine.evaluate(std::array{d, -alpha})[1], 0.0) << d << ", " << -alpha;
    }
  }
}

// No rule fires for a NaN input or a bearing outside [-pi, pi] (alpha is not locked): the
// outputs have no default, so they are NaN.
TEST_P(RulebaseFiles, NoRuleFiresGivesNaN) {
  const fuzzy::Engine engine(fuzzy::load_json(GetParam()));
  for (const auto& in : {std::array{std::nan(""), 0.3}, std::array{50.0, std::nan("")},
                         std::array{50.0, 4.0}, std::array{50.0, -4.0}}) {
    const std::vector<double> out = engine.evaluate(in);
    EXPECT_TRUE(std::isnan(out[0]));
    EXPECT_TRUE(std::isnan(out[1]));
  }
}

// The paper's tables are mirror-symmetric: Table 1 is symmetric and Table 2 antisymmetric
// under alpha -> -alpha (column PL <-> NL, PF <-> NF, PH <-> NH; P <-> N in Table 2's cells),
// in every row. With mirrored terms (checked here too) the controller is then exactly
// symmetric: v(d, -alpha) = v(d, alpha) and dtheta(d, -alpha) = -dtheta(d, alpha).
TEST(UavRulebase, PaperTablesAreMirrorSymmetric) {
  auto negate = [](std::string term) {
    if (term[0] == 'P') {
      term[0] = 'N';
    } else if (term[0] == 'N') {
      term[0] = 'P';
    }
    return term;
  };
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 6; ++c) {
      EXPECT_STREQ(k_table1[r][c], k_table1[r][5 - c]) << k_paper_rows[r] << " " << c;
      EXPECT_EQ(std::string(k_table2[r][5 - c]), negate(k_table2[r][c]))
          << k_paper_rows[r] << " " << c;
    }
  }
}

TEST_P(RulebaseFiles, TermsAreMirrored) {
  const fuzzy::EngineSpec spec = fuzzy::load_json(GetParam());
  auto expect_mirrored = [](const auto& variable) {
    const std::size_t n = variable.terms.size();
    EXPECT_EQ(variable.min, -variable.max) << variable.name;
    for (std::size_t t = 0; t < n; ++t) {
      const auto& term = variable.terms[t];
      const auto& mirror = variable.terms[n - 1 - t];
      EXPECT_EQ(term.shape, mirror.shape) << term.name;
      ASSERT_EQ(term.params.size(), mirror.params.size()) << term.name;
      const std::size_t k = term.params.size();
      for (std::size_t i = 0; i < k; ++i) {
        // constant terms hold one value; the others list their points in ascending order.
        const double reflected = -mirror.params[k - 1 - i];
        EXPECT_EQ(term.params[i], reflected) << term.name << " param " << i;
      }
    }
  };
  expect_mirrored(spec.inputs[1]);
  expect_mirrored(spec.outputs[1]);
}

TEST_P(RulebaseFiles, ControllerIsMirrorSymmetric) {
  const fuzzy::Engine engine(fuzzy::load_json(GetParam()));
  for (int i = 0; i <= 60; ++i) {
    const double d = 5.0 * i;
    for (int j = 0; j <= 100; ++j) {
      const double alpha = k_pi * j / 100.0;
      const std::vector<double> left = engine.evaluate(std::array{d, alpha});
      const std::vector<double> right = engine.evaluate(std::array{d, -alpha});
      EXPECT_NEAR(left[0], right[0], 1e-9) << d << ", " << alpha;
      EXPECT_NEAR(left[1], -right[1], 1e-12) << d << ", " << alpha;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(UavRulebase, RulebaseFiles,
                         ::testing::Values(k_weighted_file, k_mamdani_file),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           return std::string(param.index == 0 ? "weighted" : "mamdani");
                         });

// The two files differ only in their output terms and defuzzifiers: same inputs, same rules.
TEST(UavRulebase, VariantsShareInputsAndRules) {
  const fuzzy::EngineSpec weighted = fuzzy::load_json(k_weighted_file);
  const fuzzy::EngineSpec mamdani = fuzzy::load_json(k_mamdani_file);
  EXPECT_EQ(weighted.inputs, mamdani.inputs);
  EXPECT_EQ(weighted.rule_blocks[0].tables, mamdani.rule_blocks[0].tables);
  EXPECT_EQ(fuzzy::Engine(weighted).type(), "Takagi-Sugeno");
  EXPECT_EQ(fuzzy::Engine(mamdani).type(), "Mamdani");
  for (const auto& out : weighted.outputs) {
    EXPECT_EQ(out.defuzzifier, fuzzy::Defuzzifier::weighted_average) << out.name;
    EXPECT_FALSE(out.aggregation.has_value()) << out.name;
  }
  for (const auto& out : mamdani.outputs) {
    EXPECT_EQ(out.defuzzifier, fuzzy::Defuzzifier::centroid) << out.name;
    EXPECT_FALSE(out.resolution.has_value()) << out.name;  // exact
  }
}

// The singletons the weighted file uses (Eq. 9).
TEST(UavRulebase, SingletonActions) {
  const fuzzy::EngineSpec spec = fuzzy::load_json(k_weighted_file);
  const std::map<std::string, double> speeds = {
      {"VerySlow", k_very_slow}, {"Slow", k_slow}, {"Medium", k_medium}, {"High", k_high}};
  const std::map<std::string, double> turns = {{"NL", -k_large}, {"NM", -k_mid},  {"NS", -k_small},
                                               {"O", 0.0},       {"PS", k_small}, {"PM", k_mid},
                                               {"PL", k_large}};
  for (const auto& [variable, values] : {std::pair{0, speeds}, std::pair{1, turns}}) {
    for (const auto& term : spec.outputs[static_cast<std::size_t>(variable)].terms) {
      EXPECT_EQ(term.shape, fuzzy::Shape::constant) << term.name;
      ASSERT_EQ(term.params.size(), 1U);
      EXPECT_EQ(term.params[0], values.at(term.name)) << term.name;
    }
  }
}

// Danger 0.8 / Alert 0.2 (d = 10), PH 1/2 / PF 1/2 (alpha = pi/8): four rules fire,
// (D, PH) 0.5 -> NL, (D, PF) 0.5 -> NM, (A, PH) 0.2 -> NL, (A, PF) 0.2 -> NS, all VerySlow.
TEST(UavRulebase, WeightedAverageOfFourRules) {
  const fuzzy::Engine engine(fuzzy::load_json(k_weighted_file));
  const std::vector<double> out = engine.evaluate(std::array{10.0, k_pi / 8.0});
  const double expected =
      (0.5 * -k_large + 0.5 * -k_mid + 0.2 * -k_large + 0.2 * -k_small) / (0.5 + 0.5 + 0.2 + 0.2);
  EXPECT_NEAR(out[0], k_very_slow, 1e-12);
  EXPECT_NEAR(out[1], expected, 1e-12);

  // Just left of dead ahead, deep in Danger: PH = 1 - a / (pi/4), PF = a / (pi/4).
  const double a = 0.1;
  const double ph = 1.0 - a / (k_pi / 4.0);
  const double pf = a / (k_pi / 4.0);
  const std::vector<double> near = engine.evaluate(std::array{0.0, a});
  EXPECT_NEAR(near[1], (ph * -k_large + pf * -k_mid) / (ph + pf), 1e-12);
}

double triangle(double x, double a, double b, double c) {
  if (x <= a || x >= c) return 0.0;
  return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}

// The same four rules through the Mamdani file: NL clipped at 0.5 (max of 0.5 and 0.2), NM at
// 0.5, NS at 0.2, aggregated by max. Centroid by an independent midpoint integration.
TEST(UavRulebase, MamdaniCentroidOfFourRules) {
  const fuzzy::Engine engine(fuzzy::load_json(k_mamdani_file));
  const std::vector<double> out = engine.evaluate(std::array{10.0, k_pi / 8.0});
  const double lo = -k_pi / 3.0, hi = k_pi / 3.0;
  const int n = 400000;
  double area = 0.0, moment = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (hi - lo) * (i + 0.5) / n;
    const double mu = std::max({std::min(0.5, triangle(x, -k_pi / 3.0, -k_large, -k_mid)),
                                std::min(0.5, triangle(x, -k_large, -k_mid, -k_small)),
                                std::min(0.2, triangle(x, -k_mid, -k_small, 0.0))});
    area += mu;
    moment += mu * x;
  }
  EXPECT_NEAR(out[1], moment / area, 1e-7);
  EXPECT_NEAR(out[0], k_very_slow, 1e-12);  // one clipped symmetric triangle
}

}  // namespace
