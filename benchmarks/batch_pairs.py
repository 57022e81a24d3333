#!/usr/bin/env python3
"""The batch's 2-thread speed-up measured as adjacent pairs (issue #15).

Medians of repetitions run at different moments compare a machine whose per-core speed drifts
with itself: on a shared 2-core machine that gave "2.61x one thread". Here every repetition
runs the 1-thread and the 2-thread benchmark back to back (in alternating order), the ratio is
taken within each pair, and the median of those ratios is reported with its range.

    benchmarks/batch_pairs.py BENCH_BINARY [--pairs N] [--min-time S] NAME...

NAME is a rulebase's benchmark prefix (uav_avoidance, tipper, ...). Prints a Markdown table.
"""
import argparse
import json
import statistics
import subprocess
import sys


def wall_ns(binary, name, threads, min_time):
    out = subprocess.run(
        [binary, f"--benchmark_filter=^{name}/batch_threads:{threads}/real_time$",
         f"--benchmark_min_time={min_time}", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    if len(runs) != 1:
        sys.exit(f"batch_pairs.py: {name}, {threads} threads: expected one run, got {len(runs)}")
    return runs[0]["real_time"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("names", nargs="+")
    ap.add_argument("--pairs", type=int, default=7)
    ap.add_argument("--min-time", type=float, default=0.3)
    a = ap.parse_args()
    print("| rulebase | pairs | 2 threads vs 1 (median of pair ratios) | range |")
    print("|---|---:|---:|---|")
    for name in a.names:
        ratios = []
        for k in range(a.pairs):
            order = (1, 2) if k % 2 == 0 else (2, 1)
            t = {n: wall_ns(a.binary, name, n, a.min_time) for n in order}
            ratios.append(t[1] / t[2])
        med = statistics.median(ratios)
        flag = " (above 2: measurement error)" if med > 2.1 else ""
        print(f"| {name} | {a.pairs} | {med:.2f}×{flag} | {min(ratios):.2f}–{max(ratios):.2f} |")


if __name__ == "__main__":
    main()
