#include <fuzzy/term.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fuzzy/error.hpp>

#include "compiled_term.hpp"
#include "function.hpp"

namespace fuzzy {
namespace {

struct ShapeInfo {
  Shape shape;
  std::string_view name;
  /// Number of parameters; 0 for the variable-length shapes (discrete, linear).
  std::size_t count;
  /// Their names, as in the messages: "a b c".
  std::string_view params;
};

constexpr std::array<ShapeInfo, 21> k_shapes{{
    {Shape::triangle, "triangle", 3, "a b c"},
    {Shape::trapezoid, "trapezoid", 4, "a b c d"},
    {Shape::rectangle, "rectangle", 2, "start end"},
    {Shape::ramp, "ramp", 2, "start end"},
    {Shape::spike, "spike", 2, "center width"},
    {Shape::cosine, "cosine", 2, "center width"},
    {Shape::gaussian, "gaussian", 2, "mean sd"},
    {Shape::gaussian_product, "gaussian-product", 4, "mean_a sd_a mean_b sd_b"},
    {Shape::bell, "bell", 3, "center width slope"},
    {Shape::sigmoid, "sigmoid", 2, "inflection slope"},
    {Shape::sigmoid_difference, "sigmoid-difference", 4, "left rising falling right"},
    {Shape::sigmoid_product, "sigmoid-product", 4, "left rising falling right"},
    {Shape::s_shape, "s-shape", 2, "start end"},
    {Shape::z_shape, "z-shape", 2, "start end"},
    {Shape::pi_shape, "pi-shape", 4, "bottom_left top_left top_right bottom_right"},
    {Shape::concave, "concave", 2, "inflection end"},
    {Shape::binary, "binary", 2, "start direction"},
    {Shape::discrete, "discrete", 0, "x1 y1 x2 y2 ..."},
    {Shape::constant, "constant", 1, "value"},
    {Shape::linear, "linear", 0, "one coefficient per input, then the constant"},
    {Shape::function, "function", 0, "none: the formula is the term's expression"},
}};

constexpr std::array<Shape, 21> k_all_shapes = [] {
  std::array<Shape, 21> out{};
  for (std::size_t i = 0; i < k_shapes.size(); ++i) out[i] = k_shapes[i].shape;
  return out;
}();

const ShapeInfo* find_info(Shape shape) noexcept {
  for (const ShapeInfo& info : k_shapes) {
    if (info.shape == shape) return &info;
  }
  return nullptr;
}

std::string format_list(std::span<const double> values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i != 0) s += ", ";
    s += format_number(values[i]);
  }
  s += "]";
  return s;
}

std::string count_message(std::string_view name, std::size_t needed, std::string_view what,
                          std::size_t got) {
  std::string s(name);
  s += " needs ";
  s += std::to_string(needed);
  s += needed == 1 ? " parameter (" : " parameters (";
  s += what;
  s += "), got ";
  s += std::to_string(got);
  return s;
}

std::string rule_message(std::string_view name, std::string_view rule,
                         std::span<const double> params) {
  std::string s(name);
  s += " needs ";
  s += rule;
  s += ", got ";
  s += format_list(params);
  return s;
}

bool sorted(std::span<const double> p) { return std::is_sorted(p.begin(), p.end()); }

double clamp_to(double z, double min, double max) noexcept {
  if (z < min) return min;
  if (z > max) return max;
  return z;
}

}  // namespace

std::span<const Shape> all_shapes() noexcept { return k_all_shapes; }

std::string_view to_string(Shape shape) noexcept {
  const ShapeInfo* info = find_info(shape);
  return info != nullptr ? info->name : std::string_view("unknown");
}

std::optional<Shape> shape_from_string(std::string_view name) noexcept {
  for (const ShapeInfo& info : k_shapes) {
    if (info.name == name) return info.shape;
  }
  return std::nullopt;
}

bool is_piecewise_linear(Shape shape) noexcept {
  switch (shape) {
    case Shape::triangle:
    case Shape::trapezoid:
    case Shape::rectangle:
    case Shape::ramp:
    case Shape::binary:  // a step: piecewise constant, written with a jump
    case Shape::discrete:
    case Shape::constant:
      return true;
    default:
      return false;
  }
}

bool is_monotonic(Shape shape) noexcept {
  switch (shape) {
    case Shape::ramp:
    case Shape::sigmoid:
    case Shape::s_shape:
    case Shape::z_shape:
    case Shape::concave:
      return true;
    default:
      return false;
  }
}

bool is_takagi_sugeno(Shape shape) noexcept {
  return shape == Shape::constant || shape == Shape::linear || shape == Shape::function;
}

std::optional<std::string> check_params(Shape shape, std::span<const double> p,
                                        std::size_t input_count) {
  const ShapeInfo* info = find_info(shape);
  if (info == nullptr) return std::string("unknown shape");
  const std::string_view name = info->name;

  // Count.
  if (shape == Shape::discrete) {
    if (p.size() < 2 || p.size() % 2 != 0) {
      return std::string(name) + " needs x y pairs (x1 y1 x2 y2 ...), an even number of at " +
             "least 2 parameters, got " + std::to_string(p.size());
    }
  } else if (shape == Shape::linear) {
    const std::size_t needed = input_count + 1;
    if (p.size() != needed) return count_message(name, needed, info->params, p.size());
  } else if (shape == Shape::function) {
    if (!p.empty()) {
      return std::string(name) + " takes no parameters (its formula is the term's expression), " +
             "got " + format_list(p);
    }
  } else if (p.size() != info->count) {
    return count_message(name, info->count, info->params, p.size());
  }

  // Finiteness.
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i])) {
      if (shape == Shape::discrete || shape == Shape::linear) {
        return std::string(name) + " needs finite parameters, got " + format_number(p[i]) +
               " at position " + std::to_string(i + 1);
      }
      return rule_message(name, "finite parameters", p);
    }
  }

  // Order and sign.
  switch (shape) {
    case Shape::triangle:
      if (!sorted(p)) return rule_message(name, "a <= b <= c", p);
      break;
    case Shape::trapezoid:
      if (!sorted(p)) return rule_message(name, "a <= b <= c <= d", p);
      break;
    case Shape::rectangle:
      if (!(p[0] <= p[1])) return rule_message(name, "start <= end", p);
      break;
    case Shape::spike:
    case Shape::cosine:
      if (!(p[1] > 0.0)) return rule_message(name, "width > 0", p);
      break;
    case Shape::gaussian:
      if (!(p[1] > 0.0)) return rule_message(name, "sd > 0", p);
      break;
    case Shape::gaussian_product:
      if (!(p[1] > 0.0 && p[3] > 0.0)) return rule_message(name, "sd_a > 0 and sd_b > 0", p);
      break;
    case Shape::bell:
      if (!(p[1] > 0.0)) return rule_message(name, "width > 0", p);
      break;
    case Shape::s_shape:
    case Shape::z_shape:
      if (!(p[0] < p[1])) return rule_message(name, "start < end", p);
      break;
    case Shape::pi_shape:
      if (!sorted(p)) {
        return rule_message(name, "bottom_left <= top_left <= top_right <= bottom_right", p);
      }
      break;
    case Shape::concave:
      if (p[0] == p[1]) return rule_message(name, "inflection != end", p);
      break;
    case Shape::binary:
      if (p[0] == p[1]) return rule_message(name, "direction != start", p);
      break;
    case Shape::discrete:
      for (std::size_t i = 0; i < p.size(); i += 2) {
        const std::size_t k = i / 2 + 1;
        if (i >= 2 && p[i] < p[i - 2]) {
          return std::string(name) + " needs x ascending (x1 <= x2 <= ...), got x" +
                 std::to_string(k) + " = " + format_number(p[i]) + " after x" +
                 std::to_string(k - 1) + " = " + format_number(p[i - 2]);
        }
        if (!(p[i + 1] >= 0.0 && p[i + 1] <= 1.0)) {
          return std::string(name) + " needs 0 <= y <= 1, got y" + std::to_string(k) + " = " +
                 format_number(p[i + 1]);
        }
      }
      break;
    case Shape::ramp:
    case Shape::sigmoid:
    case Shape::sigmoid_difference:
    case Shape::sigmoid_product:
    case Shape::constant:
    case Shape::linear:
    case Shape::function:
      break;
  }
  return std::nullopt;
}

std::optional<std::string> check_expression(std::string_view expression,
                                            std::span<const std::string> variables) {
  std::vector<double> pool;
  try {
    detail::compile_function(expression, variables, pool);
  } catch (const Error& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

double membership(const Term& term, double x, std::span<const double> inputs) {
  if (term.shape == Shape::linear) {
    if (auto message = check_params(term.shape, term.params, inputs.size())) {
      throw Error("term '" + term.name + "' with " + std::to_string(inputs.size()) +
                  " input values: " + *message);
    }
  }
  std::vector<double> pool;
  const detail::CompiledTerm compiled = detail::compile_term(term, pool);
  return detail::membership(compiled, x, pool.data(), inputs.data());
}

namespace detail {

CompiledTerm compile_term(const Term& term, std::vector<double>& pool,
                          std::span<const std::string> variables) {
  if (term.shape != Shape::function) return compile_term(term, pool);
  if (auto message = check_params(term.shape, term.params, 0)) {
    throw Error("term '" + term.name + "': " + *message);
  }
  CompiledTerm c;
  c.shape = term.shape;
  c.height = term.height;
  const std::size_t start = pool.size();
  try {
    c.count = compile_function(term.expression, variables, pool);
  } catch (const Error& e) {
    throw Error("term '" + term.name + "': expression: " + e.what());
  }
  if (start > std::numeric_limits<std::uint32_t>::max() - c.count) {
    throw Error("term '" + term.name + "': too many parameters in the engine");
  }
  c.offset = static_cast<std::uint32_t>(start);
  return c;
}

}  // namespace detail

namespace detail {

CompiledTerm compile_term(const Term& term, std::vector<double>& pool) {
  if (term.shape == Shape::function) return compile_term(term, pool, {});
  const std::size_t input_count =
      term.shape == Shape::linear && !term.params.empty() ? term.params.size() - 1 : 0;
  if (auto message = check_params(term.shape, term.params, input_count)) {
    throw Error("term '" + term.name + "': " + *message);
  }
  CompiledTerm c;
  c.shape = term.shape;
  c.height = term.height;
  if (term.shape == Shape::discrete || term.shape == Shape::linear) {
    constexpr std::size_t k_limit = std::numeric_limits<std::uint32_t>::max();
    if (pool.size() > k_limit - term.params.size()) {
      throw Error("term '" + term.name + "': too many parameters in the engine");
    }
    c.offset = static_cast<std::uint32_t>(pool.size());
    c.count = static_cast<std::uint32_t>(term.params.size());
    pool.insert(pool.end(), term.params.begin(), term.params.end());
  } else {
    std::copy(term.params.begin(), term.params.end(), c.p.begin());
  }
  return c;
}

double tsukamoto(const CompiledTerm& t, double w, double min, double max,
                 const double* /*pool*/) noexcept {
  constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
  if (std::isnan(w) || !(t.height > 0.0)) return k_nan;
  // The degree relative to the height, within the shape's image [0, 1].
  const double v = std::clamp(w / t.height, 0.0, 1.0);
  const auto& p = t.p;
  double z = k_nan;
  switch (t.shape) {
    case Shape::ramp:
      // fuzzylite: scale v from [0, 1] to [start, end].
      z = p[0] == p[1] ? p[0] : (p[1] - p[0]) * v + p[0];
      break;
    case Shape::sigmoid: {
      const double inflection = p[0], slope = p[1];
      if (slope == 0.0) {
        z = inflection;  // constant 1/2: every x is as good
      } else if (v == 1.0) {
        z = slope > 0.0 ? max : min;
      } else if (v == 0.0) {
        z = slope > 0.0 ? min : max;
      } else {
        z = inflection + std::log(1.0 / v - 1.0) / -slope;
      }
      break;
    }
    case Shape::s_shape: {
      // Inverts 2 r^2 (lower half) and 1 - 2 r^2 (upper half). fuzzylite 6
      // takes the wrong root in the upper half; this is the exact inverse.
      const double start = p[0], end = p[1], d = end - start;
      z = v <= 0.5 ? start + d * std::sqrt(0.5 * v) : end - d * std::sqrt(0.5 * (1.0 - v));
      break;
    }
    case Shape::z_shape: {
      const double start = p[0], end = p[1], d = end - start;
      z = v >= 0.5 ? start + d * std::sqrt(0.5 * (1.0 - v)) : end - d * std::sqrt(0.5 * v);
      break;
    }
    case Shape::concave: {
      // Inverts (e - i) / (2e - i - x) (and its mirror): x = (i - e) / v + 2e - i.
      // fuzzylite 6 divides by membership(v) instead of v; this is the exact inverse.
      const double inflection = p[0], end = p[1];
      if (v == 0.0) {
        z = inflection < end ? min : max;
      } else {
        z = (inflection - end) / v + 2.0 * end - inflection;
      }
      break;
    }
    default:
      return k_nan;  // not invertible
  }
  return clamp_to(z, min, max);
}

double tsukamoto_fuzzylite(const CompiledTerm& t, double w, double min, double max) noexcept {
  const auto& p = t.p;
  const auto mu = [&](double x) { return membership(t, x, nullptr, nullptr); };
  switch (t.shape) {
    case Shape::ramp:
      return p[0] + w * (p[1] - p[0]);
    case Shape::sigmoid: {
      const double inflection = p[0], slope = p[1];
      const bool rising = slope >= 0.0;
      if (std::abs(w - 1.0) < 1e-6 || w == 1.0) return rising ? max : min;
      if (std::abs(w) < 1e-6) return rising ? min : max;
      return inflection + std::log(1.0 / w - 1.0) / -slope;
    }
    case Shape::s_shape: {
      const double d = p[1] - p[0];
      const double a = p[0] + std::sqrt(0.5 * w * d * d);
      const double b = p[1] + std::sqrt(-0.5 * (w - 1.0) * d * d);
      return std::abs(w - mu(a)) < std::abs(w - mu(b)) ? a : b;
    }
    case Shape::z_shape: {
      const double d = p[1] - p[0];
      const double a = p[0] + std::sqrt(-0.5 * (w - 1.0) * d * d);
      const double b = p[1] + std::sqrt(0.5 * w * d * d);
      return std::abs(w - mu(a)) < std::abs(w - mu(b)) ? a : b;
    }
    case Shape::concave: {
      const double i = p[0], e = p[1];
      return (i - e) / mu(w) + 2.0 * e - i;
    }
    default:
      return tsukamoto(t, w, min, max, nullptr);
  }
}

namespace {

/// Appends the graph over [min, max] of the piecewise-linear function through
/// the n vertices (x_of(i), y_of(i)) (x non-decreasing, flat before the first
/// vertex and after the last): the value at min, the vertices inside, the
/// value at max. Consecutive equal vertices are written once.
template <class X, class Y>
void clip_into(std::size_t n, X x_of, Y y_of, double min, double max,
               std::vector<std::pair<double, double>>& out) {
  const std::size_t first = out.size();
  auto push = [&](double x, double y) {
    if (out.size() > first && out.back().first == x && out.back().second == y) return;
    out.emplace_back(x, y);
  };
  // The value at x on the segment ending at vertex i, where x_of(i - 1) < x_of(i).
  auto interpolate = [&](std::size_t i, double x) {
    const double x0 = x_of(i - 1), y0 = y_of(i - 1);
    return y0 + (y_of(i) - y0) * ((x - x0) / (x_of(i) - x0));
  };
  auto value_at = [&](std::size_t i, double x) {  // i = index of the first vertex past x
    if (i == 0) return y_of(0);
    if (i == n) return y_of(n - 1);
    return interpolate(i, x);
  };

  std::size_t i = 0;
  while (i < n && x_of(i) < min) ++i;
  push(min, value_at(i, min));
  while (i < n && x_of(i) <= max) {
    push(x_of(i), y_of(i));
    ++i;
  }
  push(max, value_at(i, max));
}

}  // namespace

void polyline(const CompiledTerm& t, double min, double max, const double* pool,
              std::vector<std::pair<double, double>>& out) {
  const double h = t.height;
  const auto& p = t.p;
  if (t.shape == Shape::discrete) {
    const double* xy = pool + t.offset;
    clip_into(
        t.count / 2, [xy](std::size_t i) { return xy[2 * i]; },
        [xy, h](std::size_t i) { return h * xy[2 * i + 1]; }, min, max, out);
    return;
  }
  std::array<std::pair<double, double>, 4> v{};
  std::size_t n = 0;
  switch (t.shape) {
    case Shape::triangle:
      v = {{{p[0], 0.0}, {p[1], h}, {p[2], 0.0}}};
      n = 3;
      break;
    case Shape::trapezoid:
      v = {{{p[0], 0.0}, {p[1], h}, {p[2], h}, {p[3], 0.0}}};
      n = 4;
      break;
    case Shape::rectangle:
      v = {{{p[0], 0.0}, {p[0], h}, {p[1], h}, {p[1], 0.0}}};
      n = 4;
      break;
    case Shape::ramp:
      if (p[0] < p[1]) {
        v = {{{p[0], 0.0}, {p[1], h}}};
        n = 2;
      } else if (p[0] > p[1]) {
        v = {{{p[1], h}, {p[0], 0.0}}};
        n = 2;
      } else {
        v = {{{min, 0.0}}};  // start == end: 0 everywhere
        n = 1;
      }
      break;
    case Shape::binary:
      if (p[1] > p[0]) {
        v = {{{p[0], 0.0}, {p[0], h}}};
      } else {
        v = {{{p[0], h}, {p[0], 0.0}}};
      }
      n = 2;
      break;
    case Shape::constant:
      v = {{{min, h * p[0]}}};
      n = 1;
      break;
    default:
      return;  // not piecewise linear: nothing to write
  }
  clip_into(
      n, [&v](std::size_t i) { return v[i].first; }, [&v](std::size_t i) { return v[i].second; },
      min, max, out);
}

}  // namespace detail
}  // namespace fuzzy
