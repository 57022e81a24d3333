// Obstacle geometry and motion against hand-computed cases.
#include <uav/obstacle.hpp>

#include <gtest/gtest.h>

#include "common/error_of.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using uav::Obstacle;
using uav::ObstacleSpec;
using uav::PolygonShape;
using uav::Vec2;

constexpr double k_pi = std::numbers::pi;
constexpr double k_tol = 1e-9;

Obstacle polygon(std::vector<Vec2> vertices, Vec2 position = Vec2::Zero(), double heading = 0.0) {
  ObstacleSpec spec;
  spec.shape = PolygonShape{std::move(vertices)};
  spec.position = position;
  spec.heading = heading;
  return Obstacle(spec);
}

// The U: a 6x6 square with a 2-wide notch from the top down to y = 2.
std::vector<Vec2> u_shape() {
  return {{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}};
}

void expect_near(const Vec2& got, const Vec2& want, double tol = k_tol) {
  EXPECT_NEAR(got.x(), want.x(), tol);
  EXPECT_NEAR(got.y(), want.y(), tol);
}

template <class F>
std::string error_of(F f) {
  return fuzzynav_test::error_of<uav::Error>(f);
}

TEST(ObstacleGeometry, Circle) {
  ObstacleSpec spec;
  spec.shape = uav::CircleShape{5.0};
  spec.position = {10, 0};
  const Obstacle ob(spec);
  EXPECT_TRUE(ob.is_circle());
  EXPECT_DOUBLE_EQ(ob.bounding_radius(), 5.0);
  EXPECT_NEAR(ob.signed_distance({0, 0}), 5.0, k_tol);
  expect_near(ob.nearest_boundary_point({0, 0}), {5, 0});
  EXPECT_NEAR(ob.signed_distance({12, 0}), -3.0, k_tol);
  expect_near(ob.nearest_boundary_point({12, 0}), {15, 0});
  // (13, 4) is 5 from the centre along (3, 4)/5: on the boundary.
  EXPECT_NEAR(ob.signed_distance({13, 4}), 0.0, k_tol);
  // (16, 8): 10 from the centre along (0.6, 0.8) -> nearest (13, 4), 5 away.
  EXPECT_NEAR(ob.signed_distance({16, 8}), 5.0, k_tol);
  expect_near(ob.nearest_boundary_point({16, 8}), {13, 4});
  EXPECT_TRUE(ob.contains({12, 1}));
  EXPECT_FALSE(ob.contains({16, 0}));
}

TEST(ObstacleGeometry, SquareEitherWinding) {
  const std::vector<Vec2> ccw{{-2, -2}, {2, -2}, {2, 2}, {-2, 2}};
  const std::vector<Vec2> cw(ccw.rbegin(), ccw.rend());
  for (const auto& v : {ccw, cw}) {
    const Obstacle ob = polygon(v, {10, 10});
    EXPECT_FALSE(ob.is_circle());
    EXPECT_NEAR(ob.bounding_radius(), std::sqrt(8.0), k_tol);
    EXPECT_NEAR(ob.signed_distance({10, 20}), 8.0, k_tol);
    expect_near(ob.nearest_boundary_point({10, 20}), {10, 12});
    // Beyond the corner (12, 12): distance sqrt(3^2 + 3^2).
    EXPECT_NEAR(ob.signed_distance({15, 15}), std::sqrt(18.0), k_tol);
    expect_near(ob.nearest_boundary_point({15, 15}), {12, 12});
    EXPECT_NEAR(ob.signed_distance({11, 10}), -1.0, k_tol);
    expect_near(ob.nearest_boundary_point({11, 10}), {12, 10});
    EXPECT_TRUE(ob.contains({9, 11}));
    EXPECT_FALSE(ob.contains({13, 10}));
  }
}

TEST(ObstacleGeometry, ConcaveUNotch) {
  const Obstacle ob = polygon(u_shape());
  // In the notch: outside, nearest the left wall x = 2.
  EXPECT_FALSE(ob.contains({2.5, 5}));
  EXPECT_NEAR(ob.signed_distance({2.5, 5}), 0.5, k_tol);
  expect_near(ob.nearest_boundary_point({2.5, 5}), {2, 5});
  // Notch floor y = 2 nearer than its walls.
  EXPECT_NEAR(ob.signed_distance({3, 2.4}), 0.4, k_tol);
  expect_near(ob.nearest_boundary_point({3, 2.4}), {3, 2});
  // Above the notch: nearest the corner (2, 6).
  EXPECT_NEAR(ob.signed_distance({2.5, 7}), std::sqrt(0.25 + 1.0), k_tol);
  expect_near(ob.nearest_boundary_point({2.5, 7}), {2, 6});
  // Inside the base and the left arm.
  EXPECT_NEAR(ob.signed_distance({3, 0.5}), -0.5, k_tol);
  expect_near(ob.nearest_boundary_point({3, 0.5}), {3, 0});
  EXPECT_NEAR(ob.signed_distance({0.5, 4}), -0.5, k_tol);
  expect_near(ob.nearest_boundary_point({0.5, 4}), {0, 4});
}

TEST(ObstacleGeometry, ConcaveContainment) {
  const Obstacle u = polygon(u_shape());
  for (const Vec2& p : {Vec2(1, 5), Vec2(5, 5), Vec2(3, 1), Vec2(0.1, 0.1), Vec2(5.9, 5.9)}) {
    EXPECT_TRUE(u.contains(p)) << p.transpose();
    EXPECT_LT(u.signed_distance(p), 0.0);
  }
  for (const Vec2& p :
       {Vec2(3, 3), Vec2(3, 5.9), Vec2(3, 4), Vec2(-1, 4), Vec2(7, 4), Vec2(3, -1), Vec2(3, 7)}) {
    EXPECT_FALSE(u.contains(p)) << p.transpose();
    EXPECT_GT(u.signed_distance(p), 0.0);
  }
  // L: the notch is x > 1, y > 1.
  const Obstacle l = polygon({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}});
  EXPECT_TRUE(l.contains({0.5, 3}));
  EXPECT_TRUE(l.contains({3, 0.5}));
  EXPECT_FALSE(l.contains({3, 3}));
  EXPECT_NEAR(l.signed_distance({3, 2}), 1.0, k_tol);
  expect_near(l.nearest_boundary_point({3, 2}), {3, 1});
}

TEST(ObstacleGeometry, RotatedPolygon) {
  // 4 x 2 rectangle, long along its own x; heading pi/2 puts the long side
  // north-south: x in [4, 6], y in [3, 7] about (5, 5).
  const Obstacle ob = polygon({{-2, -1}, {2, -1}, {2, 1}, {-2, 1}}, {5, 5}, k_pi / 2);
  EXPECT_NEAR(ob.signed_distance({5, 10}), 3.0, k_tol);
  expect_near(ob.nearest_boundary_point({5, 10}), {5, 7});
  EXPECT_NEAR(ob.signed_distance({8, 5}), 2.0, k_tol);
  expect_near(ob.nearest_boundary_point({8, 5}), {6, 5});
  EXPECT_TRUE(ob.contains({5, 6.5}));
  EXPECT_FALSE(ob.contains({6.5, 5}));
  // A unit square turned 45 degrees: a diamond with a vertex at +sqrt(2) on x.
  const Obstacle d = polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, {1, 2}, k_pi / 4);
  EXPECT_NEAR(d.signed_distance({4, 2}), 3.0 - std::sqrt(2.0), k_tol);
  expect_near(d.nearest_boundary_point({4, 2}), {1 + std::sqrt(2.0), 2});
}

TEST(ObstacleValidation, RejectsBadPolygonsWithTheirPlace) {
  auto bad = [](std::vector<Vec2> v) {
    return error_of([&] {
      ObstacleSpec spec;
      spec.shape = PolygonShape{std::move(v)};
      Obstacle ob(spec, "/obstacles/4");
    });
  };
  const std::string two = bad({{0, 0}, {1, 0}});
  EXPECT_NE(two.find("/obstacles/4/shape/vertices"), std::string::npos) << two;
  EXPECT_NE(two.find("at least 3 vertices, got 2"), std::string::npos) << two;
  const std::string bowtie = bad({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_NE(bowtie.find("self-intersecting"), std::string::npos) << bowtie;
  const std::string fold = bad({{0, 0}, {2, 0}, {1, 0}, {1, 1}});
  EXPECT_NE(fold.find("self-intersecting"), std::string::npos) << fold;
  // A vertex touching a non-adjacent edge.
  const std::string touch = bad({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}});
  EXPECT_NE(touch.find("self-intersecting"), std::string::npos) << touch;
  const std::string flat = bad({{0, 0}, {1, 0}, {2, 0}});
  EXPECT_NE(flat.find("degenerate"), std::string::npos) << flat;
  const std::string repeat = bad({{0, 0}, {1, 0}, {1, 0}, {0, 1}});
  EXPECT_NE(repeat.find("zero-length edge"), std::string::npos) << repeat;
  const std::string nan = bad({{0, 0}, {1, 0}, {std::nan(""), 1}});
  EXPECT_NE(nan.find("not finite"), std::string::npos) << nan;
}

TEST(ObstacleValidation, RejectsBadShapesAndMotions) {
  ObstacleSpec spec;
  spec.shape = uav::CircleShape{-1.0};
  const std::string radius = error_of([&] { Obstacle ob(spec); });
  EXPECT_NE(radius.find("obstacle/shape/radius"), std::string::npos) << radius;
  EXPECT_NE(radius.find("got -1"), std::string::npos) << radius;

  spec.shape = uav::CircleShape{1.0};
  spec.motion = uav::WaypointMotion{{}, 1.0, false};
  EXPECT_NE(error_of([&] { Obstacle ob(spec); }).find("/motion/waypoints"), std::string::npos);
  spec.motion = uav::WaypointMotion{{{1, 1}}, 0.0, false};
  EXPECT_NE(error_of([&] { Obstacle ob(spec); }).find("/motion/speed"), std::string::npos);
  spec.motion = uav::PurePursuitMotion{10.0, 0.0};
  EXPECT_NE(error_of([&] { Obstacle ob(spec); }).find("/motion/max_turn_rate"), std::string::npos);
  spec.motion = uav::ProportionalNavigationMotion{10.0, 1.0, -3.0};
  EXPECT_NE(error_of([&] { Obstacle ob(spec); }).find("/motion/navigation_constant"),
            std::string::npos);
  spec.motion = uav::ConstantVelocityMotion{{std::nan(""), 0}};
  EXPECT_NE(error_of([&] { Obstacle ob(spec); }).find("/motion/velocity"), std::string::npos);
}

TEST(ObstacleMotion, StaticAndConstantVelocity) {
  ObstacleSpec spec;
  spec.position = {1, 2};
  Obstacle still(spec);
  still.update(5.0, {0, 0}, {0, 0});
  expect_near(still.position(), {1, 2}, 0.0);
  spec.motion = uav::ConstantVelocityMotion{{3, -4}};
  Obstacle ob(spec);
  for (int i = 0; i < 10; ++i) ob.update(0.5, {0, 0}, {0, 0});
  expect_near(ob.position(), {1 + 3 * 5.0, 2 - 4 * 5.0});
  expect_near(ob.velocity(), {3, -4}, 0.0);
  ob.update(-1.0, {0, 0}, {0, 0});  // ignored
  expect_near(ob.position(), {16, -18});
  ob.reset();
  expect_near(ob.position(), {1, 2}, 0.0);
}

TEST(ObstacleMotion, WaypointsStopAtTheEnd) {
  ObstacleSpec spec;
  spec.motion = uav::WaypointMotion{{{10, 0}, {10, 10}}, 2.0, false};
  Obstacle ob(spec);
  // 2 ft/s: 6 ft after 3 s, 14 ft (10 + 4 round the corner) after 7 s.
  for (int i = 0; i < 30; ++i) ob.update(0.1, {0, 0}, {0, 0});
  expect_near(ob.position(), {6, 0}, 1e-9);
  expect_near(ob.velocity(), {2, 0}, 1e-12);
  for (int i = 0; i < 40; ++i) ob.update(0.1, {0, 0}, {0, 0});
  expect_near(ob.position(), {10, 4}, 1e-9);
  expect_near(ob.velocity(), {0, 2}, 1e-12);
  for (int i = 0; i < 100; ++i) ob.update(0.1, {0, 0}, {0, 0});  // 20 ft path done
  expect_near(ob.position(), {10, 10}, 0.0);
  expect_near(ob.velocity(), {0, 0}, 0.0);
}

TEST(ObstacleMotion, WaypointsLoop) {
  ObstacleSpec spec;
  spec.motion = uav::WaypointMotion{{{10, 0}, {10, 10}, {0, 10}}, 2.0, true};
  // Loop (10,0) -> (10,10) -> (0,10) -> (10,0): 10 + 10 + 10 sqrt(2).
  const double cycle = 20.0 + 10.0 * std::sqrt(2.0);
  Obstacle ob(spec);
  // 10 to the first waypoint, 20 more to (0, 10), then half the diagonal.
  const double t = (30.0 + 5.0 * std::sqrt(2.0)) / 2.0;
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) ob.update(t / steps, {0, 0}, {0, 0});
  expect_near(ob.position(), {5, 5}, 1e-9);
  expect_near(ob.velocity(), std::sqrt(2.0) * Vec2(1, -1), 1e-9);
  // One long step over two whole cycles: 10 to (10, 0), 2 cycles, 5 up.
  Obstacle jump(spec);
  jump.update((10.0 + 2.0 * cycle + 5.0) / 2.0, {0, 0}, {0, 0});
  expect_near(jump.position(), {10, 5}, 1e-9);
}

TEST(ObstacleMotion, PurePursuitFirstStepByHand) {
  ObstacleSpec spec;
  spec.heading = k_pi / 2;  // north; the UAV is due east
  spec.motion = uav::PurePursuitMotion{10.0, 0.5};
  Obstacle ob(spec);
  ob.update(0.05, {100, 0}, {0, 0});
  // Heading error -pi/2 saturates at -0.5 rad/s: a right turn of radius
  // 10 / 0.5 = 20 ft through 0.025 rad about the centre (20, 0).
  EXPECT_NEAR(ob.heading(), k_pi / 2 - 0.025, 1e-12);
  expect_near(ob.position(), {20 * (1 - std::cos(0.025)), 20 * std::sin(0.025)}, 1e-12);
  expect_near(ob.velocity(), 10.0 * Vec2(std::sin(0.025), std::cos(0.025)), 1e-12);
}

TEST(ObstacleMotion, PurePursuitClosesOnAStaticTargetWithinItsTurnRate) {
  ObstacleSpec spec;
  spec.heading = k_pi / 2;
  spec.motion = uav::PurePursuitMotion{10.0, 0.5};
  Obstacle ob(spec);
  const Vec2 target(100, 0);
  const double dt = 0.05;
  double range = (target - ob.position()).norm();
  double min_range = range;
  for (int i = 0; i < 400 && range > 1.0; ++i) {
    const double before = ob.heading();
    ob.update(dt, target, {0, 0});
    EXPECT_LE(std::abs(uav::wrap_angle(ob.heading() - before)), 0.5 * dt + 1e-12);
    const double now = (target - ob.position()).norm();
    EXPECT_LE(now, range + 1e-9);  // never opens while closing in
    range = now;
    min_range = std::min(min_range, now);
  }
  EXPECT_LT(min_range, 1.0);
  // Polygons rotate with a pursuer's heading: its nose points at the target.
  ObstacleSpec arrow = spec;
  arrow.shape = PolygonShape{{{2, 0}, {-1, 1}, {-1, -1}}};
  Obstacle a(arrow);
  for (int i = 0; i < 100; ++i) a.update(dt, target, {0, 0});
  const Vec2 nose = a.world_vertices()[0] - a.position();
  EXPECT_NEAR(std::atan2(nose.y(), nose.x()), a.heading(), 1e-12);
}

TEST(ObstacleMotion, ProportionalNavigationFirstStepByHand) {
  ObstacleSpec spec;
  spec.heading = k_pi / 2;
  spec.motion = uav::ProportionalNavigationMotion{40.0, 1.0, 3.0};
  Obstacle ob(spec);
  // r = (0, 500), v_rel = (20, 0) - (0, 40): LOS rate (r x v_rel)/|r|^2 =
  // (0 * -40 - 500 * 20) / 500^2 = -0.04 rad/s; command 3 * -0.04 = -0.12.
  ob.update(0.1, {0, 500}, {20, 0});
  EXPECT_NEAR(ob.heading(), k_pi / 2 - 0.012, 1e-12);
  // The UAV far off the nose: full-rate turn toward it (left here).
  ObstacleSpec behind = spec;
  behind.heading = 0.0;
  Obstacle b(behind);
  b.update(0.1, {-100, 1}, {0, 0});
  EXPECT_NEAR(b.heading(), 0.1, 1e-12);
}

double intercept_time(uav::MotionSpec motion) {
  ObstacleSpec spec;
  spec.heading = k_pi / 2;
  spec.motion = motion;
  Obstacle ob(spec);
  Vec2 uav_pos(0, 500);
  const Vec2 uav_vel(20, 0);
  const double dt = 0.02;
  double range = 500.0;
  for (int i = 1; i <= 3000; ++i) {
    const double before = ob.heading();
    ob.update(dt, uav_pos, uav_vel);
    EXPECT_LE(std::abs(uav::wrap_angle(ob.heading() - before)), 1.0 * dt + 1e-12);
    uav_pos += uav_vel * dt;
    range = (uav_pos - ob.position()).norm();
    if (range < 2.0) return i * dt;
  }
  return 1e9;
}

TEST(ObstacleMotion, ProportionalNavigationInterceptsBeforePurePursuit) {
  // Pursuer 40 ft/s against a crossing UAV at 20 ft/s. PN leads the target;
  // pure pursuit chases its tail. Straight-line collision course: the
  // intercept time t solves |(20 t, 500)| = 40 t, t = 500 / sqrt(1200).
  const double pn = intercept_time(uav::ProportionalNavigationMotion{40.0, 1.0, 3.0});
  const double pp = intercept_time(uav::PurePursuitMotion{40.0, 1.0});
  const double ideal = 500.0 / std::sqrt(1200.0);
  EXPECT_LT(pn, 1e9);
  EXPECT_LT(pp, 1e9);
  EXPECT_LT(pn, pp);
  EXPECT_GT(pn, ideal - 0.1);
  EXPECT_LT(pn, ideal + 1.0);
}

}  // namespace
