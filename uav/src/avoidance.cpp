#include <uav/avoidance.hpp>

#include <cmath>
#include <numbers>

namespace uav {

RelativeView relative_view(const Detection& detection, const Vec2& own_velocity,
                           double course) noexcept {
  double turn = 0.0;
  if (detection.velocity.x() != 0.0 || detection.velocity.y() != 0.0) {
    // The line of sight is at course + alpha; measured from the relative velocity w instead,
    // every bearing of the detection turns by course - atan2(w).
    const Vec2 w = own_velocity - detection.velocity;
    if (w.squaredNorm() > 0.0) turn = course - std::atan2(w.y(), w.x());
  }
  const double alpha = wrap_angle(detection.alpha + turn);
  // The silhouette keeps its unwrapped offsets from the nearest point.
  return {alpha, alpha + (detection.left_alpha - detection.alpha),
          alpha + (detection.right_alpha - detection.alpha)};
}

CollisionCone collision_cone(const Detection& detection, const Vec2& position,
                             const Vec2& own_velocity, double course, double clearance) noexcept {
  const auto widening = [clearance](double r) {
    return r <= clearance ? std::numbers::pi / 2.0 : std::asin(clearance / r);
  };
  const RelativeView v = relative_view(detection, own_velocity, course);
  return {v.right - widening((detection.right_point - position).norm()),
          v.left + widening((detection.left_point - position).norm())};
}

}  // namespace uav
