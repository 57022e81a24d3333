// The replay page (uav::replay_html): the embedded data against hand calculations, the
// decimation, the rule-table cells, escaping and errors; and what the simulation records for
// it (Sample::rule_d, rule_alpha, heading_change).
#include <uav/report.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/json.hpp>
#include <uav/error.hpp>
#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

namespace {

using uav::Mode;
using uav::Vec2;

constexpr double k_pi = std::numbers::pi;
constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
const std::filesystem::path k_rules =
    std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "rules" / "uav_avoidance.json";

// A line path, a static circle and a square moving north; 10 s at 0.02 s: track until 4 s,
// avoid until 6 s, then rejoin.
uav::ScenarioSpec spec() {
  uav::ScenarioSpec s;
  s.name = "replay-test";
  s.model = uav::VehicleModel::unicycle;
  s.path.kind = uav::PathKind::line;
  s.path.points = {Vec2(0, 0), Vec2(600, 0)};
  s.path.speed = 60.0;
  s.step = 0.02;
  s.rulebase = k_rules.string();
  uav::ObstacleSpec circle;
  circle.shape = uav::CircleShape{30.0};
  circle.position = {300.0, 40.0};
  uav::ObstacleSpec square;
  square.shape = uav::PolygonShape{{Vec2(-10, -10), Vec2(10, -10), Vec2(10, 10), Vec2(-10, 10)}};
  square.position = {450.0, -100.0};
  square.motion = uav::ConstantVelocityMotion{Vec2(0.0, 10.0)};
  s.obstacles = {circle, square};
  return s;
}

constexpr std::size_t k_samples = 501;  // 0 .. 10 s

Mode mode_at(std::size_t k) {
  if (k < 200) return Mode::track;
  if (k < 300) return Mode::avoid;
  return Mode::rejoin;
}

// In avoid mode the rules see d = 75 ft, alpha = 0.3 rad.
uav::Result result() {
  uav::Result r;
  r.name = "replay-test";
  r.obstacle_poses.resize(2);
  for (std::size_t k = 0; k < k_samples; ++k) {
    uav::Sample s;
    s.t = 0.02 * static_cast<double>(k);
    s.position = {60.0 * s.t, 0.0};
    s.course = 0.0;
    s.speed = 60.0;
    s.mode = mode_at(k);
    s.nearest = 50.0;
    if (s.mode == Mode::avoid) {
      s.rule_d = 75.0;
      s.rule_alpha = 0.3;
      s.heading_change = -0.25;
    }
    r.samples.push_back(s);
    r.obstacle_poses[0].push_back({Vec2(300.0, 40.0), 0.0});
    r.obstacle_poses[1].push_back({Vec2(450.0, -100.0 + 10.0 * s.t), 0.0});
  }
  return r;
}

uav::Path path() { return uav::Path::line({0, 0}, {600, 0}, 60.0); }

// The JSON inside <script type="application/json" id="replay-data">.
nlohmann::json data_of(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t b = html.find(open);
  EXPECT_NE(b, std::string::npos);
  const std::size_t e = html.find("</script>", b);
  return nlohmann::json::parse(html.substr(b + open.size(), e - b - open.size()));
}

// The <td id="cell-T-R-C" ...> element.
std::string cell(const std::string& html, int table, int row, int column) {
  const std::string key = "<td id=\"cell-" + std::to_string(table) + "-" + std::to_string(row) +
                          "-" + std::to_string(column) + "\"";
  const std::size_t b = html.find(key);
  if (b == std::string::npos) return "";
  return html.substr(b, html.find("</td>", b) - b);
}

std::size_t rule_of(const std::string& td) {
  const std::string key = "data-rule=\"";
  const std::size_t b = td.find(key) + key.size();
  return std::stoul(td.substr(b, td.find('"', b) - b));
}

// Hand calculation at d = 75 ft, alpha = 0.3 rad (rules/uav_avoidance.json): d is Medium 0.5
// and Alert 0.5; alpha is PH 1 - 0.3/(pi/4) and PF 0.3/(pi/4); "and" is the minimum.
const double k_pf = 0.3 / (k_pi / 4.0);
const double k_ph = 1.0 - k_pf;

TEST(ReplayPage, FramesAreDecimatedAsDocumented) {
  const fuzzy::Engine engine(fuzzy::load_json(k_rules));
  const nlohmann::json d = data_of(uav::replay_html(spec(), path(), result(), &engine));
  const nlohmann::json& f = d["frames"];
  // Track 0-3.9 s every 0.1 s (40), avoid 4-5.96 s every 0.04 s (50), rejoin 6-9.9 s every
  // 0.1 s (40), and the last sample at 10 s.
  ASSERT_EQ(f["t"].size(), 131u);
  EXPECT_EQ(d["samples"], k_samples);
  EXPECT_DOUBLE_EQ(f["t"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(f["t"][1].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(f["t"][40].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(f["t"][41].get<double>(), 4.04);
  EXPECT_DOUBLE_EQ(f["t"][90].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(f["t"][130].get<double>(), 10.0);
  EXPECT_EQ(f["mode"][39], 0);
  EXPECT_EQ(f["mode"][40], 1);
  EXPECT_EQ(f["mode"][90], 2);
  for (const char* column :
       {"x", "y", "course", "speed", "mode", "nearest", "d", "alpha", "turn", "out", "fired"}) {
    EXPECT_EQ(f[column].size(), 131u) << column;
  }
  EXPECT_DOUBLE_EQ(f["x"][40].get<double>(), 240.0);
  // The static circle has no per-frame poses; the moving square has one per frame.
  EXPECT_FALSE(d["obstacles"][0].contains("poses"));
  ASSERT_EQ(d["obstacles"][1]["poses"].size(), 131u);
  EXPECT_DOUBLE_EQ(d["obstacles"][1]["poses"][40][1].get<double>(), -60.0);
  // Every sample when the intervals are 0.
  uav::ReplayOptions all;
  all.frame_interval = 0.0;
  all.avoid_frame_interval = 0.0;
  EXPECT_EQ(data_of(uav::replay_html(spec(), path(), result(), &engine, all))["frames"]["t"].size(),
            k_samples);
}

TEST(ReplayPage, CellsCarryTheFiringStrengthOfTheirRule) {
  const fuzzy::Engine engine(fuzzy::load_json(k_rules));
  const std::string html = uav::replay_html(spec(), path(), result(), &engine);
  const nlohmann::json d = data_of(html);
  ASSERT_EQ(d["tables"].size(), 2u);
  EXPECT_EQ(d["tables"][0]["output"], "v");
  EXPECT_EQ(d["tables"][1]["output"], "dtheta");
  // Rows Safe, Medium, Alert, Danger; columns PL, PF, PH, NH, NF, NL (the paper's order).
  EXPECT_EQ(d["rules"][rule_of(cell(html, 0, 1, 1))],
            "if d is Medium and alpha is PF then v is Medium");
  EXPECT_EQ(d["rules"][rule_of(cell(html, 0, 2, 2))],
            "if d is Alert and alpha is PH then v is VerySlow");
  EXPECT_EQ(d["rules"][rule_of(cell(html, 1, 2, 2))],
            "if d is Alert and alpha is PH then dtheta is NL");
  EXPECT_EQ(d["rules"][rule_of(cell(html, 1, 3, 5))],
            "if d is Danger and alpha is NL then dtheta is PS");
  EXPECT_NE(cell(html, 1, 3, 5).find(">PS<"), std::string::npos);
  ASSERT_EQ(d["rules"].size(), 48u);

  // The expected strength of every rule at an avoid frame, from the hand calculation.
  std::vector<double> expected(48, 0.0);
  for (int table = 0; table < 2; ++table) {
    expected[rule_of(cell(html, table, 1, 1))] = std::min(0.5, k_pf);
    expected[rule_of(cell(html, table, 1, 2))] = std::min(0.5, k_ph);
    expected[rule_of(cell(html, table, 2, 1))] = std::min(0.5, k_pf);
    expected[rule_of(cell(html, table, 2, 2))] = std::min(0.5, k_ph);
  }
  const nlohmann::json& fired = d["frames"]["fired"][60];  // t = 4.8 s, avoid
  EXPECT_EQ(fired.size(), 8u);
  std::vector<double> got(48, 0.0);
  for (const nlohmann::json& rs : fired) got.at(rs[0].get<std::size_t>()) = rs[1].get<double>();
  for (std::size_t r = 0; r < 48; ++r) EXPECT_NEAR(got[r], expected[r], 1e-4) << d["rules"][r];
  EXPECT_DOUBLE_EQ(d["frames"]["d"][60].get<double>(), 75.0);
  EXPECT_DOUBLE_EQ(d["frames"]["alpha"][60].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(d["frames"]["turn"][60].get<double>(), -0.25);
  // Eq. 9 over the four fired cells: v from Medium 45, Slow 30, VerySlow 15, VerySlow 15;
  // dtheta from O 0, NM -pi/6, NS -pi/12, NL -pi/4.
  const double w = 2.0 * (k_pf + 0.5);
  const double v = (k_pf * 45.0 + 0.5 * 30.0 + k_pf * 15.0 + 0.5 * 15.0) / w;
  const double dtheta =
      (k_pf * 0.0 + 0.5 * (-k_pi / 6.0) + k_pf * (-k_pi / 12.0) + 0.5 * (-k_pi / 4.0)) / w;
  ASSERT_EQ(d["outputs"], nlohmann::json({"v", "dtheta"}));
  EXPECT_EQ(d["units"], nlohmann::json({" ft/s", " rad"}));
  EXPECT_NEAR(d["frames"]["out"][60][0].get<double>(), v, 1e-4);
  EXPECT_NEAR(d["frames"]["out"][60][1].get<double>(), dtheta, 1e-4);
  // Track and rejoin frames: the rules did not act.
  EXPECT_TRUE(d["frames"]["fired"][10].empty());
  EXPECT_TRUE(d["frames"]["d"][10].is_null());
  EXPECT_TRUE(d["frames"]["out"][100].is_null());
  EXPECT_TRUE(d["frames"]["turn"][100].is_null());
}

TEST(ReplayPage, SelfContainedAndEscaped) {
  uav::ScenarioSpec s = spec();
  s.name = "a</script><b>&";
  s.description = "x < y";
  uav::Result r = result();
  const std::string html = uav::replay_html(s, path(), r);  // the rules from s.rulebase
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_EQ(html.find("<!--"), std::string::npos);
  EXPECT_NE(html.find("a&lt;/script&gt;&lt;b&gt;&amp;"), std::string::npos);
  EXPECT_EQ(data_of(html)["name"], s.name);
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("id=\"slider\""), std::string::npos);
  EXPECT_NE(html.find("id=\"play\""), std::string::npos);
  // The rules loaded from the spec give the same page as the engine passed in.
  const fuzzy::Engine engine(fuzzy::load_json(k_rules));
  EXPECT_EQ(html, uav::replay_html(s, path(), r, &engine));
  // Each obstacle drawn once, at its first pose; the mover's start pose also hollow.
  EXPECT_NE(html.find("id=\"obstacle-0\""), std::string::npos);
  EXPECT_NE(html.find("id=\"obstacle-1\" class=\"obstacle moving\""), std::string::npos);
  EXPECT_NE(html.find("class=\"start-pose\""), std::string::npos);
}

TEST(ReplayPage, WithoutRulesOrSamples) {
  uav::ScenarioSpec s = spec();
  s.avoider_kind = uav::AvoiderKind::potential_field;
  const std::string html = uav::replay_html(s, path(), result());
  EXPECT_TRUE(data_of(html)["tables"].empty());
  EXPECT_NE(html.find("This run's avoider has no rules."), std::string::npos);
  EXPECT_EQ(html.find("data-rule="), std::string::npos);

  const std::string empty = uav::replay_html(spec(), path(), uav::Result{});
  EXPECT_TRUE(data_of(empty)["frames"]["t"].empty());
  EXPECT_NE(empty.find("This run has no samples."), std::string::npos);
}

TEST(ReplayPage, BadOptionsAndMissingRulebaseAreLocatedErrors) {
  const fuzzy::Engine engine(fuzzy::load_json(k_rules));
  uav::ReplayOptions o;
  o.frame_interval = -1.0;
  try {
    (void)uav::replay_html(spec(), path(), result(), &engine, o);
    ADD_FAILURE() << "no error";
  } catch (const uav::Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame_interval must be finite and >= 0 s, got -1"),
              std::string::npos)
        << e.what();
  }
  o = {};
  o.avoid_frame_interval = k_nan;
  EXPECT_THROW((void)uav::replay_html(spec(), path(), result(), &engine, o), uav::Error);
  o = {};
  o.width = 50;
  try {
    (void)uav::replay_html(spec(), path(), result(), &engine, o);
    ADD_FAILURE() << "no error";
  } catch (const uav::Error& e) {
    EXPECT_NE(std::string(e.what()).find("width must be in [200, 4000] px, got 50"),
              std::string::npos)
        << e.what();
  }
  uav::ScenarioSpec s = spec();
  s.rulebase = (std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "no-such-rulebase.json").string();
  try {
    (void)uav::replay_html(s, path(), result());
    ADD_FAILURE() << "no error";
  } catch (const fuzzy::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-rulebase.json"), std::string::npos) << e.what();
  }
}

// What the simulation records for the replay, on Figure 9(a) (one circle, r = 50 ft, at
// (1000, 0), no sensor noise): in avoid mode d is the distance to the circle, and alpha the
// bearing off the course of one of the two edges of its silhouette (both in the field of
// view), unless it is clamped just off the nose; NaN in the other modes.
TEST(ReplayPage, SimulationRecordsTheRulesInputs) {
  const uav::ScenarioSpec s = uav::load_scenario(std::filesystem::path(FUZZYNAV_SOURCE_DIR) /
                                                 "uav" / "scenarios" / "fig9a.json");
  uav::Simulation sim(s);
  const uav::Result r = sim.run();
  const Vec2 centre(1000.0, 0.0);
  const double radius = 50.0;
  std::size_t avoiding = 0, tangent_checked = 0;
  for (const uav::Sample& x : r.samples) {
    if (x.mode != Mode::avoid) {
      EXPECT_TRUE(std::isnan(x.rule_d) && std::isnan(x.rule_alpha) && std::isnan(x.heading_change))
          << "t = " << x.t;
      continue;
    }
    ++avoiding;
    ASSERT_TRUE(std::isfinite(x.heading_change)) << "t = " << x.t;
    if (x.detections == 0) continue;  // holding the course, nothing in view
    const Vec2 to = centre - x.position;
    const double dist = to.norm();
    EXPECT_NEAR(x.rule_d, dist - radius, 1e-6) << "t = " << x.t;
    // The silhouette's edges: the tangent points, or where the range circle cuts the obstacle
    // when they are out of range (law of cosines in the triangle UAV, centre, edge point).
    const double range = s.sensor.range;
    const double bearing = std::atan2(to.y(), to.x()) - x.course;
    const double tangent_length = std::sqrt(dist * dist - radius * radius);
    const double half =
        tangent_length <= range
            ? std::asin(radius / dist)
            : std::acos((range * range + dist * dist - radius * radius) / (2.0 * range * dist));
    const double left = uav::wrap_angle(bearing + half);
    const double right = uav::wrap_angle(bearing - half);
    if (dist - radius < range && std::abs(left) < k_pi / 2 && std::abs(right) < k_pi / 2 &&
        std::abs(x.rule_alpha) > 1e-6) {
      ++tangent_checked;
      EXPECT_LT(std::min(std::abs(x.rule_alpha - left), std::abs(x.rule_alpha - right)), 1e-6)
          << "t = " << x.t << ": alpha " << x.rule_alpha << ", tangents " << left << ", " << right;
    }
  }
  EXPECT_GT(avoiding, 20u);
  EXPECT_GT(tangent_checked, 10u);
}

}  // namespace
