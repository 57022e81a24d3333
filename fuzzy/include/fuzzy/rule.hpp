#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fuzzy/hedge.hpp>
#include <fuzzy/norm.hpp>

namespace fuzzy {

/// A position inside a rule's text, 1-based.
struct SourcePos {
  std::size_t line = 1;
  std::size_t column = 1;
  friend bool operator==(const SourcePos&, const SourcePos&) = default;
};

/// `variable is [hedges] term` (term empty for `is any`).
struct Proposition {
  std::string variable;
  std::vector<Hedge> hedges;  ///< in the order written; applied right to left
  std::string term;
  SourcePos variable_pos;
  SourcePos term_pos;
};

/// An antecedent expression: a proposition, or `and`/`or` of two expressions.
struct RuleExpression {
  enum class Kind { proposition, conjunction, disjunction };
  Kind kind = Kind::proposition;
  Proposition proposition;               ///< when kind == proposition
  std::vector<RuleExpression> operands;  ///< two, when kind != proposition
};

/// One `output is [hedges] term` after `then`.
struct Consequent {
  std::string variable;
  std::vector<Hedge> hedges;
  std::string term;
  SourcePos variable_pos;
  SourcePos term_pos;
};

/// A rule parsed from `if ... then ... [with w]`.
struct ParsedRule {
  RuleExpression antecedent;
  std::vector<Consequent> consequents;
  double weight = 1.0;
};

/// Parses the rule language (syntax only; names are resolved by `validate`):
///
///     rule        := "if" expression "then" consequent ("and" consequent)* ["with" number]
///     expression  := term_expr ("or" term_expr)*
///     term_expr   := factor ("and" factor)*
///     factor      := proposition | "(" expression ")"
///     proposition := identifier "is" hedge* (identifier | "any")
///     consequent  := identifier "is" hedge* identifier
///
/// `and` binds tighter than `or`; both are left-associative. Keywords are
/// lower case. Identifiers are `[A-Za-z_][A-Za-z0-9_.]*`. Parenthesis
/// nesting is limited to `k_max_rule_depth`.
/// @throws Error with the message "line:column: what" on a syntax error.
[[nodiscard]] ParsedRule parse_rule(std::string_view text);

/// Maximum parenthesis nesting accepted by `parse_rule`.
inline constexpr std::size_t k_max_rule_depth = 64;

/// How a rule block chooses which fired rules contribute.
struct Activation {
  enum class Kind { general, first, last, highest, lowest, proportional, threshold };
  /// How `threshold` compares a rule's strength with `threshold`.
  enum class Comparison { less, less_equal, equal, not_equal, greater_equal, greater };

  Kind kind = Kind::general;
  /// first/last/highest/lowest: how many rules (>= 1).
  int count = 1;
  /// first/last: minimum strength; threshold: the value compared with.
  double threshold = 0.0;
  /// threshold only.
  Comparison comparison = Comparison::greater_equal;

  friend bool operator==(const Activation&, const Activation&) = default;
};

/// Every activation method, in declaration order (general first).
[[nodiscard]] std::span<const Activation::Kind> all_activations() noexcept;
/// Every comparison of the threshold activation, in declaration order (`<` first).
[[nodiscard]] std::span<const Activation::Comparison> all_comparisons() noexcept;
[[nodiscard]] std::string_view to_string(Activation::Kind kind) noexcept;
[[nodiscard]] std::optional<Activation::Kind> activation_from_string(
    std::string_view name) noexcept;
/// `"<"`, `"<="`, `"=="`, `"!="`, `">="`, `">"`.
[[nodiscard]] std::string_view to_string(Activation::Comparison c) noexcept;
[[nodiscard]] std::optional<Activation::Comparison> comparison_from_string(
    std::string_view name) noexcept;

/// A 2-D grid of consequents: cell (r, c) is the rule
/// `if <rows> is <row_terms[r]> and <columns> is <column_terms[c]> then <output> is <cells[r][c]>`.
/// An empty cell string means "no rule".
struct RuleTable {
  std::string rows;     ///< input variable of the rows
  std::string columns;  ///< input variable of the columns
  std::string output;   ///< output variable of the cells
  std::vector<std::string> row_terms;
  std::vector<std::string> column_terms;
  std::vector<std::vector<std::string>> cells;  ///< [row][column]
  double weight = 1.0;

  friend bool operator==(const RuleTable&, const RuleTable&) = default;
  /// The rules this table stands for, row by row, in the rule language.
  [[nodiscard]] std::vector<std::string> to_rules() const;
};

/// A block of rules sharing their operators.
struct RuleBlock {
  std::string name;
  std::string description;
  bool enabled = true;
  TNorm conjunction = TNorm::minimum;  ///< `and`
  SNorm disjunction = SNorm::maximum;  ///< `or`
  /// How a rule's strength shapes its consequent term (Mamdani: minimum,
  /// Larsen: algebraic-product). Unused by weighted defuzzifiers.
  TNorm implication = TNorm::minimum;
  Activation activation;
  std::vector<std::string> rules;  ///< in the rule language
  std::vector<RuleTable> tables;

  friend bool operator==(const RuleBlock&, const RuleBlock&) = default;
};

}  // namespace fuzzy
