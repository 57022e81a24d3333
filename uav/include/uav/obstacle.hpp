#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include <uav/error.hpp>
#include <uav/geometry.hpp>

namespace uav {

/// A circle of `radius` feet centred on the obstacle's position.
struct CircleShape {
  double radius = 1.0;  ///< feet, > 0
};

/// A simple polygon (convex or concave), vertices in the obstacle's own frame
/// in feet: x along the obstacle's heading, y to its left. Either winding.
/// Class invariant (checked by `Obstacle`): at least 3 vertices, finite, no
/// zero-length edge, non-zero area, no two edges touching except adjacent ones
/// at their shared vertex.
struct PolygonShape {
  std::vector<Vec2> vertices;
};

/// The shape of an obstacle.
using ShapeSpec = std::variant<CircleShape, PolygonShape>;

/// Does not move.
struct StaticMotion {};

/// Moves with a constant world-frame velocity; the shape does not rotate.
struct ConstantVelocityMotion {
  Vec2 velocity = Vec2::Zero();  ///< ft/s, world frame
};

/// Travels at `speed` from its initial position to `waypoints[0]`, then to
/// `waypoints[1]`, ... At the last waypoint it stops, or with `loop` goes on
/// to `waypoints[0]` again (the initial position is not part of the loop).
/// The shape translates only; it keeps its initial heading.
struct WaypointMotion {
  std::vector<Vec2> waypoints;  ///< world frame, feet; at least one
  double speed = 0.0;           ///< ft/s, > 0
  bool loop = false;
};

/// Hostile pursuit, pure pursuit law: turns toward the UAV's current position,
/// turn rate = heading error / dt limited to +-max_turn_rate. Flies at constant
/// `speed` along its heading; the shape rotates with the heading.
struct PurePursuitMotion {
  double speed = 0.0;          ///< ft/s, >= 0
  double max_turn_rate = 0.0;  ///< rad/s, > 0
};

/// Hostile pursuit, proportional navigation: turn rate = N x line-of-sight
/// rate, limited to +-max_turn_rate. While the UAV is more than 90 degrees off
/// its nose (where PN alone would never turn round) it turns toward the UAV at
/// the full rate, as pure pursuit would. Constant `speed`; the shape rotates
/// with the heading.
struct ProportionalNavigationMotion {
  double speed = 0.0;                ///< ft/s, >= 0
  double max_turn_rate = 0.0;        ///< rad/s, > 0
  double navigation_constant = 3.0;  ///< N, > 0 (3 to 5 is usual)
};

/// How an obstacle moves.
using MotionSpec = std::variant<StaticMotion, ConstantVelocityMotion, WaypointMotion,
                                PurePursuitMotion, ProportionalNavigationMotion>;

/// The speed a motion flies at, ft/s: 0 when static, |velocity| for a constant velocity, the
/// `speed` field otherwise.
[[nodiscard]] double motion_speed(const MotionSpec& motion) noexcept;

/// Everything that defines an obstacle: what a scenario file describes.
/// Suggested JSON keys, which the validation messages use as the place:
/// `shape` (`radius` | `vertices`), `motion` (`velocity`, `waypoints`, `speed`,
/// `loop`, `max_turn_rate`, `navigation_constant`), `position`, `heading`.
struct ObstacleSpec {
  ShapeSpec shape = CircleShape{};
  MotionSpec motion = StaticMotion{};
  Vec2 position = Vec2::Zero();  ///< initial position (of the frame origin), feet
  double heading = 0.0;          ///< initial heading, rad, counter-clockwise from east
  /// Throws `uav::Error` if invalid; `where` prefixes the messages
  /// (e.g. `/obstacles/2` gives `/obstacles/2/shape/vertices: ...`).
  void validate(std::string_view where = "obstacle") const;
};

/// An obstacle: its spec plus its moving state (pose and velocity), with the
/// world-frame geometry of its current pose.
///
/// Class invariant: the spec is valid; `world_vertices()` is the polygon at
/// the current pose. No member function allocates except the constructor and
/// copies; nothing but the constructor throws.
class Obstacle {
 public:
  /// Validates `spec` (see `validate`) and places the obstacle at its initial pose.
  explicit Obstacle(ObstacleSpec spec, std::string_view where = "obstacle");

  /// The spec it was built from.
  const ObstacleSpec& spec() const noexcept { return spec_; }

  /// Current position of the obstacle's frame origin, feet.
  const Vec2& position() const noexcept { return position_; }
  /// Current heading, rad, wrapped to (-pi, pi].
  double heading() const noexcept { return heading_; }
  /// Current velocity, ft/s (zero once a non-looping waypoint path is done).
  const Vec2& velocity() const noexcept { return velocity_; }

  /// Advances the state by `dt` seconds given the UAV's position and velocity
  /// (used only by hostile motions). `dt <= 0` does nothing. Deterministic,
  /// no allocation.
  void update(double dt, const Vec2& uav_position, const Vec2& uav_velocity) noexcept;

  /// Back to the initial pose of the spec.
  void reset() noexcept;

  /// Signed distance from `p` to the boundary, feet: negative inside.
  double signed_distance(const Vec2& p) const noexcept;
  /// The point of the boundary nearest to `p` (world frame).
  Vec2 nearest_boundary_point(const Vec2& p) const noexcept;
  /// Whether `p` is inside (winding number, so concave polygons work). Points
  /// exactly on the boundary may go either way; their signed distance is 0.
  bool contains(const Vec2& p) const noexcept;
  /// Radius of the smallest circle about `position()` holding the shape, feet.
  double bounding_radius() const noexcept { return bounding_radius_; }

  /// Whether the shape is a circle (else a polygon).
  bool is_circle() const noexcept { return radius_ > 0.0; }
  /// The circle's radius, feet; 0 for a polygon.
  double radius() const noexcept { return radius_; }
  /// The polygon's vertices at the current pose (world frame); empty for a circle.
  std::span<const Vec2> world_vertices() const noexcept { return world_vertices_; }

 private:
  void place_vertices() noexcept;
  void step_waypoints(const WaypointMotion& m, double dt) noexcept;
  void fly(double speed, double turn_rate, double dt) noexcept;

  ObstacleSpec spec_;
  double radius_ = 0.0;
  double bounding_radius_ = 0.0;
  std::vector<Vec2> world_vertices_;
  Vec2 position_ = Vec2::Zero();
  double heading_ = 0.0;
  Vec2 velocity_ = Vec2::Zero();
  std::size_t next_waypoint_ = 0;
  bool finished_ = false;
};

}  // namespace uav
