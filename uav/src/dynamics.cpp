#include <uav/dynamics.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include <uav/error.hpp>
#include "messages.hpp"

namespace uav {

namespace detail {
namespace {

void require_positive(std::string_view where, const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    fail_value(std::string(where) + '/' + field, "must be positive and finite", value);
  }
}

// The autopilot lags, shared by both models (Eq. 1 corrected).
double speed_rate(const Autopilot& ap, double v, double v_c) noexcept {
  return (v_c - v) / ap.tau_v;
}
double heading_accel(const Autopilot& ap, double theta, double theta_dot, double theta_c) noexcept {
  return -ap.b1() * theta_dot + ap.b0() * wrap_angle(theta_c - theta);
}

// s + h * k, field by field.
PaperState axpy(const PaperState& s, double h, const PaperState& k) noexcept {
  return {s.l + h * k.l, s.theta + h * k.theta, s.v + h * k.v, s.theta_dot + h * k.theta_dot};
}
UnicycleState axpy(const UnicycleState& s, double h, const UnicycleState& k) noexcept {
  return {s.position + h * k.position, s.psi + h * k.psi, s.v + h * k.v, s.psi_dot + h * k.psi_dot};
}

template <class S>
S rk4(const Autopilot& ap, const S& s, const Command& u, double dt) noexcept {
  const S k1 = derivative(ap, s, u);
  const S k2 = derivative(ap, axpy(s, 0.5 * dt, k1), u);
  const S k3 = derivative(ap, axpy(s, 0.5 * dt, k2), u);
  const S k4 = derivative(ap, axpy(s, dt, k3), u);
  S out = axpy(s, dt / 6.0, k1);
  out = axpy(out, dt / 3.0, k2);
  out = axpy(out, dt / 3.0, k3);
  return axpy(out, dt / 6.0, k4);
}

}  // namespace
}  // namespace detail

void Autopilot::validate(std::string_view where) const {
  detail::require_positive(where, "tau_v", tau_v);
  detail::require_positive(where, "tau_theta", tau_theta);
  detail::require_positive(where, "zeta", zeta);
}

PaperState paper_state(const Vec2& position, double v, double heading_at_origin) noexcept {
  const double l = position.norm();
  const double theta = l > 0.0 ? std::atan2(position.y(), position.x()) : heading_at_origin;
  return {l, theta, v, 0.0};
}

Vec2 position(const PaperState& s) noexcept {
  return {s.l * std::cos(s.theta), s.l * std::sin(s.theta)};
}
Vec2 velocity(const PaperState& s) noexcept {
  return jacobian(s) * Eigen::Vector2d(s.v, s.theta_dot);
}
double heading(const PaperState& s) noexcept { return wrap_angle(s.theta); }
double speed(const PaperState& s) noexcept { return s.v; }

Vec2 position(const UnicycleState& s) noexcept { return s.position; }
Vec2 velocity(const UnicycleState& s) noexcept {
  return {s.v * std::cos(s.psi), s.v * std::sin(s.psi)};
}
double heading(const UnicycleState& s) noexcept { return wrap_angle(s.psi); }
double speed(const UnicycleState& s) noexcept { return s.v; }

Vec2 position(const State& s) noexcept {
  return std::visit([](const auto& x) { return position(x); }, s);
}
Vec2 velocity(const State& s) noexcept {
  return std::visit([](const auto& x) { return velocity(x); }, s);
}
double heading(const State& s) noexcept {
  return std::visit([](const auto& x) { return heading(x); }, s);
}
double speed(const State& s) noexcept {
  return std::visit([](const auto& x) { return speed(x); }, s);
}
double course(const State& s) noexcept {
  const Vec2 vel = velocity(s);
  if (vel.norm() < 1e-9) return heading(s);
  return wrap_angle(std::atan2(vel.y(), vel.x()));
}

PaperState derivative(const Autopilot& ap, const PaperState& s, const Command& u) noexcept {
  return {s.v, s.theta_dot, detail::speed_rate(ap, s.v, u.speed),
          detail::heading_accel(ap, s.theta, s.theta_dot, u.heading)};
}

UnicycleState derivative(const Autopilot& ap, const UnicycleState& s, const Command& u) noexcept {
  return {velocity(s), s.psi_dot, detail::speed_rate(ap, s.v, u.speed),
          detail::heading_accel(ap, s.psi, s.psi_dot, u.heading)};
}

PaperState step(const Autopilot& ap, const PaperState& s, const Command& u, double dt) noexcept {
  return detail::rk4(ap, s, u, dt);
}
UnicycleState step(const Autopilot& ap, const UnicycleState& s, const Command& u,
                   double dt) noexcept {
  return detail::rk4(ap, s, u, dt);
}
State step(const Autopilot& ap, const State& s, const Command& u, double dt) noexcept {
  return std::visit([&](const auto& x) -> State { return step(ap, x, u, dt); }, s);
}

Eigen::Matrix2d jacobian(const PaperState& s) noexcept {
  const double c = std::cos(s.theta);
  const double sn = std::sin(s.theta);
  Eigen::Matrix2d j;
  j << c, -s.l * sn, sn, s.l * c;
  return j;
}

Eigen::Matrix2d jacobian_rate(const PaperState& s) noexcept {
  const double c = std::cos(s.theta);
  const double sn = std::sin(s.theta);
  const double w = s.theta_dot;
  Eigen::Matrix2d jd;
  jd << -sn * w, -s.v * sn - s.l * c * w, c * w, s.v * c - s.l * sn * w;
  return jd;
}

Vec2 drift(const Autopilot& ap, const PaperState& s) noexcept {
  const Eigen::Vector2d rates(s.v, s.theta_dot);
  const Eigen::Vector2d lag(-s.v / ap.tau_v, -ap.b1() * s.theta_dot - ap.b0() * s.theta);
  return jacobian_rate(s) * rates + jacobian(s) * lag;
}

Eigen::Matrix2d input_matrix(const Autopilot& ap, const PaperState& s) noexcept {
  Eigen::Matrix2d g = jacobian(s);
  g.col(0) /= ap.tau_v;
  g.col(1) *= ap.b0();
  return g;
}

namespace detail {
namespace {
Vec2 tangent(double a) noexcept { return {std::cos(a), std::sin(a)}; }
Vec2 normal(double a) noexcept { return {-std::sin(a), std::cos(a)}; }
}  // namespace
}  // namespace detail

Vec2 look_ahead_point(const UnicycleState& s, double look_ahead) noexcept {
  return s.position + look_ahead * detail::tangent(s.psi);
}

Vec2 look_ahead_velocity(const UnicycleState& s, double look_ahead) noexcept {
  return s.v * detail::tangent(s.psi) + look_ahead * s.psi_dot * detail::normal(s.psi);
}

Vec2 look_ahead_drift(const Autopilot& ap, const UnicycleState& s, double look_ahead) noexcept {
  const double w = s.psi_dot;
  const double along = -s.v / ap.tau_v - look_ahead * w * w;
  const double across = s.v * w - look_ahead * (ap.b1() * w + ap.b0() * s.psi);
  return along * detail::tangent(s.psi) + across * detail::normal(s.psi);
}

Eigen::Matrix2d look_ahead_input_matrix(const Autopilot& ap, const UnicycleState& s,
                                        double look_ahead) noexcept {
  Eigen::Matrix2d g;
  g.col(0) = detail::tangent(s.psi) / ap.tau_v;
  g.col(1) = look_ahead * ap.b0() * detail::normal(s.psi);
  return g;
}

}  // namespace uav
