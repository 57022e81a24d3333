#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace fuzzy {

/// Triangular norms: the fuzzy `and` and the implication operators.
enum class TNorm {
  minimum,
  algebraic_product,
  bounded_difference,
  drastic_product,
  einstein_product,
  hamacher_product,
  nilpotent_minimum,
};

/// Triangular conorms: the fuzzy `or` and the aggregation operators.
enum class SNorm {
  maximum,
  algebraic_sum,
  bounded_sum,
  drastic_sum,
  einstein_sum,
  hamacher_sum,
  nilpotent_maximum,
  normalized_sum,
  unbounded_sum,
};

/// Every t-norm, in declaration order.
[[nodiscard]] std::span<const TNorm> all_tnorms() noexcept;
/// Every s-norm, in declaration order.
[[nodiscard]] std::span<const SNorm> all_snorms() noexcept;

/// The rulebase name of a t-norm, kebab-case (`"algebraic-product"`).
[[nodiscard]] std::string_view to_string(TNorm norm) noexcept;
/// The rulebase name of an s-norm, kebab-case (`"bounded-sum"`).
[[nodiscard]] std::string_view to_string(SNorm norm) noexcept;
/// The t-norm called `name`, or nothing.
[[nodiscard]] std::optional<TNorm> tnorm_from_string(std::string_view name) noexcept;
/// The s-norm called `name`, or nothing.
[[nodiscard]] std::optional<SNorm> snorm_from_string(std::string_view name) noexcept;

/// T(a, b) for a, b in [0, 1]. Total and noexcept; NaN in gives NaN or a value in [0, 1].
[[nodiscard]] double apply(TNorm norm, double a, double b) noexcept;
/// S(a, b) for a, b in [0, 1]. `unbounded_sum` may exceed 1 by design.
[[nodiscard]] double apply(SNorm norm, double a, double b) noexcept;

}  // namespace fuzzy
