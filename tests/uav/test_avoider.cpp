// The avoider: the paper's controller evaluated per obstacle (values computed by hand from the
// membership functions documented in docs/uav-rulebase.md), the combination of several
// obstacles, the head-on tie-break and side memory, the obstacle-frame bearing of moving
// obstacles, and the validation of its settings.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fuzzy/json.hpp>
#include <uav/avoider.hpp>

namespace {

constexpr double k_pi = std::numbers::pi;
const std::string k_rules = std::string(FUZZYNAV_RULES_DIR) + "/uav_avoidance.json";

uav::Avoider make(const uav::AvoiderParams& p = {}) { return uav::Avoider::load(k_rules, p); }

uav::Detection seen(std::size_t obstacle, double d, double alpha) {
  uav::Detection det;
  det.obstacle = obstacle;
  det.d = d;
  det.alpha = alpha;
  return det;
}

// Eq. 9 by hand: sum(phi_i rho_i) / sum(phi_i).
double eq9(const std::vector<std::pair<double, double>>& fired) {
  double num = 0.0, den = 0.0;
  for (const auto& [phi, rho] : fired) {
    num += phi * rho;
    den += phi;
  }
  return num / den;
}

TEST(Avoider, SingleReadingByHand) {
  const uav::Avoider a = make();
  // d = 10: Danger 0.8, Alert 0.2. alpha = pi/8: PH 0.5, PF 0.5 (min conjunction).
  // Table 2: (D,PH) NL, (D,PF) NM, (A,PH) NL, (A,PF) NS. Table 1: all VerySlow.
  const auto r = a.command(10.0, k_pi / 8.0);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.speed, 15.0, 1e-12);
  const double expected =
      eq9({{0.5, -k_pi / 4}, {0.5, -k_pi / 6}, {0.2, -k_pi / 4}, {0.2, -k_pi / 12}});
  EXPECT_NEAR(r.heading_change, expected, 1e-12);
}

TEST(Avoider, FarObstacleAtTheFitAngleHoldsTheHeadingAtHighSpeed) {
  const uav::Avoider a = make();
  const auto r = a.command(200.0, -k_pi / 4.0);  // Safe x NF only: High, O
  EXPECT_NEAR(r.speed, 60.0, 1e-12);
  EXPECT_NEAR(r.heading_change, 0.0, 1e-12);
}

TEST(Avoider, CommandWrapsTheBearing) {
  const uav::Avoider a = make();
  const auto wrapped = a.command(75.0, 0.3);
  const auto unwrapped = a.command(75.0, 0.3 + 2.0 * k_pi);
  EXPECT_DOUBLE_EQ(wrapped.heading_change, unwrapped.heading_change);
  EXPECT_DOUBLE_EQ(wrapped.speed, unwrapped.speed);
}

TEST(Avoider, NoDetectionsIsNotADecision) {
  uav::Avoider a = make();
  EXPECT_FALSE(a.decide({}, uav::Vec2(60, 0), 0.0).valid);
}

TEST(Avoider, SeveralObstaclesSlowestSpeedAndInverseSquareWeights) {
  uav::Avoider a = make();
  const std::vector<uav::Detection> dets = {seen(0, 20.0, 0.6), seen(1, 120.0, -0.3)};
  const auto one = a.command(20.0, 0.6);
  const auto two = a.command(120.0, -0.3);
  const auto r = a.decide(dets, uav::Vec2(60, 0), 0.0);
  ASSERT_TRUE(r.valid);
  EXPECT_DOUBLE_EQ(r.speed, std::min(one.speed, two.speed));
  const double w1 = 1.0 / (20.0 * 20.0), w2 = 1.0 / (120.0 * 120.0);
  EXPECT_NEAR(r.heading_change, (w1 * one.heading_change + w2 * two.heading_change) / (w1 + w2),
              1e-15);
  EXPECT_EQ(r.dominant, 0u);
}

TEST(Avoider, HeadOnTurnsRightAndKeepsItsSideInsideTheBand) {
  uav::Avoider a = make();
  const uav::Vec2 v(60, 0);
  const uav::Detection ahead = seen(3, 60.0, 0.0);
  const auto first = a.decide(std::vector{ahead}, v, 0.0);
  EXPECT_LT(first.heading_change, -0.5);  // (Alert/Medium, PH): NL/NM, to the right
  // The bearing flips sign inside the band: the chosen side (right) is kept.
  const auto flipped = a.decide(std::vector{seen(3, 60.0, -0.05)}, v, 0.0);
  EXPECT_LT(flipped.heading_change, -0.5);
  // Outside the band the true side wins and becomes the new memory.
  const auto outside = a.decide(std::vector{seen(3, 60.0, -0.2)}, v, 0.0);
  EXPECT_GT(outside.heading_change, 0.3);
  const auto back = a.decide(std::vector{seen(3, 60.0, 0.05)}, v, 0.0);
  EXPECT_GT(back.heading_change, 0.3);  // now the left-turn side is remembered
  a.reset();
  const auto fresh = a.decide(std::vector{seen(3, 60.0, 0.05)}, v, 0.0);
  EXPECT_LT(fresh.heading_change, -0.5);
}

TEST(Avoider, BearingOfAMovingObstacleIsTakenInItsFrame) {
  // UAV flying east at 60 ft/s; an obstacle straight ahead-left (alpha = pi/4) moving south at
  // 60 ft/s. Relative velocity w = (60, 0) - (0, -60) = (60, 60): direction pi/4, so the
  // obstacle is dead ahead in its own frame: bearing 0.
  uav::Detection det = seen(0, 100.0, k_pi / 4.0);
  det.velocity = uav::Vec2(0.0, -60.0);
  EXPECT_NEAR(uav::Avoider::relative_bearing(det, uav::Vec2(60, 0), 0.0), 0.0, 1e-12);
  // Moving north instead: w = (60, -60), direction -pi/4, bearing pi/2.
  det.velocity = uav::Vec2(0.0, 60.0);
  EXPECT_NEAR(uav::Avoider::relative_bearing(det, uav::Vec2(60, 0), 0.0), k_pi / 2.0, 1e-12);
  // A hovering UAV (zero velocity) facing east: w = -v_obstacle = (0, -60), direction -pi/2;
  // the line of sight is at 0 + pi/4, so the bearing is 3 pi/4.
  EXPECT_NEAR(uav::Avoider::relative_bearing(det, uav::Vec2::Zero(), 0.0), 3.0 * k_pi / 4.0, 1e-12);
  // The first case turned by +pi/2: the UAV flies north (heading pi/2), the obstacle moves
  // west, seen at alpha = -pi/4 (line of sight pi/4). w = (0, 60) - (-60, 0) = (60, 60): dead
  // ahead in its frame again.
  uav::Detection turned = seen(0, 100.0, -k_pi / 4.0);
  turned.velocity = uav::Vec2(-60.0, 0.0);
  EXPECT_NEAR(uav::Avoider::relative_bearing(turned, uav::Vec2(0, 60), k_pi / 2.0), 0.0, 1e-12);
  det.velocity = uav::Vec2(0.0, 60.0);
  // Static: the bearing is the sensor's.
  det.velocity = uav::Vec2::Zero();
  EXPECT_DOUBLE_EQ(uav::Avoider::relative_bearing(det, uav::Vec2(60, 0), 0.0), k_pi / 4.0);
}

TEST(Avoider, ClosingObstaclesKeepTheEscapeSpeed) {
  uav::Avoider a = make();
  // Dead ahead at 30 ft, coming west toward the UAV (flying east): closing.
  uav::Detection det = seen(0, 30.0, 0.2);
  det.velocity = uav::Vec2(-40.0, 0.0);
  EXPECT_TRUE(uav::Avoider::closing(det, 0.0));
  EXPECT_DOUBLE_EQ(a.decide(std::vector{det}, uav::Vec2(60, 0), 0.0).speed, 60.0);
  // Going away (east, slower than the UAV): not closing, Table 1's VerySlow applies.
  det.velocity = uav::Vec2(20.0, 0.0);
  EXPECT_FALSE(uav::Avoider::closing(det, 0.0));
  EXPECT_NEAR(a.decide(std::vector{det}, uav::Vec2(60, 0), 0.0).speed, 15.0, 1e-12);
  // escape_speed = 0 turns the rule off.
  uav::AvoiderParams p;
  p.escape_speed = 0.0;
  uav::Avoider plain = make(p);
  det.velocity = uav::Vec2(-40.0, 0.0);
  EXPECT_NEAR(plain.decide(std::vector{det}, uav::Vec2(60, 0), 0.0).speed, 15.0, 1e-12);
}

TEST(Avoider, ParamsValidationNamesTheField) {
  auto message = [](uav::AvoiderParams p) {
    try {
      p.validate("/avoider");
    } catch (const uav::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  uav::AvoiderParams p;
  p.engage_distance = -1;
  EXPECT_EQ(message(p), "/avoider/engage_distance: must be finite and > 0, got -1");
  p = {};
  p.release_distance = 100;  // < engage_distance 150
  EXPECT_EQ(message(p),
            "/avoider/release_distance: must be finite and >= engage_distance, got 100");
  p = {};
  p.head_on_band = 1.0;
  EXPECT_EQ(message(p), "/avoider/head_on_band: must be in [0, pi/4], got 1");
  p = {};
  p.weight_floor = 0;
  EXPECT_EQ(message(p), "/avoider/weight_floor: must be finite and > 0, got 0");
  p = {};
  p.release_time = std::nan("");
  EXPECT_EQ(message(p), "/avoider/release_time: must be finite and >= 0, got nan");
}

TEST(Avoider, AimNames) {
  using Aim = uav::AvoiderParams::Aim;
  EXPECT_EQ(uav::to_string(Aim::nearest), "nearest");
  EXPECT_EQ(uav::to_string(Aim::silhouette), "silhouette");
  EXPECT_EQ(uav::aim_from_string("nearest"), Aim::nearest);
  EXPECT_EQ(uav::aim_from_string("silhouette"), Aim::silhouette);
  EXPECT_EQ(uav::aim_from_string("Nearest"), std::nullopt);
  EXPECT_EQ(uav::parse_aim("silhouette"), Aim::silhouette);
  try {
    (void)uav::parse_aim("edge", "/avoider/aim");
    ADD_FAILURE() << "no error";
  } catch (const uav::Error& e) {
    EXPECT_STREQ(e.what(), "/avoider/aim: unknown aim 'edge' (aims: nearest, silhouette)");
  }
}

TEST(Avoider, RulebaseWithoutTheVariablesIsRejected) {
  const auto tipper = std::make_shared<const fuzzy::Engine>(
      fuzzy::load_json(std::string(FUZZYNAV_RULES_DIR) + "/tipper.json"));
  try {
    uav::Avoider a(tipper);
    FAIL() << "accepted tipper.json";
  } catch (const uav::Error& e) {
    EXPECT_NE(std::string(e.what()).find("input variable 'd'"), std::string::npos) << e.what();
  }
}

TEST(Avoider, MamdaniRulebaseWorksToo) {
  const uav::Avoider a =
      uav::Avoider::load(std::string(FUZZYNAV_RULES_DIR) + "/uav_avoidance_mamdani.json");
  const auto r = a.command(200.0, -k_pi / 4.0);  // one cell fires: the triangles' peaks
  EXPECT_NEAR(r.speed, 60.0, 1e-9);
  EXPECT_NEAR(r.heading_change, 0.0, 1e-9);
}

}  // namespace
