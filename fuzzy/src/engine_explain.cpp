// Engine::explain: one evaluation with every intermediate quantity kept (memberships,
// rule strengths, activated terms, sampled aggregated sets).

#include <fuzzy/engine.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fuzzy/error.hpp>

#include "engine_impl.hpp"

namespace fuzzy {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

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
  // The dense path: every rule's strength and activation are reported.
  detail::run(im, inputs.data(), ex.outputs.data(), s, nullptr, detail::Path::dense);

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

}  // namespace fuzzy
