// The scenario loader: a shipped file read field by field, the JSON round trip, and bad files
// rejected with the source name, the JSON pointer and the value.

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <variant>

#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

namespace {

const std::filesystem::path k_scenarios =
    std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "uav" / "scenarios";

// A small valid scenario; the cases below break one thing each.
const std::string k_valid = R"({
  "name": "t",
  "vehicle": {"model": "unicycle"},
  "path": {"kind": "line", "points": [[0, 0], [500, 0]], "speed": 60},
  "rulebase": "uav_avoidance.json",
  "obstacles": [{"shape": {"radius": 20}, "position": [250, 0]}],
  "duration": 20
})";

std::string error_of(const std::string& text) {
  try {
    (void)uav::scenario_from_json(text, FUZZYNAV_RULES_DIR, "t.json");
  } catch (const uav::Error& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(Scenario, ReadsAShippedFile) {
  const uav::ScenarioSpec s = uav::load_scenario(k_scenarios / "fig9c.json");
  EXPECT_EQ(s.name, "fig9c");
  EXPECT_EQ(s.model, uav::VehicleModel::paper);
  EXPECT_EQ(s.path.kind, uav::PathKind::line);
  ASSERT_EQ(s.path.points.size(), 2u);
  EXPECT_EQ(s.path.points[1], uav::Vec2(2000, 0));
  EXPECT_DOUBLE_EQ(s.path.speed, 60.0);
  // No "start": the path's start, heading and speed.
  EXPECT_EQ(s.start_position, uav::Vec2(0, 0));
  EXPECT_DOUBLE_EQ(s.start_heading, 0.0);
  EXPECT_DOUBLE_EQ(s.start_speed, 60.0);
  ASSERT_EQ(s.obstacles.size(), 1u);
  const auto& poly = std::get<uav::PolygonShape>(s.obstacles[0].shape);
  EXPECT_EQ(poly.vertices.size(), 8u);
  EXPECT_TRUE(std::holds_alternative<uav::StaticMotion>(s.obstacles[0].motion));
  EXPECT_DOUBLE_EQ(s.sensor.range, 150.0);
  EXPECT_DOUBLE_EQ(s.sensor.field_of_view, std::numbers::pi);
  EXPECT_DOUBLE_EQ(s.step, 0.02);
  EXPECT_DOUBLE_EQ(s.safety_radius, 10.0);
  EXPECT_EQ(s.seed, 1u);
  // The rulebase is resolved against the scenario's directory.
  EXPECT_TRUE(std::filesystem::exists(s.rulebase)) << s.rulebase;
}

TEST(Scenario, EveryShippedFileRoundTrips) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(k_scenarios)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const uav::ScenarioSpec s = uav::load_scenario(entry.path());
    const std::string once = uav::scenario_to_json(s);
    const uav::ScenarioSpec back = uav::scenario_from_json(once);  // rulebase already resolved
    EXPECT_EQ(once, uav::scenario_to_json(back)) << entry.path();
    // Field by field against the file as loaded (a field both sides dropped would pass above).
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.description, s.description);
    EXPECT_EQ(back.model, s.model);
    EXPECT_EQ(back.start_position, s.start_position);
    EXPECT_EQ(back.start_heading, s.start_heading);
    EXPECT_EQ(back.start_speed, s.start_speed);
    EXPECT_EQ(back.path.kind, s.path.kind);
    EXPECT_EQ(back.path.points, s.path.points);
    EXPECT_EQ(back.path.speed, s.path.speed);
    EXPECT_EQ(back.sensor.range, s.sensor.range);
    EXPECT_EQ(back.sensor.field_of_view, s.sensor.field_of_view);
    EXPECT_EQ(back.avoider.engage_distance, s.avoider.engage_distance);
    EXPECT_EQ(back.avoider.escape_speed, s.avoider.escape_speed);
    EXPECT_EQ(back.rulebase, s.rulebase);
    EXPECT_EQ(back.duration, s.duration);
    EXPECT_EQ(back.step, s.step);
    EXPECT_EQ(back.safety_radius, s.safety_radius);
    EXPECT_EQ(back.seed, s.seed);
    ASSERT_EQ(back.obstacles.size(), s.obstacles.size());
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_EQ(back.obstacles[i].position, s.obstacles[i].position);
      EXPECT_EQ(back.obstacles[i].heading, s.obstacles[i].heading);
      EXPECT_EQ(back.obstacles[i].shape.index(), s.obstacles[i].shape.index());
      EXPECT_EQ(back.obstacles[i].motion.index(), s.obstacles[i].motion.index());
    }
  }
  EXPECT_GE(files, 8);
}

TEST(Scenario, AllMotionsAndPathKindsRead) {
  const std::string text = R"({
    "path": {"kind": "arc", "centre": [0, 100], "radius": 100, "start_angle": -1.5707963267948966,
             "sweep": 3.0, "speed": 50},
    "start": {"position": [1, 2], "heading": 0.5, "speed": 40},
    "tracker": {"kp": 0.5, "kd": 1.5, "look_ahead": 12},
    "avoider": {"engage_distance": 120, "release_distance": 130, "escape_speed": 0},
    "rulebase": "/abs/rules.json",
    "obstacles": [
      {"shape": {"radius": 5}, "position": [500, 500], "motion": {"type": "constant-velocity", "velocity": [1, 2]}},
      {"shape": {"radius": 5}, "position": [500, 500], "motion": {"type": "waypoints", "waypoints": [[1, 1]], "speed": 3, "loop": true}},
      {"shape": {"radius": 5}, "position": [500, 500], "motion": {"type": "pure-pursuit", "speed": 3, "max_turn_rate": 0.5}},
      {"shape": {"radius": 5}, "position": [500, 500], "motion": {"type": "proportional-navigation", "speed": 3, "max_turn_rate": 0.5, "navigation_constant": 4}}
    ],
    "duration": 10, "seed": 7
  })";
  const uav::ScenarioSpec s = uav::scenario_from_json(text, "/base");
  EXPECT_EQ(s.path.kind, uav::PathKind::arc);
  EXPECT_DOUBLE_EQ(s.path.sweep, 3.0);
  EXPECT_EQ(s.start_position, uav::Vec2(1, 2));
  EXPECT_DOUBLE_EQ(s.tracker.gains.kd, 1.5);
  EXPECT_DOUBLE_EQ(s.tracker.look_ahead, 12.0);
  EXPECT_DOUBLE_EQ(s.avoider.release_distance, 130.0);
  EXPECT_DOUBLE_EQ(s.avoider.escape_speed, 0.0);
  EXPECT_EQ(s.rulebase, "/abs/rules.json");  // absolute: not resolved against base_dir
  EXPECT_EQ(std::get<uav::ConstantVelocityMotion>(s.obstacles[0].motion).velocity, uav::Vec2(1, 2));
  EXPECT_TRUE(std::get<uav::WaypointMotion>(s.obstacles[1].motion).loop);
  EXPECT_DOUBLE_EQ(std::get<uav::PurePursuitMotion>(s.obstacles[2].motion).max_turn_rate, 0.5);
  EXPECT_DOUBLE_EQ(
      std::get<uav::ProportionalNavigationMotion>(s.obstacles[3].motion).navigation_constant, 4.0);
  EXPECT_EQ(s.seed, 7u);
}

struct BadCase {
  const char* from;
  const char* to;
  const char* message;  // the whole message
};

TEST(Scenario, BadFilesNameThePointerAndTheValue) {
  const BadCase cases[] = {
      {"\"radius\": 20", "\"radius\": -3",
       "t.json: /obstacles/0/shape/radius: circle radius must be finite and > 0, got -3"},
      {"\"radius\": 20", "\"radius\": \"big\"",
       "t.json: /obstacles/0/shape/radius: expected a number, got \"big\""},
      {"\"shape\"", "\"shap\"",
       "t.json: /obstacles/0/shap: unknown key \"shap\" (expected one of: shape, motion, "
       "position, heading)"},
      {"\"duration\": 20", "\"duration\": 0",
       "t.json: /duration: must be positive and finite, got 0"},
      {"\"duration\": 20", "\"step\": 0.1", "t.json: /: missing required key \"duration\""},
      {"\"unicycle\"", "\"bicycle\"",
       "t.json: /vehicle/model: expected \"paper\" or \"unicycle\", got \"bicycle\""},
      {"[[0, 0], [500, 0]]", "[[0, 0]]",
       "t.json: /path/points: a line needs exactly 2 points, got 1"},
      {"[[0, 0], [500, 0]]", "[[0, 0], [0, 0]]",
       "t.json: /path/points/1: repeats the point before it, [0, 0]: consecutive points must be "
       "distinct"},
      {"\"speed\": 60", "\"speed\": 0", "t.json: /path/speed: must be positive and finite, got 0"},
      {"\"position\": [250, 0]", "\"position\": [250]",
       "t.json: /obstacles/0/position: expected [x, y], got [250]"},
      {"\"radius\": 20}", "\"radius\": 20}, \"motion\": {\"type\": \"teleport\"}",
       "t.json: /obstacles/0/motion/type: expected \"static\", \"constant-velocity\", "
       "\"waypoints\", \"pure-pursuit\" or \"proportional-navigation\", got \"teleport\""},
      {"\"duration\": 20", "\"duration\": 20, \"seed\": -1",
       "t.json: /seed: expected an integer >= 0, got -1"},
      {"\"duration\": 20", "\"duration\": 20, \"step\": 2",
       "t.json: /step: must be in (0, 1], got 2"},
      {"\"name\": \"t\",", "\"name\": \"t\", \"name\": \"u\",",
       "t.json: /name: duplicate key \"name\""},
      {"\"unicycle\"", "\"paper\"}, \"start\": {\"position\": [5, 0]",
       "t.json: /start/position: the paper model starts at its departure point, the origin; this "
       "start is [5, 0]"},
      {"\"position\": [250, 0]}",
       "\"position\": [250, 0]}, {\"shape\": {\"radius\": 20, "
       "\"radius\": 2}, \"position\": [0, 0]}",
       "t.json: /obstacles/1/shape/radius: duplicate key \"radius\""},
      {"\"duration\": 20", "\"duration\": 1e400",
       "t.json: malformed JSON: number overflow parsing '1e400'"},
      {"\"position\": [250, 0]", "\"position\": [5, 0]",
       "t.json: /obstacles/0: the UAV starts inside this obstacle's safety radius (distance -15 "
       "ft, safety radius 10 ft)"},
      {"\"position\": [250, 0]", "\"position\": [1e300, 0]",
       "t.json: /obstacles/0/position: coordinates must be finite and at most 1e9 ft, got "
       "[1e+300, 0]"},
      {"\"duration\": 20", "\"duration\": 20, \"step\": 0.5",
       "t.json: /step: the UAV can fly step x tracker speed_max = 75 ft between samples, more "
       "than the safety radius (or 1 ft): an obstacle could be crossed unseen; got 0.5"},
      {"\"duration\": 20", "\"duration\": 1e6",
       "t.json: /duration: gives more than 1e6 steps of the step, got 1e+06"},
  };
  for (const BadCase& c : cases) {
    EXPECT_EQ(error_of(replaced(k_valid, c.from, c.to)), c.message) << c.to;
  }
}

TEST(Scenario, PartialStartKeepsThePathsOtherDefaults) {
  std::string text = replaced(k_valid, "[[0, 0], [500, 0]]", "[[100, 100], [100, 600]]");
  text = replaced(text, "\"position\": [250, 0]", "\"position\": [100, 350]");
  text = replaced(text, "\"duration\": 20", "\"duration\": 20, \"start\": {\"speed\": 30}");
  const uav::ScenarioSpec s = uav::scenario_from_json(text, FUZZYNAV_RULES_DIR, "t.json");
  EXPECT_EQ(s.start_position, uav::Vec2(100, 100));
  EXPECT_DOUBLE_EQ(s.start_heading, std::numbers::pi / 2.0);  // the path goes north
  EXPECT_DOUBLE_EQ(s.start_speed, 30.0);
}

TEST(Scenario, PaperModelPathMustStartAtTheOrigin) {
  std::string text = replaced(k_valid, "[[0, 0], [500, 0]]", "[[10, 0], [500, 0]]");
  text = replaced(text, "\"unicycle\"", "\"paper\"");
  EXPECT_EQ(error_of(text),
            "t.json: /path/points/0: the paper model starts at its departure point, the origin; "
            "this path starts at [10, 0]");
}

TEST(Scenario, MalformedJsonGivesLineAndColumn) {
  const std::string msg = error_of(replaced(k_valid, "\"duration\": 20", "\"duration\": 20,"));
  EXPECT_EQ(msg.rfind("t.json:8:1: malformed JSON", 0), 0u) << msg;
}

TEST(Scenario, MissingFileIsNamed) {
  try {
    (void)uav::load_scenario("/nonexistent/x.json");
    FAIL();
  } catch (const uav::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/x.json: cannot open the scenario file: No such file or directory");
  }
}

TEST(Scenario, NameDefaultsToTheFileStem) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fuzzynav_scenario_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "stem_name.json";
  std::ofstream(file) << replaced(k_valid, "\"name\": \"t\",", "");
  EXPECT_EQ(uav::load_scenario(file).name, "stem_name");
  std::filesystem::remove_all(dir);
}

TEST(Scenario, SaveThenLoadGivesTheSpecBack) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fuzzynav_scenario_save_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const uav::ScenarioSpec s = uav::load_scenario(k_scenarios / "fig9c.json");
  const auto file = dir / "saved.json";
  uav::save_scenario(s, file);
  // The same text as scenario_to_json, and the same spec read back (the name is kept: the
  // file has one).
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, uav::scenario_to_json(s));
  EXPECT_EQ(uav::scenario_to_json(uav::load_scenario(file)), uav::scenario_to_json(s));
  // A directory in the way: nothing written, the message starts with the path.
  try {
    uav::save_scenario(s, dir);
    FAIL();
  } catch (const uav::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir.string() + ": cannot write", 0), 0u) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST(Scenario, AvoiderKindAndEverySettingRoundTrip) {
  const std::string text = replaced(k_valid, R"("duration": 20)",
                                    R"("duration": 20,
  "avoider": {"kind": "velocity-obstacle", "aim": "nearest", "hold_distance": 12,
              "gap_clearance": 30, "side_hysteresis": 0.5, "turn_gain": 3,
              "potential_field": {"vortex_gain": 4, "repulsion_gain": 5000},
              "velocity_obstacle": {"carrot_distance": 80, "margin": 7, "horizon": 6,
                                    "heading_resolution": 0.02, "speed_levels": 3,
                                    "speed_low": 0.6, "speed_high": 1.2, "side_penalty": 0.4,
                                    "turn_gain": 1.5, "escape_time": 2}})");
  const uav::ScenarioSpec s = uav::scenario_from_json(text, FUZZYNAV_RULES_DIR, "t.json");
  EXPECT_EQ(s.avoider_kind, uav::AvoiderKind::velocity_obstacle);
  EXPECT_EQ(s.avoider.aim, uav::AvoiderParams::Aim::nearest);
  EXPECT_EQ(s.avoider.hold_distance, 12.0);
  EXPECT_EQ(s.avoider.gap_clearance, 30.0);
  EXPECT_EQ(s.avoider.side_hysteresis, 0.5);
  EXPECT_EQ(s.avoider.turn_gain, 3.0);
  EXPECT_EQ(s.potential_field.vortex_gain, 4.0);
  EXPECT_EQ(s.potential_field.repulsion_gain, 5000.0);
  EXPECT_EQ(s.velocity_obstacle.carrot_distance, 80.0);
  EXPECT_EQ(s.velocity_obstacle.margin, 7.0);
  EXPECT_EQ(s.velocity_obstacle.horizon, 6.0);
  EXPECT_EQ(s.velocity_obstacle.heading_resolution, 0.02);
  EXPECT_EQ(s.velocity_obstacle.speed_levels, 3);
  EXPECT_EQ(s.velocity_obstacle.speed_low, 0.6);
  EXPECT_EQ(s.velocity_obstacle.speed_high, 1.2);
  EXPECT_EQ(s.velocity_obstacle.side_penalty, 0.4);
  EXPECT_EQ(s.velocity_obstacle.turn_gain, 1.5);
  EXPECT_EQ(s.velocity_obstacle.escape_time, 2.0);
  // Written back (only the settings of the kind in use) and read again: the same spec.
  const uav::ScenarioSpec back = uav::scenario_from_json(uav::scenario_to_json(s));
  EXPECT_EQ(uav::scenario_to_json(back), uav::scenario_to_json(s));
  EXPECT_EQ(back.velocity_obstacle.escape_time, 2.0);
  EXPECT_EQ(back.avoider.turn_gain, 3.0);
  // The Simulation builds the policy of that kind.
  EXPECT_STREQ(uav::Simulation(s).policy().kind(), "velocity-obstacle");
  uav::ScenarioSpec apf = s;
  apf.avoider_kind = uav::AvoiderKind::potential_field;
  EXPECT_STREQ(uav::Simulation(apf).policy().kind(), "apf");
}

TEST(Scenario, BadAvoiderSettingsNameThePlace) {
  auto with = [](const std::string& avoider) {
    return error_of(
        replaced(k_valid, R"("duration": 20)", R"("duration": 20, "avoider": )" + avoider));
  };
  EXPECT_EQ(with(R"({"kind": "magic"})"),
            "t.json: /avoider/kind: expected \"fuzzy\", \"apf\" or \"velocity-obstacle\", got "
            "\"magic\"");
  EXPECT_EQ(with(R"({"aim": "middle"})"),
            "t.json: /avoider/aim: expected \"nearest\" or \"silhouette\", got \"middle\"");
  EXPECT_NE(with(R"({"velocity_obstacle": {"speed_levels": 2.5}})")
                .find("/avoider/velocity_obstacle/speed_levels: expected a whole number in [1, "
                      "64], got 2.5"),
            std::string::npos);
  EXPECT_NE(with(R"({"potential_field": {"vortex": 1}})").find("/avoider/potential_field/vortex"),
            std::string::npos);
  EXPECT_NE(with(R"({"kind": "apf", "potential_field": {"influence_distance": -3}})")
                .find("/avoider/potential_field/influence_distance"),
            std::string::npos);
  EXPECT_NE(with(R"({"turn_gain": 0.5})").find("/avoider/turn_gain: must be in [1, 10], got 0.5"),
            std::string::npos);
}
