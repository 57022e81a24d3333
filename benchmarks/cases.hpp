#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <fuzzy/engine.hpp>
#include <fuzzy/engine_spec.hpp>

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
}  // namespace fl

namespace bench {

/// Number of pseudo-random input samples per engine (a power of two: the
/// benchmark loops cycle through them with a mask).
inline constexpr std::size_t k_samples = 1024;
/// The fixed seed of the input samples.
inline constexpr unsigned long long k_seed = 20261214ULL;

/// A fuzzylite 6 engine read from FLL text, with its variables looked up once.
class FlEngine {
 public:
  /// Reads `fll` with fl::FllImporter; inputs and outputs are matched by name
  /// to `spec` so that values go in and come out in the spec's order.
  FlEngine(const std::string& fll, const fuzzy::EngineSpec& spec);
  ~FlEngine();
  FlEngine(const FlEngine&) = delete;
  FlEngine& operator=(const FlEngine&) = delete;

  /// Sets the inputs, processes, reads the outputs.
  void evaluate(std::span<const double> inputs, std::span<double> outputs);

 private:
  std::unique_ptr<fl::Engine> engine_;
  std::vector<fl::InputVariable*> inputs_;
  std::vector<fl::OutputVariable*> outputs_;
};

/// One engine benchmarked three ways on the same inputs.
struct Case {
  std::string name;         ///< e.g. "SimpleDimmer"
  std::string kind;         ///< "Mamdani", "Takagi-Sugeno", "hybrid", ... (fuzzy::Engine::type)
  std::string source;       ///< where the spec came from
  std::size_t rules = 0;    ///< rules (tables expanded)
  fuzzy::EngineSpec exact;  ///< fuzzynav's conventions, exact defuzzifiers
  fuzzy::EngineSpec fl;     ///< fuzzylite's conventions and resolution
  std::string fll;          ///< to_fll(fl): what fuzzylite reads
  std::shared_ptr<fuzzy::Engine> exact_engine;
  std::shared_ptr<fuzzy::Engine> fl_engine;
  std::shared_ptr<FlEngine> fuzzylite;
  Eigen::MatrixXd inputs;               ///< k_samples x input_count, uniform over the ranges
  std::vector<double> inputs_rowmajor;  ///< the same, row by row
};

/// The engines of issue #6: uav_avoidance (singleton and Mamdani), tipper,
/// fuzzylite's SimpleDimmer, ObstacleAvoidance (Mamdani, Takagi-Sugeno) and
/// Laundry, and the synthetic 3x7 (343 rules) and 5x5 (3125 rules) engines.
/// Built once, on first use. @throws fuzzy::Error when a file is missing.
const std::vector<Case>& cases();

/// A Mamdani engine of `inputs` inputs with `terms` evenly spaced triangles
/// each (shoulders at the ends), one output with `terms` triangles, and the
/// full grid of terms^inputs rules mapping to the rounded mean term index.
fuzzy::EngineSpec synthetic_spec(int inputs, int terms);

/// `spec` with every integral defuzzifier sampled at `resolution`.
fuzzy::EngineSpec with_resolution(fuzzy::EngineSpec spec, int resolution);

}  // namespace bench
