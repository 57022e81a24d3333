#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <fuzzy/engine.hpp>
#include <uav/avoidance.hpp>
#include <uav/sensor.hpp>

namespace uav {

/// Settings of the avoider and of its hand-over with the tracker (docs/uav.md, "Arbitration").
/// Class invariant (validate()): 0 < engage_distance <= release_distance, release_time >= 0,
/// 0 <= hold_distance <= release_distance, rejoin_look_ahead >= 0,
/// rejoin_turn_rate > 0, turn_limit_clearance >= 0,
/// head_on_band in [0, pi/4], weight_floor > 0, escape_speed >= 0, all finite.
struct AvoiderParams {
  /// The avoider takes control when an obstacle is detected nearer than this, ft.
  double engage_distance = 150.0;
  /// It hands control back once no obstacle has been detected nearer than this ...
  double release_distance = 175.0;
  /// ... for this long without interruption, s (hysteresis in distance and in time).
  double release_time = 0.3;
  /// ... and while any obstacle at all is nearer than this, ft (whatever its bearing: beside a
  /// wall or inside a notch the avoider keeps control). 0 = no such hold.
  double hold_distance = 40.0;
  /// Bearings within +-head_on_band of the nose keep the side first chosen for that obstacle
  /// (an obstacle exactly ahead counts as left: the UAV turns right, as the rules of the air
  /// say), so a noisy bearing near 0 cannot flip the turn back and forth, rad.
  double head_on_band = 0.1;
  /// Several obstacles: each one's heading change is weighted by 1 / max(d, weight_floor)^2, ft.
  double weight_floor = 1.0;
  /// Speed demanded for an obstacle that moves toward the UAV, ft/s (at least this; Table 1's
  /// slow-downs would only let it arrive sooner). 0 = always Table 1.
  double escape_speed = 60.0;
  /// Which point of an obstacle the rules' d and alpha describe (docs/uav.md, "What the rules
  /// see"). `nearest`: the nearest boundary point, as the paper reads. `silhouette`: d is the
  /// nearest point's distance, alpha the bearing of the silhouette edge the UAV passes, seen
  /// so that Table 2 turns until that edge is clear; obstacles whose silhouettes overlap (or
  /// leave a gap narrower than `gap_clearance` each side) are passed as one.
  enum class Aim : unsigned char { nearest, silhouette };
  Aim aim = Aim::silhouette;
  /// silhouette: the clearance a gap between two obstacles must leave on each side of the
  /// UAV to be flown through, ft.
  double gap_clearance = 25.0;
  /// silhouette: the side chosen for an obstacle is kept until the other side is cheaper by
  /// this much turning, rad (no flip-flopping between the edges).
  double side_hysteresis = 0.35;
  /// The rules' heading change is multiplied by this before the command is saturated (the
  /// turn authority: 1 = Table 2's singletons as they are), >= 1.
  double turn_gain = 2.0;
  /// silhouette, while no moving obstacle is in view: the avoider turns no further than needed
  /// to put the course on the edge of each group's collision cone, its silhouette edges widened
  /// by this clearance (uav::collision_cone), ft; Table 2 says how hard to turn, the cone how
  /// far turning still helps. 0 = no limit (Table 2's turn until the edge sits pi/4 off the
  /// nose). With a mover in view the limit is off: the cone is then one of relative velocity.
  double turn_limit_clearance = 50.0;
  /// The rejoin after a hand-back, ft: > 0 steers the course toward the point this far ahead
  /// along the path from the UAV's projection (the path's end at most), at the path's speed,
  /// through the tracker's guard, while no moving obstacle is in view; 0 (or a moving obstacle
  /// in view) rejoins with the tracking law, its reference restarted beside the UAV.
  double rejoin_look_ahead = 150.0;
  /// ... its course reference turning toward that point at this rate at most, rad/s, > 0.
  double rejoin_turn_rate = 0.6;
  /// Throws uav::Error naming the bad field and value; `where` prefixes the field.
  void validate(std::string_view where = "avoider") const;
};

/// "nearest" or "silhouette" (the scenario file's and Python's spelling).
[[nodiscard]] std::string_view to_string(AvoiderParams::Aim aim) noexcept;
/// The aim spelled `name` as `to_string` spells it, or nothing.
[[nodiscard]] std::optional<AvoiderParams::Aim> aim_from_string(std::string_view name) noexcept;
/// The aim spelled `name`. @throws Error "where: unknown aim 'x' (aims: nearest, silhouette)".
[[nodiscard]] AvoiderParams::Aim parse_aim(std::string_view name,
                                           std::string_view where = "avoider");

/// The paper's fuzzy logic controller (section 3) wrapped for several obstacles.
///
/// The engine has inputs `d` and `alpha` and outputs `v` and `dtheta` (any other order, any
/// extra outputs are ignored). Per detection it evaluates (d, alpha) -> (v, dtheta); the
/// combined decision takes the lowest speed and the inverse-square-distance weighted mean of
/// the heading changes (docs/uav.md, "Several obstacles"). The avoider remembers, per
/// obstacle, the side it chose (see AvoiderParams::head_on_band); reset() forgets.
class Avoider final : public AvoidancePolicy {
 public:
  /// Throws uav::Error when the engine lacks d, alpha, v or dtheta, or `params` is invalid.
  Avoider(std::shared_ptr<const fuzzy::Engine> engine, const AvoiderParams& params = {});
  /// Loads the rulebase (JSON) at `rulebase`; fuzzy::Error on a bad file.
  static Avoider load(const std::filesystem::path& rulebase, const AvoiderParams& params = {});

  /// The raw controller output for one reading: {v, dtheta}. alpha is wrapped first. No state.
  [[nodiscard]] AvoidanceDecision command(double d, double alpha) const noexcept;
  /// The combined decision for the detections of one sensor sweep by a UAV moving with
  /// `own_velocity` (world frame), the sensor looking along `heading` (the angle its alphas
  /// are measured from: the course); updates the side memory. The rules are applied in each
  /// obstacle's frame: alpha is the bearing relative to the UAV's velocity relative to the
  /// obstacle, own_velocity - detection.velocity, which for a static obstacle is the sensor's
  /// alpha (docs/uav.md, "Moving obstacles"). Allocation-free once the memory has grown to the
  /// largest obstacle index seen.
  AvoidanceDecision decide(std::span<const Detection> detections, const Vec2& own_velocity,
                           double heading);
  /// The bearing the rules see for `detection`, as above, wrapped to (-pi, pi]; the sensor's
  /// alpha for a static obstacle or when the relative velocity is zero.
  [[nodiscard]] static double relative_bearing(const Detection& detection, const Vec2& own_velocity,
                                               double heading) noexcept;
  /// Whether the obstacle of `detection` moves toward the UAV (its velocity has a component
  /// against the line of sight heading + alpha); false for a static one.
  [[nodiscard]] static bool closing(const Detection& detection, double heading) noexcept;
  /// The combined decision for a Situation: with Aim::nearest the same as
  /// decide(detections, velocity, course); with Aim::silhouette the silhouettes are grouped
  /// and each group passed on one side (AvoiderParams::aim). Turn authority applied.
  AvoidanceDecision decide(const Situation& situation) override;
  /// Forgets the chosen sides.
  void reset() noexcept override;
  [[nodiscard]] std::unique_ptr<AvoidancePolicy> clone() const override {
    return std::make_unique<Avoider>(*this);
  }
  [[nodiscard]] const char* kind() const noexcept override { return "fuzzy"; }

  [[nodiscard]] const fuzzy::Engine& engine() const noexcept { return *engine_; }
  [[nodiscard]] const AvoiderParams& params() const noexcept { return params_; }

 private:
  std::shared_ptr<const fuzzy::Engine> engine_;
  AvoiderParams params_;
  std::size_t d_ = 0, alpha_ = 0, v_ = 0, dtheta_ = 0;
  std::vector<signed char> side_;  // per obstacle index: 0 unknown, +1 left, -1 right
  struct Group {
    double left = 0.0, right = 0.0, d = 0.0;  // the merged silhouette, the nearest distance
    std::size_t first = 0;                    // the detection of the nearest member
    bool closing = false;
  };
  std::vector<Group> groups_;        // scratch of decide(Situation)
  std::vector<std::size_t> order_;   // scratch: detections sorted by right edge
  std::vector<RelativeView> views_;  // scratch: per detection
  static constexpr std::size_t k_none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> group_of_;  // per obstacle index: its group last step (or k_none)
};

}  // namespace uav
