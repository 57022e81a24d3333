// The aggregated fuzzy set of an output: its membership at a point.

#include "engine_impl.hpp"
#include "norm_inl.hpp"

namespace fuzzy::detail {

double aggregated_membership(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                             const double* inputs, double x) noexcept {
  const CompiledOutput& co = im.outputs[o];
  const double* pool = im.pool.data();
  // 0 is the identity of every s-norm, so the fold starts there (as fuzzylite's).
  double mu = 0.0;
  for (const Activated& a : acts) {
    const double m = membership(im.output_terms[a.term], x, pool, inputs);
    mu = snorm(co.aggregation, mu, tnorm(a.implication, m, a.degree));
  }
  return mu;
}

}  // namespace fuzzy::detail
