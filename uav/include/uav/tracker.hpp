#pragma once

#include <numbers>
#include <string_view>

#include <uav/dynamics.hpp>
#include <uav/path.hpp>

namespace uav {

/// PD gains of the error dynamics E'' + kd E' + kp E = 0 (applied to x and y alike).
struct TrackerGains {
  double kp = 0.25;  ///< stiffness, 1/s^2
  double kd = 1.0;   ///< damping, 1/s
  /// Critically damped pair for natural frequency omega_n (rad/s): kp = w^2, kd = 2 w.
  static TrackerGains critically_damped(double omega_n) noexcept {
    return {omega_n * omega_n, 2.0 * omega_n};
  }
};

/// Bounds applied to every command (the tracker's and, through saturate(), anyone's).
/// Class invariant (validate()): speed_min <= speed_max, heading_step_max in (0, pi].
struct CommandLimits {
  double speed_min = 0.0;    ///< ft/s; >= 0 keeps the paper model's l non-decreasing
  double speed_max = 150.0;  ///< ft/s
  /// Largest |theta_c - theta| commanded, rad: keeps the heading error inside the branch
  /// where wrap() is the identity and the autopilot's response "within reach".
  double heading_step_max = std::numbers::pi / 2.0;
  /// Throws uav::Error "where/speed_max: must be finite and >= speed_min, got -1" (the field
  /// and the value); `where` is the place of these settings (the scenario's "/tracker").
  void validate(std::string_view where = "limits") const;
};

/// Clamp `u` to `limits`: speed into [speed_min, speed_max]; heading to within
/// heading_step_max of `heading_now` (the unwrapped state angle), on the shortest branch.
/// Non-finite fields are replaced by a hold command (speed_min clamp of 0 / heading_now).
[[nodiscard]] Command saturate(const Command& u, double heading_now,
                               const CommandLimits& limits) noexcept;

/// All tracker settings.
struct TrackerParams {
  TrackerGains gains{};
  CommandLimits limits{};
  /// Paper model: below this distance l from the departure point (ft) Eq. (8) is replaced by
  /// the pointing law (det G = l b0 / tau_v vanishes at l = 0).
  double singular_radius = 1.0;
  /// Unicycle: look-ahead distance L of the linearised point p = X + L (cos psi, sin psi), ft.
  double look_ahead = 10.0;
  /// How long each command is held (the simulation step), s; 0 = continuous. The heading
  /// autopilot reacts to theta_c - theta, and theta moves by about theta' T during a hold of
  /// length T, so the heading command is advanced by theta' T / 2: the error averaged over the
  /// hold is then the one the law asks for. Without it the paper model, whose lateral
  /// stiffness is l b0, settles with a bias of about b0 (l theta') T / (2 kp).
  double hold_time = 0.0;
  /// Throws uav::Error "where/kp: must be positive and finite, got -1", the fields named as
  /// the scenario file's "tracker" keys (kp, kd, speed_min, ..., look_ahead; hold_time).
  void validate(std::string_view where = "tracker") const;
};

/// What the tracker decided, for logs and tests.
struct TrackerOutput {
  Command command{};       ///< saturated command, what to send to the autopilots
  Command raw{};           ///< before saturation
  bool saturated = false;  ///< command != raw
  bool fallback = false;   ///< paper model: pointing law used (l < singular_radius)
};

/// The model-based path-tracking law.
///
/// Paper model (l >= singular_radius): U = G^-1 (X*'' - kd E' - kp E - F), E = X - X*,
/// giving E'' + kd E' + kp E = 0 while unsaturated.  @note Eq. (8), corrected.
/// Paper model (l < singular_radius): pointing law: w = X*' - (kp/kd) E, theta_c = atan2(w),
/// v_c = w . (cos theta, sin theta).
/// Unicycle: the same PD law on the look-ahead point p against p* = X* + L t*, where t* is the
/// unit tangent of X*' (p* = X* when the reference is at rest), with p'' = F_p + G_p U.
/// evaluate() is const, allocation-free and never throws.
class Tracker {
 public:
  /// Throws uav::Error when `autopilot` or `params` is invalid.
  explicit Tracker(const Autopilot& autopilot = {}, const TrackerParams& params = {});

  [[nodiscard]] TrackerOutput evaluate(const PaperState& s, const PathSample& ref) const noexcept;
  [[nodiscard]] TrackerOutput evaluate(const UnicycleState& s,
                                       const PathSample& ref) const noexcept;
  [[nodiscard]] TrackerOutput evaluate(const State& s, const PathSample& ref) const noexcept;
  /// evaluate(s, ref).command.
  [[nodiscard]] Command command(const State& s, const PathSample& ref) const noexcept {
    return evaluate(s, ref).command;
  }

  [[nodiscard]] const Autopilot& autopilot() const noexcept { return autopilot_; }
  [[nodiscard]] const TrackerParams& params() const noexcept { return params_; }

 private:
  Autopilot autopilot_;
  TrackerParams params_;
};

}  // namespace uav
