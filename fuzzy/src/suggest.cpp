#include "suggest.hpp"

#include <algorithm>
#include <vector>

namespace fuzzy::detail {
namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t gap = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  if (gap > limit) return limit + 1;
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return std::min(row[b.size()], limit + 1);
}

std::string did_you_mean(std::string_view wrong, std::span<const std::string_view> candidates) {
  constexpr std::size_t k_max_name = 64;  // no hint for absurdly long input
  if (wrong.size() > k_max_name) return {};
  const std::size_t limit = wrong.size() <= 3 ? 1 : 2;
  std::size_t best = limit + 1;
  std::string_view best_name;
  for (const std::string_view candidate : candidates) {
    const std::size_t d = edit_distance(wrong, candidate, limit);
    if (d < best) {
      best = d;
      best_name = candidate;
    }
  }
  return best <= limit ? "; did you mean '" + std::string(best_name) + "'?" : std::string();
}

}  // namespace fuzzy::detail
