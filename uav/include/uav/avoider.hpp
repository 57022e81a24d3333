#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <fuzzy/engine.hpp>
#include <uav/avoidance.hpp>
#include <uav/sensor.hpp>

namespace uav {

/// Settings of the avoider and of its hand-over with the tracker (docs/uav.md, "Arbitration").
/// Class invariant (validate()): 0 < engage_distance <= release_distance, release_time >= 0,
/// head_on_band in [0, pi/4], weight_floor > 0, escape_speed >= 0, all finite.
struct AvoiderParams {
  /// The avoider takes control when an obstacle is detected nearer than this, ft.
  double engage_distance = 150.0;
  /// It hands control back once no obstacle has been detected nearer than this ...
  double release_distance = 175.0;
  /// ... for this long without interruption, s (hysteresis in distance and in time).
  double release_time = 1.0;
  /// Bearings within +-head_on_band of the nose keep the side first chosen for that obstacle
  /// (an obstacle exactly ahead counts as left: the UAV turns right, as the rules of the air
  /// say), so a noisy bearing near 0 cannot flip the turn back and forth, rad.
  double head_on_band = 0.1;
  /// Several obstacles: each one's heading change is weighted by 1 / max(d, weight_floor)^2, ft.
  double weight_floor = 1.0;
  /// Speed demanded for an obstacle that moves toward the UAV, ft/s (at least this; Table 1's
  /// slow-downs would only let it arrive sooner). 0 = always Table 1.
  double escape_speed = 60.0;
  /// Throws uav::Error naming the bad field and value; `where` prefixes the field.
  void validate(std::string_view where = "avoider") const;
};

/// The paper's fuzzy logic controller (section 3) wrapped for several obstacles.
///
/// The engine has inputs `d` and `alpha` and outputs `v` and `dtheta` (any other order, any
/// extra outputs are ignored). Per detection it evaluates (d, alpha) -> (v, dtheta); the
/// combined decision takes the lowest speed and the inverse-square-distance weighted mean of
/// the heading changes (docs/uav.md, "Several obstacles"). The avoider remembers, per
/// obstacle, the side it chose (see AvoiderParams::head_on_band); reset() forgets.
class Avoider {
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
  /// Forgets the chosen sides.
  void reset() noexcept;

  [[nodiscard]] const fuzzy::Engine& engine() const noexcept { return *engine_; }
  [[nodiscard]] const AvoiderParams& params() const noexcept { return params_; }

 private:
  std::shared_ptr<const fuzzy::Engine> engine_;
  AvoiderParams params_;
  std::size_t d_ = 0, alpha_ = 0, v_ = 0, dtheta_ = 0;
  std::vector<signed char> side_;  // per obstacle index: 0 unknown, +1 left, -1 right
};

}  // namespace uav
