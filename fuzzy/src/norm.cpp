#include <fuzzy/norm.hpp>

#include <array>
#include <utility>

#include "norm_inl.hpp"

namespace fuzzy {
namespace {

constexpr std::array<std::pair<TNorm, std::string_view>, 7> k_tnorms{{
    {TNorm::minimum, "minimum"},
    {TNorm::algebraic_product, "algebraic-product"},
    {TNorm::bounded_difference, "bounded-difference"},
    {TNorm::drastic_product, "drastic-product"},
    {TNorm::einstein_product, "einstein-product"},
    {TNorm::hamacher_product, "hamacher-product"},
    {TNorm::nilpotent_minimum, "nilpotent-minimum"},
}};

constexpr std::array<std::pair<SNorm, std::string_view>, 9> k_snorms{{
    {SNorm::maximum, "maximum"},
    {SNorm::algebraic_sum, "algebraic-sum"},
    {SNorm::bounded_sum, "bounded-sum"},
    {SNorm::drastic_sum, "drastic-sum"},
    {SNorm::einstein_sum, "einstein-sum"},
    {SNorm::hamacher_sum, "hamacher-sum"},
    {SNorm::nilpotent_maximum, "nilpotent-maximum"},
    {SNorm::normalized_sum, "normalized-sum"},
    {SNorm::unbounded_sum, "unbounded-sum"},
}};

template <class E, std::size_t N>
constexpr std::array<E, N> keys(const std::array<std::pair<E, std::string_view>, N>& table) {
  std::array<E, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = table[i].first;
  return out;
}

constexpr auto k_all_tnorms = keys(k_tnorms);
constexpr auto k_all_snorms = keys(k_snorms);

template <class E, std::size_t N>
std::string_view name_of(const std::array<std::pair<E, std::string_view>, N>& table,
                         E value) noexcept {
  for (const auto& [e, name] : table) {
    if (e == value) return name;
  }
  return "unknown";
}

template <class E, std::size_t N>
std::optional<E> value_of(const std::array<std::pair<E, std::string_view>, N>& table,
                          std::string_view name) noexcept {
  for (const auto& [e, n] : table) {
    if (n == name) return e;
  }
  return std::nullopt;
}

}  // namespace

std::span<const TNorm> all_tnorms() noexcept { return k_all_tnorms; }
std::span<const SNorm> all_snorms() noexcept { return k_all_snorms; }

std::string_view to_string(TNorm norm) noexcept { return name_of(k_tnorms, norm); }
std::string_view to_string(SNorm norm) noexcept { return name_of(k_snorms, norm); }

std::optional<TNorm> tnorm_from_string(std::string_view name) noexcept {
  return value_of(k_tnorms, name);
}
std::optional<SNorm> snorm_from_string(std::string_view name) noexcept {
  return value_of(k_snorms, name);
}

double apply(TNorm norm, double a, double b) noexcept { return detail::tnorm(norm, a, b); }
double apply(SNorm norm, double a, double b) noexcept { return detail::snorm(norm, a, b); }

}  // namespace fuzzy
