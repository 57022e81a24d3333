#pragma once

// The validated, name-resolved rules of an EngineSpec: what the engine
// compiles from. Internal to the library.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fuzzy/engine_spec.hpp>
#include <fuzzy/hedge.hpp>
#include <fuzzy/rule.hpp>

namespace fuzzy::detail {

/// `variable is [hedges] term`, by index: an input, or an output whose
/// activation degree of the term so far is read (fuzzylite's chained engines).
struct ResolvedProposition {
  bool output = false;              ///< the variable is an output
  std::size_t variable = 0;         ///< index into spec.inputs (spec.outputs when `output`)
  std::vector<Hedge> hedges;        ///< in the order written (applied right to left); `any` last
  std::optional<std::size_t> term;  ///< index into the input's terms; nullopt for `any`
};

/// An antecedent expression, the shape of RuleExpression with indices.
struct ResolvedExpression {
  using Kind = RuleExpression::Kind;
  Kind kind = Kind::proposition;
  ResolvedProposition prop;                  ///< when kind == proposition
  std::vector<ResolvedExpression> operands;  ///< two, when kind != proposition
};

/// `output is [hedges] term`, by index.
struct ResolvedConsequent {
  std::size_t output = 0;  ///< index into spec.outputs
  std::vector<Hedge> hedges;
  std::size_t term = 0;  ///< index into the output's terms
};

/// One rule of an enabled block (a written rule or a table cell).
struct ResolvedRule {
  std::size_t block = 0;  ///< index into spec.rule_blocks
  std::string text;       ///< the rule text (a table cell as RuleTable::to_rules writes it)
  ResolvedExpression antecedent;
  std::vector<ResolvedConsequent> consequents;
  double weight = 1.0;
};

/// True for the lower-case keywords of the rule language (`if`, `is`, `and`,
/// `or`, `then`, `with` and the hedge names).
bool is_rule_keyword(std::string_view word) noexcept;
/// True for `[A-Za-z_][A-Za-z0-9_.]*`.
bool is_identifier(std::string_view word) noexcept;
/// The most propositions `parse_rule` accepts in one rule. `and`/`or` chains
/// make left-deep trees whose copy and destruction recurse once per
/// proposition: the bound keeps that recursion far from any stack limit.
inline constexpr std::size_t k_max_rule_propositions = 4096;
/// The most hedges `parse_rule` accepts in one proposition (including `any`).
inline constexpr std::size_t k_max_proposition_hedges = 255;

/// Validates `spec` (as `validate`) and returns every rule of every enabled
/// block, in order: each block's `rules`, then its tables' cells row by row
/// (empty cells skipped). @throws Error as `validate`.
std::vector<ResolvedRule> resolve_rules(const EngineSpec& spec);

}  // namespace fuzzy::detail
