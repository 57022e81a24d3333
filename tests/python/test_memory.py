"""Repeated calls do not grow the process's memory (C++ or Python side)."""

import gc
import resource
import tracemalloc

import numpy as np

import fuzzynav as fz
from conftest import RULES_DIR


def rss_bytes():
    with open("/proc/self/statm", encoding="ascii") as f:
        return int(f.read().split()[1]) * resource.getpagesize()


def exercise(engine, x, scenario):
    engine.evaluate(service=3, food=8)
    engine.evaluate_batch(x)
    engine.evaluate_batch({"service": x[:, 0], "food": x[:, 1]})
    engine.explain(service=3, food=8)
    engine.membership("service", "good", x[:, 0])
    fz.Engine.from_json(engine.to_json())
    try:
        engine.evaluate(service=1)
    except fz.FuzzyError:
        pass
    try:
        fz.Engine.from_json("{")
    except fz.FuzzyError:
        pass
    r = scenario.run()
    _ = (r.t, r.x, r.metrics, r.obstacles, r.path)


def test_repeated_calls_do_not_grow_memory():
    engine = fz.Engine.load(RULES_DIR / "tipper.json")
    x = np.random.default_rng(3).uniform(0, 10, (20_000, 2))
    scenario = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a"))
    scenario.duration = 5.0
    for _ in range(5):
        exercise(engine, x, scenario)
    gc.collect()
    tracemalloc.start()
    rss0 = rss_bytes()
    py0 = tracemalloc.get_traced_memory()[0]
    for _ in range(100):
        exercise(engine, x, scenario)
    gc.collect()
    py1 = tracemalloc.get_traced_memory()[0]
    rss1 = rss_bytes()
    tracemalloc.stop()
    # One round allocates about 1 MB of arrays; a leak of any of them would add 100 MB.
    assert py1 - py0 < 256 * 1024, f"Python heap grew by {py1 - py0} bytes"
    assert rss1 - rss0 < 16 * 1024 * 1024, f"RSS grew by {(rss1 - rss0) / 1e6:.1f} MB"
