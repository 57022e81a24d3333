// Defuzzifiers: exact (piecewise-linear sweep), adaptive quadrature,
// fuzzylite-compatible midpoint sampling, and the weighted methods.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine_impl.hpp"
#include "norm_inl.hpp"
#include "piecewise_linear.hpp"

namespace fuzzy::detail {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------
// Exact methods for piecewise-linear sets.

double exact_centroid(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                      Scratch& s) noexcept {
  const double origin = im.outputs[o].min;
  double area = 0.0, moment = 0.0;
  sweep_piecewise_linear(im, o, acts, s, [&](double x0, double x1, double y0, double y1) {
    // Exact integrals of a linear piece; x measured from the range start
    // keeps the moment well conditioned far from 0.
    const double w = x1 - x0, u0 = x0 - origin, u1 = x1 - origin;
    area += w * (y0 + y1) * 0.5;
    moment += w * (u0 * (2.0 * y0 + y1) + u1 * (y0 + 2.0 * y1)) / 6.0;
    return true;
  });
  if (!(area > 0.0)) return k_nan;
  return origin + moment / area;
}

// The s in [0, w] where the area of a linear piece from its start reaches r.
double solve_piece(double w, double y0, double y1, double r) noexcept {
  const double disc = y0 * y0 + 2.0 * (y1 - y0) * r / w;
  const double den = y0 + std::sqrt(std::max(disc, 0.0));
  if (!(den > 0.0)) return 0.0;
  return std::clamp(2.0 * r / den, 0.0, w);
}

double exact_bisector(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                      Scratch& s) noexcept {
  double area = 0.0;
  sweep_piecewise_linear(im, o, acts, s, [&](double x0, double x1, double y0, double y1) {
    area += (x1 - x0) * (y0 + y1) * 0.5;
    return true;
  });
  if (!(area > 0.0)) return k_nan;
  const double half = 0.5 * area;
  double cumulative = 0.0, result = im.outputs[o].max;
  sweep_piecewise_linear(im, o, acts, s, [&](double x0, double x1, double y0, double y1) {
    const double a = (x1 - x0) * (y0 + y1) * 0.5;
    if (cumulative + a >= half && a > 0.0) {
      result = x0 + solve_piece(x1 - x0, y0, y1, half - cumulative);
      return false;
    }
    cumulative += a;
    return true;
  });
  return result;
}

// Maximum methods share one scan over points in ascending x. Following
// fuzzylite, "mean of maximum" is the midpoint of the first maximal plateau.
struct MaximumScan {
  double tolerance;
  double ymax = -1.0;
  double smallest = k_nan, largest = k_nan;  // global smallest / largest maximiser
  double plateau_end = k_nan;                // end of the first maximal plateau
  bool in_first_plateau = false;

  void point(double x, double y) noexcept {
    if (y > ymax + tolerance) {
      ymax = y;
      smallest = largest = plateau_end = x;
      in_first_plateau = true;
    } else if (y >= ymax - tolerance) {
      largest = x;
      if (in_first_plateau) plateau_end = x;
    } else {
      in_first_plateau = false;
    }
  }
  double result(Defuzzifier d) const noexcept {
    if (!(ymax > 0.0)) return k_nan;
    switch (d) {
      case Defuzzifier::smallest_of_maximum:
        return smallest;
      case Defuzzifier::largest_of_maximum:
        return largest;
      default:
        return 0.5 * (smallest + plateau_end);
    }
  }
};

double exact_maximum(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                     Scratch& s, Defuzzifier d) noexcept {
  MaximumScan scan{1e-12};
  sweep_piecewise_linear(im, o, acts, s, [&](double x0, double x1, double y0, double y1) {
    scan.point(x0, y0);
    scan.point(x1, y1);
    return true;
  });
  return scan.result(d);
}

// ---------------------------------------------------------------------------
// Adaptive Gauss-Kronrod (7/15) quadrature for sets that are not piecewise linear.

constexpr std::array<double, 8> k_xgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> k_wgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> k_wg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Panel {
  double area = 0.0;    // Kronrod estimate of the integral of mu
  double moment = 0.0;  // Kronrod estimate of the integral of (x - origin) mu
  double error = 0.0;   // |Kronrod - Gauss| of the area
};

// The 15-point Kronrod estimate, with an error estimate that also watches
// the panel's ends: a corner between the outermost node (0.9915 h from the
// centre) and an end is invisible to both rules, so the three outermost
// nodes are extrapolated to each end and compared with the value there.
template <class F>
Panel gauss_kronrod(F& f, double a, double b, double origin) noexcept {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double k_area = fc * k_wgk[7], k_moment = fc * (c - origin) * k_wgk[7], g_area = fc * k_wg[3];
  double left[3], right[3];
  for (std::size_t j = 0; j < 7; ++j) {
    const double dx = h * k_xgk[j];
    const double x1 = c - dx, x2 = c + dx;
    const double f1 = f(x1), f2 = f(x2);
    if (j < 3) {
      left[j] = f1;
      right[j] = f2;
    }
    k_area += k_wgk[j] * (f1 + f2);
    k_moment += k_wgk[j] * (f1 * (x1 - origin) + f2 * (x2 - origin));
    if (j % 2 == 1) g_area += k_wg[j / 2] * (f1 + f2);
  }
  // Quadratic extrapolation from nodes t0 > t1 > t2 to t = 1 (Lagrange).
  const double t0 = k_xgk[0], t1 = k_xgk[1], t2 = k_xgk[2];
  const double l0 = (1 - t1) * (1 - t2) / ((t0 - t1) * (t0 - t2));
  const double l1 = (1 - t0) * (1 - t2) / ((t1 - t0) * (t1 - t2));
  const double l2 = (1 - t0) * (1 - t1) / ((t2 - t0) * (t2 - t1));
  const double miss_a = std::abs(l0 * left[0] + l1 * left[1] + l2 * left[2] - f(a));
  const double miss_b = std::abs(l0 * right[0] + l1 * right[1] + l2 * right[2] - f(b));
  const double blind = (1.0 - t0) * h;
  return Panel{k_area * h, k_moment * h,
               std::abs((k_area - g_area) * h) + blind * (miss_a + miss_b)};
}

// Globally adaptive: the panel with the largest error estimate is halved
// until the sum of the estimates is below k_relative_tolerance of the area
// (QUADPACK's strategy, which spends evaluations only where the set bends or
// jumps). Gauss-Kronrod cannot see a corner that falls between its last node
// and a panel's end, so the corners are located first and made panel ends:
// the parameters of the activated terms (vertices, centres, edges), and the
// points where the set changes regime (which activation is the maximum,
// which are clipped by their degree), found by sampling the regime on a
// grid and bisecting every change to machine precision.
constexpr std::size_t k_initial_panels = 16;
constexpr std::size_t k_regime_samples = 128;
constexpr std::size_t k_max_cuts = 192;
constexpr std::size_t k_max_panels = 400;
constexpr double k_relative_tolerance = 1e-11;

struct QuadPanel {
  double a, b;
  Panel p;
};

struct AggregatedFunction {
  const Engine::Impl& im;
  std::size_t o;
  std::span<const Activated> acts;
  const double* inputs;
  double operator()(double x) const noexcept {
    return aggregated_membership(im, o, acts, inputs, x);
  }
};

// Which activation is the maximum (for the maximum aggregation) and which
// activations are clipped by their degree, as one number.
std::uint64_t regime(const AggregatedFunction& f, double x) noexcept {
  const Engine::Impl& im = f.im;
  const bool maximum = im.outputs[f.o].aggregation == SNorm::maximum;
  std::uint64_t clipped = 0, best = 0;
  double best_value = -1.0;
  for (std::size_t j = 0; j < f.acts.size(); ++j) {
    const Activated& a = f.acts[j];
    const double m = membership(im.output_terms[a.term], x, im.pool.data(), f.inputs);
    if (a.implication == TNorm::minimum && m > a.degree && j < 32) clipped |= 1ull << j;
    const double v = tnorm(a.implication, m, a.degree);
    if (maximum && v > best_value) {
      best_value = v;
      best = j;
    }
  }
  return (best << 32) | clipped;
}

// Fills `panels` (capacity k_max_panels) and returns their count, unordered.
std::size_t adaptive(AggregatedFunction& f, double lo, double hi, QuadPanel* panels) noexcept {
  // Panel ends: uniform ones, the terms' parameters, the regime changes.
  double ends[k_max_cuts];
  std::size_t n_ends = 0;
  const auto add = [&](double x) {
    if (n_ends < k_max_cuts) ends[n_ends++] = x;
  };
  for (std::size_t i = 0; i <= k_initial_panels; ++i) {
    add(i == k_initial_panels ? hi : lo + (hi - lo) * static_cast<double>(i) / k_initial_panels);
  }
  for (const Activated& a : f.acts) {
    const Term& t = f.im.spec.outputs[f.o].terms[a.term - f.im.outputs[f.o].term_begin];
    for (double v : t.params) {
      if (v > lo && v < hi) add(v);
    }
  }
  // The regime is sampled on a uniform grid merged with the ends so far (so
  // a narrow term is sampled at its centre); each change is bisected.
  double samples[k_regime_samples + k_max_cuts + 1];
  std::size_t n_samples = 0;
  for (std::size_t i = 0; i <= k_regime_samples; ++i) {
    samples[n_samples++] =
        i == k_regime_samples ? hi : lo + (hi - lo) * static_cast<double>(i) / k_regime_samples;
  }
  for (std::size_t i = 0; i < n_ends; ++i) samples[n_samples++] = ends[i];
  std::sort(samples, samples + n_samples);
  n_samples = static_cast<std::size_t>(std::unique(samples, samples + n_samples) - samples);
  std::uint64_t previous = regime(f, samples[0]);
  for (std::size_t i = 1; i < n_samples; ++i) {
    const std::uint64_t current = regime(f, samples[i]);
    if (current != previous) {
      double l = samples[i - 1], r = samples[i];
      for (int it = 0; it < 64 && r - l > 4e-16 * std::max(std::abs(l), std::abs(r)); ++it) {
        const double m = 0.5 * (l + r);
        (regime(f, m) == previous ? l : r) = m;
      }
      add(0.5 * (l + r));
    }
    previous = current;
  }
  std::sort(ends, ends + n_ends);
  n_ends = static_cast<std::size_t>(std::unique(ends, ends + n_ends) - ends);

  std::size_t n = 0;
  double area = 0.0, error = 0.0;
  for (std::size_t i = 0; i + 1 < n_ends && n < k_max_panels; ++i) {
    const Panel p = gauss_kronrod(f, ends[i], ends[i + 1], lo);
    panels[n++] = {ends[i], ends[i + 1], p};
    area += p.area;
    error += p.error;
  }
  const double smallest = 1e-14 * (hi - lo);
  while (n < k_max_panels && error > k_relative_tolerance * std::abs(area) && error > 1e-300) {
    std::size_t worst = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (panels[i].p.error > panels[worst].p.error) worst = i;
    }
    const QuadPanel w = panels[worst];
    if (!(w.p.error > 0.0)) break;
    if (w.b - w.a < smallest) {
      // Too narrow to split further (a jump): accept it.
      error -= w.p.error;
      panels[worst].p.error = 0.0;
      continue;
    }
    const double mid = 0.5 * (w.a + w.b);
    const Panel left = gauss_kronrod(f, w.a, mid, lo), right = gauss_kronrod(f, mid, w.b, lo);
    panels[worst] = {w.a, mid, left};
    panels[n++] = {mid, w.b, right};
    area += left.area + right.area - w.p.area;
    error += left.error + right.error - w.p.error;
  }
  return n;
}

double quadrature_centroid(AggregatedFunction& f, double lo, double hi) noexcept {
  QuadPanel panels[k_max_panels];
  const std::size_t n = adaptive(f, lo, hi, panels);
  double area = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    area += panels[i].p.area;
    moment += panels[i].p.moment;
  }
  if (!(area > 0.0)) return k_nan;
  return lo + moment / area;
}

double quadrature_bisector(AggregatedFunction& f, double lo, double hi) noexcept {
  QuadPanel panels[k_max_panels];
  const std::size_t n = adaptive(f, lo, hi, panels);
  std::sort(panels, panels + n, [](const QuadPanel& x, const QuadPanel& y) { return x.a < y.a; });
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) area += panels[i].p.area;
  if (!(area > 0.0)) return k_nan;
  const double half = 0.5 * area;
  double cumulative = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const QuadPanel& q = panels[i];
    if (cumulative + q.p.area < half || !(q.p.area > 0.0)) {
      cumulative += q.p.area;
      continue;
    }
    // Safeguarded Newton on F(x) = cumulative + integral(a, x) - half, whose
    // derivative is mu(x), inside the bracket [a, b] of this panel.
    const double a = q.a;
    double l = a, r = q.b;
    double x = a + (r - a) * std::clamp((half - cumulative) / q.p.area, 0.0, 1.0);
    for (int it = 0; it < 60; ++it) {
      const double g = cumulative + gauss_kronrod(f, a, x, lo).area - half;
      if (g < 0.0) {
        l = x;
      } else {
        r = x;
      }
      const double slope = f(x);
      double next = slope > 0.0 ? x - g / slope : 0.5 * (l + r);
      if (!(next > l && next < r)) next = 0.5 * (l + r);
      const bool done = std::abs(next - x) <= 1e-15 * std::max(1.0, std::abs(x));
      x = next;
      if (done) break;
    }
    return x;
  }
  return hi;
}

// Maximum methods on smooth sets: a dense scan, then each reported point is
// refined by bisection on "mu(x) >= ymax - tolerance" between neighbours.
double refined_maximum(AggregatedFunction& f, double lo, double hi, Defuzzifier d) noexcept {
  constexpr int n = 2000;
  const double dx = (hi - lo) / n;
  constexpr double tol = 1e-9;
  double ymax = -1.0;
  int best = 0;
  for (int i = 0; i <= n; ++i) {
    const double y = f(lo + i * dx);
    if (y > ymax) {
      ymax = y;
      best = i;
    }
  }
  if (!(ymax > 0.0)) return k_nan;
  {
    // Golden-section search for the peak between the best sample's neighbours.
    double a = lo + std::max(best - 1, 0) * dx, b = lo + std::min(best + 1, n) * dx;
    constexpr double g = 0.6180339887498949;
    double c = b - g * (b - a), e = a + g * (b - a), fc = f(c), fe = f(e);
    for (int it = 0; it < 80 && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++it) {
      if (fc >= fe) {
        b = e;
        e = c;
        fe = fc;
        c = b - g * (b - a);
        fc = f(c);
      } else {
        a = c;
        c = e;
        fc = fe;
        e = a + g * (b - a);
        fe = f(e);
      }
    }
    ymax = std::max({ymax, fc, fe});
  }
  const auto high = [&](double x) { return f(x) >= ymax - tol; };
  int first = -1, last = -1, first_end = -1;
  bool in_first = false;
  for (int i = 0; i <= n; ++i) {
    if (high(lo + i * dx)) {
      if (first < 0) {
        first = i;
        in_first = true;
      }
      last = i;
      if (in_first) first_end = i;
    } else if (first >= 0) {
      in_first = false;
    }
  }
  // Refines a boundary between a low sample and a high one.
  const auto edge = [&](double low_x, double high_x) {
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (low_x + high_x);
      if (high(m)) {
        high_x = m;
      } else {
        low_x = m;
      }
    }
    return high_x;
  };
  const double smallest = first > 0 ? edge(lo + (first - 1) * dx, lo + first * dx) : lo;
  const double largest = last < n ? edge(lo + (last + 1) * dx, lo + last * dx) : hi;
  const double first_plateau_end =
      first_end < n ? edge(lo + (first_end + 1) * dx, lo + first_end * dx) : hi;
  switch (d) {
    case Defuzzifier::smallest_of_maximum:
      return smallest;
    case Defuzzifier::largest_of_maximum:
      return largest;
    default:
      return 0.5 * (smallest + first_plateau_end);
  }
}

// ---------------------------------------------------------------------------
// fuzzylite's midpoint sampling, kept for bit-level comparisons.

constexpr double k_fl_tolerance = 1e-6;  // fuzzylite's Op::isEq tolerance

bool fl_eq(double a, double b) noexcept { return a == b || std::abs(a - b) < k_fl_tolerance; }
bool fl_gt(double a, double b) noexcept { return !fl_eq(a, b) && a > b; }
bool fl_lt(double a, double b) noexcept { return !fl_eq(a, b) && a < b; }
bool fl_le(double a, double b) noexcept { return fl_eq(a, b) || a < b; }

double sampled(AggregatedFunction& f, double lo, double hi, int resolution,
               Defuzzifier d) noexcept {
  const double dx = (hi - lo) / resolution;
  switch (d) {
    case Defuzzifier::centroid: {
      double area = 0.0, moment = 0.0;
      for (int i = 0; i < resolution; ++i) {
        const double x = lo + (i + 0.5) * dx, y = f(x);
        area += y;
        moment += y * x;
      }
      return area > 0.0 ? moment / area : k_nan;
    }
    case Defuzzifier::bisector: {
      int counter = resolution, left = 0, right = 0;
      double left_area = 0.0, right_area = 0.0, x_left = lo, x_right = hi;
      while (counter-- > 0) {
        if (fl_le(left_area, right_area)) {
          x_left = lo + (left + 0.5) * dx;
          left_area += f(x_left);
          ++left;
        } else {
          x_right = hi - (right + 0.5) * dx;
          right_area += f(x_right);
          ++right;
        }
      }
      const double total = left_area + right_area;
      return total > 0.0 ? (left_area * x_right + right_area * x_left) / total : k_nan;
    }
    case Defuzzifier::smallest_of_maximum:
    case Defuzzifier::largest_of_maximum:
    case Defuzzifier::mean_of_maximum: {
      double ymax = -1.0, smallest = lo, largest = hi;
      bool same_plateau = false;
      for (int i = 0; i < resolution; ++i) {
        const double x = lo + (i + 0.5) * dx, y = f(x);
        if (fl_gt(y, ymax)) {
          ymax = y;
          smallest = largest = x;
          same_plateau = true;
        } else if (fl_eq(y, ymax)) {
          if (d == Defuzzifier::largest_of_maximum || same_plateau) largest = x;
        } else if (fl_lt(y, ymax)) {
          same_plateau = false;
        }
      }
      if (!(ymax > 0.0)) return k_nan;
      if (d == Defuzzifier::smallest_of_maximum) return smallest;
      if (d == Defuzzifier::largest_of_maximum) return largest;
      return 0.5 * (smallest + largest);
    }
    default:
      return k_nan;
  }
}

// ---------------------------------------------------------------------------

double weighted(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                const double* inputs) noexcept {
  const CompiledOutput& co = im.outputs[o];
  double sum_wz = 0.0, sum_w = 0.0;
  for (const Activated& a : acts) {
    const CompiledTerm& t = im.output_terms[a.term];
    const double z = im.output_term_tsukamoto[a.term] != 0
                         ? (im.fuzzylite ? tsukamoto_fuzzylite(t, a.degree, co.min, co.max)
                                         : tsukamoto(t, a.degree, co.min, co.max, im.pool.data()))
                         : membership(t, a.degree, im.pool.data(), inputs);
    sum_wz += a.degree * z;
    sum_w += a.degree;
  }
  if (co.defuzzifier == Defuzzifier::weighted_sum) return sum_wz;
  return sum_w > 0.0 ? sum_wz / sum_w : k_nan;
}

}  // namespace

double defuzzify(const Engine::Impl& im, std::size_t o, std::span<const Activated> acts,
                 const double* inputs, Scratch& s) noexcept {
  const CompiledOutput& co = im.outputs[o];
  const Defuzzifier d = co.defuzzifier;
  if (!is_integral(d)) return weighted(im, o, acts, inputs);
  AggregatedFunction f{im, o, acts, inputs};
  if (co.resolution > 0) return sampled(f, co.min, co.max, co.resolution, d);
  // The exact sweep applies whenever every activated term is piecewise
  // linear, even if the output has other terms that did not fire.
  bool exact = co.piecewise_linear;
  std::size_t breakpoints = 0;
  for (std::size_t j = 0; exact && j < acts.size(); ++j) {
    const std::size_t vertices = im.poly_end[acts[j].term] - im.poly_begin[acts[j].term];
    breakpoints += 2 * vertices;
    exact = vertices > 0 && (acts[j].implication == TNorm::minimum ||
                             acts[j].implication == TNorm::algebraic_product);
  }
  // Never overrun the scratch sized at compile time (quadrature needs none).
  exact = exact && breakpoints <= im.n_breakpoints;
  if (exact) {
    switch (d) {
      case Defuzzifier::centroid:
        return exact_centroid(im, o, acts, s);
      case Defuzzifier::bisector:
        return exact_bisector(im, o, acts, s);
      default:
        return exact_maximum(im, o, acts, s, d);
    }
  }
  switch (d) {
    case Defuzzifier::centroid:
      return quadrature_centroid(f, co.min, co.max);
    case Defuzzifier::bisector:
      return quadrature_bisector(f, co.min, co.max);
    default:
      return refined_maximum(f, co.min, co.max, d);
  }
}

}  // namespace fuzzy::detail
