// Paths: hand-computed samples and projections, derivatives against finite differences.
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <vector>

#include <uav/error.hpp>
#include <uav/path.hpp>

namespace {

using uav::Path;
using uav::PathKind;
using uav::PathSpec;
using uav::Vec2;

constexpr double k_pi = std::numbers::pi;

void expect_vec(const Vec2& got, const Vec2& want, double tol = 1e-9) {
  EXPECT_NEAR(got.x(), want.x(), tol);
  EXPECT_NEAR(got.y(), want.y(), tol);
}

// Central differences of position give velocity, of velocity give acceleration, at random
// times strictly inside a piece (fixed seed).
void check_derivatives(const Path& path, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pick(0.01, path.duration() - 0.01);
  const double h = 1e-4;
  for (int i = 0; i < 20; ++i) {
    const double t = pick(rng);
    const auto s = path.sample(t);
    const auto ahead = path.sample(t + h);
    const auto behind = path.sample(t - h);
    // skip the rare sample straddling a polyline corner
    if ((ahead.velocity - behind.velocity).norm() > 1e-2 * (1.0 + s.velocity.norm()) &&
        s.acceleration.norm() == 0.0) {
      continue;
    }
    expect_vec((ahead.position - behind.position) / (2.0 * h), s.velocity, 1e-6);
    expect_vec((ahead.velocity - behind.velocity) / (2.0 * h), s.acceleration, 1e-5);
  }
}

TEST(PathLine, SamplesLengthDuration) {
  const Path p = Path::line(Vec2(0, 0), Vec2(300, 400), 50.0);
  EXPECT_DOUBLE_EQ(p.length(), 500.0);
  EXPECT_DOUBLE_EQ(p.duration(), 10.0);
  const auto s = p.sample(2.0);
  expect_vec(s.position, Vec2(60, 80));
  expect_vec(s.velocity, Vec2(30, 40));
  expect_vec(s.acceleration, Vec2(0, 0));
  check_derivatives(p);
}

TEST(PathLine, HoldsItsEndsOutsideTheDuration) {
  const Path p = Path::line(Vec2(1, 2), Vec2(301, 2), 10.0);
  const auto before = p.sample(-5.0);
  expect_vec(before.position, Vec2(1, 2));
  expect_vec(before.velocity, Vec2(0, 0));
  const auto after = p.sample(100.0);
  expect_vec(after.position, Vec2(301, 2));
  expect_vec(after.velocity, Vec2(0, 0));
  expect_vec(p.sample(std::nan("")).position, Vec2(1, 2));
}

TEST(PathLine, ProjectionAndSignedCrossTrack) {
  const Path p = Path::line(Vec2(0, 0), Vec2(300, 400), 50.0);  // direction (0.6, 0.8)
  auto right = p.project(Vec2(100, 0));  // u = 60 -> (36, 48), offset (64, -48)
  expect_vec(right.point, Vec2(36, 48));
  EXPECT_NEAR(right.distance, 80.0, 1e-9);
  EXPECT_NEAR(right.cross_track, -80.0, 1e-9);
  EXPECT_NEAR(right.arc_length, 60.0, 1e-9);
  EXPECT_NEAR(right.time, 1.2, 1e-12);
  auto left = p.project(Vec2(0, 100));  // u = 80 -> (48, 64), offset (-48, 36)
  expect_vec(left.point, Vec2(48, 64));
  EXPECT_NEAR(left.cross_track, 60.0, 1e-9);
  auto beyond = p.project(Vec2(330, 440));  // past the end
  expect_vec(beyond.point, Vec2(300, 400));
  EXPECT_NEAR(beyond.distance, 50.0, 1e-9);
}

TEST(PathPolyline, SamplesAndCorners) {
  const Path p = Path::polyline({Vec2(0, 0), Vec2(100, 0), Vec2(100, 100)}, 10.0);
  EXPECT_DOUBLE_EQ(p.length(), 200.0);
  EXPECT_DOUBLE_EQ(p.duration(), 20.0);
  expect_vec(p.sample(15.0).position, Vec2(100, 50));
  expect_vec(p.sample(15.0).velocity, Vec2(0, 10));
  expect_vec(p.sample(5.0).velocity, Vec2(10, 0));
  expect_vec(p.end(), Vec2(100, 100));
  check_derivatives(p);
}

TEST(PathPolyline, ProjectionAndSignedCrossTrack) {
  const Path p = Path::polyline({Vec2(0, 0), Vec2(100, 0), Vec2(100, 100)}, 10.0);
  auto a = p.project(Vec2(50, 10));  // above the first (eastward) leg: left
  expect_vec(a.point, Vec2(50, 0));
  EXPECT_NEAR(a.cross_track, 10.0, 1e-12);
  EXPECT_EQ(a.segment, 0u);
  auto b = p.project(Vec2(90, 50));  // west of the northward leg: left; leg 0 is 50 away
  expect_vec(b.point, Vec2(100, 50));
  EXPECT_NEAR(b.cross_track, 10.0, 1e-12);
  EXPECT_EQ(b.segment, 1u);
  EXPECT_NEAR(b.arc_length, 150.0, 1e-12);
  auto c = p.project(Vec2(110, 50));  // east of the northward leg: right
  EXPECT_NEAR(c.cross_track, -10.0, 1e-12);
  auto d = p.project(Vec2(110, -10));  // outside the corner: nearest is the corner
  expect_vec(d.point, Vec2(100, 0));
  EXPECT_NEAR(d.distance, std::sqrt(200.0), 1e-12);
  EXPECT_NEAR(d.cross_track, -std::sqrt(200.0), 1e-12);  // right of the first leg
  EXPECT_NEAR(d.time, 10.0, 1e-12);
}

TEST(PathArc, SamplesCounterClockwise) {
  // centre 0, R = 100, from angle 0 through pi/2 at 50 ft/s: omega = 0.5 rad/s.
  const Path p = Path::arc(Vec2(0, 0), 100.0, 0.0, k_pi / 2.0, 50.0);
  EXPECT_NEAR(p.length(), 50.0 * k_pi, 1e-12);
  EXPECT_NEAR(p.duration(), k_pi, 1e-12);
  const auto s = p.sample(1.0);
  expect_vec(s.position, 100.0 * Vec2(std::cos(0.5), std::sin(0.5)));
  expect_vec(s.velocity, 50.0 * Vec2(-std::sin(0.5), std::cos(0.5)));
  expect_vec(s.acceleration, -25.0 * Vec2(std::cos(0.5), std::sin(0.5)));
  expect_vec(p.end(), Vec2(0, 100));
  check_derivatives(p);
}

TEST(PathArc, SamplesClockwiseOffCentre) {
  // centre (10, 20), R = 40, start angle pi/2 (point (10, 60)), sweep -pi, speed 20: w = 0.5.
  const Path p = Path::arc(Vec2(10, 20), 40.0, k_pi / 2.0, -k_pi, 20.0);
  const double a = k_pi / 2.0 - 0.5 * 2.0;
  const auto s = p.sample(2.0);
  expect_vec(s.position, Vec2(10, 20) + 40.0 * Vec2(std::cos(a), std::sin(a)));
  expect_vec(s.velocity, 20.0 * Vec2(std::sin(a), -std::cos(a)));
  expect_vec(p.end(), Vec2(10, -20));
  check_derivatives(p);
}

TEST(PathArc, ProjectionAndSignedCrossTrack) {
  const Path ccw = Path::arc(Vec2(0, 0), 100.0, 0.0, k_pi / 2.0, 50.0);
  auto in = ccw.project(Vec2(30, 40));  // r = 50: nearest (60, 80); inside is left for CCW
  expect_vec(in.point, Vec2(60, 80));
  EXPECT_NEAR(in.cross_track, 50.0, 1e-9);
  EXPECT_NEAR(in.arc_length, 100.0 * std::atan2(4.0, 3.0), 1e-9);
  auto out = ccw.project(Vec2(120, 160));
  EXPECT_NEAR(out.cross_track, -100.0, 1e-9);
  auto past = ccw.project(Vec2(-100, 10));  // beyond the sweep: the end (0, 100) is closer
  expect_vec(past.point, Vec2(0, 100));
  EXPECT_NEAR(past.distance, std::sqrt(100.0 * 100.0 + 90.0 * 90.0), 1e-9);
  const Path cw = Path::arc(Vec2(0, 0), 100.0, 0.0, -k_pi / 2.0, 50.0);
  auto cw_in = cw.project(Vec2(30, -40));  // inside is right for CW
  expect_vec(cw_in.point, Vec2(60, -80));
  EXPECT_NEAR(cw_in.cross_track, -50.0, 1e-9);
  auto centre = ccw.project(Vec2(0, 0));  // every point equidistant: take the start
  EXPECT_NEAR(centre.distance, 100.0, 1e-12);
}

TEST(PathSpec, BuildsEveryKind) {
  PathSpec line{PathKind::line, {Vec2(0, 0), Vec2(30, 40)}, 5.0};
  EXPECT_DOUBLE_EQ(Path::from_spec(line).duration(), 10.0);
  PathSpec poly{PathKind::polyline, {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)}, 2.0};
  EXPECT_DOUBLE_EQ(Path::from_spec(poly).length(), 20.0);
  PathSpec arc{PathKind::arc, {Vec2(0, 0)}, 10.0, 20.0, 0.0, k_pi};
  EXPECT_NEAR(Path::from_spec(arc).length(), 20.0 * k_pi, 1e-12);
}

void expect_error(const PathSpec& spec, const std::string& needle) {
  try {
    (void)Path::from_spec(spec);
    ADD_FAILURE() << "no throw, expected " << needle;
  } catch (const uav::Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(PathSpec, RejectsBadInputWithLocatedMessages) {
  expect_error({PathKind::line, {Vec2(0, 0), Vec2(1, 0)}, 0.0}, "speed");
  expect_error({PathKind::line, {Vec2(0, 0)}, 1.0}, "exactly 2 points");
  expect_error({PathKind::line, {Vec2(3, 4), Vec2(3, 4)}, 1.0}, "[3, 4]");
  expect_error({PathKind::polyline, {Vec2(0, 0)}, 1.0}, "at least 2 waypoints");
  expect_error({PathKind::polyline, {Vec2(0, 0), Vec2(1, 0), Vec2(1, 0)}, 1.0}, "waypoint 2");
  expect_error({PathKind::arc, {Vec2(0, 0)}, 1.0, -1.0, 0.0, 1.0}, "radius");
  expect_error({PathKind::arc, {Vec2(0, 0)}, 1.0, 5.0, 0.0, 0.0}, "sweep");
  expect_error({PathKind::line, {Vec2(0, 0), Vec2(std::nan(""), 0)}, 1.0}, "finite");
}

}  // namespace

TEST(PathTrace, EvenlySpacedTimesFromStartToEnd) {
  // 100 ft at 10 ft/s: samples at t = 0, 5, 10 s are x = 0, 50, 100.
  const uav::Path line = uav::Path::line({0, 0}, {100, 0}, 10.0);
  const std::vector<uav::Vec2> points = line.trace(3);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0], uav::Vec2(0, 0));
  EXPECT_EQ(points[1], uav::Vec2(50, 0));
  EXPECT_EQ(points[2], uav::Vec2(100, 0));
  EXPECT_EQ(line.trace(1).size(), 2u);  // at least both ends
}

TEST(PathOutline, LegsByTheirEndsArcsBy64PointsPerPi) {
  // A polyline: its waypoints, each once (a leg's end is the next leg's start).
  const std::vector<uav::Vec2> w = {{0, 0}, {100, 0}, {100, 50}, {-20, 50}};
  EXPECT_EQ(uav::Path::polyline(w, 10.0).outline(), w);
  // A half circle of radius 10 about the origin from angle 0, counter-clockwise: 64 pieces,
  // 65 points, point j at angle j pi / 64.
  const std::vector<uav::Vec2> half = uav::Path::arc({0, 0}, 10.0, 0.0, k_pi, 5.0).outline();
  ASSERT_EQ(half.size(), 65u);
  for (std::size_t j = 0; j < half.size(); ++j) {
    const double a = k_pi * static_cast<double>(j) / 64.0;
    EXPECT_NEAR(half[j].x(), 10.0 * std::cos(a), 1e-12) << j;
    EXPECT_NEAR(half[j].y(), 10.0 * std::sin(a), 1e-12) << j;
  }
  // A short clockwise arc still gets both ends (at least 2 pieces).
  const std::vector<uav::Vec2> tiny = uav::Path::arc({0, 0}, 10.0, 0.0, -0.01, 5.0).outline();
  ASSERT_EQ(tiny.size(), 3u);
  EXPECT_NEAR(tiny.back().y(), 10.0 * std::sin(-0.01), 1e-12);
}
