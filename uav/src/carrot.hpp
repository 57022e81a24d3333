#pragma once
// The carrot the baselines (potential field, velocity obstacle) steer for. Internal.

#include <cmath>

#include <uav/avoidance.hpp>
#include <uav/geometry.hpp>

namespace uav::detail {

/// The unit direction from the UAV to the carrot: the point `carrot_distance` ft ahead of the
/// nearest path point along the path's unit tangent (the course's direction when the tangent
/// is zero or not finite); that tangent itself when the UAV is at the carrot.
inline Vec2 toward_carrot(const Situation& s, double carrot_distance) noexcept {
  const double tangent_norm = s.path_tangent.norm();
  const Vec2 tangent = std::isfinite(tangent_norm) && tangent_norm > 0.0
                           ? Vec2(s.path_tangent / tangent_norm)
                           : Vec2(std::cos(s.course), std::sin(s.course));
  const Vec2 to_carrot = s.path_point + carrot_distance * tangent - s.position;
  const double carrot_norm = to_carrot.norm();
  return carrot_norm > 0.0 ? Vec2(to_carrot / carrot_norm) : tangent;
}

}  // namespace uav::detail
