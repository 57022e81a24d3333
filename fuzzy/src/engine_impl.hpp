#pragma once

// The compiled form of an Engine and the pieces of its evaluation.
// Internal to the library: layouts may change at any time.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>

#include "compiled_term.hpp"

namespace fuzzy::detail {

/// A vertex of a piecewise-linear membership function.
struct Vertex {
  double x;
  double y;
};

/// One instruction of a rule antecedent compiled to postfix form.
struct RuleOp {
  enum Code : std::uint8_t { proposition, output_proposition, conjunction, disjunction };
  Code code = proposition;
  std::uint8_t hedge_count = 0;
  /// proposition: global index of the input term (into Impl::input_terms), or
  /// k_any. output_proposition: global index into Impl::output_terms, or k_any.
  std::uint32_t membership = 0;
  /// output_proposition: the output whose activations are read.
  std::uint32_t output = 0;
  /// Offset of the hedges in Impl::hedges (applied from the last to the first).
  std::uint32_t hedge_offset = 0;
};
inline constexpr std::uint32_t k_any = 0xffffffffu;
/// RuleOp::membership of a proposition on a disabled input: always 0.
inline constexpr std::uint32_t k_disabled = 0xfffffffeu;

struct CompiledConsequent {
  std::uint32_t output = 0;
  std::uint32_t term = 0;  ///< global index into Impl::output_terms
  std::uint32_t hedge_offset = 0;
  std::uint8_t hedge_count = 0;
};

struct CompiledRule {
  std::uint32_t block = 0;
  std::uint32_t op_begin = 0, op_end = 0;
  std::uint32_t consequent_begin = 0, consequent_end = 0;
  std::uint32_t input_begin = 0, input_end = 0;  ///< inputs mentioned (Impl::rule_inputs)
  double weight = 1.0;
  /// The antecedent is `p0 p1 and p2 and ...` over plain input propositions
  /// (no hedges, no `any`, no disabled input, no output): strength() folds
  /// the memberships directly instead of running the stack machine.
  bool flat = false;
};

struct CompiledBlock {
  TNorm conjunction = TNorm::minimum;
  SNorm disjunction = SNorm::maximum;
  TNorm implication = TNorm::minimum;
  Activation activation;
  std::uint32_t rule_begin = 0, rule_end = 0;
  /// Sparse evaluation (run() with Path::sparse): the block's groups
  /// (Impl::sparse_groups) and the rules in none of them (Impl::sparse_others,
  /// ascending). No groups: the block is evaluated densely.
  std::uint32_t group_begin = 0, group_end = 0;
  std::uint32_t other_begin = 0, other_end = 0;
};

/// Flat rules of one block whose antecedents read the same inputs in the same
/// order (a rule table's cells, or any such conjunctions), indexed by their
/// terms: cell = sum over positions of (term within its input) * stride. The
/// rules of cell c are Impl::sparse_rules[sparse_cells[cell_begin + c] ..
/// sparse_cells[cell_begin + c + 1]), ascending. Only rules that cannot fire when
/// one of their memberships is 0 are grouped (see engine_compile.cpp).
struct SparseGroup {
  std::uint32_t position_begin = 0, position_end = 0;  ///< into Impl::sparse_positions
  std::uint32_t cell_begin = 0;                        ///< into Impl::sparse_cells
};

struct SparsePosition {
  std::uint32_t input = 0;
  std::uint32_t stride = 0;
};
/// The most propositions of a grouped rule.
inline constexpr std::size_t k_max_sparse_positions = 8;

struct CompiledInput {
  double min = 0.0, max = 1.0;
  bool lock_range = false;
  std::uint32_t term_begin = 0, term_end = 0;  ///< into Impl::input_terms
  /// Sparse evaluation, when every term is a triangle or a trapezoid (exactly 0 outside
  /// its closed support) and only grouped rules read them: the sorted support ends
  /// are Impl::support_points[point_begin, point_end); slot 2i is the open interval
  /// below point i (2n: above the last), slot 2i + 1 the point itself, and slot k
  /// lists the terms whose support meets it, Impl::slot_terms[slots[slot_begin + k] ..
  /// slots[slot_begin + k + 1]). Only those terms' memberships are computed.
  bool by_support = false;
  std::uint32_t point_begin = 0, point_end = 0;
  std::uint32_t slot_begin = 0;
};

struct CompiledOutput {
  double min = 0.0, max = 1.0;
  bool enabled = true;
  bool lock_range = false;
  bool lock_previous = false;
  bool has_aggregation = true;
  SNorm aggregation = SNorm::maximum;
  Defuzzifier defuzzifier = Defuzzifier::centroid;
  int resolution = 0;             ///< 0: exact
  bool piecewise_linear = false;  ///< the exact sweep may apply (see defuzzify())
  double default_value = 0.0;
  std::uint32_t term_begin = 0, term_end = 0;  ///< into Impl::output_terms
  std::uint32_t act_offset = 0;                ///< start of this output's activations in scratch
  std::uint32_t act_capacity = 0;              ///< consequents that can target this output
};

/// One activated term of an output: the term, the degree it fired with
/// (after consequent hedges), and the implication of its rule block.
struct Activated {
  double degree = 0.0;
  std::uint32_t term = 0;
  TNorm implication = TNorm::minimum;
};

/// Scratch memory of one evaluation, carved from a caller-provided buffer.
struct Scratch {
  double* values = nullptr;           ///< clamped inputs, then the outputs computed so far
  double* memberships = nullptr;      ///< [input term]
  double* strengths = nullptr;        ///< [rule]
  double* activations = nullptr;      ///< [rule], 0 when not activated
  double* breakpoints = nullptr;      ///< piecewise-linear sweep
  double* breakpoints_own = nullptr;  ///< piecewise-linear sweep: one activation's
  double* line_left = nullptr;        ///< piecewise-linear sweep, per activation
  double* line_right = nullptr;
  Activated* activated = nullptr;  ///< per output at CompiledOutput::act_offset
  std::uint32_t* cursors = nullptr;
  std::uint32_t* counts = nullptr;  ///< activations per output
  std::int32_t* slots = nullptr;    ///< [output term] merge slots
  /// fuzzylite's highest/lowest (Compatibility::fuzzylite): the heap of rules.
  std::uint32_t* order = nullptr;
  /// Sparse evaluation: the terms (index within their input) with a membership
  /// other than 0, per input at CompiledInput::term_begin, and their number.
  std::uint32_t* nonzero = nullptr;
  std::uint32_t* nonzero_count = nullptr;
  /// Sparse evaluation: the rules of one block to visit, ascending.
  std::uint32_t* candidates = nullptr;
  std::uint64_t* marks = nullptr;  ///< a bit per rule of that block
};

/// How run() visits the rules. Both give the same outputs, bit for bit;
/// `dense` also leaves every rule's strength and activation in the scratch
/// (explain() reads them), `sparse` only those of the rules it visited.
enum class Path : std::uint8_t { sparse, dense };

}  // namespace fuzzy::detail

namespace fuzzy {

struct Engine::Impl {
  EngineSpec spec;
  std::string type;
  /// spec.compatibility == Compatibility::fuzzylite.
  bool fuzzylite = false;

  std::vector<double> pool;  ///< term parameters that do not fit in CompiledTerm
  std::vector<detail::CompiledInput> inputs;
  std::vector<detail::CompiledTerm> input_terms;
  std::vector<detail::CompiledOutput> outputs;
  std::vector<detail::CompiledTerm> output_terms;
  std::vector<std::uint8_t> output_term_tsukamoto;  ///< weighted: invert (1) or read value (0)
  std::vector<std::uint32_t> poly_begin, poly_end;  ///< [output term] into vertices
  std::vector<detail::Vertex> vertices;
  /// [vertex k] (y[k+1] - y[k]) / (x[k+1] - x[k]) where x[k+1] > x[k], else 0.
  std::vector<double> slopes;
  std::vector<detail::CompiledBlock> blocks;
  std::vector<detail::CompiledRule> rules;
  std::vector<std::string> rule_texts;
  std::vector<detail::RuleOp> ops;
  std::vector<detail::CompiledConsequent> consequents;
  std::vector<Hedge> hedges;
  std::vector<std::uint32_t> rule_inputs;
  std::size_t max_stack = 1;
  std::vector<detail::SparseGroup> sparse_groups;
  std::vector<detail::SparsePosition> sparse_positions;
  std::vector<std::uint32_t> sparse_cells;
  std::vector<std::uint32_t> sparse_rules;
  std::vector<std::uint32_t> sparse_others;
  std::vector<double> support_points;
  std::vector<std::uint32_t> slots;
  std::vector<std::uint32_t> slot_terms;

  // Scratch sizes, in elements.
  std::size_t n_activated = 0;
  std::size_t n_breakpoints = 0;
  std::size_t n_breakpoints_own = 0;  ///< the most breakpoints of one activation
  std::size_t n_sweep = 0;
  std::size_t n_order = 0;  ///< rules of the largest highest/lowest block, under fuzzylite only
  std::size_t n_candidates = 0;  ///< rules of the largest block with sparse groups
  std::size_t scratch_bytes = 0;

  /// Lays the scratch arrays out in `buffer` (scratch_bytes long, 64-aligned).
  detail::Scratch carve(std::byte* buffer) const noexcept;
};

namespace detail {

/// Scratch that Engine::evaluate and each batch thread keep on the stack; an engine
/// that needs more uses `thread_scratch`.
inline constexpr std::size_t k_stack_scratch = 32 * 1024;
/// The deepest antecedent the stack machine evaluates (deeper rules do not compile).
inline constexpr std::size_t k_max_stack = 256;

/// Fills `im` from `im.spec` (engine_compile.cpp): validates and resolves the spec,
/// compiles terms and rules, sizes the scratch. @throws Error (located) when invalid.
void compile(Engine::Impl& im);

/// The calling thread's scratch buffer, at least `bytes` + 64 bytes long (grown on
/// demand, kept for the thread's later calls), for engines too large for the stack.
std::byte* thread_scratch(std::size_t bytes);

/// Evaluates `inputs` into `outputs` using scratch `s`; the activations of
/// each output stay in `s` for explain().
/// `previous` (may be null) holds the outputs of the caller's previous
/// evaluation, for `lock_previous` outputs. `path`: see Path.
void run(const Engine::Impl& im, const double* inputs, double* outputs, Scratch& s,
         const double* previous = nullptr, Path path = Path::sparse) noexcept;

/// The aggregated membership of output `o` at x, given its activations.
double aggregated_membership(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                             const double* inputs, double x) noexcept;

/// Crisp value of output `o` from its activations (NaN when the set is empty
/// or has no area; the caller applies the default).
double defuzzify(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                 const double* inputs, Scratch& s) noexcept;

}  // namespace detail
}  // namespace fuzzy
