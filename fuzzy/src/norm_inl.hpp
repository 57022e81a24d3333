#pragma once
// Inline bodies of the t-norms and s-norms for the engine's hot path: a switch,
// no virtual calls. The public fuzzy::apply(...) forwards here.
//
// Formulas are fuzzylite 6's, with exact comparisons where fuzzylite compares
// with a 1e-6 tolerance. Edge cases: hamacher-product(0, 0) = 0 and
// hamacher-sum(1, 1) = 1 (the formulas would give 0/0); normalized-sum is
// (a + b) / max(1, a + b), which for a, b in [0, 1] equals min(1, a + b).
// The Hamacher pair is evaluated in an algebraically equal form whose terms are
// all non-negative: fuzzylite's (a + b - 2ab) / (1 - ab) cancels catastrophically
// near 1 (it gives 2 for a = 1 - 2^-53, b = 1, and 1 + 1e-15 for a = 1, b = 0.88).
// A NaN argument gives NaN or a value in [0, 1]; which one is unspecified.

#include <algorithm>
#include <limits>
#include <utility>

#include <fuzzy/norm.hpp>

namespace fuzzy::detail {

/// T(a, b).
inline double tnorm(TNorm norm, double a, double b) noexcept {
  switch (norm) {
    case TNorm::minimum:
      return std::min(a, b);
    case TNorm::algebraic_product:
      return a * b;
    case TNorm::bounded_difference:
      return std::max(0.0, a + b - 1.0);
    case TNorm::drastic_product:
      return std::max(a, b) == 1.0 ? std::min(a, b) : 0.0;
    case TNorm::einstein_product:
      return (a * b) / (2.0 - (a + b - a * b));
    case TNorm::hamacher_product:
      // a b / (a + b - a b), the denominator written a + b (1 - a) with a <= b
      // (ordered so that the result is exactly commutative).
      if (b < a) std::swap(a, b);
      return a + b == 0.0 ? 0.0 : (a * b) / (a + b * (1.0 - a));
    case TNorm::nilpotent_minimum:
      return a + b > 1.0 ? std::min(a, b) : 0.0;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// S(a, b).
inline double snorm(SNorm norm, double a, double b) noexcept {
  switch (norm) {
    case SNorm::maximum:
      return std::max(a, b);
    case SNorm::algebraic_sum:
      return a + b - a * b;
    case SNorm::bounded_sum:
      return std::min(1.0, a + b);
    case SNorm::drastic_sum:
      return std::min(a, b) == 0.0 ? std::max(a, b) : 1.0;
    case SNorm::einstein_sum:
      return (a + b) / (1.0 + a * b);
    case SNorm::hamacher_sum: {
      // (a + b - 2ab) / (1 - ab) = (a (1 - b) + b (1 - a)) / ((1 - a) + a (1 - b)),
      // with a <= b (ordered so that the result is exactly commutative).
      if (b < a) std::swap(a, b);
      const double u = 1.0 - a;
      const double v = 1.0 - b;
      const double d = u + a * v;
      return d == 0.0 ? 1.0 : (a * v + b * u) / d;
    }
    case SNorm::nilpotent_maximum:
      return a + b < 1.0 ? std::max(a, b) : 1.0;
    case SNorm::normalized_sum:
      return (a + b) / std::max(1.0, a + b);
    case SNorm::unbounded_sum:
      return a + b;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace fuzzy::detail
