#include <uav/potential_field.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "carrot.hpp"
#include "messages.hpp"

namespace uav {
namespace {

/// Obstacle indices whose side memory is reserved up front (more grow it once).
constexpr std::size_t k_reserved_obstacles = 16;

[[noreturn]] void fail(std::string_view where, std::string_view name, std::string_view what,
                       double value) {
  detail::fail_value(std::string(where) + '/' + std::string(name), what, value);
}

void positive(std::string_view where, std::string_view name, double value) {
  if (!std::isfinite(value) || value <= 0.0) fail(where, name, "must be finite and > 0", value);
}

void non_negative(std::string_view where, std::string_view name, double value) {
  if (!std::isfinite(value) || value < 0.0) fail(where, name, "must be finite and >= 0", value);
}

bool finite(const Vec2& v) noexcept { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/// What decide() may use of a detection: finite readings (d, alpha) and velocity.
bool usable(const Detection& det) noexcept {
  return std::isfinite(det.d) && det.d >= 0.0 && std::isfinite(det.alpha) && finite(det.velocity);
}

/// +1 (pass on the obstacle's left) or -1 (its right): the side whose silhouette edge is
/// nearer the bearing `desired` (from the course); an exact tie passes on the right.
/// Without a silhouette (non-finite, or not right < left) the nearest point stands for the
/// obstacle: pass on the side of it where the desired bearing is.
signed char choose_side(const Detection& det, double desired) noexcept {
  const double left = det.left_alpha;
  const double right = det.right_alpha;
  // The silhouette's bearings are unwrapped about alpha; so is the desired bearing.
  const double beta = det.alpha + wrap_angle(desired - det.alpha);
  if (!(std::isfinite(left) && std::isfinite(right) && right < left)) {
    return beta > det.alpha ? 1 : -1;
  }
  return std::abs(left - beta) < std::abs(beta - right) ? 1 : -1;
}

/// The remembered side, unless the UAV's motion relative to the obstacle (own velocity minus
/// the obstacle's) already passes clear of its whole silhouette on the other side: then that
/// side. Without a usable silhouette or relative motion, the remembered side. (Kept until
/// reset(), a side chosen at first sight made the vortex drag a UAV that the repulsion had
/// pushed round the other way back across the obstacle's front: seen on the battery.)
signed char keep_or_switch(const Detection& det, signed char side, const Vec2& own_velocity,
                           double course) noexcept {
  const double left = det.left_alpha;
  const double right = det.right_alpha;
  if (!(std::isfinite(left) && std::isfinite(right) && right < left)) return side;
  const Vec2 relative = own_velocity - det.velocity;
  if (!finite(relative) || !(relative.squaredNorm() > 0.0)) return side;
  // Unwrapped about alpha, as the silhouette's bearings are.
  const double gamma =
      det.alpha + wrap_angle(std::atan2(relative.y(), relative.x()) - course - det.alpha);
  if (side > 0 && gamma < right) return -1;
  if (side < 0 && gamma > left) return 1;
  return side;
}

}  // namespace

void PotentialFieldParams::validate(std::string_view where) const {
  positive(where, "carrot_distance", carrot_distance);
  positive(where, "attraction_gain", attraction_gain);
  positive(where, "influence_distance", influence_distance);
  positive(where, "repulsion_gain", repulsion_gain);
  positive(where, "min_clearance", min_clearance);
  non_negative(where, "vortex_gain", vortex_gain);
  non_negative(where, "closing_gain", closing_gain);
  non_negative(where, "closing_time", closing_time);
  if (!(backward_slowdown >= 0.0 && backward_slowdown <= 1.0)) {
    fail(where, "backward_slowdown", "must be in [0, 1]", backward_slowdown);
  }
}

PotentialFieldAvoider::PotentialFieldAvoider(const PotentialFieldParams& params) : params_(params) {
  params_.validate();
  side_.reserve(k_reserved_obstacles);
}

AvoidanceDecision PotentialFieldAvoider::decide(const Situation& s) {
  AvoidanceDecision out;
  if (s.detections.empty()) return out;
  if (!std::isfinite(s.course) || !finite(s.position) || !finite(s.path_point) ||
      !std::isfinite(s.path_speed)) {
    return out;
  }
  const PotentialFieldParams& p = params_;
  const Vec2 course_dir(std::cos(s.course), std::sin(s.course));
  const Vec2 course_left(-course_dir.y(), course_dir.x());
  const Vec2 toward = detail::toward_carrot(s, p.carrot_distance);
  const double path_speed = std::max(s.path_speed, 0.0);
  const Vec2 desired = path_speed * toward;
  const double speed_ref = std::max(path_speed, 1.0);
  const double safety = std::isfinite(s.safety_radius) ? std::max(s.safety_radius, 0.0) : 0.0;

  Vec2 force = p.attraction_gain * toward;
  bool any = false;
  double strongest = 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.detections.size(); ++i) {
    const Detection& det = s.detections[i];
    if (!usable(det)) continue;
    any = true;
    if (det.obstacle >= side_.size()) side_.resize(det.obstacle + 1, 0);
    // Line of sight toward the nearest boundary point, from the sensor's readings.
    const double bearing = s.course + det.alpha;
    const Vec2 los(std::cos(bearing), std::sin(bearing));
    const double approach = std::max(0.0, -det.velocity.dot(los));
    const double reach = p.influence_distance + p.closing_time * approach;
    const double margin = std::max(det.d - safety, p.min_clearance);
    double magnitude = 0.0;
    if (margin < reach) {
      // Khatib: the gradient of eta/2 (1/c - 1/c0)^2.
      magnitude = p.repulsion_gain * (1.0 / margin - 1.0 / reach) / (margin * margin) *
                  (1.0 + p.closing_gain * approach / speed_ref);
    }
    if (magnitude > strongest || (strongest == 0.0 && det.d < nearest)) out.dominant = i;
    strongest = std::max(strongest, magnitude);
    nearest = std::min(nearest, det.d);
    if (magnitude == 0.0) continue;

    signed char& side = side_[det.obstacle];
    if (side == 0) {
      // Chosen when the obstacle first pushes, in its own frame.
      Vec2 relative = desired - det.velocity;
      if (relative.squaredNorm() == 0.0) relative = toward;
      side = choose_side(det, std::atan2(relative.y(), relative.x()) - s.course);
    } else {
      side = keep_or_switch(det, side, s.velocity, s.course);
    }
    const Vec2 repulsion = -magnitude * los;
    // Passing on the left (side +1) turns left: the repulsion rotated clockwise.
    const Vec2 vortex =
        side > 0 ? Vec2(repulsion.y(), -repulsion.x()) : Vec2(-repulsion.y(), repulsion.x());
    force += repulsion + p.vortex_gain * std::max(0.0, std::cos(det.alpha)) * vortex;
  }
  if (!any) return out;

  const double forward = force.dot(course_dir);
  const double lateral = force.dot(course_left);
  // No lateral component at all: hold the course (a symmetric local minimum stays one).
  double change = lateral != 0.0 ? std::atan2(lateral, forward) : 0.0;
  const double step = s.limits.heading_step_max;
  change = std::max(-step, std::min(step, change));
  const double total = std::hypot(forward, lateral);
  double speed = path_speed;
  if (total > 0.0 && forward < 0.0) speed *= 1.0 - p.backward_slowdown * (-forward / total);
  speed = std::max(s.limits.speed_min, std::min(s.limits.speed_max, speed));
  if (!std::isfinite(change) || !std::isfinite(speed)) return AvoidanceDecision{};
  out.speed = speed;
  out.heading_change = change;
  out.valid = true;
  return out;
}

void PotentialFieldAvoider::reset() noexcept {
  std::fill(side_.begin(), side_.end(), static_cast<signed char>(0));
}

std::unique_ptr<AvoidancePolicy> PotentialFieldAvoider::clone() const {
  auto copy = std::make_unique<PotentialFieldAvoider>(*this);
  copy->side_.reserve(std::max(k_reserved_obstacles, side_.capacity()));
  return copy;
}

int PotentialFieldAvoider::side(std::size_t obstacle) const noexcept {
  return obstacle < side_.size() ? side_[obstacle] : 0;
}

}  // namespace uav
