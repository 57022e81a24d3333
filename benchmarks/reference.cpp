#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fuzzy/term.hpp>

namespace bench {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

/// The x of the vertices of a piecewise-linear term, or nothing.
std::optional<std::vector<double>> vertices(const fuzzy::Term& t) {
  switch (t.shape) {
    case fuzzy::Shape::triangle:
    case fuzzy::Shape::trapezoid:
    case fuzzy::Shape::ramp:
      return t.params;
    case fuzzy::Shape::discrete: {
      std::vector<double> xs;
      for (std::size_t i = 0; i + 1 < t.params.size(); i += 2) xs.push_back(t.params[i]);
      return xs;
    }
    default:
      return std::nullopt;
  }
}

}  // namespace

std::optional<double> reference_output(const fuzzy::Engine& engine,
                                       const fuzzy::Explanation& explanation, std::size_t output) {
  const auto& spec = engine.spec();
  const auto& var = spec.outputs[output];
  const auto& acts = explanation.sets[output].activated;
  auto finish = [&](double y) {
    if (std::isnan(y)) return var.default_value;
    return var.lock_range ? std::clamp(y, var.min, var.max) : y;
  };

  if (var.defuzzifier == fuzzy::Defuzzifier::weighted_average) {
    double sw = 0.0, swz = 0.0;
    for (const auto& a : acts) {
      const auto& t = var.terms[a.term];
      if (t.shape != fuzzy::Shape::constant) return std::nullopt;
      sw += a.degree;
      swz += a.degree * t.params[0];
    }
    return finish(sw > 0.0 ? swz / sw : k_nan);
  }

  const bool centroid = var.defuzzifier == fuzzy::Defuzzifier::centroid;
  if (!centroid && var.defuzzifier != fuzzy::Defuzzifier::mean_of_maximum) return std::nullopt;
  if (var.aggregation != fuzzy::SNorm::maximum || spec.rule_blocks.empty()) return std::nullopt;
  const fuzzy::TNorm implication = spec.rule_blocks[0].implication;
  for (const auto& block : spec.rule_blocks) {
    if (block.implication != implication) return std::nullopt;
  }
  if (implication != fuzzy::TNorm::minimum && implication != fuzzy::TNorm::algebraic_product) {
    return std::nullopt;
  }

  // The activated terms, each at its largest degree (max aggregation).
  std::vector<double> degree(var.terms.size(), 0.0);
  for (const auto& a : acts) degree[a.term] = std::max(degree[a.term], a.degree);
  std::vector<std::size_t> active;
  std::vector<double> points = {var.min, var.max};
  for (std::size_t j = 0; j < var.terms.size(); ++j) {
    if (!(degree[j] > 0.0)) continue;
    const auto& t = var.terms[j];
    if (t.height != 1.0) return std::nullopt;
    const auto xs = vertices(t);
    if (!xs) return std::nullopt;
    active.push_back(j);
    for (std::size_t i = 0; i < xs->size(); ++i) {
      points.push_back((*xs)[i]);
      if (implication != fuzzy::TNorm::minimum || i + 1 == xs->size()) continue;
      // Where the segment crosses the clipping degree.
      const double a = (*xs)[i], b = (*xs)[i + 1];
      const double ma = fuzzy::membership(t, a), mb = fuzzy::membership(t, b);
      if ((ma - degree[j]) * (mb - degree[j]) < 0.0) {
        points.push_back(a + (b - a) * (degree[j] - ma) / (mb - ma));
      }
    }
  }
  if (active.empty()) return finish(k_nan);

  auto implied = [&](std::size_t j, double x) {
    const double m = fuzzy::membership(var.terms[j], x);
    return implication == fuzzy::TNorm::minimum ? std::min(degree[j], m) : degree[j] * m;
  };
  auto clean = [&](std::vector<double>& p) {
    std::erase_if(p, [&](double x) { return !(x >= var.min && x <= var.max); });
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  };
  clean(points);
  // Between two of these points every implied term is linear; add the
  // crossings of every pair, after which their maximum is linear too.
  std::vector<double> all = points;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double a = points[k], b = points[k + 1];
    for (std::size_t p = 0; p < active.size(); ++p) {
      for (std::size_t q = p + 1; q < active.size(); ++q) {
        const double ga = implied(active[p], a) - implied(active[q], a);
        const double gb = implied(active[p], b) - implied(active[q], b);
        if (ga * gb < 0.0) all.push_back(a + (b - a) * ga / (ga - gb));
      }
    }
  }
  clean(all);
  std::vector<double> mu(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    double m = 0.0;
    for (std::size_t j : active) m = std::max(m, implied(j, all[k]));
    mu[k] = m;
  }

  if (centroid) {
    double area = 0.0, moment = 0.0;
    for (std::size_t k = 0; k + 1 < all.size(); ++k) {
      const double a = all[k], b = all[k + 1], fa = mu[k], fb = mu[k + 1];
      area += 0.5 * (fa + fb) * (b - a);
      moment += (b - a) / 6.0 * (a * (2.0 * fa + fb) + b * (fa + 2.0 * fb));
    }
    return finish(area > 0.0 ? moment / area : k_nan);
  }
  // Mean of maximum: the midpoint of the first maximal plateau.
  const double top = *std::max_element(mu.begin(), mu.end());
  if (!(top > 0.0)) return finish(k_nan);
  const double tol = 1e-12;
  std::size_t first = 0;
  while (mu[first] < top - tol) ++first;
  std::size_t last = first;
  while (last + 1 < mu.size() && mu[last + 1] >= top - tol) ++last;
  return finish(0.5 * (all[first] + all[last]));
}

}  // namespace bench
