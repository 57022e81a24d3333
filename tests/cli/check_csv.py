#!/usr/bin/env python3
"""Runs `fuzzy eval RULEBASE --csv` on random rows and checks every output against an
independent computation of tests/cli/data/linear.json (table.json encodes the same rules).

    check_csv.py FUZZY RULEBASE [--seed N] [--rows N]

linear.json: x in [0, 10], y in [0, 10] with lock_range; both have the terms
low = triangle(-10, 0, 10) and high = triangle(0, 10, 20). Outputs:
  s = weighted average of 0, 5, 10 with strengths min(lx, ly),
      max(min(hx, ly), min(lx, hy)), min(hx, hy); default 7 when no strength is > 0;
  p = (lx * x + hx * (y + 1)) / (lx + hx); NaN when no strength is > 0.
"""
import argparse
import math
import random
import subprocess
import sys


def triangle(v, a, b, c):
    if math.isnan(v):
        return math.nan
    if v < a or v > c:
        return 0.0
    if v == b:
        return 1.0
    if v < b:
        return (v - a) / (b - a)
    return (c - v) / (c - b)


def expected(x, y):
    y = min(max(y, 0.0), 10.0) if not math.isnan(y) else y
    if math.isnan(x) or math.isnan(y):
        return 7.0, math.nan
    lx, hx = triangle(x, -10, 0, 10), triangle(x, 0, 10, 20)
    ly, hy = triangle(y, -10, 0, 10), triangle(y, 0, 10, 20)
    w = [min(lx, ly), max(min(hx, ly), min(lx, hy)), min(hx, hy)]
    s = 7.0 if sum(w) <= 0 else (0 * w[0] + 5 * w[1] + 10 * w[2]) / sum(w)
    p = math.nan if lx + hx <= 0 else (lx * x + hx * (y + 1)) / (lx + hx)
    return s, p


def close(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= 1e-9 * max(1.0, abs(b))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fuzzy")
    parser.add_argument("rulebase")
    parser.add_argument("--seed", type=int, default=20240611)
    parser.add_argument("--rows", type=int, default=500)
    args = parser.parse_args()

    rng = random.Random(args.seed)
    rows = [(rng.uniform(-12, 22), rng.uniform(-5, 15)) for _ in range(args.rows)]
    # Kinks, range ends, clamping and NaN.
    rows += [(0, 0), (10, 10), (5, 5), (2.5, 7.5), (-10, 3), (20, 3), (3, -1), (3, 11),
             (math.nan, 4), (4, math.nan), (-25, 4), (1e-300, 1e300)]
    # Header in the other order than the file's inputs: y, x.
    text = "y,x\n" + "".join(f"{y!r},{x!r}\n" for x, y in rows)
    run = subprocess.run([args.fuzzy, "eval", args.rulebase, "--csv", "--threads", "2"],
                         input=text, capture_output=True, text=True, check=False)
    if run.returncode != 0:
        sys.exit(f"fuzzy failed with status {run.returncode}:\n{run.stderr}")
    lines = run.stdout.splitlines()
    if lines[0] != "x,y,s,p":
        sys.exit(f"header {lines[0]!r}, expected 'x,y,s,p'")
    if len(lines) != len(rows) + 1:
        sys.exit(f"{len(lines) - 1} rows, expected {len(rows)}")
    bad = 0
    for n, ((x, y), line) in enumerate(zip(rows, lines[1:]), start=2):
        got = [float(f) for f in line.split(",")]
        want = [x, y, *expected(x, y)]
        if not all(close(g, w) for g, w in zip(got, want)) or len(got) != 4:
            bad += 1
            if bad <= 10:
                print(f"line {n}: got {got}, expected {want}", file=sys.stderr)
    if bad:
        sys.exit(f"{bad} of {len(rows)} rows differ")
    print(f"{len(rows)} rows agree to 1e-9 ({args.rulebase})")


if __name__ == "__main__":
    main()
