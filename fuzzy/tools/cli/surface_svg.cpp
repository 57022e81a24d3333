// The SVG control surface of `fuzzy surface --svg` (surface_svg.hpp).

#include "surface_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include <support/text.hpp>

#include "cli.hpp"

namespace fuzzy_cli {
namespace {

using fuzzynav::support::xml_escape;

/// Viridis (matplotlib's perceptually uniform map) sampled at 9 evenly spaced points;
/// `viridis` interpolates linearly between them.
constexpr std::array<std::array<int, 3>, 9> k_viridis = {{{0x44, 0x01, 0x54},
                                                          {0x47, 0x2d, 0x7b},
                                                          {0x3b, 0x52, 0x8b},
                                                          {0x2c, 0x72, 0x8e},
                                                          {0x21, 0x90, 0x8c},
                                                          {0x27, 0xad, 0x81},
                                                          {0x5d, 0xc8, 0x63},
                                                          {0xaa, 0xdc, 0x32},
                                                          {0xfd, 0xe7, 0x25}}};

std::string hex_colour(const std::array<double, 3>& rgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<unsigned>(std::lround(rgb[0])),
                static_cast<unsigned>(std::lround(rgb[1])),
                static_cast<unsigned>(std::lround(rgb[2])));
  return buf;
}

/// The colour of t in [0, 1] (clamped).
std::string viridis(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double pos = t * static_cast<double>(k_viridis.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(pos), k_viridis.size() - 2);
  const double f = pos - static_cast<double>(k);
  std::array<double, 3> rgb{};
  for (std::size_t c = 0; c < 3; ++c) {
    rgb[c] = (1.0 - f) * k_viridis[k][c] + f * k_viridis[k + 1][c];
  }
  return hex_colour(rgb);
}

/// Coordinates in the SVG, 2 decimals.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string render_svg(const Surface& s) {
  constexpr double k_left = 80.0, k_top = 70.0, k_size = 400.0;
  constexpr double k_bar_left = k_left + k_size + 40.0, k_bar_width = 20.0;
  constexpr double k_width = k_bar_left + k_bar_width + 90.0;
  constexpr double k_height = k_top + k_size + 70.0;
  constexpr int k_ticks = 4;

  double lo = 0.0, hi = 0.0;
  bool any_finite = false;
  std::size_t nan_cells = 0;
  for (Eigen::Index j = 0; j < s.values.rows(); ++j) {
    for (Eigen::Index i = 0; i < s.values.cols(); ++i) {
      const double v = s.values(j, i);
      if (!std::isfinite(v)) {
        ++nan_cells;
        continue;
      }
      if (!any_finite) lo = hi = v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      any_finite = true;
    }
  }

  std::string o;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(k_width) + "\" height=\"" +
       px(k_height) + "\" viewBox=\"0 0 " + px(k_width) + " " + px(k_height) +
       "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o += "<title>" + xml_escape(s.title) + "</title>\n";
  o += "<defs>\n<pattern id=\"nan\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\">"
       "<rect width=\"6\" height=\"6\" fill=\"#c8c8c8\"/>"
       "<path d=\"M0,6 L6,0 M-1,1 L1,-1 M5,7 L7,5\" stroke=\"#808080\" stroke-width=\"1\"/>"
       "</pattern>\n";
  o += "<linearGradient id=\"ramp\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (std::size_t k = 0; k < k_viridis.size(); ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(k_viridis.size() - 1);
    o += "<stop offset=\"" + px(t) + "\" stop-color=\"" + viridis(t) + "\"/>";
  }
  o += "</linearGradient>\n</defs>\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o += "<text x=\"" + px(k_width / 2) + "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">" +
       xml_escape(s.title) + "</text>\n";
  if (!s.subtitle.empty()) {
    o += "<text x=\"" + px(k_width / 2) + "\" y=\"48\" text-anchor=\"middle\" fill=\"#444\">" +
         xml_escape(s.subtitle) + "</text>\n";
  }

  // The heat map: row j (y) drawn from the bottom up, column i (x) from left to right.
  const double n = static_cast<double>(s.steps);
  auto edge = [&](std::size_t k) { return k_size * static_cast<double>(k) / n; };
  o += "<g shape-rendering=\"crispEdges\">\n";
  for (std::size_t j = 0; j < s.steps; ++j) {
    const double y0 = k_top + k_size - edge(j + 1);
    const double y1 = k_top + k_size - edge(j);
    for (std::size_t i = 0; i < s.steps; ++i) {
      const double v = s.values(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
      std::string fill;
      if (!std::isfinite(v)) {
        fill = "url(#nan)";
      } else {
        fill = viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5);
      }
      const double x0 = k_left + edge(i);
      const double x1 = k_left + edge(i + 1);
      o += "<rect x=\"" + px(x0) + "\" y=\"" + px(y0) + "\" width=\"" + px(x1 - x0) +
           "\" height=\"" + px(y1 - y0) + "\" fill=\"" + fill + "\"/>\n";
    }
  }
  o += "</g>\n";
  o += "<rect x=\"" + px(k_left) + "\" y=\"" + px(k_top) + "\" width=\"" + px(k_size) +
       "\" height=\"" + px(k_size) + "\" fill=\"none\" stroke=\"black\"/>\n";

  // Axes: ticks at the range ends and in between, labels with the input names.
  for (int k = 0; k <= k_ticks; ++k) {
    const double f = static_cast<double>(k) / k_ticks;
    const double tx = k_left + f * k_size;
    const double ty = k_top + k_size - f * k_size;
    const double bottom = k_top + k_size;
    o += "<line x1=\"" + px(tx) + "\" y1=\"" + px(bottom) + "\" x2=\"" + px(tx) + "\" y2=\"" +
         px(bottom + 5) + "\" stroke=\"black\"/>\n";
    o += "<text x=\"" + px(tx) + "\" y=\"" + px(bottom + 19) + "\" text-anchor=\"middle\">" +
         format_short(s.x_min + f * (s.x_max - s.x_min)) + "</text>\n";
    o += "<line x1=\"" + px(k_left - 5) + "\" y1=\"" + px(ty) + "\" x2=\"" + px(k_left) +
         "\" y2=\"" + px(ty) + "\" stroke=\"black\"/>\n";
    o += "<text x=\"" + px(k_left - 8) + "\" y=\"" + px(ty + 4) + "\" text-anchor=\"end\">" +
         format_short(s.y_min + f * (s.y_max - s.y_min)) + "</text>\n";
  }
  o += "<text x=\"" + px(k_left + k_size / 2) + "\" y=\"" + px(k_top + k_size + 45) +
       "\" text-anchor=\"middle\" font-size=\"14\">" + xml_escape(s.x_name) + "</text>\n";
  const std::string y_label_x = px(k_left - 55), y_label_y = px(k_top + k_size / 2);
  o += "<text x=\"" + y_label_x + "\" y=\"" + y_label_y +
       "\" text-anchor=\"middle\" font-size=\"14\" transform=\"rotate(-90 " + y_label_x + " " +
       y_label_y + ")\">" + xml_escape(s.y_name) + "</text>\n";

  // The colour bar, its min and max, the output name and (if any) the nan swatch.
  const double bar_height = nan_cells > 0 ? k_size - 40 : k_size;
  o += "<rect x=\"" + px(k_bar_left) + "\" y=\"" + px(k_top) + "\" width=\"" + px(k_bar_width) +
       "\" height=\"" + px(bar_height) + "\" fill=\"" + (any_finite ? "url(#ramp)" : "url(#nan)") +
       "\" stroke=\"black\"/>\n";
  const std::string label_x = px(k_bar_left + k_bar_width + 6);
  o += "<text x=\"" + label_x + "\" y=\"" + px(k_top + 10) + "\">" +
       (any_finite ? format_short(hi) : "nan") + "</text>\n";
  o += "<text x=\"" + label_x + "\" y=\"" + px(k_top + bar_height) + "\">" +
       (any_finite ? format_short(lo) : "nan") + "</text>\n";
  o += "<text x=\"" + px(k_bar_left + k_bar_width / 2) + "\" y=\"" + px(k_top - 10) +
       "\" text-anchor=\"middle\" font-size=\"14\">" + xml_escape(s.output_name) + "</text>\n";
  if (nan_cells > 0) {
    const double swatch_top = k_top + k_size - 20;
    o += "<rect x=\"" + px(k_bar_left) + "\" y=\"" + px(swatch_top) + "\" width=\"" +
         px(k_bar_width) + "\" height=\"20\" fill=\"url(#nan)\" stroke=\"black\"/>\n";
    o += "<text x=\"" + label_x + "\" y=\"" + px(swatch_top + 14) + "\">nan</text>\n";
  }
  o += "</svg>\n";
  return o;
}

}  // namespace fuzzy_cli
