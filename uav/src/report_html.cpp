// The HTML index page of a set of runs.
#include <uav/report.hpp>

#include <cmath>
#include <cstddef>
#include <locale>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <uav/error.hpp>

#include "report_text.hpp"

namespace uav {
namespace {

using detail::escape;
using detail::readable;

// Percent-encoding of a relative URL: everything but unreserved characters and '/'.
std::string url_encode(std::string_view s) {
  constexpr std::string_view hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || (u >= '0' && u <= '9') || c == '-' ||
        c == '.' || c == '_' || c == '~' || c == '/') {
      out += c;
    } else {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 0x0f];
    }
  }
  return out;
}

}  // namespace

// ---- HTML -------------------------------------------------------------------------------

std::string index_html(const std::vector<ScenarioSpec>& specs, const std::vector<Result>& results,
                       const std::vector<IndexFigure>& extra_figures) {
  if (specs.size() != results.size()) {
    throw Error("index_html: " + std::to_string(specs.size()) + " scenario specs but " +
                std::to_string(results.size()) + " results");
  }
  std::ostringstream o;
  o.imbue(std::locale::classic());
  const char* title = "fuzzynav \xe2\x80\x94 UAV path tracking and obstacle avoidance";
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>" << title << "</title>\n<style>\n"
    << "body { font-family: \"DejaVu Sans\", Helvetica, Arial, sans-serif; color: #222; "
       "max-width: 1000px; margin: 2em auto; padding: 0 1em; line-height: 1.45; }\n"
    << "h1 { font-size: 1.6em; margin-bottom: 0.2em; }\n"
    << "h2 { font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ddd; }\n"
    << "table { border-collapse: collapse; font-size: 0.85em; margin: 1em 0; }\n"
    << "th, td { border: 1px solid #ccc; padding: 0.3em 0.55em; text-align: right; }\n"
    << "th { background: #f2f2f2; }\n"
    << "td:first-child, td:nth-child(2) { text-align: left; }\n"
    << "tr:nth-child(even) td { background: #fafafa; }\n"
    << "td.fail, tr:nth-child(even) td.fail { background: #fbdada; color: #8b0000; "
       "font-weight: bold; }\n"
    << "td.ok { color: #1b6e1b; }\n"
    << "img { max-width: 100%; height: auto; border: 1px solid #e3e3e3; }\n"
    << "p.note { color: #555; font-size: 0.9em; }\n"
    << "p.links { font-size: 0.9em; margin: 0.3em 0 0; }\n"
    << "</style>\n</head>\n<body>\n<h1>" << title << "</h1>\n";

  std::size_t passing = 0;
  std::ostringstream rows;
  rows.imbue(std::locale::classic());
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ScenarioSpec& spec = specs[i];
    const Metrics& m = results[i].metrics;
    const std::string name = spec.name.empty() ? results[i].name : spec.name;
    const bool clearance_ok = m.min_clearance >= spec.safety_radius;
    const bool arrived = m.arrival_time.has_value();
    if (passed(spec, m)) ++passing;
    auto cell = [&rows](bool ok, const std::string& text) {
      rows << "<td class=\"" << (ok ? "ok" : "fail") << "\">" << text << "</td>";
    };
    rows << "<tr><td><a href=\"#run-" << i << "\">" << escape(name) << "</a></td><td>"
         << to_string(spec.model) << "</td>";
    cell(!m.collision, m.collision ? "yes" : "no");
    cell(clearance_ok,
         (std::isinf(m.min_clearance) && m.min_clearance > 0 ? std::string("none")
                                                             : readable(m.min_clearance)) +
             " / " + readable(spec.safety_radius));
    rows << "<td>" << readable(m.cross_track_rms) << " / " << readable(m.cross_track_max)
         << "</td><td>" << readable(m.path_length_ratio, 3) << "</td>";
    cell(m.rejoined, m.time_to_rejoin ? readable(*m.time_to_rejoin)
                                      : std::string(m.rejoined ? "\xe2\x80\x94" : "never"));
    cell(arrived, arrived ? readable(*m.arrival_time) : "not reached");
    rows << "<td>" << readable(m.time_avoiding) << "</td><td>" << m.mode_switches << "</td></tr>\n";
  }

  o << "<p class=\"note\">" << results.size() << " run" << (results.size() == 1 ? "" : "s") << ", "
    << passing
    << " without collision, with clearance at least the safety radius, rejoined and arrived. "
       "Distances in feet, times in seconds.</p>\n";
  o << "<h2>Metrics</h2>\n<table>\n<thead><tr><th>run</th><th>model</th><th>collision</th>"
    << "<th>min clearance / safety radius (ft)</th><th>cross-track RMS / max (ft)</th>"
    << "<th>path ratio</th><th>time to rejoin (s)</th><th>arrival (s)</th>"
    << "<th>time avoiding (s)</th><th>mode switches</th></tr></thead>\n<tbody>\n"
    << rows.str() << "</tbody>\n</table>\n";

  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::string name = specs[i].name.empty() ? results[i].name : specs[i].name;
    o << "<section id=\"run-" << i << "\">\n<h2>" << escape(name) << "</h2>\n";
    // The figure shows the description under its title: here it is only the image's text.
    o << "<img src=\"" << escape(url_encode(name + "/figure.svg")) << "\" alt=\"run figure of "
      << escape(name)
      << (specs[i].description.empty() ? std::string() : ": " + escape(specs[i].description))
      << "\">\n<p class=\"links\"><a href=\"" << escape(url_encode(name + "/replay.html"))
      << "\">interactive replay</a> (time slider, "
      << "rule tables) \xc2\xb7 <a href=\"" << escape(url_encode(name + "/trajectory.csv"))
      << "\">trajectory.csv</a> \xc2\xb7 <a href=\"" << escape(url_encode(name + "/metrics.json"))
      << "\">metrics.json</a></p>\n</section>\n";
  }

  if (!extra_figures.empty()) {
    o << "<section id=\"control-surfaces\">\n<h2>Control surfaces</h2>\n";
    for (const IndexFigure& fig : extra_figures) {
      const std::string& caption = fig.caption.empty() ? fig.path : fig.caption;
      o << "<figure><img src=\"" << escape(url_encode(fig.path)) << "\" alt=\"" << escape(caption)
        << "\"><figcaption>" << escape(caption) << "</figcaption></figure>\n";
    }
    o << "</section>\n";
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace uav
