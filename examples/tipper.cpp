// Loads the tipper rulebase, evaluates it, and builds a small engine in code.
// Compiled and run by the tests (ctest -R example_tipper); the README shows it.

#include <cmath>
#include <cstdio>
#include <vector>

#include <fuzzy/fuzzy.hpp>

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : FUZZYNAV_RULES_DIR "/tipper.json";
  try {
    // 1. From a JSON rulebase: load (validated), compile once, evaluate many times.
    const fuzzy::Engine tipper(fuzzy::load_json(path));
    const std::vector<double> tip =
        tipper.evaluate(std::vector<double>{3.0, 8.0});  // service, food
    std::printf("service=3 food=8 -> tip=%.6f tip_tsk=%.6f\n", tip[0], tip[1]);

    // 2. Built in code: one input, one Mamdani output, two rules.
    fuzzy::EngineSpec spec;
    spec.name = "heater";
    fuzzy::InputVariable temp;
    temp.name = "temp";
    temp.min = 0;
    temp.max = 30;
    temp.terms = {{"cold", fuzzy::Shape::ramp, {20, 5}}, {"warm", fuzzy::Shape::ramp, {10, 25}}};
    fuzzy::OutputVariable power;
    power.name = "power";
    power.min = 0;
    power.max = 100;
    power.terms = {{"low", fuzzy::Shape::triangle, {0, 0, 50}},
                   {"high", fuzzy::Shape::triangle, {50, 100, 100}}};
    fuzzy::RuleBlock rules;
    rules.rules = {"if temp is cold then power is high", "if temp is warm then power is low"};
    spec.inputs = {temp};
    spec.outputs = {power};
    spec.rule_blocks = {rules};
    const fuzzy::Engine heater(spec);

    // 3. Batch: rows are samples; two threads share the one immutable engine.
    Eigen::MatrixXd samples(3, 1);
    samples << 5.0, 15.0, 25.0;
    const Eigen::MatrixXd out = heater.evaluate_batch(samples, 2);
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
      std::printf("temp=%4.1f -> power=%.6f\n", samples(i, 0), out(i, 0));
    }
    // Symmetric rules around 15 degrees: both fire at 1/3, the centroid is 50.
    return std::abs(out(1, 0) - 50.0) < 1e-9 && std::isfinite(tip[0]) ? 0 : 1;
  } catch (const fuzzy::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
