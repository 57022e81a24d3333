// Compiling an Engine: validation, names resolved to indices, terms compiled, rule
// antecedents turned into postfix programs (or flagged flat), and the scratch memory of
// one evaluation sized (engine_impl.hpp).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>

#include "engine_impl.hpp"
#include "resolved.hpp"

namespace fuzzy::detail {
namespace {

std::uint32_t u32(std::size_t n) {
  if (n > 0xfffffff0u) throw Error("rulebase too large to compile (more than 2^32 elements)");
  return static_cast<std::uint32_t>(n);
}

// Emits `e` in postfix order; returns the stack depth it needs.
std::size_t emit(const ResolvedExpression& e, Engine::Impl& im,
                 std::vector<std::uint32_t>& used_inputs) {
  if (e.kind == RuleExpression::Kind::proposition && e.prop.output) {
    // fuzzylite's chained engines: the degree the output's term was
    // activated to by the rules before this one.
    RuleOp op;
    op.code = RuleOp::output_proposition;
    op.output = u32(e.prop.variable);
    if (!im.spec.outputs[e.prop.variable].enabled) {
      op.code = RuleOp::proposition;
      op.membership = k_disabled;
    } else if (e.prop.term) {
      op.membership = u32(im.outputs[e.prop.variable].term_begin + *e.prop.term);
    } else {
      op.membership = k_any;
    }
    op.hedge_offset = u32(im.hedges.size());
    if (e.prop.hedges.size() > 255) throw Error("more than 255 hedges in a proposition");
    op.hedge_count = static_cast<std::uint8_t>(e.prop.hedges.size());
    im.hedges.insert(im.hedges.end(), e.prop.hedges.begin(), e.prop.hedges.end());
    im.ops.push_back(op);
    return 1;
  }
  if (e.kind == RuleExpression::Kind::proposition) {
    RuleOp op;
    op.code = RuleOp::proposition;
    if (!im.spec.inputs[e.prop.variable].enabled) {
      // As fuzzylite: a proposition on a disabled input is 0, hedges or not.
      op.membership = k_disabled;
    } else if (e.prop.term) {
      op.membership = u32(im.inputs[e.prop.variable].term_begin + *e.prop.term);
    } else {
      op.membership = k_any;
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
  RuleOp op;
  op.code = e.kind == RuleExpression::Kind::conjunction ? RuleOp::conjunction : RuleOp::disjunction;
  im.ops.push_back(op);
  return std::max(left, 1 + right);
}

bool pl_aggregation(SNorm s) {
  return s == SNorm::maximum || s == SNorm::unbounded_sum || s == SNorm::bounded_sum;
}

std::size_t align_up(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }

// Sparse evaluation (run() with Path::sparse, docs/engine.md): the flat rules of each
// block grouped by the inputs they read, each group indexed by their terms.
//
// Skipping a grouped rule when one of its memberships is 0 is exact: its terms are
// neither constant, linear nor function (flat), so every membership is in [0, 1] or
// NaN (heights are in (0, 1], discrete y in [0, 1]); for such arguments every t-norm
// gives T(a, 0) = 0 or NaN, the fold in strength() stops at that 0 (or carries the NaN
// on), and the rule's strength, weight * (+-0) or NaN, is never > 0: it activates
// nothing under any activation method, and fuzzylite's compatibility mode (which fires
// only at >= 1e-6) agrees. Rules of other forms stay in the block's list of others and
// are visited every time, in their place in rule order.
void compile_sparse(Engine::Impl& im) {
  std::vector<std::uint32_t> input_of_term(im.input_terms.size());
  for (std::size_t i = 0; i < im.inputs.size(); ++i) {
    for (std::uint32_t t = im.inputs[i].term_begin; t < im.inputs[i].term_end; ++t) {
      input_of_term[t] = u32(i);
    }
  }
  im.n_candidates = 0;
  for (CompiledBlock& b : im.blocks) {
    // Signature (inputs in antecedent order) -> rules, ascending.
    std::map<std::vector<std::uint32_t>, std::vector<std::uint32_t>> by_signature;
    std::vector<std::uint32_t> others;
    for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) {
      const CompiledRule& rule = im.rules[r];
      const std::size_t props = (rule.op_end - rule.op_begin + 1) / 2;
      if (!rule.flat || props > k_max_sparse_positions) {
        others.push_back(r);
        continue;
      }
      std::vector<std::uint32_t> signature;
      for (std::uint32_t i = rule.op_begin; i < rule.op_end; i += (i == rule.op_begin ? 1 : 2)) {
        signature.push_back(input_of_term[im.ops[i].membership]);
      }
      by_signature[signature].push_back(r);
    }
    b.group_begin = u32(im.sparse_groups.size());
    for (const auto& [signature, rules] : by_signature) {
      // One cell per combination of terms: only when that table stays small.
      std::size_t cells = 1;
      bool small = true;
      const std::size_t limit = std::max<std::size_t>(256, 4 * rules.size());
      for (std::uint32_t in : signature) {
        cells *= im.inputs[in].term_end - im.inputs[in].term_begin;
        if (cells > limit) small = false;
        if (!small) break;
      }
      if (!small || cells == 0) {
        others.insert(others.end(), rules.begin(), rules.end());
        continue;
      }
      SparseGroup g;
      g.position_begin = u32(im.sparse_positions.size());
      std::uint32_t stride = 1;
      for (std::uint32_t in : signature) {
        im.sparse_positions.push_back({in, stride});
        stride *= im.inputs[in].term_end - im.inputs[in].term_begin;
      }
      g.position_end = u32(im.sparse_positions.size());
      auto cell_of = [&](std::uint32_t r) {
        const CompiledRule& rule = im.rules[r];
        std::size_t cell = 0, k = g.position_begin;
        for (std::uint32_t i = rule.op_begin; i < rule.op_end;
             i += (i == rule.op_begin ? 1 : 2), ++k) {
          const SparsePosition& p = im.sparse_positions[k];
          cell += (im.ops[i].membership - im.inputs[p.input].term_begin) * std::size_t{p.stride};
        }
        return cell;
      };
      std::vector<std::uint32_t> count(cells + 1, 0);
      for (std::uint32_t r : rules) ++count[cell_of(r) + 1];
      for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
      g.cell_begin = u32(im.sparse_cells.size());
      const std::uint32_t base = u32(im.sparse_rules.size());
      for (std::uint32_t c : count) im.sparse_cells.push_back(base + c);
      im.sparse_rules.resize(base + rules.size());
      std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
      for (std::uint32_t r : rules) im.sparse_rules[base + fill[cell_of(r)]++] = r;  // ascending
      im.sparse_groups.push_back(g);
    }
    b.group_end = u32(im.sparse_groups.size());
    std::sort(others.begin(), others.end());
    b.other_begin = u32(im.sparse_others.size());
    im.sparse_others.insert(im.sparse_others.end(), others.begin(), others.end());
    b.other_end = u32(im.sparse_others.size());
    if (b.group_end > b.group_begin) {
      im.n_candidates = std::max<std::size_t>(im.n_candidates, b.rule_end - b.rule_begin);
    }
  }

  // Inputs whose non-zero terms can be found from their supports (CompiledInput).
  std::vector<bool> read_densely(im.inputs.size(), false);
  for (const CompiledBlock& b : im.blocks) {
    const bool grouped = b.group_end > b.group_begin;
    auto mark = [&](std::uint32_t r) {
      const CompiledRule& rule = im.rules[r];
      for (std::uint32_t i = rule.op_begin; i < rule.op_end; ++i) {
        const RuleOp& op = im.ops[i];
        if (op.code == RuleOp::proposition && op.membership != k_any &&
            op.membership != k_disabled) {
          read_densely[input_of_term[op.membership]] = true;
        }
      }
    };
    if (!grouped) {
      for (std::uint32_t r = b.rule_begin; r < b.rule_end; ++r) mark(r);
    } else {
      for (std::uint32_t i = b.other_begin; i < b.other_end; ++i) mark(im.sparse_others[i]);
    }
  }
  for (std::size_t i = 0; i < im.inputs.size(); ++i) {
    CompiledInput& ci = im.inputs[i];
    if (read_densely[i] || im.sparse_groups.empty()) continue;
    std::vector<std::pair<double, double>> support;
    for (std::uint32_t t = ci.term_begin; t < ci.term_end; ++t) {
      const CompiledTerm& term = im.input_terms[t];
      if (term.shape == Shape::triangle) {
        support.emplace_back(term.p[0], term.p[2]);
      } else if (term.shape == Shape::trapezoid) {
        support.emplace_back(term.p[0], term.p[3]);
      } else {
        break;
      }
    }
    if (support.size() != ci.term_end - ci.term_begin) continue;
    std::vector<double> points;
    for (auto [lo, hi] : support) {
      points.push_back(lo);
      points.push_back(hi);
    }
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    const std::size_t n = points.size();
    ci.by_support = true;
    ci.point_begin = u32(im.support_points.size());
    im.support_points.insert(im.support_points.end(), points.begin(), points.end());
    ci.point_end = u32(im.support_points.size());
    ci.slot_begin = u32(im.slots.size());
    for (std::size_t k = 0; k <= 2 * n; ++k) {
      im.slots.push_back(u32(im.slot_terms.size()));
      // Slot k: the open interval below point k / 2 (k even) or that point (k odd).
      for (std::size_t j = 0; j < support.size(); ++j) {
        const auto [lo, hi] = support[j];
        const bool meets =
            k % 2 == 1 ? (lo <= points[k / 2] && points[k / 2] <= hi)
                       : (k / 2 > 0 && k / 2 < n && lo <= points[k / 2 - 1] && points[k / 2] <= hi);
        if (meets) im.slot_terms.push_back(u32(j));
      }
    }
    im.slots.push_back(u32(im.slot_terms.size()));
  }
}

}  // namespace

void compile(Engine::Impl& im) {
  const EngineSpec& spec = im.spec;
  // Validates everything and resolves names to indices (throws Error).
  std::vector<ResolvedRule> resolved = resolve_rules(spec);
  im.type = infer_type(spec);
  im.fuzzylite = spec.compatibility == Compatibility::fuzzylite;

  // The variables a function term reads: the inputs, then the outputs.
  std::vector<std::string> input_names, all_names;
  for (const InputVariable& in : spec.inputs) input_names.push_back(in.name);
  all_names = input_names;
  for (const OutputVariable& out : spec.outputs) all_names.push_back(out.name);

  for (const InputVariable& in : spec.inputs) {
    CompiledInput ci;
    ci.min = in.min;
    ci.max = in.max;
    ci.lock_range = in.lock_range;
    ci.term_begin = u32(im.input_terms.size());
    for (const Term& t : in.terms) {
      im.input_terms.push_back(compile_term(t, im.pool, input_names));
    }
    ci.term_end = u32(im.input_terms.size());
    im.inputs.push_back(ci);
  }
  std::vector<std::pair<double, double>> poly;
  for (const OutputVariable& out : spec.outputs) {
    CompiledOutput co;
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
      im.output_terms.push_back(compile_term(t, im.pool, all_names));
      bool tsukamoto = false;
      if (out.weighted_type == WeightedType::tsukamoto) tsukamoto = true;
      if (out.weighted_type == WeightedType::automatic) tsukamoto = !is_takagi_sugeno(t.shape);
      im.output_term_tsukamoto.push_back(tsukamoto ? 1 : 0);
      im.poly_begin.push_back(u32(im.vertices.size()));
      if (is_piecewise_linear(t.shape)) {
        poly.clear();
        polyline(im.output_terms.back(), out.min, out.max, im.pool.data(), poly);
        for (auto [x, y] : poly) im.vertices.push_back({x, y});
      }
      for (std::size_t k = im.slopes.size(); k < im.vertices.size(); ++k) {
        const bool last = k + 1 == im.vertices.size();
        const Vertex a = im.vertices[k], b = last ? a : im.vertices[k + 1];
        im.slopes.push_back(b.x > a.x ? (b.y - a.y) / (b.x - a.x) : 0.0);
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
    CompiledBlock cb;
    cb.conjunction = b.conjunction;
    cb.disjunction = b.disjunction;
    cb.implication = b.implication;
    cb.activation = b.activation;
    im.blocks.push_back(cb);
  }

  std::vector<std::uint32_t> used;
  for (std::size_t r = 0; r < resolved.size(); ++r) {
    const ResolvedRule& rr = resolved[r];
    CompiledRule cr;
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
      auto plain = [&](const RuleOp& op) {
        return op.code == RuleOp::proposition && op.hedge_count == 0 && op.membership != k_any &&
               op.membership != k_disabled &&
               !is_takagi_sugeno(im.input_terms[op.membership].shape);
      };
      bool flat = cr.op_end > cr.op_begin && plain(im.ops[cr.op_begin]);
      for (std::uint32_t i = cr.op_begin + 1; flat && i < cr.op_end; i += 2) {
        flat = i + 1 < cr.op_end && plain(im.ops[i]) && im.ops[i + 1].code == RuleOp::conjunction;
      }
      cr.flat = flat;
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    cr.input_begin = u32(im.rule_inputs.size());
    im.rule_inputs.insert(im.rule_inputs.end(), used.begin(), used.end());
    cr.input_end = u32(im.rule_inputs.size());
    cr.consequent_begin = u32(im.consequents.size());
    for (const ResolvedConsequent& c : rr.consequents) {
      CompiledConsequent cc;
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
                              [&](const CompiledRule& r) { return r.block == b; });
    auto last =
        std::find_if(first, im.rules.end(), [&](const CompiledRule& r) { return r.block != b; });
    im.blocks[b].rule_begin = u32(static_cast<std::size_t>(first - im.rules.begin()));
    im.blocks[b].rule_end = u32(static_cast<std::size_t>(last - im.rules.begin()));
  }

  compile_sparse(im);

  // Scratch sizing.
  std::size_t acts = 0, breakpoints = 0, sweep = 0, own = 0;
  for (std::size_t o = 0; o < im.outputs.size(); ++o) {
    CompiledOutput& co = im.outputs[o];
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
      own = std::max(own, 2 * longest);
      sweep = std::max<std::size_t>(sweep, co.act_capacity);
    }
  }
  im.n_activated = acts;
  im.n_breakpoints = breakpoints;
  im.n_breakpoints_own = own;
  im.n_sweep = sweep;
  // fuzzylite's highest/lowest order needs a heap of rule indices; every other
  // engine keeps the scratch it had.
  im.n_order = 0;
  if (im.fuzzylite) {
    for (const CompiledBlock& b : im.blocks) {
      if (b.activation.kind == Activation::Kind::highest ||
          b.activation.kind == Activation::Kind::lowest) {
        im.n_order = std::max<std::size_t>(im.n_order, b.rule_end - b.rule_begin);
      }
    }
  }
  const std::size_t doubles = im.inputs.size() + im.outputs.size() + im.input_terms.size() +
                              2 * im.rules.size() + im.n_breakpoints + im.n_breakpoints_own +
                              2 * im.n_sweep;
  std::size_t bytes = align_up(doubles * sizeof(double), 64);
  bytes += align_up(acts * sizeof(Activated), 64);
  bytes += align_up((im.n_sweep + im.outputs.size()) * sizeof(std::uint32_t), 64);
  bytes += align_up(im.output_terms.size() * sizeof(std::int32_t), 64);
  bytes += align_up(im.n_order * sizeof(std::uint32_t), 64);
  bytes += align_up(
      (im.input_terms.size() + im.inputs.size() + im.n_candidates) * sizeof(std::uint32_t), 64);
  bytes += align_up((im.n_candidates + 63) / 64 * sizeof(std::uint64_t), 64);
  im.scratch_bytes = bytes + 64;
}

}  // namespace fuzzy::detail
