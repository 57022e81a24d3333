// names_of and parse_name for each enumeration of the rulebase format.

#include <fuzzy/names.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <support/text.hpp>

#include <fuzzy/error.hpp>

namespace fuzzy {
namespace {

/// Per enumeration: its kind and plural in messages, its values and its parser.
template <typename E>
struct Names;

template <>
struct Names<Shape> {
  static constexpr std::string_view kind = "shape", kinds = "shapes";
  static std::span<const Shape> all() noexcept { return all_shapes(); }
  static std::optional<Shape> from(std::string_view n) noexcept { return shape_from_string(n); }
};
template <>
struct Names<TNorm> {
  static constexpr std::string_view kind = "t-norm", kinds = "t-norms";
  static std::span<const TNorm> all() noexcept { return all_tnorms(); }
  static std::optional<TNorm> from(std::string_view n) noexcept { return tnorm_from_string(n); }
};
template <>
struct Names<SNorm> {
  static constexpr std::string_view kind = "s-norm", kinds = "s-norms";
  static std::span<const SNorm> all() noexcept { return all_snorms(); }
  static std::optional<SNorm> from(std::string_view n) noexcept { return snorm_from_string(n); }
};
template <>
struct Names<Hedge> {
  static constexpr std::string_view kind = "hedge", kinds = "hedges";
  static std::span<const Hedge> all() noexcept { return all_hedges(); }
  static std::optional<Hedge> from(std::string_view n) noexcept { return hedge_from_string(n); }
};
template <>
struct Names<Defuzzifier> {
  static constexpr std::string_view kind = "defuzzifier", kinds = "defuzzifiers";
  static std::span<const Defuzzifier> all() noexcept { return all_defuzzifiers(); }
  static std::optional<Defuzzifier> from(std::string_view n) noexcept {
    return defuzzifier_from_string(n);
  }
};
template <>
struct Names<WeightedType> {
  static constexpr std::string_view kind = "weighted type", kinds = "weighted types";
  static std::span<const WeightedType> all() noexcept { return all_weighted_types(); }
  static std::optional<WeightedType> from(std::string_view n) noexcept {
    return weighted_type_from_string(n);
  }
};
template <>
struct Names<Activation::Kind> {
  static constexpr std::string_view kind = "activation", kinds = "activations";
  static std::span<const Activation::Kind> all() noexcept { return all_activations(); }
  static std::optional<Activation::Kind> from(std::string_view n) noexcept {
    return activation_from_string(n);
  }
};
template <>
struct Names<Activation::Comparison> {
  static constexpr std::string_view kind = "comparison", kinds = "comparisons";
  static std::span<const Activation::Comparison> all() noexcept { return all_comparisons(); }
  static std::optional<Activation::Comparison> from(std::string_view n) noexcept {
    return comparison_from_string(n);
  }
};
template <>
struct Names<Compatibility> {
  static constexpr std::string_view kind = "compatibility", kinds = "compatibilities";
  static std::span<const Compatibility> all() noexcept { return all_compatibilities(); }
  static std::optional<Compatibility> from(std::string_view n) noexcept {
    return compatibility_from_string(n);
  }
};
template <>
struct Names<Format> {
  static constexpr std::string_view kind = "format", kinds = "formats";
  static std::span<const Format> all() noexcept { return all_formats(); }
  static std::optional<Format> from(std::string_view n) noexcept { return format_from_string(n); }
};

}  // namespace

template <typename E>
std::vector<std::string> names_of() {
  std::vector<std::string> names;
  for (const E value : Names<E>::all()) names.emplace_back(to_string(value));
  return names;
}

template <typename E>
E parse_name(std::string_view name) {
  if (const std::optional<E> value = Names<E>::from(name)) return *value;
  throw Error("unknown " + std::string(Names<E>::kind) + " '" + std::string(name) + "' (" +
              std::string(Names<E>::kinds) + ": " + fuzzynav::support::join(names_of<E>()) + ")");
}

#define FUZZYNAV_NAMES(E)                          \
  template std::vector<std::string> names_of<E>(); \
  template E parse_name<E>(std::string_view name);
FUZZYNAV_NAMES(Shape)
FUZZYNAV_NAMES(TNorm)
FUZZYNAV_NAMES(SNorm)
FUZZYNAV_NAMES(Hedge)
FUZZYNAV_NAMES(Defuzzifier)
FUZZYNAV_NAMES(WeightedType)
FUZZYNAV_NAMES(Activation::Kind)
FUZZYNAV_NAMES(Activation::Comparison)
FUZZYNAV_NAMES(Compatibility)
FUZZYNAV_NAMES(Format)
#undef FUZZYNAV_NAMES

}  // namespace fuzzy
