#pragma once
// What the avoider tests fly in the loop without the simulation: circles seen by hand-computed
// geometry (nearest point, tangent points; independent of uav::Sensor), the Situation of a UAV
// beside the path y = 0 (travelled toward +x), and a unicycle flown with a policy in control.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <uav/avoidance.hpp>
#include <uav/geometry.hpp>

namespace uav_test {

constexpr double k_loop_speed = 60.0;   ///< path speed, ft/s
constexpr double k_loop_safety = 10.0;  ///< ft
constexpr double k_loop_range = 150.0;  ///< sensor range, ft

struct Circle {
  uav::Vec2 centre;
  double radius = 0.0;
  uav::Vec2 velocity = uav::Vec2::Zero();
};

/// What a sensor at `p` looking along `course` sees of `c`: nearest point and tangent points
/// (from inside the circle: the tangent half-angle pi/2 at distance 0).
inline uav::Detection see(std::size_t index, const Circle& c, const uav::Vec2& p, double course) {
  const uav::Vec2 to = c.centre - p;
  const double dist = to.norm();
  const double bearing = std::atan2(to.y(), to.x());
  const double half = std::asin(std::min(1.0, c.radius / dist));
  const double tangent = std::sqrt(std::max(0.0, dist * dist - c.radius * c.radius));
  uav::Detection det;
  det.obstacle = index;
  det.d = dist - c.radius;
  det.alpha = uav::wrap_angle(bearing - course);
  det.point = p + to / dist * det.d;
  det.velocity = c.velocity;
  det.left_alpha = det.alpha + half;
  det.right_alpha = det.alpha - half;
  det.left_point = p + tangent * uav::Vec2(std::cos(bearing + half), std::sin(bearing + half));
  det.right_point = p + tangent * uav::Vec2(std::cos(bearing - half), std::sin(bearing - half));
  return det;
}

/// A UAV at `p` flying `course` at the path speed next to the path y = 0 (toward +x).
inline uav::Situation situation(const uav::Vec2& p, double course,
                                const std::vector<uav::Detection>& dets) {
  uav::Situation s;
  s.position = p;
  s.course = course;
  s.velocity = k_loop_speed * uav::Vec2(std::cos(course), std::sin(course));
  s.detections = dets;
  s.path_point = uav::Vec2(p.x(), 0.0);
  s.path_tangent = uav::Vec2::UnitX();
  s.cross_track = p.y();
  s.path_speed = k_loop_speed;
  s.safety_radius = k_loop_safety;
  return s;
}

/// Flies a unicycle from the origin along +x for `steps` steps of `dt` s: a first-order
/// heading response (rate = heading_change / 0.5 s) and an immediate speed response. The
/// policy is in control whenever it has a decision; otherwise a stand-in tracker steers for
/// a point 100 ft ahead on the path at the path speed. Each step: the circles within sensor
/// range are seen, the policy decides, the UAV moves, then the circles; after that
/// `on_step(k, position, decision, circles)`.
template <class OnStep>
void fly_unicycle(uav::AvoidancePolicy& policy, std::vector<Circle> circles, int steps, double dt,
                  OnStep&& on_step) {
  uav::Vec2 p(0.0, 0.0);
  double course = 0.0;
  double speed = k_loop_speed;
  std::vector<uav::Detection> dets;
  dets.reserve(circles.size());
  for (int k = 0; k < steps; ++k) {
    dets.clear();
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const uav::Detection det = see(i, circles[i], p, course);
      if (det.d <= k_loop_range) dets.push_back(det);
    }
    const uav::AvoidanceDecision r = policy.decide(situation(p, course, dets));
    if (r.valid) {
      course += r.heading_change * dt / 0.5;
      speed = r.speed;
    } else {
      course += uav::wrap_angle(std::atan2(-p.y(), 100.0) - course) * dt / 0.5;
      speed = k_loop_speed;
    }
    p += speed * dt * uav::Vec2(std::cos(course), std::sin(course));
    for (Circle& c : circles) c.centre += c.velocity * dt;
    on_step(k, p, r, circles);
  }
}

}  // namespace uav_test
