// Golden values for rules/tipper.json.
//
// Every expected number below comes from tests/golden/reference.py, an
// independent Python implementation (exact rational integration of the
// clipped-and-aggregated triangles, itself checked against a 1e6-point
// brute-force integration with `--verify`), printed with 17 significant
// digits:
//
//   printf 'service,food\n3,8\n0,0\n...\n' > pts.csv
//   /usr/bin/python3 tests/golden/reference.py rules/tipper.json pts.csv --verify
//
// The point (service 3, food 8) is also worked out by hand (HandComputedPoint).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/json.hpp>

namespace {

constexpr double k_tolerance = 1e-9;  // absolute, in tip percent
const double k_nan = std::numeric_limits<double>::quiet_NaN();

class TipperGolden : public ::testing::Test {
 protected:
  TipperGolden() : engine_(fuzzy::load_json(FUZZYNAV_RULES_DIR "/tipper.json")) {}

  void SetUp() override {
    const std::optional<std::size_t> service = engine_.input_index("service");
    const std::optional<std::size_t> food = engine_.input_index("food");
    const std::optional<std::size_t> tip = engine_.output_index("tip");
    const std::optional<std::size_t> tip_tsk = engine_.output_index("tip_tsk");
    ASSERT_TRUE(service && food && tip && tip_tsk);
    ASSERT_EQ(engine_.input_count(), 2u);
    ASSERT_EQ(engine_.output_count(), 2u);
    service_ = *service;
    food_ = *food;
    tip_ = *tip;
    tip_tsk_ = *tip_tsk;
  }

  /// The inputs in the engine's order.
  std::vector<double> inputs(double service, double food) const {
    std::vector<double> x(2);
    x[service_] = service;
    x[food_] = food;
    return x;
  }

  fuzzy::Engine engine_;
  std::size_t service_ = 0, food_ = 0, tip_ = 0, tip_tsk_ = 0;
};

struct GoldenPoint {
  double service;
  double food;
  double tip;      // Mamdani, exact centroid
  double tip_tsk;  // Takagi-Sugeno, weighted average
};

// reference.py's output for these inputs (see the header comment).
constexpr GoldenPoint k_golden[] = {
    {3.0, 8.0, 13.985507246376811, 13.090036540915797},  // the hand-computed point
    {0.0, 0.0, 5.0, 5.0},                                // both shoulders at their top
    {10.0, 10.0, 20.714285714285715, 21.666666666666668},
    {5.0, 5.0, 15.0, 15.0},  // only "service is good" fires, at 1
    {2.5, 1.0, 5.0, 5.0},    // vertices: poor = 1, good = 0, rancid = 1
    {7.2, 9.1, 20.714285714285715, 21.172839506172838},
    {8.5, 2.4, 18.245033112582782, 20.384615384615383},
    {4.0, 2.0, 10.283018867924529, 9.6153846153846168},
    {6.5, 8.6, 20.802612561147448, 20.205935504019958},
    {5.5, 0.5, 12.241379310344827, 11.0},
};

TEST_F(TipperGolden, MatchesReferenceAtHandPickedPoints) {
  for (const GoldenPoint& p : k_golden) {
    SCOPED_TRACE("service=" + std::to_string(p.service) + " food=" + std::to_string(p.food));
    const std::vector<double> y = engine_.evaluate(inputs(p.service, p.food));
    ASSERT_EQ(y.size(), 2u);
    EXPECT_NEAR(y[tip_], p.tip, k_tolerance);
    EXPECT_NEAR(y[tip_tsk_], p.tip_tsk, k_tolerance);
  }
}

// service = 3, food = 8, step by step.
//
// Memberships:
//   poor      = trapezoid(0, 0, 2.5, 5) at 3  = (5 - 3) / (5 - 2.5)   = 0.8
//   good      = triangle(2.5, 5, 7.5) at 3    = (3 - 2.5) / (5 - 2.5) = 0.2
//   excellent = trapezoid(5, 7.5, 10, 10)     = 0
//   rancid    = trapezoid(0, 0, 1, 3) at 8    = 0
//   delicious = trapezoid(7, 9, 10, 10) at 8  = (8 - 7) / (9 - 7)     = 0.5
// Mamdani block (and = min, or = max):
//   R1 poor or rancid          = max(0.8, 0)                  = 0.8 -> cheap
//   R2 good                    = 0.2                               -> average
//   R3 excellent or delicious  = max(0, 0.5)                  = 0.5 -> generous
//   R4 (not poor) and (somewhat delicious), with 0.5
//                              = 0.5 * min(1 - 0.8, sqrt(0.5)) = 0.1 -> average
//   average is activated to max(0.2, 0.1) = 0.2 (maximum aggregation).
// The three tip triangles have base 10 and do not overlap, so the centroid
// is the area-weighted mean of their (symmetric) peaks. A base-10 triangle
// clipped at h is a trapezoid of area h (10 + 10 (1 - h)) / 2 = 5 h (2 - h):
//   cheap    h = 0.8: area 4.8,  peak 5
//   average  h = 0.2: area 1.8,  peak 15
//   generous h = 0.5: area 3.75, peak 25
//   tip = (4.8 * 5 + 1.8 * 15 + 3.75 * 25) / (4.8 + 1.8 + 3.75)
//       = 144.75 / 10.35 = 13.98550724637681...
// Takagi-Sugeno block (and = product, or = algebraic sum a + b - ab):
//   R1 = 0.8 + 0 - 0 = 0.8 (z 5); R2 = 0.2 (z 15); R3 = 0.5 (z 25);
//   R4 = 0.5 * 0.2 * sqrt(0.5) (z 15), each rule on its own (aggregation null):
//   tip_tsk = (0.8 * 5 + 0.2 * 15 + 0.5 * 25 + R4 * 15) / (0.8 + 0.2 + 0.5 + R4)
//           = 13.0900365409158...
TEST_F(TipperGolden, HandComputedPoint) {
  const std::vector<double> y = engine_.evaluate(inputs(3.0, 8.0));
  const double tip = (4.8 * 5 + 1.8 * 15 + 3.75 * 25) / (4.8 + 1.8 + 3.75);
  const double r4 = 0.5 * 0.2 * std::sqrt(0.5);
  const double tip_tsk = (0.8 * 5 + 0.2 * 15 + 0.5 * 25 + r4 * 15) / (0.8 + 0.2 + 0.5 + r4);
  EXPECT_NEAR(y[tip_], tip, k_tolerance);
  EXPECT_NEAR(y[tip_tsk_], tip_tsk, k_tolerance);
  EXPECT_NEAR(tip, 13.985507246376811, 1e-12);  // the hand value is the reference's
  EXPECT_NEAR(tip_tsk, 13.090036540915797, 1e-12);
}

TEST_F(TipperGolden, ExplainShowsTheHandComputedStrengths) {
  const fuzzy::Explanation e = engine_.explain(inputs(3.0, 8.0));
  ASSERT_EQ(e.memberships.size(), 2u);
  ASSERT_EQ(e.memberships[service_].size(), 3u);  // poor, good, excellent
  EXPECT_NEAR(e.memberships[service_][0], 0.8, 1e-12);
  EXPECT_NEAR(e.memberships[service_][1], 0.2, 1e-12);
  EXPECT_NEAR(e.memberships[service_][2], 0.0, 1e-12);
  ASSERT_EQ(e.memberships[food_].size(), 2u);  // rancid, delicious
  EXPECT_NEAR(e.memberships[food_][0], 0.0, 1e-12);
  EXPECT_NEAR(e.memberships[food_][1], 0.5, 1e-12);

  // Block 0 (Mamdani) then block 1 (Takagi-Sugeno), rules in file order.
  const double expected[] = {0.8, 0.2, 0.5, 0.1, 0.8, 0.2, 0.5, 0.5 * 0.2 * std::sqrt(0.5)};
  ASSERT_EQ(e.rules.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    SCOPED_TRACE("rule " + std::to_string(i) + ": " + e.rules[i].text);
    EXPECT_EQ(e.rules[i].block, i < 4 ? 0u : 1u);
    EXPECT_NEAR(e.rules[i].strength, expected[i], 1e-12);
    EXPECT_TRUE(e.rules[i].activated);
  }
  ASSERT_EQ(e.outputs.size(), 2u);
  EXPECT_NEAR(e.outputs[tip_], 13.985507246376811, k_tolerance);
}

// Below the range no term of service applies (the trapezoids are 0 outside
// [0, 10]; the inputs are not locked), and food = 5 is between rancid and
// delicious: no rule fires. tip has no default (NaN), tip_tsk defaults to 15.
TEST_F(TipperGolden, NoRuleFiresGivesTheDefaults) {
  const std::vector<double> y = engine_.evaluate(inputs(-1.0, 5.0));
  EXPECT_TRUE(std::isnan(y[tip_]));
  EXPECT_EQ(y[tip_tsk_], 15.0);

  const std::vector<double> above = engine_.evaluate(inputs(11.0, 5.0));
  EXPECT_TRUE(std::isnan(above[tip_]));
  EXPECT_EQ(above[tip_tsk_], 15.0);
}

// Every rule mentions service: a NaN service fires nothing. Food appears in
// three rules of each block but not in "if service is good": with a NaN food
// that rule alone fires (good(5) = 1), so both tips are the average 15.
TEST_F(TipperGolden, NanInput) {
  const std::vector<double> no_service = engine_.evaluate(inputs(k_nan, 5.0));
  EXPECT_TRUE(std::isnan(no_service[tip_]));
  EXPECT_EQ(no_service[tip_tsk_], 15.0);

  const std::vector<double> no_food = engine_.evaluate(inputs(5.0, k_nan));
  EXPECT_NEAR(no_food[tip_], 15.0, k_tolerance);
  EXPECT_NEAR(no_food[tip_tsk_], 15.0, k_tolerance);

  // A NaN food next to a service where "good" is partial: the average
  // triangle clipped at good(4) = 0.6 is still centred on 15.
  const std::vector<double> partial = engine_.evaluate(inputs(4.0, k_nan));
  EXPECT_NEAR(partial[tip_], 15.0, k_tolerance);
  EXPECT_NEAR(partial[tip_tsk_], 15.0, k_tolerance);

  const std::vector<double> both = engine_.evaluate(inputs(k_nan, k_nan));
  EXPECT_TRUE(std::isnan(both[tip_]));
  EXPECT_EQ(both[tip_tsk_], 15.0);
}

}  // namespace
