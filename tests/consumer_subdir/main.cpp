// Built by a parent project that add_subdirectory()s fuzzynav: evaluates rules/tipper.json at
// one point and compares both outputs with a hand calculation, then flies the Figure 9(a)
// scenario through fuzzynav::uav. Prints "consumer_subdir: OK" on success.
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include <fuzzy/fuzzy.hpp>
#include <uav/scenario.hpp>
#include <uav/simulation.hpp>

namespace {

int failures = 0;

void expect_near(const char* what, double actual, double expected, double tolerance) {
  if (!(std::fabs(actual - expected) <= tolerance)) {
    std::fprintf(stderr, "FAIL %s: got %.17g, expected %.17g\n", what, actual, expected);
    ++failures;
  }
}

// The tipper at service = 2.5, food = 8: poor = 1, good = excellent = 0, rancid = 0,
// delicious = (8 - 7) / 2 = 0.5; the fourth rule needs "not poor" = 0 and does not fire.
//  tip (Mamdani, min/max, centroid): cheap = triangle(0, 5, 10) at full height (area 5,
//    centroid 5) and generous = triangle(20, 25, 30) clipped at 0.5 (a trapezoid of area
//    0.5 * (10 + 5) / 2 = 3.75, centroid 25), apart: (5 * 5 + 3.75 * 25) / 8.75 = 95 / 7.
//  tip_tsk (product/algebraic sum, weighted average of 5, 15, 25): cheap with 1 + 0 - 0 = 1,
//    generous with 0 + 0.5 - 0 = 0.5: (1 * 5 + 0.5 * 25) / 1.5 = 35 / 3.
void check_tipper() {
  const fuzzy::Engine engine(fuzzy::load_json(CONSUMER_TIPPER));
  const std::vector<double> out = engine.evaluate(std::vector<double>{2.5, 8.0});
  if (out.size() != 2) {
    std::fprintf(stderr, "FAIL tipper: %zu outputs, expected 2\n", out.size());
    ++failures;
    return;
  }
  expect_near("tip", out[0], 95.0 / 7.0, 1e-12);
  expect_near("tip_tsk", out[1], 35.0 / 3.0, 1e-12);
}

void check_uav() {
  const uav::ScenarioSpec spec = uav::load_scenario(CONSUMER_SCENARIO);
  uav::Simulation sim(spec);
  const uav::Result r = sim.run();
  if (r.metrics.collision || !r.metrics.arrival_time) {
    std::fprintf(stderr, "FAIL uav: %s collided or did not arrive\n", spec.name.c_str());
    ++failures;
  }
}

}  // namespace

int main() {
  try {
    check_tipper();
    check_uav();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FAIL: %s\n", e.what());
    return 1;
  }
  if (failures > 0) {
    std::fprintf(stderr, "%d check(s) failed\n", failures);
    return 1;
  }
  std::puts("consumer_subdir: OK");
  return 0;
}
