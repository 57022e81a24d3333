#!/usr/bin/python3
"""Compares `fuzzy eval RULES --csv` with the independent reference.py.

    check_cli.py --rules rules/tipper.json --cli build/.../fuzzy --workdir DIR
    check_cli.py --rules rules/tipper.json --verify-reference --workdir DIR

The first form writes a grid of input samples to DIR/<rulebase>_grid.csv,
feeds it to the CLI on stdin, runs reference.py on the same file and
compares every output, column by column (matched by name), to an absolute
tolerance (1e-9 by default, in the output's own units); NaN must match NaN.

The second form runs reference.py --verify on rows spread over the grid: every exact
centroid/bisector is checked against a brute-force 1e6-point integration
and every Tsukamoto inverse is plugged back into its term.

The grid: for each input, `--points` evenly spaced values over its range,
every finite term parameter inside the range (vertices, inflections, where
memberships change form), one value on either side outside the range, and
NaN (a rule mentioning a NaN input does not fire); then the Cartesian
product over the inputs.
"""

import argparse
import csv
import io
import itertools
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "reference.py")


def axis(variable, points):
    lo, hi = (float(v) for v in variable["range"])
    width = hi - lo
    values = {lo + width * i / (points - 1) for i in range(points)}
    for term in variable["terms"]:
        if term["shape"] in ("constant", "linear", "discrete"):
            continue
        values.update(float(p) for p in term["params"] if lo < float(p) < hi)
    values.update({lo - 0.1 * width, hi + 0.1 * width})
    return sorted(values) + [math.nan]


def write_grid(spec, points, path, samples=None):
    """Writes the grid (or `samples` rows of it, evenly spread); returns the row count."""
    names = [v["name"] for v in spec["inputs"]]
    axes = [axis(v, points) for v in spec["inputs"]]
    grid = list(itertools.product(*axes))
    if samples is not None and samples < len(grid):
        grid = [grid[(i * len(grid)) // samples] for i in range(samples)]
    with open(path, "w", newline="", encoding="utf-8") as f:
        out = csv.writer(f, lineterminator="\n")
        out.writerow(names)
        for sample in grid:
            out.writerow(["%.17g" % v for v in sample])
    return len(grid)


def parse_csv(text, what):
    rows = [r for r in csv.reader(io.StringIO(text)) if r]
    if not rows:
        raise SystemExit(f"{what}: no output")
    header = [h.strip() for h in rows[0]]
    try:
        data = [[float(v) for v in row] for row in rows[1:]]
    except ValueError as e:
        raise SystemExit(f"{what}: not a numeric CSV ({e})") from e
    return header, data


def run(command, stdin_path, what):
    with open(stdin_path, "rb") as f:
        proc = subprocess.run(command, stdin=f, capture_output=True, check=False)
    if proc.returncode != 0:
        raise SystemExit(f"{what} failed ({proc.returncode}): {' '.join(command)}\n"
                         f"{proc.stderr.decode(errors='replace')}")
    return proc.stdout.decode(), proc.stderr.decode()


def same(a, b, tolerance):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= tolerance


def compare(spec, cli_csv, ref_csv, tolerance):
    cli_header, cli_rows = parse_csv(cli_csv, "CLI")
    ref_header, ref_rows = parse_csv(ref_csv, "reference")
    if len(cli_rows) != len(ref_rows):
        return [f"CLI printed {len(cli_rows)} rows, the reference {len(ref_rows)}"], 0.0
    inputs = [v["name"] for v in spec["inputs"]]
    outputs = [v["name"] for v in spec["outputs"]]
    problems = []
    for name in inputs + outputs:
        if name not in cli_header:
            problems.append(f"CLI output has no column {name!r} (header {cli_header})")
    if problems:
        return problems, 0.0
    worst = 0.0
    for r, (c, e) in enumerate(zip(cli_rows, ref_rows)):
        for name in inputs:
            a, b = c[cli_header.index(name)], e[ref_header.index(name)]
            if not same(a, b, 0.0):
                problems.append(f"row {r + 1}: input {name} echoed as {a!r}, given {b!r}")
        for name in outputs:
            a, b = c[cli_header.index(name)], e[ref_header.index(name)]
            if not same(a, b, tolerance):
                sample = ", ".join(f"{n}={e[ref_header.index(n)]!r}" for n in inputs)
                problems.append(f"row {r + 1} ({sample}): {name} CLI {a!r} reference {b!r}"
                                f" (difference {abs(a - b):.3g})")
            elif not math.isnan(a):
                worst = max(worst, abs(a - b))
    return problems, worst


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rules", required=True, help="the JSON rulebase")
    parser.add_argument("--cli", help="the `fuzzy` executable")
    parser.add_argument("--verify-reference", action="store_true",
                        help="only run reference.py --verify (brute-force integration)")
    parser.add_argument("--workdir", default=".", help="where the grid CSV is written")
    parser.add_argument("--points", type=int,
                        help="evenly spaced values per input (default: 21, 201 for one input; "
                        "21 with --verify-reference)")
    parser.add_argument("--samples", type=int, default=40,
                        help="--verify-reference: rows of the grid checked, evenly spread "
                        "(each costs a 1e6-point integration per output)")
    parser.add_argument("--tolerance", type=float, default=1e-9)
    args = parser.parse_args()

    with open(args.rules, encoding="utf-8") as f:
        spec = json.load(f)
    os.makedirs(args.workdir, exist_ok=True)
    stem = os.path.splitext(os.path.basename(args.rules))[0]
    reference = [sys.executable, REFERENCE, args.rules]

    if args.verify_reference:
        grid = os.path.join(args.workdir, f"{stem}_verify_grid.csv")
        rows = write_grid(spec, args.points or 21, grid, args.samples)
        _, log = run(reference + [grid, "--verify"], grid, "reference.py --verify")
        print(f"{stem}: {rows} samples; {log.strip()}")
        return 0

    if not args.cli:
        parser.error("--cli is required unless --verify-reference is given")
    grid = os.path.join(args.workdir, f"{stem}_grid.csv")
    rows = write_grid(spec, args.points or {1: 201}.get(len(spec["inputs"]), 21), grid)
    cli_csv, _ = run([args.cli, "eval", args.rules, "--csv"], grid, "fuzzy eval --csv")
    ref_csv, _ = run(reference + [grid], grid, "reference.py")
    problems, worst = compare(spec, cli_csv, ref_csv, args.tolerance)
    if problems:
        print(f"{stem}: {len(problems)} mismatch(es) over {rows} samples "
              f"(tolerance {args.tolerance:g}):")
        print("\n".join(problems[:20]))
        return 1
    print(f"{stem}: {rows} samples agree, worst difference {worst:.3g} "
          f"(tolerance {args.tolerance:g})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
