// Control surfaces: one output over a grid of two inputs (fuzzy/surface.hpp).

#include <fuzzy/surface.hpp>

#include <string>

#include <fuzzy/error.hpp>

namespace fuzzy {
namespace {

constexpr std::size_t k_max_steps = 65536;

/// `steps` points from lo to hi, both included exactly.
Eigen::VectorXd grid_axis(double lo, double hi, std::size_t steps) {
  Eigen::VectorXd axis(static_cast<Eigen::Index>(steps));
  const double last = static_cast<double>(steps - 1);
  for (std::size_t i = 0; i < steps; ++i) {
    axis(static_cast<Eigen::Index>(i)) = lo + (hi - lo) * (static_cast<double>(i) / last);
  }
  axis(static_cast<Eigen::Index>(steps - 1)) = hi;
  return axis;
}

}  // namespace

SurfaceGrid surface_grid(const Engine& engine, std::size_t x_input, std::size_t y_input,
                         std::size_t output, std::size_t steps, std::span<const double> fixed,
                         unsigned threads) {
  const std::size_t n_in = engine.input_count();
  const EngineSpec& spec = engine.spec();
  if (x_input >= n_in || y_input >= n_in) {
    throw Error("surface_grid: input index " + std::to_string(x_input >= n_in ? x_input : y_input) +
                " out of range (the engine has " + std::to_string(n_in) + " inputs)");
  }
  if (x_input == y_input) {
    throw Error("surface_grid: x and y are both input '" + spec.inputs[x_input].name +
                "': choose two different inputs");
  }
  if (output >= engine.output_count()) {
    throw Error("surface_grid: output index " + std::to_string(output) +
                " out of range (the engine has " + std::to_string(engine.output_count()) +
                " outputs)");
  }
  if (steps < 2 || steps > k_max_steps) {
    throw Error("surface_grid: steps must be from 2 to " + std::to_string(k_max_steps) + ", got " +
                std::to_string(steps));
  }
  if (!fixed.empty() && fixed.size() != n_in) {
    throw Error("surface_grid: expected " + std::to_string(n_in) + " fixed input values, got " +
                std::to_string(fixed.size()));
  }

  SurfaceGrid grid;
  grid.x_input = x_input;
  grid.y_input = y_input;
  grid.output = output;
  if (fixed.empty()) {
    grid.fixed.resize(n_in);
    for (std::size_t i = 0; i < n_in; ++i) {
      grid.fixed[i] = 0.5 * (spec.inputs[i].min + spec.inputs[i].max);
    }
  } else {
    grid.fixed.assign(fixed.begin(), fixed.end());
  }
  const InputVariable& xv = spec.inputs[x_input];
  const InputVariable& yv = spec.inputs[y_input];
  grid.x = grid_axis(xv.min, xv.max, steps);
  grid.y = grid_axis(yv.min, yv.max, steps);

  // One row per grid point, x varying fastest.
  const auto n = static_cast<Eigen::Index>(steps);
  Eigen::MatrixXd inputs(n * n, static_cast<Eigen::Index>(n_in));
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index r = j * n + i;
      for (std::size_t k = 0; k < n_in; ++k) {
        inputs(r, static_cast<Eigen::Index>(k)) = grid.fixed[k];
      }
      inputs(r, static_cast<Eigen::Index>(x_input)) = grid.x(i);
      inputs(r, static_cast<Eigen::Index>(y_input)) = grid.y(j);
    }
  }
  Eigen::MatrixXd outputs(n * n, static_cast<Eigen::Index>(engine.output_count()));
  engine.evaluate_batch(inputs, outputs, threads);
  grid.values.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      grid.values(j, i) = outputs(j * n + i, static_cast<Eigen::Index>(output));
    }
  }
  return grid;
}

}  // namespace fuzzy
