// Arrival is judged at the tracker's control point (unicycle: position + look_ahead (cos, sin)
// of the heading; paper model: the position), so a unicycle whose look-ahead exceeds the
// arrival radius still arrives; and a last avoidance still rejoining when the run ended by
// arriving does not count as "not rejoined", while any other unrejoined one does. Expected
// values by hand from the logs and the line's geometry.

#include <uav/simulation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include <uav/scenario.hpp>

namespace {

using uav::Mode;
using uav::Vec2;
using uav::VehicleModel;

// fig9a without its obstacles, on the line (0, 0) - (1000, 0) flown at 60 ft/s.
uav::ScenarioSpec open_line(VehicleModel model) {
  uav::ScenarioSpec spec = uav::load_scenario(std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "uav" /
                                              "scenarios" / "fig9a.json");
  spec.model = model;
  spec.obstacles.clear();
  spec.path.kind = uav::PathKind::line;
  spec.path.points = {Vec2(0, 0), Vec2(1000, 0)};
  spec.path.speed = 60.0;
  spec.start_position = Vec2::Zero();
  spec.start_heading = 0.0;
  spec.start_speed = 60.0;
  spec.duration = 40.0;
  spec.arrival_radius = 10.0;
  return spec;
}

// A unicycle with a 30 ft look-ahead tracks the reference with its control point 30 ft ahead
// of it and, once the reference stops at the end, drives the control point onto the end: the
// UAV itself settles 30 ft short, never within the 10 ft arrival radius. Judged at the control
// point it arrives when 60 t + 30 = 990, t = 16 s.
TEST(MetricsArrival, UnicycleWithALongLookAheadArrives) {
  uav::ScenarioSpec spec = open_line(VehicleModel::unicycle);
  spec.tracker.look_ahead = 30.0;
  const uav::Result r = uav::Simulation(spec).run();
  ASSERT_TRUE(r.metrics.arrival_time.has_value());
  EXPECT_NEAR(*r.metrics.arrival_time, 16.0, 0.3);
  // The run stopped at the arriving sample.
  ASSERT_FALSE(r.samples.empty());
  EXPECT_EQ(*r.metrics.arrival_time, r.samples.back().t);
  const uav::Sample& last = r.samples.back();
  const Vec2 control = last.position + 30.0 * Vec2(std::cos(last.course), std::sin(last.course));
  EXPECT_LE((control - Vec2(1000, 0)).norm(), 10.0);
  // The UAV itself was never within the arrival radius: judged at its position (as the paper
  // model is), the same log has no arrival.
  double closest = std::numeric_limits<double>::infinity();
  for (const uav::Sample& s : r.samples) {
    closest = std::min(closest, (s.position - Vec2(1000, 0)).norm());
  }
  EXPECT_GT(closest, 10.0);
  uav::ScenarioSpec by_position = spec;
  by_position.model = VehicleModel::paper;
  const uav::Path path = uav::Path::from_spec(spec.path);
  EXPECT_FALSE(
      uav::compute_metrics(by_position, path, r.samples, r.episodes).arrival_time.has_value());
  EXPECT_TRUE(r.metrics.rejoined);
  EXPECT_EQ(r.metrics.avoidances, 0u);
}

// The paper model's control point is the UAV: it arrives with its position within 10 ft,
// at about 990 / 60 = 16.5 s.
TEST(MetricsArrival, PaperModelArrivesByItsPosition) {
  uav::ScenarioSpec spec = open_line(VehicleModel::paper);
  spec.tracker.look_ahead = 30.0;  // ignored by the paper model
  const uav::Result r = uav::Simulation(spec).run();
  ASSERT_TRUE(r.metrics.arrival_time.has_value());
  EXPECT_NEAR(*r.metrics.arrival_time, 16.5, 0.3);
  EXPECT_LE((r.samples.back().position - Vec2(1000, 0)).norm(), 10.0);
}

// Hand-made logs on the line (0, 0) - (100, 0), arrival radius 10.
class HandLog : public ::testing::Test {
 protected:
  uav::ScenarioSpec spec = [] {
    uav::ScenarioSpec s;
    s.model = VehicleModel::paper;  // control point = position
    s.path.kind = uav::PathKind::line;
    s.path.points = {Vec2(0, 0), Vec2(100, 0)};
    s.path.speed = 25.0;
    s.arrival_radius = 10.0;
    s.tracker.look_ahead = 30.0;
    return s;
  }();
  uav::Path path = uav::Path::from_spec(spec.path);

  static uav::Sample at(double t, double x, Mode mode) {
    uav::Sample s;
    s.t = t;
    s.position = Vec2(x, 0.0);
    s.course = 0.0;
    s.mode = mode;
    s.nearest = 50.0;
    return s;
  }
  // x at t = 0..4 (0, 20, 40, 55, last_x: before the last, neither the position nor a point
  // 30 ft ahead is within 10 ft of the end); the UAV avoids over [1, 2), rejoins from 2 on.
  static std::vector<uav::Sample> log(double last_x) {
    return {at(0, 0, Mode::track), at(1, 20, Mode::avoid), at(2, 40, Mode::rejoin),
            at(3, 55, Mode::rejoin), at(4, last_x, Mode::rejoin)};
  }
};

TEST_F(HandLog, LastEpisodeCutShortByArrivalIsNotAFailure) {
  const std::vector<uav::Episode> episodes = {{1.0, 2.0, std::nullopt}};
  const uav::Metrics m = uav::compute_metrics(spec, path, log(95.0), episodes);
  ASSERT_TRUE(m.arrival_time.has_value());
  EXPECT_EQ(*m.arrival_time, 4.0);
  EXPECT_TRUE(m.rejoined);
  EXPECT_FALSE(m.time_to_rejoin.has_value());
  EXPECT_EQ(m.avoidances, 1u);
  EXPECT_TRUE(uav::passed(spec, m));
}

TEST_F(HandLog, LastEpisodeWithoutArrivalIsNotRejoined) {
  const std::vector<uav::Episode> episodes = {{1.0, 2.0, std::nullopt}};
  const uav::Metrics m = uav::compute_metrics(spec, path, log(85.0), episodes);  // 15 ft short
  EXPECT_FALSE(m.arrival_time.has_value());
  EXPECT_FALSE(m.rejoined);
  EXPECT_FALSE(uav::passed(spec, m));
}

TEST_F(HandLog, AnEarlierEpisodeNeverRejoinedIsAFailure) {
  // Two episodes, neither rejoined; the run arrives at its last sample: only the last is n/a.
  const std::vector<uav::Episode> episodes = {{1.0, 1.5, std::nullopt}, {2.0, 3.0, std::nullopt}};
  const uav::Metrics m = uav::compute_metrics(spec, path, log(95.0), episodes);
  ASSERT_TRUE(m.arrival_time.has_value());
  EXPECT_FALSE(m.rejoined);
  EXPECT_FALSE(uav::passed(spec, m));
}

TEST_F(HandLog, RejoinedEpisodesStillCountTheirTime) {
  // The first rejoined 1.5 s after its end; the last is cut short by arrival.
  const std::vector<uav::Episode> episodes = {{0.5, 1.0, 2.5}, {3.0, 3.5, std::nullopt}};
  const uav::Metrics m = uav::compute_metrics(spec, path, log(95.0), episodes);
  EXPECT_TRUE(m.rejoined);
  ASSERT_TRUE(m.time_to_rejoin.has_value());
  EXPECT_DOUBLE_EQ(*m.time_to_rejoin, 1.5);
}

// The control point decides: the unicycle's is 30 ft ahead of the position (look_ahead 30),
// so a log ending at x = 72 arrives (control point at 102, 2 ft past the end) for the unicycle
// and not for the paper model, and one ending at x = 95 heading back west (control point at
// 65) arrives only for the paper model.
TEST_F(HandLog, TheControlPointDecides) {
  uav::ScenarioSpec unicycle = spec;
  unicycle.model = VehicleModel::unicycle;
  const std::vector<uav::Episode> none;
  EXPECT_TRUE(uav::compute_metrics(unicycle, path, log(72.0), none).arrival_time.has_value());
  EXPECT_FALSE(uav::compute_metrics(spec, path, log(72.0), none).arrival_time.has_value());
  std::vector<uav::Sample> west = log(95.0);
  west.back().course = std::numbers::pi;
  EXPECT_FALSE(uav::compute_metrics(unicycle, path, west, none).arrival_time.has_value());
  EXPECT_TRUE(uav::compute_metrics(spec, path, west, none).arrival_time.has_value());
  // At the unicycle's control point the cut-short rule applies as well.
  const std::vector<uav::Episode> episodes = {{1.0, 2.0, std::nullopt}};
  EXPECT_TRUE(uav::compute_metrics(unicycle, path, log(72.0), episodes).rejoined);
  EXPECT_FALSE(uav::compute_metrics(spec, path, log(72.0), episodes).rejoined);
}

}  // namespace
