#pragma once

#include <optional>
#include <span>

#include <fuzzy/engine.hpp>

namespace bench {

/// An independent reference for output `output` of `engine` at `inputs`,
/// written from the definitions rather than through the engine's
/// defuzzifiers. It takes the rule activations from `explain()` (min/max of
/// memberships, which every implementation agrees on) and then:
/// - centroid / mean of maximum over a maximum-aggregated set of triangle,
///   trapezoid, ramp or discrete terms implied by minimum or product (the
///   same in every rule block): exact,
///   from every vertex, clipping point and crossing of two activated terms
///   (the set is linear between them; the centroid integrals of linear
///   pieces are closed forms);
/// - weighted average of constant terms: sum(w z) / sum(w).
/// Nothing when the output is of another kind (the caller then samples).
std::optional<double> reference_output(const fuzzy::Engine& engine,
                                       const fuzzy::Explanation& explanation, std::size_t output);

}  // namespace bench
