"""10^6 tipper rows through fuzzynav's Python evaluate_batch against the same batch in C++
(python_batch.cpp), one thread each, as adjacent pairs: C++, Python, Python, C++, ... (the order
alternating), each side warm (the C++ process times the best of 3 calls in itself, the Python
side the best of 3 calls on one array), the ratio Python / C++ per pair; the median and the
range of the pair ratios are reported. Run by run.sh with /usr/bin/python3; writes a JSON file
that report.py reads.

The Python call runs the same C++ loop plus the conversion of the array and the allocation of
the result, so a median below 1 cannot be true: report.py then calls it a measurement error.

    python_vs_cpp.py PYTHON_DIR CPP_EXE RULEBASE OUT_JSON [ROWS] [PAIRS]
"""

import json
import os
import statistics
import subprocess
import sys
import time

INNER = 3  # calls per side and pair; each side's best is taken


def main():
    if len(sys.argv) not in (5, 6, 7):
        sys.exit(__doc__)
    python_dir, exe, rulebase, out_path = sys.argv[1:5]
    rows = int(sys.argv[5]) if len(sys.argv) > 5 else 1_000_000
    pairs = int(sys.argv[6]) if len(sys.argv) > 6 else 9
    sys.path.insert(0, python_dir)
    import numpy as np

    import fuzzynav as fz

    engine = fz.Engine.load(rulebase)
    # Row i: input j = min_j + (max_j - min_j) * frac(i * phi / (j + 1)), as python_batch.cpp.
    i = np.arange(rows, dtype=np.float64)
    cols = []
    for j, v in enumerate(engine.inputs):
        f = i * (0.6180339887498949 / (j + 1))
        cols.append(v.min + (v.max - v.min) * (f - np.trunc(f)))
    x = np.column_stack(cols)

    def cpp():
        run = subprocess.run([exe, rulebase, str(rows), str(INNER)], capture_output=True,
                             text=True, check=True)
        seconds, checksum = (float(s) for s in run.stdout.split())
        return seconds, checksum

    def python():
        best = float("inf")
        out = None
        for _ in range(INNER):
            t0 = time.perf_counter()
            out = engine.evaluate_batch(x, threads=1)
            best = min(best, time.perf_counter() - t0)
        return best, float(out.sum())

    engine.evaluate_batch(x[:1000], threads=1)  # warm the module and the engine
    ratios, cpp_times, py_times = [], [], []
    cpp_sum = py_sum = None
    load_before = os.getloadavg()[0]
    for k in range(pairs):
        if k % 2 == 0:
            (c, cpp_sum), (p, py_sum) = cpp(), python()
        else:
            (p, py_sum), (c, cpp_sum) = python(), cpp()
        cpp_times.append(c)
        py_times.append(p)
        ratios.append(p / c)
    load_after = os.getloadavg()[0]
    agree = abs(py_sum - cpp_sum) <= 1e-9 * abs(cpp_sum)
    if not agree:
        sys.exit(f"python_vs_cpp.py: the two sides disagree: checksum {py_sum!r} vs {cpp_sum!r}")
    result = {"rulebase": rulebase, "rows": rows, "pairs": pairs, "inner": INNER,
              "method": "pairs", "cpp_s": statistics.median(cpp_times),
              "python_s": statistics.median(py_times), "ratio": statistics.median(ratios),
              "ratio_min": min(ratios), "ratio_max": max(ratios),
              "load_before": load_before, "load_after": load_after}
    with open(out_path, "w", encoding="utf-8") as f:
        json.dump(result, f)
    print(f"python_vs_cpp: {rows} rows, {pairs} pairs: C++ median {result['cpp_s']:.3f} s, "
          f"Python median {result['python_s']:.3f} s, Python / C++ per pair: median "
          f"{result['ratio']:.3f} ({min(ratios):.3f}-{max(ratios):.3f}), "
          f"load {load_before:.1f} -> {load_after:.1f}")


if __name__ == "__main__":
    main()
