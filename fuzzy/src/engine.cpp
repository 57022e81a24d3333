#include <fuzzy/engine.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <system_error>
#include <thread>

#include <fuzzy/error.hpp>

#include "engine_impl.hpp"
#include "hedge_inl.hpp"
#include "norm_inl.hpp"
#include "resolved.hpp"

namespace fuzzy {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t k_stack_scratch = 32 * 1024;
constexpr std::size_t k_max_stack = 256;
/// fuzzylite's tolerance (fuzzylite::macheps) in its comparisons.
constexpr double k_fuzzylite_epsilon = 1e-6;

std::uint32_t u32(std::size_t n) {
  if (n > 0xfffffff0u) throw Error("rulebase too large to compile (more than 2^32 elements)");
  return static_cast<std::uint32_t>(n);
}

// Emits `e` in postfix order; returns the stack depth it needs.
std::size_t emit(const detail::ResolvedExpression& e, Engine::Impl& im,
                 std::vector<std::uint32_t>& used_inputs) {
  if (e.kind == RuleExpression::Kind::proposition && e.prop.output) {
    // fuzzylite's chained engines: the degree the output's term was
    // activated to by the rules before this one.
    detail::RuleOp op;
    op.code = detail::RuleOp::output_proposition;
    op.output = u32(e.prop.variable);
    if (!im.spec.outputs[e.prop.variable].enabled) {
      op.code = detail::RuleOp::proposition;
      op.membership = detail::k_disabled;
    } else if (e.prop.term) {
      op.membership = u32(im.outputs[e.prop.variable].term_begin + *e.prop.term);
    } else {
      op.membership = detail::k_any;
    }
    op.hedge_offset = u32(im.hedges.size());
    if (e.prop.hedges.size() > 255) throw Error("more than 255 hedges in a proposition");
    op.hedge_count = static_cast<std::uint8_t>(e.prop.hedges.size());
    im.hedges.insert(im.hedges.end(), e.prop.hedges.begin(), e.prop.hedges.end());
    im.ops.push_back(op);
    return 1;
  }
  if (e.kind == RuleExpression::Kind::proposition) {
    detail::RuleOp op;
    op.code = detail::RuleOp::proposition;
    if (!im.spec.inputs[e.prop.variable].enabled) {
      // As fuzzylite: a proposition on a disabled input is 0, hedges or not.
      op.membership = detail::k_disabled;
    } else if (e.prop.term) {
      op.membership = u32(im.inputs[e.prop.variable].term_begin + *e.prop.term);
    } else {
      op.membership = detail::k_any;
    }
    op.hedge_offset = u32(im.hedges.size());
    if (e.prop.hedges.size() > 255) throw Error("more than 255 hedges in a proposition");
    op.hedge_count = static_cast<std::uint8_t>(e.prop.hedges.size());
    im.hedges.insert(im.hedges.end(), e.prop.hedges.begin(), e.prop.hedges.end());
    im.ops.push_back(op);
    used_inputs.push_back(u32(e.prop.variable));
    return 1;
  }
  // Left-associative chains are flattened by the parser into nested binary
  // nodes; emitting left then right keeps the depth at most 1 + depth(right).
  const std::size_t left = emit(e.operands[0], im, used_inputs);
  const std::size_t right = emit(e.operands[1], im, used_inputs);
  detail::RuleOp op;
  op.code = e.kind == RuleExpression::Kind::conjunction ? detail::RuleOp::conjunction
                                                        : detail::RuleOp::disjunction;
  im.ops.push_back(op);
  return std::max(left, 1 + right);
}

bool pl_aggregation(SNorm s) {
  return s == SNorm::maximum || s == SNorm::unbounded_sum || s == SNorm::bounded_sum;
}

std::size_t align_up(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }

void compile(Engine::Impl& im) {
  const EngineSpec& spec = im.spec;
  // Validates everything and resolves names to indices (throws Error).
  std::vector<detail::ResolvedRule> resolved = detail::resolve_rules(spec);
  im.type = infer_type(spec);
  im.fuzzylite = spec.compatibility == Compatibility::fuzzylite;

  // The variables a function term reads: the inputs, then the outputs.
  std::vector<std::string> input_names, all_names;
  for (const InputVariable& in : spec.inputs) input_names.push_back(in.name);
  all_names = input_names;
  for (const OutputVariable& out : spec.outputs) all_names.push_back(out.name);

  for (const InputVariable& in : spec.inputs) {
    detail::CompiledInput ci;
    ci.min = in.min;
    ci.max = in.max;
    ci.lock_range = in.lock_range;
    ci.term_begin = u32(im.input_terms.size());
    for (const Term& t : in.terms) {
      im.input_terms.push_back(detail::compile_term(t, im.pool, input_names));
    }
    ci.term_end = u32(im.input_terms.size());
    im.inputs.push_back(ci);
  }
  std::vector<std::pair<double, double>> poly;
  for (const OutputVariable& out : spec.outputs) {
    detail::CompiledOutput co;
    co.min = out.min;
    co.max = out.max;
    co.enabled = out.enabled;
    co.lock_range = out.lock_range;
    co.lock_previous = out.lock_previous;
    co.has_aggregation = out.aggregation.has_value();
    co.aggregation = out.aggregation.value_or(SNorm::maximum);
    co.defuzzifier = out.defuzzifier;
    co.resolution = out.resolution.value_or(0);
    co.default_value = out.default_value;
    co.term_begin = u32(im.output_terms.size());
    for (const Term& t : out.terms) {
      im.output_terms.push_back(detail::compile_term(t, im.pool, all_names));
      bool tsukamoto = false;
      if (out.weighted_type == WeightedType::tsukamoto) tsukamoto = true;
      if (out.weighted_type == WeightedType::automatic) tsukamoto = !is_takagi_sugeno(t.shape);
      im.output_term_tsukamoto.push_back(tsukamoto ? 1 : 0);
      im.poly_begin.push_back(u32(im.vertices.size()));
      if (is_piecewise_linear(t.shape)) {
        poly.clear();
        detail::polyline(im.output_terms.back(), out.min, out.max, im.pool.data(), poly);
        for (auto [x, y] : poly) im.vertices.push_back({x, y});
      }
      im.poly_end.push_back(u32(im.vertices.size()));
    }
    co.term_end = u32(im.output_terms.size());
    // Whether the exact sweep can apply; evaluation also checks that every
    // activated term is piecewise linear and every implication min or product.
    co.piecewise_linear =
        is_integral(out.defuzzifier) && co.has_aggregation && pl_aggregation(co.aggregation);
    im.outputs.push_back(co);
  }

  for (const RuleBlock& b : spec.rule_blocks) {
    detail::CompiledBlock cb;
    cb.conjunction = b.conjunction;
    cb.disjunction = b.disjunction;
    cb.implication = b.implication;
    cb.activation = b.activation;
    im.blocks.push_back(cb);
  }

  std::vector<std::uint32_t> used;
  for (std::size_t r = 0; r < resolved.size(); ++r) {
    const detail::ResolvedRule& rr = resolved[r];
    detail::CompiledRule cr;
    cr.block = u32(rr.block);
    cr.weight = rr.weight;
    cr.op_begin = u32(im.ops.size());
    used.clear();
    const std::size_t depth = emit(rr.antecedent, im, used);
    if (depth > k_max_stack) {
      throw Error("rule '" + rr.text + "' nests too deeply to evaluate");
    }
    im.max_stack = std::max(im.max_stack, depth);
    cr.op_end = u32(im.ops.size());
    {
      // A flat rule folds its memberships and stops at the first zero (see strength()).
      // That needs T(0, m) = 0, true of every t-norm for m in [0, 1]; constant, linear
      // and function terms (m may exceed 1, or be NaN) are left to the stack machine.
      auto plain = [&](const detail::RuleOp& op) {
        return op.code == detail::RuleOp::proposition && op.hedge_count == 0 &&
               op.membership != detail::k_any && op.membership != detail::k_disabled &&
               !is_takagi_sugeno(im.input_terms[op.membership].shape);
      };
      bool flat = cr.op_end > cr.op_begin && plain(im.ops[cr.op_begin]);
      for (std::uint32_t i = cr.op_begin + 1; flat && i < cr.op_end; i += 2) {
        flat = i + 1 < cr.op_end && plain(im.ops[i]) &&
               im.ops[i + 1].code == detail::RuleOp::conjunction;
      }
      cr.flat = flat;
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    cr.input_begin = u32(im.rule_inputs.size());
    im.rule_inputs.insert(im.rule_inputs.end(), used.begin(), used.end());
    cr.input_end = u32(im.rule_inputs.size());
    cr.consequent_begin = u32(im.consequents.size());
    for (const detail::ResolvedConsequent& c : rr.consequents) {
      detail::CompiledConsequent cc;
      cc.output = u32(c.output);
      cc.term = u32(im.outputs[c.output].term_begin + c.term);
      cc.hedge_offset = u32(im.hedges.size());
      if (c.hedges.size() > 255) throw Error("more than 255 hedges in a consequent");
      cc.hedge_count = static_cast<std::uint8_t>(c.hedges.size());
      im.hedges.insert(im.hedges.end(), c.hedges.begin(), c.hedges.end());
      im.consequents.push_back(cc);
      im.outputs[c.output].act_capacity += 1;
    }
    cr.consequent_end = u32(im.consequents.size());
    im.rules.push_back(cr);
    im.rule_texts.push_back(rr.text);
  }
  // Rules of a block are contiguous and in block order (resolve_rules' contract).
  for (std::size_t b = 0; b < im.blocks.size(); ++b) {
    auto first = std::find_if(im.rules.begin(), im.rules.end(),
                              [&](const detail::CompiledRule& r) { return r.block == b; });
    auto last = std::find_if(first, im.rules.end(),
                             [&](const detail::CompiledRule& r) { return r.block != b; });
    im.blocks[b].rule_begin = u32(static_cast<std::size_t>(first - im.rules.begin()));
    im.blocks[b].rule_end = u32(static_cast<std::size_t>(last - im.rules.begin()));
  }

  // Scratch sizing.
  std::size_t acts = 0, breakpoints = 0, sweep = 0;
  for (std::size_t o = 0; o < im.outputs.size(); ++o) {
    detail::CompiledOutput& co = im.outputs[o];
    co.act_offset = u32(acts);
    acts += co.act_capacity;
    if (co.piecewise_linear) {
      // Each activation contributes its vertices and at most one crossing
      // per segment. Under maximum, activations of one term merge per
      // implication (two of them are piecewise linear: minimum and product).
      // Only piecewise-linear terms have vertices (poly_end == poly_begin
      // otherwise). defuzzify() checks the need against this capacity and
      // falls back to quadrature rather than overrun it.
      std::size_t longest = 0, sum = 0;
      for (std::uint32_t t = co.term_begin; t < co.term_end; ++t) {
        const std::size_t n = im.poly_end[t] - im.poly_begin[t];
        longest = std::max(longest, n);
        sum += 2 * n;
      }
      const std::size_t bound = co.aggregation == SNorm::maximum
                                    ? std::min(2 * sum, 2 * longest * co.act_capacity)
                                    : 2 * longest * co.act_capacity;
      breakpoints = std::max(breakpoints, bound + 4);
      sweep = std::max<std::size_t>(sweep, co.act_capacity);
    }
  }
  im.n_activated = acts;
  im.n_breakpoints = breakpoints;
  im.n_sweep = sweep;
  // fuzzylite's highest/lowest order needs a heap of rule indices; every other
  // engine keeps the scratch it had.
  im.n_order = 0;
  if (im.fuzzylite) {
    for (const detail::CompiledBlock& b : im.blocks) {
      if (b.activation.kind == Activation::Kind::highest ||
          b.activation.kind == Activation::Kind::lowest) {
        im.n_order = std::max<std::size_t>(im.n_order, b.rule_end - b.rule_begin);
      }
    }
  }
  const std::size_t doubles = im.inputs.size() + im.outputs.size() + im.input_terms.size() +
                              2 * im.rules.size() + im.n_breakpoints + 2 * im.n_sweep;
  std::size_t bytes = align_up(doubles * sizeof(double), 64);
  bytes += align_up(acts * sizeof(detail::Activated), 64);
  bytes += align_up((im.n_sweep + im.outputs.size()) * sizeof(std::uint32_t), 64);
  bytes += align_up(im.output_terms.size() * sizeof(std::int32_t), 64);
  bytes += align_up(im.n_order * sizeof(std::uint32_t), 64);
  im.scratch_bytes = bytes + 64;
}

// A per-thread scratch buffer for engines too large for the stack one.
std::byte* thread_scratch(std::size_t bytes) {
  thread_local std::vector<std::byte> buffer;
  if (buffer.size() < bytes + 64) buffer.resize(bytes + 64);
  return buffer.data();
}

std::byte* align64(std::byte* p) {
  const auto v = reinterpret_cast<std::uintptr_t>(p);
  return p + ((64 - v % 64) % 64);
}

/// One thread's buffers for evaluate_batch: the scratch (on its stack when it
/// fits, as evaluate() does) and a row of inputs and outputs. Not movable: the
/// scratch points into it.
struct BatchRows {
  explicit BatchRows(const Engine::Impl& im)
      : ni(im.inputs.size()),
        no(im.outputs.size()),
        in_big(ni > k_row ? ni : 0),
        out_big(no > k_row ? no : 0),
        in(ni > k_row ? in_big.data() : in_small),
        out(no > k_row ? out_big.data() : out_small),
        scratch(im.carve(im.scratch_bytes <= k_stack_scratch ? stack
                                                             : thread_scratch(im.scratch_bytes))) {}
  BatchRows(const BatchRows&) = delete;
  BatchRows& operator=(const BatchRows&) = delete;

  static constexpr std::size_t k_row = 64;
  std::size_t ni, no;
  std::vector<double> in_big, out_big;
  double in_small[k_row], out_small[k_row];
  double* in;
  double* out;
  alignas(64) std::byte stack[k_stack_scratch];
  detail::Scratch scratch;
};

}  // namespace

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

}  // namespace

void run(const Engine::Impl& im, const double* inputs, double* outputs, Scratch& s,
         const double* previous) noexcept {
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
  for (std::size_t i = 0; i < n_in; ++i) {
    const CompiledInput& ci = im.inputs[i];
    const double x = s.values[i];
    for (std::uint32_t t = ci.term_begin; t < ci.term_end; ++t) {
      s.memberships[t] =
          std::isnan(x) ? 0.0 : membership(im.input_terms[t], x, im.pool.data(), s.values);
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
    if (b.activation.kind == Activation::Kind::general) {
      for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) {
        const double w = strength(im, r, any_nan, s);
        s.strengths[r] = w;
        s.activations[r] = w > 0.0 ? w : 0.0;
        if (w > 0.0) trigger(im, r, w, s);
      }
      continue;
    }
    for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) {
      s.strengths[r] = strength(im, r, any_nan, s);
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

Engine::Engine(EngineSpec spec) : impl_(nullptr) {
  auto im = std::make_shared<Impl>();
  im->spec = std::move(spec);
  compile(*im);
  impl_ = std::move(im);
}

Engine::~Engine() = default;
Engine::Engine(const Engine&) = default;
Engine& Engine::operator=(const Engine&) = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

const EngineSpec& Engine::spec() const noexcept { return impl_->spec; }
std::size_t Engine::input_count() const noexcept { return impl_->inputs.size(); }
std::size_t Engine::output_count() const noexcept { return impl_->outputs.size(); }
const std::string& Engine::type() const noexcept { return impl_->type; }

std::optional<std::size_t> Engine::input_index(std::string_view name) const noexcept {
  const auto& v = impl_->spec.inputs;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> Engine::output_index(std::string_view name) const noexcept {
  const auto& v = impl_->spec.outputs;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].name == name) return i;
  }
  return std::nullopt;
}

void Engine::evaluate(std::span<const double> inputs, std::span<double> outputs) const noexcept {
  const Impl& im = *impl_;
  if (inputs.size() != im.inputs.size() || outputs.size() != im.outputs.size()) {
    std::fill(outputs.begin(), outputs.end(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (im.scratch_bytes <= k_stack_scratch) {
    alignas(64) std::byte buffer[k_stack_scratch];
    detail::Scratch s = im.carve(buffer);
    detail::run(im, inputs.data(), outputs.data(), s);
  } else {
    detail::Scratch s = im.carve(thread_scratch(im.scratch_bytes));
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
  if (im.scratch_bytes <= k_stack_scratch) {
    alignas(64) std::byte buffer[k_stack_scratch];
    detail::Scratch s = im.carve(buffer);
    detail::run(im, inputs.data(), outputs.data(), s, previous.data());
  } else {
    detail::Scratch s = im.carve(thread_scratch(im.scratch_bytes));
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

void Engine::evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                            Eigen::Ref<Eigen::MatrixXd> outputs, unsigned threads) const {
  const auto n = static_cast<std::size_t>(inputs.rows());
  if (static_cast<std::size_t>(inputs.cols()) != input_count()) {
    throw Error("evaluate_batch: inputs have " + std::to_string(inputs.cols()) +
                " columns, the engine has " + std::to_string(input_count()) + " inputs");
  }
  if (static_cast<std::size_t>(outputs.rows()) != n ||
      static_cast<std::size_t>(outputs.cols()) != output_count()) {
    throw Error("evaluate_batch: outputs must be " + std::to_string(n) + " x " +
                std::to_string(output_count()) + ", got " + std::to_string(outputs.rows()) + " x " +
                std::to_string(outputs.cols()));
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (n == 0) return;
  const Impl& im = *impl_;

  // Rows are handed out in blocks from a shared counter: a thread that is
  // preempted holds up at most one block, not a fixed share of the call.
  std::atomic<std::size_t> next{0};
  const std::size_t block = std::clamp<std::size_t>(n / (8 * std::size_t{threads}), 16, 1024);
  auto rows = [&](BatchRows& w, std::size_t lo, std::size_t hi) {
    for (std::size_t r = lo; r < hi; ++r) {
      const auto row = static_cast<Eigen::Index>(r);
      for (std::size_t c = 0; c < w.ni; ++c) w.in[c] = inputs(row, static_cast<Eigen::Index>(c));
      detail::run(im, w.in, w.out, w.scratch);
      for (std::size_t c = 0; c < w.no; ++c) outputs(row, static_cast<Eigen::Index>(c)) = w.out[c];
    }
  };
  auto drain = [&](BatchRows& w) {
    for (;;) {
      const std::size_t lo = next.fetch_add(block, std::memory_order_relaxed);
      if (lo >= n) return;
      rows(w, lo, std::min(n, lo + block));
    }
  };

  BatchRows mine(im);
  constexpr std::size_t k_max_threads = 256;
  std::size_t extra = std::min<std::size_t>({threads, n, k_max_threads}) - 1;
  if (extra != 0) {
    // Starting a thread costs tens of microseconds: the caller times a first
    // block itself and starts one helper per k_min_thread_work of the
    // estimated remaining work, so a short call stays on the calling thread.
    constexpr auto k_min_thread_work = std::chrono::microseconds(250);
    const std::size_t probe = std::min(n, block);
    next.store(probe, std::memory_order_relaxed);
    const auto t0 = std::chrono::steady_clock::now();
    rows(mine, 0, probe);
    const auto per_row = (std::chrono::steady_clock::now() - t0) / static_cast<double>(probe);
    const double helpers = per_row * static_cast<double>(n - probe) / k_min_thread_work;
    extra = std::min(extra, static_cast<std::size_t>(std::max(helpers, 0.0)));
  }
  std::vector<std::thread> pool;
  if (extra != 0) {
    pool.reserve(extra);
    try {
      for (std::size_t t = 0; t < extra; ++t) {
        pool.emplace_back([&] {
          BatchRows w(im);
          drain(w);
        });
      }
    } catch (const std::system_error&) {
      // The system refused a thread: the threads already started and this one share the rows.
    }
  }
  drain(mine);
  for (std::thread& th : pool) th.join();
}

Eigen::MatrixXd Engine::evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                                       unsigned threads) const {
  Eigen::MatrixXd out(inputs.rows(), static_cast<Eigen::Index>(output_count()));
  evaluate_batch(inputs, out, threads);
  return out;
}

double Engine::input_membership(std::size_t input, std::size_t term, double x) const noexcept {
  const Impl& im = *impl_;
  if (input >= im.inputs.size()) return std::numeric_limits<double>::quiet_NaN();
  const detail::CompiledInput& ci = im.inputs[input];
  if (term >= ci.term_end - ci.term_begin) return std::numeric_limits<double>::quiet_NaN();
  return detail::membership(im.input_terms[ci.term_begin + term], x, im.pool.data(), nullptr);
}

Explanation Engine::explain(std::span<const double> inputs, std::size_t samples) const {
  const Impl& im = *impl_;
  if (inputs.size() != im.inputs.size()) {
    throw Error("explain: expected " + std::to_string(im.inputs.size()) + " inputs, got " +
                std::to_string(inputs.size()));
  }
  std::vector<std::byte> buffer(im.scratch_bytes + 64);
  detail::Scratch s = im.carve(buffer.data());
  Explanation ex;
  ex.outputs.resize(im.outputs.size());
  detail::run(im, inputs.data(), ex.outputs.data(), s);

  ex.inputs.assign(s.values, s.values + im.inputs.size());
  for (std::size_t i = 0; i < im.inputs.size(); ++i) {
    const detail::CompiledInput& ci = im.inputs[i];
    std::vector<double> mu(s.memberships + ci.term_begin, s.memberships + ci.term_end);
    if (std::isnan(s.values[i])) std::fill(mu.begin(), mu.end(), k_nan);
    ex.memberships.push_back(std::move(mu));
  }
  for (std::size_t r = 0; r < im.rules.size(); ++r) {
    Explanation::RuleFiring f;
    f.block = im.rules[r].block;
    f.text = im.rule_texts[r];
    f.strength = s.strengths[r];
    f.activated = s.activations[r] > 0.0;
    ex.rules.push_back(std::move(f));
  }
  for (std::size_t o = 0; o < im.outputs.size(); ++o) {
    const detail::CompiledOutput& co = im.outputs[o];
    Explanation::OutputSet set;
    const std::span<const detail::Activated> acts(s.activated + co.act_offset, s.counts[o]);
    for (const detail::Activated& a : acts) {
      set.activated.push_back({a.term - co.term_begin, a.degree});
    }
    if (is_integral(co.defuzzifier) && samples > 0) {
      for (std::size_t k = 0; k < samples; ++k) {
        const double x = samples == 1 ? 0.5 * (co.min + co.max)
                                      : co.min + (co.max - co.min) * static_cast<double>(k) /
                                                     static_cast<double>(samples - 1);
        set.x.push_back(x);
        set.membership.push_back(
            acts.empty() ? 0.0 : detail::aggregated_membership(im, o, acts, s.values, x));
      }
    }
    ex.sets.push_back(std::move(set));
  }
  return ex;
}

NamedInputs::NamedInputs(const Engine& engine)
    : engine_(&engine), given_(engine.input_count(), false) {}

std::size_t NamedInputs::claim(std::string_view name) {
  const std::optional<std::size_t> index = engine_->input_index(name);
  if (!index || *index >= given_.size()) {
    std::string names;
    for (const InputVariable& v : engine_->spec().inputs) {
      names += (names.empty() ? "" : ", ") + v.name;
    }
    throw Error("unknown input '" + std::string(name) + "' (inputs: " + names + ")");
  }
  if (given_[*index]) throw Error("input '" + std::string(name) + "' given more than once");
  given_[*index] = true;
  return *index;
}

void NamedInputs::require_all() const {
  std::string missing;
  std::size_t count = 0;
  for (std::size_t i = 0; i < given_.size(); ++i) {
    if (given_[i]) continue;
    missing += (count++ == 0 ? "'" : ", '") + engine_->spec().inputs[i].name + "'";
  }
  if (count != 0) throw Error((count == 1 ? "missing input " : "missing inputs ") + missing);
}

}  // namespace fuzzy
