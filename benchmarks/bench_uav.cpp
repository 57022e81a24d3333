// UAV benchmarks: one simulation step (the average over a whole fig9a run),
// the Figure-9 scenario set and every shipped scenario.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <uav/battery.hpp>
#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

#include "bench.hpp"

namespace bench {
namespace {

const std::filesystem::path k_scenarios =
    std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "uav" / "scenarios";

/// The scenario files whose name starts with `prefix`, sorted by name.
std::vector<std::filesystem::path> scenario_files(const std::string& prefix) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(k_scenarios)) {
    const auto& p = entry.path();
    if (p.extension() == ".json" && p.filename().string().rfind(prefix, 0) == 0) {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Loads the scenarios (rulebases read here, outside the timed loop) and
/// runs them all per iteration; counts the simulated steps.
void bm_scenarios(benchmark::State& state, std::vector<std::filesystem::path> files) {
  std::vector<std::unique_ptr<uav::Simulation>> sims;
  for (const auto& f : files) {
    sims.push_back(std::make_unique<uav::Simulation>(uav::load_scenario(f)));
  }
  double steps = 0.0;
  for (auto _ : state) {
    steps = 0.0;
    for (auto& sim : sims) {
      const uav::Result result = sim->run();
      steps += static_cast<double>(result.samples.size());
      benchmark::DoNotOptimize(result.metrics.min_clearance);
    }
  }
  state.counters["scenarios"] = static_cast<double>(sims.size());
  state.counters["steps"] = steps;
  state.SetItemsProcessed(
      static_cast<std::int64_t>(static_cast<double>(state.iterations()) * steps));
}

/// The battery: 1000 layouts (200 each of static, moving, hostile, clutter and narrow-gap,
/// unicycle model, seed 1) flown by the fuzzy avoider on `threads` threads; wall time.
void bm_battery(benchmark::State& state, unsigned threads) {
  uav::BatteryOptions o;
  o.kinds = {uav::LayoutKind::static_obstacles, uav::LayoutKind::moving, uav::LayoutKind::hostile,
             uav::LayoutKind::clutter, uav::LayoutKind::narrow_gap};
  o.count = 200;
  o.models = {uav::VehicleModel::unicycle};
  o.rulebase =
      (std::filesystem::path(FUZZYNAV_SOURCE_DIR) / "rules" / "uav_avoidance.json").string();
  o.threads = threads;
  std::size_t runs = 0;
  for (auto _ : state) {
    const uav::BatteryReport r = uav::fly_battery(o);
    runs = r.runs.size();
    benchmark::DoNotOptimize(r.runs.back().metrics.min_clearance);
  }
  state.counters["layouts"] = static_cast<double>(runs);
  state.counters["threads"] = threads;
}

}  // namespace

void register_uav_benchmarks() {
  // One iteration each (seconds per call); 1 and 2 threads adjacent in the same run.
  benchmark::RegisterBenchmark("uav/battery_1000/threads:1", bm_battery, 1u)
      ->Unit(benchmark::kSecond)
      ->UseRealTime()
      ->Iterations(1);
  benchmark::RegisterBenchmark("uav/battery_1000/threads:2", bm_battery, 2u)
      ->Unit(benchmark::kSecond)
      ->UseRealTime()
      ->Iterations(1);
  benchmark::RegisterBenchmark("uav/step_fig9a", bm_scenarios, scenario_files("fig9a"))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("uav/fig9_set", bm_scenarios, scenario_files("fig9"))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("uav/all_scenarios", bm_scenarios, scenario_files(""))
      ->Unit(benchmark::kMillisecond);
}

}  // namespace bench
