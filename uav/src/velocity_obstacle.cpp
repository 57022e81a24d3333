#include <uav/velocity_obstacle.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "carrot.hpp"
#include "messages.hpp"

namespace uav {
namespace {

constexpr double k_pi = std::numbers::pi;
constexpr double k_inf = std::numeric_limits<double>::infinity();
/// Obstacles (and detections per sweep) whose memory is reserved up front.
constexpr std::size_t k_reserved_obstacles = 16;

[[noreturn]] void fail(std::string_view where, std::string_view name, std::string_view what,
                       double value) {
  detail::fail_value(std::string(where) + '/' + std::string(name), what, value);
}

bool finite(const Vec2& v) noexcept { return std::isfinite(v.x()) && std::isfinite(v.y()); }

bool usable(const Detection& det) noexcept {
  return std::isfinite(det.d) && det.d >= 0.0 && std::isfinite(det.alpha) && finite(det.point) &&
         finite(det.velocity);
}

/// Smallest t >= 0 at which w t is within r of a point of segment [a, b]; +inf if never.
double ray_capsule(const Vec2& w, const Vec2& a, const Vec2& b, double r) noexcept {
  double best = k_inf;
  const double ww = w.squaredNorm();
  for (const Vec2* c : {&a, &b}) {
    // |w t - c|^2 = r^2
    const double cc = c->squaredNorm() - r * r;
    if (cc <= 0.0) return 0.0;
    const double half_b = -w.dot(*c);
    const double disc = half_b * half_b - ww * cc;
    if (disc < 0.0) continue;
    const double t = (-half_b - std::sqrt(disc)) / ww;
    if (t >= 0.0) best = std::min(best, t);
  }
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return best;
  const Vec2 n = Vec2(-ab.y(), ab.x()) / std::sqrt(len2);
  const double origin_offset = -a.dot(n);
  const double origin_along = -a.dot(ab) / len2;
  if (std::abs(origin_offset) <= r && origin_along >= 0.0 && origin_along <= 1.0) return 0.0;
  const double wn = w.dot(n);
  if (wn != 0.0) {
    for (const double k : {-r, r}) {
      // (w t - a) . n = k
      const double t = (k + a.dot(n)) / wn;
      if (t < 0.0 || t >= best) continue;
      const double along = (w * t - a).dot(ab) / len2;
      if (along >= 0.0 && along <= 1.0) best = t;
    }
  }
  return best;
}

/// Distance from the origin to segment [a, b].
double segment_distance(const Vec2& a, const Vec2& b) noexcept {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab).norm();
}

}  // namespace

void VelocityObstacleParams::validate(std::string_view where) const {
  if (!std::isfinite(carrot_distance) || carrot_distance <= 0.0) {
    fail(where, "carrot_distance", "must be finite and > 0", carrot_distance);
  }
  if (!std::isfinite(margin) || margin < 0.0) {
    fail(where, "margin", "must be finite and >= 0", margin);
  }
  if (!std::isfinite(horizon) || horizon <= 0.0) {
    fail(where, "horizon", "must be finite and > 0", horizon);
  }
  if (!(heading_resolution >= 1e-3 && heading_resolution <= 0.5)) {
    fail(where, "heading_resolution", "must be in [1e-3, 0.5] rad", heading_resolution);
  }
  if (speed_levels < 1 || speed_levels > 64) {
    fail(where, "speed_levels", "must be in [1, 64]", speed_levels);
  }
  if (!std::isfinite(speed_low) || speed_low < 0.0) {
    fail(where, "speed_low", "must be finite and >= 0", speed_low);
  }
  if (!std::isfinite(speed_high) || speed_high < speed_low) {
    fail(where, "speed_high", "must be finite and >= speed_low", speed_high);
  }
  if (!std::isfinite(side_penalty) || side_penalty < 0.0) {
    fail(where, "side_penalty", "must be finite and >= 0", side_penalty);
  }
  if (!std::isfinite(turn_gain) || turn_gain <= 0.0) {
    fail(where, "turn_gain", "must be finite and > 0", turn_gain);
  }
  if (!std::isfinite(escape_time) || escape_time <= 0.0) {
    fail(where, "escape_time", "must be finite and > 0", escape_time);
  }
}

VelocityObstacleAvoider::VelocityObstacleAvoider(const VelocityObstacleParams& params)
    : params_(params) {
  params_.validate();
  cones_.reserve(k_reserved_obstacles);
  side_.reserve(k_reserved_obstacles);
}

double VelocityObstacleAvoider::collision_time(const Cone& cone, const Vec2& w, double horizon,
                                               bool exact) noexcept {
  if (cone.clearance <= 0.0) {
    // The half plane: approaching the nearest point at all collides "now"; the more directly,
    // the earlier (-cos of the angle to it), so that with nothing admissible the least
    // approaching velocity has the latest time. Receding slower than recede_min (which keeps
    // the UAV inside the inflated radius, e.g. flying in formation with a pursuer) is not
    // admissible either: its score rises from 0 (not receding) toward the horizon.
    const double n = cone.nearest.norm();
    const double speed = w.norm();
    const double along = n > 0.0 ? w.dot(cone.nearest) / n : w.dot(cone.axis);
    if (along > 0.0) return -along / speed;
    if (-along >= cone.recede_min) return k_inf;
    return horizon * (-along / cone.recede_min);
  }
  if (w.x() == 0.0 && w.y() == 0.0) return k_inf;
  if (cone.span < 2.0 * k_pi) {
    const double ccw_of_right = cone.right_dir.x() * w.y() - cone.right_dir.y() * w.x();
    const double cw_of_left = w.x() * cone.left_dir.y() - w.y() * cone.left_dir.x();
    // A cone up to a half plane is the intersection of the two edges' half planes (and the
    // side of the axis, for a degenerate zero span); a wider one is their union.
    const bool inside = cone.span <= k_pi
                            ? ccw_of_right >= 0.0 && cw_of_left >= 0.0 && w.dot(cone.axis) >= 0.0
                            : ccw_of_right >= 0.0 || cw_of_left >= 0.0;
    if (!inside) return k_inf;
  }
  if (!exact) {
    // Bounds that decide against the horizon without the ray-cast: the inflated boundary is
    // at least reach_min away, and a ray inside the cone meets it within reach_max.
    const double speed = w.norm();
    if (cone.reach_min > horizon * speed) return cone.reach_min / speed;
    if (cone.reach_max <= horizon * speed) return cone.reach_max / speed;
  }
  const double t = std::min(ray_capsule(w, cone.left, cone.nearest, cone.radius),
                            ray_capsule(w, cone.nearest, cone.right, cone.radius));
  // Inside the cone the ray meets the inflated boundary; should rounding say otherwise, the
  // time to cover the clearance is a lower bound of the true time.
  return std::isfinite(t) ? t : cone.clearance / w.norm();
}

AvoidanceDecision VelocityObstacleAvoider::decide(const Situation& s) {
  AvoidanceDecision out;
  if (s.detections.empty()) return out;
  const double step = s.limits.heading_step_max;
  if (!std::isfinite(s.course) || !finite(s.position) || !finite(s.path_point) ||
      !std::isfinite(s.path_speed) || !(step > 0.0 && step <= k_pi) ||
      !std::isfinite(s.limits.speed_min) || !std::isfinite(s.limits.speed_max)) {
    return out;
  }
  const VelocityObstacleParams& p = params_;
  const double radius =
      (std::isfinite(s.safety_radius) ? std::max(s.safety_radius, 0.0) : 0.0) + p.margin;

  // The cones of this sweep.
  cones_.clear();
  for (std::size_t i = 0; i < s.detections.size(); ++i) {
    const Detection& det = s.detections[i];
    if (!usable(det)) continue;
    if (det.obstacle >= side_.size()) side_.resize(det.obstacle + 1, 0);
    Cone c;
    c.obstacle = det.obstacle;
    c.detection = i;
    c.velocity = det.velocity;
    c.radius = radius;
    c.clearance = det.d - radius;
    c.nearest = det.point - s.position;
    double left_alpha = det.left_alpha;
    double right_alpha = det.right_alpha;
    c.left = det.left_point - s.position;
    c.right = det.right_point - s.position;
    if (!(std::isfinite(left_alpha) && std::isfinite(right_alpha) && right_alpha < left_alpha &&
          finite(c.left) && finite(c.right))) {
      // No silhouette: the nearest point alone.
      left_alpha = right_alpha = det.alpha;
      c.left = c.right = c.nearest;
    }
    double right_edge = 0.0;
    if (c.clearance <= 0.0) {
      // Within r of the boundary: every velocity toward it collides at once.
      right_edge = s.course + det.alpha - k_pi / 2.0;
      c.span = k_pi;
      c.recede_min = -c.clearance / p.escape_time;
    } else {
      const double left_d = c.left.norm();
      const double right_d = c.right.norm();
      const double widen_left = left_d > radius ? std::asin(radius / left_d) : k_pi / 2.0;
      const double widen_right = right_d > radius ? std::asin(radius / right_d) : k_pi / 2.0;
      const double right_from_course = right_alpha - widen_right;
      right_edge = s.course + right_from_course;
      c.span = std::min(2.0 * k_pi, left_alpha + widen_left - right_from_course);
    }
    const double left_edge = right_edge + c.span;
    const double bisector = right_edge + c.span / 2.0;
    c.right_dir = Vec2(std::cos(right_edge), std::sin(right_edge));
    c.left_dir = Vec2(std::cos(left_edge), std::sin(left_edge));
    c.axis = Vec2(std::cos(bisector), std::sin(bisector));
    c.reach_min = std::min({segment_distance(c.left, c.nearest),
                            segment_distance(c.nearest, c.right), det.d}) -
                  radius;
    // Every point of the inflated polyline is within r of one of the polyline, whose farthest
    // points are its ends; d bounds the fallback time of collision_time().
    c.reach_max = std::max({c.left.norm(), c.nearest.norm(), c.right.norm(), det.d}) + radius;
    cones_.push_back(c);
  }
  if (cones_.empty()) return out;

  // Preferred velocity, in the course frame (x along the course) and in the world frame.
  const double cs = std::cos(s.course);
  const double sn = std::sin(s.course);
  const Vec2 toward = detail::toward_carrot(s, p.carrot_distance);
  const double path_speed = std::max(s.path_speed, 0.0);
  const Vec2 preferred = path_speed * toward;
  const Vec2 preferred_course(cs * preferred.x() + sn * preferred.y(),
                              -sn * preferred.x() + cs * preferred.y());
  const double preferred_heading =
      std::max(-step, std::min(step, std::atan2(preferred_course.y(), preferred_course.x())));
  const double penalty = p.side_penalty * path_speed;
  auto clip_speed = [&](double v) {
    return std::max(s.limits.speed_min, std::min(s.limits.speed_max, v));
  };

  // The dominant obstacle: the soonest collision of the preferred velocity, else the nearest.
  double soonest = k_inf;
  double nearest_d = k_inf;
  for (const Cone& c : cones_) {
    const double t = collision_time(c, preferred - c.velocity, p.horizon, true);
    const double d = s.detections[c.detection].d;
    if (t < soonest || (soonest == k_inf && t == k_inf && d < nearest_d)) {
      out.dominant = c.detection;
    }
    soonest = std::min(soonest, t);
    nearest_d = std::min(nearest_d, d);
  }

  struct Best {
    bool found = false;
    bool admissible = false;
    double cost = k_inf;
    double time = 0.0;
    double heading = 0.0;
    double speed = 0.0;
  } best;
  // Lexicographic: admissible first; then (admissible) cost or (not) the later collision;
  // then cost; then the rightmost heading; then the lower speed.
  auto better = [](const Best& a, const Best& b) {
    if (!b.found) return true;
    if (a.admissible != b.admissible) return a.admissible;
    if (!a.admissible && a.time != b.time) return a.time > b.time;
    if (a.cost != b.cost) return a.cost < b.cost;
    if (a.heading != b.heading) return a.heading < b.heading;
    return a.speed < b.speed;
  };

  const auto half = static_cast<long>(std::floor(step / p.heading_resolution));
  // The order does not change the result (better() is a total order on distinct candidates)
  // but makes the pruning bite early: the preferred heading, then the grid outward from it
  // (right before left), then the window's two ends.
  const double preferred_angle = std::atan2(preferred_course.y(), preferred_course.x());
  const auto nearest_k = std::clamp(
      static_cast<long>(std::lround(preferred_heading / p.heading_resolution)), -half, half);
  const long grid_steps = 2 * (2 * half + 1);
  // Pass 1 settles admissibility with cheap bounds where they suffice (the result is the same
  // as with exact times); pass 2, only when nothing is admissible, ranks by the exact time.
  auto scan = [&](bool exact) {
    for (long j = -1; j <= grid_steps + 1; ++j) {
      double h = 0.0;
      if (j == -1) {
        h = preferred_heading;
      } else if (j == grid_steps) {
        h = -step;
      } else if (j == grid_steps + 1) {
        h = step;
      } else {
        const long k = nearest_k + (j % 2 == 0 ? -(j / 2) : (j + 1) / 2);
        if (k < -half || k > half) continue;
        h = static_cast<double>(k) * p.heading_resolution;
      }
      if (best.admissible) {
        // No speed along h comes nearer the preferred velocity than this (the cost's heading
        // part; the tolerance keeps exact ties, which the heading then decides).
        const double off = std::abs(wrap_angle(h - preferred_angle));
        const double bound = 2.0 * path_speed * std::sin(0.5 * off);
        if (bound > best.cost + 1e-9 * (1.0 + best.cost)) continue;
      }
      const double hc = std::cos(h);
      const double hs = std::sin(h);
      const Vec2 unit(cs * hc - sn * hs, sn * hc + cs * hs);  // course + h, world frame
      for (int level = 0; level <= p.speed_levels; ++level) {
        double speed = path_speed;
        if (level < p.speed_levels) {
          const double f = p.speed_levels == 1 ? 0.0
                                               : static_cast<double>(level) /
                                                     static_cast<double>(p.speed_levels - 1);
          speed = path_speed * (p.speed_low + (p.speed_high - p.speed_low) * f);
        }
        speed = clip_speed(speed);
        const Vec2 v = speed * unit;
        Best cand;
        cand.found = true;
        cand.heading = h;
        cand.speed = speed;
        // The distance to the preferred velocity with the heading's part measured at the path
        // speed: |s u(h) - v*|^2 = (s - P)^2 + (s / P) (2 P sin(dh / 2))^2 would reward slowing
        // down whenever the admissible headings point away from v* (fleeing a pursuer at half
        // speed); without the factor s / P a heading deviation costs the same at any speed.
        const double chord = 2.0 * path_speed * std::sin(0.5 * wrap_angle(h - preferred_angle));
        const double ds = speed - path_speed;
        cand.cost = std::sqrt(ds * ds + chord * chord);
        // Penalties only add: a candidate already farther than an admissible best cannot win.
        if (best.found && best.admissible && cand.cost > best.cost) continue;
        double time = k_inf;
        for (const Cone& c : cones_) {
          const Vec2 w = v - c.velocity;
          time = std::min(time, collision_time(c, w, p.horizon, exact));
          if (best.admissible && time <= p.horizon) break;  // it would lose to the best anyway
          const signed char side = side_[c.obstacle];
          if (side != 0 && penalty > 0.0 && w.dot(c.axis) > 0.0) {
            const bool left = c.axis.x() * w.y() - c.axis.y() * w.x() > 0.0;
            if ((left ? 1 : -1) != side) cand.cost += penalty;
          }
        }
        cand.time = time;
        cand.admissible = !(time <= p.horizon);
        if (better(cand, best)) best = cand;
      }
    }
  };
  scan(false);
  if (!best.admissible) {
    best = Best{};
    scan(true);
  }
  if (!best.found || !std::isfinite(best.heading) || !std::isfinite(best.speed)) {
    return AvoidanceDecision{};
  }

  // Remember the side of each obstacle that the preferred velocity would have hit.
  if (best.admissible) {
    const Vec2 v =
        best.speed * Vec2(std::cos(s.course + best.heading), std::sin(s.course + best.heading));
    for (const Cone& c : cones_) {
      signed char& side = side_[c.obstacle];
      if (side != 0 ||
          !(collision_time(c, preferred - c.velocity, p.horizon, false) <= p.horizon)) {
        continue;
      }
      const Vec2 w = v - c.velocity;
      side = c.axis.x() * w.y() - c.axis.y() * w.x() > 0.0 ? 1 : -1;
    }
  }
  out.speed = best.speed;
  out.heading_change = std::max(-step, std::min(step, p.turn_gain * best.heading));
  out.valid = true;
  return out;
}

void VelocityObstacleAvoider::reset() noexcept {
  std::fill(side_.begin(), side_.end(), static_cast<signed char>(0));
}

std::unique_ptr<AvoidancePolicy> VelocityObstacleAvoider::clone() const {
  auto copy = std::make_unique<VelocityObstacleAvoider>(*this);
  copy->cones_.reserve(std::max(k_reserved_obstacles, cones_.capacity()));
  copy->side_.reserve(std::max(k_reserved_obstacles, side_.capacity()));
  return copy;
}

int VelocityObstacleAvoider::side(std::size_t obstacle) const noexcept {
  return obstacle < side_.size() ? side_[obstacle] : 0;
}

}  // namespace uav
