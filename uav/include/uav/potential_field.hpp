#pragma once

#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

#include <uav/avoidance.hpp>

namespace uav {

/// Settings of the artificial potential field (docs/uav-baselines.md, "Potential field").
/// Class invariant (validate()): every field finite; carrot_distance, influence_distance,
/// repulsion_gain and min_clearance > 0; attraction_gain > 0; vortex_gain, closing_gain,
/// closing_time >= 0; backward_slowdown in [0, 1].
struct PotentialFieldParams {
  /// The attraction pulls toward the carrot, this far ahead of the UAV's projection on the
  /// path along the path's tangent, ft.
  double carrot_distance = 100.0;
  /// Magnitude of the attractive force (a unit vector toward the carrot times this),
  /// dimensionless: the forces are compared with it.
  double attraction_gain = 1.0;
  /// Repulsion acts while the margin c = d - safety_radius is below this, ft (Khatib's d0,
  /// measured from the safety radius around the obstacle's boundary). The default reaches the
  /// arbitration's engage distance (150 ft) less the battery's safety radius (10 ft): the field
  /// pushes from the moment it is handed control.
  double influence_distance = 140.0;
  /// Khatib's eta: |F_rep| = eta (1/c - 1/c0) / c^2, ft^3 (with the default influence the
  /// repulsion equals the default attraction at a margin of about 60 ft and is a tenth of it
  /// at 100 ft).
  double repulsion_gain = 4.0e5;
  /// Floor of the margin c in the repulsion (inside the safety radius it saturates), ft.
  double min_clearance = 1.0;
  /// Weight of the circulation term: the repulsion rotated by 90 degrees toward the side
  /// chosen for that obstacle, times vortex_gain * max(0, cos(alpha)) (it fades out once the
  /// obstacle is abeam). 0 = a plain potential field.
  double vortex_gain = 5.0;
  /// An obstacle moving toward the UAV at closing speed s (its own velocity along the line of
  /// sight, ft/s) has its repulsion scaled by 1 + closing_gain * s / path_speed ...
  double closing_gain = 2.0;
  /// ... and its influence distance lengthened by closing_time * s, s.
  double closing_time = 3.0;
  /// A total force pointing back at angle phi from the course slows the UAV to
  /// path_speed * (1 - backward_slowdown * max(0, -cos phi)), never below the speed limit.
  /// With 1 a field pointing straight back stopped the UAV (seen on the battery: hovering at
  /// 1-2 ft/s, facing away from the path, until a moving obstacle ran into it); 0.5 keeps at
  /// least half the path speed.
  double backward_slowdown = 0.5;
  /// Throws uav::Error naming the bad field and value; `where` prefixes the field.
  void validate(std::string_view where = "apf") const;
};

/// An artificial potential field with a vortex term, behind `AvoidancePolicy`.
///
/// Total force F = F_att + sum_i (F_rep,i + k_v,i R(side_i) F_rep,i): the attraction toward
/// the carrot on the path, Khatib's repulsion from each detection's nearest boundary point
/// (from the sensor's d and alpha), and the circulation: the repulsion rotated by -90 degrees
/// (pass on the obstacle's left, turn left) or +90 degrees (pass on its right). The side is
/// chosen per obstacle, from the silhouette: the side whose edge is nearer the desired
/// direction in the obstacle's frame (desired velocity minus the obstacle's velocity); an
/// exact tie passes on the right. It is kept until reset(), except that once the UAV's motion
/// relative to the obstacle clears its whole silhouette on the other side, that side is taken
/// (the circulation does not drag the UAV back across the obstacle's front). The heading
/// change is wrap(angle(F) - course) clamped to +-heading_step_max (0 when F has no lateral
/// component at all: a plain field's local minimum is reported as such, not resolved by the
/// sign of a zero).
class PotentialFieldAvoider final : public AvoidancePolicy {
 public:
  /// Throws uav::Error when `params` is invalid.
  explicit PotentialFieldAvoider(const PotentialFieldParams& params = {});

  /// The field's command for this sweep; valid when at least one detection was usable (a
  /// detection with a non-finite d, alpha or velocity is skipped). Never throws; allocates
  /// only when an obstacle index beyond all earlier ones appears.
  [[nodiscard]] AvoidanceDecision decide(const Situation& situation) override;
  /// Forgets the chosen sides.
  void reset() noexcept override;
  /// A copy with the same settings and the same side memory.
  [[nodiscard]] std::unique_ptr<AvoidancePolicy> clone() const override;
  /// "apf".
  [[nodiscard]] const char* kind() const noexcept override { return "apf"; }

  /// The side remembered for obstacle index `obstacle`: +1 pass on its left (turn left),
  /// -1 on its right, 0 not chosen yet.
  [[nodiscard]] int side(std::size_t obstacle) const noexcept;
  [[nodiscard]] const PotentialFieldParams& params() const noexcept { return params_; }

 private:
  PotentialFieldParams params_;
  std::vector<signed char> side_;  // per obstacle index: 0 unknown, +1 left, -1 right
};

}  // namespace uav
