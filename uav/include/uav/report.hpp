#pragma once

#include <string>
#include <vector>

#include <uav/simulation.hpp>

namespace uav {

/// Options of the run figure.
struct FigureOptions {
  int width = 900;              ///< px; the height follows the data's aspect ratio
  int sensor_snapshots = 4;     ///< sensor footprints drawn at evenly spaced avoid instants
  int obstacle_snapshots = 3;   ///< outlines of moving obstacles along their trail
  bool metrics_caption = true;  ///< a caption with the main metrics under the plot
};

/// The SVG figure of a run: planned path, obstacles (initial outline solid, moving ones with
/// dashed trails and a few ghost outlines), sensor footprints, the UAV track coloured by mode,
/// the safety radius, a legend, axes in feet with equal scale. Self-contained SVG 1.1.
[[nodiscard]] std::string render_run_svg(const ScenarioSpec& spec, const Path& path,
                                         const Result& result, const FigureOptions& options = {});

/// The trajectory as CSV: header `t,x,y,heading,speed,mode,cross_track,nearest`, one row per
/// sample, numbers with 17 significant digits.
[[nodiscard]] std::string trajectory_csv(const Result& result);

/// The metrics as a JSON object (null for absent optionals), with the episodes.
[[nodiscard]] std::string metrics_json(const ScenarioSpec& spec, const Result& result);

/// One HTML page: a metrics table for all runs, each run's figure (as <img src="NAME/figure.svg">)
/// and the extra SVG files given (control surfaces), paths relative to the page.
[[nodiscard]] std::string index_html(const std::vector<ScenarioSpec>& specs,
                                     const std::vector<Result>& results,
                                     const std::vector<std::string>& extra_figures);

}  // namespace uav
