#pragma once

// The expression of a `function` term: parsed and compiled once, when the
// engine is built, into a postfix program of doubles; evaluated with a fixed
// stack, no allocation. Internal to the library.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::detail {

/// Deepest operand stack (and parenthesis nesting) an expression may need.
inline constexpr std::size_t k_max_function_depth = 64;
/// Longest expression accepted, in characters.
inline constexpr std::size_t k_max_function_length = 4096;

/// Compiles `text`, an expression of `x` and of the variables `names` (the
/// program reads variable k from `vars[k]` at evaluation), appending the
/// program to `pool`. Returns the number of doubles appended.
/// @throws Error "column N: what 'offending text'" on a syntax error, an
///         unknown name or a function called with the wrong argument count.
std::uint32_t compile_function(std::string_view text, std::span<const std::string> names,
                               std::vector<double>& pool);

/// Evaluates a program of `count` doubles at `x`. `vars` may be null when the
/// program reads no variable (it then reads NaN). Never throws; NaN propagates.
double eval_function(const double* code, std::uint32_t count, double x,
                     const double* vars) noexcept;

/// The names of the functions an expression may call, for messages and docs.
std::string function_names();

}  // namespace fuzzy::detail
