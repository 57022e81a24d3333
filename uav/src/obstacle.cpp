#include <uav/obstacle.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include "messages.hpp"

namespace uav {
namespace detail {
namespace {

double cross(const Vec2& a, const Vec2& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

/// Twice the signed area of triangle abc: > 0 when c is left of a->b.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) noexcept { return cross(b - a, c - a); }

int sign(double v) noexcept { return (v > 0.0) - (v < 0.0); }

/// Whether c, collinear with a and b, lies on the closed segment ab.
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& c) noexcept {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

/// Whether the closed segments p1p2 and q1q2 share a point.
bool segments_touch(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) noexcept {
  const int o1 = sign(orient(p1, p2, q1));
  const int o2 = sign(orient(p1, p2, q2));
  const int o3 = sign(orient(q1, q2, p1));
  const int o4 = sign(orient(q1, q2, p2));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(p1, p2, q1)) || (o2 == 0 && on_segment(p1, p2, q2)) ||
         (o3 == 0 && on_segment(q1, q2, p1)) || (o4 == 0 && on_segment(q1, q2, p2));
}

bool finite(const Vec2& v) noexcept { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string str(double v) { return number_text(v); }

std::string str(const Vec2& v) { return "(" + str(v.x()) + ", " + str(v.y()) + ")"; }

[[noreturn]] void fail(std::string_view where, std::string_view key, const std::string& what) {
  std::string msg(where);
  msg += key;
  msg += ": ";
  msg += what;
  throw Error(msg);
}

void validate_polygon(const std::vector<Vec2>& v, std::string_view where) {
  const std::string_view key = "/shape/vertices";
  const std::size_t n = v.size();
  if (n < 3) fail(where, key, "polygon needs at least 3 vertices, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(v[i])) {
      fail(where, key, "vertex " + std::to_string(i) + " is not finite, got " + str(v[i]));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (v[i] == v[j]) {
      fail(where, key,
           "zero-length edge: vertex " + std::to_string(j) + " repeats vertex " +
               std::to_string(i) + " at " + str(v[i]));
    }
  }
  // All vertices on one line: no area at all.
  std::size_t far = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if ((v[i] - v[0]).squaredNorm() > (v[far] - v[0]).squaredNorm()) far = i;
  }
  const Vec2 axis = v[far] - v[0];
  bool collinear = true;
  for (std::size_t i = 1; i < n && collinear; ++i) {
    collinear = std::abs(cross(axis, v[i] - v[0])) <= 1e-12 * axis.squaredNorm();
  }
  if (collinear) fail(where, key, "degenerate polygon: all vertices on one line, area 0");
  // Adjacent edges may only share their common vertex: a fold-back overlaps.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2& c = v[(i + 2) % n];
    if (orient(a, b, c) == 0.0 && (a - b).dot(c - b) > 0.0) {
      fail(where, key,
           "self-intersecting polygon: edges " + std::to_string(i) + " and " +
               std::to_string((i + 1) % n) + " overlap (it folds back at vertex " +
               std::to_string((i + 1) % n) + " " + str(b) + ")");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      if (segments_touch(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) {
        fail(where, key,
             "self-intersecting polygon: edge " + std::to_string(i) + " " + str(v[i]) + "-" +
                 str(v[(i + 1) % n]) + " and edge " + std::to_string(j) + " " + str(v[j]) + "-" +
                 str(v[(j + 1) % n]) + " touch or cross");
      }
    }
  }
  double area2 = 0.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    area2 += cross(v[i], v[(i + 1) % n]);
    scale = std::max(scale, (v[i] - v[0]).squaredNorm());
  }
  if (std::abs(area2) <= 1e-12 * scale) {
    fail(where, key, "degenerate polygon: area " + str(0.5 * area2));
  }
}

void require_positive(double value, std::string_view where, std::string_view key,
                      std::string_view what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    fail(where, key, std::string(what) + " must be finite and > 0, got " + str(value));
  }
}

void require_non_negative(double value, std::string_view where, std::string_view key,
                          std::string_view what) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    fail(where, key, std::string(what) + " must be finite and >= 0, got " + str(value));
  }
}

/// The point of segment ab nearest to p.
Vec2 nearest_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) noexcept {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + t * ab;
}

}  // namespace
}  // namespace detail

double motion_speed(const MotionSpec& motion) noexcept {
  return std::visit(
      [](const auto& m) -> double {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, StaticMotion>) {
          return 0.0;
        } else if constexpr (std::is_same_v<M, ConstantVelocityMotion>) {
          return m.velocity.norm();
        } else {
          return m.speed;
        }
      },
      motion);
}

void ObstacleSpec::validate(std::string_view where) const {
  const ObstacleSpec& spec = *this;
  using detail::fail;
  if (!detail::finite(spec.position)) {
    fail(where, "/position", "position is not finite, got " + detail::str(spec.position));
  }
  if (!std::isfinite(spec.heading)) {
    fail(where, "/heading", "heading is not finite, got " + detail::str(spec.heading));
  }
  if (const auto* c = std::get_if<CircleShape>(&spec.shape)) {
    detail::require_positive(c->radius, where, "/shape/radius", "circle radius");
  } else {
    detail::validate_polygon(std::get<PolygonShape>(spec.shape).vertices, where);
  }
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, ConstantVelocityMotion>) {
          if (!detail::finite(m.velocity)) {
            fail(where, "/motion/velocity",
                 "velocity is not finite, got " + detail::str(m.velocity));
          }
        } else if constexpr (std::is_same_v<M, WaypointMotion>) {
          if (m.waypoints.empty()) fail(where, "/motion/waypoints", "needs at least 1 waypoint");
          for (std::size_t i = 0; i < m.waypoints.size(); ++i) {
            if (!detail::finite(m.waypoints[i])) {
              fail(where, "/motion/waypoints/" + std::to_string(i),
                   "waypoint is not finite, got " + detail::str(m.waypoints[i]));
            }
          }
          detail::require_positive(m.speed, where, "/motion/speed", "speed");
        } else if constexpr (std::is_same_v<M, PurePursuitMotion>) {
          detail::require_non_negative(m.speed, where, "/motion/speed", "speed");
          detail::require_positive(m.max_turn_rate, where, "/motion/max_turn_rate",
                                   "max_turn_rate");
        } else if constexpr (std::is_same_v<M, ProportionalNavigationMotion>) {
          detail::require_non_negative(m.speed, where, "/motion/speed", "speed");
          detail::require_positive(m.max_turn_rate, where, "/motion/max_turn_rate",
                                   "max_turn_rate");
          detail::require_positive(m.navigation_constant, where, "/motion/navigation_constant",
                                   "navigation_constant");
        }
      },
      spec.motion);
}

Obstacle::Obstacle(ObstacleSpec spec, std::string_view where) : spec_(std::move(spec)) {
  spec_.validate(where);
  if (const auto* c = std::get_if<CircleShape>(&spec_.shape)) {
    radius_ = c->radius;
    bounding_radius_ = c->radius;
  } else {
    const auto& v = std::get<PolygonShape>(spec_.shape).vertices;
    world_vertices_.resize(v.size());
    for (const Vec2& p : v) bounding_radius_ = std::max(bounding_radius_, p.norm());
  }
  reset();
}

void Obstacle::reset() noexcept {
  position_ = spec_.position;
  heading_ = wrap_angle(spec_.heading);
  next_waypoint_ = 0;
  finished_ = false;
  velocity_ = Vec2::Zero();
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, ConstantVelocityMotion>) {
          velocity_ = m.velocity;
        } else if constexpr (std::is_same_v<M, WaypointMotion>) {
          const Vec2 to = m.waypoints.front() - position_;
          const double len = to.norm();
          if (len > 0.0) velocity_ = to * (m.speed / len);
        } else if constexpr (std::is_same_v<M, PurePursuitMotion> ||
                             std::is_same_v<M, ProportionalNavigationMotion>) {
          velocity_ = m.speed * Vec2(std::cos(heading_), std::sin(heading_));
        }
      },
      spec_.motion);
  place_vertices();
}

void Obstacle::place_vertices() noexcept {
  const auto* poly = std::get_if<PolygonShape>(&spec_.shape);
  if (poly == nullptr) return;
  const double c = std::cos(heading_);
  const double s = std::sin(heading_);
  for (std::size_t i = 0; i < poly->vertices.size(); ++i) {
    const Vec2& b = poly->vertices[i];
    world_vertices_[i] = position_ + Vec2(c * b.x() - s * b.y(), s * b.x() + c * b.y());
  }
}

void Obstacle::fly(double speed, double turn_rate, double dt) noexcept {
  // Exact integration of a constant-speed, constant-turn-rate arc over dt.
  const double h0 = heading_;
  const double h1 = h0 + turn_rate * dt;
  if (std::abs(turn_rate * dt) > 1e-9) {
    const double k = speed / turn_rate;
    position_ += k * Vec2(std::sin(h1) - std::sin(h0), std::cos(h0) - std::cos(h1));
  } else {
    const double hm = 0.5 * (h0 + h1);
    position_ += speed * dt * Vec2(std::cos(hm), std::sin(hm));
  }
  heading_ = wrap_angle(h1);
  velocity_ = speed * Vec2(std::cos(heading_), std::sin(heading_));
}

void Obstacle::step_waypoints(const WaypointMotion& m, double dt) noexcept {
  const std::size_t n = m.waypoints.size();
  double remaining = m.speed * dt;
  std::size_t legs = 0;
  while (!finished_ && remaining > 0.0) {
    const Vec2 to = m.waypoints[next_waypoint_] - position_;
    const double len = to.norm();
    if (len > remaining) {
      position_ += to * (remaining / len);
      velocity_ = to * (m.speed / len);
      return;
    }
    position_ = m.waypoints[next_waypoint_];
    remaining -= len;
    if (len > 0.0) velocity_ = to * (m.speed / len);
    if (next_waypoint_ + 1 < n) {
      ++next_waypoint_;
    } else if (m.loop) {
      next_waypoint_ = 0;
    } else {
      finished_ = true;
    }
    if (++legs > n && !finished_) {
      // A whole cycle fitted in this step: skip the whole cycles left.
      double cycle = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        cycle += (m.waypoints[(i + 1) % n] - m.waypoints[i]).norm();
      if (cycle <= 0.0) {
        finished_ = true;
      } else {
        remaining = std::fmod(remaining, cycle);
        legs = 0;
      }
    }
  }
  if (finished_) velocity_ = Vec2::Zero();
}

void Obstacle::update(double dt, const Vec2& uav_position, const Vec2& uav_velocity) noexcept {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, ConstantVelocityMotion>) {
          position_ += m.velocity * dt;
        } else if constexpr (std::is_same_v<M, WaypointMotion>) {
          step_waypoints(m, dt);
        } else if constexpr (std::is_same_v<M, PurePursuitMotion>) {
          const Vec2 r = uav_position - position_;
          double rate = 0.0;
          if (r.squaredNorm() > 0.0) {
            const double error = wrap_angle(std::atan2(r.y(), r.x()) - heading_);
            rate = std::clamp(error / dt, -m.max_turn_rate, m.max_turn_rate);
          }
          fly(m.speed, rate, dt);
        } else if constexpr (std::is_same_v<M, ProportionalNavigationMotion>) {
          const Vec2 r = uav_position - position_;
          const double r2 = r.squaredNorm();
          double rate = 0.0;
          if (r2 > 0.0) {
            const double error = wrap_angle(std::atan2(r.y(), r.x()) - heading_);
            if (std::abs(error) > 0.5 * std::numbers::pi) {
              rate = std::copysign(m.max_turn_rate, error);
            } else {
              const double los_rate = detail::cross(r, uav_velocity - velocity_) / r2;
              rate =
                  std::clamp(m.navigation_constant * los_rate, -m.max_turn_rate, m.max_turn_rate);
            }
          }
          fly(m.speed, rate, dt);
        }
      },
      spec_.motion);
  place_vertices();
}

Vec2 Obstacle::nearest_boundary_point(const Vec2& p) const noexcept {
  if (is_circle()) {
    const Vec2 r = p - position_;
    const double len = r.norm();
    if (len == 0.0) return position_ + radius_ * Vec2(std::cos(heading_), std::sin(heading_));
    return position_ + r * (radius_ / len);
  }
  const std::size_t n = world_vertices_.size();
  Vec2 best = world_vertices_[0];
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 q = detail::nearest_on_segment(world_vertices_[i], world_vertices_[(i + 1) % n], p);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

bool Obstacle::contains(const Vec2& p) const noexcept {
  if (is_circle()) return (p - position_).squaredNorm() < radius_ * radius_;
  // Winding number (Sunday): counts signed upward/downward crossings.
  int winding = 0;
  const std::size_t n = world_vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = world_vertices_[i];
    const Vec2& b = world_vertices_[(i + 1) % n];
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && detail::orient(a, b, p) > 0.0) ++winding;
    } else if (b.y() <= p.y() && detail::orient(a, b, p) < 0.0) {
      --winding;
    }
  }
  return winding != 0;
}

double Obstacle::signed_distance(const Vec2& p) const noexcept {
  if (is_circle()) return (p - position_).norm() - radius_;
  const double d = (nearest_boundary_point(p) - p).norm();
  return contains(p) ? -d : d;
}

}  // namespace uav
