#pragma once
// Inline body of detail::membership: one switch over the shape, no virtual
// calls, no allocation, noexcept. Included at the end of compiled_term.hpp.
//
// The formulas are fuzzylite 6's (Triangle, Trapezoid, ..., Linear), scaled by
// the height, with these differences, all deliberate:
// - comparisons are exact (fuzzylite compares with a 1e-6 tolerance);
// - a ratio in [0, 1] is formed before it is multiplied by the height, so the
//   result never exceeds the height, not even by one ulp (identical to
//   fuzzylite for height 1);
// - a zero slope (sigmoid family) gives 1/2 for every x, including +-inf,
//   where fuzzylite would compute 0 * inf = NaN;
// - constant and linear ignore x (also a NaN x), as fuzzylite's do, and are
//   scaled by the height like every other shape.
// For every other shape a NaN x gives NaN, and +-inf gives the shape's limit.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "compiled_term.hpp"
#include "function.hpp"

namespace fuzzy::detail {

/// exp(-slope (x - inflection)), with slope 0 giving 1 for every x (no 0 * inf).
inline double logistic_exp(double x, double inflection, double slope) noexcept {
  if (slope == 0.0) return 1.0;
  return std::exp(-slope * (x - inflection));
}

/// Discrete points (x1 y1 x2 y2 ...; `count` doubles, at least one pair, x
/// non-decreasing) at x, which is not NaN: linear interpolation, first/last y
/// held outside. At an x shared by several points, the first of them counts
/// (fuzzylite's lower bound).
inline double discrete_membership(const double* xy, std::uint32_t count, double x) noexcept {
  const std::uint32_t n = count / 2;
  if (x <= xy[0]) return xy[1];
  if (x >= xy[2 * (n - 1)]) return xy[2 * (n - 1) + 1];
  // Here n >= 2 and xy[0] < x < x_{n-1}. Invariant: x_lo < x <= x_hi.
  std::uint32_t lo = 0;
  std::uint32_t hi = n - 1;
  while (hi - lo > 1) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (xy[2 * mid] < x) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double x0 = xy[2 * lo];
  const double y0 = xy[2 * lo + 1];
  const double x1 = xy[2 * hi];
  const double y1 = xy[2 * hi + 1];
  if (x == x1) return y1;
  const double y = (y1 - y0) / (x1 - x0) * (x - x0) + y0;
  // Rounding must not leave the segment's range (keeps the result in [0, 1]).
  return std::clamp(y, std::min(y0, y1), std::max(y0, y1));
}

/// Triangle and trapezoid at an x that is not NaN: what membership() computes, small
/// enough to inline where the engine evaluates many terms.
inline double triangle_membership(const CompiledTerm& t, double x) noexcept {
  const double h = t.height;
  const double a = t.p[0], b = t.p[1], c = t.p[2];
  if (x < a || x > c) return 0.0;
  if (x == b) return h;
  if (x < b) return h * ((x - a) / (b - a));
  return h * ((c - x) / (c - b));
}

inline double trapezoid_membership(const CompiledTerm& t, double x) noexcept {
  const double h = t.height;
  const double a = t.p[0], b = t.p[1], c = t.p[2], d = t.p[3];
  if (x < a || x > d) return 0.0;
  if (x < b) return h * std::min(1.0, (x - a) / (b - a));
  if (x <= c) return h;
  if (x < d) return h * ((d - x) / (d - c));
  return 0.0;
}

inline double membership(const CompiledTerm& t, double x, const double* pool,
                         const double* inputs) noexcept {
  const double h = t.height;
  const auto& p = t.p;
  switch (t.shape) {
    case Shape::constant:
      return h * p[0];
    case Shape::linear: {
      const double* c = pool + t.offset;
      const std::uint32_t n = t.count - 1;
      if (n != 0 && inputs == nullptr) return std::numeric_limits<double>::quiet_NaN();
      double sum = 0.0;
      for (std::uint32_t i = 0; i < n; ++i) sum += c[i] * inputs[i];
      return h * (sum + c[n]);
    }
    case Shape::function:
      // The program reads its variables from `inputs` (the engine lays the
      // inputs, then the outputs, there).
      return h * eval_function(pool + t.offset, t.count, x, inputs);
    default:
      break;
  }
  if (std::isnan(x)) return x;

  switch (t.shape) {
    case Shape::triangle:
      return triangle_membership(t, x);
    case Shape::trapezoid:
      return trapezoid_membership(t, x);
    case Shape::rectangle:
      return (x >= p[0] && x <= p[1]) ? h : 0.0;
    case Shape::ramp: {
      const double start = p[0], end = p[1];
      if (start == end) return 0.0;
      if (start < end) {
        if (x <= start) return 0.0;
        if (x >= end) return h;
        return h * ((x - start) / (end - start));
      }
      if (x >= start) return 0.0;
      if (x <= end) return h;
      return h * ((start - x) / (start - end));
    }
    case Shape::spike:
      return h * std::exp(-std::abs(10.0 / p[1] * (x - p[0])));
    case Shape::cosine: {
      const double center = p[0], width = p[1];
      if (x < center - 0.5 * width || x > center + 0.5 * width) return 0.0;
      return h * (0.5 * (1.0 + std::cos(2.0 / width * std::numbers::pi * (x - center))));
    }
    case Shape::gaussian: {
      const double mean = p[0], sd = p[1];
      return h * std::exp((-(x - mean) * (x - mean)) / (2.0 * sd * sd));
    }
    case Shape::gaussian_product: {
      const double mean_a = p[0], sd_a = p[1], mean_b = p[2], sd_b = p[3];
      double a = 1.0;
      double b = 1.0;
      if (x < mean_a) a = std::exp((-(x - mean_a) * (x - mean_a)) / (2.0 * sd_a * sd_a));
      if (x > mean_b) b = std::exp((-(x - mean_b) * (x - mean_b)) / (2.0 * sd_b * sd_b));
      return h * a * b;
    }
    case Shape::bell: {
      const double center = p[0], width = p[1], slope = p[2];
      return h * (1.0 / (1.0 + std::pow(std::abs((x - center) / width), 2.0 * slope)));
    }
    case Shape::sigmoid:
      return h / (1.0 + logistic_exp(x, p[0], p[1]));
    case Shape::sigmoid_difference: {
      const double a = 1.0 / (1.0 + logistic_exp(x, p[0], p[1]));
      const double b = 1.0 / (1.0 + logistic_exp(x, p[3], p[2]));
      return h * std::abs(a - b);
    }
    case Shape::sigmoid_product: {
      const double a = 1.0 + logistic_exp(x, p[0], p[1]);
      const double b = 1.0 + logistic_exp(x, p[3], p[2]);
      return h / (a * b);
    }
    case Shape::s_shape: {
      const double start = p[0], end = p[1];
      if (x <= start) return 0.0;
      if (x <= 0.5 * (start + end)) {
        const double r = (x - start) / (end - start);
        return h * (2.0 * r * r);
      }
      if (x < end) {
        const double r = (x - end) / (end - start);
        return h * (1.0 - 2.0 * r * r);
      }
      return h;
    }
    case Shape::z_shape: {
      const double start = p[0], end = p[1];
      if (x <= start) return h;
      if (x <= 0.5 * (start + end)) {
        const double r = (x - start) / (end - start);
        return h * (1.0 - 2.0 * r * r);
      }
      if (x < end) {
        const double r = (x - end) / (end - start);
        return h * (2.0 * r * r);
      }
      return 0.0;
    }
    case Shape::pi_shape: {
      const double bottom_left = p[0], top_left = p[1], top_right = p[2], bottom_right = p[3];
      double s = 1.0;
      if (x <= bottom_left) {
        s = 0.0;
      } else if (x <= 0.5 * (bottom_left + top_left)) {
        const double r = (x - bottom_left) / (top_left - bottom_left);
        s = 2.0 * r * r;
      } else if (x < top_left) {
        const double r = (x - top_left) / (top_left - bottom_left);
        s = 1.0 - 2.0 * r * r;
      }
      double z = 0.0;
      if (x <= top_right) {
        z = 1.0;
      } else if (x <= 0.5 * (top_right + bottom_right)) {
        const double r = (x - top_right) / (bottom_right - top_right);
        z = 1.0 - 2.0 * r * r;
      } else if (x < bottom_right) {
        const double r = (x - bottom_right) / (bottom_right - top_right);
        z = 2.0 * r * r;
      }
      return h * s * z;
    }
    case Shape::concave: {
      const double inflection = p[0], end = p[1];
      if (inflection <= end) {
        if (x < end) return h * std::min(1.0, (end - inflection) / (2.0 * end - inflection - x));
      } else if (x > end) {
        return h * std::min(1.0, (inflection - end) / (inflection - 2.0 * end + x));
      }
      return h;
    }
    case Shape::binary: {
      const double start = p[0], direction = p[1];
      if (direction > start && x >= start) return h;
      if (direction < start && x <= start) return h;
      return 0.0;
    }
    case Shape::discrete:
      return h * discrete_membership(pool + t.offset, t.count, x);
    case Shape::constant:
    case Shape::linear:
    case Shape::function:
      break;  // handled above
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace fuzzy::detail
