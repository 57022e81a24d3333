"""10^6 tipper rows through fuzzynav's Python evaluate_batch against the same batch in C++
(python_batch.cpp), one thread each, best of REPEATS alternating runs. Run by run.sh with
/usr/bin/python3; writes a JSON file that report.py reads.

    python_vs_cpp.py PYTHON_DIR CPP_EXE RULEBASE OUT_JSON [ROWS] [REPEATS]
"""

import json
import subprocess
import sys
import time


def main():
    if len(sys.argv) not in (5, 6, 7):
        sys.exit(__doc__)
    python_dir, exe, rulebase, out_path = sys.argv[1:5]
    rows = int(sys.argv[5]) if len(sys.argv) > 5 else 1_000_000
    repeats = int(sys.argv[6]) if len(sys.argv) > 6 else 7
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

    cpp_best = py_best = float("inf")
    cpp_sum = py_sum = None
    for _ in range(repeats):
        run = subprocess.run([exe, rulebase, str(rows), "2"], capture_output=True, text=True,
                             check=True)
        seconds, cpp_sum = (float(s) for s in run.stdout.split())
        cpp_best = min(cpp_best, seconds)
        t0 = time.perf_counter()
        out = engine.evaluate_batch(x, threads=1)
        py_best = min(py_best, time.perf_counter() - t0)
        py_sum = float(out.sum())
    agree = abs(py_sum - cpp_sum) <= 1e-9 * abs(cpp_sum)
    if not agree:
        sys.exit(f"python_vs_cpp.py: the two sides disagree: checksum {py_sum!r} vs {cpp_sum!r}")
    result = {"rulebase": rulebase, "rows": rows, "repeats": repeats, "cpp_s": cpp_best,
              "python_s": py_best, "ratio": py_best / cpp_best}
    with open(out_path, "w", encoding="utf-8") as f:
        json.dump(result, f)
    print(f"python_vs_cpp: {rows} rows, best of {repeats}: C++ {cpp_best:.3f} s, "
          f"Python {py_best:.3f} s, ratio {py_best / cpp_best:.3f}")


if __name__ == "__main__":
    main()
