// The sensor's silhouette of each obstacle (Detection::left_*/right_*): the extreme bearings of
// the boundary within range, unwrapped about alpha. Golden values from closed forms (tangents
// of a circle, atan2 of polygon vertices, the range circle's crossing with an edge) and from a
// dense brute-force oracle that samples the boundary, never from the sensor itself.

#include <uav/sensor.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

namespace {

using uav::Detection;
using uav::Obstacle;
using uav::ObstacleSpec;
using uav::Sensor;
using uav::SensorSpec;
using uav::Vec2;

constexpr double k_pi = std::numbers::pi;
constexpr double k_tol = 1e-9;

Obstacle circle(Vec2 centre, double radius) {
  ObstacleSpec spec;
  spec.shape = uav::CircleShape{radius};
  spec.position = centre;
  return Obstacle(spec);
}

Obstacle polygon(std::vector<Vec2> vertices, Vec2 position = Vec2::Zero(), double heading = 0.0) {
  ObstacleSpec spec;
  spec.shape = uav::PolygonShape{std::move(vertices)};
  spec.position = position;
  spec.heading = heading;
  return Obstacle(spec);
}

SensorSpec spec_of(double range, double fov) {
  SensorSpec s;
  s.range = range;
  s.field_of_view = fov;
  return s;
}

Detection sense_one(const SensorSpec& spec, Vec2 position, double heading, const Obstacle& ob) {
  Sensor sensor(spec);
  std::vector<Obstacle> obstacles{ob};
  std::vector<Detection> out;
  sensor.sense(position, heading, obstacles, out);
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? Detection{} : out[0];
}

Vec2 polar(double r, double angle) { return r * Vec2(std::cos(angle), std::sin(angle)); }

double bearing(const Vec2& from, const Vec2& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

// The test's own world transform of a polygon's local vertices (not Obstacle's).
std::vector<Vec2> world(const std::vector<Vec2>& local, const Vec2& position, double heading) {
  std::vector<Vec2> out;
  const double c = std::cos(heading), s = std::sin(heading);
  for (const Vec2& v : local) {
    out.emplace_back(position.x() + c * v.x() - s * v.y(), position.y() + s * v.x() + c * v.y());
  }
  return out;
}

// The invariants every silhouette of a UAV outside the obstacle satisfies.
void expect_ordered(const Detection& d) {
  EXPECT_LE(d.right_alpha, d.alpha + k_tol);
  EXPECT_GE(d.left_alpha, d.alpha - k_tol);
}

// ---------------------------------------------------------------------------------------------
// Circles.

struct CircleCase {
  double distance;      // to the centre, ft
  double radius;        // ft
  double centre_angle;  // bearing of the centre relative to the heading, rad
  double heading;       // rad
  double fov;           // full angle
  friend std::ostream& operator<<(std::ostream& os, const CircleCase& c) {
    return os << "D=" << c.distance << " r=" << c.radius << " b=" << c.centre_angle
              << " h=" << c.heading << " fov=" << c.fov;
  }
};

// A test name from a case's numbers: "D100_r30_b0p7_h2p5_fov3p14" ('p' for the point, 'm' for
// a minus sign), so a failing case is named by what it is.
std::string circle_case_name(const CircleCase& c) {
  std::string out;
  const auto add = [&out](const char* key, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.3g", key, v);
    for (const char* q = buf; *q != '\0'; ++q) {
      out += *q == '.' ? 'p' : *q == '-' ? 'm' : *q;
    }
  };
  add("D", c.distance);
  add("_r", c.radius);
  add("_b", c.centre_angle);
  add("_h", c.heading);
  add("_fov", c.fov);
  return out;
}

class CircleInRange : public ::testing::TestWithParam<CircleCase> {};

// Wholly in range (tangent length <= range): the tangent points, at bearing offsets
// +-asin(r/D) from the centre's direction and sqrt(D^2 - r^2) away.
TEST_P(CircleInRange, GivesTheTangentPoints) {
  const CircleCase c = GetParam();
  const Vec2 uav(12.0, -7.0);
  const Vec2 centre = uav + polar(c.distance, c.heading + c.centre_angle);
  const Detection d = sense_one(spec_of(150.0, c.fov), uav, c.heading, circle(centre, c.radius));
  const double half = std::asin(c.radius / c.distance);
  const double tangent = std::sqrt(c.distance * c.distance - c.radius * c.radius);
  ASSERT_LE(tangent, 150.0);
  EXPECT_NEAR(d.alpha, c.centre_angle, 1e-9);
  EXPECT_NEAR(d.left_alpha, c.centre_angle + half, 1e-9);
  EXPECT_NEAR(d.right_alpha, c.centre_angle - half, 1e-9);
  const Vec2 left = uav + polar(tangent, c.heading + c.centre_angle + half);
  const Vec2 right = uav + polar(tangent, c.heading + c.centre_angle - half);
  EXPECT_NEAR((d.left_point - left).norm(), 0.0, 1e-7);
  EXPECT_NEAR((d.right_point - right).norm(), 0.0, 1e-7);
  // A tangent point is on the circle and the line of sight is perpendicular to the radius.
  EXPECT_NEAR((d.left_point - centre).norm(), c.radius, 1e-7);
  EXPECT_NEAR((d.left_point - uav).dot(d.left_point - centre), 0.0, 1e-6);
  expect_ordered(d);
}

INSTANTIATE_TEST_SUITE_P(
    Sensor, CircleInRange,
    ::testing::Values(CircleCase{100.0, 30.0, 0.0, 0.0, k_pi},     // dead ahead
                      CircleCase{100.0, 30.0, 0.7, 2.5, k_pi},     // left, heading near pi
                      CircleCase{80.0, 60.0, -0.4, -1.0, k_pi},    // wide: asin(0.75)
                      CircleCase{150.0, 10.0, 0.2, 0.0, k_pi},     // far, tangent 149.67 ft
                      CircleCase{50.0, 49.0, 0.0, 0.3, k_pi / 2},  // nearly touching: 78.5 deg
                      // Full field of view, centre behind: the silhouette straddles +-pi
                      // and is unwrapped about alpha (left_alpha > pi).
                      CircleCase{100.0, 30.0, 3.0, 0.0, 2.0 * k_pi},
                      CircleCase{100.0, 30.0, -3.0, 1.0, 2.0 * k_pi}),
    [](const auto& p) { return circle_case_name(p.param); });

// The field of view decides only whether the obstacle is seen: a circle whose centre is
// beyond the edge of the field of view still has its full silhouette, while alpha is the
// nearest point within the field of view (where the edge ray enters the circle).
TEST(Silhouette, FieldOfViewDoesNotClipTheSilhouette) {
  const double b = 100.0 * k_pi / 180.0;  // centre at 100 degrees, field of view +-90
  const Vec2 centre = polar(80.0, b);
  const Detection d = sense_one(spec_of(150.0, k_pi), Vec2::Zero(), 0.0, circle(centre, 30.0));
  EXPECT_NEAR(d.alpha, k_pi / 2.0, 1e-9);
  const double half = std::asin(30.0 / 80.0);
  EXPECT_NEAR(d.left_alpha, b + half, 1e-9);   // 122.0 degrees
  EXPECT_NEAR(d.right_alpha, b - half, 1e-9);  // 78.0 degrees
  expect_ordered(d);
}

// Partly out of range (tangent length > range): the extremes are where the circle meets the
// range circle. Hand values: D = 160, r = 30, R = 150: cos(half) = (D^2 + R^2 - r^2) / (2 D R)
// = 47200 / 48000, half = 0.182829 (asin(r/D) = 0.18862 would be the tangent).
TEST(Silhouette, CirclePartlyOutOfRangeEndsAtTheRangeCircle) {
  const double half = std::acos(47200.0 / 48000.0);
  ASSERT_NEAR(half, 0.1828287, 1e-6);
  for (const double b : {0.0, 0.5, -1.2}) {
    const Vec2 centre = polar(160.0, b);
    const Detection d = sense_one(spec_of(150.0, k_pi), Vec2::Zero(), 0.0, circle(centre, 30.0));
    EXPECT_NEAR(d.alpha, b, 1e-9) << b;
    EXPECT_NEAR(d.d, 130.0, 1e-9) << b;
    EXPECT_NEAR(d.left_alpha, b + half, 1e-9) << b;
    EXPECT_NEAR(d.right_alpha, b - half, 1e-9) << b;
    // Both points on the circle and on the range circle.
    for (const Vec2& p : {d.left_point, d.right_point}) {
      EXPECT_NEAR(p.norm(), 150.0, 1e-7) << b;
      EXPECT_NEAR((p - centre).norm(), 30.0, 1e-7) << b;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Convex polygons wholly in range: the extreme vertices. Oracle: every vertex's bearing
// relative to alpha, wrapped (a convex polygon seen from outside subtends less than pi).

struct PolygonCase {
  std::string name;
  std::vector<Vec2> local;
  Vec2 position;
  double obstacle_heading;
  Vec2 uav;
  double heading;
  friend std::ostream& operator<<(std::ostream& os, const PolygonCase& c) { return os << c.name; }
};

class ConvexInRange : public ::testing::TestWithParam<PolygonCase> {};

TEST_P(ConvexInRange, GivesTheExtremeVertices) {
  const PolygonCase& c = GetParam();
  const Detection d = sense_one(spec_of(150.0, 2.0 * k_pi), c.uav, c.heading,
                                polygon(c.local, c.position, c.obstacle_heading));
  const auto v = world(c.local, c.position, c.obstacle_heading);
  // Nearest point of the boundary, by dense sampling (full field of view).
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest = Vec2::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    for (int k = 0; k <= 20000; ++k) {
      const Vec2 q = a + (b - a) * (k / 20000.0);
      if ((q - c.uav).norm() < best) {
        best = (q - c.uav).norm();
        nearest = q;
      }
    }
  }
  const double alpha = uav::wrap_angle(bearing(c.uav, nearest) - c.heading);
  EXPECT_NEAR(d.alpha, alpha, 1e-3);
  double hi = -k_pi, lo = k_pi;
  Vec2 hi_v = Vec2::Zero(), lo_v = Vec2::Zero();
  for (const Vec2& q : v) {
    const double off = uav::wrap_angle(bearing(c.uav, q) - c.heading - d.alpha);
    if (off > hi) hi = off, hi_v = q;
    if (off < lo) lo = off, lo_v = q;
  }
  EXPECT_NEAR(d.left_alpha, d.alpha + hi, 1e-9);
  EXPECT_NEAR(d.right_alpha, d.alpha + lo, 1e-9);
  EXPECT_NEAR((d.left_point - hi_v).norm(), 0.0, 1e-7);
  EXPECT_NEAR((d.right_point - lo_v).norm(), 0.0, 1e-7);
  expect_ordered(d);
}

const std::vector<Vec2> k_square = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
const std::vector<Vec2> k_rectangle = {{-40, -8}, {40, -8}, {40, 8}, {-40, 8}};
const std::vector<Vec2> k_triangle = {{0, 0}, {30, -5}, {10, 25}};

INSTANTIATE_TEST_SUITE_P(
    Sensor, ConvexInRange,
    ::testing::Values(
        PolygonCase{"square_ahead", k_square, {100, 0}, 0.0, {0, 0}, 0.0},
        PolygonCase{"square_diagonal", k_square, {100, 0}, 0.0, {60, 40}, 0.0},
        PolygonCase{"square_rotated_behind", k_square, {100, 0}, 0.4, {160, 20}, 0.0},
        PolygonCase{"rectangle_broadside", k_rectangle, {0, 90}, 0.0, {10, 0}, 1.2},
        PolygonCase{"rectangle_end_on", k_rectangle, {100, 5}, 0.05, {0, 0}, 0.0},
        PolygonCase{"rectangle_oblique", k_rectangle, {50, 60}, 2.2, {-20, -10}, -0.5},
        PolygonCase{"triangle_left", k_triangle, {30, 70}, 1.0, {0, 0}, 0.0},
        PolygonCase{"triangle_straddling_pi", k_triangle, {-80, -10}, 0.3, {0, 0}, 0.0}),
    [](const auto& p) { return p.param.name; });

// One of the above by hand: the unit square of half-size 10 at (100, 0) seen from (60, 40):
// vertices at relative (30, -50), (50, -50), (50, -30), (30, -30); the nearest point is the
// corner (90, 10) at bearing -pi/4; the extremes are (110, 10) at atan2(-30, 50) and
// (90, -10) at atan2(-50, 30).
TEST(Silhouette, SquareFromTheDiagonalByHand) {
  const Detection d =
      sense_one(spec_of(150.0, k_pi), {60, 40}, 0.0, polygon(k_square, {100, 0}, 0.0));
  EXPECT_NEAR(d.alpha, -k_pi / 4.0, 1e-12);
  EXPECT_NEAR(d.d, std::hypot(30.0, 30.0), 1e-12);
  EXPECT_NEAR(d.left_alpha, std::atan2(-30.0, 50.0), 1e-12);
  EXPECT_NEAR(d.right_alpha, std::atan2(-50.0, 30.0), 1e-12);
  EXPECT_NEAR((d.left_point - Vec2(110, 10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.right_point - Vec2(90, -10)).norm(), 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// A concave C seen from inside its notch: the span exceeds pi.

// The C of half-size 50 with a notch of half-height 20 open toward local -x, 70 deep (to
// x = 20), at (100, 0). The UAV at local (5, 3), heading 0: the nearest point is the notch's
// bottom (20, 3), 15 ft ahead (alpha = 0). Walking the boundary, the bearings reach the tips
// (-50, 20) at atan2(17, -55) = 2.8420 and (-50, -20) at atan2(-23, -55) = -2.7454: a span of
// 5.587 rad. The nearest-point reading alone would miss that the UAV is nearly enclosed.
const std::vector<Vec2> k_c_shape = {{-50, -50}, {50, -50}, {50, 50},  {-50, 50},
                                     {-50, 20},  {20, 20},  {20, -20}, {-50, -20}};

TEST(Silhouette, ConcaveNotchFromInsideSpansMoreThanPi) {
  const Vec2 uav(105, 3);
  const Detection d = sense_one(spec_of(150.0, k_pi), uav, 0.0, polygon(k_c_shape, {100, 0}));
  EXPECT_FALSE(d.inside);
  EXPECT_NEAR(d.d, 15.0, 1e-12);
  EXPECT_NEAR(d.alpha, 0.0, 1e-12);
  EXPECT_NEAR(d.left_alpha, std::atan2(17.0, -55.0), 1e-12);
  EXPECT_NEAR(d.right_alpha, std::atan2(-23.0, -55.0), 1e-12);
  EXPECT_GT(d.left_alpha - d.right_alpha, k_pi);
  EXPECT_NEAR((d.left_point - Vec2(50, 20)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.right_point - Vec2(50, -20)).norm(), 0.0, 1e-12);
}

// The same C turned by pi/2 and the UAV heading 1 rad: the silhouette turns with it (the
// bearings are heading-relative and unwrapped about alpha, whatever the wrap of the world
// angles).
TEST(Silhouette, ConcaveNotchTurnedWithTheUav) {
  const double turn = k_pi / 2.0;
  const Vec2 position(-30, 40);
  const Vec2 uav = world({{5, 3}}, position, turn)[0];
  const double heading = turn + 0.0;  // facing the notch's bottom
  const Detection d =
      sense_one(spec_of(150.0, k_pi), uav, heading, polygon(k_c_shape, position, turn));
  EXPECT_NEAR(d.alpha, 0.0, 1e-9);
  EXPECT_NEAR(d.left_alpha, std::atan2(17.0, -55.0), 1e-9);
  EXPECT_NEAR(d.right_alpha, std::atan2(-23.0, -55.0), 1e-9);
  // Heading 1 rad off the notch axis: every bearing is 1 rad less... except alpha, which is
  // still the nearest point (the bottom is 15 ft away, within the field of view).
  const Detection e =
      sense_one(spec_of(150.0, 2.0 * k_pi), uav, heading + 1.0, polygon(k_c_shape, position, turn));
  EXPECT_NEAR(e.alpha, -1.0, 1e-9);
  EXPECT_NEAR(e.left_alpha, std::atan2(17.0, -55.0) - 1.0, 1e-9);
  EXPECT_NEAR(e.right_alpha, std::atan2(-23.0, -55.0) - 1.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Polygons partly beyond the range.

// A wall 400 ft long, 40 ft thick, 80 ft ahead, range 150: the in-range part of its near face
// ends where x = 80 meets the range circle, y = +-sqrt(150^2 - 80^2): bearings +-acos(80/150).
TEST(Silhouette, LongWallEndsAtTheRangeCircle) {
  const std::vector<Vec2> wall = {{-20, -200}, {20, -200}, {20, 200}, {-20, 200}};
  const Detection d = sense_one(spec_of(150.0, k_pi), Vec2::Zero(), 0.0, polygon(wall, {100, 0}));
  const double edge = std::acos(80.0 / 150.0);
  EXPECT_NEAR(d.alpha, 0.0, 1e-12);
  EXPECT_NEAR(d.left_alpha, edge, 1e-9);
  EXPECT_NEAR(d.right_alpha, -edge, 1e-9);
  const double y = std::sqrt(150.0 * 150.0 - 80.0 * 80.0);
  EXPECT_NEAR((d.left_point - Vec2(80, y)).norm(), 0.0, 1e-7);
  EXPECT_NEAR((d.right_point - Vec2(80, -y)).norm(), 0.0, 1e-7);
}

// The same bar by hand: x in [-80, 10], y in [40, 60], seen from the origin with heading -0.2
// (field of view pi: world bearings up to pi/2 - 0.2), range 85. The nearest point (0, 40) is
// outside the field of view; the nearest inside is where the edge ray meets y = 40, at
// distance 40 / sin(pi/2 - 0.2), alpha = pi/2. The right extreme is the corner (10, 40), the
// left one where y = 40 meets the range circle, x = -sqrt(85^2 - 40^2) = -75.
TEST(Silhouette, NearestPointOutsideTheFieldOfViewAnchorsAtTheEdgeRay) {
  const std::vector<Vec2> bar = {{-45, -10}, {45, -10}, {45, 10}, {-45, 10}};
  const Detection d = sense_one(spec_of(85.0, k_pi), Vec2::Zero(), -0.2, polygon(bar, {-35, 50}));
  EXPECT_NEAR(d.alpha, k_pi / 2.0, 1e-9);
  EXPECT_NEAR(d.d, 40.0 / std::sin(k_pi / 2.0 - 0.2), 1e-9);
  EXPECT_NEAR(d.right_alpha, std::atan2(40.0, 10.0) + 0.2, 1e-9);
  EXPECT_NEAR(d.left_alpha, std::atan2(40.0, -75.0) + 0.2, 1e-9);
  EXPECT_NEAR((d.left_point - Vec2(-75, 40)).norm(), 0.0, 1e-7);
  EXPECT_NEAR((d.right_point - Vec2(10, 40)).norm(), 0.0, 1e-9);
}

// Brute-force oracle: sample the boundary densely, unwrap the bearing continuously along it,
// find the nearest sampled point within range and field of view, keep the samples within
// range and take the extreme unwrapped offsets from the nearest one.
struct Oracle {
  double alpha = 0.0, left = 0.0, right = 0.0;
  Vec2 left_point = Vec2::Zero(), right_point = Vec2::Zero();
};

Oracle brute_force(const std::vector<Vec2>& v, const Vec2& uav, double heading, double range,
                   double fov) {
  std::vector<Vec2> pts;
  std::vector<double> theta;
  double unwrapped = bearing(uav, v[0]);
  double previous = unwrapped;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const int per_edge = std::max(100, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int k = 0; k < per_edge; ++k) {
      const Vec2 q = a + (b - a) * (static_cast<double>(k) / per_edge);
      const double raw = bearing(uav, q);
      unwrapped += uav::wrap_angle(raw - previous);
      previous = raw;
      pts.push_back(q);
      theta.push_back(unwrapped);
    }
  }
  std::size_t ref = pts.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double dist = (pts[i] - uav).norm();
    const double rel = uav::wrap_angle(theta[i] - heading);
    if (dist <= range && std::abs(rel) <= 0.5 * fov && dist < best) {
      best = dist;
      ref = i;
    }
  }
  Oracle o;
  if (ref == pts.size()) return o;
  o.alpha = uav::wrap_angle(theta[ref] - heading);
  o.left_point = o.right_point = pts[ref];  // the nearest point may be an extreme itself
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if ((pts[i] - uav).norm() > range) continue;
    const double off = theta[i] - theta[ref];
    if (off > o.left) o.left = off, o.left_point = pts[i];
    if (off < o.right) o.right = off, o.right_point = pts[i];
  }
  return o;
}

struct PartialCase {
  std::string name;
  std::vector<Vec2> local;
  Vec2 position;
  double obstacle_heading;
  Vec2 uav;
  double heading;
  double range;
  friend std::ostream& operator<<(std::ostream& os, const PartialCase& c) { return os << c.name; }
};

class PartlyInRange : public ::testing::TestWithParam<PartialCase> {};

TEST_P(PartlyInRange, MatchesTheBruteForceOracle) {
  const PartialCase& c = GetParam();
  const auto v = world(c.local, c.position, c.obstacle_heading);
  const Oracle o = brute_force(v, c.uav, c.heading, c.range, k_pi);
  const Detection d = sense_one(spec_of(c.range, k_pi), c.uav, c.heading,
                                polygon(c.local, c.position, c.obstacle_heading));
  // Sampling steps are below 0.02 ft at 10 ft or more: bearings good to 2e-3 rad.
  constexpr double tol = 2e-3;
  EXPECT_NEAR(d.alpha, o.alpha, tol);
  EXPECT_NEAR(d.left_alpha - d.alpha, o.left, tol);
  EXPECT_NEAR(d.right_alpha - d.alpha, o.right, tol);
  EXPECT_NEAR((d.left_point - o.left_point).norm(), 0.0, 0.05);
  EXPECT_NEAR((d.right_point - o.right_point).norm(), 0.0, 0.05);
  // Some of the obstacle is really out of range (else the case tests nothing new).
  double far = 0.0;
  for (const Vec2& q : v) far = std::max(far, (q - c.uav).norm());
  EXPECT_GT(far, c.range) << "case not partly out of range";
  expect_ordered(d);
}

std::vector<Vec2> star(int n, double outer, double inner) {
  std::vector<Vec2> p;
  for (int i = 0; i < 2 * n; ++i) {
    const double a = k_pi * i / n;
    const double r = i % 2 == 0 ? outer : inner;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

// A wall spiralling 1.5 turns out from near the UAV, centre line r = 30 + 8 phi, 10 ft thick:
// seen from the middle it spans about 3 pi, so the boundary's unwrapped bearings must be
// anchored at the nearest point (the inner end, 25 ft away), not at the first vertex.
std::vector<Vec2> spiral() {
  std::vector<Vec2> outer, inner;
  for (int i = 0; i <= 94; ++i) {
    const double phi = 0.1 * i;
    const double r = 30.0 + 8.0 * phi;
    outer.emplace_back((r + 5.0) * std::cos(phi), (r + 5.0) * std::sin(phi));
    inner.emplace_back((r - 5.0) * std::cos(phi), (r - 5.0) * std::sin(phi));
  }
  std::vector<Vec2> p(outer.rbegin(), outer.rend());  // start at the far end, outside
  p.insert(p.end(), inner.begin(), inner.end());
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Sensor, PartlyInRange,
    ::testing::Values(
        PartialCase{"wall_oblique",
                    {{-20, -200}, {20, -200}, {20, 200}, {-20, 200}},
                    {110, 30},
                    0.6,
                    {0, 0},
                    0.0,
                    150.0},
        PartialCase{"star_ahead", star(6, 120, 60), {170, 20}, 0.2, {0, 0}, 0.0, 150.0},
        PartialCase{"star_left", star(5, 100, 45), {40, 150}, 1.1, {0, 0}, 0.3, 130.0},
        PartialCase{"c_notch_short_range", k_c_shape, {100, 0}, 0.0, {105, 3}, 0.0, 52.0},
        PartialCase{"c_notch_from_outside", k_c_shape, {100, 0}, 0.0, {20, -10}, 0.0, 100.0},
        PartialCase{"c_back_side", k_c_shape, {100, 0}, 0.0, {190, 25}, k_pi, 70.0},
        // Its nearest point (0, 40) is outside the field of view (heading -0.2): alpha is where
        // the edge ray meets the bottom face, and the silhouette is anchored there.
        PartialCase{"bar_nearest_outside_fov",
                    {{-45, -10}, {45, -10}, {45, 10}, {-45, 10}},
                    {-35, 50},
                    0.0,
                    {0, 0},
                    -0.2,
                    85.0},
        PartialCase{"spiral_from_inside", spiral(), {0, 0}, 0.0, {1, -2}, 0.1, 100.0},
        PartialCase{"spiral_turned", spiral(), {50, 20}, 2.5, {52, 19}, 2.4, 90.0},
        PartialCase{"bar_heading_pi",
                    {{-150, -15}, {150, -15}, {150, 15}, {-150, 15}},
                    {-90, -40},
                    2.8,
                    {0, 0},
                    k_pi - 0.2,
                    120.0}),
    [](const auto& p) { return p.param.name; });

// ---------------------------------------------------------------------------------------------
// Noise and degenerate positions.

// Bearing noise turns the whole silhouette with alpha (the offsets stay as without noise);
// range noise changes only d; the points stay noise-free.
TEST(Silhouette, BearingNoiseTurnsTheWholeSilhouette) {
  std::vector<Obstacle> obstacles = {circle({100, 20}, 30), polygon(k_c_shape, {300, 0}),
                                     polygon(k_square, {90, -60}, 0.3)};
  const Vec2 uav(0, 0);
  SensorSpec clean_spec = spec_of(150.0, k_pi);
  SensorSpec noisy_spec = clean_spec;
  noisy_spec.bearing_noise_sd = 0.05;
  noisy_spec.range_noise_sd = 2.0;
  Sensor clean(clean_spec), noisy(noisy_spec);
  std::vector<Detection> a, b;
  int turned = 0;
  for (int step = 0; step < 20; ++step) {
    const Vec2 at = uav + Vec2(10.0 * step, 0.0);
    clean.sense(at, 0.0, obstacles, a);
    noisy.sense(at, 0.0, obstacles, b);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(b[i].left_alpha - b[i].alpha, a[i].left_alpha - a[i].alpha, 1e-12);
      EXPECT_NEAR(b[i].right_alpha - b[i].alpha, a[i].right_alpha - a[i].alpha, 1e-12);
      EXPECT_EQ(b[i].left_point, a[i].left_point);
      EXPECT_EQ(b[i].right_point, a[i].right_point);
      EXPECT_EQ(b[i].point, a[i].point);
      if (std::abs(b[i].alpha - a[i].alpha) > 1e-6) ++turned;
    }
  }
  EXPECT_GT(turned, 10);  // the noise was on
}

// On the boundary or inside, the obstacle is all around: +-pi about alpha.
TEST(Silhouette, OnOrInsideTheObstacleIsAllAround) {
  const SensorSpec full = spec_of(150.0, 2.0 * k_pi);
  struct Where {
    const char* name;
    Obstacle ob;
    Vec2 uav;
    double heading;
  };
  const std::vector<Where> cases = {
      {"inside circle", circle({100, 0}, 30), {95, 4}, 0.3},
      {"on circle", circle({100, 0}, 30), {70, 0}, 0.0},
      {"inside square", polygon(k_square, {100, 0}), {95, 2}, 0.0},
      {"on square edge", polygon(k_square, {100, 0}), {90, 3}, 1.0},
      {"inside the C's wall", polygon(k_c_shape, {100, 0}), {140, 0}, -2.0},
  };
  for (const Where& w : cases) {
    const Detection d = sense_one(full, w.uav, w.heading, w.ob);
    EXPECT_NEAR(d.left_alpha, d.alpha + k_pi, 1e-12) << w.name;
    EXPECT_NEAR(d.right_alpha, d.alpha - k_pi, 1e-12) << w.name;
  }
  // The same with a half field of view and the heading away from the nearest point.
  const Detection d = sense_one(spec_of(150.0, k_pi), {95, 2}, k_pi, polygon(k_square, {100, 0}));
  EXPECT_TRUE(d.inside);
  EXPECT_NEAR(d.left_alpha - d.right_alpha, 2.0 * k_pi, 1e-12);
}

}  // namespace
