// The closed loop: every shipped scenario flown to the end (collision-free, clearance kept,
// path left and rejoined, arrival), both vehicle models on the Figure 9 scenarios, tracking
// without obstacles, determinism and seeded noise, the arbitration's hysteresis, and the
// metric definitions on a hand-made log.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <fuzzy/error.hpp>
#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

namespace {

const std::filesystem::path k_scenarios =
    std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "uav" / "scenarios";
const std::vector<std::string> k_shipped = {"fig9a", "fig9b",           "fig9c",           "fig9d",
                                            "fig9e", "moving_crossing", "hostile_pursuit", "field"};

uav::ScenarioSpec shipped(const std::string& name) {
  return uav::load_scenario(k_scenarios / (name + ".json"));
}

/// The checks every avoidance run must pass; `what` names the run in failures.
void expect_successful_avoidance(const uav::ScenarioSpec& spec, const uav::Result& r,
                                 const std::string& what) {
  const uav::Metrics& m = r.metrics;
  EXPECT_FALSE(m.collision) << what;
  EXPECT_GE(m.min_clearance, spec.safety_radius) << what;
  EXPECT_TRUE(m.arrival_time.has_value()) << what;
  EXPECT_GE(m.avoidances, 1u) << what;
  EXPECT_TRUE(m.rejoined) << what;
  // The UAV did leave the path and came back to it.
  EXPECT_GT(m.cross_track_max, spec.safety_radius) << what;
  ASSERT_FALSE(r.samples.empty());
  EXPECT_LE(std::abs(r.samples.back().cross_track), spec.rejoin_tolerance) << what;
  EXPECT_EQ(r.samples.back().mode, uav::Mode::track) << what;
  // No chattering: every stretch of avoid mode lasts at least release_time.
  double since = -1.0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const bool avoiding = r.samples[k].mode == uav::Mode::avoid;
    if (avoiding && since < 0.0) since = r.samples[k].t;
    if (!avoiding && since >= 0.0) {
      EXPECT_GE(r.samples[k].t - since, spec.avoider.release_time - 1e-9)
          << what << " at t = " << r.samples[k].t;
      since = -1.0;
    }
  }
}

TEST(Scenarios, TheShippedSetIsTheDocumentedOne) {
  std::set<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(k_scenarios)) {
    if (e.path().extension() == ".json") found.insert(e.path().stem().string());
  }
  EXPECT_EQ(found, std::set<std::string>(k_shipped.begin(), k_shipped.end()));
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, AvoidsEveryObstacleAndRejoinsThePath) {
  const uav::ScenarioSpec spec = shipped(GetParam());
  uav::Simulation sim(spec);
  const uav::Result r = sim.run();
  expect_successful_avoidance(spec, r, spec.name);
  EXPECT_LT(r.metrics.path_length_ratio, 1.2) << spec.name;
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScenario, ::testing::ValuesIn(k_shipped),
                         [](const auto& p) { return p.param; });

class SingleObstacle : public ::testing::TestWithParam<std::string> {};

// The modes a run goes through, repeats dropped.
std::vector<uav::Mode> mode_sequence(const uav::Result& r) {
  std::vector<uav::Mode> seq;
  for (const uav::Sample& s : r.samples) {
    if (seq.empty() || seq.back() != s.mode) seq.push_back(s.mode);
  }
  return seq;
}

TEST_P(SingleObstacle, ControlChangesHandsOnceEachWay) {
  // track -> avoid -> rejoin -> track (or track -> avoid -> track when the hand-back finds
  // the UAV within the rejoin tolerance already): the avoider is not called back while the
  // obstacle is being passed (the rejoin guard keeps it out of the collision cone instead).
  using uav::Mode;
  const uav::Result r = uav::Simulation(shipped(GetParam())).run();
  EXPECT_EQ(r.metrics.avoidances, 1u);
  const std::vector<Mode> seq = mode_sequence(r);
  const bool via_rejoin =
      seq == std::vector<Mode>{Mode::track, Mode::avoid, Mode::rejoin, Mode::track};
  const bool straight_back = seq == std::vector<Mode>{Mode::track, Mode::avoid, Mode::track};
  EXPECT_TRUE(via_rejoin || straight_back) << r.metrics.mode_switches << " mode switches";
}

INSTANTIATE_TEST_SUITE_P(Shipped, SingleObstacle,
                         ::testing::Values("fig9a", "fig9b", "fig9c", "moving_crossing",
                                           "hostile_pursuit"),
                         [](const auto& p) { return p.param; });

TEST(Simulation, Fig9dRejoinsBetweenItsTwoObstacles) {
  const uav::Result r = uav::Simulation(shipped("fig9d")).run();
  EXPECT_EQ(r.metrics.avoidances, 2u);
  ASSERT_EQ(r.episodes.size(), 2u);
  ASSERT_TRUE(r.episodes[0].rejoined.has_value());
  EXPECT_LT(*r.episodes[0].rejoined, r.episodes[1].start);
}

TEST(Simulation, Fig9ePassesThroughTheGap) {
  // Circles of radius 45 at y = 60 and y = -120: the gap is y in (15, -75) at x = 1000; its
  // middle is y = -30. The weighted heading changes of the two balance in the gap, each cut at
  // its cone's edge (turn_limit_clearance): the UAV passes about the gap clearance (25 ft) from
  // the circle on the path's side, at least twice the 10 ft safety radius from each.
  const uav::Result r = uav::Simulation(shipped("fig9e")).run();
  const auto abeam = std::find_if(r.samples.begin(), r.samples.end(),
                                  [](const uav::Sample& s) { return s.position.x() >= 1000.0; });
  ASSERT_NE(abeam, r.samples.end());
  EXPECT_LT(abeam->position.y(), 15.0 - 20.0);
  EXPECT_GT(abeam->position.y(), -75.0 + 20.0);
}

TEST(Simulation, NoisyRangeAtTheEngageDistanceDoesNotFlicker) {
  // A 300 ft sensor sees the obstacle long before the 150 ft engage distance, and 5 ft of range
  // noise makes d cross 150 ft back and forth for a while: the hysteresis (engage below 150,
  // release only after release_time with no threat below 175) must give one clean engagement,
  // no hand-back while the obstacle is still about the engage distance away.
  uav::ScenarioSpec spec = shipped("fig9a");
  spec.sensor.range = 300.0;
  spec.sensor.range_noise_sd = 5.0;
  // Mode changes made on the way in, before the obstacle is first nearer than 140 ft (the
  // noisy band about the engage distance).
  const auto switches_far = [](const uav::Result& r) {
    std::size_t n = 0;
    for (std::size_t k = 1; k < r.samples.size() && r.samples[k].nearest >= 140.0; ++k) {
      if (r.samples[k].mode != r.samples[k - 1].mode) ++n;
    }
    return n;
  };
  const uav::Result r = uav::Simulation(spec).run();
  expect_successful_avoidance(spec, r, "fig9a, noisy 300 ft sensor");
  EXPECT_EQ(switches_far(r), 1u);
  // Without the hysteresis the noise does make it flicker there (the test can fail).
  spec.avoider.release_time = 0.0;
  spec.avoider.release_distance = spec.avoider.engage_distance;
  EXPECT_GT(switches_far(uav::Simulation(spec).run()), 1u);
}

class Fig9OtherModel : public ::testing::TestWithParam<std::string> {};

TEST_P(Fig9OtherModel, TheUnicycleAvoidsTooWhereThePaperModelFlies) {
  uav::ScenarioSpec spec = shipped(GetParam());
  ASSERT_EQ(spec.model, uav::VehicleModel::paper);
  spec.model = uav::VehicleModel::unicycle;
  uav::Simulation sim(spec);
  expect_successful_avoidance(spec, sim.run(), spec.name + " (unicycle)");
}

INSTANTIATE_TEST_SUITE_P(Fig9, Fig9OtherModel,
                         ::testing::Values("fig9a", "fig9b", "fig9c", "fig9d", "fig9e"),
                         [](const auto& p) { return p.param; });

class NoObstacles : public ::testing::TestWithParam<uav::VehicleModel> {};

TEST_P(NoObstacles, TracksTheLineAndArrivesOnTime) {
  uav::ScenarioSpec spec = shipped("fig9a");
  spec.model = GetParam();
  spec.obstacles.clear();
  const uav::Result r = uav::Simulation(spec).run();
  EXPECT_EQ(r.metrics.avoidances, 0u);
  EXPECT_EQ(r.metrics.mode_switches, 0u);
  EXPECT_LT(r.metrics.cross_track_max, 1.0);
  ASSERT_TRUE(r.metrics.arrival_time.has_value());
  // 2000 ft at 60 ft/s, arriving within arrival_radius (10 ft) of the end: 33.17 s.
  EXPECT_NEAR(*r.metrics.arrival_time, (2000.0 - 10.0) / 60.0, 0.25);
  EXPECT_NEAR(r.metrics.path_length_ratio, (2000.0 - 10.0) / 2000.0, 0.01);
  EXPECT_TRUE(std::isinf(r.metrics.min_clearance));
}

TEST_P(NoObstacles, ArcWithinAFootAfterTheTransient) {
  uav::ScenarioSpec spec = shipped("fig9a");
  spec.model = GetParam();
  spec.obstacles.clear();
  // A quarter circle of radius 600 ft.
  spec.path.kind = uav::PathKind::arc;
  spec.path.points = {uav::Vec2(0, 600)};
  spec.path.radius = 600;
  spec.path.start_angle = -std::numbers::pi / 2;
  spec.path.sweep = std::numbers::pi / 2;
  spec.start_position =
      GetParam() == uav::VehicleModel::paper ? uav::Vec2(0, 0) : uav::Vec2(0, -25);
  spec.start_heading = 0.0;
  spec.start_speed = 60.0;
  spec.duration = 20.0;
  const uav::Result r = uav::Simulation(spec).run();
  double late = 0.0;
  for (const auto& s : r.samples) {
    if (s.t >= 10.0) late = std::max(late, std::abs(s.cross_track));
  }
  EXPECT_LT(late, 1.0);
}

INSTANTIATE_TEST_SUITE_P(BothModels, NoObstacles,
                         ::testing::Values(uav::VehicleModel::paper, uav::VehicleModel::unicycle),
                         [](const auto& p) {
                           return p.param == uav::VehicleModel::paper ? "paper" : "unicycle";
                         });

bool same_trajectory(const uav::Result& a, const uav::Result& b) {
  if (a.samples.size() != b.samples.size()) return false;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    if (a.samples[k].position != b.samples[k].position ||
        a.samples[k].course != b.samples[k].course || a.samples[k].mode != b.samples[k].mode) {
      return false;
    }
  }
  return true;
}

TEST(Simulation, SameSpecSameTrajectoryBitForBit) {
  uav::Simulation sim(shipped("field"));
  const uav::Result a = sim.run();
  const uav::Result b = sim.run();
  EXPECT_TRUE(same_trajectory(a, b));
  EXPECT_TRUE(same_trajectory(a, uav::Simulation(shipped("field")).run()));
}

TEST(Simulation, NoiseIsSeeded) {
  uav::ScenarioSpec spec = shipped("fig9b");
  spec.sensor.range_noise_sd = 2.0;
  spec.sensor.bearing_noise_sd = 0.02;
  spec.seed = 11;
  const uav::Result a = uav::Simulation(spec).run();
  const uav::Result b = uav::Simulation(spec).run();
  EXPECT_TRUE(same_trajectory(a, b));
  spec.seed = 12;
  const uav::Result c = uav::Simulation(spec).run();
  EXPECT_FALSE(same_trajectory(a, c));
  // Noise of that size does not make it fail.
  expect_successful_avoidance(spec, c, "fig9b with noise");
}

TEST(Simulation, ObstacleBeyondTheEngageDistanceIsIgnored) {
  uav::ScenarioSpec spec = shipped("fig9a");
  spec.model = uav::VehicleModel::unicycle;
  // Centre 210 ft to the left of the path, radius 50: the nearest point passes at 160 ft,
  // seen by a 300 ft sensor but farther than engage_distance (150 ft).
  spec.sensor.range = 300.0;
  spec.obstacles[0].position = uav::Vec2(1000, 210);
  const uav::Result r = uav::Simulation(spec).run();
  EXPECT_EQ(r.metrics.avoidances, 0u);
  EXPECT_LT(r.metrics.cross_track_max, 1.0);
  EXPECT_NEAR(r.metrics.min_clearance, 160.0, 0.5);
}

TEST(Simulation, HostileObstacleReallyPursues) {
  const uav::ScenarioSpec spec = shipped("hostile_pursuit");
  const uav::Result r = uav::Simulation(spec).run();
  ASSERT_EQ(r.obstacle_poses.size(), 1u);
  const auto& poses = r.obstacle_poses[0];
  ASSERT_EQ(poses.size(), r.samples.size());
  // It moved, and turned (its heading changed by more than 0.3 rad).
  EXPECT_GT((poses.back().position - poses.front().position).norm(), 500.0);
  double turned = 0.0;
  for (const auto& p : poses) turned = std::max(turned, std::abs(p.heading - poses[0].heading));
  EXPECT_GT(turned, 0.3);
  // And the encounter was close: the avoider had real work.
  EXPECT_LT(r.metrics.min_clearance, 100.0);
}

TEST(Simulation, MissingRulebaseIsAnError) {
  uav::ScenarioSpec spec = shipped("fig9a");
  spec.rulebase = "/nonexistent/rules.json";
  EXPECT_THROW(uav::Simulation{spec}, fuzzy::Error);
}

TEST(Metrics, DefinitionsOnAHandMadeLog) {
  uav::ScenarioSpec spec = shipped("fig9a");  // line (0,0)-(2000,0); step 0.02
  const uav::Path path = uav::Path::from_spec(spec.path);
  auto sample = [](double t, double x, double y, uav::Mode m, double xte, double nearest) {
    uav::Sample s;
    s.t = t;
    s.position = uav::Vec2(x, y);
    s.mode = m;
    s.cross_track = xte;
    s.nearest = nearest;
    return s;
  };
  const std::vector<uav::Sample> log = {
      sample(0.00, 0, 0, uav::Mode::track, 1.0, 5.0),
      sample(0.02, 3, 4, uav::Mode::avoid, -2.0, -1.0),
      sample(0.04, 6, 8, uav::Mode::rejoin, 2.0, 3.0),
      sample(0.06, 6, 8, uav::Mode::track, 0.0, 4.0),
  };
  std::vector<uav::Episode> episodes = {{0.02, 0.04, 0.06}};
  const uav::Metrics m = uav::compute_metrics(spec, path, log, episodes);
  EXPECT_TRUE(m.collision);
  EXPECT_DOUBLE_EQ(m.min_clearance, -1.0);
  EXPECT_DOUBLE_EQ(m.cross_track_rms, std::sqrt((1.0 + 4.0 + 4.0 + 0.0) / 4.0));
  EXPECT_DOUBLE_EQ(m.cross_track_max, 2.0);
  EXPECT_DOUBLE_EQ(m.path_length_ratio, 10.0 / 2000.0);
  EXPECT_EQ(m.mode_switches, 3u);
  EXPECT_DOUBLE_EQ(m.time_avoiding, 0.02);
  ASSERT_TRUE(m.time_to_rejoin.has_value());
  EXPECT_NEAR(*m.time_to_rejoin, 0.02, 1e-15);
  EXPECT_TRUE(m.rejoined);
  EXPECT_EQ(m.avoidances, 1u);
  EXPECT_FALSE(m.arrival_time.has_value());
  EXPECT_DOUBLE_EQ(m.duration, 0.06);
  episodes[0].rejoined.reset();
  EXPECT_FALSE(uav::compute_metrics(spec, path, log, episodes).rejoined);
}

}  // namespace
