#include <fuzzy/hedge.hpp>

#include <array>
#include <utility>

#include "hedge_inl.hpp"

namespace fuzzy {
namespace {

constexpr std::array<std::pair<Hedge, std::string_view>, 6> k_hedges{{
    {Hedge::not_, "not"},
    {Hedge::very, "very"},
    {Hedge::somewhat, "somewhat"},
    {Hedge::extremely, "extremely"},
    {Hedge::seldom, "seldom"},
    {Hedge::any, "any"},
}};

constexpr std::array<Hedge, 6> k_all_hedges = [] {
  std::array<Hedge, 6> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = k_hedges[i].first;
  return out;
}();

}  // namespace

std::span<const Hedge> all_hedges() noexcept { return k_all_hedges; }

std::string_view to_string(Hedge hedge) noexcept {
  for (const auto& [h, name] : k_hedges) {
    if (h == hedge) return name;
  }
  return "unknown";
}

std::optional<Hedge> hedge_from_string(std::string_view name) noexcept {
  for (const auto& [h, n] : k_hedges) {
    if (n == name) return h;
  }
  return std::nullopt;
}

double apply(Hedge hedge, double x) noexcept { return detail::hedge(hedge, x); }

}  // namespace fuzzy
