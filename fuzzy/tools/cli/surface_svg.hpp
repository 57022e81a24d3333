#pragma once

// The SVG picture of a control surface that `fuzzy surface --svg` writes.

#include <cstddef>
#include <string>

#include <Eigen/Core>

namespace fuzzy_cli {

/// What a surface plot shows.
struct Surface {
  std::string title;
  std::string subtitle;  ///< the fixed inputs
  std::string x_name, y_name, output_name;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::size_t steps = 0;
  Eigen::MatrixXd values;  ///< steps x steps: (j, i) at the i-th x and the j-th y
};

/// A self-contained SVG: the heat map (viridis colours, non-finite cells grey and
/// hatched), axes with the input names and ranges, and a colour bar with the minimum
/// and maximum.
std::string render_svg(const Surface& s);

}  // namespace fuzzy_cli
