#pragma once

// "Did you mean ...?" hints for located error messages. Internal.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace fuzzy::detail {

/// Case-insensitive Levenshtein distance; any value above `limit` is
/// reported as `limit + 1` (computed no further).
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit);

/// "; did you mean 'x'?" for the closest candidate within a typo's distance of
/// `wrong` (1 edit for names up to 3 characters, else 2), or an empty string.
std::string did_you_mean(std::string_view wrong, std::span<const std::string_view> candidates);

}  // namespace fuzzy::detail
