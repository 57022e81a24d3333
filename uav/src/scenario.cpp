#include <uav/scenario.hpp>

#include <fuzzy/term.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_set>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>
#include <support/file.hpp>
#include <support/json_location.hpp>
#include <uav/error.hpp>
#include "messages.hpp"

namespace uav {
namespace {

// ---- validation ----------------------------------------------------------------------

[[noreturn]] void bad(const std::string& pointer, std::string_view what, double value) {
  detail::fail_value(pointer, what, value);
}

void positive(const std::string& pointer, double value) {
  if (!(std::isfinite(value) && value > 0.0)) bad(pointer, "must be positive and finite", value);
}

/// Rethrows a component's validation error with the scenario's JSON pointer in front.
template <class F>
void located(std::string_view pointer, F&& check) {
  try {
    check();
  } catch (const Error& e) {
    throw Error(std::string(pointer) + ": " + e.what());
  }
}

constexpr double k_max_coordinate = 1e9;  // ft
constexpr double k_max_speed = 1e5;       // ft/s
constexpr double k_max_size = 1e7;        // ft
constexpr std::size_t k_max_obstacles = 1000;
constexpr std::size_t k_max_vertices = 1000;
constexpr double k_max_steps = 1e6;
constexpr double k_max_logged = 2e7;

void coordinate(const std::string& pointer, const Vec2& p) {
  if (!(p.allFinite() && p.cwiseAbs().maxCoeff() <= k_max_coordinate)) {
    throw Error(pointer + ": coordinates must be finite and at most 1e9 ft, got " +
                detail::point_text(p));
  }
}

/// Magnitude limits beyond the obstacle's own validation (which checks finiteness and shape).
void validate_obstacle(const ObstacleSpec& o, const std::string& where) {
  o.validate(where);
  coordinate(where + "/position", o.position);
  if (const auto* c = std::get_if<CircleShape>(&o.shape); c && c->radius > k_max_size) {
    bad(where + "/shape/radius", "must be at most 1e7 ft", c->radius);
  }
  if (const auto* poly = std::get_if<PolygonShape>(&o.shape)) {
    if (poly->vertices.size() > k_max_vertices) {
      bad(where + "/shape/vertices", "at most 1000 vertices",
          static_cast<double>(poly->vertices.size()));
    }
    for (std::size_t v = 0; v < poly->vertices.size(); ++v) {
      if (poly->vertices[v].cwiseAbs().maxCoeff() > k_max_size) {
        bad(where + "/shape/vertices/" + std::to_string(v), "must be within 1e7 ft of the origin",
            poly->vertices[v].cwiseAbs().maxCoeff());
      }
    }
  }
  const double speed = motion_speed(o.motion);
  if (!(speed <= k_max_speed)) bad(where + "/motion/speed", "must be at most 1e5 ft/s", speed);
  if (const auto* w = std::get_if<WaypointMotion>(&o.motion)) {
    for (std::size_t i = 0; i < w->waypoints.size(); ++i) {
      coordinate(where + "/motion/waypoints/" + std::to_string(i), w->waypoints[i]);
    }
  }
}

}  // namespace

const char* to_string(VehicleModel model) noexcept {
  return model == VehicleModel::paper ? "paper" : "unicycle";
}

const char* to_string(AvoiderKind kind) noexcept {
  switch (kind) {
    case AvoiderKind::fuzzy:
      return "fuzzy";
    case AvoiderKind::potential_field:
      return "apf";
    case AvoiderKind::velocity_obstacle:
      return "velocity-obstacle";
  }
  return "fuzzy";
}

void ScenarioSpec::validate() const {
  autopilot.validate("/vehicle");
  coordinate("/start/position", start_position);
  if (!std::isfinite(start_heading)) bad("/start/heading", "must be finite", start_heading);
  if (!(std::isfinite(start_speed) && start_speed >= 0.0 && start_speed <= k_max_speed)) {
    bad("/start/speed", "must be in [0, 1e5] ft/s", start_speed);
  }
  if (model == VehicleModel::paper && start_position.norm() > 0.0) {
    // The paper's model is polar about the departure point: it starts there.
    throw Error(
        "/start/position: the paper model starts at its departure point, the origin; this "
        "start is " +
        detail::point_text(start_position));
  }
  located("/path", [&] { (void)Path::from_spec(path); });
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    coordinate("/path/points/" + std::to_string(i), path.points[i]);
  }
  if (path.speed > k_max_speed) bad("/path/speed", "must be at most 1e5 ft/s", path.speed);
  if (path.kind == PathKind::arc && path.radius > k_max_coordinate) {
    bad("/path/radius", "must be at most 1e9 ft", path.radius);
  }
  tracker.validate("/tracker");
  if (tracker.limits.speed_max > k_max_speed) {
    bad("/tracker/speed_max", "must be at most 1e5 ft/s", tracker.limits.speed_max);
  }
  sensor.validate("/sensor");
  avoider.validate("/avoider");
  if (avoider_kind == AvoiderKind::potential_field) {
    potential_field.validate("/avoider/potential_field");
  }
  if (avoider_kind == AvoiderKind::velocity_obstacle) {
    velocity_obstacle.validate("/avoider/velocity_obstacle");
  }
  if (obstacles.size() > k_max_obstacles) {
    bad("/obstacles", "at most 1000 obstacles", static_cast<double>(obstacles.size()));
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string where = "/obstacles/" + std::to_string(i);
    validate_obstacle(obstacles[i], where);
  }
  positive("/duration", duration);
  if (!(std::isfinite(step) && step > 0.0 && step <= 1.0)) bad("/step", "must be in (0, 1]", step);
  const double steps = duration / step;
  if (steps > k_max_steps) {
    // The one out of the ordinary is at fault: a duration that the default step would
    // sample in at most 1e6 steps leaves the step (such as 1e-300).
    if (duration / ScenarioSpec{}.step <= k_max_steps) {
      bad("/step", "gives more than 1e6 steps over the duration", step);
    }
    bad("/duration", "gives more than 1e6 steps of the step", duration);
  }
  if (steps * (1.0 + static_cast<double>(obstacles.size())) > k_max_logged) {
    bad("/duration",
        "steps x (1 + obstacles) must be at most 2e7 (the log's size); shorten the run or "
        "lengthen the step, got",
        steps * (1.0 + static_cast<double>(obstacles.size())));
  }
  if (!(std::isfinite(safety_radius) && safety_radius >= 0.0 &&
        safety_radius <= k_max_coordinate)) {
    bad("/safety_radius", "must be in [0, 1e9] ft", safety_radius);
  }
  // Collisions are checked at the samples: the UAV must not cover more than the safety
  // radius (at least 1 ft) between two of them.
  const double hop = step * tracker.limits.speed_max;
  if (hop > std::max(safety_radius, 1.0)) {
    throw Error("/step: the UAV can fly step x tracker speed_max = " + detail::number_text(hop) +
                " ft between samples, more than the safety radius (or 1 ft): an obstacle could "
                "be crossed unseen; got " +
                detail::number_text(step));
  }
  positive("/rejoin_tolerance", rejoin_tolerance);
  positive("/arrival_radius", arrival_radius);
  // The UAV must start clear of every obstacle, by the safety radius.
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle o(obstacles[i]);
    const double gap = o.signed_distance(start_position);
    if (gap < safety_radius) {
      throw Error("/obstacles/" + std::to_string(i) + ": the UAV starts " +
                  (gap < 0.0 ? "inside" : "within") + " this obstacle's safety radius (distance " +
                  detail::number_text(gap) + " ft, safety radius " +
                  detail::number_text(safety_radius) + " ft)");
    }
  }
}

// ---- reading -------------------------------------------------------------------------

namespace {

using Json = nlohmann::ordered_json;

using fuzzynav::support::json_pointer::child;

/// A short rendering of a JSON value for messages: at most 60 characters, two levels.
std::string shown(const Json& value) {
  return fuzzynav::support::json_preview(value, {.max_chars = 60, .cut_at = 57, .max_depth = 2});
}

/// Reads the document with JSON-pointer-located errors, all prefixed by the source name.
class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw Error(source_ + ": " + (pointer.empty() ? std::string("/") : pointer) + ": " + what);
  }

  const char* type_name(const Json& v) const { return v.type_name(); }

  /// `v` must be an object whose keys are all in `known`.
  void object(const Json& v, const std::string& pointer,
              std::initializer_list<std::string_view> known) const {
    if (!v.is_object()) fail(pointer, std::string("expected an object, got ") + shown(v));
    for (const auto& [key, value] : v.items()) {
      bool ok = false;
      for (const auto k : known) ok = ok || k == key;
      if (!ok) {
        std::string list;
        for (const auto k : known) {
          if (!list.empty()) list += ", ";
          list += k;
        }
        fail(child(pointer, key), "unknown key \"" + key + "\" (expected one of: " + list + ")");
      }
    }
  }

  const Json& need(const Json& obj, const std::string& pointer, std::string_view key) const {
    const auto it = obj.find(std::string(key));
    if (it == obj.end()) fail(pointer, "missing required key \"" + std::string(key) + "\"");
    return *it;
  }

  double number(const Json& v, const std::string& pointer) const {
    if (!v.is_number()) fail(pointer, "expected a number, got " + shown(v));
    return v.get<double>();
  }

  void number(const Json& obj, const std::string& pointer, std::string_view key,
              double& out) const {
    if (const auto it = obj.find(std::string(key)); it != obj.end()) {
      out = number(*it, child(pointer, key));
    }
  }

  bool boolean(const Json& v, const std::string& pointer) const {
    if (!v.is_boolean()) fail(pointer, "expected true or false, got " + shown(v));
    return v.get<bool>();
  }

  std::string string(const Json& v, const std::string& pointer) const {
    if (!v.is_string()) fail(pointer, "expected a string, got " + shown(v));
    return v.get<std::string>();
  }

  Vec2 point(const Json& v, const std::string& pointer) const {
    if (!v.is_array() || v.size() != 2) fail(pointer, "expected [x, y], got " + shown(v));
    return {number(v[0], child(pointer, 0)), number(v[1], child(pointer, 1))};
  }

  std::vector<Vec2> points(const Json& v, const std::string& pointer) const {
    if (!v.is_array()) fail(pointer, "expected an array of [x, y] points, got " + shown(v));
    std::vector<Vec2> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(point(v[i], child(pointer, i)));
    return out;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

using fuzzynav::support::line_column;

/// Parses, rejecting duplicate keys (nlohmann would keep the last one silently) with their
/// JSON pointer.
Json parse(std::string_view text, const std::string& source) {
  struct Frame {
    bool array = false;
    std::size_t count = 0;  // arrays: elements read so far
    std::string key;        // objects: the key being read
    std::unordered_set<std::string> keys;
  };
  std::vector<Frame> open;
  std::string duplicate;
  auto pointer = [&] {
    std::string p;
    for (std::size_t i = 0; i + 1 < open.size(); ++i) {
      p = open[i].array ? child(p, open[i].count) : child(p, open[i].key);
    }
    return p;
  };
  auto callback = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        open.push_back({event == Json::parse_event_t::array_start, 0, {}, {}});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!open.empty()) open.pop_back();
        if (!open.empty() && open.back().array) ++open.back().count;
        break;
      case Json::parse_event_t::key:
        if (!open.empty()) {
          std::string key = parsed.get<std::string>();
          if (!open.back().keys.insert(key).second && duplicate.empty()) {
            duplicate = child(pointer(), key) + ": duplicate key \"" + key + "\"";
          }
          open.back().key = std::move(key);
        }
        break;
      case Json::parse_event_t::value:
        if (!open.empty() && open.back().array) ++open.back().count;
        break;
    }
    return true;
  };
  if (const auto nul = fuzzynav::support::nul_byte_error(text)) throw Error(source + ":" + *nul);
  Json doc;
  try {
    doc = Json::parse(text.begin(), text.end(), callback);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    if (const auto colon = what.find(": ");
        colon != std::string::npos && what.find("parse error") != std::string::npos) {
      what = what.substr(what.find(": ", colon + 2) == std::string::npos
                             ? colon + 2
                             : what.find(": ", colon + 2) + 2);
    }
    throw Error(source + ":" + line_column(text, e.byte) + ": malformed JSON: " + what);
  } catch (const Json::exception& e) {
    // Other reader errors (a number beyond the double range): no position from nlohmann.
    std::string what = e.what();
    if (const auto end = what.find("] ");
        what.starts_with("[json.exception.") && end != std::string::npos) {
      what = what.substr(end + 2);
    }
    throw Error(source + ": malformed JSON: " + what);
  }
  if (!duplicate.empty()) throw Error(source + ": " + duplicate);
  return doc;
}

void read_vehicle(const Reader& r, const Json& v, const std::string& p, ScenarioSpec& s) {
  r.object(v, p, {"model", "tau_v", "tau_theta", "zeta"});
  if (const auto it = v.find("model"); it != v.end()) {
    const std::string model = r.string(*it, child(p, "model"));
    if (model == "paper") {
      s.model = VehicleModel::paper;
    } else if (model == "unicycle") {
      s.model = VehicleModel::unicycle;
    } else {
      r.fail(child(p, "model"), "expected \"paper\" or \"unicycle\", got \"" + model + "\"");
    }
  }
  r.number(v, p, "tau_v", s.autopilot.tau_v);
  r.number(v, p, "tau_theta", s.autopilot.tau_theta);
  r.number(v, p, "zeta", s.autopilot.zeta);
}

void read_path(const Reader& r, const Json& v, const std::string& p, PathSpec& path) {
  if (!v.is_object()) r.fail(p, "expected an object, got " + shown(v));
  const std::string kind = r.string(r.need(v, p, "kind"), child(p, "kind"));
  if (kind == "line" || kind == "polyline") {
    r.object(v, p, {"kind", "points", "speed"});
    path.kind = kind == "line" ? PathKind::line : PathKind::polyline;
    path.points = r.points(r.need(v, p, "points"), child(p, "points"));
    if (path.kind == PathKind::line && path.points.size() != 2) {
      r.fail(child(p, "points"),
             "a line needs exactly 2 points, got " + std::to_string(path.points.size()));
    }
    if (path.kind == PathKind::polyline && path.points.size() < 2) {
      r.fail(child(p, "points"),
             "a polyline needs at least 2 points, got " + std::to_string(path.points.size()));
    }
  } else if (kind == "arc") {
    r.object(v, p, {"kind", "centre", "radius", "start_angle", "sweep", "speed"});
    path.kind = PathKind::arc;
    path.points = {r.point(r.need(v, p, "centre"), child(p, "centre"))};
    path.radius = r.number(r.need(v, p, "radius"), child(p, "radius"));
    path.start_angle = r.number(r.need(v, p, "start_angle"), child(p, "start_angle"));
    path.sweep = r.number(r.need(v, p, "sweep"), child(p, "sweep"));
  } else {
    r.fail(child(p, "kind"), "expected \"line\", \"polyline\" or \"arc\", got \"" + kind + "\"");
  }
  path.speed = r.number(r.need(v, p, "speed"), child(p, "speed"));
  // The checks Path::from_spec makes too, here with the JSON pointer of the value.
  auto positive = [&](double x, std::string_view key) {
    if (!(std::isfinite(x) && x > 0.0)) {
      r.fail(child(p, key), "must be positive and finite, got " + detail::number_text(x));
    }
  };
  positive(path.speed, "speed");
  if (path.kind == PathKind::arc) {
    positive(path.radius, "radius");
    if (!(std::isfinite(path.sweep) && path.sweep != 0.0)) {
      r.fail(child(p, "sweep"),
             "must be finite and non-zero, got " + detail::number_text(path.sweep));
    }
  }
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const Vec2& q = path.points[i];
    if (!q.allFinite()) r.fail(child(child(p, "points"), i), "must be finite");
    if (path.kind != PathKind::arc && i > 0 && q == path.points[i - 1]) {
      r.fail(child(child(p, "points"), i), "repeats the point before it, " + detail::point_text(q) +
                                               ": consecutive points must be distinct");
    }
  }
}

ShapeSpec read_shape(const Reader& r, const Json& v, const std::string& p) {
  r.object(v, p, {"radius", "vertices"});
  const bool circle = v.contains("radius");
  const bool polygon = v.contains("vertices");
  if (circle == polygon) r.fail(p, "give exactly one of \"radius\" (circle) or \"vertices\"");
  if (circle) return CircleShape{r.number(v.at("radius"), child(p, "radius"))};
  return PolygonShape{r.points(v.at("vertices"), child(p, "vertices"))};
}

MotionSpec read_motion(const Reader& r, const Json& v, const std::string& p) {
  if (!v.is_object()) r.fail(p, "expected an object, got " + shown(v));
  const std::string type = r.string(r.need(v, p, "type"), child(p, "type"));
  if (type == "static") {
    r.object(v, p, {"type"});
    return StaticMotion{};
  }
  if (type == "constant-velocity") {
    r.object(v, p, {"type", "velocity"});
    return ConstantVelocityMotion{r.point(r.need(v, p, "velocity"), child(p, "velocity"))};
  }
  if (type == "waypoints") {
    r.object(v, p, {"type", "waypoints", "speed", "loop"});
    WaypointMotion m;
    m.waypoints = r.points(r.need(v, p, "waypoints"), child(p, "waypoints"));
    m.speed = r.number(r.need(v, p, "speed"), child(p, "speed"));
    if (const auto it = v.find("loop"); it != v.end()) m.loop = r.boolean(*it, child(p, "loop"));
    return m;
  }
  if (type == "pure-pursuit") {
    r.object(v, p, {"type", "speed", "max_turn_rate"});
    return PurePursuitMotion{r.number(r.need(v, p, "speed"), child(p, "speed")),
                             r.number(r.need(v, p, "max_turn_rate"), child(p, "max_turn_rate"))};
  }
  if (type == "proportional-navigation") {
    r.object(v, p, {"type", "speed", "max_turn_rate", "navigation_constant"});
    ProportionalNavigationMotion m;
    m.speed = r.number(r.need(v, p, "speed"), child(p, "speed"));
    m.max_turn_rate = r.number(r.need(v, p, "max_turn_rate"), child(p, "max_turn_rate"));
    r.number(v, p, "navigation_constant", m.navigation_constant);
    return m;
  }
  r.fail(child(p, "type"),
         "expected \"static\", \"constant-velocity\", \"waypoints\", \"pure-pursuit\" or "
         "\"proportional-navigation\", got \"" +
             type + "\"");
}

ObstacleSpec read_obstacle(const Reader& r, const Json& v, const std::string& p) {
  r.object(v, p, {"shape", "motion", "position", "heading"});
  ObstacleSpec o;
  o.shape = read_shape(r, r.need(v, p, "shape"), child(p, "shape"));
  o.position = r.point(r.need(v, p, "position"), child(p, "position"));
  r.number(v, p, "heading", o.heading);
  if (const auto it = v.find("motion"); it != v.end())
    o.motion = read_motion(r, *it, child(p, "motion"));
  return o;
}

}  // namespace

ScenarioSpec scenario_from_json(std::string_view text, const std::filesystem::path& base_dir,
                                std::string_view source) {
  const Reader r(source);
  const Json doc = parse(text, r.source());
  const std::string root;
  r.object(doc, root,
           {"$schema", "name", "description", "vehicle", "start", "path", "tracker", "sensor",
            "avoider", "rulebase", "obstacles", "duration", "step", "safety_radius",
            "rejoin_tolerance", "arrival_radius", "seed"});
  ScenarioSpec s;
  if (const auto it = doc.find("name"); it != doc.end()) s.name = r.string(*it, "/name");
  if (const auto it = doc.find("description"); it != doc.end()) {
    s.description = r.string(*it, "/description");
  }
  if (const auto it = doc.find("vehicle"); it != doc.end()) read_vehicle(r, *it, "/vehicle", s);
  read_path(r, r.need(doc, root, "path"), "/path", s.path);
  {
    // The start defaults to the path's start, its direction and its speed; "start" overrides
    // any of the three.
    const Path path = [&] {
      try {
        return Path::from_spec(s.path);
      } catch (const Error& e) {
        r.fail("/path", e.what());
      }
    }();
    const PathSample first = path.sample(0.0);
    s.start_position = first.position;
    s.start_heading = std::atan2(first.velocity.y(), first.velocity.x());
    s.start_speed = s.path.speed;
  }
  const auto start = doc.find("start");
  if (start != doc.end()) {
    r.object(*start, "/start", {"position", "heading", "speed"});
    if (const auto p = start->find("position"); p != start->end()) {
      s.start_position = r.point(*p, "/start/position");
    }
    r.number(*start, "/start", "heading", s.start_heading);
    r.number(*start, "/start", "speed", s.start_speed);
  }
  if (s.model == VehicleModel::paper && s.start_position.norm() > 0.0) {
    const bool given = start != doc.end() && start->contains("position");
    r.fail(given ? "/start/position" : (s.path.kind == PathKind::arc ? "/path" : "/path/points/0"),
           std::string("the paper model starts at its departure point, the origin; ") +
               (given ? "this start is " : "this path starts at ") +
               detail::point_text(s.start_position));
  }
  if (const auto it = doc.find("tracker"); it != doc.end()) {
    r.object(*it, "/tracker",
             {"kp", "kd", "speed_min", "speed_max", "heading_step_max", "singular_radius",
              "look_ahead"});
    r.number(*it, "/tracker", "kp", s.tracker.gains.kp);
    r.number(*it, "/tracker", "kd", s.tracker.gains.kd);
    r.number(*it, "/tracker", "speed_min", s.tracker.limits.speed_min);
    r.number(*it, "/tracker", "speed_max", s.tracker.limits.speed_max);
    r.number(*it, "/tracker", "heading_step_max", s.tracker.limits.heading_step_max);
    r.number(*it, "/tracker", "singular_radius", s.tracker.singular_radius);
    r.number(*it, "/tracker", "look_ahead", s.tracker.look_ahead);
  }
  if (const auto it = doc.find("sensor"); it != doc.end()) {
    r.object(*it, "/sensor", {"range", "field_of_view", "range_noise_sd", "bearing_noise_sd"});
    r.number(*it, "/sensor", "range", s.sensor.range);
    r.number(*it, "/sensor", "field_of_view", s.sensor.field_of_view);
    r.number(*it, "/sensor", "range_noise_sd", s.sensor.range_noise_sd);
    r.number(*it, "/sensor", "bearing_noise_sd", s.sensor.bearing_noise_sd);
  }
  if (const auto it = doc.find("avoider"); it != doc.end()) {
    r.object(*it, "/avoider",
             {"engage_distance", "release_distance", "release_time", "hold_distance",
              "head_on_band", "weight_floor", "escape_speed", "aim", "gap_clearance",
              "side_hysteresis", "turn_gain", "turn_limit_clearance", "rejoin_look_ahead",
              "rejoin_turn_rate", "kind", "potential_field", "velocity_obstacle"});
    r.number(*it, "/avoider", "engage_distance", s.avoider.engage_distance);
    r.number(*it, "/avoider", "release_distance", s.avoider.release_distance);
    r.number(*it, "/avoider", "release_time", s.avoider.release_time);
    r.number(*it, "/avoider", "head_on_band", s.avoider.head_on_band);
    r.number(*it, "/avoider", "weight_floor", s.avoider.weight_floor);
    r.number(*it, "/avoider", "escape_speed", s.avoider.escape_speed);
    r.number(*it, "/avoider", "hold_distance", s.avoider.hold_distance);
    r.number(*it, "/avoider", "gap_clearance", s.avoider.gap_clearance);
    r.number(*it, "/avoider", "side_hysteresis", s.avoider.side_hysteresis);
    r.number(*it, "/avoider", "turn_gain", s.avoider.turn_gain);
    r.number(*it, "/avoider", "turn_limit_clearance", s.avoider.turn_limit_clearance);
    r.number(*it, "/avoider", "rejoin_look_ahead", s.avoider.rejoin_look_ahead);
    r.number(*it, "/avoider", "rejoin_turn_rate", s.avoider.rejoin_turn_rate);
    if (const auto kind = it->find("kind"); kind != it->end()) {
      const std::string v = r.string(*kind, "/avoider/kind");
      if (v == "fuzzy") {
        s.avoider_kind = AvoiderKind::fuzzy;
      } else if (v == "apf") {
        s.avoider_kind = AvoiderKind::potential_field;
      } else if (v == "velocity-obstacle") {
        s.avoider_kind = AvoiderKind::velocity_obstacle;
      } else {
        r.fail("/avoider/kind",
               "expected \"fuzzy\", \"apf\" or \"velocity-obstacle\", got \"" + v + "\"");
      }
    }
    if (const auto pf = it->find("potential_field"); pf != it->end()) {
      const std::string at = "/avoider/potential_field";
      PotentialFieldParams& q = s.potential_field;
      r.object(
          *pf, at,
          {"carrot_distance", "attraction_gain", "influence_distance", "repulsion_gain",
           "min_clearance", "vortex_gain", "closing_gain", "closing_time", "backward_slowdown"});
      r.number(*pf, at, "carrot_distance", q.carrot_distance);
      r.number(*pf, at, "attraction_gain", q.attraction_gain);
      r.number(*pf, at, "influence_distance", q.influence_distance);
      r.number(*pf, at, "repulsion_gain", q.repulsion_gain);
      r.number(*pf, at, "min_clearance", q.min_clearance);
      r.number(*pf, at, "vortex_gain", q.vortex_gain);
      r.number(*pf, at, "closing_gain", q.closing_gain);
      r.number(*pf, at, "closing_time", q.closing_time);
      r.number(*pf, at, "backward_slowdown", q.backward_slowdown);
    }
    if (const auto vo = it->find("velocity_obstacle"); vo != it->end()) {
      const std::string at = "/avoider/velocity_obstacle";
      VelocityObstacleParams& q = s.velocity_obstacle;
      r.object(*vo, at,
               {"carrot_distance", "margin", "horizon", "heading_resolution", "speed_levels",
                "speed_low", "speed_high", "side_penalty", "turn_gain", "escape_time"});
      r.number(*vo, at, "carrot_distance", q.carrot_distance);
      r.number(*vo, at, "margin", q.margin);
      r.number(*vo, at, "horizon", q.horizon);
      r.number(*vo, at, "heading_resolution", q.heading_resolution);
      if (const auto n = vo->find("speed_levels"); n != vo->end()) {
        const double levels = r.number(*n, at + "/speed_levels");
        if (!(levels >= 1.0 && levels <= 64.0 && levels == std::floor(levels))) {
          r.fail(at + "/speed_levels",
                 "expected a whole number in [1, 64], got " + fuzzy::format_number(levels));
        }
        q.speed_levels = static_cast<int>(levels);
      }
      r.number(*vo, at, "speed_low", q.speed_low);
      r.number(*vo, at, "speed_high", q.speed_high);
      r.number(*vo, at, "side_penalty", q.side_penalty);
      r.number(*vo, at, "turn_gain", q.turn_gain);
      r.number(*vo, at, "escape_time", q.escape_time);
    }
    if (const auto aim = it->find("aim"); aim != it->end()) {
      const std::string v = r.string(*aim, "/avoider/aim");
      if (const std::optional<AvoiderParams::Aim> a = aim_from_string(v)) {
        s.avoider.aim = *a;
      } else {
        r.fail("/avoider/aim", "expected \"nearest\" or \"silhouette\", got \"" + v + "\"");
      }
    }
  }
  {
    const std::filesystem::path rel = r.string(r.need(doc, root, "rulebase"), "/rulebase");
    s.rulebase = (rel.is_absolute() || base_dir.empty() ? rel : base_dir / rel).string();
  }
  if (const auto it = doc.find("obstacles"); it != doc.end()) {
    if (!it->is_array()) r.fail("/obstacles", "expected an array, got " + shown(*it));
    for (std::size_t i = 0; i < it->size(); ++i) {
      s.obstacles.push_back(read_obstacle(r, (*it)[i], child("/obstacles", i)));
    }
  }
  s.duration = r.number(r.need(doc, root, "duration"), "/duration");
  r.number(doc, root, "step", s.step);
  r.number(doc, root, "safety_radius", s.safety_radius);
  r.number(doc, root, "rejoin_tolerance", s.rejoin_tolerance);
  r.number(doc, root, "arrival_radius", s.arrival_radius);
  if (const auto it = doc.find("seed"); it != doc.end()) {
    if (!it->is_number_unsigned()) r.fail("/seed", "expected an integer >= 0, got " + shown(*it));
    s.seed = it->get<std::uint64_t>();
  }
  try {
    s.validate();
  } catch (const Error& e) {
    throw Error(r.source() + ": " + e.what());
  }
  return s;
}

ScenarioSpec load_scenario(const std::filesystem::path& path) {
  std::string text;
  try {
    text = fuzzynav::support::read_file(path, "scenario file");
  } catch (const fuzzynav::support::FileError& e) {
    if (e.kind() == fuzzynav::support::FileError::Kind::cannot_open) {
      // e.what() is "path: cannot open: reason"; keep the OS's reason.
      const std::string what = e.what();
      const std::string::size_type reason = what.rfind(": ");
      throw Error(path.string() + ": cannot open the scenario file" +
                  (reason == std::string::npos ? std::string() : what.substr(reason)));
    }
    throw Error(e.what());
  }
  ScenarioSpec s = scenario_from_json(text, path.parent_path(), path.string());
  if (s.name.empty()) s.name = path.stem().string();
  return s;
}

void save_scenario(const ScenarioSpec& spec, const std::filesystem::path& path) {
  const std::string text = scenario_to_json(spec);  // before touching the disk
  try {
    fuzzynav::support::write_file(path, text);
  } catch (const fuzzynav::support::FileError& e) {
    throw Error(e.what());
  }
}

namespace {

Json point_json(const Vec2& p) { return Json::array({p.x(), p.y()}); }

Json points_json(const std::vector<Vec2>& ps) {
  Json a = Json::array();
  for (const Vec2& p : ps) a.push_back(point_json(p));
  return a;
}

struct MotionWriter {
  Json operator()(const StaticMotion&) const { return {{"type", "static"}}; }
  Json operator()(const ConstantVelocityMotion& m) const {
    return {{"type", "constant-velocity"}, {"velocity", point_json(m.velocity)}};
  }
  Json operator()(const WaypointMotion& m) const {
    return {{"type", "waypoints"},
            {"waypoints", points_json(m.waypoints)},
            {"speed", m.speed},
            {"loop", m.loop}};
  }
  Json operator()(const PurePursuitMotion& m) const {
    return {{"type", "pure-pursuit"}, {"speed", m.speed}, {"max_turn_rate", m.max_turn_rate}};
  }
  Json operator()(const ProportionalNavigationMotion& m) const {
    return {{"type", "proportional-navigation"},
            {"speed", m.speed},
            {"max_turn_rate", m.max_turn_rate},
            {"navigation_constant", m.navigation_constant}};
  }
};

}  // namespace

std::string scenario_to_json(const ScenarioSpec& s) {
  Json doc;
  doc["name"] = s.name;
  doc["description"] = s.description;
  doc["vehicle"] = {{"model", to_string(s.model)},
                    {"tau_v", s.autopilot.tau_v},
                    {"tau_theta", s.autopilot.tau_theta},
                    {"zeta", s.autopilot.zeta}};
  doc["start"] = {{"position", point_json(s.start_position)},
                  {"heading", s.start_heading},
                  {"speed", s.start_speed}};
  Json path;
  switch (s.path.kind) {
    case PathKind::line:
    case PathKind::polyline:
      path["kind"] = s.path.kind == PathKind::line ? "line" : "polyline";
      path["points"] = points_json(s.path.points);
      break;
    case PathKind::arc:
      path["kind"] = "arc";
      path["centre"] =
          s.path.points.empty() ? point_json(Vec2::Zero()) : point_json(s.path.points[0]);
      path["radius"] = s.path.radius;
      path["start_angle"] = s.path.start_angle;
      path["sweep"] = s.path.sweep;
      break;
  }
  path["speed"] = s.path.speed;
  doc["path"] = path;
  doc["tracker"] = {{"kp", s.tracker.gains.kp},
                    {"kd", s.tracker.gains.kd},
                    {"speed_min", s.tracker.limits.speed_min},
                    {"speed_max", s.tracker.limits.speed_max},
                    {"heading_step_max", s.tracker.limits.heading_step_max},
                    {"singular_radius", s.tracker.singular_radius},
                    {"look_ahead", s.tracker.look_ahead}};
  doc["sensor"] = {{"range", s.sensor.range},
                   {"field_of_view", s.sensor.field_of_view},
                   {"range_noise_sd", s.sensor.range_noise_sd},
                   {"bearing_noise_sd", s.sensor.bearing_noise_sd}};
  doc["avoider"] = {{"engage_distance", s.avoider.engage_distance},
                    {"release_distance", s.avoider.release_distance},
                    {"release_time", s.avoider.release_time},
                    {"head_on_band", s.avoider.head_on_band},
                    {"weight_floor", s.avoider.weight_floor},
                    {"escape_speed", s.avoider.escape_speed},
                    {"hold_distance", s.avoider.hold_distance},
                    {"aim", std::string(to_string(s.avoider.aim))},
                    {"gap_clearance", s.avoider.gap_clearance},
                    {"side_hysteresis", s.avoider.side_hysteresis},
                    {"turn_gain", s.avoider.turn_gain},
                    {"turn_limit_clearance", s.avoider.turn_limit_clearance},
                    {"rejoin_look_ahead", s.avoider.rejoin_look_ahead},
                    {"rejoin_turn_rate", s.avoider.rejoin_turn_rate},
                    {"kind", to_string(s.avoider_kind)}};
  if (s.avoider_kind == AvoiderKind::potential_field) {
    const PotentialFieldParams& q = s.potential_field;
    doc["avoider"]["potential_field"] = {{"carrot_distance", q.carrot_distance},
                                         {"attraction_gain", q.attraction_gain},
                                         {"influence_distance", q.influence_distance},
                                         {"repulsion_gain", q.repulsion_gain},
                                         {"min_clearance", q.min_clearance},
                                         {"vortex_gain", q.vortex_gain},
                                         {"closing_gain", q.closing_gain},
                                         {"closing_time", q.closing_time},
                                         {"backward_slowdown", q.backward_slowdown}};
  }
  if (s.avoider_kind == AvoiderKind::velocity_obstacle) {
    const VelocityObstacleParams& q = s.velocity_obstacle;
    doc["avoider"]["velocity_obstacle"] = {{"carrot_distance", q.carrot_distance},
                                           {"margin", q.margin},
                                           {"horizon", q.horizon},
                                           {"heading_resolution", q.heading_resolution},
                                           {"speed_levels", q.speed_levels},
                                           {"speed_low", q.speed_low},
                                           {"speed_high", q.speed_high},
                                           {"side_penalty", q.side_penalty},
                                           {"turn_gain", q.turn_gain},
                                           {"escape_time", q.escape_time}};
  }
  doc["rulebase"] = s.rulebase;
  Json obstacles = Json::array();
  for (const ObstacleSpec& o : s.obstacles) {
    Json shape;
    if (const auto* c = std::get_if<CircleShape>(&o.shape)) {
      shape["radius"] = c->radius;
    } else {
      shape["vertices"] = points_json(std::get<PolygonShape>(o.shape).vertices);
    }
    obstacles.push_back({{"shape", shape},
                         {"position", point_json(o.position)},
                         {"heading", o.heading},
                         {"motion", std::visit(MotionWriter{}, o.motion)}});
  }
  doc["obstacles"] = obstacles;
  doc["duration"] = s.duration;
  doc["step"] = s.step;
  doc["safety_radius"] = s.safety_radius;
  doc["rejoin_tolerance"] = s.rejoin_tolerance;
  doc["arrival_radius"] = s.arrival_radius;
  doc["seed"] = s.seed;
  return doc.dump(2) + "\n";
}

}  // namespace uav
