#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <uav/avoider.hpp>
#include <uav/sensor.hpp>

namespace uav {

/// Who is in control at a sample (docs/uav.md, "Arbitration").
enum class Mode : std::uint8_t {
  track,   ///< the tracker, on the path (|cross-track| <= rejoin_tolerance or never left)
  avoid,   ///< the avoider
  rejoin,  ///< the tracker, bringing the UAV back after an avoidance
};
/// "track", "avoid", "rejoin".
[[nodiscard]] const char* to_string(Mode mode) noexcept;
/// The names of the modes in declaration order: {"track", "avoid", "rejoin"}.
[[nodiscard]] std::vector<std::string> mode_names();

/// The hand-over between the tracker and an avoider (docs/uav.md, "Arbitration"): a small
/// state machine over the sensor's sweeps, with hysteresis in distance and in time.
///
/// With AvoiderParams::Aim::silhouette a *threat* is an obstacle on a collision course: the
/// direction of the UAV's velocity relative to it lies inside its collision_cone() for
/// gap_clearance (half of it while rejoining), or it is nearer than that clearance. With
/// Aim::nearest (the paper's reading) a threat is a nearest point ahead of the beam.
///
/// - track -> avoid when a threat is nearer than engage_distance;
/// - rejoin -> avoid likewise (Aim::nearest: only points within +-pi/4 of the nose; one being
///   passed abeam is kept there by the tracker's guard instead);
/// - avoid -> rejoin once, for release_time without interruption, no threat is nearer than
///   release_distance and no obstacle at all nearer than hold_distance (never hand back
///   beside an obstacle's wall or inside a notch);
/// - rejoin -> track once |cross-track| <= rejoin_tolerance.
class Arbiter {
 public:
  /// `params` as validated by AvoiderParams::validate; rejoin_tolerance > 0, ft.
  Arbiter(const AvoiderParams& params, double rejoin_tolerance) noexcept
      : params_(params), rejoin_tolerance_(rejoin_tolerance) {}

  /// One step at time `t`, s; returns the mode now in force (a release and the rejoin may
  /// happen in the same step).
  /// The UAV is at `position` (the detections' edge points are measured from it), moving
  /// with `own_velocity` along `course`, `cross_track` off the path.
  Mode update(double t, std::span<const Detection> detections, const Vec2& position,
              const Vec2& own_velocity, double course, double cross_track) noexcept;
  [[nodiscard]] Mode mode() const noexcept { return mode_; }
  /// Back to track mode, nothing remembered.
  void reset() noexcept;

 private:
  AvoiderParams params_;
  double rejoin_tolerance_;
  Mode mode_ = Mode::track;
  std::optional<double> clear_since_;  // avoid mode: since when nothing holds it
};

}  // namespace uav
