#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace fuzzy {

/// Linguistic hedges, applied to a membership degree in a proposition
/// (`x is very not cold`: hedges apply right to left, `very(not(cold))`).
enum class Hedge {
  not_,       ///< 1 - x
  very,       ///< x^2
  somewhat,   ///< sqrt(x)
  extremely,  ///< 2x^2 for x <= 0.5, else 1 - 2(1 - x)^2
  seldom,     ///< sqrt(x/2) for x <= 0.5, else 1 - sqrt((1 - x)/2)
  any,        ///< 1, whatever x (`x is any` needs no term)
};

/// Every hedge, in declaration order.
[[nodiscard]] std::span<const Hedge> all_hedges() noexcept;
/// The rule-language keyword of a hedge (`"not"`, `"very"`, ...).
[[nodiscard]] std::string_view to_string(Hedge hedge) noexcept;
/// The hedge called `name`, or nothing.
[[nodiscard]] std::optional<Hedge> hedge_from_string(std::string_view name) noexcept;
/// The hedged degree. NaN stays NaN (except `any`, which is 1).
[[nodiscard]] double apply(Hedge hedge, double x) noexcept;

}  // namespace fuzzy
