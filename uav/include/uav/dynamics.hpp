#pragma once

#include <string_view>
#include <variant>

#include <Eigen/Core>

#include <uav/geometry.hpp>

namespace uav {

/// The two autopilot lags shared by both vehicle models (docs/uav.md, "Autopilots").
///
/// Speed hold (Eq. 1, first line):   v' = (v_c - v) / tau_v.
/// Heading hold (Eq. 1 corrected):   theta'' = -b1 theta' + b0 wrap(theta_c - theta),
/// with b0 = 1 / tau_theta^2 and b1 = 2 zeta / tau_theta (a second-order lag of natural
/// frequency 1/tau_theta and damping zeta; Beard & McLain, ch. 9).
/// Class invariant (checked by validate()): tau_v > 0, tau_theta > 0, zeta > 0, all finite.
struct Autopilot {
  double tau_v = 1.0;      ///< speed time constant, s
  double tau_theta = 0.5;  ///< heading time constant 1/omega_n, s
  double zeta = 1.0;       ///< heading damping ratio (1 = critically damped)

  /// Heading stiffness b0 = 1/tau_theta^2, 1/s^2.
  [[nodiscard]] double b0() const noexcept { return 1.0 / (tau_theta * tau_theta); }
  /// Heading damping b1 = 2 zeta / tau_theta, 1/s.
  [[nodiscard]] double b1() const noexcept { return 2.0 * zeta / tau_theta; }
  /// Throws uav::Error naming the bad field and value.
  /// Throws uav::Error "where/tau_v: must be positive and finite, got 0" (likewise tau_theta,
  /// zeta); `where` is the place of these settings (the scenario's "/vehicle").
  void validate(std::string_view where = "autopilot") const;
};

/// The command U = (v_c, theta_c) to the autopilots: speed (ft/s) and heading (rad).
struct Command {
  double speed = 0.0;    ///< commanded speed v_c, ft/s
  double heading = 0.0;  ///< commanded heading theta_c, rad (any branch; the error is wrapped)
};

/// State of the paper's model, Eqs. (1)-(5): polar coordinates about the departure point.
/// Position is X = l (cos theta, sin theta); l' = v. theta is kept unwrapped (continuous).
struct PaperState {
  double l = 0.0;          ///< distance from the departure point, ft
  double theta = 0.0;      ///< heading angle = polar angle of the UAV, rad (unwrapped)
  double v = 0.0;          ///< speed l', ft/s
  double theta_dot = 0.0;  ///< heading rate, rad/s
};

/// State of the unicycle model: x' = v cos psi, y' = v sin psi with the same autopilots.
struct UnicycleState {
  Vec2 position = Vec2::Zero();  ///< X, ft
  double psi = 0.0;              ///< heading, rad (unwrapped)
  double v = 0.0;                ///< speed, ft/s
  double psi_dot = 0.0;          ///< heading rate, rad/s
};

/// Either model's state; the alternative held selects the model.
using State = std::variant<PaperState, UnicycleState>;

/// A paper-model state at `position` with speed `v` and zero heading rate. theta is the polar
/// angle of `position`; at the departure point (position = 0) it is `heading_at_origin`.
[[nodiscard]] PaperState paper_state(const Vec2& position, double v,
                                     double heading_at_origin = 0.0) noexcept;

// ---- common read-out (sensor, simulation, metrics) -------------------------------------

/// Position X, ft.
[[nodiscard]] Vec2 position(const PaperState& s) noexcept;
/// Velocity X' = J (v, theta')^T, ft/s.  @note Eq. (4)
[[nodiscard]] Vec2 velocity(const PaperState& s) noexcept;
/// Autopilot heading theta wrapped to (-pi, pi].
[[nodiscard]] double heading(const PaperState& s) noexcept;
/// Autopilot speed v = l' (not |X'|, which is sqrt(v^2 + l^2 theta'^2)), ft/s.
[[nodiscard]] double speed(const PaperState& s) noexcept;

[[nodiscard]] Vec2 position(const UnicycleState& s) noexcept;
[[nodiscard]] Vec2 velocity(const UnicycleState& s) noexcept;
[[nodiscard]] double heading(const UnicycleState& s) noexcept;
[[nodiscard]] double speed(const UnicycleState& s) noexcept;

[[nodiscard]] Vec2 position(const State& s) noexcept;
[[nodiscard]] Vec2 velocity(const State& s) noexcept;
[[nodiscard]] double heading(const State& s) noexcept;
[[nodiscard]] double speed(const State& s) noexcept;
/// Direction of motion atan2(X'), in (-pi, pi]; the heading when |X'| is below 1e-9 ft/s.
/// Equals heading() for the unicycle; differs for the paper model when theta' != 0.
[[nodiscard]] double course(const State& s) noexcept;

// ---- time derivatives and RK4 ----------------------------------------------------------

/// Time derivative of the paper model, packed in the same fields (l', theta', v', theta'').
[[nodiscard]] PaperState derivative(const Autopilot& ap, const PaperState& s,
                                    const Command& u) noexcept;
/// Time derivative of the unicycle (x', y', psi', v', psi'').
[[nodiscard]] UnicycleState derivative(const Autopilot& ap, const UnicycleState& s,
                                       const Command& u) noexcept;

/// One classical RK4 step of length dt (s) with the command held constant. No allocation.
[[nodiscard]] PaperState step(const Autopilot& ap, const PaperState& s, const Command& u,
                              double dt) noexcept;
[[nodiscard]] UnicycleState step(const Autopilot& ap, const UnicycleState& s, const Command& u,
                                 double dt) noexcept;
[[nodiscard]] State step(const Autopilot& ap, const State& s, const Command& u, double dt) noexcept;

// ---- the affine form X'' = F + G U (paper model) ---------------------------------------

/// F of X'' = F + G U for the paper model: F = J' (v, theta')^T + J (-v/tau_v, -b1 theta' -
/// b0 theta)^T.  @note Eq. (6), corrected (docs/uav.md).
[[nodiscard]] Vec2 drift(const Autopilot& ap, const PaperState& s) noexcept;
/// G = J diag(1/tau_v, b0); det G = l b0 / tau_v (singular at l = 0).  @note Eq. (6), corrected.
[[nodiscard]] Eigen::Matrix2d input_matrix(const Autopilot& ap, const PaperState& s) noexcept;
/// J = [[cos, -l sin], [sin, l cos]].  @note Eq. (4)
[[nodiscard]] Eigen::Matrix2d jacobian(const PaperState& s) noexcept;
/// J' = [[-sin theta', -v sin - l cos theta'], [cos theta', v cos - l sin theta']].  @note Eq. (5)
[[nodiscard]] Eigen::Matrix2d jacobian_rate(const PaperState& s) noexcept;

// ---- the look-ahead point of the unicycle ----------------------------------------------

/// p = X + L (cos psi, sin psi), ft.
[[nodiscard]] Vec2 look_ahead_point(const UnicycleState& s, double look_ahead) noexcept;
/// p' = v t + L psi' n, with t = (cos psi, sin psi), n = (-sin psi, cos psi).
[[nodiscard]] Vec2 look_ahead_velocity(const UnicycleState& s, double look_ahead) noexcept;
/// F_p of p'' = F_p + G_p U: (-v/tau_v - L psi'^2) t + (v psi' - L b1 psi' - L b0 psi) n.
[[nodiscard]] Vec2 look_ahead_drift(const Autopilot& ap, const UnicycleState& s,
                                    double look_ahead) noexcept;
/// G_p = [t / tau_v, L b0 n]; det G_p = L b0 / tau_v > 0 for every L > 0 (any speed).
[[nodiscard]] Eigen::Matrix2d look_ahead_input_matrix(const Autopilot& ap, const UnicycleState& s,
                                                      double look_ahead) noexcept;

}  // namespace uav
