#pragma once

// The evaluation form of a Term: a flat struct and a switch, no virtual
// dispatch and no allocation. Internal to the library.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fuzzy/term.hpp>

namespace fuzzy::detail {

/// A term ready for evaluation. Shapes with up to 6 parameters keep them in
/// `p`; `discrete` (x,y pairs), `linear` (coefficients) and `function` (its
/// compiled program) keep theirs in a pool shared by the engine, at
/// [offset, offset + count).
struct CompiledTerm {
  Shape shape = Shape::triangle;
  double height = 1.0;
  std::array<double, 6> p{};
  std::uint32_t offset = 0;
  std::uint32_t count = 0;
};

/// Compiles a valid term (params already checked), appending to `pool` what
/// does not fit in `p`.
CompiledTerm compile_term(const Term& term, std::vector<double>& pool);
/// As above; a `function` term may read the variables `variables` (the
/// program reads variable k from the `inputs` array given to `membership`).
CompiledTerm compile_term(const Term& term, std::vector<double>& pool,
                          std::span<const std::string> variables);

/// Membership of x, in [0, height]. `inputs` are the (clamped) input values a
/// `linear` term reads; constant and linear ignore x. NaN x gives NaN.
/// +-inf x gives the shape's limit. Defined inline in compiled_term_inl.hpp.
inline double membership(const CompiledTerm& t, double x, const double* pool,
                         const double* inputs) noexcept;

/// Tsukamoto: the x in [min, max] where a monotonic term's membership equals
/// `w` (clamped to the range when w lies outside the term's image).
double tsukamoto(const CompiledTerm& t, double w, double min, double max,
                 const double* pool) noexcept;

/// Tsukamoto as fuzzylite 6 computes it (Compatibility::fuzzylite): ramp
/// `start + w (end - start)`; sigmoid as `tsukamoto` but unclamped; s-shape and
/// z-shape take, of two candidate roots (one of them mirrored by fuzzylite's
/// sign slip), the one whose membership is closer to w; concave
/// `(i - e) / membership(w) + 2e - i`. No clamping, the height ignored except
/// where fuzzylite evaluates the membership.
double tsukamoto_fuzzylite(const CompiledTerm& t, double w, double min, double max) noexcept;

/// For a piecewise-linear shape (is_piecewise_linear), appends the vertices of
/// its graph over [min, max] to `out`: x ascending, the first at x = min and
/// the last at x = max, a jump written as two vertices with the same x.
/// Between vertices the membership is linear.
void polyline(const CompiledTerm& t, double min, double max, const double* pool,
              std::vector<std::pair<double, double>>& out);

}  // namespace fuzzy::detail

#include "compiled_term_inl.hpp"
