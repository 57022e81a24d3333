#pragma once

#include <cstddef>
#include <memory>
#include <numbers>
#include <string_view>
#include <vector>

#include <uav/avoidance.hpp>

namespace uav {

/// Settings of the velocity-obstacle avoider (docs/uav-baselines.md, "Velocity obstacle").
/// Class invariant (validate()): every field finite; carrot_distance > 0, margin >= 0,
/// horizon > 0, heading_resolution in [1e-3, 0.5], speed_levels in [1, 64],
/// 0 <= speed_low <= speed_high, side_penalty >= 0, turn_gain > 0, escape_time > 0.
struct VelocityObstacleParams {
  /// The preferred velocity points at the carrot, this far ahead of the UAV's projection on
  /// the path along the path's tangent, at the path's speed, ft.
  double carrot_distance = 100.0;
  /// Added to the situation's safety radius to inflate every cone, ft.
  double margin = 10.0;
  /// A velocity whose collision would come later than this is admissible, s.
  double horizon = 10.0;
  /// Spacing of the candidate headings within +-heading_step_max of the course, rad.
  double heading_resolution = std::numbers::pi / 180.0;  // 1 degree
  /// Candidate speeds: this many levels evenly spaced from speed_low to speed_high times the
  /// path speed (one level: speed_low), plus the path speed, all clipped to the limits.
  int speed_levels = 5;
  double speed_low = 0.5;   ///< fraction of the path speed
  double speed_high = 1.5;  ///< fraction of the path speed
  /// Once a cone has made the UAV pass an obstacle on one side, a velocity heading for the
  /// other side of that obstacle counts as farther from the preferred velocity by
  /// side_penalty * path_speed (hysteresis against switching sides), fraction of path speed.
  /// The default (a full path speed) outweighs most of the cost of a 90 degree turn: the VO
  /// crosses an obstacle's cone to its other side only when its side is really shut.
  double side_penalty = 1.0;
  /// The heading change commanded is turn_gain times the chosen velocity's angle from the
  /// course, clamped to +-heading_step_max. The candidates are velocities "reached at once";
  /// the heading autopilot turns at about the commanded change per second, so with a gain of 1
  /// the course takes about 2 s to settle on the chosen heading (critically damped, 90 % in
  /// 2 s) and the UAV flies inside the cone meanwhile; 2 settles in about 1 s (4 % overshoot).
  double turn_gain = 2.0;
  /// Within the inflated radius (d <= safety_radius + margin) a velocity is admissible only if
  /// it recedes from the nearest point fast enough to be out again within this time, s.
  double escape_time = 1.0;
  /// Throws uav::Error naming the bad field and value; `where` prefixes the field.
  void validate(std::string_view where = "velocity-obstacle") const;
};

/// A sampled velocity-obstacle avoider behind `AvoidancePolicy`.
///
/// Each detection gives a collision cone in relative-velocity space: apex at the UAV, edges
/// at the silhouette bearings (left_alpha, right_alpha from the course) widened by
/// asin(r / |edge point - UAV|), r = safety_radius + margin (the half plane toward the
/// nearest point once d <= r), and translated by the obstacle's velocity: a velocity v
/// collides when v - v_obstacle lies in the cone and the ray along it reaches the visible
/// boundary (left point - nearest point - right point, inflated by r) within `horizon`.
/// Candidates: headings course + k * heading_resolution within +-heading_step_max (and the
/// window's ends and the preferred heading), times the speed levels. The decision is the
/// admissible candidate nearest the preferred velocity (the distance with the heading's part
/// measured at the path speed, plus the side penalty); with none admissible, the one with the
/// largest time to collision. Exact ties go to the rightmost heading, then the lower speed.
/// Within the inflated radius a velocity must also recede fast enough to leave it within
/// escape_time. The heading change commanded is turn_gain times the chosen one.
class VelocityObstacleAvoider final : public AvoidancePolicy {
 public:
  /// Throws uav::Error when `params` is invalid.
  explicit VelocityObstacleAvoider(const VelocityObstacleParams& params = {});

  /// The chosen velocity as a speed and a heading change; valid when at least one detection
  /// was usable (non-finite d, alpha, point or velocity: skipped). Never throws; allocates only
  /// when a sweep has more detections, or an obstacle index is higher, than any before.
  [[nodiscard]] AvoidanceDecision decide(const Situation& situation) override;
  /// Forgets the sides passed.
  void reset() noexcept override;
  /// A copy with the same settings and the same side memory.
  [[nodiscard]] std::unique_ptr<AvoidancePolicy> clone() const override;
  /// "velocity-obstacle".
  [[nodiscard]] const char* kind() const noexcept override { return "velocity-obstacle"; }

  /// The side obstacle `obstacle` is being passed on: +1 its left, -1 its right, 0 none yet.
  [[nodiscard]] int side(std::size_t obstacle) const noexcept;
  [[nodiscard]] const VelocityObstacleParams& params() const noexcept { return params_; }

 private:
  // One obstacle's collision cone for a sweep, in world coordinates relative to the UAV.
  struct Cone {
    std::size_t obstacle = 0;   ///< Detection::obstacle
    std::size_t detection = 0;  ///< index into Situation::detections
    Vec2 velocity;              ///< the obstacle's velocity (the cone's translation), ft/s
    Vec2 nearest, left, right;  ///< visible boundary points relative to the UAV, ft
    Vec2 right_dir;             ///< unit vector along the cone's clockwise edge
    Vec2 left_dir;              ///< unit vector along its counter-clockwise edge
    Vec2 axis;                  ///< unit vector along its bisector
    double span = 0.0;          ///< angle from right_dir counter-clockwise to left_dir, rad
    double clearance = 0.0;     ///< d - r, ft (<= 0: the half plane case)
    double radius = 0.0;        ///< r = safety_radius + margin, ft
    double reach_min = 0.0;     ///< no point of the inflated visible boundary is nearer, ft
    double reach_max = 0.0;     ///< no point of it is farther (a ray inside the cone meets it)
    double recede_min = 0.0;    ///< half plane case: the least receding speed admitted, ft/s
  };

  // When a velocity w relative to the obstacle of `cone` reaches its inflated visible
  // boundary, s; +inf when it does not (outside the cone, or w = 0); in the half plane case
  // (within r of the boundary) a score instead: minus the cosine of the angle between w and
  // the nearest point when w approaches it, horizon * (receding speed / recede_min) when it
  // recedes slower than recede_min, +inf when faster.
  // With `exact` false the value may be a bound, on the same side of `horizon` as the time.
  [[nodiscard]] static double collision_time(const Cone& cone, const Vec2& w, double horizon,
                                             bool exact) noexcept;

  VelocityObstacleParams params_;
  std::vector<Cone> cones_;        // this sweep's cones, capacity kept between sweeps
  std::vector<signed char> side_;  // per obstacle index: 0 none, +1 left, -1 right
};

}  // namespace uav
