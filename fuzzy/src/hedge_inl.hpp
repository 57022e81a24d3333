#pragma once
// Inline body of the hedges for the engine's hot path. The public
// fuzzy::apply(Hedge, x) forwards here. Formulas are fuzzylite 6's.

#include <cmath>
#include <limits>

#include <fuzzy/hedge.hpp>

namespace fuzzy::detail {

/// The hedged degree; NaN stays NaN except for `any` (always 1).
inline double hedge(Hedge h, double x) noexcept {
  switch (h) {
    case Hedge::not_:
      return 1.0 - x;
    case Hedge::very:
      return x * x;
    case Hedge::somewhat:
      return std::sqrt(x);
    case Hedge::extremely:
      return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
    case Hedge::seldom:
      return x <= 0.5 ? std::sqrt(0.5 * x) : 1.0 - std::sqrt(0.5 * (1.0 - x));
    case Hedge::any:
      return 1.0;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace fuzzy::detail
