// Uses an installed fuzzynav: builds a small EngineSpec in C++, evaluates it and checks
// the values against a hand calculation; with a path argument, also loads and evaluates
// that (installed) rulebase. Exit 0 on success, 1 with a message otherwise.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fuzzy/fuzzy.hpp>

namespace {

int failures = 0;

void expect_near(const char* what, double actual, double expected, double tolerance) {
  if (!(std::fabs(actual - expected) <= tolerance)) {
    std::fprintf(stderr, "FAIL %s: got %.17g, expected %.17g\n", what, actual, expected);
    ++failures;
  }
}

void expect(const char* what, bool ok) {
  if (!ok) {
    std::fprintf(stderr, "FAIL %s\n", what);
    ++failures;
  }
}

// x in [0, 10] with low = triangle(-10, 0, 10) and high = triangle(0, 10, 20), so that
// low(x) = 1 - x/10 and high(x) = x/10 on [0, 10].
// y: Takagi-Sugeno, weighted average of the constants 0 (low) and 10 (high):
//    y = (low * 0 + high * 10) / (low + high) = x.
// z: Mamdani centroid of triangle(0, 5, 10) clipped at low(x): symmetric about 5, z = 5.
fuzzy::EngineSpec make_spec() {
  fuzzy::EngineSpec spec;
  spec.name = "consumer";
  spec.description = "built in C++ by the install consumer";

  fuzzy::InputVariable x;
  x.name = "x";
  x.min = 0.0;
  x.max = 10.0;
  x.terms = {{.name = "low", .shape = fuzzy::Shape::triangle, .params = {-10.0, 0.0, 10.0}},
             {.name = "high", .shape = fuzzy::Shape::triangle, .params = {0.0, 10.0, 20.0}}};
  spec.inputs.push_back(x);

  fuzzy::OutputVariable y;
  y.name = "y";
  y.min = 0.0;
  y.max = 10.0;
  y.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  y.aggregation = std::nullopt;
  y.terms = {{.name = "zero", .shape = fuzzy::Shape::constant, .params = {0.0}},
             {.name = "ten", .shape = fuzzy::Shape::constant, .params = {10.0}}};
  spec.outputs.push_back(y);

  fuzzy::OutputVariable z;
  z.name = "z";
  z.min = 0.0;
  z.max = 10.0;
  z.defuzzifier = fuzzy::Defuzzifier::centroid;
  z.terms = {{.name = "mid", .shape = fuzzy::Shape::triangle, .params = {0.0, 5.0, 10.0}}};
  spec.outputs.push_back(z);

  fuzzy::RuleBlock block;
  block.name = "main";
  block.rules = {"if x is low then y is zero", "if x is high then y is ten",
                 "if x is low then z is mid"};
  spec.rule_blocks.push_back(block);
  return spec;
}

void check_built_spec() {
  const fuzzy::EngineSpec spec = make_spec();
  const fuzzy::Engine engine(spec);
  expect("input_count == 1", engine.input_count() == 1);
  expect("output_count == 2", engine.output_count() == 2);
  expect("output_index(z) == 1", engine.output_index("z") == std::optional<std::size_t>(1));

  for (const double x : {2.5, 7.5}) {
    const std::vector<double> out = engine.evaluate(std::vector<double>{x});
    expect("two outputs", out.size() == 2);
    if (out.size() == 2) {
      expect_near("y == x", out[0], x, 1e-12);
      expect_near("z == 5", out[1], 5.0, 1e-9);
    }
  }

  // The batch path uses threads: a link-level check of the exported dependencies.
  Eigen::MatrixXd rows(4, 1);
  rows << 0.0, 2.5, 5.0, 10.0;
  const Eigen::MatrixXd outs = engine.evaluate_batch(rows, 2);
  expect("batch shape", outs.rows() == 4 && outs.cols() == 2);
  if (outs.rows() == 4 && outs.cols() == 2) {
    for (Eigen::Index r = 0; r < rows.rows(); ++r)
      expect_near("batch y == x", outs(r, 0), rows(r, 0), 1e-12);
  }

  expect("JSON round trip", fuzzy::from_json(fuzzy::to_json(spec)) == spec);

  bool threw = false;
  try {
    (void)fuzzy::from_json("{\"name\": ");
  } catch (const fuzzy::Error& e) {
    threw = std::string(e.what()).size() > 0;
  }
  expect("malformed JSON throws fuzzy::Error", threw);
}

void check_rulebase(const std::filesystem::path& path) {
  const fuzzy::Engine engine(fuzzy::load_json(path));
  std::vector<double> in;
  for (const fuzzy::InputVariable& v : engine.spec().inputs) in.push_back(0.5 * (v.min + v.max));
  const std::vector<double> out = engine.evaluate(in);
  expect("one value per output", out.size() == engine.output_count() && !out.empty());
  for (std::size_t o = 0; o < out.size(); ++o) {
    std::printf("%s: %s = %.17g at the middle of the input ranges\n",
                path.filename().string().c_str(), engine.spec().outputs[o].name.c_str(), out[o]);
    expect("finite output", std::isfinite(out[o]));
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    check_built_spec();
    expect("installed rules directory exists",
           std::filesystem::is_directory(FUZZYNAV_INSTALLED_RULES_DIR));
    if (argc > 1) check_rulebase(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FAIL: %s\n", e.what());
    return 1;
  }
  if (failures > 0) {
    std::fprintf(stderr, "%d check(s) failed\n", failures);
    return 1;
  }
  std::puts("consumer: OK");
  return 0;
}
