#include "cases.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string_view>
#include <utility>

#include <fl/Headers.h>
#include <fuzzy/error.hpp>
#include <fuzzy/interop.hpp>
#include <fuzzy/json.hpp>

namespace bench {
namespace {

const std::filesystem::path k_rules = std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "rules";
const std::filesystem::path k_examples = FUZZYLITE_EXAMPLES_DIR;

/// Uniform doubles in [lo, hi) from a fixed-seed generator; the conversion is
/// written out so that every standard library gives the same samples.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : gen_(seed) {}
  double operator()(double lo, double hi) {
    const double u = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }

 private:
  std::mt19937_64 gen_;
};

Case make_case(std::string name, std::string source, fuzzy::EngineSpec exact,
               fuzzy::EngineSpec fl) {
  Case c;
  c.name = std::move(name);
  c.source = std::move(source);
  c.exact = std::move(exact);
  c.fl = std::move(fl);
  c.fll = fuzzy::to_fll(c.fl);
  c.exact_engine = std::make_shared<fuzzy::Engine>(c.exact);
  c.fl_engine = std::make_shared<fuzzy::Engine>(c.fl);
  c.fuzzylite = std::make_shared<FlEngine>(c.fll, c.fl);
  c.kind = c.exact_engine->type();
  c.rules =
      c.exact_engine->explain(std::vector<double>(c.exact.inputs.size(), 0.0), 2).rules.size();

  const auto k = static_cast<Eigen::Index>(c.exact.inputs.size());
  c.inputs.resize(static_cast<Eigen::Index>(k_samples), k);
  Uniform uniform(k_seed);
  for (Eigen::Index r = 0; r < c.inputs.rows(); ++r) {
    for (Eigen::Index i = 0; i < k; ++i) {
      const auto& v = c.exact.inputs[static_cast<std::size_t>(i)];
      c.inputs(r, i) = uniform(v.min, v.max);
    }
  }
  c.inputs_rowmajor.resize(c.inputs.size());
  for (Eigen::Index r = 0; r < c.inputs.rows(); ++r) {
    for (Eigen::Index i = 0; i < k; ++i) {
      c.inputs_rowmajor[static_cast<std::size_t>(r * k + i)] = c.inputs(r, i);
    }
  }
  return c;
}

/// A fuzzynav rulebase (JSON, exact). fuzzylite and the resolution variant get
/// what fuzzylite would: the spec written as FLL and read back (fuzzylite's
/// conventions, the resolution fuzzylite reads for an FLL integral defuzzifier
/// without a number).
Case native_case(std::string name, const std::string& file) {
  auto exact = fuzzy::load_json(k_rules / file);
  auto fl = fuzzy::from_fll(fuzzy::to_fll(exact), file);
  return make_case(std::move(name), "rules/" + file, std::move(exact), std::move(fl));
}

/// A fuzzylite example: imported with fuzzylite's conventions and resolution,
/// and with `exact = true` for fuzzynav's exact variant.
Case example_case(std::string name, const std::string& relative) {
  const auto path = k_examples / relative;
  auto exact = fuzzy::load(path, std::nullopt, {.exact = true});
  auto fl = fuzzy::load(path);
  return make_case(std::move(name), "fuzzylite examples/" + relative, std::move(exact),
                   std::move(fl));
}

Case synthetic_case(int inputs, int terms) {
  auto exact = synthetic_spec(inputs, terms);
  auto fl = fuzzy::from_fll(fuzzy::to_fll(exact), exact.name);
  auto name = exact.name;
  return make_case(std::move(name), "generated (benchmarks/cases.cpp)", std::move(exact),
                   std::move(fl));
}

}  // namespace

FlEngine::FlEngine(const std::string& fll, const fuzzy::EngineSpec& spec) {
  engine_.reset(fl::FllImporter().fromString(fll));
  std::string status;
  if (!engine_->isReady(&status)) {
    throw fuzzy::Error("fuzzylite: engine " + spec.name + " not ready: " + status);
  }
  for (const auto& v : spec.inputs) {
    fl::InputVariable* in = engine_->getInputVariable(v.name);
    inputs_.push_back(in);
  }
  for (const auto& v : spec.outputs) {
    fl::OutputVariable* out = engine_->getOutputVariable(v.name);
    outputs_.push_back(out);
  }
}

FlEngine::~FlEngine() = default;

void FlEngine::evaluate(std::span<const double> inputs, std::span<double> outputs) {
  for (std::size_t i = 0; i < inputs_.size(); ++i) inputs_[i]->setValue(inputs[i]);
  engine_->process();
  for (std::size_t o = 0; o < outputs_.size(); ++o) outputs[o] = outputs_[o]->getValue();
}

fuzzy::EngineSpec synthetic_spec(int inputs, int terms) {
  fuzzy::EngineSpec spec;
  spec.name = "synthetic_" + std::to_string(inputs) + "x" + std::to_string(terms);
  spec.description = "generated: full rule grid, evenly spaced triangles";
  const double step = 1.0 / (terms - 1);
  auto partition = [&](const std::string& prefix) {
    std::vector<fuzzy::Term> out;
    for (int t = 0; t < terms; ++t) {
      const double c = t * step;
      fuzzy::Term term;
      term.name = prefix + std::to_string(t);
      term.shape = fuzzy::Shape::triangle;
      term.params = {t == 0 ? 0.0 : c - step, c, t == terms - 1 ? 1.0 : c + step};
      out.push_back(std::move(term));
    }
    return out;
  };
  for (int i = 0; i < inputs; ++i) {
    fuzzy::InputVariable v;
    v.name = "x" + std::to_string(i);
    v.min = 0.0;
    v.max = 1.0;
    v.terms = partition("t");
    spec.inputs.push_back(std::move(v));
  }
  fuzzy::OutputVariable y;
  y.name = "y";
  y.min = 0.0;
  y.max = 1.0;
  y.aggregation = fuzzy::SNorm::maximum;
  y.defuzzifier = fuzzy::Defuzzifier::centroid;
  y.terms = partition("o");
  spec.outputs.push_back(std::move(y));

  fuzzy::RuleBlock block;
  block.name = "grid";
  std::size_t rules = 1;
  for (int i = 0; i < inputs; ++i) rules *= static_cast<std::size_t>(terms);
  for (std::size_t r = 0; r < rules; ++r) {
    std::string text = "if ";
    std::size_t rest = r;
    int sum = 0;
    for (int i = 0; i < inputs; ++i) {
      const auto t = static_cast<int>(rest % static_cast<std::size_t>(terms));
      rest /= static_cast<std::size_t>(terms);
      sum += t;
      if (i > 0) text += " and ";
      text += "x" + std::to_string(i) + " is t" + std::to_string(t);
    }
    const auto out = static_cast<int>(std::lround(static_cast<double>(sum) / inputs));
    text += " then y is o" + std::to_string(out);
    block.rules.push_back(std::move(text));
  }
  spec.rule_blocks.push_back(std::move(block));
  return spec;
}

fuzzy::EngineSpec with_resolution(fuzzy::EngineSpec spec, int resolution) {
  for (auto& o : spec.outputs) {
    if (fuzzy::is_integral(o.defuzzifier)) o.resolution = resolution;
  }
  return spec;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    std::vector<Case> v;
    v.push_back(native_case("uav_avoidance", "uav_avoidance.json"));
    v.push_back(native_case("uav_avoidance_mamdani", "uav_avoidance_mamdani.json"));
    v.push_back(native_case("tipper", "tipper.json"));
    v.push_back(example_case("SimpleDimmer", "mamdani/SimpleDimmer.fll"));
    v.push_back(example_case("ObstacleAvoidance_mamdani", "mamdani/ObstacleAvoidance.fll"));
    v.push_back(example_case("ObstacleAvoidance_tsk", "takagi-sugeno/ObstacleAvoidance.fll"));
    v.push_back(example_case("Laundry", "mamdani/Laundry.fll"));
    v.push_back(synthetic_case(3, 7));
    v.push_back(synthetic_case(5, 5));
    return v;
  }();
  return all;
}

}  // namespace bench
