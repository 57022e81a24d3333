#include <uav/sensor.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include "messages.hpp"

namespace uav {
namespace detail {
namespace {

double cross2(const Vec2& a, const Vec2& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

std::string num(double v) { return number_text(v); }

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

/// Angle of `v`, rad.
double angle_of(const Vec2& v) noexcept { return std::atan2(v.y(), v.x()); }

/// The silhouette of `obstacle` within `range` of `origin`: the extreme bearings, measured
/// from the direction of `reference` (a boundary point, the nearest one) and unwrapped
/// continuously along the boundary, so that a concave obstacle half around the UAV can span
/// more than pi. Writes the offsets (left >= 0 >= right) and the points.
struct Silhouette {
  double left = 0.0;
  double right = 0.0;
  Vec2 left_point = Vec2::Zero();
  Vec2 right_point = Vec2::Zero();

  void offer(double theta, const Vec2& q) noexcept {
    if (theta > left) {
      left = theta;
      left_point = q;
    }
    if (theta < right) {
      right = theta;
      right_point = q;
    }
  }
};

Silhouette silhouette(const Obstacle& obstacle, const Vec2& origin, const Vec2& reference,
                      double range) noexcept {
  Silhouette out;
  out.left_point = out.right_point = reference;
  const double phi0 = angle_of(reference - origin);
  if (obstacle.is_circle()) {
    const Vec2 c = obstacle.position() - origin;
    const double dist = c.norm();
    const double r = obstacle.radius();
    if (!(dist > r)) {  // inside or on it: everything around
      out.left = std::numbers::pi;
      out.right = -std::numbers::pi;
      return out;
    }
    const double centre = wrap_angle(angle_of(c) - phi0);
    const double tangent = std::sqrt(dist * dist - r * r);
    double half = 0.0;
    double reach = 0.0;
    if (tangent <= range) {
      half = std::asin(std::min(1.0, r / dist));
      reach = tangent;
    } else {
      // Where the circle meets the range circle (law of cosines).
      half = std::acos(
          std::clamp((dist * dist + range * range - r * r) / (2.0 * dist * range), -1.0, 1.0));
      reach = range;
    }
    out.left = std::max(0.0, centre + half);
    out.right = std::min(0.0, centre - half);
    out.left_point = origin + reach * Vec2(std::cos(phi0 + out.left), std::sin(phi0 + out.left));
    out.right_point = origin + reach * Vec2(std::cos(phi0 + out.right), std::sin(phi0 + out.right));
    return out;
  }
  const auto v = obstacle.world_vertices();
  const std::size_t n = v.size();
  // Unwrapped bearings of the vertices, walking along the boundary (each edge subtends less
  // than pi from a point outside it), then shifted so the reference point's bearing is 0.
  auto bearing = [&](const Vec2& q) { return angle_of(q - origin); };
  double theta = wrap_angle(bearing(v[0]) - phi0);
  double best = std::numeric_limits<double>::infinity();
  double theta_ref = 0.0;
  // First pass: where the reference lies on the unwrapped scale.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2 ab = b - a;
    const double t = std::clamp((reference - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double e = (a + t * ab - reference).squaredNorm();
    if (e < best) {
      best = e;
      theta_ref = theta + wrap_angle(bearing(reference) - bearing(a));
    }
    theta += wrap_angle(bearing(b) - bearing(a));
  }
  const double shift = -2.0 * std::numbers::pi * std::round(theta_ref / (2.0 * std::numbers::pi));
  theta = wrap_angle(bearing(v[0]) - phi0) + shift;
  const double range2 = range * range;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2 ab = b - a;
    // The part of the edge within range: |a + t ab - origin|^2 <= range^2, t in [0, 1].
    const Vec2 ao = a - origin;
    const double qa = ab.squaredNorm();
    const double qb = ao.dot(ab);
    const double qc = ao.squaredNorm() - range2;
    const double disc = qb * qb - qa * qc;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      const double t0 = std::max(0.0, (-qb - root) / qa);
      const double t1 = std::min(1.0, (-qb + root) / qa);
      if (t0 <= t1) {
        for (const double t : {t0, t1}) {
          const Vec2 q = a + t * ab;
          out.offer(theta + wrap_angle(bearing(q) - bearing(a)), q);
        }
      }
    }
    theta += wrap_angle(bearing(b) - bearing(a));
  }
  return out;
}

}  // namespace
}  // namespace detail

void SensorSpec::validate(std::string_view where) const {
  const SensorSpec& spec = *this;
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
  spec_.validate(where);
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
    // The silhouette turns with the (noisy) bearing of the nearest point.
    if (best.d2 > 0.0 && !det.inside) {
      const detail::Silhouette sil = detail::silhouette(ob, position, best.point, spec_.range);
      det.left_point = sil.left_point;
      det.right_point = sil.right_point;
      det.left_alpha = det.alpha + sil.left;
      det.right_alpha = det.alpha + sil.right;
    } else {  // on or inside the boundary: it is all around
      det.left_point = det.right_point = best.point;
      det.left_alpha = det.alpha + std::numbers::pi;
      det.right_alpha = det.alpha - std::numbers::pi;
    }
    out.push_back(det);
  }
}

}  // namespace uav
