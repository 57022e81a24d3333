// Flies the paper's Figure 9(a) scenario and prints its metrics; then asks the avoider on its
// own what it would do about one reading. Exit status 1 if the run collides or breaks its
// safety radius. Usage: example_uav_fig9a [SCENARIO.json]

#include <cstdio>
#include <exception>
#include <numbers>
#include <string>

#include <uav/avoider.hpp>
#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

int main(int argc, char** argv) {
  try {
    const std::string file =
        argc > 1 ? argv[1] : std::string(FUZZYNAV_SOURCE_DIR) + "/uav/scenarios/fig9a.json";
    const uav::ScenarioSpec spec = uav::load_scenario(file);  // throws uav::Error, located
    uav::Simulation sim(spec);                                // loads spec.rulebase
    const uav::Result result = sim.run();                     // deterministic for a seed
    const uav::Metrics& m = result.metrics;
    std::printf(
        "%s: %zu samples, collision %s, min clearance %.1f ft, max cross-track %.1f ft,"
        " arrival %.1f s\n",
        spec.name.c_str(), result.samples.size(), m.collision ? "yes" : "no", m.min_clearance,
        m.cross_track_max, m.arrival_time.value_or(-1.0));

    // The paper's controller alone: an obstacle 60 ft away, 20 degrees to the left.
    const uav::Avoider avoider = uav::Avoider::load(spec.rulebase);
    const uav::AvoidanceDecision d = avoider.command(60.0, 20.0 * std::numbers::pi / 180.0);
    std::printf("avoider at d = 60 ft, alpha = 20 deg: speed %.1f ft/s, heading change %.1f deg\n",
                d.speed, d.heading_change * 180.0 / std::numbers::pi);
    return !m.collision && m.min_clearance >= spec.safety_radius ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
