#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include <fuzzy/engine.hpp>

namespace fuzzy {

/// One output of an engine evaluated over a grid of two of its inputs: a control
/// surface, as `fuzzy surface` prints and plots it.
///
/// Class invariant: `values` is `y.size()` x `x.size()`; `fixed` has one entry per input.
struct SurfaceGrid {
  std::size_t x_input = 0;  ///< the input along the horizontal axis
  std::size_t y_input = 0;  ///< the input along the vertical axis
  std::size_t output = 0;   ///< the output evaluated
  /// The x input's grid points, from its range's min to its max, both ends exact.
  Eigen::VectorXd x;
  /// The y input's grid points, likewise.
  Eigen::VectorXd y;
  /// The value every other input is held at, in input order (the entries of
  /// `x_input` and `y_input` are not used).
  std::vector<double> fixed;
  /// `values(j, i)` is the output at `x(i)`, `y(j)` (rows follow y, as matplotlib's
  /// `Z[y, x]`): NaN where no rule fires and the output declares no default.
  Eigen::MatrixXd values;
};

/// Evaluates output `output` of `engine` on a `steps` x `steps` grid spanning the
/// ranges of inputs `x_input` and `y_input`: point k of an axis is
/// `min + (max - min) * (k / (steps - 1))`, the last one `max` exactly. Every other
/// input is held at `fixed[k]` or, when `fixed` is empty, at the midpoint of its range.
/// The grid is evaluated as one `evaluate_batch` on `threads` threads (0 = hardware
/// concurrency); the values do not depend on `threads`.
/// @throws Error when an index is out of range, `x_input == y_input`, `steps` is
///         outside [2, 65536], or `fixed` is neither empty nor `input_count()` long.
[[nodiscard]] SurfaceGrid surface_grid(const Engine& engine, std::size_t x_input,
                                       std::size_t y_input, std::size_t output,
                                       std::size_t steps = 41, std::span<const double> fixed = {},
                                       unsigned threads = 1);

}  // namespace fuzzy
