"""Tests of the uav-sim CLI: outputs of a good run, located errors and nothing written on bad
input, usage errors, --check. Run by ctest: check_uav_sim.py UAV_SIM SCENARIO_DIR."""

import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

EXE, SCENARIOS = sys.argv[1], sys.argv[2]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(*args):
    p = subprocess.run([EXE, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def scenario(name):
    return os.path.join(SCENARIOS, name + ".json")


def variant(tmp, name, edit):
    """A copy of a shipped scenario, edited, with its rulebase made absolute."""
    with open(scenario(name)) as f:
        doc = json.load(f)
    doc["rulebase"] = os.path.abspath(os.path.join(SCENARIOS, doc["rulebase"]))
    edit(doc)
    path = os.path.join(tmp, doc.get("name", name) + "_variant.json")
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


with tempfile.TemporaryDirectory() as tmp:
    # A good run of two scenarios.
    out = os.path.join(tmp, "out")
    rc, stdout, stderr = run(scenario("fig9a"), scenario("moving_crossing"), "--out", out,
                             "--check")
    check(rc == 0, f"good run: exit {rc}, stderr {stderr!r}")
    for name in ("fig9a", "moving_crossing"):
        check(any(line.startswith(name + " ") for line in stdout.splitlines()),
              f"table has no row for {name}")
        for f in ("trajectory.csv", "metrics.json", "figure.svg"):
            check(os.path.isfile(os.path.join(out, name, f)), f"missing {name}/{f}")
        with open(os.path.join(out, name, "trajectory.csv")) as f:
            rows = list(csv.reader(f))
        check(rows[0] == ["t", "x", "y", "heading", "speed", "mode", "cross_track", "nearest"],
              f"{name}: CSV header {rows[0]}")
        check(len(rows) > 1000, f"{name}: only {len(rows)} CSV rows")
        modes = {r[5] for r in rows[1:]}
        check(modes == {"track", "avoid", "rejoin"}, f"{name}: modes {modes}")
        times = [float(r[0]) for r in rows[1:]]
        check(all(b > a for a, b in zip(times, times[1:])), f"{name}: time not increasing")
        with open(os.path.join(out, name, "metrics.json")) as f:
            m = json.load(f)
        check(m["name"] == name and m["collision"] is False and m["clearance_ok"] is True,
              f"{name}: metrics {m}")
        check(isinstance(m["arrival_time"], float) and m["arrival_time"] > 0,
              f"{name}: arrival_time {m['arrival_time']}")
        # The CSV's smallest 'nearest' is the metrics' min_clearance.
        nearest = min(float(r[7]) for r in rows[1:])
        check(math.isclose(nearest, m["min_clearance"], rel_tol=1e-12),
              f"{name}: min nearest {nearest} vs {m['min_clearance']}")
        with open(os.path.join(out, name, "figure.svg")) as f:
            check(f.read().lstrip().startswith(("<?xml", "<svg")), f"{name}: not an SVG")
    with open(os.path.join(out, "index.html")) as f:
        page = f.read()
    check("fig9a/figure.svg" in page and "moving_crossing/figure.svg" in page,
          "index.html lacks a figure")

    # A bad file among good ones: a located message, exit 1, nothing written.
    bad = variant(tmp, "fig9b", lambda d: d["obstacles"][0]["shape"].update(vertices=[[0, 0]]))
    out2 = os.path.join(tmp, "out2")
    rc, stdout, stderr = run(scenario("fig9a"), bad, "--out", out2)
    check(rc == 1, f"bad file: exit {rc}")
    check(f"{bad}: /obstacles/0/shape/vertices:" in stderr, f"bad file: stderr {stderr!r}")
    check(not os.path.exists(out2), "bad file: the output directory was created")

    malformed = os.path.join(tmp, "malformed.json")
    with open(malformed, "w") as f:
        f.write('{\n  "name": "x",\n  "duration": ,\n}\n')
    rc, _, stderr = run(malformed, "--out", out2)
    check(rc == 1 and f"{malformed}:3:" in stderr, f"malformed: exit {rc}, {stderr!r}")
    check(not os.path.exists(out2), "malformed: the output directory was created")

    missing_rules = variant(tmp, "fig9a", lambda d: d.update(rulebase="/nonexistent/r.json"))
    rc, _, stderr = run(missing_rules, "--out", out2)
    check(rc == 1 and "/nonexistent/r.json" in stderr, f"missing rulebase: {rc} {stderr!r}")
    check(not os.path.exists(out2), "missing rulebase: the output directory was created")

    tipper = os.path.abspath(os.path.join(SCENARIOS, "..", "..", "rules", "tipper.json"))
    wrong_rules = variant(tmp, "fig9a", lambda d: d.update(rulebase=tipper))
    rc, _, stderr = run(wrong_rules, "--out", out2)
    check(rc == 1 and f"{wrong_rules}: /rulebase: avoider: the rulebase has no input variable 'd'"
          in stderr, f"rulebase without d/alpha: {rc} {stderr!r}")
    check(not os.path.exists(out2), "wrong rulebase: the output directory was created")

    rc, _, stderr = run(scenario("fig9a"), scenario("fig9a"), "--out", out2)
    check(rc == 1 and "used by another scenario" in stderr, f"duplicate name: {rc} {stderr!r}")

    # An existing output file is replaced, the directory's other content kept.
    keep = os.path.join(out, "keep.txt")
    with open(keep, "w") as f:
        f.write("x")
    rc, _, _ = run(scenario("fig9a"), "--out", out, "--quiet")
    check(rc == 0 and os.path.exists(keep), "rerun into an existing directory")
    check(not [f for f in os.listdir(os.path.join(out, "fig9a")) if f.startswith(".")],
          "temporary files left behind")

    # --check fails on a collision: a sensor too short to see anything in time.
    blind = variant(tmp, "fig9a", lambda d: d["sensor"].update(range=1.0))
    rc, stdout, _ = run(blind, "--out", os.path.join(tmp, "out3"), "--check")
    check(rc == 3, f"--check on a collision: exit {rc}")
    check(" YES " in stdout and " NO" in stdout, f"--check table: {stdout!r}")

    # Usage errors.
    for args in ([], [scenario("fig9a")], [scenario("fig9a"), "--out"],
                 [scenario("fig9a"), "--out", out, "--bogus"]):
        rc, _, stderr = run(*args)
        check(rc == 2 and "usage:" in stderr, f"usage {args}: exit {rc}")
    rc, stdout, _ = run("--help")
    check(rc == 0 and "usage: uav-sim" in stdout, "--help")
    rc, stdout, _ = run("--version")
    check(rc == 0 and stdout.startswith("uav-sim (fuzzynav) "), "--version")

for f in failures:
    print("FAIL:", f)
print(f"{'FAILED' if failures else 'passed'}: {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
