// The evaluation hot path: one sample through the compiled engine (detail::run and the
// pieces it calls), the scratch layout, and Engine::evaluate. Batch evaluation
// (engine_batch.cpp) and explain() (engine_explain.cpp) run the same detail::run.

#include <fuzzy/engine.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fuzzy/error.hpp>

#include "engine_impl.hpp"
#include "hedge_inl.hpp"
#include "norm_inl.hpp"

namespace fuzzy {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
/// fuzzylite's tolerance (fuzzylite::macheps) in its comparisons.
constexpr double k_fuzzylite_epsilon = 1e-6;

std::byte* align64(std::byte* p) {
  const auto v = reinterpret_cast<std::uintptr_t>(p);
  return p + ((64 - v % 64) % 64);
}

}  // namespace

namespace detail {

std::byte* thread_scratch(std::size_t bytes) {
  thread_local std::vector<std::byte> buffer;
  if (buffer.size() < bytes + 64) buffer.resize(bytes + 64);
  return buffer.data();
}

}  // namespace detail

detail::Scratch Engine::Impl::carve(std::byte* buffer) const noexcept {
  std::byte* p = align64(buffer);
  detail::Scratch s;
  auto take_doubles = [&](std::size_t n) {
    double* d = reinterpret_cast<double*>(p);
    p += n * sizeof(double);
    return d;
  };
  s.values = take_doubles(inputs.size() + outputs.size());
  s.memberships = take_doubles(input_terms.size());
  s.strengths = take_doubles(rules.size());
  s.activations = take_doubles(rules.size());
  s.breakpoints = take_doubles(n_breakpoints);
  s.breakpoints_own = take_doubles(n_breakpoints_own);
  s.line_left = take_doubles(n_sweep);
  s.line_right = take_doubles(n_sweep);
  p = align64(p);
  s.activated = reinterpret_cast<detail::Activated*>(p);
  p += n_activated * sizeof(detail::Activated);
  p = align64(p);
  s.cursors = reinterpret_cast<std::uint32_t*>(p);
  p += n_sweep * sizeof(std::uint32_t);
  s.counts = reinterpret_cast<std::uint32_t*>(p);
  p += outputs.size() * sizeof(std::uint32_t);
  p = align64(p);
  s.slots = reinterpret_cast<std::int32_t*>(p);
  p += output_terms.size() * sizeof(std::int32_t);
  p = align64(p);
  s.order = reinterpret_cast<std::uint32_t*>(p);
  p += n_order * sizeof(std::uint32_t);
  p = align64(p);
  s.nonzero = reinterpret_cast<std::uint32_t*>(p);
  s.nonzero_count = s.nonzero + input_terms.size();
  s.candidates = s.nonzero_count + inputs.size();
  p = reinterpret_cast<std::byte*>(s.candidates + n_candidates);
  p = align64(p);
  s.marks = reinterpret_cast<std::uint64_t*>(p);
  return s;
}

namespace detail {
namespace {

double apply_hedges(const Engine::Impl& im, std::uint32_t offset, std::uint8_t count,
                    double x) noexcept {
  for (std::uint32_t h = offset + count; h > offset; --h) x = detail::hedge(im.hedges[h - 1], x);
  return x;
}

// The degree output term `term` has been activated to so far: its
// activations folded by the output's aggregation (summed without one), as
// fuzzylite's Aggregated::activationDegree.
double output_degree(const Engine::Impl& im, std::uint32_t output, std::uint32_t term,
                     const Scratch& s) noexcept {
  const CompiledOutput& co = im.outputs[output];
  const Activated* acts = s.activated + co.act_offset;
  double result = 0.0;
  for (std::uint32_t k = 0; k < s.counts[output]; ++k) {
    if (acts[k].term != term) continue;
    result = co.has_aggregation ? detail::snorm(co.aggregation, result, acts[k].degree)
                                : result + acts[k].degree;
  }
  return result;
}

double antecedent(const Engine::Impl& im, const CompiledRule& r, const CompiledBlock& b,
                  const Scratch& s) noexcept {
  const double* mu = s.memberships;
  double stack[k_max_stack];
  std::size_t top = 0;
  for (std::uint32_t i = r.op_begin; i < r.op_end; ++i) {
    const RuleOp& op = im.ops[i];
    switch (op.code) {
      case RuleOp::proposition: {
        if (op.membership == k_disabled) {
          stack[top++] = 0.0;
          break;
        }
        double m = op.membership == k_any ? 1.0 : mu[op.membership];
        if (op.hedge_count != 0) m = apply_hedges(im, op.hedge_offset, op.hedge_count, m);
        stack[top++] = m;
        break;
      }
      case RuleOp::output_proposition: {
        double m = op.membership == k_any ? 1.0 : output_degree(im, op.output, op.membership, s);
        if (op.hedge_count != 0) m = apply_hedges(im, op.hedge_offset, op.hedge_count, m);
        stack[top++] = m;
        break;
      }
      case RuleOp::conjunction:
        --top;
        stack[top - 1] = detail::tnorm(b.conjunction, stack[top - 1], stack[top]);
        break;
      case RuleOp::disjunction:
        --top;
        stack[top - 1] = detail::snorm(b.disjunction, stack[top - 1], stack[top]);
        break;
    }
  }
  return top == 1 ? stack[0] : 0.0;
}

bool compare(Activation::Comparison c, double a, double b) noexcept {
  switch (c) {
    case Activation::Comparison::less:
      return a < b;
    case Activation::Comparison::less_equal:
      return a <= b;
    case Activation::Comparison::equal:
      return a == b;
    case Activation::Comparison::not_equal:
      return a != b;
    case Activation::Comparison::greater_equal:
      return a >= b;
    case Activation::Comparison::greater:
      return a > b;
  }
  return false;
}

// Chooses the activated rules of block `b`: activations[r] = degree or 0.
void activate(const CompiledBlock& b, const double* strength, double* act) noexcept {
  const std::uint32_t lo = b.rule_begin, hi = b.rule_end;
  const Activation& a = b.activation;
  for (std::uint32_t r = lo; r < hi; ++r) act[r] = 0.0;
  switch (a.kind) {
    case Activation::Kind::general:
      for (std::uint32_t r = lo; r < hi; ++r) act[r] = strength[r] > 0.0 ? strength[r] : 0.0;
      break;
    case Activation::Kind::first: {
      int n = 0;
      for (std::uint32_t r = lo; r < hi && n < a.count; ++r) {
        if (strength[r] > 0.0 && strength[r] >= a.threshold) {
          act[r] = strength[r];
          ++n;
        }
      }
      break;
    }
    case Activation::Kind::last: {
      int n = 0;
      for (std::uint32_t r = hi; r > lo && n < a.count; --r) {
        if (strength[r - 1] > 0.0 && strength[r - 1] >= a.threshold) {
          act[r - 1] = strength[r - 1];
          ++n;
        }
      }
      break;
    }
    case Activation::Kind::highest:
    case Activation::Kind::lowest: {
      const bool highest = a.kind == Activation::Kind::highest;
      for (int n = 0; n < a.count; ++n) {
        std::uint32_t best = hi;
        for (std::uint32_t r = lo; r < hi; ++r) {
          if (!(strength[r] > 0.0) || act[r] > 0.0) continue;
          if (best == hi ||
              (highest ? strength[r] > strength[best] : strength[r] < strength[best])) {
            best = r;
          }
        }
        if (best == hi) break;
        act[best] = strength[best];
      }
      break;
    }
    case Activation::Kind::proportional: {
      double sum = 0.0;
      for (std::uint32_t r = lo; r < hi; ++r) {
        if (strength[r] > 0.0) sum += strength[r];
      }
      if (sum > 0.0) {
        for (std::uint32_t r = lo; r < hi; ++r) {
          act[r] = strength[r] > 0.0 ? strength[r] / sum : 0.0;
        }
      }
      break;
    }
    case Activation::Kind::threshold:
      for (std::uint32_t r = lo; r < hi; ++r) {
        if (strength[r] > 0.0 && compare(a.comparison, strength[r], a.threshold)) {
          act[r] = strength[r];
        }
      }
      break;
  }
}

// fuzzylite's Highest / Lowest (Compatibility::fuzzylite). fuzzylite pushes
// the rules with strength > 0, in rule order, into a std::priority_queue ordered
// by strength (Highest: `a < b`, a max-heap; Lowest: `a > b`), then pops and
// triggers `count` of them. Among equal strengths the heap, not the rule order,
// decides which come out first. std::push_heap and std::pop_heap are the
// algorithm std::priority_queue runs, so they reproduce its order exactly. Sets
// activations[r] and returns the popped rules in pop order: order[n - 1],
// order[n - 2], ..., order[n - popped] (pop_heap moves the top to the end).
void activate_ranked_fuzzylite(const CompiledBlock& b, const double* strength, double* act,
                               std::uint32_t* order, std::uint32_t& n,
                               std::uint32_t& popped) noexcept {
  const bool highest = b.activation.kind == Activation::Kind::highest;
  const auto by_strength = [&](std::uint32_t x, std::uint32_t y) {
    return highest ? strength[x] < strength[y] : strength[x] > strength[y];
  };
  n = 0;
  for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) {
    act[r] = 0.0;
    if (!(strength[r] > 0.0)) continue;
    order[n++] = r;
    std::push_heap(order, order + n, by_strength);
  }
  popped = 0;
  for (std::uint32_t size = n; size > 0 && popped < static_cast<std::uint32_t>(b.activation.count);
       --size, ++popped) {
    std::pop_heap(order, order + size, by_strength);
    act[order[size - 1]] = strength[order[size - 1]];
  }
}

}  // namespace

namespace {

// Adds the activations of rule r (activated to degree a) to its outputs.
void trigger(const Engine::Impl& im, std::size_t r, double a, Scratch& s) noexcept {
  const CompiledRule& rule = im.rules[r];
  const TNorm implication = im.blocks[rule.block].implication;
  double carried = a;  // fuzzylite: a consequent's hedges carry over to the next ones
  for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
    const CompiledConsequent& cc = im.consequents[c];
    const CompiledOutput& co = im.outputs[cc.output];
    if (!co.enabled) continue;
    double d = im.fuzzylite ? carried : a;
    if (cc.hedge_count != 0) d = apply_hedges(im, cc.hedge_offset, cc.hedge_count, d);
    carried = d;
    // A degree <= 0 (hedges can give one: `extremely` of a strength 2 from an
    // unbounded-sum `or` is -1) activates nothing; fuzzylite adds it all the
    // same, and so does Compatibility::fuzzylite (a NaN degree excepted).
    if (!(d > 0.0) && !(im.fuzzylite && !std::isnan(d))) continue;
    Activated* acts = s.activated + co.act_offset;
    std::uint32_t& n = s.counts[cc.output];
    // Activations of one term combine exactly when the aggregation allows
    // it: max_i I(d_i, mu) = I(max_i d_i, mu) for any monotone implication;
    // weighted defuzzifiers with an aggregation combine weights by it.
    // Weighted defuzzifiers never use the implication, so it does not
    // separate their activations; integral ones merge per (term, implication).
    const bool integral = is_integral(co.defuzzifier);
    const bool merge = co.has_aggregation && (!integral || co.aggregation == SNorm::maximum);
    if (merge) {
      std::int32_t& slot = s.slots[cc.term];
      std::int32_t found = -1;
      if (slot >= 0) {
        if (!integral || acts[slot].implication == implication) {
          found = slot;
        } else {
          // Rare: the term fired from blocks with different implications.
          for (std::uint32_t k = 0; k < n; ++k) {
            if (acts[k].term == cc.term && acts[k].implication == implication) {
              found = static_cast<std::int32_t>(k);
            }
          }
        }
      }
      if (found >= 0) {
        acts[found].degree = detail::snorm(co.aggregation, acts[found].degree, d);
        continue;
      }
      if (slot < 0) slot = static_cast<std::int32_t>(n);
    }
    acts[n++] = Activated{d, cc.term, implication};
  }
}

double strength(const Engine::Impl& im, std::size_t r, bool any_nan, const Scratch& s) noexcept {
  const CompiledRule& rule = im.rules[r];
  double a;
  if (rule.flat) {
    // T(0, x) = 0 for every t-norm: stop at the first zero membership.
    const RuleOp* ops = im.ops.data();
    const TNorm conj = im.blocks[rule.block].conjunction;
    a = s.memberships[ops[rule.op_begin].membership];
    for (std::uint32_t i = rule.op_begin + 1; i < rule.op_end && a != 0.0; i += 2) {
      a = detail::tnorm(conj, a, s.memberships[ops[i].membership]);
    }
  } else {
    a = antecedent(im, rule, im.blocks[rule.block], s);
  }
  double w = rule.weight * a;
  if (any_nan) {
    for (std::uint32_t k = rule.input_begin; k < rule.input_end; ++k) {
      if (std::isnan(s.values[im.rule_inputs[k]])) w = 0.0;
    }
  }
  if (std::isnan(w)) return 0.0;
  // fuzzylite fires a rule only when Op::isGt(strength, 0): at least 1e-6.
  if (im.fuzzylite && w < k_fuzzylite_epsilon) return 0.0;
  return w;
}

// Sparse evaluation: the rules of block `b` that may fire, ascending, into
// s.candidates; returns their number. A grouped rule may fire only when every one
// of its memberships is non-zero (engine_compile.cpp says why skipping the others is
// exact), so only the cells of non-zero terms are visited; the other rules are all
// candidates. Rule order (a bit per rule of the block, read back in order) keeps the
// activations, and so the defuzzifiers' sums, in the dense path's order, and lets a
// rule that reads an output see what the rules before it activated.
std::uint32_t candidates(const Engine::Impl& im, const CompiledBlock& b, Scratch& s) noexcept {
  const std::uint32_t lo = b.rule_begin;
  const std::uint32_t words = (b.rule_end - lo + 63) / 64;
  std::uint64_t* mark = s.marks;
  for (std::uint32_t w = 0; w < words; ++w) mark[w] = 0;
  const auto set = [&](std::uint32_t r) { mark[(r - lo) >> 6] |= 1ull << ((r - lo) & 63); };
  for (std::uint32_t gi = b.group_begin; gi < b.group_end; ++gi) {
    const SparseGroup& g = im.sparse_groups[gi];
    const SparsePosition* pos = im.sparse_positions.data() + g.position_begin;
    const std::uint32_t k = g.position_end - g.position_begin;
    const std::uint32_t* cells = im.sparse_cells.data() + g.cell_begin;
    const std::uint32_t* nz[k_max_sparse_positions];
    std::uint32_t count[k_max_sparse_positions], at[k_max_sparse_positions];
    bool empty = false;
    for (std::uint32_t j = 0; j < k; ++j) {
      nz[j] = s.nonzero + im.inputs[pos[j].input].term_begin;
      count[j] = s.nonzero_count[pos[j].input];
      at[j] = 0;
      empty = empty || count[j] == 0;
    }
    if (empty) continue;
    for (;;) {
      std::uint32_t cell = 0;
      for (std::uint32_t j = 0; j < k; ++j) cell += nz[j][at[j]] * pos[j].stride;
      for (std::uint32_t c = cells[cell]; c < cells[cell + 1]; ++c) set(im.sparse_rules[c]);
      std::uint32_t j = 0;
      while (j < k && ++at[j] == count[j]) at[j++] = 0;
      if (j == k) break;
    }
  }
  for (std::uint32_t i = b.other_begin; i < b.other_end; ++i) set(im.sparse_others[i]);
  std::uint32_t* out = s.candidates;
  std::uint32_t n = 0;
  for (std::uint32_t w = 0; w < words; ++w) {
    for (std::uint64_t bits = mark[w]; bits != 0; bits &= bits - 1) {
      out[n++] = lo + 64 * w + static_cast<std::uint32_t>(std::countr_zero(bits));
    }
  }
  return n;
}

}  // namespace

void run(const Engine::Impl& im, const double* inputs, double* outputs, Scratch& s,
         const double* previous, Path path) noexcept {
  const std::size_t n_in = im.inputs.size();
  const std::size_t n_out = im.outputs.size();
  bool any_nan = false;
  for (std::size_t i = 0; i < n_in; ++i) {
    const CompiledInput& ci = im.inputs[i];
    double x = inputs[i];
    if (std::isnan(x)) {
      any_nan = true;
    } else if (ci.lock_range) {
      x = std::clamp(x, ci.min, ci.max);
    }
    s.values[i] = x;
  }
  for (std::size_t o = 0; o < n_out; ++o) s.values[n_in + o] = k_nan;
  // Function terms of an input may read every input: memberships come after.
  const bool sparse = path == Path::sparse && !im.sparse_groups.empty();
  for (std::size_t i = 0; i < n_in; ++i) {
    const CompiledInput& ci = im.inputs[i];
    const double x = s.values[i];
    if (sparse && ci.by_support) {
      // Only the terms whose support holds x; the others are exactly 0 and no rule that
      // is visited reads them.
      std::uint32_t* nz = s.nonzero + ci.term_begin;
      std::uint32_t n = 0;
      if (!std::isnan(x)) {
        const double* pts = im.support_points.data() + ci.point_begin;
        const std::uint32_t np = ci.point_end - ci.point_begin;
        const auto k = static_cast<std::uint32_t>(std::lower_bound(pts, pts + np, x) - pts);
        const std::uint32_t slot = 2 * k + (k < np && pts[k] == x ? 1 : 0);
        const std::uint32_t* sl = im.slots.data() + ci.slot_begin;
        for (std::uint32_t j = sl[slot]; j < sl[slot + 1]; ++j) {
          const std::uint32_t local = im.slot_terms[j];
          const CompiledTerm& term = im.input_terms[ci.term_begin + local];
          const double m = term.shape == Shape::triangle ? triangle_membership(term, x)
                                                         : trapezoid_membership(term, x);
          s.memberships[ci.term_begin + local] = m;
          if (m != 0.0) nz[n++] = local;
        }
      }
      s.nonzero_count[i] = n;
      continue;
    }
    for (std::uint32_t t = ci.term_begin; t < ci.term_end; ++t) {
      const CompiledTerm& term = im.input_terms[t];
      double m = 0.0;
      if (std::isnan(x)) {
        m = 0.0;
      } else if (term.shape == Shape::triangle) {  // the common shapes inline
        m = triangle_membership(term, x);
      } else if (term.shape == Shape::trapezoid) {
        m = trapezoid_membership(term, x);
      } else {
        m = membership(term, x, im.pool.data(), s.values);
      }
      s.memberships[t] = m;
    }
    if (sparse) {
      std::uint32_t* nz = s.nonzero + ci.term_begin;
      std::uint32_t n = 0;
      for (std::uint32_t t = ci.term_begin; t < ci.term_end; ++t) {
        if (s.memberships[t] != 0.0) nz[n++] = t - ci.term_begin;  // NaN counts as non-zero
      }
      s.nonzero_count[i] = n;
    }
  }

  for (std::size_t o = 0; o < n_out; ++o) {
    s.counts[o] = 0;
    const CompiledOutput& co = im.outputs[o];
    for (std::uint32_t t = co.term_begin; t < co.term_end; ++t) s.slots[t] = -1;
  }
  // Blocks in order, as fuzzylite: a rule that reads an output sees what the
  // rules before it activated. `general` triggers each rule as soon as its
  // strength is known; the other methods choose among the block's rules first.
  for (const CompiledBlock& b : im.blocks) {
    if (sparse && b.group_end > b.group_begin) {
      const std::uint32_t n = candidates(im, b, s);
      if (b.activation.kind == Activation::Kind::general) {
        for (std::uint32_t k = 0; k < n; ++k) {
          const std::uint32_t r = s.candidates[k];
          const double w = strength(im, r, any_nan, s);
          s.strengths[r] = w;
          s.activations[r] = w > 0.0 ? w : 0.0;
          if (w > 0.0) trigger(im, r, w, s);
        }
        continue;
      }
      // The other methods choose among the rules with a strength > 0: a skipped
      // rule's strength is never > 0, and 0 stands in for it.
      for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) s.strengths[r] = 0.0;
      for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t r = s.candidates[k];
        s.strengths[r] = strength(im, r, any_nan, s);
      }
    } else if (b.activation.kind == Activation::Kind::general) {
      for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) {
        const double w = strength(im, r, any_nan, s);
        s.strengths[r] = w;
        s.activations[r] = w > 0.0 ? w : 0.0;
        if (w > 0.0) trigger(im, r, w, s);
      }
      continue;
    } else {
      for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) {
        s.strengths[r] = strength(im, r, any_nan, s);
      }
    }
    if (im.fuzzylite && (b.activation.kind == Activation::Kind::highest ||
                         b.activation.kind == Activation::Kind::lowest)) {
      // fuzzylite triggers the rules in the order it pops them.
      std::uint32_t n = 0, popped = 0;
      activate_ranked_fuzzylite(b, s.strengths, s.activations, s.order, n, popped);
      for (std::uint32_t k = 0; k < popped; ++k) {
        const std::uint32_t r = s.order[n - 1 - k];
        trigger(im, r, s.activations[r], s);
      }
      continue;
    }
    activate(b, s.strengths, s.activations);
    for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) {
      if (s.activations[r] > 0.0) trigger(im, r, s.activations[r], s);
    }
  }

  for (std::size_t o = 0; o < n_out; ++o) {
    const CompiledOutput& co = im.outputs[o];
    double y = k_nan;
    if (co.enabled) {
      const std::span<const Activated> acts(s.activated + co.act_offset, s.counts[o]);
      if (acts.empty()) {
        // fuzzylite's lock-previous: nothing fired, keep the last value.
        const bool keep = co.lock_previous && previous != nullptr && !std::isnan(previous[o]);
        y = keep ? previous[o] : co.default_value;
      } else {
        y = defuzzify(im, o, acts, s.values, s);
        if (std::isnan(y)) y = co.default_value;
      }
      if (co.lock_range && !std::isnan(y)) y = std::clamp(y, co.min, co.max);
    }
    s.values[n_in + o] = y;
    outputs[o] = y;
  }
}

}  // namespace detail

void Engine::evaluate(std::span<const double> inputs, std::span<double> outputs) const noexcept {
  const Impl& im = *impl_;
  if (inputs.size() != im.inputs.size() || outputs.size() != im.outputs.size()) {
    std::fill(outputs.begin(), outputs.end(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (im.scratch_bytes <= detail::k_stack_scratch) {
    alignas(64) std::byte buffer[detail::k_stack_scratch];
    detail::Scratch s = im.carve(buffer);
    detail::run(im, inputs.data(), outputs.data(), s);
  } else {
    detail::Scratch s = im.carve(detail::thread_scratch(im.scratch_bytes));
    detail::run(im, inputs.data(), outputs.data(), s);
  }
}

void Engine::evaluate(std::span<const double> inputs, std::span<const double> previous,
                      std::span<double> outputs) const noexcept {
  const Impl& im = *impl_;
  if (inputs.size() != im.inputs.size() || outputs.size() != im.outputs.size() ||
      previous.size() != im.outputs.size()) {
    std::fill(outputs.begin(), outputs.end(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (im.scratch_bytes <= detail::k_stack_scratch) {
    alignas(64) std::byte buffer[detail::k_stack_scratch];
    detail::Scratch s = im.carve(buffer);
    detail::run(im, inputs.data(), outputs.data(), s, previous.data());
  } else {
    detail::Scratch s = im.carve(detail::thread_scratch(im.scratch_bytes));
    detail::run(im, inputs.data(), outputs.data(), s, previous.data());
  }
}

std::vector<double> Engine::evaluate(std::span<const double> inputs) const {
  if (inputs.size() != input_count()) {
    throw Error("evaluate: expected " + std::to_string(input_count()) + " inputs, got " +
                std::to_string(inputs.size()));
  }
  std::vector<double> out(output_count());
  evaluate(inputs, out);
  return out;
}

}  // namespace fuzzy
