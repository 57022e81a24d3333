// fuzzy::surface_grid: the grid points and values, checked against a plane written out
// by hand, against one evaluate() per point, and its errors.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/error.hpp>
#include <fuzzy/json.hpp>
#include <fuzzy/surface.hpp>

namespace {

using fuzzy::Engine;
using fuzzy::EngineSpec;
using fuzzy::Shape;
using fuzzy::SurfaceGrid;
using fuzzy::Term;

fuzzy::InputVariable input(std::string name, double lo, double hi) {
  fuzzy::InputVariable v;
  v.name = std::move(name);
  v.min = lo;
  v.max = hi;
  v.terms.push_back(Term{"all", Shape::rectangle, {lo, hi}, 1.0});
  return v;
}

// One rule that always fires with strength 1, to the plane z = a + 10 b + 100 c + 1000:
// under the weighted average the output is the plane itself.
Engine plane() {
  EngineSpec s;
  s.name = "plane";
  s.inputs.push_back(input("a", 0, 10));
  s.inputs.push_back(input("b", -2, 2));
  s.inputs.push_back(input("c", 0, 1));
  fuzzy::OutputVariable z;
  z.name = "z";
  z.min = -1e4;
  z.max = 1e4;
  z.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  z.aggregation.reset();
  z.terms.push_back(Term{"plane", Shape::linear, {1.0, 10.0, 100.0, 1000.0}, 1.0});
  s.outputs.push_back(z);
  fuzzy::RuleBlock b;
  b.rules = {"if a is all and b is all and c is all then z is plane"};
  s.rule_blocks.push_back(b);
  return Engine(s);
}

TEST(SurfaceGrid, PlaneOverTwoInputsWithTheThirdAtItsMidpoint) {
  const Engine e = plane();
  const SurfaceGrid g = fuzzy::surface_grid(e, 0, 1, 0, 3);
  EXPECT_EQ(g.x_input, 0u);
  EXPECT_EQ(g.y_input, 1u);
  EXPECT_EQ(g.output, 0u);
  ASSERT_EQ(g.x.size(), 3);
  ASSERT_EQ(g.y.size(), 3);
  EXPECT_EQ(g.x(0), 0.0);
  EXPECT_EQ(g.x(1), 5.0);
  EXPECT_EQ(g.x(2), 10.0);
  EXPECT_EQ(g.y(0), -2.0);
  EXPECT_EQ(g.y(1), 0.0);
  EXPECT_EQ(g.y(2), 2.0);
  EXPECT_EQ(g.fixed, (std::vector<double>{5.0, 0.0, 0.5}));
  ASSERT_EQ(g.values.rows(), 3);
  ASSERT_EQ(g.values.cols(), 3);
  // c = 0.5: z = a + 10 b + 50 + 1000.
  const double a[3] = {0, 5, 10}, b[3] = {-2, 0, 2};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(g.values(j, i), a[i] + 10 * b[j] + 1050) << "i=" << i << " j=" << j;
    }
  }
}

TEST(SurfaceGrid, FixedValuesAndSwappedAxes) {
  const Engine e = plane();
  const std::vector<double> fixed = {7.0, 1.5, 0.25};  // the axes' entries are not used
  const SurfaceGrid g = fuzzy::surface_grid(e, 2, 0, 0, 2, fixed);
  EXPECT_EQ(g.fixed, fixed);
  // x = c in {0, 1}, y = a in {0, 10}, b = 1.5: z = a + 15 + 100 c + 1000.
  EXPECT_DOUBLE_EQ(g.values(0, 0), 1015.0);
  EXPECT_DOUBLE_EQ(g.values(0, 1), 1115.0);
  EXPECT_DOUBLE_EQ(g.values(1, 0), 1025.0);
  EXPECT_DOUBLE_EQ(g.values(1, 1), 1125.0);
}

TEST(SurfaceGrid, AxisEndsAreExact) {
  // 0.1 + (0.7 - 0.1) * 1 may round away from 0.7; the last point is the max itself.
  EngineSpec s;
  s.name = "ends";
  s.inputs.push_back(input("a", 0.1, 0.7));
  s.inputs.push_back(input("b", -0.3, 1e-3));
  fuzzy::OutputVariable z;
  z.name = "z";
  z.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  z.aggregation.reset();
  z.terms.push_back(Term{"k", Shape::constant, {0.5}, 1.0});
  s.outputs.push_back(z);
  fuzzy::RuleBlock b;
  b.rules = {"if a is all then z is k"};
  s.rule_blocks.push_back(b);
  const SurfaceGrid g = fuzzy::surface_grid(Engine(s), 0, 1, 0, 7);
  EXPECT_EQ(g.x(0), 0.1);
  EXPECT_EQ(g.x(6), 0.7);
  EXPECT_EQ(g.y(0), -0.3);
  EXPECT_EQ(g.y(6), 1e-3);
}

TEST(SurfaceGrid, EveryPointIsOneEvaluation) {
  const Engine e(fuzzy::load_json(FUZZYNAV_RULES_DIR "/tipper.json"));
  ASSERT_GE(e.input_count(), 2u);
  for (std::size_t o = 0; o < e.output_count(); ++o) {
    const SurfaceGrid g = fuzzy::surface_grid(e, 1, 0, o, 9, {}, 4);
    const SurfaceGrid one = fuzzy::surface_grid(e, 1, 0, o, 9, {}, 1);
    EXPECT_EQ(g.values, one.values) << "the thread count changed a value";
    std::vector<double> sample = g.fixed;
    for (Eigen::Index j = 0; j < g.y.size(); ++j) {
      for (Eigen::Index i = 0; i < g.x.size(); ++i) {
        sample[1] = g.x(i);
        sample[0] = g.y(j);
        const double expected = e.evaluate(sample)[o];
        const double got = g.values(j, i);
        EXPECT_TRUE(got == expected || (std::isnan(got) && std::isnan(expected)))
            << "output " << o << " at i=" << i << " j=" << j << ": " << got << " vs " << expected;
      }
    }
  }
}

TEST(SurfaceGrid, Errors) {
  const Engine e = plane();
  EXPECT_THROW((void)fuzzy::surface_grid(e, 0, 0, 0), fuzzy::Error);
  EXPECT_THROW((void)fuzzy::surface_grid(e, 3, 0, 0), fuzzy::Error);
  EXPECT_THROW((void)fuzzy::surface_grid(e, 0, 3, 0), fuzzy::Error);
  EXPECT_THROW((void)fuzzy::surface_grid(e, 0, 1, 1), fuzzy::Error);
  EXPECT_THROW((void)fuzzy::surface_grid(e, 0, 1, 0, 1), fuzzy::Error);
  EXPECT_THROW((void)fuzzy::surface_grid(e, 0, 1, 0, 65537), fuzzy::Error);
  const std::vector<double> two = {1.0, 2.0};
  EXPECT_THROW((void)fuzzy::surface_grid(e, 0, 1, 0, 3, two), fuzzy::Error);
  try {
    (void)fuzzy::surface_grid(e, 1, 1, 0);
    FAIL() << "no error";
  } catch (const fuzzy::Error& err) {
    EXPECT_NE(std::string(err.what()).find("'b'"), std::string::npos) << err.what();
  }
}

TEST(SurfaceGrid, NanFixedInputFiresNothing) {
  // A NaN input fires no rule that reads it: the output takes its default (NaN here).
  const Engine e = plane();
  const std::vector<double> fixed = {0.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
  const SurfaceGrid g = fuzzy::surface_grid(e, 0, 1, 0, 2, fixed);
  for (Eigen::Index k = 0; k < g.values.size(); ++k) EXPECT_TRUE(std::isnan(g.values(k)));
}

}  // namespace
