"""The Python twin of examples/uav_fig9a.cpp: Figure 9(a) flown, then the avoider alone.

Run by the tests (ctest -R example_py_uav_fig9a); exit status 1 if the run collides or breaks
its safety radius. Usage: python3 examples/uav_fig9a.py [SCENARIO.json]
"""

import math
import sys

import fuzzynav as fz


def main() -> int:
    path = sys.argv[1] if len(sys.argv) > 1 else fz.uav.scenario_path("fig9a")
    scenario = fz.uav.Scenario.load(path)  # FuzzyError with the file and JSON pointer
    result = scenario.run()                # deterministic for a seed; numpy arrays
    m = result.metrics
    arrival = m["arrival_time"] if m["arrival_time"] is not None else -1.0
    print(f"{result.name}: {len(result)} samples, collision {'yes' if m['collision'] else 'no'}, "
          f"min clearance {m['min_clearance']:.1f} ft, "
          f"max cross-track {m['cross_track_max']:.1f} ft, arrival {arrival:.1f} s")

    # The paper's controller alone: an obstacle 60 ft away, 20 degrees to the left.
    avoider = fz.uav.Avoider.load(scenario.rulebase)
    d = avoider.command(60.0, math.radians(20.0))
    print(f"avoider at d = 60 ft, alpha = 20 deg: speed {d.speed:.1f} ft/s, "
          f"heading change {math.degrees(d.heading_change):.1f} deg")
    return 0 if not m["collision"] and m["min_clearance"] >= scenario.safety_radius else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except fz.FuzzyError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)
