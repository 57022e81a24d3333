// The run figure (SVG): render_run_svg plans a Figure (what is drawn, the axis limits, the
// layout, legend and caption) and draws it piece by piece.
#include <uav/report.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <locale>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "report_text.hpp"

namespace uav {
namespace {

using detail::escape;
using detail::readable;
using detail::to_chars_string;
using detail::utf8_length;

constexpr double k_pi = std::numbers::pi;
constexpr double k_inf = std::numeric_limits<double>::infinity();

// ---- text and numbers ------------------------------------------------------------------

// Greedy word wrap to lines of at most `width` code points; at most `max_lines` lines, the
// last one ending in an ellipsis when text was dropped.
std::vector<std::string> wrap(std::string_view text, std::size_t width, std::size_t max_lines) {
  std::vector<std::string> lines;
  std::string line;
  bool dropped = false;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\n' || text[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ' && text[j] != '\n' && text[j] != '\t') ++j;
    if (j == i) break;
    const std::string_view word = text.substr(i, j - i);
    i = j;
    if (!line.empty() && utf8_length(line) + 1 + utf8_length(word) > width) {
      if (lines.size() + 1 == max_lines) {
        dropped = true;
        break;
      }
      lines.push_back(line);
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += word;
  }
  if (!line.empty()) {
    if (dropped) line += " \xe2\x80\xa6";
    lines.push_back(line);
  }
  return lines;
}

// A drawing coordinate (px): finite, clamped, two decimals, no trailing zeros, no "-0".
std::string px(double v) {
  if (!std::isfinite(v)) v = 0.0;
  v = std::clamp(v, -1e7, 1e7);
  std::string s = to_chars_string(v, std::chars_format::fixed, 2);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// ---- geometry --------------------------------------------------------------------------

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

double finite_or(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

struct Box {
  double xmin = k_inf, xmax = -k_inf, ymin = k_inf, ymax = -k_inf;
  void add(const Vec2& p) {
    if (!finite(p)) return;
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  void add_disc(const Vec2& c, double r) {
    r = std::max(0.0, finite_or(r, 0.0));
    add(c - Vec2(r, r));
    add(c + Vec2(r, r));
  }
  [[nodiscard]] bool empty() const { return !(xmin <= xmax && ymin <= ymax); }
};

// The body-frame vertices rotated by the pose heading and moved to its position.
std::vector<Vec2> world_polygon(const PolygonShape& shape, const ObstaclePose& pose) {
  const double c = std::cos(pose.heading);
  const double s = std::sin(pose.heading);
  std::vector<Vec2> out;
  out.reserve(shape.vertices.size());
  for (const Vec2& v : shape.vertices) {
    out.emplace_back(pose.position.x() + c * v.x() - s * v.y(),
                     pose.position.y() + s * v.x() + c * v.y());
  }
  return out;
}

/// Distance from `p` to the boundary of `shape` at `pose` (0 inside or on it), ft.
double boundary_distance(const ShapeSpec& shape, const ObstaclePose& pose, const Vec2& p) {
  if (const auto* c = std::get_if<CircleShape>(&shape)) {
    return std::max(0.0, (p - pose.position).norm() - c->radius);
  }
  const auto* poly = std::get_if<PolygonShape>(&shape);
  if (poly == nullptr) return std::numeric_limits<double>::infinity();
  const std::vector<Vec2> v = world_polygon(*poly, pose);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2& a = v[k];
    const Vec2 ab = v[(k + 1) % v.size()] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

// `k` indices spread evenly over [0, n - 1] (n >= 1, k >= 1), both ends included for k >= 2.
std::vector<std::size_t> spread(std::size_t n, std::size_t k) {
  std::vector<std::size_t> idx;
  if (n == 0 || k == 0) return idx;
  if (k == 1) return {(n - 1) / 2};
  for (std::size_t i = 0; i < k; ++i) {
    const double x =
        static_cast<double>(i) * static_cast<double>(n - 1) / static_cast<double>(k - 1);
    idx.push_back(static_cast<std::size_t>(std::lround(x)));
  }
  return idx;
}

// At most `max_points` of `pts`, evenly spaced, first and last kept.
std::vector<Vec2> decimate(const std::vector<Vec2>& pts, std::size_t max_points) {
  if (pts.size() <= max_points) return pts;
  std::vector<Vec2> out;
  for (const std::size_t i : spread(pts.size(), max_points)) out.push_back(pts[i]);
  return out;
}

// The 1-2-5 step nearest above `raw` (> 0).
double nice_step(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double m = norm <= 1.0 ? 1.0 : norm <= 2.0 ? 2.0 : norm <= 5.0 ? 5.0 : 10.0;
  return m * mag;
}

// Tick values k * step within [lo, hi] (at most 200).
std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  const double first = std::ceil(lo / step - 1e-9);
  for (int i = 0; i < 200; ++i) {
    const double v = (first + i) * step;
    if (v > hi + 1e-9 * step) break;
    out.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
  }
  return out;
}

// Ticks of an axis: the 1-2-5 step giving about 85 px between ticks, smaller if that
// leaves fewer than four.
std::vector<double> axis_ticks(double lo, double hi, double scale, double& step) {
  step = nice_step(85.0 / scale);
  std::vector<double> t = ticks(lo, hi, step);
  for (int i = 0; i < 6 && t.size() < 4; ++i) {
    const double mag = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double m = std::round(step / mag);
    step = m <= 1.0 ? 0.5 * mag : m <= 2.0 ? mag : m <= 5.0 ? 2.0 * mag : 5.0 * mag;
    t = ticks(lo, hi, step);
  }
  return t;
}

std::string tick_label(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return readable(v, std::clamp(decimals, 0, 12));
}

// ---- the figure ------------------------------------------------------------------------

// Data (ft) to drawing (px), y up.
struct Frame {
  double xmin = 0.0, ymax = 0.0, scale = 1.0, left = 0.0, top = 0.0;
  [[nodiscard]] double x(double v) const { return left + (v - xmin) * scale; }
  [[nodiscard]] double y(double v) const { return top + (ymax - v) * scale; }
  [[nodiscard]] std::string pt(const Vec2& p) const { return px(x(p.x())) + "," + px(y(p.y())); }
};

std::string points_attr(const Frame& f, const std::vector<Vec2>& pts) {
  std::string s;
  for (const Vec2& p : pts) {
    if (!finite(p)) continue;
    if (!s.empty()) s += ' ';
    s += f.pt(p);
  }
  return s;
}

constexpr const char* k_track_colour = "#1f77b4";
constexpr const char* k_avoid_colour = "#d62728";
constexpr const char* k_rejoin_colour = "#2ca02c";
constexpr const char* k_path_colour = "#7f7f7f";
constexpr const char* k_obstacle_fill = "#f4a9a8";
constexpr const char* k_obstacle_edge = "#a8322d";
constexpr const char* k_sensor_colour = "#9467bd";
constexpr const char* k_safety_colour = "#555555";
constexpr const char* k_closest_colour = "#ff7f0e";
constexpr double k_char_px = 6.6;  // average advance of an 11 px sans-serif glyph

const char* mode_colour(Mode m) {
  switch (m) {
    case Mode::avoid:
      return k_avoid_colour;
    case Mode::rejoin:
      return k_rejoin_colour;
    case Mode::track:
      break;
  }
  return k_track_colour;
}

// The poses of obstacle `i`: the logged ones, or its initial pose when none were logged.
std::vector<ObstaclePose> poses_of(const ScenarioSpec& spec, const Result& result, std::size_t i) {
  if (i < result.obstacle_poses.size() && !result.obstacle_poses[i].empty()) {
    return result.obstacle_poses[i];
  }
  return {ObstaclePose{spec.obstacles[i].position, spec.obstacles[i].heading}};
}

bool moves(const std::vector<ObstaclePose>& poses) {
  const ObstaclePose& p0 = poses.front();
  return std::any_of(poses.begin(), poses.end(), [&p0](const ObstaclePose& p) {
    return (p.position - p0.position).norm() > 1e-9 * (1.0 + p0.position.norm()) ||
           std::abs(wrap_angle(p.heading - p0.heading)) > 1e-12;
  });
}

// The samples that get a sensor footprint.
std::vector<std::size_t> sensor_instants(const Result& result, int count) {
  std::vector<std::size_t> pool;
  for (std::size_t i = 0; i < result.samples.size(); ++i) {
    if (result.samples[i].mode == Mode::avoid) pool.push_back(i);
  }
  if (pool.empty()) {
    for (std::size_t i = 0; i < result.samples.size(); ++i) pool.push_back(i);
  }
  std::vector<std::size_t> out;
  if (count <= 0) return out;
  const std::size_t k = std::min(pool.size(), static_cast<std::size_t>(count));
  for (const std::size_t j : spread(pool.size(), k)) out.push_back(pool[j]);
  return out;
}

struct LegendEntry {
  enum class Kind { line, patch, circle_marker, square_marker, cross_marker, tick_marker };
  Kind kind = Kind::line;
  std::string label;
  std::string colour;
  std::string dash;  // for lines
  double width = 2.0;
};

void draw_swatch(std::ostringstream& o, const LegendEntry& e, double x, double y) {
  using Kind = LegendEntry::Kind;
  switch (e.kind) {
    case Kind::line:
      o << "<line x1=\"" << px(x) << "\" y1=\"" << px(y) << "\" x2=\"" << px(x + 24) << "\" y2=\""
        << px(y) << "\" stroke=\"" << e.colour << "\" stroke-width=\"" << px(e.width) << '"';
      if (!e.dash.empty()) o << " stroke-dasharray=\"" << e.dash << '"';
      o << "/>\n";
      break;
    case Kind::patch:
      o << "<rect x=\"" << px(x + 2) << "\" y=\"" << px(y - 5) << "\" width=\"20\" height=\"10\" "
        << e.colour << "/>\n";
      break;
    case Kind::circle_marker:
      o << "<circle cx=\"" << px(x + 12) << "\" cy=\"" << px(y)
        << "\" r=\"4.5\" fill=\"#ffffff\" stroke=\"#222222\" stroke-width=\"1.5\"/>\n";
      break;
    case Kind::square_marker:
      o << "<rect x=\"" << px(x + 8) << "\" y=\"" << px(y - 4)
        << "\" width=\"8\" height=\"8\" fill=\"#222222\"/>\n";
      break;
    case Kind::tick_marker:
      o << "<circle cx=\"" << px(x + 12) << "\" cy=\"" << px(y)
        << "\" r=\"2.6\" fill=\"#ffffff\" stroke=\"#222222\" stroke-width=\"1.2\"/>\n";
      break;
    case Kind::cross_marker:
      o << "<path d=\"M" << px(x + 7) << ',' << px(y - 5) << " L" << px(x + 17) << ',' << px(y + 5)
        << " M" << px(x + 7) << ',' << px(y + 5) << " L" << px(x + 17) << ',' << px(y - 5)
        << "\" stroke=\"#222222\" stroke-width=\"2\" fill=\"none\"/>\n";
      break;
  }
}

// The caption: the main metrics, in lines of at most `width` code points broken between items.
std::vector<std::string> caption_lines(const ScenarioSpec& spec, const Result& result,
                                       std::size_t width) {
  const Metrics& m = result.metrics;
  std::vector<std::string> items;
  items.push_back(std::string("collision: ") + (m.collision ? "YES" : "no"));
  items.push_back("min clearance " +
                  (std::isinf(m.min_clearance) && m.min_clearance > 0
                       ? std::string("none (no obstacle)")
                       : readable(m.min_clearance) + " ft") +
                  " (safety radius " + readable(spec.safety_radius) + " ft)");
  items.push_back("cross-track RMS " + readable(m.cross_track_rms) + " ft, max " +
                  readable(m.cross_track_max) + " ft");
  items.push_back("time avoiding " + readable(m.time_avoiding) + " s");
  items.push_back("arrival " + (m.arrival_time ? readable(*m.arrival_time) + " s" : "not reached"));
  const std::string sep = " \xc2\xb7 ";
  std::vector<std::string> lines;
  for (const std::string& item : items) {
    if (!lines.empty() && utf8_length(lines.back()) + 3 + item.size() <= width) {
      lines.back() += sep + item;
    } else {
      lines.push_back(item);
    }
  }
  return lines;
}

// The run figure, planned by the constructor (what is drawn, the axis limits, the layout,
// legend and caption) and then drawn piece by piece by svg(). Internal plain data: the members
// are read by the draw_ functions, set only while planning.
struct Figure {
  Figure(const ScenarioSpec& spec_in, const Path& path_in, const Result& result_in,
         const FigureOptions& options_in);
  [[nodiscard]] std::string svg() const;

  struct Placed {
    std::size_t entry;
    double x;
    std::size_t row;
  };

  // What is drawn besides the track, and the data's bounding box.
  void gather();
  [[nodiscard]] Box extent() const;
  // Axis limits (ft) from the bounding box, then the page layout (px), the legend and caption.
  void set_limits(const Box& box);
  void lay_out();
  void build_legend();
  void place_legend();

  void draw_header(std::ostringstream& o) const;
  void draw_titles(std::ostringstream& o) const;
  void draw_grid(std::ostringstream& o) const;
  void draw_sensor_footprints(std::ostringstream& o) const;
  void draw_safety_outlines(std::ostringstream& o) const;
  void draw_outline(std::ostringstream& o, std::size_t i, const ObstaclePose& pose, const char* cls,
                    double fill_opacity, double stroke_opacity,
                    const char* stroke = k_obstacle_edge) const;
  void draw_obstacles(std::ostringstream& o) const;
  void draw_closest_approaches(std::ostringstream& o) const;
  void draw_time_ticks(std::ostringstream& o) const;
  void draw_planned_path(std::ostringstream& o) const;
  void draw_track(std::ostringstream& o) const;
  void draw_markers(std::ostringstream& o) const;
  void draw_axes(std::ostringstream& o) const;
  void draw_legend(std::ostringstream& o) const;
  void draw_caption(std::ostringstream& o) const;

  const ScenarioSpec& spec;
  const Path& path;
  const Result& result;
  const FigureOptions& options;
  const std::vector<Sample>& samples;
  const std::size_t n_obstacles;
  const double safety;

  // gather()
  std::vector<Vec2> planned;
  std::vector<std::vector<ObstaclePose>> poses;
  std::vector<bool> moving;
  double range = 0.0;
  double fov = 0.0;
  bool full_disc = false;
  std::vector<std::size_t> footprints;
  double tick_step = 0.0;                 // s between time marks (0: none)
  std::vector<std::size_t> tick_samples;  // the samples marked
  // set_limits()
  double xspan = 2.0, yspan = 2.0, xmin = -1.0, xmax = 1.0, ymin = -1.0, ymax = 1.0;
  // lay_out()
  double width = 900.0, height = 0.0, left = 72.0, top = 0.0, bottom = 0.0;
  double plot_w = 0.0, plot_h = 0.0, scale = 1.0, xstep = 1.0, ystep = 1.0;
  std::vector<double> xticks, yticks;
  std::string title;
  std::vector<std::string> desc;
  Frame f;
  std::vector<LegendEntry> legend;
  std::vector<Placed> placed;
  std::size_t rows = 1;
  double legend_w = 0.0, legend_top = 0.0, legend_h = 0.0, legend_left = 0.0;
  std::vector<std::string> caption;
  double caption_top = 0.0;
};

Figure::Figure(const ScenarioSpec& spec_in, const Path& path_in, const Result& result_in,
               const FigureOptions& options_in)
    : spec(spec_in),
      path(path_in),
      result(result_in),
      options(options_in),
      samples(result_in.samples),
      n_obstacles(spec_in.obstacles.size()),
      safety(std::max(0.0, finite_or(spec_in.safety_radius, 0.0))) {
  gather();
  set_limits(extent());
  lay_out();
}

std::string Figure::svg() const {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  draw_header(o);
  draw_titles(o);
  draw_grid(o);
  o << "<g clip-path=\"url(#plot-area)\">\n";
  draw_sensor_footprints(o);
  draw_safety_outlines(o);
  draw_obstacles(o);
  draw_closest_approaches(o);
  draw_planned_path(o);
  draw_track(o);
  draw_time_ticks(o);
  draw_markers(o);
  o << "</g>\n";
  draw_axes(o);
  draw_legend(o);
  draw_caption(o);
  o << "</svg>\n";
  return o.str();
}

void Figure::gather() {
  planned = path.outline();
  poses.assign(n_obstacles, {});
  moving.assign(n_obstacles, false);
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    poses[i] = poses_of(spec, result, i);
    moving[i] = moves(poses[i]);
  }
  range = finite_or(spec.sensor.range, 0.0);
  fov = std::clamp(finite_or(spec.sensor.field_of_view, 0.0), 0.0, 2.0 * k_pi);
  full_disc = fov >= 2.0 * k_pi - 1e-9;
  if (range > 0.0 && fov > 0.0) footprints = sensor_instants(result, options.sensor_snapshots);
  // Time marks at multiples of a 1-2-5 step giving about six over the run, the same instants
  // on the UAV's track and on every moving obstacle's trail; none at the start or the end.
  if (samples.size() >= 2 && std::isfinite(samples.back().t - samples.front().t) &&
      samples.back().t > samples.front().t) {
    const double t0 = samples.front().t;
    const double t1 = samples.back().t;
    tick_step = nice_step((t1 - t0) / 6.0);
    std::size_t k = 0;
    for (double T = (std::floor(t0 / tick_step) + 1.0) * tick_step; T < t1 - 1e-9 * tick_step;
         T += tick_step) {
      while (k + 1 < samples.size() && samples[k + 1].t <= T + 1e-9 * tick_step) ++k;
      // The sample nearest T.
      const std::size_t at =
          k + 1 < samples.size() && samples[k + 1].t - T < T - samples[k].t ? k + 1 : k;
      if (tick_samples.empty() || tick_samples.back() != at) tick_samples.push_back(at);
      if (tick_samples.size() > 40) break;
    }
  }
}

Box Figure::extent() const {
  Box box;
  for (const Vec2& p : planned) box.add(p);
  for (const Sample& s : samples) box.add(s.position);
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    const ShapeSpec& shape = spec.obstacles[i].shape;
    if (const auto* c = std::get_if<CircleShape>(&shape)) {
      for (const ObstaclePose& p : poses[i]) box.add_disc(p.position, c->radius);
      box.add_disc(poses[i].front().position, c->radius + safety);
    } else if (const auto* poly = std::get_if<PolygonShape>(&shape)) {
      for (const ObstaclePose& p : poses[i]) {
        for (const Vec2& v : world_polygon(*poly, p)) box.add(v);
      }
      for (const Vec2& v : world_polygon(*poly, poses[i].front())) box.add_disc(v, safety);
    }
  }
  for (const std::size_t i : footprints) {
    const Sample& s = samples[i];
    box.add(s.position);
    if (full_disc) {
      box.add_disc(s.position, range);
      continue;
    }
    for (int j = 0; j <= 32; ++j) {
      const double a = s.course - fov / 2.0 + fov * j / 32.0;
      box.add(s.position + range * Vec2(std::cos(a), std::sin(a)));
    }
  }
  if (box.empty()) box = Box{-1.0, 1.0, -1.0, 1.0};
  return box;
}

void Figure::set_limits(const Box& box) {
  // 5% margin, at least 1 ft, aspect ratio kept within [0.3, 1.2].
  xspan = std::max(box.xmax - box.xmin, 1.0);
  yspan = std::max(box.ymax - box.ymin, 1.0);
  double xmid = 0.5 * (box.xmin + box.xmax);
  double ymid = 0.5 * (box.ymin + box.ymax);
  xspan *= 1.1;
  yspan *= 1.1;
  yspan = std::max(yspan, 0.3 * xspan);
  xspan = std::max(xspan, yspan / 1.2);
  if (!std::isfinite(xspan) || !std::isfinite(yspan) || !std::isfinite(xmid) ||
      !std::isfinite(ymid)) {
    xspan = yspan = 2.0;
    xmid = ymid = 0.0;
  }
  xmin = xmid - 0.5 * xspan;
  xmax = xmid + 0.5 * xspan;
  ymin = ymid - 0.5 * yspan;
  ymax = ymid + 0.5 * yspan;
}

void Figure::lay_out() {
  width = std::clamp(static_cast<double>(options.width), 300.0, 20000.0);
  const double right = 24.0;
  for (int pass = 0; pass < 2; ++pass) {
    scale = (width - left - right) / xspan;
    xticks = axis_ticks(xmin, xmax, scale, xstep);
    yticks = axis_ticks(ymin, ymax, scale, ystep);
    std::size_t longest = 1;
    for (const double v : yticks) longest = std::max(longest, tick_label(v, ystep).size());
    left = 38.0 + static_cast<double>(longest) * k_char_px + 8.0;
  }
  plot_w = width - left - right;
  scale = plot_w / xspan;
  plot_h = yspan * scale;

  // Glyph advances of the 12 px description and the 11.5 px caption, about 0.52 em.
  const auto chars_per_line = [this](double char_px) {
    return static_cast<std::size_t>(std::max(20.0, (width - 40.0) / char_px));
  };
  title = spec.name.empty() ? result.name : spec.name;
  desc = wrap(spec.description, chars_per_line(6.3), 3);
  top = 40.0 + 16.0 * static_cast<double>(desc.size()) + 8.0;
  f = Frame{xmin, ymax, scale, left, top};
  bottom = top + plot_h;

  build_legend();
  place_legend();

  if (options.metrics_caption) caption = caption_lines(spec, result, chars_per_line(6.0));
  caption_top = legend_top + legend_h + 20.0;
  height = caption_top + 15.0 * static_cast<double>(caption.size()) + 6.0;
}

void Figure::build_legend() {
  const bool any_moving = std::any_of(moving.begin(), moving.end(), [](bool b) { return b; });
  legend.clear();
  using Kind = LegendEntry::Kind;
  legend.push_back({Kind::line, "planned path", k_path_colour, "7 5", 1.5});
  legend.push_back({Kind::line, "track", k_track_colour, "", 2.0});
  legend.push_back({Kind::line, "avoid", k_avoid_colour, "", 2.0});
  legend.push_back({Kind::line, "rejoin", k_rejoin_colour, "", 2.0});
  if (n_obstacles > 0) {
    legend.push_back({Kind::patch, "obstacle",
                      std::string("fill=\"") + k_obstacle_fill + "\" stroke=\"" + k_obstacle_edge +
                          "\" stroke-width=\"1\"",
                      "", 1.0});
    if (safety > 0.0) {
      legend.push_back({Kind::line, "safety radius", k_safety_colour, "2 2.5", 1.0});
    }
  }
  if (any_moving) {
    legend.push_back({Kind::patch, "moving obstacle at start",
                      std::string("fill=\"none\" stroke=\"") + k_obstacle_edge +
                          "\" stroke-width=\"1.2\" stroke-dasharray=\"3 2\"",
                      "", 1.0});
    legend.push_back({Kind::line, "obstacle trail", k_obstacle_edge, "5 4", 1.2});
    legend.push_back({Kind::line, "at closest approach", k_closest_colour, "", 1.6});
  }
  if (!footprints.empty()) {
    legend.push_back({Kind::patch, "sensor footprint",
                      std::string("fill=\"") + k_sensor_colour +
                          "\" fill-opacity=\"0.15\" stroke=\"" + k_sensor_colour +
                          "\" stroke-opacity=\"0.6\" stroke-width=\"0.8\"",
                      "", 1.0});
  }
  if (!tick_samples.empty()) {
    legend.push_back(
        {Kind::tick_marker, "every " + tick_label(tick_step, tick_step) + " s", "", "", 1.0});
  }
  if (!samples.empty()) {
    legend.push_back({Kind::circle_marker, "start", "", "", 1.0});
    legend.push_back({Kind::square_marker, "end", "", "", 1.0});
  }
  legend.push_back({Kind::cross_marker, "path end", "", "", 1.0});
}

void Figure::place_legend() {
  const double max_w = plot_w - 16.0;
  double x = 0.0;
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const double w = 30.0 + static_cast<double>(utf8_length(legend[i].label)) * k_char_px;
    if (x > 0.0 && x + w > max_w) {
      ++rows;
      x = 0.0;
    }
    placed.push_back({i, x, rows - 1});
    x += w + 14.0;
    legend_w = std::max(legend_w, x - 14.0);
  }
  legend_top = bottom + 50.0;
  legend_h = 18.0 * static_cast<double>(rows) + 10.0;
  legend_left = left + 0.5 * (plot_w - legend_w - 16.0);
}

void Figure::draw_header(std::ostringstream& o) const {
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << px(width)
    << "\" height=\"" << px(height) << "\" viewBox=\"0 0 " << px(width) << ' ' << px(height)
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  o << "<title>" << escape(title) << "</title>\n";
  o << "<defs>\n<clipPath id=\"plot-area\"><rect x=\"" << px(left) << "\" y=\"" << px(top)
    << "\" width=\"" << px(plot_w) << "\" height=\"" << px(plot_h) << "\"/></clipPath>\n";
  // Safety outlines of polygons: every curve at distance `safety` from an edge or a vertex,
  // masked by the region nearer than that (less a pixel): what remains is the exact outline
  // of the polygon grown by the safety radius, concave polygons included.
  for (std::size_t i = 0; i < n_obstacles && safety > 0.0; ++i) {
    const auto* poly = std::get_if<PolygonShape>(&spec.obstacles[i].shape);
    if (poly == nullptr) continue;
    const double stroke = 2.0 * safety * scale - 1.5;
    o << "<mask id=\"safety-mask-" << i
      << "\" maskUnits=\"userSpaceOnUse\" x=\"0\" y=\"0\" width=\"" << px(width) << "\" height=\""
      << px(height) << "\"><rect x=\"0\" y=\"0\" width=\"" << px(width) << "\" height=\""
      << px(height) << "\" fill=\"#ffffff\"/><polygon points=\""
      << points_attr(f, world_polygon(*poly, poses[i].front())) << "\" fill=\"#000000\"";
    if (stroke > 0.0) {
      o << " stroke=\"#000000\" stroke-width=\"" << px(stroke) << "\" stroke-linejoin=\"round\"";
    }
    o << "/></mask>\n";
  }
  o << "</defs>\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << px(width) << "\" height=\"" << px(height)
    << "\" fill=\"#ffffff\"/>\n";
}

void Figure::draw_titles(std::ostringstream& o) const {
  // Title and description.
  o << "<text x=\"" << px(width / 2) << "\" y=\"26\" text-anchor=\"middle\" font-size=\"16\" "
    << "font-weight=\"bold\" fill=\"#111111\">" << escape(title) << "</text>\n";
  for (std::size_t k = 0; k < desc.size(); ++k) {
    o << "<text x=\"" << px(width / 2) << "\" y=\"" << px(44.0 + 16.0 * static_cast<double>(k))
      << "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#444444\">" << escape(desc[k])
      << "</text>\n";
  }
}

void Figure::draw_grid(std::ostringstream& o) const {
  // Grid.
  o << "<g class=\"grid\" stroke=\"#e6e6e6\" stroke-width=\"0.8\">\n";
  for (const double v : xticks) {
    o << "<line x1=\"" << px(f.x(v)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(f.x(v))
      << "\" y2=\"" << px(bottom) << "\"/>\n";
  }
  for (const double v : yticks) {
    o << "<line x1=\"" << px(left) << "\" y1=\"" << px(f.y(v)) << "\" x2=\"" << px(left + plot_w)
      << "\" y2=\"" << px(f.y(v)) << "\"/>\n";
  }
  o << "</g>\n";
}

void Figure::draw_sensor_footprints(std::ostringstream& o) const {
  // Sensor footprints.
  for (const std::size_t i : footprints) {
    const Sample& s = samples[i];
    if (!finite(s.position)) continue;
    const double cx = f.x(s.position.x());
    const double cy = f.y(s.position.y());
    const double r = range * scale;
    o << "<";
    if (full_disc) {
      o << "circle class=\"sensor\" cx=\"" << px(cx) << "\" cy=\"" << px(cy) << "\" r=\"" << px(r)
        << '"';
    } else {
      const double h = finite_or(s.course, 0.0);
      const double a0 = h - fov / 2.0;
      const double a1 = h + fov / 2.0;
      // y is flipped: counter-clockwise in the data is sweep-flag 0 on the page.
      o << "path class=\"sensor\" d=\"M" << px(cx) << ',' << px(cy) << " L"
        << px(cx + r * std::cos(a0)) << ',' << px(cy - r * std::sin(a0)) << " A" << px(r) << ','
        << px(r) << " 0 " << (fov > k_pi ? 1 : 0) << " 0 " << px(cx + r * std::cos(a1)) << ','
        << px(cy - r * std::sin(a1)) << " Z\"";
    }
    o << " fill=\"" << k_sensor_colour << "\" fill-opacity=\"0.1\" stroke=\"" << k_sensor_colour
      << "\" stroke-opacity=\"0.5\" stroke-width=\"0.8\"/>\n";
  }
}

void Figure::draw_safety_outlines(std::ostringstream& o) const {
  // Safety outlines at the first pose.
  for (std::size_t i = 0; i < n_obstacles && safety > 0.0; ++i) {
    const ShapeSpec& shape = spec.obstacles[i].shape;
    const Vec2 c0 = poses[i].front().position;
    if (const auto* c = std::get_if<CircleShape>(&shape)) {
      if (!finite(c0)) continue;
      o << "<circle class=\"safety\" cx=\"" << px(f.x(c0.x())) << "\" cy=\"" << px(f.y(c0.y()))
        << "\" r=\"" << px((std::max(0.0, finite_or(c->radius, 0.0)) + safety) * scale)
        << "\" fill=\"none\" stroke=\"" << k_safety_colour
        << "\" stroke-width=\"0.9\" stroke-dasharray=\"2 2.5\"/>\n";
      continue;
    }
    const auto* poly = std::get_if<PolygonShape>(&shape);
    if (poly == nullptr) continue;
    const std::vector<Vec2> v = world_polygon(*poly, poses[i].front());
    o << "<g class=\"safety\" mask=\"url(#safety-mask-" << i << ")\" fill=\"none\" stroke=\""
      << k_safety_colour << "\" stroke-width=\"0.9\" stroke-dasharray=\"2 2.5\">\n<path d=\"";
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2& a = v[k];
      const Vec2& b = v[(k + 1) % v.size()];
      const Vec2 d = b - a;
      const double len = d.norm();
      if (!(len > 0.0) || !finite(a) || !finite(b)) continue;
      const Vec2 nrm = Vec2(-d.y(), d.x()) * (safety / len);
      for (const double side : {1.0, -1.0}) {
        o << 'M' << f.pt(a + side * nrm) << " L" << f.pt(b + side * nrm) << ' ';
      }
    }
    o << "\"/>\n";
    for (const Vec2& a : v) {
      if (!finite(a)) continue;
      o << "<circle cx=\"" << px(f.x(a.x())) << "\" cy=\"" << px(f.y(a.y())) << "\" r=\""
        << px(safety * scale) << "\"/>\n";
    }
    o << "</g>\n";
  }
}

void Figure::draw_outline(std::ostringstream& o, std::size_t i, const ObstaclePose& pose,
                          const char* cls, double fill_opacity, double stroke_opacity,
                          const char* stroke) const {
  if (!finite(pose.position)) return;
  const ShapeSpec& shape = spec.obstacles[i].shape;
  if (const auto* c = std::get_if<CircleShape>(&shape)) {
    o << "<circle class=\"" << cls << "\" cx=\"" << px(f.x(pose.position.x())) << "\" cy=\""
      << px(f.y(pose.position.y())) << "\" r=\""
      << px(std::max(0.0, finite_or(c->radius, 0.0)) * scale) << '"';
  } else if (const auto* poly = std::get_if<PolygonShape>(&shape)) {
    o << "<polygon class=\"" << cls << "\" points=\"" << points_attr(f, world_polygon(*poly, pose))
      << '"';
  } else {
    return;
  }
  o << " fill=\"" << k_obstacle_fill << "\" fill-opacity=\"" << px(fill_opacity) << "\" stroke=\""
    << stroke << "\" stroke-opacity=\"" << px(stroke_opacity)
    << "\" stroke-width=\"1.2\" stroke-linejoin=\"round\"/>\n";
}

void Figure::draw_obstacles(std::ostringstream& o) const {
  // Obstacles: trails and ghosts of moving ones, then every initial outline, then final ones.

  for (std::size_t i = 0; i < n_obstacles; ++i) {
    if (!moving[i]) continue;
    std::vector<Vec2> trail;
    trail.reserve(poses[i].size());
    for (const ObstaclePose& p : poses[i]) trail.push_back(p.position);
    const std::string pts = points_attr(f, decimate(trail, 600));
    if (!pts.empty()) {
      o << "<polyline class=\"trail\" points=\"" << pts << "\" fill=\"none\" stroke=\""
        << k_obstacle_edge << "\" stroke-width=\"1.2\" stroke-dasharray=\"5 4\"/>\n";
    }
    const std::size_t k = static_cast<std::size_t>(std::max(0, options.obstacle_snapshots));
    const std::size_t last = poses[i].size() - 1;
    for (std::size_t g = 0; g < k; ++g) {
      const double at =
          static_cast<double>(g + 1) * static_cast<double>(last) / static_cast<double>(k + 1);
      draw_outline(o, i, poses[i][static_cast<std::size_t>(std::lround(at))], "ghost", 0.12, 0.35);
    }
  }
  // A moving obstacle's start pose is hollow and dashed, so that it does not look like a
  // second obstacle.
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    if (moving[i]) {
      o << "<g stroke-dasharray=\"3 2\">";
      draw_outline(o, i, poses[i].front(), "obstacle-start", 0.0, 0.9);
      o << "</g>\n";
    } else {
      draw_outline(o, i, poses[i].front(), "obstacle", 0.85, 1.0);
    }
  }
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    if (moving[i]) draw_outline(o, i, poses[i].back(), "obstacle-final", 0.45, 0.8);
  }
}

void Figure::draw_closest_approaches(std::ostringstream& o) const {
  // Each moving obstacle where it was when the UAV came closest to it, with its direction of
  // travel and a line to the UAV's position at that instant.
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    if (!moving[i]) continue;
    const std::size_t count = std::min(poses[i].size(), samples.size());
    std::size_t best = 0;
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < count; ++k) {
      const double g = boundary_distance(spec.obstacles[i].shape, poses[i][k], samples[k].position);
      if (g < gap) {
        gap = g;
        best = k;
      }
    }
    if (count == 0 || !std::isfinite(gap)) continue;
    const ObstaclePose& at = poses[i][best];
    const Vec2 uav_at = samples[best].position;
    if (!finite(at.position) || !finite(uav_at)) continue;
    o << "<g class=\"closest-approach\" data-obstacle=\"" << i << "\" data-t=\""
      << px(samples[best].t) << "\">\n";
    draw_outline(o, i, at, "closest", 0.0, 1.0, k_closest_colour);
    o << "<line x1=\"" << px(f.x(at.position.x())) << "\" y1=\"" << px(f.y(at.position.y()))
      << "\" x2=\"" << px(f.x(uav_at.x())) << "\" y2=\"" << px(f.y(uav_at.y())) << "\" stroke=\""
      << k_closest_colour << "\" stroke-width=\"1\" stroke-dasharray=\"3 2\"/>\n";
    // Direction of travel: from this pose toward the next one (the previous at the end).
    const std::size_t next = best + 1 < poses[i].size() ? best + 1 : best;
    const std::size_t prev = next == best && best > 0 ? best - 1 : best;
    const Vec2 step = poses[i][next].position - poses[i][prev].position;
    if (step.norm() > 0.0 && finite(step)) {
      const Vec2 u = step.normalized();
      const double len_px = 28.0;
      const double x0 = f.x(at.position.x());
      const double y0 = f.y(at.position.y());
      // Screen y points down: the world direction (ux, uy) is (ux, -uy) on screen.
      const double x1 = x0 + len_px * u.x();
      const double y1 = y0 - len_px * u.y();
      const double ax = -u.x();
      const double ay = u.y();
      const double head = 7.0;
      o << "<line class=\"direction\" x1=\"" << px(x0) << "\" y1=\"" << px(y0) << "\" x2=\""
        << px(x1) << "\" y2=\"" << px(y1) << "\" stroke=\"" << k_closest_colour
        << "\" stroke-width=\"1.6\"/>\n<polygon class=\"direction-head\" points=\"" << px(x1) << ','
        << px(y1) << ' ' << px(x1 + head * (ax * 0.87 - ay * 0.5)) << ','
        << px(y1 + head * (ay * 0.87 + ax * 0.5)) << ' ' << px(x1 + head * (ax * 0.87 + ay * 0.5))
        << ',' << px(y1 + head * (ay * 0.87 - ax * 0.5)) << "\" fill=\"" << k_closest_colour
        << "\"/>\n";
    }
    o << "</g>\n";
  }
}

// Where obstacle `i` is drawn at sample k: a circle's centre, a polygon's vertex mean.
Vec2 obstacle_mark(const ShapeSpec& shape, const ObstaclePose& pose) {
  const auto* poly = std::get_if<PolygonShape>(&shape);
  if (poly == nullptr || poly->vertices.empty()) return pose.position;
  Vec2 sum = Vec2::Zero();
  for (const Vec2& v : world_polygon(*poly, pose)) sum += v;
  return sum / static_cast<double>(poly->vertices.size());
}

void Figure::draw_time_ticks(std::ostringstream& o) const {
  if (tick_samples.empty()) return;
  // A mark and its time, the label beside the mark, to the left of the direction of travel.
  auto mark = [&](const Vec2& p, const Vec2& dir, const char* stroke, const char* cls,
                  std::size_t k) {
    if (!finite(p)) return;
    const double x = f.x(p.x());
    const double y = f.y(p.y());
    const double n = dir.norm();
    const Vec2 u = n > 0.0 && std::isfinite(n) ? Vec2(dir / n) : Vec2(1.0, 0.0);
    // Left of travel in the data is (-uy, ux); the page's y points down.
    const double lx = x - 9.0 * u.y();
    const double ly = y - 9.0 * u.x();
    o << "<circle class=\"" << cls << "\" data-t=\"" << px(samples[k].t) << "\" cx=\"" << px(x)
      << "\" cy=\"" << px(y) << "\" r=\"2.6\" fill=\"#ffffff\" stroke=\"" << stroke
      << "\" stroke-width=\"1.2\"/>\n<text class=\"" << cls << "-label\" x=\"" << px(lx)
      << "\" y=\"" << px(ly + 3.0) << "\" text-anchor=\""
      << (u.y() > 0.3    ? "end"
          : u.y() < -0.3 ? "start"
                         : "middle")
      << "\" font-size=\"9\" fill=\"" << stroke << "\">" << tick_label(samples[k].t, tick_step)
      << " s</text>\n";
  };
  o << "<g class=\"time-ticks\">\n";
  for (const std::size_t k : tick_samples) {
    const std::size_t next = std::min(k + 1, samples.size() - 1);
    const std::size_t prev = next == k && k > 0 ? k - 1 : k;
    mark(samples[k].position, samples[next].position - samples[prev].position, "#222222",
         "time-tick", k);
  }
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    if (!moving[i] || poses[i].size() != samples.size()) continue;
    const ShapeSpec& shape = spec.obstacles[i].shape;
    for (const std::size_t k : tick_samples) {
      const std::size_t next = std::min(k + 1, samples.size() - 1);
      const std::size_t prev = next == k && k > 0 ? k - 1 : k;
      mark(obstacle_mark(shape, poses[i][k]), poses[i][next].position - poses[i][prev].position,
           k_obstacle_edge, "obstacle-time-tick", k);
    }
  }
  o << "</g>\n";
}

void Figure::draw_planned_path(std::ostringstream& o) const {
  // Planned path and its end.
  {
    const std::string pts = points_attr(f, planned);
    if (!pts.empty()) {
      o << "<polyline class=\"path\" points=\"" << pts << "\" fill=\"none\" stroke=\""
        << k_path_colour << "\" stroke-width=\"1.5\" stroke-dasharray=\"7 5\"/>\n";
    }
  }
}

void Figure::draw_track(std::ostringstream& o) const {
  // The UAV track: one polyline per run of a mode, each segment coloured by its first sample.
  for (std::size_t b = 0; b < samples.size();) {
    std::size_t e = b;
    while (e + 1 < samples.size() && samples[e + 1].mode == samples[b].mode) ++e;
    std::vector<Vec2> run;
    for (std::size_t k = b; k <= std::min(e + 1, samples.size() - 1); ++k) {
      run.push_back(samples[k].position);
    }
    const std::string pts = points_attr(f, decimate(run, 2500));
    if (!pts.empty()) {
      o << "<polyline class=\"" << to_string(samples[b].mode) << "\" points=\"" << pts
        << "\" fill=\"none\" stroke=\"" << mode_colour(samples[b].mode)
        << "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
    }
    b = e + 1;
  }
}

void Figure::draw_markers(std::ostringstream& o) const {
  // Markers: path end (a cross), start (open circle), end of the run (filled square).
  const LegendEntry cross{LegendEntry::Kind::cross_marker, "", "", "", 1.0};
  if (const Vec2 g = path.end(); finite(g)) draw_swatch(o, cross, f.x(g.x()) - 12.0, f.y(g.y()));
  if (!samples.empty()) {
    const Vec2& s0 = samples.front().position;
    const Vec2& s1 = samples.back().position;
    if (finite(s0)) {
      o << "<circle class=\"start\" cx=\"" << px(f.x(s0.x())) << "\" cy=\"" << px(f.y(s0.y()))
        << "\" r=\"4.5\" fill=\"#ffffff\" stroke=\"#222222\" stroke-width=\"1.5\"/>\n";
    }
    if (finite(s1)) {
      o << "<rect class=\"end\" x=\"" << px(f.x(s1.x()) - 4.0) << "\" y=\"" << px(f.y(s1.y()) - 4.0)
        << "\" width=\"8\" height=\"8\" fill=\"#222222\"/>\n";
    }
  }
}

void Figure::draw_axes(std::ostringstream& o) const {
  // Axes: frame, ticks, labels, titles.
  o << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(plot_w)
    << "\" height=\"" << px(plot_h) << "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
  o << "<g class=\"ticks\" stroke=\"#333333\" stroke-width=\"1\">\n";
  for (const double v : xticks) {
    o << "<line x1=\"" << px(f.x(v)) << "\" y1=\"" << px(bottom) << "\" x2=\"" << px(f.x(v))
      << "\" y2=\"" << px(bottom + 4) << "\"/>\n";
  }
  for (const double v : yticks) {
    o << "<line x1=\"" << px(left - 4) << "\" y1=\"" << px(f.y(v)) << "\" x2=\"" << px(left)
      << "\" y2=\"" << px(f.y(v)) << "\"/>\n";
  }
  o << "</g>\n<g class=\"xtick-labels\" font-size=\"11\" fill=\"#222222\">\n";
  for (const double v : xticks) {
    o << "<text x=\"" << px(f.x(v)) << "\" y=\"" << px(bottom + 17) << "\" text-anchor=\"middle\">"
      << tick_label(v, xstep) << "</text>\n";
  }
  o << "</g>\n<g class=\"ytick-labels\" font-size=\"11\" fill=\"#222222\">\n";
  for (const double v : yticks) {
    o << "<text x=\"" << px(left - 7) << "\" y=\"" << px(f.y(v) + 4) << "\" text-anchor=\"end\">"
      << tick_label(v, ystep) << "</text>\n";
  }
  o << "</g>\n";
  o << "<text x=\"" << px(left + plot_w / 2) << "\" y=\"" << px(bottom + 36)
    << "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#222222\">x (ft)</text>\n";
  o << "<text transform=\"translate(16," << px(top + plot_h / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\" fill=\"#222222\">y (ft)</text>\n";
}

void Figure::draw_legend(std::ostringstream& o) const {
  // Legend.
  o << "<g class=\"legend\" font-size=\"11\" fill=\"#222222\">\n<rect x=\"" << px(legend_left)
    << "\" y=\"" << px(legend_top) << "\" width=\"" << px(legend_w + 16.0) << "\" height=\""
    << px(legend_h)
    << "\" rx=\"3\" fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#cccccc\" "
       "stroke-width=\"1\"/>\n";
  for (const Placed& p : placed) {
    const double x = legend_left + 8.0 + p.x;
    const double y = legend_top + 14.0 + 18.0 * static_cast<double>(p.row);
    draw_swatch(o, legend[p.entry], x, y);
    o << "<text x=\"" << px(x + 30) << "\" y=\"" << px(y + 4) << "\">"
      << escape(legend[p.entry].label) << "</text>\n";
  }
  o << "</g>\n";
}

void Figure::draw_caption(std::ostringstream& o) const {
  // Caption.
  for (std::size_t k = 0; k < caption.size(); ++k) {
    o << "<text class=\"caption\" x=\"" << px(width / 2) << "\" y=\""
      << px(caption_top + 15.0 * static_cast<double>(k))
      << "\" text-anchor=\"middle\" font-size=\"11.5\" fill=\"#333333\">" << escape(caption[k])
      << "</text>\n";
  }
}

}  // namespace

std::string render_run_svg(const ScenarioSpec& spec, const Path& path, const Result& result,
                           const FigureOptions& options) {
  return Figure(spec, path, result, options).svg();
}

}  // namespace uav
