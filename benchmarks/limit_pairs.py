#!/usr/bin/env python3
"""Engine::evaluate against the hand-written functions of limit.cpp (issue #15's "limit").

One process runs N adjacent pairs per rulebase and point set (engine then hand-written,
hand-written then engine, alternating; Google Benchmark runs them in registration order,
so random interleaving must stay off). The ratio engine / hand-written is taken within each
pair, for CPU time and for wall time; the median of the pair ratios is reported with its
range, with the load average before and after.

    benchmarks/limit_pairs.py BENCH_BINARY [--pairs N] [--min-time S] [--json FILE]

Prints a Markdown table.
"""
import argparse
import collections
import json
import os
import statistics
import subprocess


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("--pairs", type=int, default=9)
    ap.add_argument("--min-time", type=float, default=0.2)
    ap.add_argument("--json", help="also write the raw Google Benchmark JSON here")
    a = ap.parse_args()
    load_before = os.getloadavg()[0]
    out = subprocess.run(
        [a.binary, f"--limit_pairs={a.pairs}", f"--benchmark_min_time={a.min_time}",
         "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    load_after = os.getloadavg()[0]
    if a.json:
        with open(a.json, "w") as f:
            f.write(out)
    pairs = collections.defaultdict(dict)
    for b in json.loads(out)["benchmarks"]:
        _, rulebase, points, pair, who = b["name"].split("/")
        pairs[(rulebase, points, pair)][who] = (b["cpu_time"], b["real_time"])
    table = collections.defaultdict(lambda: {"engine": [], "hand": [], "cpu": [], "wall": []})
    for (rulebase, points, _), p in pairs.items():
        t = table[(rulebase, points.split(":")[1])]
        t["engine"].append(p["engine"][0])
        t["hand"].append(p["hand"][0])
        t["cpu"].append(p["engine"][0] / p["hand"][0])
        t["wall"].append(p["engine"][1] / p["hand"][1])
    print(f"load average (1 min) before {load_before:.2f}, after {load_after:.2f}; "
          f"{a.pairs} pairs, min_time {a.min_time} s each\n")
    print("| rulebase | points | engine CPU ns (median) | hand-written CPU ns (median) "
          "| engine / hand, CPU (median of pairs, range) | engine / hand, wall |")
    print("|---|---:|---:|---:|---:|---:|")
    for (rulebase, points), t in table.items():
        cpu, wall = t["cpu"], t["wall"]
        print(f"| {rulebase} | {points} | {statistics.median(t['engine']):.1f} "
              f"| {statistics.median(t['hand']):.1f} "
              f"| {statistics.median(cpu):.2f}× ({min(cpu):.2f}–{max(cpu):.2f}) "
              f"| {statistics.median(wall):.2f}× ({min(wall):.2f}–{max(wall):.2f}) |")


if __name__ == "__main__":
    main()
