#include <uav/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace uav {
namespace {

[[noreturn]] void bad(const std::string& pointer, std::string_view what, double value) {
  std::ostringstream os;
  os << pointer << ": " << what << ", got " << value;
  throw Error(os.str());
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
    std::ostringstream os;
    os << pointer << ": coordinates must be finite and at most 1e9 ft, got [" << p.x() << ", "
       << p.y() << "]";
    throw Error(os.str());
  }
}

/// Magnitude limits beyond the obstacle's own validation (which checks finiteness and shape).
void validate_obstacle(const ObstacleSpec& o, const std::string& where) {
  uav::validate(o, where);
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
Command avoid_command(const Autopilot& ap, const State& s, const AvoidanceDecision& d,
                      double singular_radius) {
  if (const auto* u = std::get_if<UnicycleState>(&s)) {
    return {d.speed, u->psi + d.heading_change};
  }
  const auto& p = std::get<PaperState>(s);
  const double relative = wrap_angle(course(s) + d.heading_change - p.theta);
  const double radial = d.speed * std::cos(relative);
  const double rate = d.speed * std::sin(relative) / std::max(p.l, singular_radius);
  return {radial, p.theta + ap.b1() / ap.b0() * rate};
}

double unwrapped_heading(const State& s) {
  if (const auto* u = std::get_if<UnicycleState>(&s)) return u->psi;
  return std::get<PaperState>(s).theta;
}

/// The point the tracker steers onto the path: the look-ahead point for the unicycle, the
/// UAV itself for the paper model (Sample::heading is the unicycle's heading).
Vec2 control_point(const ScenarioSpec& spec, const Vec2& position, double heading) {
  if (spec.model == VehicleModel::paper) return position;
  return position + spec.tracker.look_ahead * Vec2(std::cos(heading), std::sin(heading));
}

bool arrived_at(const Path& path, const Vec2& p, double radius) {
  if ((p - path.end()).norm() > radius) return false;
  // Near the end along the path too, so a closed path does not "arrive" at its start.
  return path.project(p).arc_length >= path.length() - 2.0 * radius;
}

}  // namespace

const char* to_string(VehicleModel model) noexcept {
  return model == VehicleModel::paper ? "paper" : "unicycle";
}

bool passed(const ScenarioSpec& spec, const Metrics& m) noexcept {
  return !m.collision && m.min_clearance >= spec.safety_radius && m.arrival_time.has_value() &&
         m.rejoined;
}

void ScenarioSpec::validate() const {
  located("/vehicle", [&] { autopilot.validate(); });
  coordinate("/start/position", start_position);
  if (!std::isfinite(start_heading)) bad("/start/heading", "must be finite", start_heading);
  if (!(std::isfinite(start_speed) && start_speed >= 0.0 && start_speed <= k_max_speed)) {
    bad("/start/speed", "must be in [0, 1e5] ft/s", start_speed);
  }
  if (model == VehicleModel::paper && start_position.norm() > 0.0) {
    // The paper's model is polar about the departure point: it starts there.
    std::ostringstream os;
    os << "/start/position: the paper model starts at its departure point, the origin; this "
          "start is ["
       << start_position.x() << ", " << start_position.y() << "]";
    throw Error(os.str());
  }
  located("/path", [&] { (void)Path::from_spec(path); });
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    coordinate("/path/points/" + std::to_string(i), path.points[i]);
  }
  if (path.speed > k_max_speed) bad("/path/speed", "must be at most 1e5 ft/s", path.speed);
  if (path.kind == PathKind::arc && path.radius > k_max_coordinate) {
    bad("/path/radius", "must be at most 1e9 ft", path.radius);
  }
  located("/tracker", [&] { tracker.validate(); });
  if (tracker.limits.speed_max > k_max_speed) {
    bad("/tracker/speed_max", "must be at most 1e5 ft/s", tracker.limits.speed_max);
  }
  uav::validate(sensor, "/sensor");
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
    std::ostringstream os;
    os << "/step: the UAV can fly step x tracker speed_max = " << hop
       << " ft between samples, more than the safety radius (or 1 ft): an obstacle could be "
          "crossed unseen; got "
       << step;
    throw Error(os.str());
  }
  positive("/rejoin_tolerance", rejoin_tolerance);
  positive("/arrival_radius", arrival_radius);
  // The UAV must start clear of every obstacle, by the safety radius.
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle o(obstacles[i]);
    const double gap = o.signed_distance(start_position);
    if (gap < safety_radius) {
      std::ostringstream os;
      os << "/obstacles/" << i << ": the UAV starts " << (gap < 0.0 ? "inside" : "within")
         << " this obstacle's safety radius (distance " << gap << " ft, safety radius "
         << safety_radius << " ft)";
      throw Error(os.str());
    }
  }
}

Metrics compute_metrics(const ScenarioSpec& spec, const Path& path,
                        const std::vector<Sample>& samples, const std::vector<Episode>& episodes) {
  Metrics m;
  m.min_clearance = std::numeric_limits<double>::infinity();
  m.avoidances = episodes.size();
  if (samples.empty()) return m;
  double sum_sq = 0.0;
  double flown = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    // A non-finite distance (an obstacle state gone to NaN) counts as a collision: never a
    // silently good clearance.
    if (!(s.nearest >= 0.0)) m.collision = true;
    m.min_clearance = std::isnan(s.nearest) ? -std::numeric_limits<double>::infinity()
                                            : std::min(m.min_clearance, s.nearest);
    sum_sq += s.cross_track * s.cross_track;
    m.cross_track_max = std::max(m.cross_track_max, std::abs(s.cross_track));
    if (k > 0) {
      // Over the interval before sample k, the mode of sample k - 1 was in force.
      if (samples[k - 1].mode == Mode::avoid) m.time_avoiding += s.t - samples[k - 1].t;
      flown += (s.position - samples[k - 1].position).norm();
      if (s.mode != samples[k - 1].mode) ++m.mode_switches;
    }
    if (!m.arrival_time &&
        arrived_at(path, control_point(spec, s.position, s.heading), spec.arrival_radius)) {
      m.arrival_time = s.t;
    }
  }
  m.cross_track_rms = std::sqrt(sum_sq / static_cast<double>(samples.size()));
  m.path_length_ratio = flown / path.length();
  m.duration = samples.back().t;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const Episode& e = episodes[i];
    if (!e.rejoined) {
      // The run stopped on arrival while this last avoidance was still rejoining: n/a.
      const bool ended_by_arrival =
          i + 1 == episodes.size() && m.arrival_time && *m.arrival_time >= samples.back().t - 1e-9;
      if (!ended_by_arrival) m.rejoined = false;
      continue;
    }
    const double wait = *e.rejoined - e.end;
    m.time_to_rejoin = m.time_to_rejoin ? std::max(*m.time_to_rejoin, wait) : wait;
  }
  return m;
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

std::unique_ptr<AvoidancePolicy> make_policy(const ScenarioSpec& spec) {
  switch (spec.avoider_kind) {
    case AvoiderKind::potential_field:
      return std::make_unique<PotentialFieldAvoider>(spec.potential_field);
    case AvoiderKind::velocity_obstacle:
      return std::make_unique<VelocityObstacleAvoider>(spec.velocity_obstacle);
    case AvoiderKind::fuzzy:
      break;
  }
  return std::make_unique<Avoider>(Avoider::load(spec.rulebase, spec.avoider));
}

Simulation::Simulation(ScenarioSpec spec)
    : Simulation(
          spec, *[&] {
            spec.validate();
            return make_policy(spec);
          }()) {}

Simulation::Simulation(ScenarioSpec spec, Avoider avoider)
    : Simulation(
          [&] {
            // The avoider's own settings govern the hand-over too.
            spec.avoider = avoider.params();
            return std::move(spec);
          }(),
          static_cast<const AvoidancePolicy&>(avoider)) {}

Simulation::Simulation(ScenarioSpec spec, const AvoidancePolicy& policy)
    : spec_([&] {
        spec.validate();
        return std::move(spec);
      }()),
      path_(Path::from_spec(spec_.path)),
      tracker_(spec_.autopilot,
               [&] {
                 TrackerParams p = spec_.tracker;
                 p.hold_time = spec_.step;
                 return p;
               }()),
      policy_(policy.clone()) {}

Command Simulation::guard(const State& s, const Command& u,
                          std::span<const Detection> detections) const {
  const Vec2 vel = velocity(s);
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
  if (spec_.avoider.aim == AvoiderParams::Aim::silhouette) {
    // The course must stay out of every near obstacle's collision cone: its silhouette, each
    // edge widened by the clearance seen at that edge point's distance (a course at angle
    // beta off the line of sight to a point at distance r passes it at r sin beta). Inside one
    // (or a chain of overlapping ones), the nearer edge of their union is taken.
    const Vec2 here = position(s);
    auto cone = [&](const Detection& d, double& a, double& b) {
      if (!(d.d < spec_.avoider.engage_distance)) return false;
      const CollisionCone c = collision_cone(d, here, vel, now, spec_.avoider.gap_clearance);
      a = c.right;
      b = c.left;
      return std::isfinite(a) && std::isfinite(b);
    };
    double lo = wanted;
    double hi = wanted;
    bool blocked = false;
    for (bool grew = true; grew;) {
      grew = false;
      for (const Detection& d : detections) {
        double a = 0.0, b = 0.0;
        if (!cone(d, a, b) || b < lo || a > hi || (a >= lo && b <= hi && blocked)) continue;
        if (a < lo || b > hi || !blocked) {
          lo = std::min(lo, a);
          hi = std::max(hi, b);
          blocked = true;
          grew = true;
        }
      }
    }
    if (!blocked) return u;
    const double allowed = wanted - lo <= hi - wanted ? lo : hi;
    return saturate(avoid_command(spec_.autopilot, s, {spec_.path.speed, allowed, 0, true},
                                  spec_.tracker.singular_radius),
                    unwrapped_heading(s), spec_.tracker.limits);
  }
  // Aim::nearest (the paper's reading): each obstacle point near enough must stay abeam or
  // behind: a point at bearing alpha > 0 (left) allows turns up to alpha - pi/2, one on the
  // right turns down to alpha + pi/2.
  double lo = -std::numbers::pi;
  double hi = std::numbers::pi;
  for (const Detection& d : detections) {
    if (!(d.d < spec_.avoider.engage_distance)) continue;
    // In the obstacle's frame, as the threat test sees it (the sensor's alpha when static).
    const double alpha = Avoider::relative_bearing(d, vel, now);
    if (alpha >= 0.0) {
      hi = std::min(hi, alpha - std::numbers::pi / 2.0);
    } else {
      lo = std::max(lo, alpha + std::numbers::pi / 2.0);
    }
  }
  if (wanted >= lo && wanted <= hi) return u;
  const double allowed = lo > hi ? 0.5 * (lo + hi) : std::clamp(wanted, lo, hi);
  return saturate(avoid_command(spec_.autopilot, s, {spec_.path.speed, allowed, 0, true},
                                spec_.tracker.singular_radius),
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
  policy_->reset();
  Arbiter arbiter(spec_.avoider, spec_.rejoin_tolerance);

  result.samples.reserve(steps + 1);
  result.obstacle_poses.assign(obstacles.size(), {});
  for (auto& poses : result.obstacle_poses) poses.reserve(steps + 1);

  State state = initial_state(spec_);
  std::vector<Detection> detections;
  detections.reserve(obstacles.size());
  double t_ref = 0.0;  // where on the path's timetable the reference is
  double last_avoid_speed = spec_.path.speed;
  double rejoin_course = 0.0;  // the look-ahead rejoin's course reference, slewed

  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vec2 pos = position(state);
    const Vec2 vel = velocity(state);
    const double dir = course(state);
    sensor.sense(pos, dir, obstacles, detections);
    const PathProjection proj = path_.project(pos);

    const Mode before = arbiter.mode();
    const Mode mode = arbiter.update(t, detections, pos, vel, dir, proj.cross_track);
    if (before == Mode::track && mode == Mode::avoid) {
      result.episodes.push_back({t, t, std::nullopt});  // engaging from rejoin: same episode
    }
    if (before == Mode::avoid && mode != Mode::avoid) {
      result.episodes.back().end = t;
      // The reference restarts beside the UAV: the tracker rejoins the path, it does not
      // chase the point the timetable reached meanwhile.
      t_ref = proj.time;
      policy_->reset();
    }
    if (before != Mode::track && mode == Mode::track) {
      result.episodes.back().rejoined = t;
      t_ref = proj.time;  // back on the path: the timetable resumes beside the UAV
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
    // The arrival_time metric.
    if (arrived_at(path_, control_point(spec_, pos, dir), spec_.arrival_radius)) break;

    Command u;
    if (mode == Mode::avoid) {
      Situation here;
      here.position = pos;
      here.velocity = vel;
      here.course = dir;
      here.detections = detections;
      here.path_point = proj.point;
      here.path_tangent = proj.tangent;
      here.cross_track = proj.cross_track;
      here.path_speed = spec_.path.speed;
      here.limits = spec_.tracker.limits;
      here.safety_radius = spec_.safety_radius;
      const AvoidanceDecision d = policy_->decide(here);
      if (d.valid) {
        last_avoid_speed = d.speed;
        u = saturate(avoid_command(spec_.autopilot, state, d, spec_.tracker.singular_radius),
                     unwrapped_heading(state), spec_.tracker.limits);
      } else {
        // Nothing in view while waiting out release_time: hold the course and the speed.
        u = saturate(avoid_command(spec_.autopilot, state, {last_avoid_speed, 0.0, 0, true},
                                   spec_.tracker.singular_radius),
                     unwrapped_heading(state), spec_.tracker.limits);
      }
    } else if (mode == Mode::rejoin && spec_.avoider.rejoin_look_ahead > 0.0 &&
               std::none_of(detections.begin(), detections.end(), [](const Detection& d) {
                 return d.velocity.x() != 0.0 || d.velocity.y() != 0.0;
               })) {
      // Rejoin toward the point rejoin_look_ahead ahead on the path (its end at most), at the
      // path's speed; the guard keeps the course out of the collision cones.
      const Vec2 to =
          path_.sample(proj.time + spec_.avoider.rejoin_look_ahead / spec_.path.speed).position -
          pos;
      if (before != Mode::rejoin) rejoin_course = dir;
      const double target = to.squaredNorm() > 0.0 ? std::atan2(to.y(), to.x()) : dir;
      // The course asked for turns toward the target at rejoin_turn_rate at most: the paper
      // model's course answers a step at once through its speed channel and would overshoot
      // into the cone the guard keeps it out of.
      const double slew = spec_.avoider.rejoin_turn_rate * dt;
      rejoin_course += std::clamp(wrap_angle(target - rejoin_course), -slew, slew);
      const double change = wrap_angle(rejoin_course - dir);
      u = guard(state,
                saturate(avoid_command(spec_.autopilot, state, {spec_.path.speed, change, 0, true},
                                       spec_.tracker.singular_radius),
                         unwrapped_heading(state), spec_.tracker.limits),
                detections);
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
