// The run's exports: the trajectory CSV and the metrics JSON.
#include <uav/report.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fuzzy/term.hpp>
#include <nlohmann/json.hpp>

#include "report_text.hpp"

namespace uav {

using detail::sanitize_utf8;
using detail::to_chars_string;

// ---- CSV --------------------------------------------------------------------------------

namespace {

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return to_chars_string(v, std::chars_format::general, 17);
}

}  // namespace

std::string trajectory_csv(const Result& result) {
  std::string out = "t,x,y,heading,speed,mode,cross_track,nearest\n";
  out.reserve(out.size() + result.samples.size() * 160);
  for (const Sample& s : result.samples) {
    out += csv_number(s.t);
    out += ',';
    out += csv_number(s.position.x());
    out += ',';
    out += csv_number(s.position.y());
    out += ',';
    out += csv_number(s.course);  // the column keeps its name, heading
    out += ',';
    out += csv_number(s.speed);
    out += ',';
    out += to_string(s.mode);
    out += ',';
    out += csv_number(s.cross_track);
    out += ',';
    out += csv_number(s.nearest);
    out += '\n';
  }
  return out;
}

// ---- JSON -------------------------------------------------------------------------------

namespace {

// A JSON string literal of `raw` made valid UTF-8 first. After sanitize_utf8 only tab, newline
// and carriage return remain of the control characters; nlohmann writes them as \t \n \r.
std::string json_string(std::string_view raw) { return nlohmann::json(sanitize_utf8(raw)).dump(); }

// Shortest round trip (fuzzy::format_number); null when not finite.
std::string json_number(double v) { return std::isfinite(v) ? fuzzy::format_number(v) : "null"; }

std::string json_number(const std::optional<double>& v) { return v ? json_number(*v) : "null"; }

}  // namespace

std::string metrics_json(const ScenarioSpec& spec, const Result& result) {
  const Metrics& m = result.metrics;
  const std::string name = spec.name.empty() ? result.name : spec.name;
  std::vector<std::pair<std::string, std::string>> kv = {
      {"name", json_string(name)},
      {"model", json_string(to_string(spec.model))},
      {"collision", m.collision ? "true" : "false"},
      {"min_clearance", json_number(m.min_clearance)},
      {"safety_radius", json_number(spec.safety_radius)},
      {"clearance_ok", m.min_clearance >= spec.safety_radius ? "true" : "false"},
      {"cross_track_rms", json_number(m.cross_track_rms)},
      {"cross_track_max", json_number(m.cross_track_max)},
      {"path_length_ratio", json_number(m.path_length_ratio)},
      {"time_to_rejoin", json_number(m.time_to_rejoin)},
      {"rejoined", m.rejoined ? "true" : "false"},
      {"arrival_time", json_number(m.arrival_time)},
      {"arrived", m.arrival_time.has_value() ? "true" : "false"},
      {"time_avoiding", json_number(m.time_avoiding)},
      {"mode_switches", std::to_string(m.mode_switches)},
      {"avoidances", std::to_string(m.avoidances)},
      {"duration", json_number(m.duration)},
  };
  std::string episodes;
  if (result.episodes.empty()) {
    episodes = "[]";
  } else {
    episodes = "[\n";
    for (std::size_t i = 0; i < result.episodes.size(); ++i) {
      const Episode& e = result.episodes[i];
      episodes += "    {\n      \"start\": " + json_number(e.start) +
                  ",\n      \"end\": " + json_number(e.end) +
                  ",\n      \"rejoined\": " + json_number(e.rejoined) + "\n    }";
      episodes += i + 1 < result.episodes.size() ? ",\n" : "\n";
    }
    episodes += "  ]";
  }
  kv.emplace_back("episodes", episodes);
  kv.emplace_back("seed", std::to_string(spec.seed));

  std::string out = "{\n";
  for (std::size_t i = 0; i < kv.size(); ++i) {
    out += "  \"" + kv[i].first + "\": " + kv[i].second;
    out += i + 1 < kv.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

}  // namespace uav
