#include <uav/arbiter.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace uav {
namespace {}  // namespace

const char* to_string(Mode mode) noexcept {
  switch (mode) {
    case Mode::track:
      return "track";
    case Mode::avoid:
      return "avoid";
    case Mode::rejoin:
      return "rejoin";
  }
  return "track";
}

std::vector<std::string> mode_names() {
  std::vector<std::string> names;
  for (const Mode mode : {Mode::track, Mode::avoid, Mode::rejoin})
    names.emplace_back(to_string(mode));
  return names;
}

Mode Arbiter::update(double t, std::span<const Detection> detections, const Vec2& position,
                     const Vec2& own_velocity, double course, double cross_track) noexcept {
  // A threat is an obstacle on a collision course: the relative velocity's direction (bearing
  // 0 of the view) inside its collision cone (the silhouette, each edge widened by the
  // clearance seen at that edge point's distance); or any obstacle within the clearance.
  double nearest_threat = std::numeric_limits<double>::infinity();
  double nearest_any = std::numeric_limits<double>::infinity();
  // Hysteresis: while rejoining, the tracker's guard keeps the course out of the full cone,
  // so only a course inside half of it (the UAV really turning in) calls the avoider back.
  const double clearance =
      mode_ == Mode::rejoin ? 0.5 * params_.gap_clearance : params_.gap_clearance;
  for (const Detection& d : detections) {
    if (d.d <= clearance ||
        collision_cone(d, position, own_velocity, course, clearance).contains(0.0)) {
      nearest_threat = std::min(nearest_threat, d.d);
    }
    nearest_any = std::min(nearest_any, d.d);
  }
  double nearest_ahead = nearest_threat;
  double nearest_front = nearest_threat;
  if (params_.aim == AvoiderParams::Aim::nearest) {
    // The paper's reading: threats are nearest points ahead of the beam; while rejoining,
    // only those within pi/4 of the nose.
    nearest_ahead = nearest_front = std::numeric_limits<double>::infinity();
    for (const Detection& d : detections) {
      const double bearing = std::abs(relative_view(d, own_velocity, course).alpha);
      if (bearing < std::numbers::pi / 2.0 - 1e-9) nearest_ahead = std::min(nearest_ahead, d.d);
      if (bearing < std::numbers::pi / 4.0) nearest_front = std::min(nearest_front, d.d);
    }
  }
  if (mode_ != Mode::avoid) {
    const double threat = mode_ == Mode::track ? nearest_ahead : nearest_front;
    if (threat < params_.engage_distance) {
      mode_ = Mode::avoid;
      clear_since_.reset();
    }
  } else if (nearest_ahead < params_.release_distance || nearest_any < params_.hold_distance) {
    clear_since_.reset();
  } else {
    if (!clear_since_) clear_since_ = t;
    if (t - *clear_since_ >= params_.release_time - 1e-9) {
      mode_ = Mode::rejoin;
    }
  }
  if (mode_ == Mode::rejoin && std::abs(cross_track) <= rejoin_tolerance_) {
    mode_ = Mode::track;
  }
  return mode_;
}

void Arbiter::reset() noexcept {
  mode_ = Mode::track;
  clear_since_.reset();
}

}  // namespace uav
