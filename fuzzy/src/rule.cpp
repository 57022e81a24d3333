// Names of activation methods and comparisons; rule tables in the rule language.

#include <algorithm>
#include <array>
#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <fuzzy/rule.hpp>
#include <fuzzy/term.hpp>

namespace fuzzy {
namespace {

using Kind = Activation::Kind;
using Comparison = Activation::Comparison;

constexpr std::array<std::pair<Kind, std::string_view>, 7> k_activation_names = {{
    {Kind::general, "general"},
    {Kind::first, "first"},
    {Kind::last, "last"},
    {Kind::highest, "highest"},
    {Kind::lowest, "lowest"},
    {Kind::proportional, "proportional"},
    {Kind::threshold, "threshold"},
}};

constexpr std::array<std::pair<Comparison, std::string_view>, 6> k_comparison_names = {{
    {Comparison::less, "<"},
    {Comparison::less_equal, "<="},
    {Comparison::equal, "=="},
    {Comparison::not_equal, "!="},
    {Comparison::greater_equal, ">="},
    {Comparison::greater, ">"},
}};

template <typename E, std::size_t N>
std::string_view name_of(const std::array<std::pair<E, std::string_view>, N>& table, E value) {
  for (const auto& [e, name] : table) {
    if (e == value) return name;
  }
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> value_of(const std::array<std::pair<E, std::string_view>, N>& table,
                          std::string_view name) {
  for (const auto& [e, n] : table) {
    if (n == name) return e;
  }
  return std::nullopt;
}

constexpr std::array<Activation::Kind, 7> k_all_activations = {
    Activation::Kind::general,  Activation::Kind::first,  Activation::Kind::last,
    Activation::Kind::highest,  Activation::Kind::lowest, Activation::Kind::proportional,
    Activation::Kind::threshold};
constexpr std::array<Comparison, 6> k_all_comparisons = {
    Comparison::less,      Comparison::less_equal,    Comparison::equal,
    Comparison::not_equal, Comparison::greater_equal, Comparison::greater};

}  // namespace

std::span<const Activation::Kind> all_activations() noexcept { return k_all_activations; }
std::span<const Activation::Comparison> all_comparisons() noexcept { return k_all_comparisons; }

std::string_view to_string(Activation::Kind kind) noexcept {
  return name_of(k_activation_names, kind);
}

std::optional<Activation::Kind> activation_from_string(std::string_view name) noexcept {
  return value_of(k_activation_names, name);
}

std::string_view to_string(Activation::Comparison c) noexcept {
  return name_of(k_comparison_names, c);
}

std::optional<Activation::Comparison> comparison_from_string(std::string_view name) noexcept {
  return value_of(k_comparison_names, name);
}

std::vector<std::string> RuleTable::to_rules() const {
  std::vector<std::string> rules;
  const std::string suffix = weight == 1.0 ? std::string() : " with " + format_number(weight);
  const std::size_t row_count = std::min(row_terms.size(), cells.size());
  for (std::size_t r = 0; r < row_count; ++r) {
    const std::size_t column_count = std::min(column_terms.size(), cells[r].size());
    for (std::size_t c = 0; c < column_count; ++c) {
      const std::string& cell = cells[r][c];
      if (cell.empty()) continue;
      rules.push_back("if " + rows + " is " + row_terms[r] + " and " + columns + " is " +
                      column_terms[c] + " then " + output + " is " + cell + suffix);
    }
  }
  return rules;
}

}  // namespace fuzzy
