// Hostile inputs to the UAV scenario loader (issue #7; docs/limits.md): deep
// JSON, huge and subnormal numbers in every numeric field, oversized files.
// Each gets a located uav::Error in bounded time, or a scenario that
// validates and round-trips.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/error_of.hpp"

#include <uav/error.hpp>
#include <uav/scenario.hpp>

namespace {

using Clock = std::chrono::steady_clock;
constexpr double k_time_bound_s = 30.0;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

template <typename F>
std::string error_of(F&& f) {
  return fuzzynav_test::error_of<uav::Error>(std::forward<F>(f));
}

const std::string k_scenario = R"({
  "name": "hostile",
  "vehicle": {"model": "unicycle", "tau_v": 1.0, "tau_theta": 0.5, "zeta": 1.0},
  "start": {"position": [0, 0], "heading": 0.0, "speed": 60},
  "path": {"kind": "polyline", "points": [[0, 0], [1000, 0], [1500, 400]], "speed": 60},
  "tracker": {"kp": 1.0, "kd": 2.0, "speed_min": 10, "speed_max": 100,
              "heading_step_max": 0.5, "singular_radius": 1.0, "look_ahead": 20},
  "sensor": {"range": 150, "field_of_view": 3.0, "range_noise_sd": 0.5,
             "bearing_noise_sd": 0.01},
  "avoider": {"engage_distance": 120, "release_distance": 140, "release_time": 1.0,
              "head_on_band": 0.1, "weight_floor": 0.2, "escape_speed": 40},
  "rulebase": "rules/uav_avoidance.json",
  "obstacles": [
    {"shape": {"radius": 30}, "position": [500, 0], "heading": 0.0,
     "motion": {"type": "constant-velocity", "velocity": [0, 2]}},
    {"shape": {"vertices": [[-10, -10], [10, -10], [0, 10]]}, "position": [800, 100],
     "motion": {"type": "waypoints", "waypoints": [[800, 100], [900, 50]], "speed": 5,
                "loop": true}},
    {"shape": {"radius": 20}, "position": [1200, -200],
     "motion": {"type": "proportional-navigation", "speed": 30, "max_turn_rate": 0.5,
                "navigation_constant": 3}}
  ],
  "duration": 60, "step": 0.02, "safety_radius": 10, "rejoin_tolerance": 5,
  "arrival_radius": 10, "seed": 7
}
)";

TEST(HostileScenario, TheTemplateLoadsAndRoundTrips) {
  const uav::ScenarioSpec s = uav::scenario_from_json(k_scenario);
  const std::string written = uav::scenario_to_json(s);
  EXPECT_EQ(uav::scenario_to_json(uav::scenario_from_json(written)), written);
}

TEST(HostileScenario, NestingAHundredThousandDeepIsALocatedError) {
  const std::size_t depth = 100'000;
  const std::string arrays = std::string(depth, '[') + std::string(depth, ']');
  const auto start = Clock::now();
  // Before the fix, the message's rendering of the value recursed once per level
  // (nlohmann's dump) and overflowed the stack.
  EXPECT_EQ(error_of([&] { (void)uav::scenario_from_json("{\"path\": " + arrays + "}"); }),
            "scenario: /path: expected an object, got [[[...]]]");
  EXPECT_EQ(error_of([&] { (void)uav::scenario_from_json(arrays); }),
            "scenario: /: expected an object, got [[[...]]]");
  std::string objects;
  for (std::size_t i = 0; i < depth; ++i) objects += "{\"k\":";
  objects += "1" + std::string(depth, '}');
  const std::string message = error_of([&] {
    (void)uav::scenario_from_json(R"({"path": {"kind": "line", "points": )" + objects + "}}");
  });
  EXPECT_EQ(message,
            "scenario: /path/points: expected an array of [x, y] points, got {\"k\": "
            "{\"k\": {...}}}");
  EXPECT_EQ(error_of([&] {
              (void)uav::scenario_from_json(std::string(depth, '['));
            }).rfind("scenario:1:" + std::to_string(depth + 1) + ": malformed JSON", 0),
            0U);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileScenario, ANulByteIsALocatedErrorNotTheEndOfTheText) {
  // nlohmann stops at a NUL byte: what follows it used to be ignored.
  EXPECT_EQ(
      error_of([] { (void)uav::scenario_from_json(k_scenario + std::string(1, '\0') + "x"); }),
      "scenario:" + std::to_string(std::count(k_scenario.begin(), k_scenario.end(), '\n') + 1) +
          ":1: malformed JSON: a NUL byte (JSON text cannot contain one)");
}

TEST(HostileScenario, EveryNumberReplacedByHugeSubnormalOrOverflowing) {
  const std::regex number(
      R"((^|[^A-Za-z0-9_.])(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)(?![A-Za-z0-9_]))");
  // A located error names the source and a JSON pointer, or a line:column.
  const std::regex located(R"(^scenario(: /|:[0-9]+:[0-9]+: malformed JSON|: malformed JSON))");
  const std::vector<std::string> values = {"1e308", "-1e308", "1e-320", "-1e-320",
                                           "1e400", "NaN",    "0",      "-1"};
  const auto start = Clock::now();
  int positions = 0;
  int errors = 0;
  for (auto it = std::sregex_iterator(k_scenario.begin(), k_scenario.end(), number);
       it != std::sregex_iterator(); ++it) {
    ++positions;
    const auto at = static_cast<std::size_t>(it->position(2));
    const auto length = static_cast<std::size_t>(it->length(2));
    for (const std::string& value : values) {
      const std::string text = k_scenario.substr(0, at) + value + k_scenario.substr(at + length);
      const std::string what =
          "byte " + std::to_string(at) + " '" + k_scenario.substr(at, length) + "' -> " + value;
      try {
        const uav::ScenarioSpec s = uav::scenario_from_json(text);
        s.validate();
        const std::string written = uav::scenario_to_json(s);
        EXPECT_EQ(uav::scenario_to_json(uav::scenario_from_json(written)), written) << what;
      } catch (const uav::Error& e) {
        ++errors;
        EXPECT_TRUE(std::regex_search(e.what(), located)) << what << ": " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not a uav::Error: " << e.what();
      }
    }
  }
  EXPECT_GE(positions, 50);
  EXPECT_GT(errors, positions);
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

TEST(HostileScenario, AFileBeyond64MiBOrADeviceIsRefused) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fuzzynav-hostile-scenario-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path big = dir / "big.json";
  { std::ofstream(big) << "{}"; }
  std::filesystem::resize_file(big, (std::uintmax_t{64} << 20U) + 1);
  const auto start = Clock::now();
  EXPECT_EQ(error_of([&] { (void)uav::load_scenario(big); }),
            big.string() + ": file larger than 64 MiB (the limit of a scenario file)");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(error_of([] { (void)uav::load_scenario("/dev/zero"); }),
            "/dev/zero: file larger than 64 MiB (the limit of a scenario file)");
  EXPECT_LT(seconds_since(start), k_time_bound_s);
}

// Issue #12 item 7: each limit's message says "got" once and names the field at fault.
TEST(HostileScenario, LimitMessagesNameTheFieldAndTheValueOnce) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string text = k_scenario;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  std::string obstacles;
  for (int i = 0; i < 1001; ++i) {
    obstacles += std::string(i > 0 ? ", " : "") + R"({"shape": {"radius": 1}, "position": [)" +
                 std::to_string(5000 + 3 * i) + ", 5000]}";
  }
  std::string text = k_scenario;
  const std::size_t begin = text.find(R"("obstacles": [)");
  const std::size_t end = text.find("],\n  \"duration\"");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  text.replace(begin, end + 1 - begin, R"("obstacles": [)" + obstacles + "]");
  EXPECT_EQ(error_of([&] { (void)uav::scenario_from_json(text); }),
            "scenario: /obstacles: at most 1000 obstacles, got 1001");

  std::string vertices;
  for (int k = 0; k < 1001; ++k) {
    const double a = 6.283185307179586 * k / 1001;
    vertices += std::string(k > 0 ? ", " : "") + "[" + std::to_string(10 * std::cos(a)) + ", " +
                std::to_string(10 * std::sin(a)) + "]";
  }
  EXPECT_EQ(
      error_of([&] {
        (void)uav::scenario_from_json(with(R"({"vertices": [[-10, -10], [10, -10], [0, 10]]})",
                                           R"({"vertices": [)" + vertices + "]}"));
      }),
      "scenario: /obstacles/1/shape/vertices: at most 1000 vertices, got 1001");

  EXPECT_EQ(error_of([&] {
              (void)uav::scenario_from_json(with(R"("step": 0.02)", R"("step": 1e-300)"));
            }),
            "scenario: /step: gives more than 1e6 steps over the duration, got 1e-300");
  // A duration too long for any ordinary step is still the duration's fault.
  EXPECT_EQ(error_of([&] {
              (void)uav::scenario_from_json(with(R"("duration": 60)", R"("duration": 1e6)"));
            }),
            "scenario: /duration: gives more than 1e6 steps of the step, got 1e+06");
}

TEST(HostileScenario, ADirectoryIsNamedAsOne) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("fuzzynav-hostile-scenario-dir-" + std::to_string(::getpid()) + ".json");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(error_of([&] { (void)uav::load_scenario(dir); }),
            dir.string() + ": cannot read: is a directory");
  std::filesystem::remove_all(dir);
}

TEST(HostileScenario, AByteOrderMarkIsAccepted) {
  const uav::ScenarioSpec plain = uav::scenario_from_json(k_scenario);
  const uav::ScenarioSpec marked = uav::scenario_from_json("\xEF\xBB\xBF" + k_scenario);
  EXPECT_EQ(uav::scenario_to_json(marked), uav::scenario_to_json(plain));
}

}  // namespace
