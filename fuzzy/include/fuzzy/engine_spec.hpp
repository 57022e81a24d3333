#pragma once

#include <string>
#include <vector>

#include <fuzzy/rule.hpp>
#include <fuzzy/variable.hpp>

namespace fuzzy {

/// The description of a fuzzy engine: plain, copyable, comparable data that
/// a user builds in C++ or loads from a file. `Engine` is compiled from it.
struct EngineSpec {
  std::string name;
  std::string description;
  std::vector<InputVariable> inputs;
  std::vector<OutputVariable> outputs;
  std::vector<RuleBlock> rule_blocks;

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
std::string infer_type(const EngineSpec& spec);

}  // namespace fuzzy
