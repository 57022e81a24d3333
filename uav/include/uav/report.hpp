#pragma once

#include <string>
#include <vector>

#include <uav/simulation.hpp>

namespace fuzzy {
class Engine;
}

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

/// Options of the replay page.
struct ReplayOptions {
  /// s between the samples kept outside avoid mode (every sample when <= the run's step) ...
  double frame_interval = 0.1;
  /// ... and in avoid mode, where the rules act, s.
  double avoid_frame_interval = 0.04;
  int width = 760;  ///< px of the scene; its height follows the data's aspect ratio
  /// Class invariant: both intervals >= 0 and finite, width in [200, 4000]; uav::Error else.
  void validate() const;
};

/// The interactive replay of a run: one self-contained HTML page (inline SVG, CSS and a small
/// script; nothing fetched, works from file://) with a time slider and a play button. At the
/// slider's time it draws the UAV, every obstacle (moving ones interpolated between the kept
/// samples) and the sensor sector, and shows the mode, the rules' inputs d and alpha
/// (Sample::rule_d, rule_alpha), the heading change commanded and the rule tables of `rules`
/// (the paper's Tables 1 and 2 for uav_avoidance.json) with each cell shaded by its firing
/// strength, computed with fuzzy::Engine::explain. The data is embedded as JSON
/// (<script type="application/json" id="replay-data">), decimated as `options` say.
/// `rules`: the avoider's rulebase; nullptr: for a fuzzy scenario the one at spec.rulebase is
/// loaded (fuzzy::Error when it cannot be), other avoiders have no rule tables. The page reads
/// `?t=SECONDS` (start there) and `?play=1` (start playing) from its URL.
[[nodiscard]] std::string replay_html(const ScenarioSpec& spec, const Path& path,
                                      const Result& result, const fuzzy::Engine* rules = nullptr,
                                      const ReplayOptions& options = {});

/// An extra figure of the index page: a path relative to the page and what it shows.
struct IndexFigure {
  std::string path;
  std::string caption;  ///< empty: the path is the caption
};

/// One HTML page: a metrics table for all runs (units in the header), each run's figure (as
/// <img src="NAME/figure.svg">, which carries the scenario's description) with links to its
/// replay (NAME/replay.html), trajectory.csv and metrics.json, and the extra SVG files given
/// (control surfaces) with their captions, paths relative to the page.
[[nodiscard]] std::string index_html(const std::vector<ScenarioSpec>& specs,
                                     const std::vector<Result>& results,
                                     const std::vector<IndexFigure>& extra_figures);

}  // namespace uav
