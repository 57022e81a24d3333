#pragma once

// The rulebase names of fuzzynav's enumerations as lists, and a name read back with a message
// that lists the valid ones: what a front end (the Python module, a form) shows and parses.

#include <string>
#include <string_view>
#include <vector>

#include <fuzzy/engine_spec.hpp>
#include <fuzzy/hedge.hpp>
#include <fuzzy/interop.hpp>
#include <fuzzy/norm.hpp>
#include <fuzzy/rule.hpp>
#include <fuzzy/term.hpp>
#include <fuzzy/variable.hpp>

namespace fuzzy {

/// The names of every value of `E`, in the order of its `all_*()` list and spelled as
/// `to_string` spells them: `names_of<Shape>()` is {"triangle", "trapezoid", ...}.
/// `E` is one of Shape, TNorm, SNorm, Hedge, Defuzzifier, WeightedType, Activation::Kind,
/// Activation::Comparison, Compatibility and Format.
template <typename E>
[[nodiscard]] std::vector<std::string> names_of();

/// The value of `E` (as for names_of) called `name`, spelled as `to_string` spells it.
/// @throws Error "unknown shape 'blob' (shapes: triangle, trapezoid, ...)"; the kind is one of
///   shape, t-norm, s-norm, hedge, defuzzifier, weighted type, activation, comparison,
///   compatibility and format.
template <typename E>
[[nodiscard]] E parse_name(std::string_view name);

}  // namespace fuzzy
