#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fuzzy/rule.hpp>
#include <fuzzy/variable.hpp>

namespace fuzzy {

/// The numerical conventions of an engine where fuzzylite 6 and fuzzynav differ.
enum class Compatibility {
  /// fuzzynav's (docs/engine.md): a rule fires when its strength is > 0;
  /// each consequent hedges the rule's degree; exact Tsukamoto inverses.
  exact,
  /// fuzzylite 6's, which the FLL, FIS and FCL importers select so that an
  /// imported engine gives fuzzylite's numbers (docs/interop.md): a rule fires
  /// only when its strength is >= 1e-6 (fuzzylite's Op::isGt); a consequent's
  /// hedged degree carries over to the next consequents of its rule; the
  /// Tsukamoto values of ramp, sigmoid, s-shape, z-shape and concave use
  /// fuzzylite's formulas (unclamped, ignoring the height).
  fuzzylite,
};

/// Both conventions, exact first.
[[nodiscard]] std::span<const Compatibility> all_compatibilities() noexcept;
/// `"exact"` or `"fuzzylite"`.
[[nodiscard]] std::string_view to_string(Compatibility c) noexcept;
[[nodiscard]] std::optional<Compatibility> compatibility_from_string(
    std::string_view name) noexcept;

/// The description of a fuzzy engine: plain, copyable, comparable data that
/// a user builds in C++ or loads from a file. `Engine` is compiled from it.
struct EngineSpec {
  std::string name;
  std::string description;
  std::vector<InputVariable> inputs;
  std::vector<OutputVariable> outputs;
  std::vector<RuleBlock> rule_blocks;
  /// Whose numerical conventions `Engine` follows.
  Compatibility compatibility = Compatibility::exact;

  friend bool operator==(const EngineSpec&, const EngineSpec&) = default;
};

/// Checks everything a rulebase can get wrong: ranges, parameters, names,
/// duplicate names, rules (syntax and names), tables. The message starts with
/// a JSON pointer to the place (`/inputs/0/terms/2/params: ...`) and, for a
/// rule, the `line:column` inside its text.
/// @throws Error on the first problem found.
void validate(const EngineSpec& spec);

/// Which classic engine a spec amounts to, for summaries.
/// "Mamdani", "Larsen", "Takagi-Sugeno", "Tsukamoto", "hybrid" or "unknown".
[[nodiscard]] std::string infer_type(const EngineSpec& spec);

}  // namespace fuzzy
