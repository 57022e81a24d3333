// Membership functions: the laws every shape obeys (within [0, height], NaN
// in -> NaN out, a finite limit at +-inf), the documented special points with
// values computed by hand, parameter checking and its messages, and the
// internal compiled form: compile_term + detail::membership, polyline() and
// tsukamoto().
//
// Random cases use a fixed seed; set FUZZYNAV_SEED to try another.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <fuzzy/error.hpp>
#include <fuzzy/term.hpp>

#include "common/seed.hpp"
#include "compiled_term.hpp"

namespace {

using fuzzy::Shape;
using fuzzy::Term;
using Polyline = std::vector<std::pair<double, double>>;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf = std::numeric_limits<double>::infinity();
constexpr double k_heights[] = {1.0, 0.75, 0.5, 0.1};

std::uint64_t seed() { return fuzzynav_test::seed(20240611u); }

std::string test_name(Shape shape) {
  std::string s(fuzzy::to_string(shape));
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

Term make(Shape shape, std::vector<double> params, double height = 1.0) {
  return Term{"t", shape, std::move(params), height};
}

double mu(const Term& t, double x, std::span<const double> inputs = {}) {
  return fuzzy::membership(t, x, inputs);
}

/// The number of inputs random linear terms are made for.
constexpr std::size_t k_linear_inputs = 2;

/// A random valid parameter set, values mostly in [-10, 10]; the
/// piecewise-linear shapes are sometimes degenerate (coinciding vertices).
std::vector<double> random_params(Shape shape, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::uniform_real_distribution<double> positive(0.1, 5.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto slope = [&] {
    const double s = std::uniform_real_distribution<double>(0.1, 10.0)(rng);
    return unit(rng) < 0.5 ? -s : s;
  };
  auto sorted = [&](std::size_t n) {
    std::vector<double> v(n);
    for (double& x : v) x = u(rng);
    if (unit(rng) < 0.15 && n > 1) v[1] = v[0];  // a degenerate case now and then
    std::sort(v.begin(), v.end());
    return v;
  };
  auto distinct = [&] {
    double a = u(rng);
    double b = u(rng);
    while (b == a) b = u(rng);
    return std::pair{a, b};
  };
  switch (shape) {
    case Shape::triangle:
      return sorted(3);
    case Shape::trapezoid:
      return sorted(4);
    case Shape::rectangle:
      return sorted(2);
    case Shape::ramp:
      return {u(rng), u(rng)};
    case Shape::spike:
    case Shape::cosine:
    case Shape::gaussian:
      return {u(rng), positive(rng)};
    case Shape::gaussian_product:
      return {u(rng), positive(rng), u(rng), positive(rng)};
    case Shape::bell:
      return {u(rng), positive(rng), std::uniform_real_distribution<double>(0.5, 4.0)(rng)};
    case Shape::sigmoid:
      return {u(rng), slope()};
    case Shape::sigmoid_difference:
    case Shape::sigmoid_product:
      return {u(rng), slope(), slope(), u(rng)};
    case Shape::s_shape:
    case Shape::z_shape: {
      auto [a, b] = distinct();
      return {std::min(a, b), std::max(a, b)};
    }
    case Shape::pi_shape:
      return sorted(4);
    case Shape::concave:
    case Shape::binary: {
      auto [a, b] = distinct();
      return {a, b};
    }
    case Shape::discrete: {
      const int n = std::uniform_int_distribution<int>(1, 7)(rng);
      std::vector<double> x(static_cast<std::size_t>(n));
      for (double& v : x) v = u(rng);
      std::sort(x.begin(), x.end());
      if (n > 2 && unit(rng) < 0.3) x[1] = x[2];  // a jump
      std::vector<double> p;
      for (double v : x) {
        p.push_back(v);
        const double r = unit(rng);
        p.push_back(r < 0.1 ? 0.0 : r > 0.9 ? 1.0 : unit(rng));
      }
      return p;
    }
    case Shape::constant:
      return {u(rng)};
    case Shape::linear: {
      std::vector<double> p(k_linear_inputs + 1);
      for (double& v : p) v = u(rng);
      return p;
    }
    case Shape::function:
      return {};  // an expression, not parameters: tested in test_function.cpp
  }
  return {};
}

/// Points to evaluate a term at: random ones, the parameters themselves and
/// their immediate neighbours (where branches switch).
std::vector<double> probe_points(const Term& t, std::mt19937_64& rng, int random_count = 60) {
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<double> xs;
  for (int i = 0; i < random_count; ++i) xs.push_back(u(rng));
  for (double p : t.params) {
    xs.push_back(p);
    xs.push_back(std::nextafter(p, -k_inf));
    xs.push_back(std::nextafter(p, k_inf));
  }
  return xs;
}

// ------------------------------------------------------ laws for every shape

class EveryShape : public ::testing::TestWithParam<Shape> {
 protected:
  Shape shape() const { return GetParam(); }
  bool takagi_sugeno() const { return fuzzy::is_takagi_sugeno(shape()); }
  std::mt19937_64 rng_{seed() + static_cast<std::uint64_t>(GetParam())};
  const std::vector<double> inputs_ = {0.3, -1.7};
};

// Each law runs on the shapes it is about (instantiated below).
std::vector<Shape> shapes_where(bool (*keep)(Shape)) {
  std::vector<Shape> v;
  for (Shape s : fuzzy::all_shapes()) {
    if (keep(s)) v.push_back(s);
  }
  return v;
}
bool gives_degrees(Shape s) { return !fuzzy::is_takagi_sugeno(s); }
// The parametric shapes (every shape but `function`, whose laws depend on its
// expression; test_function.cpp covers it).
bool parametric(Shape s) { return s != Shape::function; }

// Shapes whose membership is a degree of x (constant and linear give values).
class DegreeShape : public EveryShape {};
// Piecewise-linear shapes (polyline) and monotonic ones (Tsukamoto).
class PiecewiseLinearShape : public EveryShape {};
class MonotonicShape : public EveryShape {};

TEST_P(DegreeShape, MembershipWithinZeroAndHeight) {
  for (double h : k_heights) {
    for (int k = 0; k < 150; ++k) {
      const Term t = make(shape(), random_params(shape(), rng_), h);
      for (double x : probe_points(t, rng_)) {
        const double m = mu(t, x);
        ASSERT_FALSE(std::isnan(m)) << x;
        ASSERT_GE(m, 0.0) << "x = " << x << ", h = " << h;
        ASSERT_LE(m, h) << "x = " << x << ", h = " << h;
      }
    }
  }
}

TEST_P(EveryShape, NanGivesNan) {
  for (int k = 0; k < 20; ++k) {
    const Term t = make(shape(), random_params(shape(), rng_), 0.5);
    if (takagi_sugeno()) {
      // Not functions of x: a NaN x is ignored, as in fuzzylite.
      EXPECT_EQ(mu(t, k_nan, inputs_), mu(t, 0.0, inputs_));
    } else {
      EXPECT_TRUE(std::isnan(mu(t, k_nan)));
    }
  }
}

TEST_P(DegreeShape, InfinityGivesTheFiniteLimit) {
  for (double h : k_heights) {
    for (int k = 0; k < 100; ++k) {
      const Term t = make(shape(), random_params(shape(), rng_), h);
      for (double sign : {-1.0, 1.0}) {
        const double at_inf = mu(t, sign * k_inf);
        ASSERT_TRUE(std::isfinite(at_inf));
        EXPECT_GE(at_inf, 0.0);
        EXPECT_LE(at_inf, h);
        // Every random shape has settled by 1e300 (bell slopes are >= 1/2).
        EXPECT_NEAR(at_inf, mu(t, sign * 1e300), 1e-9) << "sign " << sign;
      }
    }
  }
}

TEST_P(EveryShape, CheckParamsAcceptsValidParams) {
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> p = random_params(shape(), rng_);
    const auto message = fuzzy::check_params(shape(), p, k_linear_inputs);
    EXPECT_FALSE(message.has_value()) << *message;
  }
}

TEST_P(EveryShape, CheckParamsRejectsWrongCountAndNonFinite) {
  const std::vector<double> valid = random_params(shape(), rng_);
  const std::string prefix = std::string(fuzzy::to_string(shape())) + " needs ";

  std::vector<double> fewer(valid.begin(), valid.end() - 1);
  std::vector<double> more = valid;
  more.push_back(1.0);
  if (shape() == Shape::discrete) more.push_back(1.0);  // still x y pairs: 1 more point is valid
  for (const auto& p : {fewer, more}) {
    if (shape() == Shape::discrete && p.size() % 2 == 0) continue;
    const auto message = fuzzy::check_params(shape(), p, k_linear_inputs);
    ASSERT_TRUE(message.has_value()) << p.size() << " parameters";
    EXPECT_EQ(message->rfind(prefix, 0), 0u) << *message;
    EXPECT_NE(message->find("got " + std::to_string(p.size())), std::string::npos) << *message;
  }

  for (double bad : {k_nan, k_inf, -k_inf}) {
    for (std::size_t i = 0; i < valid.size(); ++i) {
      std::vector<double> p = valid;
      p[i] = bad;
      const auto message = fuzzy::check_params(shape(), p, k_linear_inputs);
      ASSERT_TRUE(message.has_value()) << "parameter " << i << " = " << bad;
      EXPECT_EQ(message->rfind(prefix + "finite parameters, got ", 0), 0u) << *message;
    }
  }
}

// The engine's form and the public convenience agree bit for bit.
TEST_P(EveryShape, CompiledTermEqualsPublicMembership) {
  std::vector<double> pool = {42.0, 43.0};  // something before: offsets must be honoured
  std::vector<fuzzy::detail::CompiledTerm> compiled;
  std::vector<Term> terms;
  for (int k = 0; k < 30; ++k) {
    terms.push_back(make(shape(), random_params(shape(), rng_), k_heights[k % 4]));
    compiled.push_back(fuzzy::detail::compile_term(terms.back(), pool));
  }
  for (std::size_t k = 0; k < terms.size(); ++k) {
    std::vector<double> xs = probe_points(terms[k], rng_);
    xs.insert(xs.end(), {k_nan, k_inf, -k_inf, 0.0});
    for (double x : xs) {
      const double expected = mu(terms[k], x, inputs_);
      const double got = fuzzy::detail::membership(compiled[k], x, pool.data(), inputs_.data());
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(got));
      } else {
        EXPECT_EQ(got, expected) << "x = " << x;
      }
    }
  }
}

/// Linear interpolation of a polyline at x in [front.x, back.x]; nothing when
/// x is where the polyline jumps (two vertices at x with different values).
std::optional<double> interpolate(const Polyline& v, double x) {
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    if (v[i].first == x && v[i + 1].first == x && v[i].second != v[i + 1].second) {
      return std::nullopt;
    }
  }
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const auto [x0, y0] = v[i];
    const auto [x1, y1] = v[i + 1];
    if (x0 <= x && x <= x1) {
      if (x0 == x1) return y0;
      return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
  }
  if (v.size() == 1 && v[0].first == x) return v[0].second;
  return std::nullopt;
}

TEST_P(PiecewiseLinearShape, PolylineReproducesMembership) {
  std::uniform_real_distribution<double> lo(-15.0, 5.0);
  std::uniform_real_distribution<double> width(0.5, 25.0);
  for (double h : k_heights) {
    for (int k = 0; k < 150; ++k) {
      const Term t = make(shape(), random_params(shape(), rng_), h);
      const double min = lo(rng_);
      const double max = min + width(rng_);
      std::vector<double> pool;
      const auto c = fuzzy::detail::compile_term(t, pool);
      Polyline v = {{-1.0, -1.0}};  // something before: polyline appends
      fuzzy::detail::polyline(c, min, max, pool.data(), v);
      v.erase(v.begin());

      ASSERT_GE(v.size(), 2u);
      EXPECT_EQ(v.front().first, min);
      EXPECT_EQ(v.back().first, max);
      for (std::size_t i = 0; i + 1 < v.size(); ++i) {
        ASSERT_LE(v[i].first, v[i + 1].first) << "vertices out of order at " << i;
      }
      for (const auto& [x, y] : v) {
        EXPECT_GE(x, min);
        EXPECT_LE(x, max);
      }

      std::vector<double> xs = {min, max};
      std::uniform_real_distribution<double> in(min, max);
      for (int i = 0; i < 100; ++i) xs.push_back(in(rng_));
      for (const auto& vertex : v) xs.push_back(vertex.first);
      for (double p : t.params) {
        if (p >= min && p <= max) xs.push_back(p);
      }
      for (double x : xs) {
        const auto y = interpolate(v, x);
        if (!y) continue;  // exactly at a jump
        EXPECT_NEAR(*y, mu(t, x), 1e-12) << "x = " << x << " in [" << min << ", " << max << "]";
      }
    }
  }
}

TEST_P(MonotonicShape, TsukamotoInvertsMonotonicShapes) {
  std::uniform_real_distribution<double> lo(-15.0, 5.0);
  std::uniform_real_distribution<double> width(0.5, 25.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double h : k_heights) {
    for (int k = 0; k < 150; ++k) {
      const Term t = make(shape(), random_params(shape(), rng_), h);
      const double min = lo(rng_);
      const double max = min + width(rng_);
      std::vector<double> pool;
      const auto c = fuzzy::detail::compile_term(t, pool);
      const double m_min = mu(t, min);
      const double m_max = mu(t, max);
      const double image_lo = std::min(m_min, m_max);
      const double image_hi = std::max(m_min, m_max);

      std::vector<double> ws = {image_lo, image_hi};
      for (int i = 0; i < 30; ++i) ws.push_back(image_lo + (image_hi - image_lo) * unit(rng_));
      for (double w : ws) {
        const double z = fuzzy::detail::tsukamoto(c, w, min, max, pool.data());
        ASSERT_GE(z, min);
        ASSERT_LE(z, max);
        EXPECT_NEAR(mu(t, z), w, 1e-9) << "w = " << w << " on [" << min << ", " << max << "]";
      }
      // Outside the image: an x where the membership is nearest to w.
      for (double w : {image_hi + (h - image_hi) * unit(rng_), 2.0 * h}) {
        if (w <= image_hi) continue;
        const double z = fuzzy::detail::tsukamoto(c, w, min, max, pool.data());
        EXPECT_GE(z, min);
        EXPECT_LE(z, max);
        EXPECT_NEAR(mu(t, z), image_hi, 1e-12) << "w = " << w;
      }
      for (double w : {image_lo * unit(rng_), -0.5}) {
        if (w >= image_lo) continue;
        const double z = fuzzy::detail::tsukamoto(c, w, min, max, pool.data());
        EXPECT_GE(z, min);
        EXPECT_LE(z, max);
        EXPECT_NEAR(mu(t, z), image_lo, 1e-12) << "w = " << w;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, EveryShape, ::testing::ValuesIn(shapes_where(parametric)),
                         [](const auto& param_info) { return test_name(param_info.param); });
INSTANTIATE_TEST_SUITE_P(All, DegreeShape, ::testing::ValuesIn(shapes_where(gives_degrees)),
                         [](const auto& param_info) { return test_name(param_info.param); });
INSTANTIATE_TEST_SUITE_P(All, PiecewiseLinearShape,
                         ::testing::ValuesIn(shapes_where(fuzzy::is_piecewise_linear)),
                         [](const auto& param_info) { return test_name(param_info.param); });
INSTANTIATE_TEST_SUITE_P(All, MonotonicShape,
                         ::testing::ValuesIn(shapes_where(fuzzy::is_monotonic)),
                         [](const auto& param_info) { return test_name(param_info.param); });

// ---------------------------------------------- special points, by hand

class SpecialPoints : public ::testing::TestWithParam<double> {
 protected:
  double h() const { return GetParam(); }
  double m(Shape s, std::vector<double> p, double x) const {
    return mu(make(s, std::move(p), h()), x);
  }
};

TEST_P(SpecialPoints, Triangle) {
  const std::vector<double> p = {1, 3, 7};
  EXPECT_EQ(m(Shape::triangle, p, 3), h());  // peak at b
  EXPECT_EQ(m(Shape::triangle, p, 1), 0.0);
  EXPECT_EQ(m(Shape::triangle, p, 7), 0.0);
  EXPECT_EQ(m(Shape::triangle, p, 0.5), 0.0);
  EXPECT_EQ(m(Shape::triangle, p, 8), 0.0);
  EXPECT_DOUBLE_EQ(m(Shape::triangle, p, 2), h() * 0.5);   // (2-1)/(3-1)
  EXPECT_DOUBLE_EQ(m(Shape::triangle, p, 5), h() * 0.5);   // (7-5)/(7-3)
  EXPECT_DOUBLE_EQ(m(Shape::triangle, p, 6), h() * 0.25);  // (7-6)/(7-3)
  EXPECT_EQ(m(Shape::triangle, p, -k_inf), 0.0);
  EXPECT_EQ(m(Shape::triangle, p, k_inf), 0.0);
  // Degenerate: a shoulder (a == b) and a singleton (a == b == c).
  EXPECT_EQ(m(Shape::triangle, {1, 1, 3}, 1), h());
  EXPECT_DOUBLE_EQ(m(Shape::triangle, {1, 1, 3}, 2), h() * 0.5);
  EXPECT_EQ(m(Shape::triangle, {2, 2, 2}, 2), h());
  EXPECT_EQ(m(Shape::triangle, {2, 2, 2}, 2.001), 0.0);
}

TEST_P(SpecialPoints, Trapezoid) {
  const std::vector<double> p = {0, 2, 4, 8};
  EXPECT_EQ(m(Shape::trapezoid, p, -1), 0.0);
  EXPECT_EQ(m(Shape::trapezoid, p, 0), 0.0);
  EXPECT_DOUBLE_EQ(m(Shape::trapezoid, p, 1), h() * 0.5);
  EXPECT_EQ(m(Shape::trapezoid, p, 2), h());
  EXPECT_EQ(m(Shape::trapezoid, p, 3), h());
  EXPECT_EQ(m(Shape::trapezoid, p, 4), h());
  EXPECT_DOUBLE_EQ(m(Shape::trapezoid, p, 6), h() * 0.5);
  EXPECT_DOUBLE_EQ(m(Shape::trapezoid, p, 7), h() * 0.25);
  EXPECT_EQ(m(Shape::trapezoid, p, 8), 0.0);
  EXPECT_EQ(m(Shape::trapezoid, p, k_inf), 0.0);
  EXPECT_EQ(m(Shape::trapezoid, {0, 0, 1, 1}, 0), h());  // a rectangle
  EXPECT_EQ(m(Shape::trapezoid, {0, 0, 1, 1}, 1), h());
}

TEST_P(SpecialPoints, Rectangle) {
  const std::vector<double> p = {2, 5};
  EXPECT_EQ(m(Shape::rectangle, p, 2), h());
  EXPECT_EQ(m(Shape::rectangle, p, 3.3), h());
  EXPECT_EQ(m(Shape::rectangle, p, 5), h());
  EXPECT_EQ(m(Shape::rectangle, p, 1.99), 0.0);
  EXPECT_EQ(m(Shape::rectangle, p, 5.01), 0.0);
  EXPECT_EQ(m(Shape::rectangle, p, -k_inf), 0.0);
}

TEST_P(SpecialPoints, Ramp) {
  EXPECT_EQ(m(Shape::ramp, {1, 5}, 0), 0.0);
  EXPECT_EQ(m(Shape::ramp, {1, 5}, 1), 0.0);
  EXPECT_DOUBLE_EQ(m(Shape::ramp, {1, 5}, 3), h() * 0.5);
  EXPECT_EQ(m(Shape::ramp, {1, 5}, 5), h());
  EXPECT_EQ(m(Shape::ramp, {1, 5}, 6), h());
  EXPECT_EQ(m(Shape::ramp, {1, 5}, k_inf), h());
  EXPECT_EQ(m(Shape::ramp, {1, 5}, -k_inf), 0.0);
  // Falling.
  EXPECT_EQ(m(Shape::ramp, {5, 1}, 5), 0.0);
  EXPECT_DOUBLE_EQ(m(Shape::ramp, {5, 1}, 4), h() * 0.25);
  EXPECT_EQ(m(Shape::ramp, {5, 1}, 1), h());
  EXPECT_EQ(m(Shape::ramp, {5, 1}, -k_inf), h());
  // start == end: 0 everywhere (fuzzylite).
  EXPECT_EQ(m(Shape::ramp, {2, 2}, 2), 0.0);
  EXPECT_EQ(m(Shape::ramp, {2, 2}, 3), 0.0);
}

TEST_P(SpecialPoints, Spike) {
  // exp(-|10 (x - center) / width|)
  EXPECT_EQ(m(Shape::spike, {2, 5}, 2), h());
  EXPECT_DOUBLE_EQ(m(Shape::spike, {2, 5}, 2.5), h() * std::exp(-1.0));
  EXPECT_DOUBLE_EQ(m(Shape::spike, {2, 5}, 1.5), h() * 0.36787944117144233);
  EXPECT_DOUBLE_EQ(m(Shape::spike, {2, 5}, 3), h() * std::exp(-2.0));
  EXPECT_EQ(m(Shape::spike, {2, 5}, k_inf), 0.0);
}

TEST_P(SpecialPoints, Cosine) {
  // 0.5 (1 + cos(2 pi (x - center) / width)) on [center - width/2, center + width/2]
  EXPECT_EQ(m(Shape::cosine, {0, 4}, 0), h());
  EXPECT_NEAR(m(Shape::cosine, {0, 4}, 1), h() * 0.5, 1e-15);
  EXPECT_NEAR(m(Shape::cosine, {0, 4}, -1), h() * 0.5, 1e-15);
  EXPECT_NEAR(m(Shape::cosine, {0, 4}, 2), 0.0, 1e-15);
  EXPECT_EQ(m(Shape::cosine, {0, 4}, 2.5), 0.0);
  EXPECT_EQ(m(Shape::cosine, {0, 4}, -k_inf), 0.0);
}

TEST_P(SpecialPoints, Gaussian) {
  EXPECT_EQ(m(Shape::gaussian, {1, 2}, 1), h());                          // at the mean
  EXPECT_DOUBLE_EQ(m(Shape::gaussian, {1, 2}, 3), h() * std::exp(-0.5));  // mean + sd
  EXPECT_DOUBLE_EQ(m(Shape::gaussian, {1, 2}, -1), h() * 0.6065306597126334);
  EXPECT_DOUBLE_EQ(m(Shape::gaussian, {1, 2}, 5), h() * std::exp(-2.0));  // mean + 2 sd
  EXPECT_EQ(m(Shape::gaussian, {1, 2}, k_inf), 0.0);
  EXPECT_EQ(m(Shape::gaussian, {1, 2}, -k_inf), 0.0);
}

TEST_P(SpecialPoints, GaussianProduct) {
  // Left half of N(0, 1), 1 between the means, right half of N(2, 3).
  const std::vector<double> p = {0, 1, 2, 3};
  EXPECT_EQ(m(Shape::gaussian_product, p, 1), h());
  EXPECT_EQ(m(Shape::gaussian_product, p, 0), h());
  EXPECT_EQ(m(Shape::gaussian_product, p, 2), h());
  EXPECT_DOUBLE_EQ(m(Shape::gaussian_product, p, -1), h() * std::exp(-0.5));
  EXPECT_DOUBLE_EQ(m(Shape::gaussian_product, p, 5), h() * std::exp(-0.5));  // (5-2)^2/(2*9)
  EXPECT_EQ(m(Shape::gaussian_product, p, k_inf), 0.0);
}

TEST_P(SpecialPoints, Bell) {
  // 1 / (1 + |(x - center) / width|^(2 slope))
  EXPECT_EQ(m(Shape::bell, {0, 2, 3}, 0), h());
  EXPECT_DOUBLE_EQ(m(Shape::bell, {0, 2, 3}, 2), h() * 0.5);  // center + width
  EXPECT_DOUBLE_EQ(m(Shape::bell, {0, 2, 3}, -2), h() * 0.5);
  EXPECT_DOUBLE_EQ(m(Shape::bell, {0, 2, 3}, 4), h() / 65.0);  // 1 / (1 + 2^6)
  EXPECT_EQ(m(Shape::bell, {0, 2, 3}, k_inf), 0.0);
  // Slope 0: 1/2 everywhere; a negative slope turns the bell upside down.
  EXPECT_EQ(m(Shape::bell, {0, 2, 0}, 7), h() * 0.5);
  EXPECT_EQ(m(Shape::bell, {0, 2, 0}, k_inf), h() * 0.5);
  EXPECT_EQ(m(Shape::bell, {0, 2, -1}, 0), 0.0);
  EXPECT_EQ(m(Shape::bell, {0, 2, -1}, k_inf), h());
}

TEST_P(SpecialPoints, Sigmoid) {
  EXPECT_DOUBLE_EQ(m(Shape::sigmoid, {1, 2}, 1), h() * 0.5);  // inflection
  // 1 / (1 + exp(-ln 3)) = 3/4
  EXPECT_DOUBLE_EQ(m(Shape::sigmoid, {1, 2}, 1 + std::log(3.0) / 2), h() * 0.75);
  EXPECT_EQ(m(Shape::sigmoid, {1, 2}, k_inf), h());
  EXPECT_EQ(m(Shape::sigmoid, {1, 2}, -k_inf), 0.0);
  EXPECT_EQ(m(Shape::sigmoid, {1, -2}, k_inf), 0.0);
  EXPECT_EQ(m(Shape::sigmoid, {1, -2}, -k_inf), h());
  // Slope 0: 1/2 everywhere, also at +-inf (no 0 * inf).
  EXPECT_EQ(m(Shape::sigmoid, {1, 0}, 5), h() * 0.5);
  EXPECT_EQ(m(Shape::sigmoid, {1, 0}, k_inf), h() * 0.5);
  EXPECT_EQ(m(Shape::sigmoid, {1, 0}, -k_inf), h() * 0.5);
}

TEST_P(SpecialPoints, SigmoidDifference) {
  // |s(x; left, rising) - s(x; right, falling)| with s(x; c, a) = 1 / (1 + exp(-a (x - c)))
  const std::vector<double> p = {-1, 5, 5, 1};
  const double at0 = 1.0 / (1.0 + std::exp(-5.0)) - 1.0 / (1.0 + std::exp(5.0));
  EXPECT_DOUBLE_EQ(m(Shape::sigmoid_difference, p, 0), h() * at0);
  EXPECT_NEAR(at0, 0.9866142981514304, 1e-15);  // numpy
  EXPECT_DOUBLE_EQ(m(Shape::sigmoid_difference, p, -1), h() * (0.5 - 1.0 / (1.0 + std::exp(10.0))));
  EXPECT_EQ(m(Shape::sigmoid_difference, p, k_inf), 0.0);
  EXPECT_EQ(m(Shape::sigmoid_difference, p, -k_inf), 0.0);
  EXPECT_EQ(m(Shape::sigmoid_difference, {0, 0, 0, 1}, k_inf), 0.0);  // both slopes 0
}

TEST_P(SpecialPoints, SigmoidProduct) {
  const std::vector<double> p = {-1, 5, -5, 1};
  const double s = 1.0 / (1.0 + std::exp(-5.0));
  EXPECT_DOUBLE_EQ(m(Shape::sigmoid_product, p, 0), h() * s * s);
  EXPECT_NEAR(s * s, 0.9866590924049252, 1e-15);  // numpy
  EXPECT_DOUBLE_EQ(m(Shape::sigmoid_product, p, -1), h() * 0.5 / (1.0 + std::exp(-10.0)));
  EXPECT_EQ(m(Shape::sigmoid_product, p, k_inf), 0.0);
  EXPECT_EQ(m(Shape::sigmoid_product, p, -k_inf), 0.0);
  EXPECT_EQ(m(Shape::sigmoid_product, {0, 0, 0, 1}, k_inf), h() * 0.25);  // both slopes 0
}

TEST_P(SpecialPoints, SShapeAndZShape) {
  // s: 2 r^2 up to the midpoint, 1 - 2 (1 - r)^2 after, with r = (x - start) / (end - start).
  EXPECT_EQ(m(Shape::s_shape, {0, 4}, 0), 0.0);
  EXPECT_DOUBLE_EQ(m(Shape::s_shape, {0, 4}, 1), h() * 0.125);
  EXPECT_DOUBLE_EQ(m(Shape::s_shape, {0, 4}, 2), h() * 0.5);
  EXPECT_DOUBLE_EQ(m(Shape::s_shape, {0, 4}, 3), h() * 0.875);
  EXPECT_EQ(m(Shape::s_shape, {0, 4}, 4), h());
  EXPECT_EQ(m(Shape::s_shape, {0, 4}, -k_inf), 0.0);
  EXPECT_EQ(m(Shape::s_shape, {0, 4}, k_inf), h());
  // z = 1 - s
  EXPECT_EQ(m(Shape::z_shape, {0, 4}, 0), h());
  EXPECT_DOUBLE_EQ(m(Shape::z_shape, {0, 4}, 1), h() * 0.875);
  EXPECT_DOUBLE_EQ(m(Shape::z_shape, {0, 4}, 2), h() * 0.5);
  EXPECT_DOUBLE_EQ(m(Shape::z_shape, {0, 4}, 3), h() * 0.125);
  EXPECT_EQ(m(Shape::z_shape, {0, 4}, 4), 0.0);
  EXPECT_EQ(m(Shape::z_shape, {0, 4}, -k_inf), h());
  EXPECT_EQ(m(Shape::z_shape, {0, 4}, k_inf), 0.0);
}

TEST_P(SpecialPoints, PiShape) {
  // s-shape on [0, 2] times z-shape on [4, 8].
  const std::vector<double> p = {0, 2, 4, 8};
  EXPECT_EQ(m(Shape::pi_shape, p, 0), 0.0);
  EXPECT_DOUBLE_EQ(m(Shape::pi_shape, p, 0.5), h() * 0.125);
  EXPECT_DOUBLE_EQ(m(Shape::pi_shape, p, 1), h() * 0.5);
  EXPECT_EQ(m(Shape::pi_shape, p, 3), h());
  EXPECT_DOUBLE_EQ(m(Shape::pi_shape, p, 6), h() * 0.5);
  EXPECT_DOUBLE_EQ(m(Shape::pi_shape, p, 7), h() * 0.125);
  EXPECT_EQ(m(Shape::pi_shape, p, 8), 0.0);
  EXPECT_EQ(m(Shape::pi_shape, p, k_inf), 0.0);
  EXPECT_EQ(m(Shape::pi_shape, p, -k_inf), 0.0);
}

TEST_P(SpecialPoints, Concave) {
  // Increasing (inflection 1 < end 3): (e - i) / (2e - i - x) below e, 1 from e on.
  EXPECT_DOUBLE_EQ(m(Shape::concave, {1, 3}, 1), h() * 0.5);   // 2 / 4 at the inflection
  EXPECT_DOUBLE_EQ(m(Shape::concave, {1, 3}, -1), h() / 3.0);  // 2 / 6
  EXPECT_EQ(m(Shape::concave, {1, 3}, 3), h());
  EXPECT_EQ(m(Shape::concave, {1, 3}, 4), h());
  EXPECT_EQ(m(Shape::concave, {1, 3}, k_inf), h());
  EXPECT_EQ(m(Shape::concave, {1, 3}, -k_inf), 0.0);
  // Decreasing (inflection 3 > end 1): (i - e) / (i - 2e + x) above e.
  EXPECT_DOUBLE_EQ(m(Shape::concave, {3, 1}, 3), h() * 0.5);
  EXPECT_DOUBLE_EQ(m(Shape::concave, {3, 1}, 5), h() / 3.0);
  EXPECT_EQ(m(Shape::concave, {3, 1}, 1), h());
  EXPECT_EQ(m(Shape::concave, {3, 1}, 0), h());
  EXPECT_EQ(m(Shape::concave, {3, 1}, k_inf), 0.0);
  EXPECT_EQ(m(Shape::concave, {3, 1}, -k_inf), h());
}

TEST_P(SpecialPoints, Binary) {
  EXPECT_EQ(m(Shape::binary, {2, 5}, 2), h());  // x >= start toward direction
  EXPECT_EQ(m(Shape::binary, {2, 5}, 3), h());
  EXPECT_EQ(m(Shape::binary, {2, 5}, 1.9), 0.0);
  EXPECT_EQ(m(Shape::binary, {2, 5}, k_inf), h());
  EXPECT_EQ(m(Shape::binary, {2, 5}, -k_inf), 0.0);
  EXPECT_EQ(m(Shape::binary, {2, -1}, 2), h());
  EXPECT_EQ(m(Shape::binary, {2, -1}, 1), h());
  EXPECT_EQ(m(Shape::binary, {2, -1}, 2.1), 0.0);
  EXPECT_EQ(m(Shape::binary, {2, -1}, -k_inf), h());
}

TEST_P(SpecialPoints, Discrete) {
  const std::vector<double> p = {0, 0, 1, 1, 3, 0.5};
  EXPECT_EQ(m(Shape::discrete, p, -1), 0.0);
  EXPECT_EQ(m(Shape::discrete, p, 0), 0.0);
  EXPECT_DOUBLE_EQ(m(Shape::discrete, p, 0.5), h() * 0.5);
  EXPECT_EQ(m(Shape::discrete, p, 1), h());
  EXPECT_DOUBLE_EQ(m(Shape::discrete, p, 2), h() * 0.75);
  EXPECT_EQ(m(Shape::discrete, p, 3), h() * 0.5);
  EXPECT_EQ(m(Shape::discrete, p, 10), h() * 0.5);  // last y held
  EXPECT_EQ(m(Shape::discrete, p, k_inf), h() * 0.5);
  EXPECT_EQ(m(Shape::discrete, p, -k_inf), 0.0);
  // One point: constant. A jump at x = 1: the first point there counts (fuzzylite).
  EXPECT_EQ(m(Shape::discrete, {4, 0.25}, -3), h() * 0.25);
  EXPECT_EQ(m(Shape::discrete, {0, 0, 1, 0, 1, 1, 2, 1}, 1), 0.0);
  EXPECT_EQ(m(Shape::discrete, {0, 0, 1, 0, 1, 1, 2, 1}, 1.5), h());
}

TEST_P(SpecialPoints, ConstantAndLinear) {
  EXPECT_EQ(m(Shape::constant, {2.5}, 0), h() * 2.5);
  EXPECT_EQ(m(Shape::constant, {2.5}, k_nan), h() * 2.5);
  EXPECT_EQ(m(Shape::constant, {-4}, k_inf), h() * -4.0);
  const std::vector<double> inputs = {3, 4};
  // 2 * 3 - 1 * 4 + 0.5
  EXPECT_EQ(mu(make(Shape::linear, {2, -1, 0.5}, h()), 0.0, inputs), h() * 2.5);
  EXPECT_EQ(mu(make(Shape::linear, {2, -1, 0.5}, h()), k_nan, inputs), h() * 2.5);
  EXPECT_EQ(mu(make(Shape::linear, {7}, h()), 0.0), h() * 7.0);  // no inputs: the constant
}

INSTANTIATE_TEST_SUITE_P(Heights, SpecialPoints, ::testing::Values(1.0, 0.5),
                         [](const auto& param_info) {
                           return param_info.index == 0 ? "h1" : "h_half";
                         });

// ------------------------------------------------------- check_params

std::string check(Shape s, std::vector<double> p, std::size_t inputs = 0) {
  return fuzzy::check_params(s, p, inputs).value_or("ok");
}

TEST(CheckParams, MessagesNameTheRuleAndTheValues) {
  EXPECT_EQ(check(Shape::triangle, {5, 2, 7}), "triangle needs a <= b <= c, got [5, 2, 7]");
  EXPECT_EQ(check(Shape::triangle, {1, 2}), "triangle needs 3 parameters (a b c), got 2");
  EXPECT_EQ(check(Shape::triangle, {0, 2.5, 1e300, 4}),
            "triangle needs 3 parameters (a b c), got 4");
  EXPECT_EQ(check(Shape::trapezoid, {0, 3, 2, 4}),
            "trapezoid needs a <= b <= c <= d, got [0, 3, 2, 4]");
  EXPECT_EQ(check(Shape::rectangle, {3, 1}), "rectangle needs start <= end, got [3, 1]");
  EXPECT_EQ(check(Shape::ramp, {1}), "ramp needs 2 parameters (start end), got 1");
  EXPECT_EQ(check(Shape::spike, {0, 0}), "spike needs width > 0, got [0, 0]");
  EXPECT_EQ(check(Shape::cosine, {0, -1.5}), "cosine needs width > 0, got [0, -1.5]");
  EXPECT_EQ(check(Shape::gaussian, {0, 0}), "gaussian needs sd > 0, got [0, 0]");
  EXPECT_EQ(check(Shape::gaussian_product, {0, 1, 2, 0}),
            "gaussian-product needs sd_a > 0 and sd_b > 0, got [0, 1, 2, 0]");
  EXPECT_EQ(check(Shape::gaussian_product, {0, 1}),
            "gaussian-product needs 4 parameters (mean_a sd_a mean_b sd_b), got 2");
  EXPECT_EQ(check(Shape::bell, {0, 0, 2}), "bell needs width > 0, got [0, 0, 2]");
  EXPECT_EQ(check(Shape::sigmoid, {}), "sigmoid needs 2 parameters (inflection slope), got 0");
  EXPECT_EQ(check(Shape::sigmoid_difference, {1, 2, 3}),
            "sigmoid-difference needs 4 parameters (left rising falling right), got 3");
  EXPECT_EQ(check(Shape::s_shape, {2, 2}), "s-shape needs start < end, got [2, 2]");
  EXPECT_EQ(check(Shape::z_shape, {3, 1}), "z-shape needs start < end, got [3, 1]");
  EXPECT_EQ(
      check(Shape::pi_shape, {0, 2, 1, 3}),
      "pi-shape needs bottom_left <= top_left <= top_right <= bottom_right, got [0, 2, 1, 3]");
  EXPECT_EQ(check(Shape::concave, {1, 1}), "concave needs inflection != end, got [1, 1]");
  EXPECT_EQ(check(Shape::binary, {0.5, 0.5}), "binary needs direction != start, got [0.5, 0.5]");
  EXPECT_EQ(check(Shape::discrete, {0, 0, 1}),
            "discrete needs x y pairs (x1 y1 x2 y2 ...), an even number of at least 2 "
            "parameters, got 3");
  EXPECT_EQ(check(Shape::discrete, {}),
            "discrete needs x y pairs (x1 y1 x2 y2 ...), an even number of at least 2 "
            "parameters, got 0");
  EXPECT_EQ(check(Shape::discrete, {0, 0, 2, 1, 1, 0}),
            "discrete needs x ascending (x1 <= x2 <= ...), got x3 = 1 after x2 = 2");
  EXPECT_EQ(check(Shape::discrete, {0, 0.5, 1, 1.5}), "discrete needs 0 <= y <= 1, got y2 = 1.5");
  EXPECT_EQ(check(Shape::discrete, {0, -0.25}), "discrete needs 0 <= y <= 1, got y1 = -0.25");
  EXPECT_EQ(check(Shape::constant, {}), "constant needs 1 parameter (value), got 0");
  EXPECT_EQ(check(Shape::linear, {1, 2}, 2),
            "linear needs 3 parameters (one coefficient per input, then the constant), got 2");
  EXPECT_EQ(check(Shape::linear, {1, 2}, 0),
            "linear needs 1 parameter (one coefficient per input, then the constant), got 2");
}

TEST(CheckParams, ParametersMustBeFinite) {
  EXPECT_EQ(check(Shape::triangle, {0, k_inf, 1}),
            "triangle needs finite parameters, got [0, inf, 1]");
  EXPECT_EQ(check(Shape::gaussian, {k_nan, 1}), "gaussian needs finite parameters, got [nan, 1]");
  EXPECT_EQ(check(Shape::ramp, {-k_inf, 1}), "ramp needs finite parameters, got [-inf, 1]");
  EXPECT_EQ(check(Shape::discrete, {0, 0, 1, k_nan}),
            "discrete needs finite parameters, got nan at position 4");
  EXPECT_EQ(check(Shape::linear, {1, k_inf}, 1),
            "linear needs finite parameters, got inf at position 2");
}

TEST(CheckParams, AcceptsDegenerateButMeaningfulShapes) {
  EXPECT_EQ(check(Shape::triangle, {1, 1, 1}), "ok");
  EXPECT_EQ(check(Shape::triangle, {0, 0, 1}), "ok");
  EXPECT_EQ(check(Shape::trapezoid, {0, 0, 1, 1}), "ok");
  EXPECT_EQ(check(Shape::rectangle, {2, 2}), "ok");
  EXPECT_EQ(check(Shape::ramp, {2, 2}), "ok");
  EXPECT_EQ(check(Shape::ramp, {5, 1}), "ok");
  EXPECT_EQ(check(Shape::sigmoid, {0, 0}), "ok");
  EXPECT_EQ(check(Shape::bell, {0, 1, -2}), "ok");
  EXPECT_EQ(check(Shape::pi_shape, {0, 0, 1, 1}), "ok");
  EXPECT_EQ(check(Shape::concave, {3, 1}), "ok");
  EXPECT_EQ(check(Shape::binary, {2, -1}), "ok");
  EXPECT_EQ(check(Shape::discrete, {0.5, 1}), "ok");
  EXPECT_EQ(check(Shape::discrete, {0, 0, 1, 0, 1, 1}), "ok");  // a jump at 1
  EXPECT_EQ(check(Shape::constant, {-3}), "ok");
  EXPECT_EQ(check(Shape::linear, {4}), "ok");
}

TEST(CheckParams, CompileAndMembershipThrowErrorsNamingTheTerm) {
  std::vector<double> pool;
  try {
    fuzzy::detail::compile_term(Term{"cold", Shape::triangle, {5, 2, 7}, 1.0}, pool);
    FAIL() << "no exception";
  } catch (const fuzzy::Error& e) {
    EXPECT_EQ(std::string(e.what()), "term 'cold': triangle needs a <= b <= c, got [5, 2, 7]");
  }
  EXPECT_TRUE(pool.empty());
  EXPECT_THROW(mu(Term{"x", Shape::gaussian, {0}, 1.0}, 0.0), fuzzy::Error);
  // A linear term needs one input value per coefficient but the last.
  const std::vector<double> one = {1.0};
  EXPECT_THROW(mu(Term{"z", Shape::linear, {1, 2, 3}, 1.0}, 0.0, one), fuzzy::Error);
}

// ------------------------------------------------------- names and kinds

TEST(ShapeNames, RoundTripAndKinds) {
  const std::vector<std::string> names = {
      "triangle", "trapezoid", "rectangle",          "ramp",
      "spike",    "cosine",    "gaussian",           "gaussian-product",
      "bell",     "sigmoid",   "sigmoid-difference", "sigmoid-product",
      "s-shape",  "z-shape",   "pi-shape",           "concave",
      "binary",   "discrete",  "constant",           "linear",
      "function"};
  ASSERT_EQ(fuzzy::all_shapes().size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Shape s = fuzzy::all_shapes()[i];
    EXPECT_EQ(static_cast<std::size_t>(s), i);
    EXPECT_EQ(fuzzy::to_string(s), names[i]);
    EXPECT_EQ(fuzzy::shape_from_string(names[i]), s);
  }
  EXPECT_EQ(fuzzy::shape_from_string("Triangle"), std::nullopt);
  EXPECT_EQ(fuzzy::shape_from_string("gaussian_product"), std::nullopt);
  EXPECT_EQ(fuzzy::shape_from_string("Function"), std::nullopt);

  auto set_of = [](bool (*pred)(Shape) noexcept) {
    std::vector<Shape> out;
    for (Shape s : fuzzy::all_shapes()) {
      if (pred(s)) out.push_back(s);
    }
    return out;
  };
  EXPECT_EQ(set_of(fuzzy::is_piecewise_linear),
            (std::vector<Shape>{Shape::triangle, Shape::trapezoid, Shape::rectangle, Shape::ramp,
                                Shape::binary, Shape::discrete, Shape::constant}));
  EXPECT_EQ(set_of(fuzzy::is_monotonic),
            (std::vector<Shape>{Shape::ramp, Shape::sigmoid, Shape::s_shape, Shape::z_shape,
                                Shape::concave}));
  EXPECT_EQ(set_of(fuzzy::is_takagi_sugeno),
            (std::vector<Shape>{Shape::constant, Shape::linear, Shape::function}));
}

// ------------------------------------------------------- polyline by hand

Polyline poly(Shape s, std::vector<double> p, double h, double min, double max) {
  std::vector<double> pool;
  const auto c = fuzzy::detail::compile_term(make(s, std::move(p), h), pool);
  Polyline out;
  fuzzy::detail::polyline(c, min, max, pool.data(), out);
  return out;
}

TEST(Polyline, VerticesByHand) {
  EXPECT_EQ(poly(Shape::rectangle, {2, 5}, 0.5, 0, 10),
            (Polyline{{0, 0}, {2, 0}, {2, 0.5}, {5, 0.5}, {5, 0}, {10, 0}}));
  EXPECT_EQ(poly(Shape::rectangle, {2, 5}, 0.5, 3, 4), (Polyline{{3, 0.5}, {4, 0.5}}));
  EXPECT_EQ(poly(Shape::rectangle, {2, 5}, 0.5, 0, 3),
            (Polyline{{0, 0}, {2, 0}, {2, 0.5}, {3, 0.5}}));
  EXPECT_EQ(poly(Shape::rectangle, {0, 5}, 1, 0, 10),  // jump at min kept, zero width
            (Polyline{{0, 0}, {0, 1}, {5, 1}, {5, 0}, {10, 0}}));
  EXPECT_EQ(poly(Shape::triangle, {0, 5, 10}, 1, 2.5, 20),
            (Polyline{{2.5, 0.5}, {5, 1}, {10, 0}, {20, 0}}));
  EXPECT_EQ(poly(Shape::triangle, {20, 25, 30}, 1, 0, 10), (Polyline{{0, 0}, {10, 0}}));
  EXPECT_EQ(poly(Shape::trapezoid, {0, 2, 4, 8}, 1, -2, 6),
            (Polyline{{-2, 0}, {0, 0}, {2, 1}, {4, 1}, {6, 0.5}}));
  EXPECT_EQ(poly(Shape::ramp, {5, 1}, 1, 0, 10), (Polyline{{0, 1}, {1, 1}, {5, 0}, {10, 0}}));
  EXPECT_EQ(poly(Shape::ramp, {1, 5}, 0.5, 3, 10), (Polyline{{3, 0.25}, {5, 0.5}, {10, 0.5}}));
  EXPECT_EQ(poly(Shape::ramp, {2, 2}, 1, 0, 4), (Polyline{{0, 0}, {4, 0}}));
  EXPECT_EQ(poly(Shape::binary, {2, 5}, 1, 0, 4), (Polyline{{0, 0}, {2, 0}, {2, 1}, {4, 1}}));
  EXPECT_EQ(poly(Shape::binary, {2, -5}, 1, 0, 4), (Polyline{{0, 1}, {2, 1}, {2, 0}, {4, 0}}));
  EXPECT_EQ(poly(Shape::discrete, {0, 0, 1, 1, 3, 0.5}, 1, 0.5, 2),
            (Polyline{{0.5, 0.5}, {1, 1}, {2, 0.75}}));
  EXPECT_EQ(poly(Shape::discrete, {0, 0, 1, 1, 3, 0.5}, 1, -1, 5),
            (Polyline{{-1, 0}, {0, 0}, {1, 1}, {3, 0.5}, {5, 0.5}}));
  EXPECT_EQ(poly(Shape::discrete, {4, 0.5}, 1, 0, 1), (Polyline{{0, 0.5}, {1, 0.5}}));
  EXPECT_EQ(poly(Shape::constant, {0.4}, 0.5, -1, 1), (Polyline{{-1, 0.2}, {1, 0.2}}));
  EXPECT_TRUE(poly(Shape::gaussian, {0, 1}, 1, -1, 1).empty());  // not piecewise linear
}

// ------------------------------------------------------- tsukamoto by hand

double tsukamoto(Shape s, std::vector<double> p, double h, double w, double min, double max) {
  std::vector<double> pool;
  const auto c = fuzzy::detail::compile_term(make(s, std::move(p), h), pool);
  return fuzzy::detail::tsukamoto(c, w, min, max, pool.data());
}

TEST(Tsukamoto, ValuesByHand) {
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::ramp, {0, 10}, 1, 0.3, 0, 10), 3.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::ramp, {0, 10}, 0.5, 0.25, 0, 10), 5.0);  // w relative to h
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::ramp, {10, 0}, 1, 0.3, 0, 10), 7.0);
  EXPECT_EQ(tsukamoto(Shape::ramp, {2, 8}, 1, 0.0, 0, 10), 2.0);
  EXPECT_EQ(tsukamoto(Shape::ramp, {2, 8}, 1, 1.0, 0, 10), 8.0);
  EXPECT_EQ(tsukamoto(Shape::ramp, {2, 8}, 1, 1.0, 0, 5), 5.0);  // clamped to the range
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::sigmoid, {5, 2}, 1, 0.5, 0, 10), 5.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::sigmoid, {5, 2}, 1, 0.75, 0, 10), 5.0 + std::log(3.0) / 2);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::sigmoid, {5, -2}, 1, 0.75, 0, 10), 5.0 - std::log(3.0) / 2);
  EXPECT_EQ(tsukamoto(Shape::sigmoid, {5, 2}, 1, 0.0, 0, 10), 0.0);
  EXPECT_EQ(tsukamoto(Shape::sigmoid, {5, 2}, 1, 1.0, 0, 10), 10.0);
  EXPECT_EQ(tsukamoto(Shape::sigmoid, {5, -2}, 1, 1.0, 0, 10), 0.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::s_shape, {0, 4}, 1, 0.125, -5, 5), 1.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::s_shape, {0, 4}, 1, 0.5, -5, 5), 2.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::s_shape, {0, 4}, 1, 0.875, -5, 5), 3.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::z_shape, {0, 4}, 1, 0.875, -5, 5), 1.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::z_shape, {0, 4}, 1, 0.125, -5, 5), 3.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::z_shape, {0, 4}, 0.5, 0.25, -5, 5), 2.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::concave, {1, 3}, 1, 0.5, -10, 10), 1.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::concave, {1, 3}, 1, 1.0 / 3.0, -10, 10), -1.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::concave, {3, 1}, 1, 0.5, -10, 10), 3.0);
  EXPECT_DOUBLE_EQ(tsukamoto(Shape::concave, {3, 1}, 1, 1.0 / 3.0, -10, 10), 5.0);
  EXPECT_EQ(tsukamoto(Shape::concave, {1, 3}, 1, 0.0, -10, 10), -10.0);
  EXPECT_EQ(tsukamoto(Shape::concave, {3, 1}, 1, 0.0, -10, 10), 10.0);
  EXPECT_EQ(tsukamoto(Shape::concave, {1, 3}, 1, 1.5, -10, 10), 3.0);  // w > height: as w = h
  EXPECT_TRUE(std::isnan(tsukamoto(Shape::ramp, {0, 10}, 1, k_nan, 0, 10)));
  EXPECT_TRUE(std::isnan(tsukamoto(Shape::triangle, {0, 5, 10}, 1, 0.5, 0, 10)));  // not monotonic
}

}  // namespace
