// Tracker: error dynamics of Eq. (8) corrected, convergence on lines and arcs for both
// models, the l = 0 start, saturation.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <variant>

#include <gtest/gtest.h>

#include <uav/error.hpp>
#include <uav/tracker.hpp>

namespace {

using uav::Autopilot;
using uav::Command;
using uav::PaperState;
using uav::Path;
using uav::Tracker;
using uav::TrackerParams;
using uav::UnicycleState;
using uav::Vec2;

constexpr double k_pi = std::numbers::pi;
constexpr double k_dt = 0.01;  // simulation step and command hold, s

// Default gains and limits, commands held for k_dt.
Tracker held_tracker() {
  TrackerParams params;
  params.hold_time = k_dt;
  return Tracker(Autopilot{}, params);
}

struct RunResult {
  double max_error_after = 0.0;  // max |X - X*| for t >= settle
  double final_error = 0.0;
  double initial_error = 0.0;
  bool all_finite = true;
  bool limits_respected = true;
  bool first_step_fallback = false;
};

// Closed loop: tracker at every step, command held over the RK4 step.
RunResult run(const Tracker& tracker, uav::State s, const Path& path, double t_end, double dt,
              double settle) {
  RunResult r;
  const auto& lim = tracker.params().limits;
  const int n = static_cast<int>(std::lround(t_end / dt));
  r.initial_error = (uav::position(s) - path.sample(0.0).position).norm();
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    const auto ref = path.sample(t);
    const double err = (uav::position(s) - ref.position).norm();
    if (!std::isfinite(err)) r.all_finite = false;
    if (t >= settle) r.max_error_after = std::max(r.max_error_after, err);
    r.final_error = err;
    if (i == n) break;
    const auto out = tracker.evaluate(s, ref);
    if (i == 0) r.first_step_fallback = out.fallback;
    const double now = std::visit(
        [](const auto& x) {
          if constexpr (std::is_same_v<std::decay_t<decltype(x)>, PaperState>) {
            return x.theta;
          } else {
            return x.psi;
          }
        },
        s);
    const Command& u = out.command;
    if (!(std::isfinite(u.speed) && std::isfinite(u.heading))) r.all_finite = false;
    if (u.speed < lim.speed_min || u.speed > lim.speed_max ||
        std::abs(u.heading - now) > lim.heading_step_max + 1e-12) {
      r.limits_respected = false;
    }
    s = uav::step(tracker.autopilot(), s, u, dt);
  }
  return r;
}

// Ë + kd Ė + kp E = 0: with kp = w^2, kd = 2w the solution is
// E(t) = (E0 + (Ė0 + w E0) t) e^{-w t}. The law must stay unsaturated for this to hold.
TEST(TrackerPaper, ErrorFollowsTheLinearSecondOrderDynamics) {
  const double w = 0.8;
  TrackerParams params;
  params.gains = uav::TrackerGains::critically_damped(w);
  params.hold_time = 5e-4;
  const Tracker tracker(Autopilot{}, params);
  const Path path = Path::line(Vec2(0, 100), Vec2(5000, 100), 50.0);
  // Start 2 ft south of the path start, at rest: E(0) = (0, -2), E'(0) = (-50, 0).
  PaperState s = uav::paper_state(Vec2(0, 98), 0.0);
  const Vec2 e0 = uav::position(s) - path.sample(0.0).position;
  const Vec2 e0_dot = uav::velocity(s) - path.sample(0.0).velocity;
  // Commands are held over each step: the closed form holds up to O(dt) (measured 0.015 ft
  // at dt = 5e-4, halving with dt).
  const double dt = 5e-4;
  double t = 0.0;
  for (double check : {1.0, 2.5, 5.0}) {
    while (t < check - 1e-9) {
      const auto out = tracker.evaluate(s, path.sample(t));
      ASSERT_FALSE(out.saturated) << "t = " << t;
      ASSERT_FALSE(out.fallback);
      s = uav::step(tracker.autopilot(), s, out.command, dt);
      t += dt;
    }
    const Vec2 want = (e0 + (e0_dot + w * e0) * check) * std::exp(-w * check);
    const Vec2 got = uav::position(s) - path.sample(check).position;
    EXPECT_NEAR(got.x(), want.x(), 0.025) << "t = " << check;
    EXPECT_NEAR(got.y(), want.y(), 0.025) << "t = " << check;
  }
}

TEST(TrackerPaper, LineFrom25FtOffset) {
  const Tracker tracker = held_tracker();
  const Path path = Path::line(Vec2(0, 50), Vec2(4000, 50), 50.0);
  const auto r = run(tracker, uav::paper_state(Vec2(0, 25), 50.0), path, 40.0, k_dt, 20.0);
  EXPECT_NEAR(r.initial_error, 25.0, 1e-9);
  EXPECT_TRUE(r.all_finite);
  EXPECT_TRUE(r.limits_respected);
  EXPECT_LT(r.max_error_after, 1.0);
  EXPECT_LT(r.final_error, 0.1);
}

TEST(TrackerPaper, ArcFrom25FtOffset) {
  // Clockwise arc on which the distance to the departure point grows (v = l' >= 0 feasible).
  const Tracker tracker = held_tracker();
  const Path path = Path::arc(Vec2(300, 0), 200.0, k_pi, -0.9 * k_pi, 20.0);
  const auto r =
      run(tracker, uav::paper_state(Vec2(100, -25), 20.0), path, path.duration(), k_dt, 18.0);
  EXPECT_TRUE(r.all_finite);
  EXPECT_TRUE(r.limits_respected);
  EXPECT_LT(r.max_error_after, 1.0);
}

TEST(TrackerPaper, HoldTimeCompensationRemovesTheSampledBias) {
  // Expected bias without it: about b0 (l theta') T / (2 kp) = 4 * 20 * 0.01 / 0.5 = 1.6 ft.
  const Path path = Path::arc(Vec2(300, 0), 200.0, k_pi, -0.9 * k_pi, 20.0);
  const auto start = uav::paper_state(Vec2(100, -25), 20.0);
  const auto plain = run(Tracker{}, start, path, path.duration(), k_dt, 18.0);
  const auto held = run(held_tracker(), start, path, path.duration(), k_dt, 18.0);
  EXPECT_GT(plain.max_error_after, 1.0);
  EXPECT_LT(held.max_error_after, 0.25 * plain.max_error_after);
}

TEST(TrackerPaper, StartAtTheDeparturePointIsFinite) {
  const Tracker tracker = held_tracker();
  const Path path = Path::line(Vec2(0, 0), Vec2(2000, 2000), 50.0);
  // l = 0, v = 0, heading 0 while the path leaves at 45 degrees.
  const auto r = run(tracker, PaperState{}, path, 30.0, k_dt, 20.0);
  EXPECT_TRUE(r.first_step_fallback);
  EXPECT_TRUE(r.all_finite);
  EXPECT_TRUE(r.limits_respected);
  EXPECT_LT(r.max_error_after, 1.0);
  // Eq. (8) itself at l = 0 is singular; the fallback's command points along the path.
  const auto out = tracker.evaluate(PaperState{}, path.sample(0.0));
  EXPECT_TRUE(out.fallback);
  EXPECT_NEAR(out.command.heading, k_pi / 4.0, 1e-12);
}

TEST(TrackerUnicycle, LineFrom25FtOffset) {
  const Tracker tracker = held_tracker();
  const Path path = Path::line(Vec2(0, 0), Vec2(4000, 0), 50.0);
  const auto r = run(tracker, UnicycleState{Vec2(0, 25), 0.0, 50.0, 0.0}, path, 40.0, k_dt, 20.0);
  EXPECT_TRUE(r.all_finite);
  EXPECT_TRUE(r.limits_respected);
  EXPECT_LT(r.max_error_after, 1.0);
  EXPECT_LT(r.final_error, 0.1);
}

TEST(TrackerUnicycle, ArcFrom25FtOffset) {
  const Tracker tracker = held_tracker();
  const Path path = Path::arc(Vec2(0, 0), 300.0, 0.0, 2.0 * k_pi, 40.0);
  const auto r = run(tracker, UnicycleState{Vec2(325, 0), k_pi / 2.0, 40.0, 0.0}, path,
                     path.duration(), k_dt, 20.0);
  EXPECT_TRUE(r.all_finite);
  EXPECT_TRUE(r.limits_respected);
  EXPECT_LT(r.max_error_after, 1.0);
}

TEST(TrackerUnicycle, StartFromRestFacingAway) {
  const Tracker tracker = held_tracker();
  const Path path = Path::line(Vec2(0, 0), Vec2(4000, 0), 50.0);
  const auto r = run(tracker, UnicycleState{Vec2(0, -20), k_pi, 0.0, 0.0}, path, 40.0, k_dt, 30.0);
  EXPECT_TRUE(r.all_finite);
  EXPECT_TRUE(r.limits_respected);
  EXPECT_LT(r.max_error_after, 1.0);
}

TEST(Saturate, ClampsSpeedAndHeadingStep) {
  const uav::CommandLimits lim{10.0, 80.0, k_pi / 4.0};
  auto u = uav::saturate(Command{100.0, 3.0}, 0.0, lim);
  EXPECT_DOUBLE_EQ(u.speed, 80.0);
  EXPECT_DOUBLE_EQ(u.heading, k_pi / 4.0);
  u = uav::saturate(Command{-5.0, -3.0}, 0.0, lim);
  EXPECT_DOUBLE_EQ(u.speed, 10.0);
  EXPECT_DOUBLE_EQ(u.heading, -k_pi / 4.0);
  // shortest branch: 2 pi + 0.2 from heading 0 is a 0.2 rad step; relative to an unwrapped
  // heading of 4 pi, the result stays on that branch.
  u = uav::saturate(Command{20.0, 2.0 * k_pi + 0.2}, 0.0, lim);
  EXPECT_NEAR(u.heading, 0.2, 1e-12);
  u = uav::saturate(Command{20.0, 0.1}, 4.0 * k_pi, lim);
  EXPECT_NEAR(u.heading, 4.0 * k_pi + 0.1, 1e-12);
  u = uav::saturate(Command{std::nan(""), std::nan("")}, 1.0, lim);
  EXPECT_DOUBLE_EQ(u.speed, 10.0);
  EXPECT_DOUBLE_EQ(u.heading, 1.0);
}

TEST(TrackerOutputFlags, LargeDemandSaturatesTowardTheDemand) {
  // 400 ft to the left of a northbound unicycle: the heading step saturates to the left (+).
  const Tracker tracker = held_tracker();
  const Path path = Path::line(Vec2(-400, 0), Vec2(-400, 4000), 50.0);
  const auto out = tracker.evaluate(uav::State{UnicycleState{Vec2(0, 0), k_pi / 2.0, 50.0, 0.0}},
                                    path.sample(0.0));
  EXPECT_TRUE(out.saturated);
  EXPECT_GT(out.raw.heading - k_pi / 2.0, k_pi / 2.0);
  EXPECT_DOUBLE_EQ(out.command.heading, k_pi / 2.0 + k_pi / 2.0);
}

TEST(TrackerParamsValidation, NamesTheField) {
  TrackerParams p;
  p.gains.kp = -1.0;
  try {
    const Tracker t(Autopilot{}, p);
    FAIL() << "no throw";
  } catch (const uav::Error& e) {
    EXPECT_STREQ(e.what(), "tracker/kp: must be positive and finite, got -1");
  }
  TrackerParams s;
  s.limits.speed_max = -12.345678901;  // < speed_min 0
  try {
    s.validate("/tracker");
    FAIL() << "no throw";
  } catch (const uav::Error& e) {
    EXPECT_STREQ(e.what(),
                 "/tracker/speed_max: must be finite and >= speed_min, got -12.345678901");
  }
  TrackerParams q;
  q.limits.speed_max = -1.0;
  EXPECT_THROW(Tracker(Autopilot{}, q), uav::Error);
  TrackerParams r;
  r.look_ahead = 0.0;
  EXPECT_THROW(Tracker(Autopilot{}, r), uav::Error);
}

}  // namespace
