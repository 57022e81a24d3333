#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <fuzzy/engine_spec.hpp>

namespace fuzzy {

/// Reads a JSON rulebase (see `rules/rulebase.schema.json`) and validates it.
/// @throws Error naming the JSON pointer and value of the first mistake;
///         malformed JSON gives its `line:column`.
[[nodiscard]] EngineSpec from_json(std::string_view text);
/// Reads and validates the JSON rulebase in `path`; errors start with the path.
[[nodiscard]] EngineSpec load_json(const std::filesystem::path& path);
/// Writes a spec as JSON (two-space indent); `from_json(to_json(s)) == s`.
[[nodiscard]] std::string to_json(const EngineSpec& spec);
/// Writes `to_json(spec)` to `path` atomically (a temporary file renamed).
void save_json(const EngineSpec& spec, const std::filesystem::path& path);

}  // namespace fuzzy
