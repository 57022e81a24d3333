// Laws of the t-norms and s-norms, hedge values at special points, and the
// rulebase names of norms, hedges, defuzzifiers and weighted types.
//
// Random cases use a fixed seed; set FUZZYNAV_SEED to try another.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fuzzy/hedge.hpp>
#include <fuzzy/norm.hpp>
#include <fuzzy/variable.hpp>

#include "common/seed.hpp"

namespace {

using fuzzy::Hedge;
using fuzzy::SNorm;
using fuzzy::TNorm;

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
// Rounding slack for laws that hold exactly in real arithmetic.
constexpr double k_tol = 1e-12;
constexpr double k_ulps = 1e-15;

std::uint64_t seed() { return fuzzynav_test::seed(20240611u); }

/// Degrees to test the laws on: a grid with the special values 0, 1/2 and 1,
/// values at the ends of the interval, and random values (some crowded near 0
/// and 1, where cancellation shows).
std::vector<double> degrees() {
  std::vector<double> v;
  for (int i = 0; i <= 10; ++i) v.push_back(i / 10.0);
  v.insert(v.end(), {0.25, 0.75, 1e-300, 1e-17, 1e-9, 1.0 - 1e-9, 1.0 - 0x1p-53, 1.0 - 0x1p-52});
  std::mt19937_64 rng(seed());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20; ++i) v.push_back(u(rng));
  for (int i = 0; i < 6; ++i) v.push_back(std::pow(u(rng), 8));
  for (int i = 0; i < 6; ++i) v.push_back(1.0 - std::pow(u(rng), 8));
  return v;
}

std::string test_name(std::string_view name) {
  std::string s(name);
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

// ---------------------------------------------------------------- t-norms

class TNormLaws : public ::testing::TestWithParam<TNorm> {
 protected:
  double t(double a, double b) const { return fuzzy::apply(GetParam(), a, b); }
  const std::vector<double> d_ = degrees();
};

TEST_P(TNormLaws, Commutative) {
  for (double a : d_) {
    for (double b : d_) EXPECT_EQ(t(a, b), t(b, a)) << a << ", " << b;
  }
}

TEST_P(TNormLaws, Associative) {
  for (double a : d_) {
    for (double b : d_) {
      for (double c : d_) {
        ASSERT_NEAR(t(t(a, b), c), t(a, t(b, c)), k_tol) << a << ", " << b << ", " << c;
      }
    }
  }
}

TEST_P(TNormLaws, MonotoneInEachArgument) {
  std::vector<double> sorted = d_;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i) {
    for (double b : d_) {
      EXPECT_LE(t(sorted[i], b), t(sorted[i + 1], b) + k_ulps)
          << sorted[i] << " <= " << sorted[i + 1] << ", b = " << b;
    }
  }
}

TEST_P(TNormLaws, OneIsIdentity) {
  for (double a : d_) {
    EXPECT_NEAR(t(a, 1.0), a, k_ulps) << a;
    EXPECT_NEAR(t(1.0, a), a, k_ulps) << a;
  }
  EXPECT_EQ(t(1.0, 1.0), 1.0);
  EXPECT_EQ(t(0.5, 1.0), 0.5);
}

TEST_P(TNormLaws, ZeroIsAbsorbing) {
  for (double a : d_) {
    EXPECT_EQ(t(a, 0.0), 0.0) << a;
    EXPECT_EQ(t(0.0, a), 0.0) << a;
  }
}

TEST_P(TNormLaws, BetweenZeroAndMinimum) {
  for (double a : d_) {
    for (double b : d_) {
      const double v = t(a, b);
      EXPECT_GE(v, 0.0) << a << ", " << b;
      EXPECT_LE(v, std::min(a, b) + k_ulps) << a << ", " << b;
    }
  }
}

TEST_P(TNormLaws, NameRoundTrip) {
  const std::string_view name = fuzzy::to_string(GetParam());
  EXPECT_EQ(fuzzy::tnorm_from_string(name), GetParam());
  EXPECT_EQ(fuzzy::snorm_from_string(name), std::nullopt) << name;
}

INSTANTIATE_TEST_SUITE_P(All, TNormLaws, ::testing::ValuesIn(fuzzy::all_tnorms()),
                         [](const auto& param_info) {
                           return test_name(fuzzy::to_string(param_info.param));
                         });

// ---------------------------------------------------------------- s-norms

class SNormLaws : public ::testing::TestWithParam<SNorm> {
 protected:
  double s(double a, double b) const { return fuzzy::apply(GetParam(), a, b); }
  const std::vector<double> d_ = degrees();
};

TEST_P(SNormLaws, ZeroIsIdentity) {
  for (double a : d_) {
    EXPECT_NEAR(s(a, 0.0), a, k_ulps) << a;
    EXPECT_NEAR(s(0.0, a), a, k_ulps) << a;
  }
  EXPECT_EQ(s(0.0, 0.0), 0.0);
  EXPECT_EQ(s(0.5, 0.0), 0.5);
}

TEST_P(SNormLaws, Commutative) {
  for (double a : d_) {
    for (double b : d_) EXPECT_EQ(s(a, b), s(b, a)) << a << ", " << b;
  }
}

// Every s-norm here is associative on [0, 1], normalized-sum included: for two
// degrees it is (a + b) / max(1, a + b) = min(1, a + b), the bounded sum (the
// normalisation only differs once a partial sum exceeds 1, and an s-norm never
// produces one). unbounded-sum is plain addition, associative as well.
TEST_P(SNormLaws, Associative) {
  for (double a : d_) {
    for (double b : d_) {
      for (double c : d_) {
        ASSERT_NEAR(s(s(a, b), c), s(a, s(b, c)), k_tol) << a << ", " << b << ", " << c;
      }
    }
  }
}

TEST_P(SNormLaws, MonotoneInEachArgument) {
  std::vector<double> sorted = d_;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i) {
    for (double b : d_) {
      EXPECT_LE(s(sorted[i], b), s(sorted[i + 1], b) + k_ulps)
          << sorted[i] << " <= " << sorted[i + 1] << ", b = " << b;
    }
  }
}

// The s-norms bounded by 1: all but unbounded-sum, which is a + b by design
// (S(a, 1) = 1 + a: 1 does not absorb).
class BoundedSNormLaws : public SNormLaws {};

std::vector<SNorm> bounded_snorms() {
  std::vector<SNorm> v;
  for (SNorm s : fuzzy::all_snorms()) {
    if (s != SNorm::unbounded_sum) v.push_back(s);
  }
  return v;
}

TEST_P(BoundedSNormLaws, OneIsAbsorbing) {
  for (double a : d_) {
    EXPECT_NEAR(s(a, 1.0), 1.0, k_ulps) << a;
    EXPECT_NEAR(s(1.0, a), 1.0, k_ulps) << a;
  }
}

TEST_P(SNormLaws, BetweenMaximumAndOne) {
  for (double a : d_) {
    for (double b : d_) {
      const double v = s(a, b);
      EXPECT_GE(v, std::max(a, b) - k_ulps) << a << ", " << b;
      // unbounded-sum may exceed 1 by design; it is never below the maximum.
      if (GetParam() != SNorm::unbounded_sum) {
        EXPECT_LE(v, 1.0) << a << ", " << b;
      }
    }
  }
}

TEST_P(SNormLaws, NameRoundTrip) {
  const std::string_view name = fuzzy::to_string(GetParam());
  EXPECT_EQ(fuzzy::snorm_from_string(name), GetParam());
  EXPECT_EQ(fuzzy::tnorm_from_string(name), std::nullopt) << name;
}

INSTANTIATE_TEST_SUITE_P(All, SNormLaws, ::testing::ValuesIn(fuzzy::all_snorms()),
                         [](const auto& param_info) {
                           return test_name(fuzzy::to_string(param_info.param));
                         });
INSTANTIATE_TEST_SUITE_P(Bounded, BoundedSNormLaws, ::testing::ValuesIn(bounded_snorms()),
                         [](const auto& param_info) {
                           return test_name(fuzzy::to_string(param_info.param));
                         });

// ---------------------------------------------------------------- values

// Golden values by hand at (a, b) = (0.7, 0.6): a + b = 1.3, a b = 0.42.
TEST(TNormValues, AtSevenTenthsAndSixTenths) {
  const double a = 0.7, b = 0.6;
  EXPECT_DOUBLE_EQ(fuzzy::apply(TNorm::minimum, a, b), 0.6);
  EXPECT_DOUBLE_EQ(fuzzy::apply(TNorm::algebraic_product, a, b), 0.42);
  EXPECT_NEAR(fuzzy::apply(TNorm::bounded_difference, a, b), 0.3, 1e-15);
  EXPECT_EQ(fuzzy::apply(TNorm::drastic_product, a, b), 0.0);            // max(a, b) < 1
  EXPECT_DOUBLE_EQ(fuzzy::apply(TNorm::einstein_product, a, b), 0.375);  // 0.42 / (2 - 0.88)
  EXPECT_DOUBLE_EQ(fuzzy::apply(TNorm::hamacher_product, a, b), 0.42 / 0.88);
  EXPECT_DOUBLE_EQ(fuzzy::apply(TNorm::nilpotent_minimum, a, b), 0.6);  // a + b > 1
}

TEST(TNormValues, ThresholdsAndEdges) {
  EXPECT_EQ(fuzzy::apply(TNorm::bounded_difference, 0.2, 0.3), 0.0);
  EXPECT_EQ(fuzzy::apply(TNorm::nilpotent_minimum, 0.2, 0.3), 0.0);
  EXPECT_EQ(fuzzy::apply(TNorm::nilpotent_minimum, 0.5, 0.5), 0.0);  // needs a + b > 1
  EXPECT_EQ(fuzzy::apply(TNorm::drastic_product, 1.0, 0.3), 0.3);
  // 0/0 in the formula; the limit (and fuzzylite) is 0.
  EXPECT_EQ(fuzzy::apply(TNorm::hamacher_product, 0.0, 0.0), 0.0);
  EXPECT_EQ(fuzzy::apply(TNorm::einstein_product, 1.0, 1.0), 1.0);
  EXPECT_TRUE(std::isnan(fuzzy::apply(TNorm::algebraic_product, k_nan, 0.5)));
}

TEST(SNormValues, AtSevenTenthsAndSixTenths) {
  const double a = 0.7, b = 0.6;
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::maximum, a, b), 0.7);
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::algebraic_sum, a, b), 0.88);
  EXPECT_EQ(fuzzy::apply(SNorm::bounded_sum, a, b), 1.0);
  EXPECT_EQ(fuzzy::apply(SNorm::drastic_sum, a, b), 1.0);  // min(a, b) > 0
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::einstein_sum, a, b), 1.3 / 1.42);
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::hamacher_sum, a, b), 0.46 / 0.58);  // (1.3-0.84)/(1-0.42)
  EXPECT_EQ(fuzzy::apply(SNorm::nilpotent_maximum, a, b), 1.0);            // a + b >= 1
  EXPECT_EQ(fuzzy::apply(SNorm::normalized_sum, a, b), 1.0);               // 1.3 / 1.3
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::unbounded_sum, a, b), 1.3);
}

TEST(SNormValues, ThresholdsAndEdges) {
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::normalized_sum, 0.2, 0.3), 0.5);
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::bounded_sum, 0.2, 0.3), 0.5);
  EXPECT_EQ(fuzzy::apply(SNorm::nilpotent_maximum, 0.2, 0.3), 0.3);
  EXPECT_EQ(fuzzy::apply(SNorm::nilpotent_maximum, 0.5, 0.5), 1.0);
  EXPECT_EQ(fuzzy::apply(SNorm::drastic_sum, 0.0, 0.3), 0.3);
  EXPECT_EQ(fuzzy::apply(SNorm::drastic_sum, 0.1, 0.3), 1.0);
  // 0/0 in the formula; the limit (and fuzzylite) is 1.
  EXPECT_EQ(fuzzy::apply(SNorm::hamacher_sum, 1.0, 1.0), 1.0);
  // fuzzylite's formula (a + b - 2ab) / (1 - ab) gives 2 here and 1 + 9e-16 at
  // (1, 0.88); the exact value is 1.
  EXPECT_EQ(fuzzy::apply(SNorm::hamacher_sum, 1.0 - 0x1p-53, 1.0), 1.0);
  EXPECT_EQ(fuzzy::apply(SNorm::hamacher_sum, 1.0, 0.88), 1.0);
  EXPECT_DOUBLE_EQ(fuzzy::apply(SNorm::unbounded_sum, 0.8, 0.9), 1.7);
  EXPECT_TRUE(std::isnan(fuzzy::apply(SNorm::algebraic_sum, k_nan, 0.5)));
}

TEST(NormNames, AreTheDocumentedKebabCaseNames) {
  const std::vector<std::string> t = {"minimum",          "algebraic-product", "bounded-difference",
                                      "drastic-product",  "einstein-product",  "hamacher-product",
                                      "nilpotent-minimum"};
  const std::vector<std::string> s = {"maximum",           "algebraic-sum",  "bounded-sum",
                                      "drastic-sum",       "einstein-sum",   "hamacher-sum",
                                      "nilpotent-maximum", "normalized-sum", "unbounded-sum"};
  ASSERT_EQ(fuzzy::all_tnorms().size(), t.size());
  ASSERT_EQ(fuzzy::all_snorms().size(), s.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_EQ(fuzzy::to_string(fuzzy::all_tnorms()[i]), t[i]);
  for (std::size_t i = 0; i < s.size(); ++i)
    EXPECT_EQ(fuzzy::to_string(fuzzy::all_snorms()[i]), s[i]);
  EXPECT_EQ(fuzzy::tnorm_from_string("Minimum"), std::nullopt);
  EXPECT_EQ(fuzzy::tnorm_from_string("algebraic_product"), std::nullopt);
  EXPECT_EQ(fuzzy::tnorm_from_string(""), std::nullopt);
  EXPECT_EQ(fuzzy::snorm_from_string("max"), std::nullopt);
}

// ---------------------------------------------------------------- hedges

TEST(Hedges, ValuesAtSpecialPoints) {
  using fuzzy::apply;
  // not: 1 - x
  EXPECT_EQ(apply(Hedge::not_, 0.0), 1.0);
  EXPECT_EQ(apply(Hedge::not_, 1.0), 0.0);
  EXPECT_EQ(apply(Hedge::not_, 0.25), 0.75);
  // very: x^2
  EXPECT_EQ(apply(Hedge::very, 0.5), 0.25);
  EXPECT_EQ(apply(Hedge::very, 1.0), 1.0);
  EXPECT_EQ(apply(Hedge::very, 0.0), 0.0);
  // somewhat: sqrt(x)
  EXPECT_EQ(apply(Hedge::somewhat, 0.25), 0.5);
  EXPECT_EQ(apply(Hedge::somewhat, 1.0), 1.0);
  EXPECT_EQ(apply(Hedge::somewhat, 0.0), 0.0);
  // extremely: 2x^2 up to 1/2, then 1 - 2(1 - x)^2; continuous at 1/2.
  EXPECT_EQ(apply(Hedge::extremely, 0.0), 0.0);
  EXPECT_EQ(apply(Hedge::extremely, 0.25), 0.125);
  EXPECT_EQ(apply(Hedge::extremely, 0.5), 0.5);
  EXPECT_EQ(apply(Hedge::extremely, 0.75), 0.875);
  EXPECT_EQ(apply(Hedge::extremely, 1.0), 1.0);
  // seldom: sqrt(x/2) up to 1/2, then 1 - sqrt((1 - x)/2): the inverse of extremely.
  EXPECT_EQ(apply(Hedge::seldom, 0.0), 0.0);
  EXPECT_EQ(apply(Hedge::seldom, 0.125), 0.25);
  EXPECT_EQ(apply(Hedge::seldom, 0.5), 0.5);
  EXPECT_EQ(apply(Hedge::seldom, 0.875), 0.75);
  EXPECT_EQ(apply(Hedge::seldom, 1.0), 1.0);
  // any: 1 whatever x.
  EXPECT_EQ(apply(Hedge::any, 0.0), 1.0);
  EXPECT_EQ(apply(Hedge::any, 0.3), 1.0);
}

TEST(Hedges, SeldomInvertsExtremely) {
  for (int i = 0; i <= 100; ++i) {
    const double x = i / 100.0;
    EXPECT_NEAR(fuzzy::apply(Hedge::seldom, fuzzy::apply(Hedge::extremely, x)), x, 1e-12) << x;
  }
}

TEST(Hedges, StayInUnitIntervalAndKeepOrder) {
  for (Hedge h : fuzzy::all_hedges()) {
    double previous = -1.0;
    for (int i = 0; i <= 1000; ++i) {
      const double v = fuzzy::apply(h, i / 1000.0);
      EXPECT_GE(v, 0.0) << fuzzy::to_string(h);
      EXPECT_LE(v, 1.0) << fuzzy::to_string(h);
      if (h == Hedge::not_) {
        EXPECT_LE(v, previous < 0.0 ? 1.0 : previous);  // decreasing
      } else {
        EXPECT_GE(v, previous);  // non-decreasing
      }
      previous = v;
    }
  }
}

TEST(Hedges, NanStaysNanExceptAny) {
  for (Hedge h : fuzzy::all_hedges()) {
    const double v = fuzzy::apply(h, k_nan);
    if (h == Hedge::any) {
      EXPECT_EQ(v, 1.0);
    } else {
      EXPECT_TRUE(std::isnan(v)) << fuzzy::to_string(h);
    }
  }
}

TEST(Hedges, NamesRoundTrip) {
  const std::vector<std::string> names = {"not", "very", "somewhat", "extremely", "seldom", "any"};
  ASSERT_EQ(fuzzy::all_hedges().size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Hedge h = fuzzy::all_hedges()[i];
    EXPECT_EQ(fuzzy::to_string(h), names[i]);
    EXPECT_EQ(fuzzy::hedge_from_string(names[i]), h);
  }
  EXPECT_EQ(fuzzy::hedge_from_string("not_"), std::nullopt);
  EXPECT_EQ(fuzzy::hedge_from_string("Very"), std::nullopt);
}

// ------------------------------------------- defuzzifier and weighted names

TEST(VariableNames, DefuzzifiersRoundTrip) {
  const std::vector<std::pair<std::string, bool>> expected = {
      {"centroid", true},           {"bisector", true},
      {"mean-of-maximum", true},    {"smallest-of-maximum", true},
      {"largest-of-maximum", true}, {"weighted-average", false},
      {"weighted-sum", false}};
  ASSERT_EQ(fuzzy::all_defuzzifiers().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const fuzzy::Defuzzifier d = fuzzy::all_defuzzifiers()[i];
    EXPECT_EQ(fuzzy::to_string(d), expected[i].first);
    EXPECT_EQ(fuzzy::defuzzifier_from_string(expected[i].first), d);
    EXPECT_EQ(fuzzy::is_integral(d), expected[i].second) << expected[i].first;
  }
  EXPECT_EQ(fuzzy::defuzzifier_from_string("Centroid"), std::nullopt);
}

TEST(VariableNames, WeightedTypesRoundTrip) {
  using fuzzy::WeightedType;
  for (auto [t, name] : {std::pair{WeightedType::automatic, "automatic"},
                         std::pair{WeightedType::takagi_sugeno, "takagi-sugeno"},
                         std::pair{WeightedType::tsukamoto, "tsukamoto"}}) {
    EXPECT_EQ(fuzzy::to_string(t), name);
    EXPECT_EQ(fuzzy::weighted_type_from_string(name), t);
  }
  EXPECT_EQ(fuzzy::weighted_type_from_string("takagi_sugeno"), std::nullopt);
}

TEST(OutputVariableEquality, NanDefaultsAreEqualAndEveryFieldCounts) {
  fuzzy::OutputVariable a;
  a.name = "tip";
  a.terms.push_back({"cheap", fuzzy::Shape::triangle, {0, 5, 10}, 1.0});
  fuzzy::OutputVariable b = a;
  ASSERT_TRUE(std::isnan(a.default_value));
  EXPECT_TRUE(a == b);  // NaN == NaN for the default value

  b.default_value = 0.0;
  EXPECT_FALSE(a == b);
  a.default_value = 0.0;
  EXPECT_TRUE(a == b);

  auto differs = [&](auto change) {
    fuzzy::OutputVariable c = a;
    change(c);
    return !(a == c) && !(c == a);
  };
  EXPECT_TRUE(differs([](auto& c) { c.name = "x"; }));
  EXPECT_TRUE(differs([](auto& c) { c.description = "x"; }));
  EXPECT_TRUE(differs([](auto& c) { c.enabled = false; }));
  EXPECT_TRUE(differs([](auto& c) { c.min = -1.0; }));
  EXPECT_TRUE(differs([](auto& c) { c.max = 2.0; }));
  EXPECT_TRUE(differs([](auto& c) { c.lock_range = true; }));
  EXPECT_TRUE(differs([](auto& c) { c.aggregation = std::nullopt; }));
  EXPECT_TRUE(differs([](auto& c) { c.aggregation = SNorm::algebraic_sum; }));
  EXPECT_TRUE(differs([](auto& c) { c.defuzzifier = fuzzy::Defuzzifier::bisector; }));
  EXPECT_TRUE(differs([](auto& c) { c.resolution = 100; }));
  EXPECT_TRUE(differs([](auto& c) { c.weighted_type = fuzzy::WeightedType::tsukamoto; }));
  EXPECT_TRUE(differs([](auto& c) { c.default_value = k_nan; }));
  EXPECT_TRUE(differs([](auto& c) { c.lock_previous = true; }));
  EXPECT_TRUE(differs([](auto& c) { c.terms[0].params[1] = 6.0; }));
  EXPECT_TRUE(differs([](auto& c) { c.terms.clear(); }));
}

}  // namespace
