// Links fuzzynav::uav from an installed prefix and flies an installed scenario: its relative
// "rulebase" path must resolve inside the prefix (share/fuzzynav/uav/scenarios ->
// share/fuzzynav/rules). Prints "consumer_uav: OK" on success.

#include <cstdio>
#include <exception>

#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer_uav SCENARIO.json\n");
    return 2;
  }
  try {
    const uav::ScenarioSpec spec = uav::load_scenario(argv[1]);
    uav::Simulation sim(spec);
    const uav::Result r = sim.run();
    if (r.metrics.collision || !r.metrics.arrival_time) {
      std::fprintf(stderr, "consumer_uav: %s collided or did not arrive\n", spec.name.c_str());
      return 1;
    }
    std::printf("consumer_uav: OK (%s, %zu samples, rulebase %s)\n", spec.name.c_str(),
                r.samples.size(), spec.rulebase.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer_uav: %s\n", e.what());
    return 1;
  }
}
