#pragma once

// The fixed C99 helpers the generated code calls (min/max, the norms, the hedges, the
// membership shapes, the Tsukamoto inverses and the exact piecewise-linear sweep): each
// the engine's formula written again in C, operation for operation, so that the generated
// code rounds as the engine does. Internal to the library (codegen.cpp).

#include <set>
#include <string>
#include <string_view>

#include <fuzzy/hedge.hpp>
#include <fuzzy/norm.hpp>
#include <fuzzy/term.hpp>

namespace fuzzy::detail::codegen {

/// The helper names (keys of the snippet table) for a t-norm, s-norm, hedge, shape, and
/// a shape's Tsukamoto inverse: "tn_minimum", "sn_maximum", "h_very", "mu_triangle",
/// "tsk_ramp". The C function is the prefix followed by the key (`tipper_tn_minimum`).
std::string helper(TNorm norm);
std::string helper(SNorm norm);
std::string helper(Hedge hedge);
std::string membership_helper(Shape shape);
std::string tsukamoto_helper(Shape shape);

/// The sweep and the three integral defuzzifiers that use it ("pl_centroid",
/// "pl_bisector", "pl_maximum"), which need P_MAX_BREAKPOINTS and P_MAX_ACTS defined.
inline constexpr std::string_view k_pl_centroid = "pl_centroid";
inline constexpr std::string_view k_pl_bisector = "pl_bisector";
inline constexpr std::string_view k_pl_maximum = "pl_maximum";
inline constexpr std::string_view k_clamp = "clamp";
/// detail::activate: `P_activate(kind, strengths, act, n, count, threshold, comparison)`,
/// kind 1 first, 2 last, 3 highest, 4 lowest, 5 proportional, 6 threshold; comparison the
/// value of Activation::Comparison (0 <, 1 <=, 2 ==, 3 !=, 4 >=, 5 >).
inline constexpr std::string_view k_activate = "activate";

/// The C text of the helpers `needed` and of everything they call, in an order where each
/// comes after what it calls; every `P_` of the snippets replaced by `prefix` + "_".
std::string emit_helpers(const std::set<std::string>& needed, const std::string& prefix);

}  // namespace fuzzy::detail::codegen
