// The view in the obstacle's frame (relative_view) and the Arbiter's state machine: collision
// course threats (bearing 0 of the relative view inside the silhouette widened by
// asin(gap_clearance / d)), hold distance, release time, rejoin tolerance and the half-cone
// hysteresis while rejoining, and the paper's nearest-point rules under Aim::nearest. The
// detections are made by hand; the margins and rotations are computed here from their
// definitions (asin, atan2 of the relative velocity).

#include <uav/arbiter.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <uav/avoidance.hpp>

namespace {

using uav::Detection;
using uav::Mode;
using uav::Vec2;

constexpr double k_pi = std::numbers::pi;
constexpr double k_dt = 0.02;
const Vec2 k_east(60.0, 0.0);  // own velocity along course 0

// A detection at distance d whose nearest point is at bearing alpha and whose silhouette
// spans [right, left] (bearings from the course).
Detection seen(double d, double alpha, double right, double left, Vec2 velocity = Vec2::Zero(),
               std::size_t obstacle = 0) {
  Detection det;
  det.obstacle = obstacle;
  det.d = d;
  det.alpha = alpha;
  det.right_alpha = right;
  det.left_alpha = left;
  // The edge points at distance d (the UAV at the origin, course 0).
  det.right_point = d * Vec2(std::cos(right), std::sin(right));
  det.left_point = d * Vec2(std::cos(left), std::sin(left));
  det.velocity = velocity;
  return det;
}

// ---------------------------------------------------------------------------------------------
// relative_view

TEST(RelativeView, StaticObstacleIsTheSensorsView) {
  const Detection det = seen(80.0, 0.3, -0.2, 0.9);
  for (const Vec2& own : std::vector<Vec2>{k_east, Vec2(0.0, -40.0), Vec2(0.0, 0.0)}) {
    const uav::RelativeView v = uav::relative_view(det, own, 1.7);
    EXPECT_DOUBLE_EQ(v.alpha, 0.3);
    EXPECT_DOUBLE_EQ(v.left, 0.9);
    EXPECT_DOUBLE_EQ(v.right, -0.2);
  }
}

// Own velocity east at 60, obstacle moving north at 60: the UAV's velocity relative to it is
// (60, -60), direction -pi/4; a line of sight at course + alpha = alpha is at alpha + pi/4 from
// it. The silhouette keeps its offsets.
TEST(RelativeView, MovingObstacleTurnsEveryBearingByTheRelativeVelocity) {
  const Detection det = seen(80.0, 0.1, -0.3, 0.4, Vec2(0.0, 60.0));
  const uav::RelativeView v = uav::relative_view(det, k_east, 0.0);
  EXPECT_NEAR(v.alpha, 0.1 + k_pi / 4.0, 1e-12);
  EXPECT_NEAR(v.left, 0.4 + k_pi / 4.0, 1e-12);
  EXPECT_NEAR(v.right, -0.3 + k_pi / 4.0, 1e-12);
  // Course 1 rad (the sensor's bearings measured from it), own velocity along it at 50, the
  // obstacle at (-20, 10): w = 50 (cos 1, sin 1) - (-20, 10) = (47.015, 32.074), direction
  // 0.59859 rad: every bearing turns by 1 - 0.59859.
  const Vec2 own = 50.0 * Vec2(std::cos(1.0), std::sin(1.0));
  const Detection m = seen(60.0, -0.5, -0.9, -0.2, Vec2(-20.0, 10.0));
  const double w_dir = std::atan2(50.0 * std::sin(1.0) - 10.0, 50.0 * std::cos(1.0) + 20.0);
  ASSERT_NEAR(w_dir, 0.59859, 1e-4);
  const uav::RelativeView r = uav::relative_view(m, own, 1.0);
  EXPECT_NEAR(r.alpha, -0.5 + 1.0 - w_dir, 1e-12);
  EXPECT_NEAR(r.left, -0.2 + 1.0 - w_dir, 1e-12);
  EXPECT_NEAR(r.right, -0.9 + 1.0 - w_dir, 1e-12);
}

// Bearings wrap at alpha only: the silhouette stays unwrapped about it.
TEST(RelativeView, AlphaWrapsTheSilhouetteFollows) {
  // w = (60, 0) - (0, 60) as above: +pi/4; alpha 2.8 + pi/4 wraps to 2.8 + pi/4 - 2 pi.
  const Detection det = seen(80.0, 2.8, 2.5, 3.1, Vec2(0.0, 60.0));
  const uav::RelativeView v = uav::relative_view(det, k_east, 0.0);
  const double alpha = 2.8 + k_pi / 4.0 - 2.0 * k_pi;
  EXPECT_NEAR(v.alpha, alpha, 1e-12);
  EXPECT_NEAR(v.left, alpha + 0.3, 1e-12);
  EXPECT_NEAR(v.right, alpha - 0.3, 1e-12);
}

TEST(RelativeView, ZeroRelativeVelocityIsTheSensorsView) {
  // Flying in formation with the obstacle: no relative motion to measure from.
  const Detection det = seen(50.0, -0.7, -1.0, -0.4, k_east);
  const uav::RelativeView v = uav::relative_view(det, k_east, 0.0);
  EXPECT_DOUBLE_EQ(v.alpha, -0.7);
  EXPECT_DOUBLE_EQ(v.left, -0.4);
  EXPECT_DOUBLE_EQ(v.right, -1.0);
}

// ---------------------------------------------------------------------------------------------
// Arbiter

class ArbiterTest : public ::testing::Test {
 protected:
  uav::AvoiderParams params;  // defaults: engage 150, release 175, 0.3 s, hold 40, gap 25
  double tolerance = 5.0;

  // One sweep at step k (t = k dt).
  static Mode step(uav::Arbiter& a, int k, const std::vector<Detection>& dets,
                   double cross_track = 30.0, Vec2 own = k_east) {
    return a.update(k * k_dt, dets, Vec2::Zero(), own, 0.0, cross_track);
  }
  // An obstacle dead ahead at distance d: engages from track.
  static std::vector<Detection> ahead(double d) { return {seen(d, 0.0, -0.2, 0.2)}; }
};

// The margin asin(25 / d) decides: a silhouette whose right edge is just inside it (left of
// the nose by less than the margin) is on a collision course; just outside it is not.
TEST_F(ArbiterTest, CollisionCourseIsTheSilhouetteWidenedByTheClearance) {
  for (const double d : {40.0, 80.0, 120.0, 149.0}) {
    const double m = std::asin(25.0 / d);
    for (const double side : {1.0, -1.0}) {
      // side +1: the obstacle left of the nose, its right edge at +(m -+ eps); side -1 mirrored.
      const auto near_edge = [&](double e) {
        const double inner = side * e;
        const double outer = side * (e + 0.3);
        return std::vector<Detection>{
            seen(d, 0.5 * (inner + outer), std::min(inner, outer), std::max(inner, outer))};
      };
      uav::Arbiter in(params, tolerance), out(params, tolerance);
      EXPECT_EQ(step(in, 0, near_edge(m - 1e-6)), Mode::avoid) << d << " " << side;
      EXPECT_EQ(step(out, 0, near_edge(m + 1e-6)), Mode::track) << d << " " << side;
    }
  }
}

TEST_F(ArbiterTest, EngagesOnlyWithinEngageDistance) {
  uav::Arbiter a(params, tolerance);
  EXPECT_EQ(step(a, 0, ahead(150.5)), Mode::track);
  EXPECT_EQ(step(a, 1, ahead(149.5)), Mode::avoid);
}

// An obstacle near but well off the course (a wall beside the path) does not engage.
TEST_F(ArbiterTest, ObstacleOffTheCourseDoesNotEngage) {
  uav::Arbiter a(params, tolerance);
  // d = 60: margin asin(25/60) = 0.430; silhouette from 0.6 to 1.4 left of the nose.
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(step(a, k, {seen(60.0, 0.9, 0.6, 1.4)}, 0.0), Mode::track);
    EXPECT_EQ(step(a, k, {seen(60.0, -0.9, -1.4, -0.6)}, 0.0), Mode::track);
  }
}

// Obstacle at bearing 0.6, d = 100, silhouette [0.5, 0.7], moving south at 60 while the UAV
// flies east at 60: the relative velocity (60, 60) points at +pi/4, so the view is
// [0.5 - pi/4, 0.7 - pi/4] = [-0.285, -0.085], within the margin asin(0.25) = 0.253 of the
// nose: a collision course. Static, the same reading is not.
TEST_F(ArbiterTest, MovingObstacleIsJudgedInItsFrame) {
  uav::Arbiter moving(params, tolerance), still(params, tolerance);
  EXPECT_EQ(step(moving, 0, {seen(100.0, 0.6, 0.5, 0.7, Vec2(0.0, -60.0))}), Mode::avoid);
  EXPECT_EQ(step(still, 0, {seen(100.0, 0.6, 0.5, 0.7)}), Mode::track);
}

// Within the clearance itself (d <= gap_clearance) every bearing is a threat.
TEST_F(ArbiterTest, WithinTheClearanceEverythingIsAThreat) {
  uav::Arbiter a(params, tolerance);
  EXPECT_EQ(step(a, 0, {seen(24.0, 2.5, 2.4, 2.6)}), Mode::avoid);
}

// Once avoiding, an obstacle within hold_distance keeps control whatever its bearing; once it
// is beyond, the release comes release_time after the first clear sweep.
TEST_F(ArbiterTest, DoesNotReleaseWithinHoldDistanceEvenOffCourse) {
  params.release_time = 1.0;
  uav::Arbiter a(params, tolerance);
  ASSERT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
  // Abeam at 30 ft (< hold 40): margin asin(25/30) = 0.985, silhouette [1.4, 1.8]: no threat.
  int k = 1;
  for (; k <= 250; ++k) {
    ASSERT_EQ(step(a, k, {seen(30.0, k_pi / 2.0, 1.4, 1.8)}), Mode::avoid) << k;
  }
  // Abeam at 45 ft: nothing holds; released after exactly 1 s (50 sweeps) of it.
  const int first_clear = k;
  for (; k < first_clear + 50; ++k) {
    ASSERT_EQ(step(a, k, {seen(45.0, k_pi / 2.0, 1.3, 1.9)}), Mode::avoid) << k;
  }
  EXPECT_EQ(step(a, k, {seen(45.0, k_pi / 2.0, 1.3, 1.9)}), Mode::rejoin);
}

TEST_F(ArbiterTest, HoldDistanceZeroHoldsNothing) {
  params.hold_distance = 0.0;
  params.release_time = 1.0;
  uav::Arbiter a(params, tolerance);
  ASSERT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
  // Abeam at 30 ft, off the course (as above): released 1 s after the first such sweep.
  for (int k = 1; k <= 50; ++k) {
    ASSERT_EQ(step(a, k, {seen(30.0, k_pi / 2.0, 1.4, 1.8)}), Mode::avoid) << k;
  }
  EXPECT_EQ(step(a, 51, {seen(30.0, k_pi / 2.0, 1.4, 1.8)}), Mode::rejoin);
}

TEST_F(ArbiterTest, ReleasesOnlyAfterReleaseTimeOfClearSweeps) {
  params.release_time = 0.5;
  uav::Arbiter a(params, tolerance);
  ASSERT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
  // A threat between release (175) and engage (150) distance keeps control.
  for (int k = 1; k <= 100; ++k) ASSERT_EQ(step(a, k, ahead(160.0)), Mode::avoid) << k;
  // Clear from k = 101: 0.5 s is 25 sweeps, released at k = 126 ...
  for (int k = 101; k < 120; ++k) ASSERT_EQ(step(a, k, {}), Mode::avoid) << k;
  // ... but a threat at k = 120 (170 ft: beyond engage, within release distance) restarts the
  // clock: released 25 sweeps after the next clear one.
  ASSERT_EQ(step(a, 120, ahead(170.0)), Mode::avoid);
  for (int k = 121; k < 146; ++k) ASSERT_EQ(step(a, k, {}), Mode::avoid) << k;
  EXPECT_EQ(step(a, 146, {}), Mode::rejoin);
  EXPECT_EQ(a.mode(), Mode::rejoin);
}

TEST_F(ArbiterTest, ThreatBeyondReleaseDistanceDoesNotHold) {
  params.release_time = 0.1;  // 5 sweeps
  uav::Arbiter a(params, tolerance);
  ASSERT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
  for (int k = 1; k <= 5; ++k) ASSERT_EQ(step(a, k, ahead(176.0)), Mode::avoid) << k;
  EXPECT_EQ(step(a, 6, ahead(176.0)), Mode::rejoin);
}

TEST_F(ArbiterTest, ZeroReleaseTimeReleasesOnTheFirstClearSweep) {
  params.release_time = 0.0;
  uav::Arbiter a(params, tolerance);
  ASSERT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
  EXPECT_EQ(step(a, 1, {}), Mode::rejoin);
}

TEST_F(ArbiterTest, RejoinEndsAtTheRejoinTolerance) {
  params.release_time = 0.0;
  uav::Arbiter a(params, tolerance);
  ASSERT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
  ASSERT_EQ(step(a, 1, {}, 12.0), Mode::rejoin);
  EXPECT_EQ(step(a, 2, {}, -5.0001), Mode::rejoin);
  EXPECT_EQ(step(a, 3, {}, 5.0001), Mode::rejoin);
  EXPECT_EQ(step(a, 4, {}, -5.0), Mode::track);
  // Released already on the path: release and rejoin in the same step.
  uav::Arbiter b(params, tolerance);
  ASSERT_EQ(step(b, 0, ahead(100.0), 3.0), Mode::avoid);
  EXPECT_EQ(step(b, 1, {}, 3.0), Mode::track);
  // The tolerance is the constructor's.
  uav::Arbiter c(params, 20.0);
  ASSERT_EQ(step(c, 0, ahead(100.0)), Mode::avoid);
  EXPECT_EQ(step(c, 1, {}, 19.0), Mode::track);
}

// While rejoining the margin is asin(12.5 / d): at d = 100 that is 0.1253 against 0.2527.
TEST_F(ArbiterTest, RejoinReturnsToAvoidOnlyInsideHalfTheCone) {
  params.release_time = 0.0;
  const auto left_of_nose = [](double edge) {
    return std::vector<Detection>{seen(100.0, edge + 0.2, edge, edge + 0.4)};
  };
  const auto rejoining = [&] {
    uav::Arbiter a(params, tolerance);
    EXPECT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
    EXPECT_EQ(step(a, 1, {}), Mode::rejoin);
    return a;
  };
  // Right edge 0.2 left of the nose: inside the full cone (track would engage), outside half.
  {
    uav::Arbiter tracking(params, tolerance);
    EXPECT_EQ(step(tracking, 0, left_of_nose(0.2)), Mode::avoid);
    uav::Arbiter a = rejoining();
    for (int k = 2; k < 20; ++k) EXPECT_EQ(step(a, k, left_of_nose(0.2)), Mode::rejoin) << k;
  }
  // Just inside and just outside half the cone.
  {
    const double half = std::asin(12.5 / 100.0);
    uav::Arbiter a = rejoining();
    EXPECT_EQ(step(a, 2, left_of_nose(half + 1e-6)), Mode::rejoin);
    EXPECT_EQ(step(a, 3, left_of_nose(half - 1e-6)), Mode::avoid);
  }
  // Not beyond engage_distance either.
  {
    uav::Arbiter a = rejoining();
    EXPECT_EQ(step(a, 2, ahead(151.0)), Mode::rejoin);
    EXPECT_EQ(step(a, 3, ahead(149.0)), Mode::avoid);
  }
}

TEST_F(ArbiterTest, ResetGoesBackToTrack) {
  uav::Arbiter a(params, tolerance);
  ASSERT_EQ(step(a, 0, ahead(100.0)), Mode::avoid);
  a.reset();
  EXPECT_EQ(a.mode(), Mode::track);
  EXPECT_EQ(step(a, 1, {}), Mode::track);
}

// Aim::nearest: the paper's rules. A threat is a nearest point ahead of the beam
// (|alpha| < pi/2, whatever the silhouette); while rejoining, within pi/4 of the nose.
TEST_F(ArbiterTest, AimNearestKeepsTheNearestPointRules) {
  params.aim = uav::AvoiderParams::Aim::nearest;
  params.release_time = 0.0;
  {
    // Silhouette far off the course, nearest point ahead of the beam: engages.
    uav::Arbiter a(params, tolerance);
    EXPECT_EQ(step(a, 0, {seen(100.0, 1.5, 1.4, 1.6)}), Mode::avoid);
  }
  {
    // Nearest point abaft the beam, silhouette across the nose: does not.
    uav::Arbiter a(params, tolerance);
    EXPECT_EQ(step(a, 0, {seen(100.0, 1.6, -0.5, 1.7)}), Mode::track);
    EXPECT_EQ(step(a, 1, {seen(100.0, -1.6, -1.7, 0.5)}), Mode::track);
  }
  {
    uav::Arbiter a(params, tolerance);
    ASSERT_EQ(step(a, 0, {seen(100.0, 0.0, -0.1, 0.1)}), Mode::avoid);
    ASSERT_EQ(step(a, 1, {}), Mode::rejoin);
    EXPECT_EQ(step(a, 2, {seen(100.0, 0.9, 0.8, 1.0)}), Mode::rejoin);     // > pi/4
    EXPECT_EQ(step(a, 3, {seen(100.0, -0.9, -1.0, -0.8)}), Mode::rejoin);  // < -pi/4
    EXPECT_EQ(step(a, 4, {seen(100.0, 0.7, 0.6, 0.8)}), Mode::avoid);      // < pi/4
  }
  {
    // Release: a point ahead of the beam nearer than release_distance holds control.
    uav::Arbiter a(params, tolerance);
    ASSERT_EQ(step(a, 0, {seen(100.0, 0.0, -0.1, 0.1)}), Mode::avoid);
    EXPECT_EQ(step(a, 1, {seen(170.0, 1.4, 1.3, 1.5)}), Mode::avoid);
    EXPECT_EQ(step(a, 2, {seen(180.0, 1.4, 1.3, 1.5)}), Mode::rejoin);
  }
}

TEST(ArbiterMode, Names) {
  EXPECT_STREQ(uav::to_string(Mode::track), "track");
  EXPECT_STREQ(uav::to_string(Mode::avoid), "avoid");
  EXPECT_STREQ(uav::to_string(Mode::rejoin), "rejoin");
  EXPECT_EQ(uav::mode_names(), (std::vector<std::string>{"track", "avoid", "rejoin"}));
}

}  // namespace
