#include <uav/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <variant>

namespace uav {
namespace {

/// Bearings at least this far off the nose are abeam or behind, rad.
constexpr double k_abeam = std::numbers::pi / 2.0 - 1e-9;
/// Bearings closer than this to the nose are in front (alpha's Heading and Fit terms), rad.
constexpr double k_front = std::numbers::pi / 4.0;

[[noreturn]] void bad(std::string_view pointer, std::string_view what, double value) {
  std::ostringstream os;
  os << pointer << ": " << what << ", got " << value;
  throw Error(os.str());
}

void positive(std::string_view pointer, double value) {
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

State initial_state(const ScenarioSpec& spec) {
  if (spec.model == VehicleModel::paper) {
    return paper_state(spec.start_position, spec.start_speed, spec.start_heading);
  }
  return UnicycleState{spec.start_position, spec.start_heading, spec.start_speed, 0.0};
}

/// The avoider's (speed, change of the direction of motion) as autopilot commands.
/// Unicycle: heading = direction of motion, so theta_c = psi + dtheta. Paper model: the motion
/// is X' = J (v, theta'), so the wanted velocity w = speed (cos, sin)(course + dtheta) needs
/// v = w . e_r and theta' = w . e_theta / l; the heading hold turns at theta' in steady state
/// when theta_c - theta = (b1 / b0) theta'.
Command avoid_command(const Autopilot& ap, const State& s, const AvoidanceDecision& d) {
  if (const auto* u = std::get_if<UnicycleState>(&s)) {
    return {d.speed, u->psi + d.heading_change};
  }
  const auto& p = std::get<PaperState>(s);
  const double relative = wrap_angle(course(s) + d.heading_change - p.theta);
  const double radial = d.speed * std::cos(relative);
  const double rate = d.speed * std::sin(relative) / std::max(p.l, 1.0);
  return {radial, p.theta + ap.b1() / ap.b0() * rate};
}

double unwrapped_heading(const State& s) {
  if (const auto* u = std::get_if<UnicycleState>(&s)) return u->psi;
  return std::get<PaperState>(s).theta;
}

bool arrived_at(const Path& path, const Vec2& p, double radius) {
  if ((p - path.end()).norm() > radius) return false;
  // Near the end along the path too, so a closed path does not "arrive" at its start.
  return path.project(p).arc_length >= path.length() - 2.0 * radius;
}

}  // namespace

const char* to_string(Mode mode) noexcept {
  switch (mode) {
    case Mode::track:
      return "track";
    case Mode::avoid:
      return "avoid";
    case Mode::rejoin:
      return "rejoin";
  }
  return "track";
}

void ScenarioSpec::validate() const {
  located("/vehicle", [&] { autopilot.validate(); });
  if (!start_position.allFinite()) bad("/start/position", "must be finite", start_position.x());
  if (!std::isfinite(start_heading)) bad("/start/heading", "must be finite", start_heading);
  if (!(std::isfinite(start_speed) && start_speed >= 0.0)) {
    bad("/start/speed", "must be finite and >= 0", start_speed);
  }
  if (model == VehicleModel::paper && start_position.norm() > 0.0) {
    // The paper's model is polar about the departure point: it starts there.
    bad("/start/position", "the paper model starts at the origin (its departure point); |p| is",
        start_position.norm());
  }
  located("/path", [&] { (void)Path::from_spec(path); });
  located("/tracker", [&] { tracker.validate(); });
  uav::validate(sensor, "/sensor");
  avoider.validate("/avoider");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    uav::validate(obstacles[i], "/obstacles/" + std::to_string(i));
  }
  positive("/duration", duration);
  if (!(std::isfinite(step) && step > 0.0 && step <= 1.0)) bad("/step", "must be in (0, 1]", step);
  if (duration / step > 1e7) bad("/step", "gives more than 1e7 steps for the duration", step);
  if (!(std::isfinite(safety_radius) && safety_radius >= 0.0)) {
    bad("/safety_radius", "must be finite and >= 0", safety_radius);
  }
  positive("/rejoin_tolerance", rejoin_tolerance);
  positive("/arrival_radius", arrival_radius);
}

Metrics compute_metrics(const ScenarioSpec& spec, const Path& path,
                        const std::vector<Sample>& samples, std::vector<Episode>& episodes) {
  Metrics m;
  m.min_clearance = std::numeric_limits<double>::infinity();
  m.avoidances = episodes.size();
  if (samples.empty()) return m;
  double sum_sq = 0.0;
  double flown = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    m.min_clearance = std::min(m.min_clearance, s.nearest);
    if (s.nearest < 0.0) m.collision = true;
    sum_sq += s.cross_track * s.cross_track;
    m.cross_track_max = std::max(m.cross_track_max, std::abs(s.cross_track));
    if (s.mode == Mode::avoid) m.time_avoiding += spec.step;
    if (k > 0) {
      flown += (s.position - samples[k - 1].position).norm();
      if (s.mode != samples[k - 1].mode) ++m.mode_switches;
    }
    if (!m.arrival_time && arrived_at(path, s.position, spec.arrival_radius)) {
      m.arrival_time = s.t;
    }
  }
  m.cross_track_rms = std::sqrt(sum_sq / static_cast<double>(samples.size()));
  m.path_length_ratio = flown / path.length();
  m.duration = samples.back().t;
  for (Episode& e : episodes) {
    if (!e.rejoined) {
      m.rejoined = false;
      continue;
    }
    const double wait = *e.rejoined - e.end;
    m.time_to_rejoin = m.time_to_rejoin ? std::max(*m.time_to_rejoin, wait) : wait;
  }
  return m;
}

Simulation::Simulation(ScenarioSpec spec)
    : Simulation(spec, [&] {
        spec.validate();
        return Avoider::load(spec.rulebase, spec.avoider);
      }()) {}

Simulation::Simulation(ScenarioSpec spec, Avoider avoider)
    : spec_((spec.validate(), std::move(spec))),
      path_(Path::from_spec(spec_.path)),
      tracker_(spec_.autopilot,
               [&] {
                 TrackerParams p = spec_.tracker;
                 p.hold_time = spec_.step;
                 return p;
               }()),
      avoider_(std::move(avoider)) {}

Command Simulation::guard(const State& s, const Command& u,
                          std::span<const Detection> detections) const {
  // The change of course the command asks for: the unicycle's heading is its course; the
  // paper model settles at theta' = (b0 / b1)(theta_c - theta), moving along
  // J (v_c, theta') = theta + atan2(l theta', v_c).
  const double now = course(s);
  double wanted = 0.0;
  if (const auto* c = std::get_if<UnicycleState>(&s)) {
    wanted = wrap_angle(u.heading - c->psi);
  } else {
    const auto& p = std::get<PaperState>(s);
    const double rate = spec_.autopilot.b0() / spec_.autopilot.b1() * (u.heading - p.theta);
    wanted = wrap_angle(p.theta + std::atan2(p.l * rate, u.speed) - now);
  }
  // Each obstacle point near enough must stay abeam or behind: a point at bearing alpha > 0
  // (left) allows turns up to alpha - pi/2, one on the right turns down to alpha + pi/2.
  double lo = -std::numbers::pi;
  double hi = std::numbers::pi;
  for (const Detection& d : detections) {
    if (!(d.d < spec_.avoider.engage_distance)) continue;
    if (d.alpha >= 0.0) {
      hi = std::min(hi, d.alpha - std::numbers::pi / 2.0);
    } else {
      lo = std::max(lo, d.alpha + std::numbers::pi / 2.0);
    }
  }
  if (wanted >= lo && wanted <= hi) return u;
  const double allowed = lo > hi ? 0.5 * (lo + hi) : std::clamp(wanted, lo, hi);
  return saturate(avoid_command(spec_.autopilot, s, {spec_.path.speed, allowed, 0, true}),
                  unwrapped_heading(s), spec_.tracker.limits);
}

Result Simulation::run() {
  Result result;
  result.name = spec_.name;
  const double dt = spec_.step;
  const auto steps = static_cast<std::size_t>(std::ceil(spec_.duration / dt - 1e-9));

  std::vector<Obstacle> obstacles;
  obstacles.reserve(spec_.obstacles.size());
  for (std::size_t i = 0; i < spec_.obstacles.size(); ++i) {
    obstacles.emplace_back(spec_.obstacles[i], "/obstacles/" + std::to_string(i));
  }
  SensorSpec sensor_spec = spec_.sensor;
  sensor_spec.seed = spec_.seed;
  Sensor sensor(sensor_spec, "/sensor");
  avoider_.reset();

  result.samples.reserve(steps + 1);
  result.obstacle_poses.assign(obstacles.size(), {});
  for (auto& poses : result.obstacle_poses) poses.reserve(steps + 1);

  State state = initial_state(spec_);
  std::vector<Detection> detections;
  detections.reserve(obstacles.size());
  Mode mode = Mode::track;
  double t_ref = 0.0;  // where on the path's timetable the reference is
  double clear_for = 0.0;
  double last_avoid_speed = spec_.path.speed;

  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vec2 pos = position(state);
    const Vec2 vel = velocity(state);
    const double dir = course(state);
    sensor.sense(pos, dir, obstacles, detections);
    const PathProjection proj = path_.project(pos);

    // Arbitration: engage below engage_distance; release after release_time with nothing
    // nearer than release_distance; back to "track" once within rejoin_tolerance.
    // Threats: obstacles ahead of the beam (|alpha| < pi/2, in the obstacle's frame); one
    // abeam or behind, where alpha's Leaving terms are fully true, is being left behind. While
    // rejoining, only an obstacle in front (|alpha| < pi/4) calls the avoider back: one being
    // passed is kept abeam by the guard below instead.
    double nearest_seen = std::numeric_limits<double>::infinity();
    double nearest_front = std::numeric_limits<double>::infinity();
    for (const Detection& d : detections) {
      const double bearing = std::abs(Avoider::relative_bearing(d, vel));
      if (bearing < k_abeam) nearest_seen = std::min(nearest_seen, d.d);
      if (bearing < k_front) nearest_front = std::min(nearest_front, d.d);
    }
    if (mode != Mode::avoid) {
      const double threat = mode == Mode::track ? nearest_seen : nearest_front;
      if (threat < spec_.avoider.engage_distance) {
        // Engaging again before the path was rejoined continues the same episode.
        if (mode == Mode::track) result.episodes.push_back({t, t, std::nullopt});
        mode = Mode::avoid;
        clear_for = 0.0;
      }
    } else if (nearest_seen < spec_.avoider.release_distance) {
      clear_for = 0.0;
    } else {
      clear_for += dt;
      if (clear_for >= spec_.avoider.release_time - 1e-12) {
        mode = Mode::rejoin;
        result.episodes.back().end = t;
        // The reference restarts beside the UAV: the tracker rejoins the path, it does not
        // chase the point the timetable reached meanwhile.
        t_ref = proj.time;
        avoider_.reset();
      }
    }
    if (mode == Mode::rejoin && std::abs(proj.cross_track) <= spec_.rejoin_tolerance) {
      mode = Mode::track;
      result.episodes.back().rejoined = t;
    }
    if (mode == Mode::avoid) result.episodes.back().end = t;

    Sample s;
    s.t = t;
    s.position = pos;
    s.heading = dir;
    s.speed = vel.norm();
    s.mode = mode;
    s.cross_track = proj.cross_track;
    s.nearest = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : obstacles) s.nearest = std::min(s.nearest, o.signed_distance(pos));
    s.detections = detections.size();
    result.samples.push_back(s);
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      result.obstacle_poses[i].push_back({obstacles[i].position(), obstacles[i].heading()});
    }
    if (k == steps) break;
    if (t_ref >= path_.duration() && arrived_at(path_, pos, spec_.arrival_radius)) break;

    Command u;
    if (mode == Mode::avoid) {
      const AvoidanceDecision d = avoider_.decide(detections, vel);
      if (d.valid) {
        last_avoid_speed = d.speed;
        u = saturate(avoid_command(spec_.autopilot, state, d), unwrapped_heading(state),
                     spec_.tracker.limits);
      } else {
        // Nothing in view while waiting out release_time: hold the course and the speed.
        u = saturate(avoid_command(spec_.autopilot, state, {last_avoid_speed, 0.0, 0, true}),
                     unwrapped_heading(state), spec_.tracker.limits);
      }
    } else {
      u = guard(state, tracker_.command(state, path_.sample(t_ref)), detections);
    }
    state = step(spec_.autopilot, state, u, dt);
    for (Obstacle& o : obstacles) o.update(dt, pos, vel);
    t_ref += dt;
  }
  result.metrics = compute_metrics(spec_, path_, result.samples, result.episodes);
  return result;
}

}  // namespace uav
