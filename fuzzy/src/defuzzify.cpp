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
  // x is measured from the start of the set's support (the first piece with
  // area), not from the range start: the moment keeps the digits of the set's
  // position however wide the range (a range of [-1e100, 30] around a set in
  // [0, 30] would otherwise lose them all). When the support starts at the
  // range start this is the same computation as measuring from the range.
  double origin = k_nan;
  double area = 0.0, moment = 0.0;
  sweep_piecewise_linear(im, o, acts, s, [&](double x0, double x1, double y0, double y1) {
    if (!(y0 > 0.0 || y1 > 0.0)) return true;  // no area, no moment
    if (std::isnan(origin)) origin = x0;
    const double w = x1 - x0, u0 = x0 - origin, u1 = x1 - origin;
    area += w * (y0 + y1) * 0.5;
    moment += w * (u0 * (2.0 * y0 + y1) + u1 * (y0 + 2.0 * y1)) / 6.0;
    return true;
  });
  if (!(area > 0.0)) return k_nan;
  // In [lo, hi] mathematically; the clamp only removes rounding at the end.
  return std::min(origin + moment / area, im.outputs[o].max);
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
  double moment = 0.0;  // Kronrod estimate of the integral of (x - c) mu, c the panel's centre
  double error = 0.0;   // |Kronrod - Gauss| of the area
};

// The 15-point Kronrod estimate, with an error estimate that also watches
// the panel's ends: a corner between the outermost node (0.9915 h from the
// centre) and an end is invisible to both rules, so the three outermost
// nodes are extrapolated to each end and compared with the value there.
template <class F>
Panel gauss_kronrod(F& f, double a, double b) noexcept {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double k_area = fc * k_wgk[7], k_moment = 0.0, g_area = fc * k_wg[3];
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
    k_moment += k_wgk[j] * (f2 - f1) * dx;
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

// Narrows [lo, hi] to an interval outside which the aggregated set is exactly
// 0: T(d, 0) = 0 for every t-norm and S(0, 0) = 0 for every s-norm, so that is
// the union of the activated terms' supports. Shapes whose tails never reach 0
// (bell, sigmoids, concave, function, ...) or are held beyond their ends span
// the range. A gaussian is exactly 0 in double precision beyond 40 standard
// deviations (exp(-800) underflows), a spike beyond 75 widths (exp(-750)).
// Integrating or scanning only where the set can be positive keeps narrow
// terms visible in wide ranges. A degree <= 0 (compatibility: fuzzylite) makes
// T(d, mu) nonzero everywhere: the range stays whole.
void narrow_to_support(const Engine::Impl& im, std::span<const Activated> acts, double& lo,
                       double& hi) noexcept {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double a = inf, b = -inf;
  for (const Activated& act : acts) {
    const CompiledTerm& t = im.output_terms[act.term];
    const auto& p = t.p;
    double s0 = -inf, s1 = inf;
    switch (t.shape) {
      case Shape::triangle:
        s0 = p[0];
        s1 = p[2];
        break;
      case Shape::trapezoid:
      case Shape::pi_shape:
        s0 = p[0];
        s1 = p[3];
        break;
      case Shape::rectangle:
        s0 = p[0];
        s1 = p[1];
        break;
      case Shape::cosine:
        s0 = p[0] - 0.5 * p[1];
        s1 = p[0] + 0.5 * p[1];
        break;
      case Shape::gaussian:
        s0 = p[0] - 40.0 * p[1];
        s1 = p[0] + 40.0 * p[1];
        break;
      case Shape::gaussian_product:
        s0 = p[0] - 40.0 * p[1];
        s1 = p[2] + 40.0 * p[3];
        break;
      case Shape::spike:
        s0 = p[0] - 75.0 * p[1];
        s1 = p[0] + 75.0 * p[1];
        break;
      case Shape::s_shape:
        s0 = p[0];
        break;
      case Shape::z_shape:
        s1 = p[1];
        break;
      case Shape::ramp:
        (p[0] < p[1] ? s0 : s1) = p[0];
        break;
      case Shape::binary:
        (p[1] > p[0] ? s0 : s1) = p[0];
        break;
      case Shape::discrete: {
        const double* xy = im.pool.data() + t.offset;
        if (xy[1] == 0.0) s0 = xy[0];
        if (xy[t.count - 1] == 0.0) s1 = xy[t.count - 2];
        break;
      }
      default:
        break;
    }
    if (!(act.degree > 0.0)) s0 = -inf, s1 = inf;
    a = std::min(a, s0);
    b = std::max(b, s1);
  }
  a = std::max(a, lo);
  b = std::min(b, hi);
  // An empty or one-point support keeps the whole range (no area either way).
  if (b > a) {
    lo = a;
    hi = b;
  }
}

// Where the activated terms have their features: the hull of their parameters
// (centres, edges, widths), widened by half its width on each side, within
// [lo, hi]. True when that window is under a quarter of [lo, hi]: then a
// uniform grid over [lo, hi] is too coarse to see the features (a bell or a
// sigmoid in a range of [-1e100, 1e100]), and the window gets a grid of its
// own. False otherwise, and nothing changes for ordinary ranges.
bool feature_window(const AggregatedFunction& f, double lo, double hi, double& a,
                    double& b) noexcept {
  double p0 = std::numeric_limits<double>::infinity(), p1 = -p0;
  for (const Activated& act : f.acts) {
    const Term& t = f.im.spec.outputs[f.o].terms[act.term - f.im.outputs[f.o].term_begin];
    for (double v : t.params) {
      p0 = std::min(p0, v);
      p1 = std::max(p1, v);
    }
  }
  if (!(p1 >= p0)) return false;
  const double pad = std::max(0.5 * (p1 - p0), 1e-300);
  a = std::max(lo, p0 - pad);
  b = std::min(hi, p1 + pad);
  return b > a && b - a < 0.25 * (hi - lo);
}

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
  double wa = 0.0, wb = 0.0;
  const bool window = feature_window(f, lo, hi, wa, wb);
  if (window) {
    for (std::size_t i = 0; i <= k_initial_panels; ++i) {
      add(wa + (wb - wa) * static_cast<double>(i) / k_initial_panels);
    }
  }
  for (const Activated& a : f.acts) {
    const Term& t = f.im.spec.outputs[f.o].terms[a.term - f.im.outputs[f.o].term_begin];
    for (double v : t.params) {
      if (v > lo && v < hi) add(v);
    }
  }
  // The regime is sampled on a uniform grid merged with the ends so far (so
  // a narrow term is sampled at its centre); each change is bisected.
  double samples[2 * (k_regime_samples + 1) + k_max_cuts];
  std::size_t n_samples = 0;
  for (std::size_t i = 0; i <= k_regime_samples; ++i) {
    samples[n_samples++] =
        i == k_regime_samples ? hi : lo + (hi - lo) * static_cast<double>(i) / k_regime_samples;
  }
  for (std::size_t i = 0; window && i <= k_regime_samples; ++i) {
    samples[n_samples++] = wa + (wb - wa) * static_cast<double>(i) / k_regime_samples;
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
    const Panel p = gauss_kronrod(f, ends[i], ends[i + 1]);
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
    const Panel left = gauss_kronrod(f, w.a, mid), right = gauss_kronrod(f, mid, w.b);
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
  // Each panel's moment is about its own centre; they are combined about the
  // centre of the heaviest panel, a point where the set has mass, so the
  // digits of the result's position survive however wide [lo, hi] is.
  std::size_t heaviest = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (panels[i].p.area > panels[heaviest].p.area) heaviest = i;
  }
  if (n == 0) return k_nan;
  const double origin = 0.5 * (panels[heaviest].a + panels[heaviest].b);
  double area = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const QuadPanel& q = panels[i];
    area += q.p.area;
    moment += q.p.moment + (0.5 * (q.a + q.b) - origin) * q.p.area;
  }
  if (!(area > 0.0)) return k_nan;
  // The centroid of a non-negative set lies in [lo, hi]; the clamp only
  // removes rounding at the ends.
  return std::clamp(origin + moment / area, lo, hi);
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
      const double g = cumulative + gauss_kronrod(f, a, x).area - half;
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

// Maximum methods on sets that are not piecewise linear.
//
// The result is always a point, inside [lo, hi], where the set was evaluated
// and found within k_maximum_tolerance of M, the largest value found:
// 1. scan 2001 uniform points merged with the parameters of the activated
//    terms (their centres, edges and corners, where a narrow peak or a jump
//    sits), and 2001 more over the terms' window when it is narrow compared
//    with the range (see feature_window);
// 2. refine every local maximum of the scan that might reach M (its value plus
//    its larger drop to a neighbour bounds a smooth peak or a corner between
//    the neighbours) by golden-section search between its neighbours; the
//    refined points join the scanned ones and M is the largest value seen;
// 3. a point is high when mu >= M - tolerance. The first and the last high
//    points, and the end of the first run of high points, are pushed outwards
//    by bisection against their low neighbours; bisection only ever moves its
//    high end to another high point.
// Mean of maximum is the midpoint of that first run, unless the set dips below
// the band there (a dip between two scanned points): then it is the high point
// of the run nearest to the midpoint.
constexpr double k_maximum_tolerance = 1e-9;
constexpr int k_maximum_samples = 2000;
constexpr std::size_t k_maximum_params = 192;
constexpr std::size_t k_maximum_peaks = 8;

// The scanned points in ascending order, without repeats: a uniform grid over
// [lo, hi], a second one over the feature window when there is one, and the
// sorted `extra` points.
class ScanPoints {
 public:
  struct Grid {
    double lo = 0.0, hi = 0.0, dx = 0.0;
    int i = k_maximum_samples + 1;  // exhausted unless set
    double at() const noexcept { return i == k_maximum_samples ? hi : lo + i * dx; }
    bool left() const noexcept { return i <= k_maximum_samples; }
  };
  static Grid grid(double lo, double hi) noexcept {
    return Grid{lo, hi, (hi - lo) / k_maximum_samples, 0};
  }
  ScanPoints(Grid g0, Grid g1, const double* extra, std::size_t n_extra) noexcept
      : g0_(g0), g1_(g1), extra_(extra), n_extra_(n_extra) {}
  bool next(double& x) noexcept {
    for (;;) {
      const double c0 = g0_.left() ? g0_.at() : k_inf, c1 = g1_.left() ? g1_.at() : k_inf;
      const double c2 = j_ < n_extra_ ? extra_[j_] : k_inf;
      if (!g0_.left() && !g1_.left() && j_ >= n_extra_) return false;
      if (g0_.left() && c0 <= c1 && c0 <= c2) {
        x = c0;
        ++g0_.i;
      } else if (g1_.left() && c1 <= c2) {
        x = c1;
        ++g1_.i;
      } else {
        x = c2;
        ++j_;
      }
      if (!(x == last_)) {
        last_ = x;
        return true;
      }
    }
  }

 private:
  static constexpr double k_inf = std::numeric_limits<double>::infinity();
  Grid g0_, g1_;
  const double* extra_;
  std::size_t n_extra_;
  std::size_t j_ = 0;
  double last_ = k_nan;
};

double refined_maximum(AggregatedFunction& f, double lo, double hi, Defuzzifier d) noexcept {
  double extra[k_maximum_params + k_maximum_peaks];
  std::size_t n_extra = 0;
  for (const Activated& a : f.acts) {
    const Term& t = f.im.spec.outputs[f.o].terms[a.term - f.im.outputs[f.o].term_begin];
    for (double v : t.params) {
      if (v > lo && v < hi && n_extra < k_maximum_params) extra[n_extra++] = v;
    }
  }
  std::sort(extra, extra + n_extra);
  const ScanPoints::Grid g0 = ScanPoints::grid(lo, hi);
  ScanPoints::Grid g1;
  double wa = 0.0, wb = 0.0;
  if (feature_window(f, lo, hi, wa, wb)) g1 = ScanPoints::grid(wa, wb);

  // 1. Scan, keeping the most promising local maxima (by their bound).
  struct Candidate {
    double bound, a, b;
  };
  Candidate candidates[k_maximum_peaks];
  std::size_t n_candidates = 0;
  const auto consider = [&](double bound, double a, double b) {
    std::size_t k = n_candidates;
    if (k == k_maximum_peaks) {
      if (!(bound > candidates[k - 1].bound)) return;
      --k;
    } else {
      ++n_candidates;
    }
    for (; k > 0 && candidates[k - 1].bound < bound; --k) candidates[k] = candidates[k - 1];
    candidates[k] = {bound, a, b};
  };
  double ymax = -1.0, xbest = lo;
  {
    ScanPoints points(g0, g1, extra, n_extra);
    double xp = k_nan, yp = 0.0, xc = k_nan, yc = 0.0, x;
    const auto local = [&](bool has_next, double xn, double yn) {
      const bool has_prev = !std::isnan(xp);
      if ((has_prev && yc < yp) || (has_next && yc < yn)) return;
      if ((has_prev && yc == yp) && (!has_next || yc == yn)) return;  // inside a plateau
      const double drop = std::max(has_prev ? yc - yp : 0.0, has_next ? yc - yn : 0.0);
      consider(yc + drop, has_prev ? xp : xc, has_next ? xn : xc);
    };
    while (points.next(x)) {
      const double y = f(x);
      if (y > ymax) {
        ymax = y;
        xbest = x;
      }
      if (!std::isnan(xc)) local(true, x, y);
      xp = xc;
      yp = yc;
      xc = x;
      yc = y;
    }
    if (!std::isnan(xc)) local(false, 0.0, 0.0);
  }
  if (!(ymax > 0.0)) return k_nan;

  // 2. Golden-section search between the neighbours of each candidate.
  for (std::size_t k = 0; k < n_candidates; ++k) {
    if (candidates[k].bound < ymax - k_maximum_tolerance) break;  // sorted by bound
    double a = candidates[k].a, b = candidates[k].b;
    if (!(b > a)) continue;
    constexpr double g = 0.6180339887498949;
    double c = b - g * (b - a), e = a + g * (b - a), fc = f(c), fe = f(e);
    double peak_x = fc >= fe ? c : e, peak_y = std::max(fc, fe);
    for (int it = 0; it < 80 && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++it) {
      if (fc >= fe) {
        b = e;
        e = c;
        fe = fc;
        c = b - g * (b - a);
        fc = f(c);
        if (fc > peak_y) {
          peak_y = fc;
          peak_x = c;
        }
      } else {
        a = c;
        c = e;
        fc = fe;
        e = a + g * (b - a);
        fe = f(e);
        if (fe > peak_y) {
          peak_y = fe;
          peak_x = e;
        }
      }
    }
    if (peak_y > ymax) {
      ymax = peak_y;
      xbest = peak_x;
      extra[n_extra++] = peak_x;  // room for k_maximum_peaks of them
    }
  }
  std::sort(extra, extra + n_extra);

  // 3. The band [M - tolerance, M]: f(xbest) = M, so at least one point is high.
  const double floor = ymax - k_maximum_tolerance;
  const auto high = [&](double x) { return f(x) >= floor; };
  double before_first = k_nan, first = k_nan, run_end = k_nan, after_run = k_nan;
  double last = k_nan, after_last = k_nan;
  {
    ScanPoints points(g0, g1, extra, n_extra);
    double previous = k_nan, x;
    bool in_run = false;
    while (points.next(x)) {
      if (high(x)) {
        if (std::isnan(first)) {
          first = x;
          before_first = previous;
          in_run = true;
        }
        if (in_run) run_end = x;
        last = x;
        after_last = k_nan;
      } else {
        if (in_run) {
          in_run = false;
          after_run = x;
        }
        if (!std::isnan(last) && std::isnan(after_last)) after_last = x;
      }
      previous = x;
    }
  }
  if (std::isnan(first)) return xbest;  // not reached: f(xbest) >= floor
  // Moves from a high point towards a low one, to the last high point found.
  const auto edge = [&](double low_x, double high_x) {
    if (std::isnan(low_x)) return high_x;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (low_x + high_x);
      if (!(m != low_x && m != high_x)) break;
      if (high(m)) {
        high_x = m;
      } else {
        low_x = m;
      }
    }
    return high_x;
  };
  switch (d) {
    case Defuzzifier::smallest_of_maximum:
      return edge(before_first, first);
    case Defuzzifier::largest_of_maximum:
      return edge(after_last, last);
    default: {
      const double smallest = edge(before_first, first);
      const double plateau_end = edge(after_run, run_end);
      const double mid = 0.5 * (smallest + plateau_end);
      if (high(mid)) return mid;
      double best =
          std::abs(smallest - mid) <= std::abs(plateau_end - mid) ? smallest : plateau_end;
      ScanPoints points(g0, g1, extra, n_extra);
      for (double x; points.next(x) && x <= plateau_end;) {
        if (x >= smallest && std::abs(x - mid) < std::abs(best - mid) && high(x)) best = x;
      }
      return best;
    }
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
      // The clamp changes nothing for a set >= 0 (a mean of the midpoints);
      // it keeps a set with negative parts (a degree < 0 under a sum,
      // compatibility: fuzzylite only) inside the range.
      return area > 0.0 ? std::clamp(moment / area, lo, hi) : k_nan;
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
      return total > 0.0 ? std::clamp((left_area * x_right + right_area * x_left) / total, lo, hi)
                         : k_nan;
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
  if (im.fuzzylite) {
    // Degrees <= 0 count too (see trigger()): fuzzylite divides by any
    // nonzero total; an overflowing quotient is no result.
    const double q = sum_wz / sum_w;
    return sum_w != 0.0 && std::isfinite(q) ? q : k_nan;
  }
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
    exact = vertices > 0 &&
            (acts[j].implication == TNorm::minimum ||
             acts[j].implication == TNorm::algebraic_product) &&
            // A degree <= 0 (compatibility: fuzzylite only) subtracts under the
            // sums, which the sweep (non-negative lines) does not represent.
            (acts[j].degree > 0.0 || co.aggregation == SNorm::maximum);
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
  double lo = co.min, hi = co.max;
  narrow_to_support(im, acts, lo, hi);
  switch (d) {
    case Defuzzifier::centroid:
      return quadrature_centroid(f, lo, hi);
    case Defuzzifier::bisector:
      return quadrature_bisector(f, lo, hi);
    default:
      return refined_maximum(f, lo, hi, d);
  }
}

}  // namespace fuzzy::detail
