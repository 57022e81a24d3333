"""Ctrl-C during a long evaluate_batch (issue #18, defect 6): KeyboardInterrupt within one block
of rows, not at the end of the batch. A timer thread sends SIGINT to this process."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import fuzzynav as fz
from conftest import RULES_DIR

ROWS = 3_000_000
DELAY = 0.3  # s before the SIGINT


@pytest.fixture(scope="module")
def batch():
    return np.random.default_rng(5).uniform(0, 10, (ROWS, 2))


def full_batch_estimate(engine, x, threads):
    """Seconds the whole batch would take: 1/20 of it timed, times 20."""
    part = x[: len(x) // 20]
    start = time.perf_counter()
    engine.evaluate_batch(part, threads=threads)
    return 20 * (time.perf_counter() - start)


@pytest.mark.parametrize("threads", [1, 2])
def test_sigint_interrupts_a_long_batch(batch, threads):
    tipper = fz.Engine.load(RULES_DIR / "tipper.json")
    estimate = full_batch_estimate(tipper, batch, threads)
    # A faster machine gets a longer batch (the same rows repeated), so that the signal
    # always comes early in it.
    repeat = min(8, max(1, int(np.ceil(6 * DELAY / estimate))))
    if repeat > 1:
        batch = np.tile(batch, (repeat, 1))
        estimate *= repeat
    assert estimate > 4 * DELAY, f"the batch is too short to interrupt ({estimate:.2f} s)"
    timer = threading.Timer(DELAY, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            tipper.evaluate_batch(batch, threads=threads)
        elapsed = time.perf_counter() - start
    finally:
        timer.cancel()
        timer.join()
    # Raised soon after the signal: well before the batch would have ended.
    assert elapsed < DELAY + 0.5 * (estimate - DELAY), (elapsed, estimate)
    # The engine is unharmed: the next batch gives what scalar evaluation gives.
    x = batch[:50]
    out = tipper.evaluate_batch(x, threads=threads)
    for i, row in enumerate(x):
        got = tipper.evaluate(row)
        assert [got[n] for n in tipper.output_names] == list(out[i])


def test_blocks_do_not_change_the_numbers(batch):
    """A batch longer than one block (2^15 rows per thread) equals the rows one by one."""
    tipper = fz.Engine.load(RULES_DIR / "tipper.json")
    x = batch[: 3 * 2 ** 15 + 17]
    out = tipper.evaluate_batch(x)
    np.testing.assert_array_equal(tipper.evaluate_batch(x, threads=2), out)
    for i in list(range(0, len(x), 997)) + [2 ** 15 - 1, 2 ** 15, len(x) - 1]:
        got = tipper.evaluate(x[i])
        assert [got[n] for n in tipper.output_names] == list(out[i]), i
