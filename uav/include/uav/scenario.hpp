#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <uav/avoider.hpp>
#include <uav/dynamics.hpp>
#include <uav/geometry.hpp>
#include <uav/obstacle.hpp>
#include <uav/path.hpp>
#include <uav/potential_field.hpp>
#include <uav/sensor.hpp>
#include <uav/tracker.hpp>
#include <uav/velocity_obstacle.hpp>

namespace uav {

/// Which vehicle model a scenario flies.
enum class VehicleModel { paper, unicycle };
/// "paper", "unicycle".
[[nodiscard]] const char* to_string(VehicleModel model) noexcept;

/// Which avoidance policy a scenario flies (its "avoider"/"kind").
enum class AvoiderKind : std::uint8_t { fuzzy, potential_field, velocity_obstacle };
/// "fuzzy", "apf", "velocity-obstacle" (the AvoidancePolicy::kind() of each).
[[nodiscard]] const char* to_string(AvoiderKind kind) noexcept;

/// Everything a scenario file describes (docs/uav-scenarios.md).
struct ScenarioSpec {
  std::string name;
  std::string description;
  VehicleModel model = VehicleModel::unicycle;
  Autopilot autopilot{};
  Vec2 start_position = Vec2::Zero();
  double start_heading = 0.0;  ///< rad (paper model at the origin: its polar angle)
  double start_speed = 0.0;    ///< ft/s
  PathSpec path{};
  TrackerParams tracker{};  ///< hold_time is set to `step` by the simulation
  SensorSpec sensor{};
  AvoiderParams avoider{};  ///< the hand-over (every kind) and the fuzzy avoider's settings
  AvoiderKind avoider_kind = AvoiderKind::fuzzy;
  PotentialFieldParams potential_field{};      ///< used when avoider_kind is potential_field
  VelocityObstacleParams velocity_obstacle{};  ///< used when avoider_kind is velocity_obstacle
  std::string rulebase;  ///< path of the avoider's rulebase (resolved by the loader)
  std::vector<ObstacleSpec> obstacles;
  double duration = 60.0;         ///< s, > 0: the run stops here at the latest
  double step = 0.02;             ///< s, in (0, 1]
  double safety_radius = 10.0;    ///< ft, >= 0: the clearance the run must keep
  double rejoin_tolerance = 5.0;  ///< ft, > 0: |cross-track| counted as back on the path
  double arrival_radius = 10.0;   ///< ft, > 0: within this of the path's end counts as arrived
  std::uint64_t seed = 1;         ///< seeds the sensor noise
  /// Throws uav::Error naming the field (as a JSON pointer) and the value. The loaders
  /// (scenario_from_json, load_scenario) and the Simulation constructors call it, once each;
  /// nothing downstream of them validates the spec again.
  void validate() const;
};

/// Reads a scenario from JSON text (format: docs/uav-scenarios.md). Relative rulebase paths are
/// resolved against `base_dir`. Errors are uav::Error naming `source`, the JSON pointer and the
/// value (`fig9a.json: /obstacles/1/shape/radius: must be > 0, got -3`), or `line:column` for
/// malformed JSON. Unknown keys are errors. The spec is validated.
[[nodiscard]] ScenarioSpec scenario_from_json(std::string_view text,
                                              const std::filesystem::path& base_dir = {},
                                              std::string_view source = "scenario");
/// Writes a spec back as JSON, with the rulebase path as resolved: read it back with an empty
/// base_dir, and scenario_from_json(scenario_to_json(s)) gives s again.
[[nodiscard]] std::string scenario_to_json(const ScenarioSpec& spec);

/// Reads and validates the scenario file at `path` (name defaults to the file's stem); the
/// file counterpart of scenario_from_json, as fuzzy::load is of fuzzy::from_json.
[[nodiscard]] ScenarioSpec load_scenario(const std::filesystem::path& path);
/// Writes scenario_to_json(spec) to `path` atomically (a temporary file in the same directory,
/// flushed and renamed over `path`; "-" is the standard output), as fuzzy::save does: on error
/// nothing is left half-written. load_scenario(path) then gives `spec` back (the name from the
/// file, the rulebase path as resolved). @throws uav::Error starting with the path.
void save_scenario(const ScenarioSpec& spec, const std::filesystem::path& path);

}  // namespace uav
