"""uav-sim battery end to end: the files it writes, its exit codes, and that a failing layout
written to failures/ replays to the same metrics. check_battery_cli.py UAV_SIM RULEBASE"""

import csv
import json
import os
import subprocess
import sys
import tempfile

sim, rulebase = sys.argv[1], sys.argv[2]


def run(*args):
    return subprocess.run([sim, *args], capture_output=True, text=True)


def check(cond, what):
    if not cond:
        print("FAILED:", what)
        sys.exit(1)


# Usage errors: exit 2 and a message naming the bad value.
for args, text in ((["battery", "--kind", "nope"], "unknown kind 'nope'"),
                   (["battery", "--count", "-3"], "--count needs a whole number"),
                   (["battery", "--avoider", "magic"], "unknown avoider 'magic'"),
                   (["battery", "--model", "boat"], "expected unicycle, paper or both"),
                   (["battery", "--frobnicate"], "unknown argument '--frobnicate'")):
    r = run(*args)
    check(r.returncode == 2, f"{args}: exit {r.returncode}, wanted 2")
    check(text in r.stderr, f"{args}: stderr {r.stderr!r} lacks {text!r}")
check(run("battery", "--help").returncode == 0, "--help exits 0")

# Without --rulebase, from a directory that has no rules/: the build tree's uav-sim finds the
# source tree's rulebase (a preset's build/release/uav/tools is four levels below it).
with tempfile.TemporaryDirectory() as elsewhere:
    r = subprocess.run([sim, "battery", "--count", "1", "--model", "unicycle", "--quiet"],
                       capture_output=True, text=True, cwd=elsewhere)
    check(r.returncode in (0, 3), f"battery without --rulebase from {elsewhere}: exit "
          f"{r.returncode}: {r.stderr}")

with tempfile.TemporaryDirectory() as out:
    # The potential field fails some static layouts: exit 3, failures written.
    r = run("battery", "--kind", "static", "--kind", "hostile", "--count", "6", "--avoider", "all",
            "--rulebase", rulebase, "--out", out)
    check(r.returncode in (0, 3), f"exit {r.returncode}: {r.stderr}")
    check("runs in" in r.stdout and "velocity-obstacle" in r.stdout, "summary table printed")
    with open(os.path.join(out, "battery.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 2 * 2 * 6 * 3, f"{len(rows)} rows, wanted 72")
    summary = json.load(open(os.path.join(out, "battery.json")))
    check(len(summary["groups"]) == 2 * 2 * 3, "one summary group per kind, model and avoider")
    for g in summary["groups"]:
        mine = [x for x in rows if x["kind"] == g["kind"] and x["model"] == g["model"]
                and x["avoider"] == g["avoider"]]
        check(g["runs"] == len(mine), f"group {g} counts its rows")
        check(g["collisions"] == sum(int(x["collision"]) for x in mine), f"group {g} collisions")
    failed = [x for x in rows if x["passed"] == "0"]
    check((r.returncode == 3) == bool(failed), "exit 3 exactly when a run failed")
    files = sorted(os.listdir(os.path.join(out, "failures")))
    check(len(files) == len(failed), f"{len(files)} failure files for {len(failed)} failed runs")
    if failed:
        row = failed[0]
        name = f"{row['kind']}-{row['model']}-1-{row['index']}-{row['avoider']}.json"
        check(name in files, f"{name} written")
        replay = os.path.join(out, "replay")
        subprocess.run([sim, os.path.join(out, "failures", name), "--out", replay, "--quiet"],
                       capture_output=True)
        stem = name[: -len("-" + row["avoider"] + ".json")]
        m = json.load(open(os.path.join(replay, stem, "metrics.json")))
        check(abs(m["min_clearance"] - float(row["min_clearance"])) < 1e-3,
              f"replayed min_clearance {m['min_clearance']} vs {row['min_clearance']}")
        check(m["collision"] == (row["collision"] == "1"), "replayed collision flag")
print("ok")
