"""1e6 rows from Python vs the same batch in C++ (bench_batch.cpp): the ratio is printed, not
asserted (target <= 1.3); the test asserts that both sides computed the same numbers."""

import os
import subprocess
import time

import numpy as np

import fuzzynav as fz
from conftest import RULES_DIR

ROWS = int(os.environ.get("FUZZYNAV_BENCH_ROWS", "1000000"))
REPEATS = int(os.environ.get("FUZZYNAV_BENCH_REPEATS", "5"))


def rows_like_cpp(engine, n):
    i = np.arange(n, dtype=np.float64)
    cols = []
    for j, v in enumerate(engine.inputs):
        f = i * (0.6180339887498949 / (j + 1))
        cols.append(v.min + (v.max - v.min) * (f - np.trunc(f)))
    return np.column_stack(cols)


def test_python_batch_vs_cpp(capsys):
    exe = os.environ.get("FUZZYNAV_BENCH_BATCH")
    assert exe, "FUZZYNAV_BENCH_BATCH is not set (run through ctest)"
    path = RULES_DIR / "tipper.json"
    engine = fz.Engine.load(path)
    x = rows_like_cpp(engine, ROWS)
    # Alternate the two sides and keep the best of each: other processes share the cores.
    cpp_best = py_best = float("inf")
    for _ in range(REPEATS):
        run = subprocess.run([exe, str(path), str(ROWS), "2"], capture_output=True, text=True,
                             check=True)
        seconds, cpp_sum = (float(s) for s in run.stdout.split())
        cpp_best = min(cpp_best, seconds)
        t0 = time.perf_counter()
        out = engine.evaluate_batch(x)
        py_best = min(py_best, time.perf_counter() - t0)
    assert out.shape == (ROWS, len(engine.output_names))
    assert abs(float(out.sum()) - cpp_sum) <= 1e-9 * abs(cpp_sum)
    with capsys.disabled():
        print(f"\n[bench] tipper, {ROWS} rows, 1 thread, best of {REPEATS}: C++ {cpp_best:.3f} s, "
              f"Python evaluate_batch {py_best:.3f} s, ratio {py_best / cpp_best:.3f}")
