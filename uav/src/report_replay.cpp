// The interactive replay of a run: one self-contained HTML page (the data as JSON, the scene
// as inline SVG, a small inline script that moves the UAV and the obstacles and shades the
// rule tables at the slider's time).
#include <uav/report.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <locale>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <fuzzy/engine.hpp>
#include <fuzzy/json.hpp>
#include <nlohmann/json.hpp>
#include <uav/error.hpp>

#include "report_text.hpp"

namespace uav {
namespace {

using detail::escape;
using detail::readable;
using detail::sanitize_utf8;
using detail::to_chars_string;
using nlohmann::json;

constexpr double k_pi = std::numbers::pi;
constexpr double k_inf = std::numeric_limits<double>::infinity();
constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t k_path_points = 400;
constexpr std::size_t k_track_points = 1500;  // of the background track, all modes together

// `v` rounded to `decimals` places, null when not finite (JSON has no NaN).
json rounded(double v, int decimals) {
  if (!std::isfinite(v)) return nullptr;
  if (std::abs(v) >= 1e12) return v;
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no -0
}

// `v` to `digits` significant digits, null when not finite (the rules' inputs: an alpha of
// 1e-9, just off the nose, must not become 0, where both PH and NH are 1).
json significant(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  return std::stod(to_chars_string(v, std::chars_format::general, digits));
}

// A drawing coordinate (px) for an SVG attribute: finite, clamped, two decimals at most.
std::string px(double v) {
  if (!std::isfinite(v)) v = 0.0;
  v = std::clamp(v, -1e7, 1e7);
  std::string s = to_chars_string(v, std::chars_format::fixed, 2);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// ---- which samples become frames ---------------------------------------------------------

// The samples kept: the first and the last, the first of every stretch of one mode, and then
// one every frame_interval (avoid_frame_interval in avoid mode).
std::vector<std::size_t> kept_samples(const std::vector<Sample>& samples,
                                      const ReplayOptions& options) {
  std::vector<std::size_t> keep;
  double next = -k_inf;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    const bool edge = k == 0 || k + 1 == samples.size() || s.mode != samples[k - 1].mode;
    const double slack = 1e-9 * std::max(1.0, std::abs(s.t));
    if (edge || !(s.t < next - slack)) {
      keep.push_back(k);
      next = s.t + (s.mode == Mode::avoid ? options.avoid_frame_interval : options.frame_interval);
    }
  }
  return keep;
}

// ---- the rule tables ---------------------------------------------------------------------

// The tables of `engine` indexed by d and alpha (either way round), each cell with the index of
// its rule in Explanation::rules; the rule texts; and the input indices of d and alpha.
struct RuleTables {
  json tables = json::array();
  std::vector<std::string> texts;
  std::vector<std::string> outputs;
  std::vector<std::string> units;  // per output, with a leading space, or empty
  std::size_t d = 0, alpha = 0;
  bool usable = false;
};

RuleTables rule_tables(const fuzzy::Engine& engine) {
  RuleTables out;
  const std::optional<std::size_t> d = engine.input_index("d");
  const std::optional<std::size_t> alpha = engine.input_index("alpha");
  if (!d || !alpha) return out;
  out.d = *d;
  out.alpha = *alpha;
  out.usable = true;
  const std::vector<double> none(engine.input_count(), k_nan);
  const fuzzy::Explanation ex = engine.explain(none, 0);
  // Rule index by (block, text): a table's rules carry the texts RuleTable::to_rules gives.
  std::map<std::pair<std::size_t, std::string>, std::size_t> index;
  for (std::size_t r = 0; r < ex.rules.size(); ++r) {
    out.texts.push_back(ex.rules[r].text);
    index.emplace(std::make_pair(ex.rules[r].block, ex.rules[r].text), r);
  }
  for (const fuzzy::OutputVariable& o : engine.spec().outputs) {
    out.outputs.push_back(o.name);
    // The avoider's outputs (docs/uav.md); other outputs are shown without a unit.
    out.units.emplace_back(o.name == "v" ? " ft/s" : o.name == "dtheta" ? " rad" : "");
  }
  const std::vector<fuzzy::RuleBlock>& blocks = engine.spec().rule_blocks;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (const fuzzy::RuleTable& table : blocks[b].tables) {
      const bool by_d_alpha = (table.rows == "d" && table.columns == "alpha") ||
                              (table.rows == "alpha" && table.columns == "d");
      if (!by_d_alpha) continue;
      const std::vector<std::string> texts = table.to_rules();
      std::size_t next = 0;
      json cells = json::array();
      json rules = json::array();
      for (std::size_t r = 0; r < table.cells.size() && r < table.row_terms.size(); ++r) {
        json cell_row = json::array();
        json rule_row = json::array();
        for (std::size_t c = 0; c < table.cells[r].size() && c < table.column_terms.size(); ++c) {
          const std::string& cell = table.cells[r][c];
          cell_row.push_back(sanitize_utf8(cell));
          if (cell.empty() || next >= texts.size()) {
            rule_row.push_back(nullptr);
            continue;
          }
          const auto it = index.find({b, texts[next++]});
          if (it == index.end()) {
            rule_row.push_back(nullptr);
          } else {
            rule_row.push_back(it->second);
          }
        }
        cells.push_back(std::move(cell_row));
        rules.push_back(std::move(rule_row));
      }
      std::string title = table.output + ": rows " + table.rows + ", columns " + table.columns;
      if (table.output == "v") title = "Table 1 (speed v): rows " + table.rows;
      if (table.output == "dtheta") title = "Table 2 (heading change dtheta): rows " + table.rows;
      if (table.output == "v" || table.output == "dtheta") title += ", columns " + table.columns;
      json row_terms = json::array();
      json column_terms = json::array();
      for (const std::string& t : table.row_terms) row_terms.push_back(sanitize_utf8(t));
      for (const std::string& t : table.column_terms) column_terms.push_back(sanitize_utf8(t));
      out.tables.push_back({{"title", sanitize_utf8(title)},
                            {"output", sanitize_utf8(table.output)},
                            {"rows", sanitize_utf8(table.rows)},
                            {"columns", sanitize_utf8(table.columns)},
                            {"row_terms", std::move(row_terms)},
                            {"column_terms", std::move(column_terms)},
                            {"cells", std::move(cells)},
                            {"rules", std::move(rules)}});
    }
  }
  return out;
}

// ---- the scene ---------------------------------------------------------------------------

// Data (ft) to page (px), y up.
struct View {
  double xmin = 0.0, ymax = 0.0, scale = 1.0, left = 0.0, top = 0.0, width = 0.0, height = 0.0;
  [[nodiscard]] double x(double v) const { return left + (v - xmin) * scale; }
  [[nodiscard]] double y(double v) const { return top + (ymax - v) * scale; }
  [[nodiscard]] std::string pt(const Vec2& p) const { return px(x(p.x())) + "," + px(y(p.y())); }
};

double shape_reach(const ShapeSpec& shape) {
  if (const auto* c = std::get_if<CircleShape>(&shape)) return std::max(0.0, c->radius);
  double r = 0.0;
  if (const auto* p = std::get_if<PolygonShape>(&shape)) {
    for (const Vec2& v : p->vertices) r = std::max(r, v.norm());
  }
  return r;
}

View make_view(const ScenarioSpec& spec, const std::vector<Vec2>& planned, const Result& result,
               int width) {
  double xmin = k_inf, xmax = -k_inf, ymin = k_inf, ymax = -k_inf;
  auto add = [&](const Vec2& p, double r) {
    if (!finite(p) || !std::isfinite(r)) return;
    xmin = std::min(xmin, p.x() - r);
    xmax = std::max(xmax, p.x() + r);
    ymin = std::min(ymin, p.y() - r);
    ymax = std::max(ymax, p.y() + r);
  };
  for (const Vec2& p : planned) add(p, 0.0);
  for (const Sample& s : result.samples) add(s.position, 0.0);
  for (std::size_t i = 0; i < spec.obstacles.size(); ++i) {
    const double r = shape_reach(spec.obstacles[i].shape);
    add(spec.obstacles[i].position, r);
    if (i < result.obstacle_poses.size()) {
      for (const ObstaclePose& p : result.obstacle_poses[i]) add(p.position, r);
    }
  }
  if (!(xmin <= xmax && ymin <= ymax)) {
    xmin = ymin = -1.0;
    xmax = ymax = 1.0;
  }
  const double span = std::max({xmax - xmin, ymax - ymin, 1.0});
  const double pad = 0.04 * span;
  xmin -= pad;
  xmax += pad;
  ymin -= pad;
  ymax += pad;
  View v;
  const double margin = 10.0;
  v.width = static_cast<double>(width);
  v.scale = (v.width - 2.0 * margin) / std::max(xmax - xmin, 1e-9);
  const double max_height = 0.8 * v.width;
  if ((ymax - ymin) * v.scale + 2.0 * margin > max_height) {
    v.scale = (max_height - 2.0 * margin) / (ymax - ymin);
  }
  v.height = (ymax - ymin) * v.scale + 2.0 * margin;
  v.left = margin + 0.5 * ((v.width - 2.0 * margin) - (xmax - xmin) * v.scale);
  v.top = margin;
  v.xmin = xmin;
  v.ymax = ymax;
  return v;
}

constexpr const char* k_mode_colours[] = {"#1f77b4", "#d62728", "#2ca02c"};  // track avoid rejoin

const char* mode_colour(Mode m) { return k_mode_colours[static_cast<std::size_t>(m) % 3]; }

// An obstacle's outline in its own frame, scaled to px and with y flipped: placed on the page
// by translate(x, y) rotate(-heading in degrees).
std::string local_shape(const ShapeSpec& shape, double scale, const std::string& attributes) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  if (const auto* c = std::get_if<CircleShape>(&shape)) {
    o << "<circle cx=\"0\" cy=\"0\" r=\"" << px(std::max(0.0, c->radius) * scale) << "\" "
      << attributes << "/>";
  } else if (const auto* p = std::get_if<PolygonShape>(&shape)) {
    o << "<polygon points=\"";
    for (std::size_t k = 0; k < p->vertices.size(); ++k) {
      o << (k ? " " : "") << px(p->vertices[k].x() * scale) << ','
        << px(-p->vertices[k].y() * scale);
    }
    o << "\" " << attributes << "/>";
  }
  return o.str();
}

std::string placement(const View& v, const ObstaclePose& pose) {
  return "translate(" + px(v.x(pose.position.x())) + "," + px(v.y(pose.position.y())) +
         ") rotate(" + px(-pose.heading * 180.0 / k_pi) + ")";
}

bool moves(const std::vector<ObstaclePose>& poses) {
  if (poses.empty()) return false;
  const ObstaclePose& p0 = poses.front();
  return std::any_of(poses.begin(), poses.end(), [&p0](const ObstaclePose& p) {
    return (p.position - p0.position).norm() > 1e-9 * (1.0 + p0.position.norm()) ||
           std::abs(wrap_angle(p.heading - p0.heading)) > 1e-12;
  });
}

std::string polyline(const View& v, const std::vector<Vec2>& pts) {
  std::string s;
  for (const Vec2& p : pts) {
    if (!finite(p)) continue;
    if (!s.empty()) s += ' ';
    s += v.pt(p);
  }
  return s;
}

// The scene: background (path, track by mode, trails, start poses) drawn once, and the moving
// parts (ids uav, sensor, turn, obstacle-N) that the script places.
std::string scene_svg(const ScenarioSpec& spec, const std::vector<Vec2>& planned,
                      const Result& result, const std::vector<std::vector<ObstaclePose>>& poses,
                      const std::vector<bool>& moving, const View& v) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o << "<svg id=\"scene\" viewBox=\"0 0 " << px(v.width) << ' ' << px(v.height) << "\" width=\""
    << px(v.width) << "\" height=\"" << px(v.height)
    << "\" role=\"img\" aria-label=\"the run at the slider's time\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << px(v.width) << "\" height=\"" << px(v.height)
    << "\" fill=\"#ffffff\"/>\n";
  if (const std::string pts = polyline(v, planned); !pts.empty()) {
    o << "<polyline class=\"path\" points=\"" << pts
      << "\" fill=\"none\" stroke=\"#7f7f7f\" stroke-width=\"1.5\" stroke-dasharray=\"7 5\"/>\n";
  }
  // The whole track, faint, one polyline per stretch of a mode.
  const std::vector<Sample>& samples = result.samples;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / k_track_points);
  for (std::size_t b = 0; b < samples.size();) {
    std::size_t e = b;
    while (e + 1 < samples.size() && samples[e + 1].mode == samples[b].mode) ++e;
    std::vector<Vec2> run;
    const std::size_t last = std::min(e + 1, samples.size() - 1);
    for (std::size_t k = b; k < last; k += stride) run.push_back(samples[k].position);
    run.push_back(samples[last].position);
    o << "<polyline class=\"track " << to_string(samples[b].mode) << "\" points=\""
      << polyline(v, run) << "\" fill=\"none\" stroke=\"" << mode_colour(samples[b].mode)
      << "\" stroke-opacity=\"0.45\" stroke-width=\"2\" stroke-linejoin=\"round\"/>\n";
    b = e + 1;
  }
  for (std::size_t i = 0; i < spec.obstacles.size(); ++i) {
    const ShapeSpec& shape = spec.obstacles[i].shape;
    if (moving[i]) {
      std::vector<Vec2> trail;
      const std::size_t step = std::max<std::size_t>(1, poses[i].size() / 600);
      for (std::size_t k = 0; k < poses[i].size(); k += step) trail.push_back(poses[i][k].position);
      trail.push_back(poses[i].back().position);
      o << "<polyline class=\"trail\" points=\"" << polyline(v, trail)
        << "\" fill=\"none\" stroke=\"#a8322d\" stroke-opacity=\"0.5\" stroke-width=\"1\" "
           "stroke-dasharray=\"4 4\"/>\n";
      // The start pose hollow, so a mover never looks like two obstacles.
      o << "<g class=\"start-pose\" transform=\"" << placement(v, poses[i].front()) << "\">"
        << local_shape(shape, v.scale,
                       "fill=\"none\" stroke=\"#a8322d\" stroke-opacity=\"0.6\" "
                       "stroke-width=\"1\" stroke-dasharray=\"3 2\"")
        << "</g>\n";
    }
    o << "<g id=\"obstacle-" << i << "\" class=\"obstacle" << (moving[i] ? " moving" : "")
      << "\" transform=\"" << placement(v, poses[i].front()) << "\">"
      << local_shape(shape, v.scale,
                     "fill=\"#f4a9a8\" fill-opacity=\"0.85\" stroke=\"#a8322d\" "
                     "stroke-width=\"1.2\" stroke-linejoin=\"round\"")
      << "</g>\n";
  }
  // The UAV with its sensor sector and the commanded heading change, in its own frame (x along
  // the course, y flipped as on the page).
  const double r = std::max(0.0, spec.sensor.range) * v.scale;
  const double fov = std::clamp(spec.sensor.field_of_view, 0.0, 2.0 * k_pi);
  o << "<g id=\"uav\" transform=\"translate(0,0)\">\n";
  if (fov >= 2.0 * k_pi - 1e-12) {
    o << "<circle id=\"sensor\" cx=\"0\" cy=\"0\" r=\"" << px(r) << '"';
  } else {
    const double a = fov / 2.0;
    o << "<path id=\"sensor\" d=\"M0,0 L" << px(r * std::cos(a)) << ',' << px(r * std::sin(a))
      << " A" << px(r) << ',' << px(r) << " 0 " << (fov > k_pi ? 1 : 0) << " 0 "
      << px(r * std::cos(a)) << ',' << px(-r * std::sin(a)) << " Z\"";
  }
  o << " fill=\"#9467bd\" fill-opacity=\"0.1\" stroke=\"#9467bd\" stroke-opacity=\"0.6\" "
       "stroke-width=\"0.8\"/>\n"
    << "<line id=\"turn\" x1=\"0\" y1=\"0\" x2=\"0\" y2=\"0\" stroke=\"#ff7f0e\" "
       "stroke-width=\"2.5\" stroke-linecap=\"round\"/>\n"
    << "<polygon id=\"uav-body\" points=\"11,0 -7,-6 -3,0 -7,6\" fill=\"#222222\" "
       "stroke=\"#ffffff\" stroke-width=\"0.8\"/>\n</g>\n";
  // A scale bar: the 1-2-5 length nearest to 120 px.
  const double raw = 120.0 / v.scale;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / mag;
  const double bar = (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * mag;
  const double x0 = 14.0;
  const double y0 = v.height - 12.0;
  o << "<g class=\"scale-bar\" font-size=\"11\" fill=\"#333333\"><line x1=\"" << px(x0)
    << "\" y1=\"" << px(y0) << "\" x2=\"" << px(x0 + bar * v.scale) << "\" y2=\"" << px(y0)
    << "\" stroke=\"#333333\" stroke-width=\"2\"/><text x=\"" << px(x0) << "\" y=\"" << px(y0 - 5.0)
    << "\">" << readable(bar, bar < 1.0 ? 2 : 0) << " ft</text></g>\n";
  o << "</svg>";
  return o.str();
}

// The timeline under the slider: one bar per stretch of a mode; the script moves the cursor.
std::string timeline_svg(const Result& result) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  const std::vector<Sample>& s = result.samples;
  const double t0 = s.empty() ? 0.0 : s.front().t;
  const double t1 = s.empty() ? 1.0 : std::max(s.back().t, t0 + 1e-9);
  o << "<svg id=\"timeline\" viewBox=\"" << px(t0) << " 0 " << px(t1 - t0)
    << " 10\" preserveAspectRatio=\"none\" width=\"100%\" height=\"14\">";
  for (std::size_t b = 0; b < s.size();) {
    std::size_t e = b;
    while (e + 1 < s.size() && s[e + 1].mode == s[b].mode) ++e;
    const double end = e + 1 < s.size() ? s[e + 1].t : s[e].t;
    o << "<rect class=\"" << to_string(s[b].mode) << "\" x=\"" << px(s[b].t)
      << "\" y=\"0\" width=\"" << px(std::max(end - s[b].t, 0.0)) << "\" height=\"10\" fill=\""
      << mode_colour(s[b].mode) << "\"/>";
    b = e + 1;
  }
  o << "<rect id=\"cursor\" x=\"" << px(t0) << "\" y=\"0\" width=\""
    << to_chars_string((t1 - t0) / 300.0, std::chars_format::general, 4)
    << "\" height=\"10\" fill=\"#000000\"/></svg>";
  return o.str();
}

// ---- the page ----------------------------------------------------------------------------

constexpr const char* k_style = R"css(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; color: #222; margin: 1em;
       line-height: 1.4; }
h1 { font-size: 1.35em; margin: 0 0 0.2em; }
p.note { color: #555; font-size: 0.85em; margin: 0.3em 0; max-width: 75em; }
#layout { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
#left { flex: 0 1 auto; max-width: 100%; }
#right { flex: 1 1 26em; min-width: 20em; max-width: 38em; }
#scene { border: 1px solid #ddd; max-width: 100%; height: auto; }
#controls { display: flex; gap: 0.6em; align-items: center; margin: 0.4em 0; }
#controls input[type=range] { flex: 1; }
#play { width: 5em; }
#timeline { display: block; cursor: pointer; }
#time { font-variant-numeric: tabular-nums; min-width: 6em; }
table { border-collapse: collapse; font-size: 0.85em; }
#readout td, #readout th { padding: 0.15em 0.5em; text-align: left; border-bottom: 1px solid #eee; }
#readout td { font-variant-numeric: tabular-nums; }
.badge { color: #fff; padding: 0.05em 0.5em; border-radius: 3px; }
.badge.track { background: #1f77b4; } .badge.avoid { background: #d62728; }
.badge.rejoin { background: #2ca02c; }
table.rules { margin: 0.3em 0 0.9em; }
table.rules th, table.rules td { border: 1px solid #ccc; padding: 0.2em 0.4em; text-align: center;
                                 min-width: 3.6em; }
table.rules th { background: #f2f2f2; }
table.rules td.fired { outline: 2px solid #8b0000; outline-offset: -2px; font-weight: bold; }
table.rules td .s { display: block; font-size: 0.8em; color: #333; min-height: 1.1em; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.2em; }
#fired-rules { font-size: 0.8em; margin: 0; padding-left: 1.2em; }
)css";

constexpr const char* k_script = R"js(
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("replay-data").textContent);
  var F = D.frames, n = F.t.length, V = D.view;
  var $ = function (id) { return document.getElementById(id); };
  var slider = $("slider"), play = $("play"), speed = $("speed"), cursor = $("cursor");
  if (n === 0) { play.disabled = true; slider.disabled = true; return; }
  var t0 = F.t[0], t1 = F.t[n - 1];
  var cellsOf = {};
  Array.prototype.forEach.call(document.querySelectorAll("td[data-rule]"), function (td) {
    var r = td.getAttribute("data-rule");
    (cellsOf[r] = cellsOf[r] || []).push(td);
  });
  var lit = [];
  function sx(x) { return V.left + (x - V.xmin) * V.scale; }
  function sy(y) { return V.top + (V.ymax - y) * V.scale; }
  function deg(a) { return a * 180 / Math.PI; }
  function lerp(a, b, u) { return a + (b - a) * u; }
  function lerpAngle(a, b, u) {
    var d = b - a;
    return a + Math.atan2(Math.sin(d), Math.cos(d)) * u;
  }
  function place(x, y, h) {
    return "translate(" + sx(x).toFixed(2) + "," + sy(y).toFixed(2) + ") rotate(" +
           (-deg(h)).toFixed(2) + ")";
  }
  function num(v, digits, unit) {
    return v === null || v === undefined ? "\u2014" : v.toFixed(digits) + (unit || "");
  }
  function angle(v) {
    if (v === null || v === undefined) return "\u2014";
    if (v !== 0 && Math.abs(v) < 5e-4) {  // clamped just off the nose
      return v.toExponential(0) + " rad (just " + (v > 0 ? "left" : "right") + " of the nose)";
    }
    return v.toFixed(3) + " rad (" + deg(v).toFixed(1) + "\u00b0)";
  }
  function frameAt(t) {  // the last frame at or before t
    if (!(t > F.t[0])) return 0;
    if (t >= t1) return n - 1;
    var lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      var mid = (lo + hi) >> 1;
      if (F.t[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }
  function setText(id, text) { $(id).textContent = text; }
  function update(t) {
    t = Math.min(Math.max(t, t0), t1);
    var i = frameAt(t), k = Math.min(i + 1, n - 1);
    var u = k > i ? Math.min(1, Math.max(0, (t - F.t[i]) / (F.t[k] - F.t[i]))) : 0;
    $("uav").setAttribute("transform", place(lerp(F.x[i], F.x[k], u), lerp(F.y[i], F.y[k], u),
                                             lerpAngle(F.course[i], F.course[k], u)));
    D.obstacles.forEach(function (o, j) {
      if (!o.poses) return;
      var p = o.poses[i], q = o.poses[k];
      $("obstacle-" + j).setAttribute("transform", place(lerp(p[0], q[0], u), lerp(p[1], q[1], u),
                                                          lerpAngle(p[2], q[2], u)));
    });
    var turn = F.turn[i], len = 34;
    $("turn").setAttribute("x2", turn === null ? "0" : (len * Math.cos(turn)).toFixed(2));
    $("turn").setAttribute("y2", turn === null ? "0" : (-len * Math.sin(turn)).toFixed(2));
    var mode = D.modes[F.mode[i]];
    var badge = $("ro-mode");
    badge.textContent = mode;
    badge.className = "badge " + mode;
    setText("time", t.toFixed(2) + " s");
    setText("ro-t", num(F.t[i], 2, " s"));
    setText("ro-pos", num(F.x[i], 1) + ", " + num(F.y[i], 1) + " ft");
    setText("ro-course", angle(F.course[i]));
    setText("ro-speed", num(F.speed[i], 1, " ft/s"));
    setText("ro-nearest", num(F.nearest[i], 1, " ft"));
    setText("ro-d", num(F.d[i], 2, " ft"));
    setText("ro-alpha", angle(F.alpha[i]));
    setText("ro-turn", angle(turn));
    D.outputs.forEach(function (name, o) {
      var el = $("ro-out-" + o);
      if (el) el.textContent = F.out[i] === null ? "\u2014" : num(F.out[i][o], 3, D.units[o]);
    });
    lit.forEach(function (td) {
      td.classList.remove("fired");
      td.style.background = "";
      td.removeAttribute("data-strength");
      td.querySelector(".s").textContent = "";
    });
    lit = [];
    var list = $("fired-rules");
    while (list.firstChild) list.removeChild(list.firstChild);
    F.fired[i].forEach(function (rs) {
      (cellsOf[rs[0]] || []).forEach(function (td) {
        td.classList.add("fired");
        td.style.background = "rgba(214, 39, 40, " + (0.12 + 0.78 * rs[1]).toFixed(3) + ")";
        td.setAttribute("data-strength", rs[1].toFixed(3));
        td.querySelector(".s").textContent = rs[1].toFixed(2);
        lit.push(td);
      });
      var li = document.createElement("li");
      li.textContent = rs[1].toFixed(3) + "  " + D.rules[rs[0]];
      list.appendChild(li);
    });
    cursor.setAttribute("x", t.toFixed(3));
    slider.value = t;
    document.body.setAttribute("data-time", t.toFixed(3));
    document.body.setAttribute("data-frame", String(i));
  }
  var timer = null, now = t0;
  function stop() {
    if (timer !== null) clearInterval(timer);
    timer = null;
    play.textContent = "Play";
  }
  function start() {
    if (now >= t1) now = t0;
    play.textContent = "Pause";
    timer = setInterval(function () {
      now = Math.min(t1, now + 0.04 * parseFloat(speed.value));
      update(now);
      if (now >= t1) stop();
    }, 40);
  }
  play.addEventListener("click", function () { if (timer === null) start(); else stop(); });
  slider.addEventListener("input", function () { now = parseFloat(slider.value); update(now); });
  $("timeline").addEventListener("click", function (e) {
    var r = this.getBoundingClientRect();
    now = t0 + (t1 - t0) * (e.clientX - r.left) / r.width;
    update(now);
  });
  // ?t=SECONDS moves the slider as a user's drag does; ?play=1 presses play.
  var q = new URLSearchParams(window.location.search);
  update(now);
  if (q.has("t") && isFinite(parseFloat(q.get("t")))) {
    slider.value = q.get("t");
    slider.dispatchEvent(new Event("input"));
  }
  if (q.get("play") === "1") play.click();
})();
)js";

}  // namespace

void ReplayOptions::validate() const {
  if (!std::isfinite(frame_interval) || frame_interval < 0.0) {
    throw Error("replay: frame_interval must be finite and >= 0 s, got " +
                to_chars_string(frame_interval, std::chars_format::general, 17));
  }
  if (!std::isfinite(avoid_frame_interval) || avoid_frame_interval < 0.0) {
    throw Error("replay: avoid_frame_interval must be finite and >= 0 s, got " +
                to_chars_string(avoid_frame_interval, std::chars_format::general, 17));
  }
  if (width < 200 || width > 4000) {
    throw Error("replay: width must be in [200, 4000] px, got " + std::to_string(width));
  }
}

std::string replay_html(const ScenarioSpec& spec, const Path& path, const Result& result,
                        const fuzzy::Engine* rules, const ReplayOptions& options) {
  options.validate();
  std::optional<fuzzy::Engine> loaded;
  if (rules == nullptr && spec.avoider_kind == AvoiderKind::fuzzy && !spec.rulebase.empty()) {
    loaded.emplace(fuzzy::load_json(spec.rulebase));
    rules = &*loaded;
  }
  const std::vector<Sample>& samples = result.samples;
  const std::size_t n_obstacles = spec.obstacles.size();
  std::vector<std::vector<ObstaclePose>> poses(n_obstacles);
  std::vector<bool> moving(n_obstacles, false);
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    if (i < result.obstacle_poses.size() && !result.obstacle_poses[i].empty()) {
      poses[i] = result.obstacle_poses[i];
    } else {
      poses[i] = {ObstaclePose{spec.obstacles[i].position, spec.obstacles[i].heading}};
    }
    moving[i] = moves(poses[i]) && poses[i].size() == samples.size();
  }
  const std::vector<Vec2> planned = path.trace(k_path_points);
  const View view = make_view(spec, planned, result, options.width);
  const RuleTables tables = rules != nullptr ? rule_tables(*rules) : RuleTables{};
  const std::vector<std::size_t> keep = kept_samples(samples, options);

  // The frames, column by column.
  json t = json::array(), x = json::array(), y = json::array(), course = json::array();
  json speed = json::array(), mode = json::array(), nearest = json::array();
  json d = json::array(), alpha = json::array(), turn = json::array();
  json out = json::array(), fired = json::array();
  std::vector<double> inputs(rules != nullptr ? rules->input_count() : 0, k_nan);
  for (const std::size_t k : keep) {
    const Sample& s = samples[k];
    t.push_back(rounded(s.t, 4));
    x.push_back(rounded(s.position.x(), 2));
    y.push_back(rounded(s.position.y(), 2));
    course.push_back(rounded(s.course, 4));
    speed.push_back(rounded(s.speed, 2));
    mode.push_back(static_cast<int>(s.mode));
    nearest.push_back(rounded(s.nearest, 2));
    d.push_back(significant(s.rule_d, 7));
    alpha.push_back(significant(s.rule_alpha, 7));
    turn.push_back(rounded(s.heading_change, 4));
    json lit = json::array();
    json crisp = nullptr;
    if (tables.usable && std::isfinite(s.rule_d) && std::isfinite(s.rule_alpha)) {
      inputs[tables.d] = s.rule_d;
      inputs[tables.alpha] = s.rule_alpha;
      const fuzzy::Explanation ex = rules->explain(inputs, 0);
      for (std::size_t r = 0; r < ex.rules.size(); ++r) {
        if (ex.rules[r].strength > 0.0) lit.push_back({r, rounded(ex.rules[r].strength, 4)});
      }
      crisp = json::array();
      for (const double v : ex.outputs) crisp.push_back(rounded(v, 4));
    }
    fired.push_back(std::move(lit));
    out.push_back(std::move(crisp));
  }
  json obstacles = json::array();
  for (std::size_t i = 0; i < n_obstacles; ++i) {
    json o = json::object();
    if (moving[i]) {
      json p = json::array();
      for (const std::size_t k : keep) {
        const ObstaclePose& q = poses[i][k];
        p.push_back(
            {rounded(q.position.x(), 2), rounded(q.position.y(), 2), rounded(q.heading, 4)});
      }
      o["poses"] = std::move(p);
    }
    obstacles.push_back(std::move(o));
  }
  const std::string name = spec.name.empty() ? result.name : spec.name;
  json data = {{"name", sanitize_utf8(name)},
               {"modes", {to_string(Mode::track), to_string(Mode::avoid), to_string(Mode::rejoin)}},
               {"view",
                {{"xmin", view.xmin},
                 {"ymax", view.ymax},
                 {"scale", view.scale},
                 {"left", view.left},
                 {"top", view.top}}},
               {"samples", samples.size()},
               {"obstacles", std::move(obstacles)},
               {"rules", tables.texts},
               {"outputs", tables.outputs},
               {"units", tables.units},
               {"tables", tables.tables},
               {"frames",
                {{"t", std::move(t)},
                 {"x", std::move(x)},
                 {"y", std::move(y)},
                 {"course", std::move(course)},
                 {"speed", std::move(speed)},
                 {"mode", std::move(mode)},
                 {"nearest", std::move(nearest)},
                 {"d", std::move(d)},
                 {"alpha", std::move(alpha)},
                 {"turn", std::move(turn)},
                 {"out", std::move(out)},
                 {"fired", std::move(fired)}}}};
  std::string payload = data.dump();
  // Inside <script>: "</" would end the element, "<!--" open an HTML comment.
  for (std::size_t p = payload.find('<'); p != std::string::npos; p = payload.find('<', p + 6)) {
    payload.replace(p, 1, "\\u003c");
  }

  std::ostringstream o;
  o.imbue(std::locale::classic());
  const double t_end = samples.empty() ? 0.0 : samples.back().t;
  const double t_begin = samples.empty() ? 0.0 : samples.front().t;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>replay: " << escape(name) << "</title>\n<style>" << k_style << "</style>\n"
    << "</head>\n<body data-time=\"\" data-frame=\"\">\n<h1>Flight replay: " << escape(name)
    << "</h1>\n";
  if (!spec.description.empty()) o << "<p class=\"note\">" << escape(spec.description) << "</p>\n";
  o << "<p class=\"note\">" << to_string(spec.model) << " model, " << to_string(spec.avoider_kind)
    << " avoider. " << keep.size() << " of " << samples.size() << " samples shown: one every "
    << readable(options.frame_interval, 3) << " s (" << readable(options.avoid_frame_interval, 3)
    << " s in avoid mode) and the first of each mode; the UAV and the moving obstacles are "
       "interpolated linearly between them, the other values are those of the last shown "
       "sample. d and alpha are what the rules saw for the obstacle that weighed most (alpha "
       "after the side and frame choices of docs/uav.md); the orange line is the heading "
       "change commanded (all obstacles, turn gain included).</p>\n";
  if (samples.empty()) o << "<p class=\"note\"><strong>This run has no samples.</strong></p>\n";
  o << "<div id=\"layout\">\n<div id=\"left\">\n"
    << scene_svg(spec, planned, result, poses, moving, view)
    << "\n<div id=\"controls\"><button id=\"play\" type=\"button\">Play</button>"
    << "<input id=\"slider\" type=\"range\" min=\"" << px(t_begin) << "\" max=\"" << px(t_end)
    << "\" step=\"" << to_chars_string(std::max(spec.step, 1e-6), std::chars_format::general, 6)
    << "\" value=\"" << px(t_begin) << "\" aria-label=\"time\">"
    << "<output id=\"time\">" << readable(t_begin) << " s</output>"
    << "<select id=\"speed\" aria-label=\"speed\"><option value=\"0.25\">0.25\xc3\x97</option>"
    << "<option value=\"1\" selected>1\xc3\x97</option><option value=\"2\">2\xc3\x97</option>"
    << "<option value=\"5\">5\xc3\x97</option></select></div>\n"
    << timeline_svg(result) << "\n</div>\n<div id=\"right\">\n<table id=\"readout\">\n"
    << "<tr><th>time</th><td id=\"ro-t\"></td></tr>\n"
    << "<tr><th>mode</th><td><span id=\"ro-mode\" class=\"badge\"></span></td></tr>\n"
    << "<tr><th>UAV x, y</th><td id=\"ro-pos\"></td></tr>\n"
    << "<tr><th>course</th><td id=\"ro-course\"></td></tr>\n"
    << "<tr><th>speed</th><td id=\"ro-speed\"></td></tr>\n"
    << "<tr><th>nearest obstacle</th><td id=\"ro-nearest\"></td></tr>\n"
    << "<tr><th>rules' d</th><td id=\"ro-d\"></td></tr>\n"
    << "<tr><th>rules' alpha</th><td id=\"ro-alpha\"></td></tr>\n";
  for (std::size_t k = 0; k < tables.outputs.size(); ++k) {
    o << "<tr><th>rules' " << escape(tables.outputs[k]) << "</th><td id=\"ro-out-" << k
      << "\"></td></tr>\n";
  }
  o << "<tr><th>heading change commanded</th><td id=\"ro-turn\"></td></tr>\n</table>\n";
  if (tables.tables.empty()) {
    o << "<p class=\"note\">"
      << (rules == nullptr ? "This run's avoider has no rules."
                           : "This rulebase has no rule table over d and alpha.")
      << "</p>\n";
  }
  for (std::size_t k = 0; k < tables.tables.size(); ++k) {
    const json& tb = tables.tables[k];
    o << "<table class=\"rules\" id=\"table-" << k << "\">\n<caption>"
      << escape(tb["title"].get<std::string>()) << "</caption>\n<tr><th>"
      << escape(tb["rows"].get<std::string>()) << " \\ " << escape(tb["columns"].get<std::string>())
      << "</th>";
    for (const json& c : tb["column_terms"]) o << "<th>" << escape(c.get<std::string>()) << "</th>";
    o << "</tr>\n";
    for (std::size_t r = 0; r < tb["cells"].size(); ++r) {
      o << "<tr><th>" << escape(tb["row_terms"][r].get<std::string>()) << "</th>";
      for (std::size_t c = 0; c < tb["cells"][r].size(); ++c) {
        o << "<td id=\"cell-" << k << '-' << r << '-' << c << '"';
        if (!tb["rules"][r][c].is_null())
          o << " data-rule=\"" << tb["rules"][r][c].get<std::size_t>() << '"';
        o << '>' << escape(tb["cells"][r][c].get<std::string>())
          << "<span class=\"s\"></span></td>";
      }
      o << "</tr>\n";
    }
    o << "</table>\n";
  }
  o << "<p class=\"note\">Rules firing at this instant (strength, rule):</p>\n"
    << "<ul id=\"fired-rules\"></ul>\n</div>\n</div>\n"
    << "<script type=\"application/json\" id=\"replay-data\">" << payload << "</script>\n"
    << "<script>" << k_script << "</script>\n</body>\n</html>\n";
  return o.str();
}

}  // namespace uav
