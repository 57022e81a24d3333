#pragma once
// Inline body of detail::membership (written by the shapes work).
namespace fuzzy::detail {
inline double membership(const CompiledTerm&, double, const double*, const double*) noexcept {
  return 0.0;
}
}  // namespace fuzzy::detail
