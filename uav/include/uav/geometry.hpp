#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

/// The UAV application of the paper: dynamics, path, tracker, obstacles,
/// sensor, fuzzy avoider and simulation. Units: feet, seconds, radians.
namespace uav {

/// A point or vector in the horizontal plane, feet.
using Vec2 = Eigen::Vector2d;

/// `a` wrapped to (-pi, pi].
inline double wrap_angle(double a) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::remainder(a, two_pi);  // in [-pi, pi]
  return a <= -std::numbers::pi ? a + two_pi : a;
}

}  // namespace uav
