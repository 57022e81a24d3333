#include <uav/sensor.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

namespace uav {
namespace detail {
namespace {

double cross2(const Vec2& a, const Vec2& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// The footprint's angular part, in the frame of a UAV at `origin` with
/// heading `heading`: bearings within +-half_fov (the apex included).
struct Wedge {
  Vec2 origin;
  double heading;
  double half_fov;
  Vec2 left_ray;   // unit direction of the bearing +half_fov boundary
  Vec2 right_ray;  // unit direction of the bearing -half_fov boundary
  bool full;       // the whole plane

  bool holds(const Vec2& p) const noexcept {
    if (full) return true;
    const Vec2 r = p - origin;
    if (r.x() == 0.0 && r.y() == 0.0) return true;
    return std::abs(wrap_angle(std::atan2(r.y(), r.x()) - heading)) <= half_fov;
  }
};

/// Keeps the candidate q if it is nearer to the origin than the best so far.
struct Nearest {
  Vec2 origin;
  double d2 = std::numeric_limits<double>::infinity();
  Vec2 point = Vec2::Zero();

  void offer(const Vec2& q) noexcept {
    const double e = (q - origin).squaredNorm();
    if (e < d2) {
      d2 = e;
      point = q;
    }
  }
};

/// Offers the points where the ray origin + s*dir (s >= 0) meets segment ab.
void ray_segment(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b,
                 Nearest& best) noexcept {
  const Vec2 ab = b - a;
  const Vec2 ao = a - origin;
  const double den = cross2(dir, ab);
  if (den == 0.0) {
    if (cross2(dir, ao) != 0.0) return;  // parallel, apart
    // Collinear: the overlap's nearest point is an endpoint on the ray, or
    // the origin itself if the segment straddles it.
    const double sa = ao.dot(dir);
    const double sb = (b - origin).dot(dir);
    if (sa >= 0.0) best.offer(a);
    if (sb >= 0.0) best.offer(b);
    if ((sa <= 0.0) != (sb <= 0.0)) best.offer(origin);
    return;
  }
  const double s = cross2(ao, ab) / den;
  const double t = cross2(ao, dir) / den;
  if (s >= 0.0 && t >= 0.0 && t <= 1.0) best.offer(origin + s * dir);
}

/// Offers the points where the ray origin + s*dir (s >= 0) meets the circle.
void ray_circle(const Vec2& origin, const Vec2& dir, const Vec2& centre, double radius,
                Nearest& best) noexcept {
  // |origin + s dir - centre|^2 = r^2, |dir| = 1: s^2 + 2 b s + c = 0.
  const Vec2 oc = origin - centre;
  const double b = oc.dot(dir);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) return;
  const double root = std::sqrt(disc);
  for (const double s : {-b - root, -b + root}) {
    if (s >= 0.0) best.offer(origin + s * dir);
  }
}

/// The nearest point to the wedge's origin of the obstacle's boundary within
/// the wedge (d2 = infinity when none). The distance to the origin along a
/// segment is convex, and along a circle monotone in the angle from the
/// nearest point, so the minimum over the part inside the wedge is the
/// unconstrained minimiser if it is inside, else an end of an inside piece:
/// a segment end inside the wedge or a crossing with one of the two rays.
Nearest nearest_in_wedge(const Wedge& w, const Obstacle& obstacle) noexcept {
  Nearest best{w.origin};
  if (obstacle.is_circle()) {
    const Vec2 q = obstacle.nearest_boundary_point(w.origin);
    if (w.holds(q)) {
      best.offer(q);
      return best;
    }
    ray_circle(w.origin, w.left_ray, obstacle.position(), obstacle.radius(), best);
    ray_circle(w.origin, w.right_ray, obstacle.position(), obstacle.radius(), best);
    return best;
  }
  const auto v = obstacle.world_vertices();
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2 ab = b - a;
    const double t = std::clamp((w.origin - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Vec2 q = a + t * ab;
    if (w.holds(q)) {
      best.offer(q);
      continue;
    }
    if (w.holds(a)) best.offer(a);
    if (w.holds(b)) best.offer(b);
    if (!w.full) {
      ray_segment(w.origin, w.left_ray, a, b, best);
      ray_segment(w.origin, w.right_ray, a, b, best);
    }
  }
  return best;
}

}  // namespace
}  // namespace detail

void validate(const SensorSpec& spec, std::string_view where) {
  auto fail = [&](std::string_view key, const std::string& what) {
    throw Error(std::string(where) + std::string(key) + ": " + what);
  };
  if (!(std::isfinite(spec.range) && spec.range > 0.0)) {
    fail("/range", "range must be finite and > 0, got " + detail::num(spec.range));
  }
  if (!(spec.field_of_view > 0.0 && spec.field_of_view <= 2.0 * std::numbers::pi)) {
    fail("/field_of_view",
         "field_of_view (full angle) must be in (0, 2 pi], got " + detail::num(spec.field_of_view));
  }
  if (!(std::isfinite(spec.range_noise_sd) && spec.range_noise_sd >= 0.0)) {
    fail("/range_noise_sd",
         "range_noise_sd must be finite and >= 0, got " + detail::num(spec.range_noise_sd));
  }
  if (!(std::isfinite(spec.bearing_noise_sd) && spec.bearing_noise_sd >= 0.0)) {
    fail("/bearing_noise_sd",
         "bearing_noise_sd must be finite and >= 0, got " + detail::num(spec.bearing_noise_sd));
  }
}

Sensor::Sensor(const SensorSpec& spec, std::string_view where) : spec_(spec) {
  validate(spec_, where);
  reseed(spec_.seed);
}

void Sensor::reseed(std::uint64_t seed) noexcept {
  rng_.seed(seed);
  normal_.reset();
}

void Sensor::sense(const Vec2& position, double heading, std::span<const Obstacle> obstacles,
                   std::vector<Detection>& out) {
  out.clear();
  const double half = 0.5 * spec_.field_of_view;
  const detail::Wedge wedge{position,
                            heading,
                            half,
                            Vec2(std::cos(heading + half), std::sin(heading + half)),
                            Vec2(std::cos(heading - half), std::sin(heading - half)),
                            half >= std::numbers::pi};
  const double range2 = spec_.range * spec_.range;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& ob = obstacles[i];
    if ((ob.position() - position).norm() - ob.bounding_radius() > spec_.range) continue;
    const detail::Nearest best = detail::nearest_in_wedge(wedge, ob);
    // The nearest point in the wedge is in range iff any point in the wedge is.
    if (!(best.d2 <= range2)) continue;
    Detection det;
    det.obstacle = i;
    det.point = best.point;
    det.d = std::sqrt(best.d2);
    const Vec2 r = best.point - position;
    det.alpha = det.d > 0.0 ? wrap_angle(std::atan2(r.y(), r.x()) - heading) : 0.0;
    det.inside = ob.contains(position);
    det.velocity = ob.velocity();
    if (spec_.range_noise_sd > 0.0) {
      det.d = std::max(0.0, det.d + spec_.range_noise_sd * normal_(rng_));
    }
    if (spec_.bearing_noise_sd > 0.0) {
      det.alpha = wrap_angle(det.alpha + spec_.bearing_noise_sd * normal_(rng_));
    }
    out.push_back(det);
  }
}

}  // namespace uav
