"""evaluate_batch releases the GIL: two Python threads compute at the same time."""

import threading
import time

import numpy as np

import fuzzynav as fz
from conftest import RULES_DIR


def test_two_threads_overlap():
    engine = fz.Engine.load(RULES_DIR / "tipper.json")
    rng = np.random.default_rng(7)
    x = rng.uniform(0, 10, (400_000, 2))
    engine.evaluate_batch(x[:1000])
    start = time.perf_counter()
    expected = engine.evaluate_batch(x)
    single = time.perf_counter() - start
    assert single > 0.02, f"batch too small to measure ({single:.4f} s)"

    barrier = threading.Barrier(2)
    spans, results = [None, None], [None, None]

    def work(i):
        barrier.wait()
        t0 = time.perf_counter()
        results[i] = engine.evaluate_batch(x, threads=1)
        spans[i] = (t0, time.perf_counter())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = spans
    overlap = min(a1, b1) - max(a0, b0)
    shorter = min(a1 - a0, b1 - b0)
    # Holding the GIL would serialise the two calls: no overlap at all. Released, the two
    # intervals coincide nearly completely, even when other processes share the cores.
    assert overlap > 0.5 * shorter, (spans, single)
    for r in results:
        np.testing.assert_array_equal(r, expected)


def test_scenario_runs_in_parallel_threads():
    scenario = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a"))
    expected = scenario.run().x
    out = [None] * 3

    def work(i):
        out[i] = scenario.run().x

    threads = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in out:
        np.testing.assert_array_equal(r, expected)
