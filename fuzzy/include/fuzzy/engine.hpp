#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <fuzzy/engine_spec.hpp>
#include <fuzzy/named_inputs.hpp>  // NamedInputs, the name -> index map of front ends

namespace fuzzy {

/// Everything an evaluation computed, for a user debugging a rulebase.
struct Explanation {
  /// One fired-or-not rule.
  struct RuleFiring {
    std::size_t block = 0;   ///< index of its rule block
    std::string text;        ///< the rule (tables expanded)
    double strength = 0.0;   ///< weight x antecedent degree (0 when an input is NaN)
    bool activated = false;  ///< chosen by the block's activation method
  };
  /// One term of an output with the degree it was activated to.
  struct ActivatedTerm {
    std::size_t term = 0;
    double degree = 0.0;
  };
  /// One output's fuzzy result.
  struct OutputSet {
    std::vector<ActivatedTerm> activated;  ///< after the activation method
    std::vector<double> x;                 ///< sample points over the output range
    std::vector<double> membership;        ///< aggregated membership at x
  };

  std::vector<double> inputs;                    ///< after lock_range clamping
  std::vector<std::vector<double>> memberships;  ///< [input][term]; NaN for a NaN input
  std::vector<RuleFiring> rules;
  std::vector<OutputSet> sets;  ///< [output]
  std::vector<double> outputs;
};

/// A compiled, immutable fuzzy inference engine.
///
/// Built once from an `EngineSpec` (validated, rules parsed and resolved,
/// terms compiled), then read-only: every member function is `const` and
/// safe to call from many threads at once on the same object.
///
/// Semantics of `evaluate`:
/// - inputs are in the order of `spec().inputs`; outputs in that of
///   `spec().outputs`;
/// - an input with `lock_range` is clamped to its range first;
/// - a rule whose antecedent mentions a NaN input does not fire;
/// - an output for which no rule fires (or whose aggregated set is empty)
///   takes its `default_value` (NaN when not declared);
/// - an output with `lock_range` is clamped to its range.
class Engine {
 public:
  /// Validates and compiles. @throws Error (located message) when invalid.
  explicit Engine(EngineSpec spec);
  ~Engine();
  Engine(const Engine&);
  Engine& operator=(const Engine&);
  Engine(Engine&&) noexcept;
  Engine& operator=(Engine&&) noexcept;

  /// The spec this engine was compiled from.
  [[nodiscard]] const EngineSpec& spec() const noexcept;
  [[nodiscard]] std::size_t input_count() const noexcept;
  [[nodiscard]] std::size_t output_count() const noexcept;
  /// The names of the inputs / outputs, in the order of `evaluate` (allocates).
  [[nodiscard]] std::vector<std::string> input_names() const;
  [[nodiscard]] std::vector<std::string> output_names() const;
  /// Index of the input/output called `name`, or nothing.
  [[nodiscard]] std::optional<std::size_t> input_index(std::string_view name) const noexcept;
  [[nodiscard]] std::optional<std::size_t> output_index(std::string_view name) const noexcept;
  /// "Mamdani", "Larsen", "Takagi-Sugeno", "Tsukamoto" or "hybrid".
  [[nodiscard]] const std::string& type() const noexcept;

  /// Evaluates one sample. `inputs.size()` must be `input_count()` and
  /// `outputs.size()` `output_count()` (otherwise the outputs are set to NaN).
  /// Never throws and performs no heap allocation (engines needing more than
  /// 32 KiB of scratch use one buffer per thread, allocated on its first call).
  void evaluate(std::span<const double> inputs, std::span<double> outputs) const noexcept;
  /// fuzzylite's `lock-previous`, with the state kept by the caller: as
  /// `evaluate(inputs, outputs)`, except that an output with `lock_previous`
  /// for which no rule fires takes `previous[o]` (when it is not NaN) instead
  /// of its default. Pass the outputs of the previous call (NaN at first);
  /// `previous` may be the same array as `outputs`. Never throws, no allocation.
  void evaluate(std::span<const double> inputs, std::span<const double> previous,
                std::span<double> outputs) const noexcept;
  /// Convenience: returns the outputs (allocates the returned vector).
  [[nodiscard]] std::vector<double> evaluate(std::span<const double> inputs) const;

  /// Evaluates every row of `inputs` (n x input_count) into the rows of
  /// `outputs` (n x output_count), splitting the rows among `threads`
  /// threads (0 = hardware concurrency). @throws Error on a shape mismatch.
  void evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                      Eigen::Ref<Eigen::MatrixXd> outputs, unsigned threads = 1) const;
  /// Convenience: allocates and returns the n x output_count result.
  [[nodiscard]] Eigen::MatrixXd evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                                               unsigned threads = 1) const;

  /// Evaluates one sample and reports every intermediate quantity.
  /// `samples` is the number of points of each aggregated set reported.
  [[nodiscard]] Explanation explain(std::span<const double> inputs,
                                    std::size_t samples = 101) const;

  /// The membership of `x` in term `term` of input `input` (compiled form).
  [[nodiscard]] double input_membership(std::size_t input, std::size_t term,
                                        double x) const noexcept;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace fuzzy
