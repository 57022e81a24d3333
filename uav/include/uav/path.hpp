#pragma once

#include <cstddef>
#include <vector>

#include <uav/geometry.hpp>

namespace uav {

/// The shapes a pre-planned path can take.
enum class PathKind {
  line,      ///< points = {start, end}
  polyline,  ///< points = waypoints (at least two, consecutive ones distinct)
  arc,       ///< points = {centre}; radius, start_angle, sweep
};

/// Plain description of a path, filled by hand or by a scenario loader.
/// The path is flown at constant `speed` (ft/s) from t = 0.
struct PathSpec {
  PathKind kind = PathKind::line;
  std::vector<Vec2> points;  ///< see PathKind
  double speed = 0.0;        ///< ft/s, > 0
  double radius = 0.0;       ///< arc only, ft, > 0
  double start_angle = 0.0;  ///< arc only: polar angle of the start point about the centre, rad
  double sweep = 0.0;        ///< arc only: signed angle flown, rad (> 0 counter-clockwise)
};

/// The desired trajectory and its derivatives at one instant.
struct PathSample {
  Vec2 position = Vec2::Zero();      ///< X*, ft
  Vec2 velocity = Vec2::Zero();      ///< X*', ft/s
  Vec2 acceleration = Vec2::Zero();  ///< X*'', ft/s^2
};

/// The nearest point of the geometric path to a query point.
struct PathProjection {
  Vec2 point = Vec2::Zero();     ///< nearest point on the path, ft
  Vec2 tangent = Vec2::UnitX();  ///< unit direction of travel there
  double arc_length = 0.0;       ///< distance along the path from its start to `point`, ft
  double time = 0.0;             ///< when the trajectory passes `point`, s
  double distance = 0.0;         ///< |query - point|, ft
  /// Signed distance: +distance when the query lies left of the direction of travel
  /// (cross(tangent, query - point) >= 0), -distance when right.
  double cross_track = 0.0;
  std::size_t segment = 0;  ///< index of the piece (polyline leg) holding `point`
};

namespace detail {
/// One piece of a path: a straight leg or a circular arc. Internal: Path's representation.
struct PathSegment {
  bool is_arc = false;
  Vec2 start = Vec2::Zero();       ///< line: start point
  Vec2 direction = Vec2::UnitX();  ///< line: unit direction
  Vec2 centre = Vec2::Zero();      ///< arc: centre
  double radius = 0.0;             ///< arc
  double start_angle = 0.0;        ///< arc
  double turn = 1.0;               ///< arc: +1 counter-clockwise, -1 clockwise
  double length = 0.0;             ///< ft
  double s0 = 0.0;                 ///< arc length at the start of this piece, ft
};
}  // namespace detail

/// A time-parameterised desired trajectory X*(t) flown at constant speed.
/// Before t = 0 it waits at its start point, after duration() at its end point (zero
/// velocity and acceleration in both cases). At polyline corners the velocity jumps and the
/// acceleration (an impulse) is reported as zero. Class invariant: at least one piece, every
/// piece of positive length, speed > 0.
class Path {
 public:
  /// Straight line from `start` to `end` (distinct). Throws uav::Error on bad input.
  static Path line(const Vec2& start, const Vec2& end, double speed);
  /// Waypoint polyline (>= 2 points, consecutive ones distinct).
  static Path polyline(const std::vector<Vec2>& waypoints, double speed);
  /// Circular arc about `centre`: starts at centre + radius (cos a0, sin a0), sweeps the signed
  /// angle `sweep` (> 0 counter-clockwise) at angular speed speed / radius.
  static Path arc(const Vec2& centre, double radius, double start_angle, double sweep,
                  double speed);
  /// Any of the above from a description. Errors name the field and the value.
  static Path from_spec(const PathSpec& spec);

  /// X*(t), X*'(t), X*''(t).
  [[nodiscard]] PathSample sample(double t) const noexcept;
  /// `count` (>= 2) positions X*(t) at evenly spaced times from 0 to duration(), for drawing.
  [[nodiscard]] std::vector<Vec2> trace(std::size_t count) const;
  /// The geometric path as a polyline, for drawing: every leg by its end points, arcs by
  /// about 64 points per pi rad (at least 2, at most 20000 per arc); points closer than
  /// 1e-9 (1 + |p|) ft to the previous one are dropped.
  [[nodiscard]] std::vector<Vec2> outline() const;
  /// Nearest point of the geometric path to `p` (first piece wins ties).
  [[nodiscard]] PathProjection project(const Vec2& p) const noexcept;
  /// Total duration length() / speed(), s.
  [[nodiscard]] double duration() const noexcept { return length_ / speed_; }
  /// Total arc length, ft.
  [[nodiscard]] double length() const noexcept { return length_; }
  /// Speed along the path, ft/s.
  [[nodiscard]] double speed() const noexcept { return speed_; }
  /// Start and end points.
  [[nodiscard]] Vec2 start() const noexcept;
  [[nodiscard]] Vec2 end() const noexcept;

 private:
  Path(std::vector<detail::PathSegment> segments, double speed);
  std::vector<detail::PathSegment> segments_;  ///< one per polyline leg; one for a line or an arc
  double speed_ = 1.0;
  double length_ = 0.0;
};

}  // namespace uav
