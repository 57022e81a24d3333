#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <uav/simulation.hpp>

namespace uav {

/// Reads a scenario from JSON text (format: docs/uav-scenarios.md). Relative rulebase paths are
/// resolved against `base_dir`. Errors are uav::Error naming `source`, the JSON pointer and the
/// value (`fig9a.json: /obstacles/1/shape/radius: must be > 0, got -3`), or `line:column` for
/// malformed JSON. Unknown keys are errors. The spec is validated.
[[nodiscard]] ScenarioSpec scenario_from_json(std::string_view text,
                                              const std::filesystem::path& base_dir = {},
                                              std::string_view source = "scenario");
/// Reads and validates the scenario file at `path` (name defaults to the file's stem).
[[nodiscard]] ScenarioSpec load_scenario(const std::filesystem::path& path);
/// Writes a spec back as JSON, with the rulebase path as resolved: read it back with an empty
/// base_dir, and scenario_from_json(scenario_to_json(s)) gives s again.
[[nodiscard]] std::string scenario_to_json(const ScenarioSpec& spec);

}  // namespace uav
