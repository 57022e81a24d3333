// Issue #12, items 1-3: what the integral defuzzifiers guarantee, on sets that
// are not piecewise linear and on wide ranges, and the two fuzzylite semantics
// (ties under highest/lowest, consequents of degree <= 0).
//
// Golden values come from closed forms worked out in the comments, from
// tests/golden/reference.py (exact rational integration) or from fuzzylite 6.0
// itself (its `fuzzylite` CLI on the same engine written as FLL), never from
// the engine.
//
// The property tests draw random rulebases (one input, one rule per output
// term, every shape that an integral output can hold) with a fixed seed that
// FUZZYNAV_SEED changes. Their reference membership of the aggregated set
// evaluates each term with fuzzy::membership (the shapes have their own tests)
// and folds the degrees, the implication and the aggregation itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/json.hpp>

#include "common/seed.hpp"

namespace {

using fuzzy::Compatibility;
using fuzzy::Defuzzifier;
using fuzzy::Shape;
using fuzzy::SNorm;
using fuzzy::TNorm;

constexpr double k_band = 1e-9;  // docs/engine.md: the maximum methods' tolerance
const double k_nan = std::numeric_limits<double>::quiet_NaN();

unsigned seed() { return static_cast<unsigned>(fuzzynav_test::seed(20261214u)); }

// One input x in [0, 1] with a term `all` (1 everywhere), an output y.
fuzzy::EngineSpec one_output(double lo, double hi, Defuzzifier d, SNorm aggregation,
                             TNorm implication, std::vector<fuzzy::Term> terms,
                             std::vector<std::string> rules) {
  fuzzy::EngineSpec s;
  s.name = "t";
  fuzzy::InputVariable in;
  in.name = "x";
  in.min = 0;
  in.max = 1;
  in.terms = {fuzzy::Term{"all", Shape::rectangle, {0, 1}, 1.0},
              fuzzy::Term{"half", Shape::rectangle, {0, 1}, 0.5}};
  s.inputs = {in};
  fuzzy::OutputVariable out;
  out.name = "y";
  out.min = lo;
  out.max = hi;
  out.defuzzifier = d;
  out.aggregation = aggregation;
  out.terms = std::move(terms);
  s.outputs = {out};
  fuzzy::RuleBlock b;
  b.name = "b";
  b.implication = implication;
  b.rules = std::move(rules);
  s.rule_blocks = {b};
  return s;
}

double eval1(const fuzzy::EngineSpec& s, double x = 0.5) {
  return fuzzy::Engine(s).evaluate(std::vector<double>{x})[0];
}

// ---------------------------------------------------------------------------
// Item 1: the maximum methods on sets that are not piecewise linear.

struct MaxCase {
  Defuzzifier defuzzifier;
  TNorm implication;
};

std::string max_case_name(const ::testing::TestParamInfo<MaxCase>& info) {
  std::string n = std::string(fuzzy::to_string(info.param.defuzzifier)) + "_" +
                  std::string(fuzzy::to_string(info.param.implication));
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

class MaximumOfSmoothSet : public ::testing::TestWithParam<MaxCase> {};

// The issue's case: one gaussian (3.3333, 1) on [0, 10], activated to 1. Its
// peak lies between two of the 2001 scanned points (spacing 0.005); the old
// code returned MOM -0.0025, SOM 0, LOM -0.005. The band mu >= 1 - 1e-9 is
// |x - 3.3333| <= sqrt(-2 ln(1 - 1e-9)) (about 4.4721e-5).
TEST_P(MaximumOfSmoothSet, GaussianPeakBetweenSamples) {
  const MaxCase c = GetParam();
  const double centre = 3.3333, half = std::sqrt(-2.0 * std::log1p(-k_band));
  const auto s = one_output(0, 10, c.defuzzifier, SNorm::maximum, c.implication,
                            {fuzzy::Term{"g", Shape::gaussian, {centre, 1.0}, 1.0}},
                            {"if x is all then y is g"});
  const double want = c.defuzzifier == Defuzzifier::smallest_of_maximum  ? centre - half
                      : c.defuzzifier == Defuzzifier::largest_of_maximum ? centre + half
                                                                         : centre;
  EXPECT_NEAR(eval1(s), want, 1e-10);
}

// A Larsen cusp: the triangle (2, 3.3333, 7) scaled by 1 (the gaussian at 8,
// height 0.4, only sends the set to the quadrature path). The band
// mu >= 1 - 1e-9 is [3.3333 - 1e-9 (3.3333 - 2), 3.3333 + 1e-9 (7 - 3.3333)].
TEST_P(MaximumOfSmoothSet, CuspOfAScaledTriangle) {
  const MaxCase c = GetParam();
  const double apex = 3.3333;
  const auto s = one_output(0, 10, c.defuzzifier, SNorm::maximum, c.implication,
                            {fuzzy::Term{"t", Shape::triangle, {2, apex, 7}, 1.0},
                             fuzzy::Term{"g", Shape::gaussian, {8, 0.5}, 0.4}},
                            {"if x is all then y is t", "if x is all then y is g"});
  const double lo = apex - k_band * (apex - 2), hi = apex + k_band * (7 - apex);
  const double want = c.defuzzifier == Defuzzifier::smallest_of_maximum  ? lo
                      : c.defuzzifier == Defuzzifier::largest_of_maximum ? hi
                                                                         : 0.5 * (lo + hi);
  EXPECT_NEAR(eval1(s), want, 1e-12);
}

// A maximum just before a jump: discrete points (0, 0) (6.6667, 1) (6.6667, 0)
// rise linearly to 1 at 6.6667 and drop to 0 right after it. The band
// mu >= 1 - 1e-9 is [6.6667 (1 - 1e-9), 6.6667].
TEST_P(MaximumOfSmoothSet, MaximumJustBeforeAJump) {
  const MaxCase c = GetParam();
  const double top = 6.6667;
  const auto s = one_output(0, 10, c.defuzzifier, SNorm::maximum, c.implication,
                            {fuzzy::Term{"d", Shape::discrete, {0, 0, top, 1, top, 0, 10, 0}, 1.0},
                             fuzzy::Term{"g", Shape::gaussian, {2, 0.5}, 0.4}},
                            {"if x is all then y is d", "if x is all then y is g"});
  const double lo = top * (1 - k_band), hi = top;
  const double want = c.defuzzifier == Defuzzifier::smallest_of_maximum  ? lo
                      : c.defuzzifier == Defuzzifier::largest_of_maximum ? hi
                                                                         : 0.5 * (lo + hi);
  EXPECT_NEAR(eval1(s), want, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Issue12, MaximumOfSmoothSet,
    ::testing::Values(MaxCase{Defuzzifier::mean_of_maximum, TNorm::minimum},
                      MaxCase{Defuzzifier::mean_of_maximum, TNorm::algebraic_product},
                      MaxCase{Defuzzifier::smallest_of_maximum, TNorm::minimum},
                      MaxCase{Defuzzifier::smallest_of_maximum, TNorm::algebraic_product},
                      MaxCase{Defuzzifier::largest_of_maximum, TNorm::minimum},
                      MaxCase{Defuzzifier::largest_of_maximum, TNorm::algebraic_product}),
    max_case_name);

// ---------------------------------------------------------------------------
// Item 2: wide output ranges.

struct WideRange {
  double lo, hi;
};

// "lo_m1e100_hi_30": the range in the test's name ('m' for a minus sign, 'p' for a point).
std::string wide_range_name(const ::testing::TestParamInfo<WideRange>& info) {
  const auto part = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    std::string out;
    for (const char* q = buf; *q != '\0'; ++q) {
      if (*q == '+') continue;
      out += *q == '.' ? 'p' : *q == '-' ? 'm' : *q;
    }
    return out;
  };
  return "lo_" + part(info.param.lo) + "_hi_" + part(info.param.hi);
}

class WideOutputRange : public ::testing::TestWithParam<WideRange> {};

// rules/tipper.json with the tip range widened: the set stays inside [0, 30],
// so the exact centroid and bisector do not change. Golden values from
// tests/golden/reference.py (exact rational arithmetic, any range):
//   service,food -> centroid, bisector
//   3,8 -> 13.985507246376811, 12.375     0,0 -> 5, 5
//   10,10 -> 20.714285714285715, 22.5     7.5,2 -> 16.428571428571427, 22.5
// Old code, [-1e100, 30]: 3.9e84; [-1e15, 1e15]: 14.125; [-1e20, 1e20]: 0.
TEST_P(WideOutputRange, TipperExactCentroidAndBisector) {
  const WideRange r = GetParam();
  fuzzy::EngineSpec spec = fuzzy::load_json(FUZZYNAV_RULES_DIR "/tipper.json");
  spec.outputs[0].min = r.lo;
  spec.outputs[0].max = r.hi;
  struct Point {
    double service, food, centroid, bisector;
  };
  const Point points[] = {{3, 8, 13.985507246376811, 12.375},
                          {0, 0, 5, 5},
                          {10, 10, 20.714285714285715, 22.5},
                          {7.5, 2, 16.428571428571427, 22.5}};
  for (Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector}) {
    spec.outputs[0].defuzzifier = d;
    const fuzzy::Engine engine(spec);
    for (const Point& p : points) {
      const double got = engine.evaluate(std::vector<double>{p.service, p.food})[0];
      EXPECT_NEAR(got, d == Defuzzifier::centroid ? p.centroid : p.bisector, 1e-12)
          << fuzzy::to_string(d) << " at " << p.service << ", " << p.food;
    }
  }
}

// The same triangles moved to [1e6, 1e6 + 30]: 1e6 + the values above.
TEST_P(WideOutputRange, ShiftedTipperExactCentroid) {
  const WideRange r = GetParam();
  if (!(r.hi > 1e6 + 30 && r.lo < 1e6)) GTEST_SUCCEED() << "range does not hold the set";
  fuzzy::EngineSpec spec = fuzzy::load_json(FUZZYNAV_RULES_DIR "/tipper.json");
  spec.outputs[0].min = std::min(r.lo, 1e6);
  spec.outputs[0].max = std::max(r.hi, 1e6 + 30);
  for (fuzzy::Term& t : spec.outputs[0].terms) {
    for (double& p : t.params) p += 1e6;
  }
  const double got = fuzzy::Engine(spec).evaluate(std::vector<double>{3, 8})[0];
  EXPECT_NEAR(got - 1e6, 13.985507246376811, 1e-9);
}

// A gaussian (15, 2) clipped at 0.5, alone: symmetric about 15, so centroid,
// bisector and mean of maximum are 15; the band mu >= 0.5 - 1e-9 ends at
// 15 -+ 2 sqrt(-2 ln(0.5 - 1e-9)).
TEST_P(WideOutputRange, QuadratureAndMaximumOfAGaussian) {
  const WideRange r = GetParam();
  const double lo = std::min(r.lo, -100.0), hi = std::max(r.hi, 100.0);
  const double half = 2.0 * std::sqrt(-2.0 * std::log(0.5 - k_band));
  const struct {
    Defuzzifier d;
    double want, tolerance;
  } cases[] = {{Defuzzifier::centroid, 15.0, 1e-9},
               {Defuzzifier::bisector, 15.0, 1e-9},
               {Defuzzifier::mean_of_maximum, 15.0, 1e-9},
               {Defuzzifier::smallest_of_maximum, 15.0 - half, 1e-9},
               {Defuzzifier::largest_of_maximum, 15.0 + half, 1e-9}};
  for (const auto& c : cases) {
    const auto s =
        one_output(lo, hi, c.d, SNorm::maximum, TNorm::minimum,
                   {fuzzy::Term{"g", Shape::gaussian, {15, 2}, 1.0}}, {"if x is half then y is g"});
    EXPECT_NEAR(eval1(s), c.want, c.tolerance) << fuzzy::to_string(c.d);
  }
}

INSTANTIATE_TEST_SUITE_P(Issue12, WideOutputRange,
                         ::testing::Values(WideRange{0, 30}, WideRange{-1e100, 30},
                                           WideRange{-1e15, 1e15}, WideRange{-1e20, 1e20},
                                           WideRange{-1e100, 1e100}, WideRange{0, 1e100}),
                         wide_range_name);

// ---------------------------------------------------------------------------
// Item 3: fuzzylite's semantics under compatibility: fuzzylite, fuzzynav's
// otherwise. The numbers for fuzzylite are its CLI's on the same engine as FLL
// (`fuzzylite -i ties.fll -of fld -d ties.fld -decimals 17`).

// Four rules with the same antecedent (strength mu_A(x), all tied), constants
// 5, 15, 25, 28, weighted average, `highest 2` or `lowest 2`. fuzzynav keeps
// the earlier rules (5 and 15: 10); fuzzylite's std::priority_queue pops rules
// 1 and 3 (5 and 25: 15; fuzzylite prints 15 at x = 0.3, 0.5, 0.8, for highest
// and for lowest).
fuzzy::EngineSpec ties(Compatibility c, fuzzy::Activation::Kind kind) {
  fuzzy::EngineSpec s;
  s.name = "ties";
  s.compatibility = c;
  fuzzy::InputVariable in;
  in.name = "x";
  in.terms = {fuzzy::Term{"A", Shape::triangle, {0, 0.5, 1}, 1.0}};
  s.inputs = {in};
  fuzzy::OutputVariable out;
  out.name = "y";
  out.min = 0;
  out.max = 30;
  out.defuzzifier = Defuzzifier::weighted_average;
  out.aggregation.reset();
  out.terms = {
      fuzzy::Term{"L", Shape::constant, {5}, 1.0}, fuzzy::Term{"M", Shape::constant, {15}, 1.0},
      fuzzy::Term{"H", Shape::constant, {25}, 1.0}, fuzzy::Term{"T", Shape::constant, {28}, 1.0}};
  s.outputs = {out};
  fuzzy::RuleBlock b;
  b.name = "main";
  b.activation.kind = kind;
  b.activation.count = 2;
  b.rules = {"if x is A then y is L", "if x is A then y is M", "if x is A then y is H",
             "if x is A then y is T"};
  s.rule_blocks = {b};
  return s;
}

TEST(FuzzyliteSemantics, TiesUnderHighestAndLowest) {
  for (auto kind : {fuzzy::Activation::Kind::highest, fuzzy::Activation::Kind::lowest}) {
    for (double x : {0.3, 0.5, 0.8}) {
      EXPECT_NEAR(eval1(ties(Compatibility::exact, kind), x), 10.0, 1e-12) << x;
      EXPECT_NEAR(eval1(ties(Compatibility::fuzzylite, kind), x), 15.0, 1e-12) << x;
    }
  }
}

// Without ties both conventions pick the same rules: strengths 0.8, 0.6, 0.4
// (terms with heights) and `highest 2` keeps 5 and 15 (weights 0.8, 0.6):
// (0.8 5 + 0.6 15) / 1.4 = 13 / 1.4; `lowest 2` keeps 15 and 25:
// (0.6 15 + 0.4 25) / 1.0 = 19.
TEST(FuzzyliteSemantics, DistinctStrengthsAgree) {
  for (Compatibility c : {Compatibility::exact, Compatibility::fuzzylite}) {
    for (auto kind : {fuzzy::Activation::Kind::highest, fuzzy::Activation::Kind::lowest}) {
      fuzzy::EngineSpec s = ties(c, kind);
      s.inputs[0].terms = {fuzzy::Term{"A", Shape::rectangle, {0, 1}, 0.8},
                           fuzzy::Term{"B", Shape::rectangle, {0, 1}, 0.6},
                           fuzzy::Term{"C", Shape::rectangle, {0, 1}, 0.4}};
      s.rule_blocks[0].rules = {"if x is A then y is L", "if x is B then y is M",
                                "if x is C then y is H"};
      const double want = kind == fuzzy::Activation::Kind::highest ? 13.0 / 1.4 : 19.0;
      EXPECT_NEAR(eval1(s), want, 1e-12);
    }
  }
}

// `or: unbounded-sum`: x is A or x is A = 2 mu_A(x); `extremely` of 2 is
// 1 - 2 (1 - 2)^2 = -1. At x = 0.5: mu_A = 1, mu_B = (1 - 0.5) / 0.8 = 0.625.
// fuzzynav drops the consequent of degree -1: y = 5. fuzzylite adds it:
// (-1 25 + 0.625 5) / (-1 + 0.625) = -21.875 / -0.375 = 58.333...
// At x = 0.3 the degree is 1 - 2 (1 - 1.2)^2 = 0.92 > 0 and both agree:
// (0.92 25 + 0.875 5) / 1.795 = 27.375 / 1.795.
fuzzy::EngineSpec negative_degree(Compatibility c, Defuzzifier d) {
  fuzzy::EngineSpec s;
  s.name = "neg";
  s.compatibility = c;
  fuzzy::InputVariable in;
  in.name = "x";
  in.terms = {fuzzy::Term{"A", Shape::triangle, {0, 0.5, 1}, 1.0},
              fuzzy::Term{"B", Shape::triangle, {0, 0.2, 1}, 1.0}};
  s.inputs = {in};
  fuzzy::OutputVariable out;
  out.name = "y";
  out.min = 0;
  out.max = 30;
  out.defuzzifier = d;
  if (d == Defuzzifier::weighted_average) {
    out.aggregation.reset();
    out.terms = {fuzzy::Term{"L", Shape::constant, {5}, 1.0},
                 fuzzy::Term{"H", Shape::constant, {25}, 1.0}};
  } else {
    out.aggregation = SNorm::maximum;
    out.terms = {fuzzy::Term{"L", Shape::triangle, {0, 5, 10}, 1.0},
                 fuzzy::Term{"H", Shape::triangle, {20, 25, 30}, 1.0}};
  }
  s.outputs = {out};
  fuzzy::RuleBlock b;
  b.name = "main";
  b.disjunction = SNorm::unbounded_sum;
  b.rules = {"if x is A or x is A then y is extremely H", "if x is B then y is L"};
  s.rule_blocks = {b};
  return s;
}

TEST(FuzzyliteSemantics, ConsequentOfDegreeBelowZero) {
  const auto wa = Defuzzifier::weighted_average;
  EXPECT_NEAR(eval1(negative_degree(Compatibility::exact, wa), 0.5), 5.0, 1e-12);
  EXPECT_NEAR(eval1(negative_degree(Compatibility::fuzzylite, wa), 0.5), 21.875 / 0.375, 1e-12);
  for (Compatibility c : {Compatibility::exact, Compatibility::fuzzylite}) {
    EXPECT_NEAR(eval1(negative_degree(c, wa), 0.3), 27.375 / 1.795, 1e-12);
  }
  // Under maximum a degree <= 0 adds nothing to the set (max(mu, I(-1, mu)) =
  // mu), in fuzzylite as in fuzzynav: only L clipped at 0.625, whose centroid
  // is 5 by symmetry.
  for (Compatibility c : {Compatibility::exact, Compatibility::fuzzylite}) {
    EXPECT_NEAR(eval1(negative_degree(c, Defuzzifier::centroid), 0.5), 5.0, 1e-12);
  }
}

// Under a sum a degree < 0 lowers the set (fuzzylite's Aggregated::membership
// adds I(-1, mu) = -1 for minimum): the centroid and bisector must still be in
// the range or the default, sampled (resolution) or integrated.
TEST(FuzzyliteSemantics, DegreeBelowZeroUnderASumStaysInTheRange) {
  for (Defuzzifier d :
       {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum}) {
    for (SNorm agg : {SNorm::unbounded_sum, SNorm::bounded_sum, SNorm::algebraic_sum}) {
      for (int resolution : {0, 200}) {
        fuzzy::EngineSpec s = negative_degree(Compatibility::fuzzylite, d);
        s.outputs[0].aggregation = agg;
        s.outputs[0].terms[1] = fuzzy::Term{"H", Shape::gaussian, {25, 3}, 1.0};
        if (resolution > 0) s.outputs[0].resolution = resolution;
        const fuzzy::Engine engine(s);
        for (int i = 0; i <= 100; ++i) {
          const double y = engine.evaluate(std::vector<double>{i / 100.0})[0];
          EXPECT_TRUE(std::isnan(y) || (y >= 0 && y <= 30)) << y << " at x = " << i / 100.0;
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Properties on random rulebases of every shape an integral output can hold.

const Shape k_integral_shapes[] = {Shape::triangle,
                                   Shape::trapezoid,
                                   Shape::rectangle,
                                   Shape::ramp,
                                   Shape::spike,
                                   Shape::cosine,
                                   Shape::gaussian,
                                   Shape::gaussian_product,
                                   Shape::bell,
                                   Shape::sigmoid,
                                   Shape::sigmoid_difference,
                                   Shape::sigmoid_product,
                                   Shape::s_shape,
                                   Shape::z_shape,
                                   Shape::pi_shape,
                                   Shape::concave,
                                   Shape::binary,
                                   Shape::discrete,
                                   Shape::constant};

fuzzy::Term random_term(std::mt19937& rng, Shape shape, const std::string& name, double lo,
                        double hi) {
  const double w = hi - lo;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto at = [&] { return lo + w * (1.2 * u(rng) - 0.1); };  // a little beyond the range
  const auto width = [&] { return w * (0.005 + 0.5 * u(rng)); };
  const auto sorted = [&](int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(at());
    std::sort(v.begin(), v.end());
    return v;
  };
  fuzzy::Term t;
  t.name = name;
  t.shape = shape;
  t.height = u(rng) < 0.3 ? 0.3 + 0.7 * u(rng) : 1.0;
  const double slope = (u(rng) < 0.5 ? -1 : 1) * (0.5 + 60.0 * u(rng)) / w;
  switch (shape) {
    case Shape::triangle:
    case Shape::trapezoid:
    case Shape::pi_shape:
      t.params = sorted(shape == Shape::triangle ? 3 : 4);
      break;
    case Shape::rectangle:
      t.params = sorted(2);
      break;
    case Shape::ramp:
    case Shape::concave:
    case Shape::binary: {
      const double a = at();
      double b = at();
      if (b == a) b = a + width();
      t.params = {a, b};
      break;
    }
    case Shape::s_shape:
    case Shape::z_shape: {
      const double a = at();
      t.params = {a, a + width()};
      break;
    }
    case Shape::spike:
    case Shape::cosine:
    case Shape::gaussian:
      t.params = {at(), width()};
      break;
    case Shape::gaussian_product: {
      const std::vector<double> m = sorted(2);
      t.params = {m[0], width(), m[1], width()};
      break;
    }
    case Shape::bell:
      t.params = {at(), width(), 0.5 + 4 * u(rng)};
      break;
    case Shape::sigmoid:
      t.params = {at(), slope};
      break;
    case Shape::sigmoid_difference:
    case Shape::sigmoid_product: {
      const std::vector<double> m = sorted(2);
      t.params = {m[0], std::abs(slope), -std::abs(slope) * (0.5 + u(rng)), m[1]};
      break;
    }
    case Shape::discrete:
      for (double x : sorted(4)) {
        t.params.push_back(x);
        t.params.push_back(u(rng));
      }
      break;
    default:  // constant
      t.params = {u(rng)};
      break;
  }
  return t;
}

double ref_tnorm(TNorm t, double a, double b) {
  return t == TNorm::minimum ? std::min(a, b) : a * b;
}
double ref_snorm(SNorm s, double a, double b) {
  switch (s) {
    case SNorm::maximum:
      return std::max(a, b);
    case SNorm::algebraic_sum:
      return a + b - a * b;
    case SNorm::bounded_sum:
      return std::min(1.0, a + b);
    default:
      return a + b;
  }
}

struct RandomCase {
  fuzzy::EngineSpec spec;
  std::vector<double> peaks;  // of the input triangles (b - 0.6, b, b + 0.6)
};

RandomCase random_case(std::mt19937& rng, Shape shape, Defuzzifier d) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> n_terms(1, 4);
  RandomCase c;
  // Ordinary ranges mostly; one case in four spans up to the schema's +-1e100.
  double lo = -50 + 100 * u(rng), hi = lo + 0.5 + 30 * u(rng);
  if (u(rng) < 0.25) {
    const double big = std::pow(10.0, 3 + 97 * u(rng));
    const double mid = lo;
    lo = u(rng) < 0.5 ? -big : mid - 10;
    hi = u(rng) < 0.5 ? big : mid + 10;
    if (!(hi > lo)) hi = big;
  }
  const SNorm aggs[] = {SNorm::maximum, SNorm::algebraic_sum, SNorm::bounded_sum,
                        SNorm::unbounded_sum};
  const SNorm agg = aggs[std::uniform_int_distribution<int>(0, 3)(rng)];
  const TNorm imp = u(rng) < 0.5 ? TNorm::minimum : TNorm::algebraic_product;
  std::vector<fuzzy::Term> terms;
  std::vector<std::string> rules;
  const int n = n_terms(rng);
  for (int i = 0; i < n; ++i) {
    // In a wide range, place the terms in a window of ordinary size (else the
    // set would be a sliver the size of one ulp of the range).
    const double wlo = hi - lo > 1e3 ? -20 + 10 * u(rng) : lo;
    const double whi = hi - lo > 1e3 ? wlo + 10 + 20 * u(rng) : hi;
    // The first term has the shape under test; the others are any shape.
    const Shape s = i == 0 ? shape
                           : k_integral_shapes[std::uniform_int_distribution<int>(
                                 0, std::size(k_integral_shapes) - 1)(rng)];
    terms.push_back(random_term(rng, s, "o" + std::to_string(i), wlo, whi));
    rules.push_back("if x is i" + std::to_string(i) + " then y is o" + std::to_string(i));
    c.peaks.push_back(u(rng));
  }
  c.spec = one_output(lo, hi, d, agg, imp, terms, rules);
  c.spec.inputs[0].terms.clear();
  for (int i = 0; i < n; ++i) {
    const double b = c.peaks[i];
    c.spec.inputs[0].terms.push_back(
        fuzzy::Term{"i" + std::to_string(i), Shape::triangle, {b - 0.6, b, b + 0.6}, 1.0});
  }
  return c;
}

// The aggregated membership at y for input x, computed here.
double ref_set(const RandomCase& c, double x, double y) {
  const fuzzy::OutputVariable& out = c.spec.outputs[0];
  const TNorm imp = c.spec.rule_blocks[0].implication;
  double acc = 0.0;
  for (std::size_t i = 0; i < out.terms.size(); ++i) {
    const double b = c.peaks[i];
    const double d = std::abs(x - b) >= 0.6 ? 0.0 : 1.0 - std::abs(x - b) / 0.6;
    if (d > 0.0)
      acc = ref_snorm(*out.aggregation, acc, ref_tnorm(imp, d, fuzzy::membership(out.terms[i], y)));
  }
  return acc;
}

// The largest value of the set: a dense grid (20001 points, and as many over
// the terms' window of a wide range) plus every term
// parameter, then golden-section refinement around the best of them. A lower
// bound of the true maximum, which the engine must reach within its band.
double ref_maximum(const RandomCase& c, double x) {
  const fuzzy::OutputVariable& out = c.spec.outputs[0];
  const double lo = out.min, hi = out.max;
  std::vector<double> points;
  // In a wide range the terms sit in [-20, 40]: sample that window densely too.
  for (double a : {lo, std::max(lo, -25.0)}) {
    const double b = a == lo ? hi : std::min(hi, 45.0);
    if (!(b > a)) continue;
    constexpr int n = 20000;
    for (int i = 0; i <= n; ++i) points.push_back(i == n ? b : a + (b - a) * i / n);
  }
  for (const fuzzy::Term& t : out.terms) {
    for (double p : t.params) {
      if (p >= lo && p <= hi) points.push_back(p);
    }
  }
  std::sort(points.begin(), points.end());
  double best = -1.0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double y = ref_set(c, x, points[i]);
    if (y > best) {
      best = y;
      k = i;
    }
  }
  double a = points[k == 0 ? 0 : k - 1], b = points[std::min(k + 1, points.size() - 1)];
  for (int it = 0; it < 200 && b > a; ++it) {
    const double m1 = a + (b - a) * 0.381966, m2 = a + (b - a) * 0.618034;
    const double f1 = ref_set(c, x, m1), f2 = ref_set(c, x, m2);
    best = std::max({best, f1, f2});
    (f1 >= f2 ? b : a) = f1 >= f2 ? m2 : m1;
  }
  return best;
}

std::string describe(const RandomCase& c, double x) {
  std::ostringstream os;
  os.precision(17);
  const fuzzy::OutputVariable& out = c.spec.outputs[0];
  os << "x = " << x << ", output [" << out.min << ", " << out.max << "] "
     << fuzzy::to_string(*out.aggregation) << " "
     << fuzzy::to_string(c.spec.rule_blocks[0].implication) << "\n";
  for (std::size_t i = 0; i < out.terms.size(); ++i) {
    os << "  " << fuzzy::to_string(out.terms[i].shape) << " h=" << out.terms[i].height << " [";
    for (double p : out.terms[i].params) os << p << " ";
    os << "] input peak " << c.peaks[i] << "\n";
  }
  return os.str();
}

struct PropertyCase {
  Shape shape;
  Defuzzifier defuzzifier;
};

std::vector<PropertyCase> property_cases() {
  std::vector<PropertyCase> v;
  for (Shape s : k_integral_shapes) {
    for (Defuzzifier d :
         {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum,
          Defuzzifier::smallest_of_maximum, Defuzzifier::largest_of_maximum}) {
      v.push_back({s, d});
    }
  }
  return v;
}

std::string property_name(const ::testing::TestParamInfo<PropertyCase>& info) {
  std::string n = std::string(fuzzy::to_string(info.param.shape)) + "_" +
                  std::string(fuzzy::to_string(info.param.defuzzifier));
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

class IntegralDefuzzifierProperty : public ::testing::TestWithParam<PropertyCase> {};

// Every result is NaN (no default declared: no rule fired or no area) or lies
// in the output range; a maximum method's result is a point where the set is
// within the band (1e-9) of its maximum.
TEST_P(IntegralDefuzzifierProperty, InsideTheRangeAndMaximal) {
  const PropertyCase pc = GetParam();
  std::mt19937 rng(seed() + 101u * static_cast<unsigned>(pc.shape) +
                   7u * static_cast<unsigned>(pc.defuzzifier));
  std::uniform_real_distribution<double> input(0.0, 1.0);
  const bool maximum =
      pc.defuzzifier != Defuzzifier::centroid && pc.defuzzifier != Defuzzifier::bisector;
  int checked = 0;
  for (int k = 0; k < 10; ++k) {
    const RandomCase c = random_case(rng, pc.shape, pc.defuzzifier);
    const fuzzy::Engine engine(c.spec);
    const fuzzy::OutputVariable& out = c.spec.outputs[0];
    for (int j = 0; j < 3; ++j) {
      const double x = input(rng);
      const double got = engine.evaluate(std::vector<double>{x})[0];
      if (std::isnan(got)) continue;
      ++checked;
      ASSERT_TRUE(got >= out.min && got <= out.max) << got << "\n" << describe(c, x);
      if (maximum) {
        const double top = ref_maximum(c, x);
        EXPECT_GE(ref_set(c, x, got), top - k_band - 1e-12)
            << "result " << got << ", reference maximum " << top << "\n"
            << describe(c, x);
      }
    }
  }
  EXPECT_GT(checked, 5);
}

INSTANTIATE_TEST_SUITE_P(EveryShape, IntegralDefuzzifierProperty,
                         ::testing::ValuesIn(property_cases()), property_name);

}  // namespace
