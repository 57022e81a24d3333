"""Tests of the uav-sim CLI: outputs of a good run, located errors, a bad file among good ones,
run folders replaced whole or not at all, usage errors, --check. Run by ctest: check_uav_sim.py UAV_SIM SCENARIO_DIR."""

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
        for f in ("trajectory.csv", "metrics.json", "figure.svg", "replay.html"):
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
    for name in ("fig9a", "moving_crossing"):
        for f in ("replay.html", "trajectory.csv", "metrics.json"):
            check(f'<a href="{name}/{f}">' in page, f"index.html does not link {name}/{f}")

    # A bad file among good ones (issue #13): reported with its name, the others still run
    # and are written, exit 1 at the end; 1 wins over a failed --check.
    bad = variant(tmp, "fig9b", lambda d: d["obstacles"][0]["shape"].update(vertices=[[0, 0]]))
    out_mixed = os.path.join(tmp, "out_mixed")
    rc, stdout, stderr = run(bad, scenario("fig9a"), os.path.join(tmp, "nope.json"),
                             scenario("moving_crossing"), "--out", out_mixed)
    check(rc == 1, f"bad file among good ones: exit {rc}")
    check(f"{bad}: /obstacles/0/shape/vertices:" in stderr, f"bad file: stderr {stderr!r}")
    check("nope.json: cannot open the scenario file" in stderr, f"missing file: {stderr!r}")
    for name in ("fig9a", "moving_crossing"):
        check(os.path.isfile(os.path.join(out_mixed, name, "metrics.json")),
              f"bad file among good ones: {name} not written")
        check(any(line.startswith(name + " ") for line in stdout.splitlines()),
              f"bad file among good ones: no table row for {name}")
    index = os.path.join(out_mixed, "index.html")
    page = open(index).read() if os.path.exists(index) else ""
    check("fig9a/figure.svg" in page and "fig9b" not in page, "index.html of the good runs")
    blind_bad = variant(tmp, "fig9a", lambda d: d["sensor"].update(range=1.0))
    rc, _, _ = run(blind_bad, bad, "--out", os.path.join(tmp, "out_both"), "--check", "--quiet")
    check(rc == 1, f"a bad file and a failed --check: exit {rc}, expected 1")
    # Only bad files: nothing written.
    out2 = os.path.join(tmp, "out2")
    rc, _, stderr = run(bad, "--out", out2)
    check(rc == 1 and not os.path.exists(out2), f"only a bad file: exit {rc}, wrote {out2}")

    # A directory, 1001 obstacles, a step of 1e-300, a byte-order mark (issue #12 item 7).
    rc, _, stderr = run(tmp, "--out", out2)
    check(rc == 1 and f"{tmp}: cannot read: is a directory" in stderr, f"directory: {stderr!r}")
    many = variant(tmp, "fig9b", lambda d: d.update(
        name="many", obstacles=[{"shape": {"radius": 1}, "position": [5000, 5000 + 3 * i]}
                                for i in range(1001)]))
    rc, _, stderr = run(many, "--out", out2)
    check(rc == 1 and f"{many}: /obstacles: at most 1000 obstacles, got 1001\n" in stderr,
          f"1001 obstacles: {stderr!r}")
    vertices = [[10 * math.cos(2 * math.pi * k / 1001), 10 * math.sin(2 * math.pi * k / 1001)]
                for k in range(1001)]
    many_vertices = variant(tmp, "fig9b", lambda d: d.update(name="many_vertices") or
                            d["obstacles"][0]["shape"].update(vertices=vertices))
    rc, _, stderr = run(many_vertices, "--out", out2)
    check(rc == 1 and "/obstacles/0/shape/vertices: at most 1000 vertices, got 1001\n" in stderr,
          f"1001 vertices: {stderr!r}")
    tiny_step = variant(tmp, "fig9a", lambda d: d.update(name="tiny_step", step=1e-300))
    rc, _, stderr = run(tiny_step, "--out", out2)
    check(rc == 1 and f"{tiny_step}: /step: gives more than 1e6 steps over the duration, got "
          "1e-300" in stderr, f"step 1e-300: {stderr!r}")
    with open(scenario("fig9a"), "rb") as f:
        text = f.read()
    bom_file = os.path.join(tmp, "bom.json")
    doc = json.loads(text)
    doc["rulebase"] = os.path.abspath(os.path.join(SCENARIOS, doc["rulebase"]))
    with open(bom_file, "wb") as f:
        f.write(b"\xef\xbb\xbf" + json.dumps(doc).encode())
    rc, _, stderr = run(bom_file, "--out", os.path.join(tmp, "out_bom"), "--quiet")
    check(rc == 0, f"a scenario with a byte-order mark: exit {rc}, {stderr!r}")
    check(not os.path.exists(out2), "bad files: the output directory was created")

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

    # A run folder that cannot be replaced (issue #12 item 5): made immutable (chattr +i, when
    # the filesystem and the privileges allow it). Every old file stays, index.html included;
    # before, fig9a was rewritten while the rest stayed old.
    def snapshot():
        return {os.path.relpath(os.path.join(d, f), out): os.stat(os.path.join(d, f)).st_ino
                for d, _, files in os.walk(out) for f in files}

    run_dir = os.path.join(out, "moving_crossing")
    if subprocess.run(["chattr", "+i", run_dir], capture_output=True).returncode == 0:
        try:
            before = snapshot()
            rc, stdout, stderr = run(scenario("fig9a"), scenario("moving_crossing"), "--out",
                                     out, "--quiet")
            check(rc == 1 and "moving_crossing: cannot write" in stderr,
                  f"immutable run folder: exit {rc}, {stderr!r}")
            check(snapshot() == before, "immutable run folder: the output changed")
            check(not [f for f in os.listdir(out) if f.startswith(".")],
                  "immutable run folder: temporary folders left behind")
        finally:
            subprocess.run(["chattr", "-i", run_dir])
        # An immutable file inside: the folder is replaced as a whole, the old one cannot be
        # removed; the new output stands complete, the old is named, exit 1.
        metrics = os.path.join(run_dir, "metrics.json")
        subprocess.run(["chattr", "+i", metrics], check=True)
        try:
            rc, _, stderr = run(scenario("fig9a"), scenario("moving_crossing"), "--out", out,
                                "--quiet")
            check(rc == 1 and "previous content could not be removed" in stderr,
                  f"immutable file: exit {rc}, {stderr!r}")
            left = [f for f in os.listdir(out) if f.startswith(".moving_crossing.tmp-")]
            check(len(left) == 1, f"immutable file: left {os.listdir(out)}")
            check(os.path.isfile(os.path.join(run_dir, "metrics.json")) and
                  os.stat(os.path.join(run_dir, "metrics.json")).st_ino != before.get(
                      os.path.join("moving_crossing", "metrics.json")),
                  "immutable file: the new run folder is not in place")
        finally:
            for f in os.listdir(out):
                if f.startswith(".moving_crossing.tmp-"):
                    subprocess.run(["chattr", "-i", os.path.join(out, f, "metrics.json")])
                    shutil.rmtree(os.path.join(out, f))
            subprocess.run(["chattr", "-i", metrics])
    else:
        print("note: chattr +i not available here; the immutable-folder cases are skipped")
    # A run folder that is a file (any user): the same guarantee.
    blocked = os.path.join(tmp, "out_blocked")
    rc, _, _ = run(scenario("fig9a"), "--out", blocked, "--quiet")
    with open(os.path.join(blocked, "moving_crossing"), "w") as f:
        f.write("not a folder")
    before = {f: os.stat(os.path.join(blocked, "fig9a", f)).st_ino
              for f in os.listdir(os.path.join(blocked, "fig9a"))}
    rc, _, stderr = run(scenario("fig9a"), scenario("moving_crossing"), "--out", blocked, "--quiet")
    check(rc == 1 and "moving_crossing: cannot write" in stderr, f"file as run folder: {stderr!r}")
    check({f: os.stat(os.path.join(blocked, "fig9a", f)).st_ino
           for f in os.listdir(os.path.join(blocked, "fig9a"))} == before,
          "file as run folder: fig9a was rewritten")
    check(sorted(os.listdir(blocked)) == ["fig9a", "index.html", "moving_crossing"],
          f"file as run folder: {os.listdir(blocked)}")

    # --check fails on a collision: a sensor too short to see anything in time.
    blind = variant(tmp, "fig9a", lambda d: d["sensor"].update(range=1.0))
    rc, stdout, _ = run(blind, "--out", os.path.join(tmp, "out3"), "--check")
    check(rc == 3, f"--check on a collision: exit {rc}")
    check(" YES " in stdout and " NO" in stdout, f"--check table: {stdout!r}")

    # --caption describes the --figure before it; a figure without one is captioned by its path.
    out_cap = os.path.join(tmp, "out_cap")
    rc, _, stderr = run(scenario("fig9a"), "--out", out_cap, "--quiet", "--figure", "a.svg",
                        "--caption", "speed <v>", "--figure", "b.svg")
    check(rc == 0, f"--caption: exit {rc}, {stderr!r}")
    page = open(os.path.join(out_cap, "index.html")).read()
    check("<figcaption>speed &lt;v&gt;</figcaption>" in page and
          "<figcaption>b.svg</figcaption>" in page, "--caption: the captions in index.html")

    # Usage errors.
    for args in ([], [scenario("fig9a")], [scenario("fig9a"), "--out"],
                 [scenario("fig9a"), "--out", out, "--bogus"],
                 [scenario("fig9a"), "--out", out, "--caption", "x"],
                 [scenario("fig9a"), "--out", out, "--figure", "a.svg", "--caption", "x",
                  "--caption", "y"]):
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
