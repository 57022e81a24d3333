#include <uav/path.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include <uav/error.hpp>

#include "messages.hpp"

namespace uav {

namespace detail {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what, double value) {
  fail_value(where, what, value);
}

void require_positive(const std::string& where, double value) {
  if (!(std::isfinite(value) && value > 0.0)) fail(where, "must be positive and finite", value);
}

void require_finite(const std::string& where, const Vec2& p) {
  if (!p.allFinite()) {
    throw uav::Error(where + ": must be finite, got " + point_text(p));
  }
}

double cross(const Vec2& a, const Vec2& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

PathSegment make_leg(const std::string& where, const Vec2& a, const Vec2& b) {
  require_finite(where, a);
  require_finite(where, b);
  const double len = (b - a).norm();
  if (!(len > 0.0)) {
    throw uav::Error(where + ": consecutive points must be distinct, got " + point_text(a) +
                     " twice");
  }
  PathSegment seg;
  seg.start = a;
  seg.direction = (b - a) / len;
  seg.length = len;
  return seg;
}

struct Local {
  Vec2 point;
  Vec2 tangent;
};

// Point and unit tangent at arc length u (0 <= u <= length) within one piece.
Local at(const PathSegment& seg, double u) noexcept {
  if (!seg.is_arc) return {seg.start + u * seg.direction, seg.direction};
  const double a = seg.start_angle + seg.turn * u / seg.radius;
  const Vec2 radial(std::cos(a), std::sin(a));
  return {seg.centre + seg.radius * radial, seg.turn * Vec2(-radial.y(), radial.x())};
}

// Arc length (within the piece) of the nearest point of `seg` to `p`.
double nearest(const PathSegment& seg, const Vec2& p) noexcept {
  if (!seg.is_arc) {
    const double u = (p - seg.start).dot(seg.direction);
    return u < 0.0 ? 0.0 : (u > seg.length ? seg.length : u);
  }
  const Vec2 r = p - seg.centre;
  if (r.norm() == 0.0) return 0.0;  // every point is nearest; take the start
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double rel = std::fmod(seg.turn * (std::atan2(r.y(), r.x()) - seg.start_angle), two_pi);
  if (rel < 0.0) rel += two_pi;
  const double sweep = seg.length / seg.radius;
  if (rel <= sweep) return rel * seg.radius;
  const double d_start = (p - at(seg, 0.0).point).norm();
  const double d_end = (p - at(seg, seg.length).point).norm();
  return d_end < d_start ? seg.length : 0.0;
}

}  // namespace
}  // namespace detail

Path::Path(std::vector<detail::PathSegment> segments, double speed)
    : segments_(std::move(segments)), speed_(speed) {
  for (auto& seg : segments_) {
    seg.s0 = length_;
    length_ += seg.length;
  }
}

Path Path::line(const Vec2& start, const Vec2& end, double speed) {
  detail::require_positive("uav::Path::line: speed", speed);
  return Path({detail::make_leg("uav::Path::line", start, end)}, speed);
}

Path Path::polyline(const std::vector<Vec2>& waypoints, double speed) {
  detail::require_positive("uav::Path::polyline: speed", speed);
  if (waypoints.size() < 2) {
    detail::fail("uav::Path::polyline", "needs at least 2 waypoints",
                 static_cast<double>(waypoints.size()));
  }
  std::vector<detail::PathSegment> legs;
  legs.reserve(waypoints.size() - 1);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    legs.push_back(detail::make_leg("uav::Path::polyline: waypoint " + std::to_string(i + 1),
                                    waypoints[i], waypoints[i + 1]));
  }
  return Path(std::move(legs), speed);
}

Path Path::arc(const Vec2& centre, double radius, double start_angle, double sweep, double speed) {
  detail::require_positive("uav::Path::arc: speed", speed);
  detail::require_positive("uav::Path::arc: radius", radius);
  detail::require_finite("uav::Path::arc: centre", centre);
  if (!std::isfinite(start_angle)) {
    detail::fail("uav::Path::arc: start_angle", "must be finite", start_angle);
  }
  if (!(std::isfinite(sweep) && sweep != 0.0)) {
    detail::fail("uav::Path::arc: sweep", "must be finite and non-zero", sweep);
  }
  detail::PathSegment seg;
  seg.is_arc = true;
  seg.centre = centre;
  seg.radius = radius;
  seg.start_angle = start_angle;
  seg.turn = sweep > 0.0 ? 1.0 : -1.0;
  seg.length = std::abs(sweep) * radius;
  return Path({seg}, speed);
}

Path Path::from_spec(const PathSpec& spec) {
  switch (spec.kind) {
    case PathKind::line:
      if (spec.points.size() != 2) {
        detail::fail("PathSpec(line).points", "needs exactly 2 points (start, end)",
                     static_cast<double>(spec.points.size()));
      }
      return line(spec.points[0], spec.points[1], spec.speed);
    case PathKind::polyline:
      return polyline(spec.points, spec.speed);
    case PathKind::arc:
      if (spec.points.size() != 1) {
        detail::fail("PathSpec(arc).points", "needs exactly 1 point (the centre)",
                     static_cast<double>(spec.points.size()));
      }
      return arc(spec.points[0], spec.radius, spec.start_angle, spec.sweep, spec.speed);
  }
  detail::fail("PathSpec.kind", "unknown kind", static_cast<double>(spec.kind));
}

std::vector<Vec2> Path::trace(std::size_t count) const {
  count = std::max<std::size_t>(count, 2);
  std::vector<Vec2> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    out.push_back(
        sample(duration() * static_cast<double>(i) / static_cast<double>(count - 1)).position);
  }
  return out;
}

std::vector<Vec2> Path::outline() const {
  std::vector<Vec2> pts;
  auto push = [&pts](const Vec2& p) {
    if (pts.empty() || (pts.back() - p).norm() > 1e-9 * (1.0 + p.norm())) pts.push_back(p);
  };
  for (const detail::PathSegment& seg : segments_) {
    if (!seg.is_arc) {
      push(seg.start);
      push(seg.start + seg.direction * seg.length);
      continue;
    }
    const double sweep = seg.radius > 0.0 ? seg.length / seg.radius : 0.0;
    const double pieces = std::clamp(std::ceil(64.0 * sweep / std::numbers::pi), 2.0, 20000.0);
    const auto n = static_cast<int>(std::isfinite(pieces) ? pieces : 2.0);
    for (int j = 0; j <= n; ++j) {
      const double a = seg.start_angle + seg.turn * sweep * j / n;
      push(seg.centre + seg.radius * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return pts;
}

PathSample Path::sample(double t) const noexcept {
  PathSample out;
  if (!(t >= 0.0)) {  // also NaN
    out.position = start();
    return out;
  }
  const double s = speed_ * t;
  if (s > length_) {
    out.position = end();
    return out;
  }
  std::size_t i = 0;
  while (i + 1 < segments_.size() && s >= segments_[i + 1].s0) ++i;
  const auto& seg = segments_[i];
  const double u = s - seg.s0;
  const auto local = detail::at(seg, u);
  out.position = local.point;
  out.velocity = speed_ * local.tangent;
  if (seg.is_arc) {
    out.acceleration = (speed_ * speed_ / seg.radius) * (seg.centre - local.point) / seg.radius;
  }
  return out;
}

PathProjection Path::project(const Vec2& p) const noexcept {
  PathProjection best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const auto& seg = segments_[i];
    const double u = detail::nearest(seg, p);
    const auto local = detail::at(seg, u);
    const double d = (p - local.point).norm();
    if (d < best.distance) {
      best.point = local.point;
      best.tangent = local.tangent;
      best.arc_length = seg.s0 + u;
      best.distance = d;
      best.segment = i;
    }
  }
  best.time = best.arc_length / speed_;
  const double side = detail::cross(best.tangent, p - best.point);
  best.cross_track = side >= 0.0 ? best.distance : -best.distance;
  return best;
}

Vec2 Path::start() const noexcept { return detail::at(segments_.front(), 0.0).point; }
Vec2 Path::end() const noexcept {
  const auto& last = segments_.back();
  return detail::at(last, last.length).point;
}

}  // namespace uav
