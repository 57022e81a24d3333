#include <uav/tracker.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include <uav/error.hpp>
#include "messages.hpp"

namespace uav {

namespace detail {
namespace {

[[noreturn]] void bad(std::string_view where, const char* field, const char* what, double value) {
  fail_value(std::string(where) + '/' + field, what, value);
}

double cross(const Vec2& a, const Vec2& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

// Clamp speed and the heading step theta_c - theta (not wrapped: for Eq. (8) theta_c is a
// linear input, and a 5 rad demand must saturate to +step_max, not wrap to -1.28 rad).
Command clamp_step(double speed, double delta, double heading_now,
                   const CommandLimits& limits) noexcept {
  const double v = std::isfinite(speed) ? speed : 0.0;
  const double d = std::isfinite(delta) ? delta : 0.0;
  return {std::clamp(v, limits.speed_min, limits.speed_max),
          heading_now + std::clamp(d, -limits.heading_step_max, limits.heading_step_max)};
}

TrackerOutput finish(const Command& raw, double heading_now, const CommandLimits& limits,
                     bool fallback) noexcept {
  TrackerOutput out;
  out.raw = raw;
  out.command = clamp_step(raw.speed, raw.heading - heading_now, heading_now, limits);
  out.saturated = out.command.speed != raw.speed || out.command.heading != raw.heading;
  out.fallback = fallback;
  return out;
}

}  // namespace
}  // namespace detail

void CommandLimits::validate(std::string_view where) const {
  if (!std::isfinite(speed_min)) detail::bad(where, "speed_min", "must be finite", speed_min);
  if (!(std::isfinite(speed_max) && speed_max >= speed_min)) {
    detail::bad(where, "speed_max", "must be finite and >= speed_min", speed_max);
  }
  if (!(heading_step_max > 0.0 && heading_step_max <= std::numbers::pi)) {
    detail::bad(where, "heading_step_max", "must be in (0, pi]", heading_step_max);
  }
}

void TrackerParams::validate(std::string_view where) const {
  if (!(std::isfinite(gains.kp) && gains.kp > 0.0)) {
    detail::bad(where, "kp", "must be positive and finite", gains.kp);
  }
  if (!(std::isfinite(gains.kd) && gains.kd > 0.0)) {
    detail::bad(where, "kd", "must be positive and finite", gains.kd);
  }
  limits.validate(where);
  if (!(std::isfinite(singular_radius) && singular_radius > 0.0)) {
    detail::bad(where, "singular_radius", "must be positive and finite", singular_radius);
  }
  if (!(std::isfinite(look_ahead) && look_ahead > 0.0)) {
    detail::bad(where, "look_ahead", "must be positive and finite", look_ahead);
  }
  if (!(std::isfinite(hold_time) && hold_time >= 0.0)) {
    detail::bad(where, "hold_time", "must be finite and >= 0", hold_time);
  }
}

Command saturate(const Command& u, double heading_now, const CommandLimits& limits) noexcept {
  const double delta = std::isfinite(u.heading) ? wrap_angle(u.heading - heading_now) : 0.0;
  return detail::clamp_step(u.speed, delta, heading_now, limits);
}

Tracker::Tracker(const Autopilot& autopilot, const TrackerParams& params)
    : autopilot_(autopilot), params_(params) {
  autopilot_.validate();
  params_.validate();
}

TrackerOutput Tracker::evaluate(const PaperState& s, const PathSample& ref) const noexcept {
  const auto& g = params_.gains;
  const Vec2 e = position(s) - ref.position;
  if (!(std::abs(s.l) >= params_.singular_radius)) {
    // Pointing law near the departure point, where X' = v (cos theta, sin theta).
    const Vec2 w = ref.velocity - (g.kp / g.kd) * e;
    const double theta_c =
        w.norm() > 1e-9 ? s.theta + wrap_angle(std::atan2(w.y(), w.x()) - s.theta) : s.theta;
    const Command raw{w.dot(Vec2(std::cos(s.theta), std::sin(s.theta))),
                      theta_c + 0.5 * params_.hold_time * s.theta_dot};
    return detail::finish(raw, s.theta, params_.limits, true);
  }
  const Vec2 e_dot = velocity(s) - ref.velocity;
  const Vec2 a = ref.acceleration - g.kd * e_dot - g.kp * e;
  const Eigen::Vector2d u =
      input_matrix(autopilot_, s).inverse() * (a - drift(autopilot_, s));  // Eq. (8)
  return detail::finish({u(0), u(1) + 0.5 * params_.hold_time * s.theta_dot}, s.theta,
                        params_.limits, false);
}

TrackerOutput Tracker::evaluate(const UnicycleState& s, const PathSample& ref) const noexcept {
  const auto& g = params_.gains;
  const double L = params_.look_ahead;
  Vec2 p_ref = ref.position;
  Vec2 p_ref_dot = ref.velocity;
  Vec2 p_ref_ddot = ref.acceleration;
  const double v_ref = ref.velocity.norm();
  if (v_ref > 1e-9) {
    // p* = X* + L t*: psi*' = (X*' x X*'') / |X*'|^2; psi*'' = 0 (constant speed, piecewise
    // constant curvature).
    const Vec2 t = ref.velocity / v_ref;
    const Vec2 n(-t.y(), t.x());
    const double w = detail::cross(ref.velocity, ref.acceleration) / (v_ref * v_ref);
    p_ref += L * t;
    p_ref_dot += L * w * n;
    p_ref_ddot -= L * w * w * t;
  }
  const Vec2 e = look_ahead_point(s, L) - p_ref;
  const Vec2 e_dot = look_ahead_velocity(s, L) - p_ref_dot;
  const Vec2 a = p_ref_ddot - g.kd * e_dot - g.kp * e;
  const Eigen::Vector2d u = look_ahead_input_matrix(autopilot_, s, L).inverse() *
                            (a - look_ahead_drift(autopilot_, s, L));
  return detail::finish({u(0), u(1) + 0.5 * params_.hold_time * s.psi_dot}, s.psi, params_.limits,
                        false);
}

TrackerOutput Tracker::evaluate(const State& s, const PathSample& ref) const noexcept {
  return std::visit([&](const auto& x) { return evaluate(x, ref); }, s);
}

}  // namespace uav
