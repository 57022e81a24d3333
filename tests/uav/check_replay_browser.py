#!/usr/bin/env python3
"""The replay page in a real browser: Debian's chromium, headless, reads the DOM after the
page's script ran (--dump-dom under a virtual-time budget).

usage: check_replay_browser.py UAV_SIM SCENARIO_DIR RULEBASE CHROMIUM

uav-sim flies moving_crossing (a circle crossing the path at 30 ft/s) and fig9a into a
temporary directory; the replay is opened at several times through its ?t= hook, which sets
the slider and fires its input event as a user's drag does, and once with ?play=1, which
clicks the play button. Checked against sources other than the page's own script:
- the UAV is drawn where trajectory.csv says it was at that time;
- the moving obstacle is drawn at its scenario's start + velocity x t;
- the shaded rule-table cells are exactly the rules whose strength, computed here from the
  rulebase's membership functions at the frame's d and alpha (minimum for "and"), is > 0, with
  that strength; moving the slider from one avoid instant to another changes them, and a
  track instant has none;
- playing for 3 s of virtual time moves the time and the UAV.
"""

import csv
import html.parser
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse
import urllib.request

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


class Dom(html.parser.HTMLParser):
    """Attributes of every element with an id, the text inside it, and every <td>."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.by_id = {}
        self.text = {}
        self.cells = []
        self.body = {}
        self._open = []  # ids of the elements we are inside

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        if tag == "td" and a.get("id", "").startswith("cell-"):
            self.cells.append(a)
        if "id" in a:
            self.by_id[a["id"]] = a
            self.text[a["id"]] = ""
            if tag not in ("input", "br", "img", "meta", "polygon", "circle", "line", "path",
                           "rect", "polyline"):
                self._open.append((tag, a["id"]))

    def handle_endtag(self, tag):
        if self._open and self._open[-1][0] == tag:
            self._open.pop()

    def handle_data(self, data):
        for _, i in self._open:
            self.text[i] += data


def dump(chromium, page, query, budget_ms=2000):
    url = urllib.parse.urljoin("file:", urllib.request.pathname2url(page)) + query
    profile = tempfile.mkdtemp(prefix="fuzzynav-chromium-")
    try:
        cmd = [chromium, "--headless", "--disable-gpu", "--no-sandbox", "--disable-quic",
               "--no-first-run", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--disable-extensions", "--mute-audio",
               f"--user-data-dir={profile}", f"--virtual-time-budget={budget_ms}",
               "--dump-dom", url]
        env = dict(os.environ)
        env.pop("DISPLAY", None)  # no display needed, none used
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if r.returncode != 0 or "</html>" not in r.stdout:
        raise SystemExit(f"chromium failed ({r.returncode}) on {url}:\n{r.stderr[-2000:]}")
    d = Dom()
    d.feed(r.stdout)
    return d


def embedded(page):
    text = open(page, encoding="utf-8").read()
    m = re.search(r'<script type="application/json" id="replay-data">(.*?)</script>', text, re.S)
    return json.loads(m.group(1))


def translate(transform):
    m = re.match(r"translate\(([-0-9.e]+),([-0-9.e]+)\) rotate\(([-0-9.e]+)\)", transform or "")
    if not m:
        raise SystemExit(f"not a placement: {transform!r}")
    return float(m.group(1)), float(m.group(2)), float(m.group(3))


def membership(term, x):
    """The rulebase's shapes that uav_avoidance.json uses, written out here."""
    p = term["params"]
    if term["shape"] == "triangle":
        a, b, c = p
        if x < a or x > c:
            return 0.0
        if x == b:
            return 1.0
        return (x - a) / (b - a) if x < b else (c - x) / (c - b)
    if term["shape"] == "trapezoid":
        a, b, c, d = p
        if x < a or x > d:
            return 0.0
        if b <= x <= c:
            return 1.0
        return (x - a) / (b - a) if x < b else (d - x) / (d - c)
    raise SystemExit(f"shape {term['shape']} not written out in this test")


def expected_strengths(rulebase, d, alpha):
    """cell id -> strength, for every table cell of the rulebase with strength > 0."""
    inputs = {v["name"]: v for v in rulebase["inputs"]}
    lo, hi = inputs["d"]["range"]
    d = min(max(d, lo), hi)  # d has lock_range
    mu = {"d": {t["name"]: membership(t, d) for t in inputs["d"]["terms"]},
          "alpha": {t["name"]: membership(t, alpha) for t in inputs["alpha"]["terms"]}}
    out = {}
    k = 0
    for block in rulebase["rule_blocks"]:
        for table in block["tables"]:
            rows = list(table["cells"].keys())
            for r, row_term in enumerate(rows):
                for c, col_term in enumerate(table["column_terms"]):
                    s = min(mu[table["rows"]][row_term], mu[table["columns"]][col_term])
                    if s > 0:
                        out[f"cell-{k}-{r}-{c}"] = s
            k += 1
    return out


def lit_cells(dom):
    return {c["id"]: float(c["data-strength"]) for c in dom.cells
            if "fired" in c.get("class", "").split()}


def main():
    uav_sim, scenarios, rulebase_path, chromium = sys.argv[1:5]
    if shutil.which(chromium) is None:
        raise SystemExit(f"{chromium}: not found (scripts/install-deps.sh installs chromium)")
    rulebase = json.load(open(rulebase_path))
    work = tempfile.mkdtemp(prefix="fuzzynav-replay-")
    try:
        r = subprocess.run([uav_sim, os.path.join(scenarios, "moving_crossing.json"),
                            os.path.join(scenarios, "fig9a.json"), "--out", work, "--quiet"],
                           capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            raise SystemExit(f"uav-sim failed: {r.stderr}")
        index = open(os.path.join(work, "index.html"), encoding="utf-8").read()
        for name in ("moving_crossing", "fig9a"):
            check(f'href="{name}/replay.html"' in index, f"index.html links {name}/replay.html")
            check(os.path.getsize(os.path.join(work, name, "replay.html")) < 1_500_000,
                  f"{name}/replay.html under 1.5 MB")

        page = os.path.join(work, "moving_crossing", "replay.html")
        data = embedded(page)
        frames = data["frames"]
        view = data["view"]
        with open(os.path.join(work, "moving_crossing", "trajectory.csv")) as f:
            rows = {round(float(row["t"]), 6): row for row in csv.DictReader(f)}
        scenario = json.load(open(os.path.join(scenarios, "moving_crossing.json")))
        mover = scenario["obstacles"][0]

        # Times: a track instant and two avoid instants whose fired rules differ.
        n = len(frames["t"])
        track = next(i for i in range(n) if frames["mode"][i] == 0 and frames["t"][i] > 1)
        avoid = [i for i in range(n) if frames["mode"][i] == 1 and frames["fired"][i]]
        check(len(avoid) > 5, f"avoid frames with fired rules: {len(avoid)}")
        first = avoid[0]
        second = next(i for i in avoid
                      if {c for c, _ in frames["fired"][i]} != {c for c, _ in frames["fired"][first]})
        seen = {}
        for i in (track, first, second):
            t = frames["t"][i]
            dom = dump(chromium, page, f"?t={t}")
            seen[i] = dom
            check(dom.body.get("data-frame") == str(i),
                  f"t={t}: frame {dom.body.get('data-frame')}, expected {i}")
            check(abs(float(dom.body.get("data-time", "nan")) - t) < 1e-6,
                  f"t={t}: the slider's time {dom.body.get('data-time')}")
            # The UAV where the trajectory says.
            x, y, rot = translate(dom.by_id["uav"]["transform"])
            row = rows[round(t, 6)]
            wx = view["xmin"] + (x - view["left"]) / view["scale"]
            wy = view["ymax"] - (y - view["top"]) / view["scale"]
            tol = 0.01 / view["scale"] + 0.01
            check(abs(wx - float(row["x"])) < tol and abs(wy - float(row["y"])) < tol,
                  f"t={t}: UAV drawn at ({wx:.3f}, {wy:.3f}), trajectory.csv says "
                  f"({row['x']}, {row['y']})")
            check(abs(-rot - math.degrees(float(row["heading"]))) < 0.02,
                  f"t={t}: UAV rotated {-rot} deg, course {math.degrees(float(row['heading']))}")
            # The mover at start + velocity x t.
            ox, oy, _ = translate(dom.by_id["obstacle-0"]["transform"])
            ex = mover["position"][0] + mover["motion"]["velocity"][0] * t
            ey = mover["position"][1] + mover["motion"]["velocity"][1] * t
            owx = view["xmin"] + (ox - view["left"]) / view["scale"]
            owy = view["ymax"] - (oy - view["top"]) / view["scale"]
            check(abs(owx - ex) < tol and abs(owy - ey) < tol,
                  f"t={t}: obstacle drawn at ({owx:.3f}, {owy:.3f}), expected ({ex}, {ey})")
            # The shaded cells against the strengths computed here.
            lit = lit_cells(dom)
            mode = dom.text.get("ro-mode", "").strip()
            if i == track:
                check(mode == "track", f"t={t}: mode {mode!r}")
                check(not lit, f"t={t} (track): no cell shaded, got {sorted(lit)}")
                check(dom.text.get("ro-d", "").strip() == "\u2014", f"t={t}: d shown as "
                      f"{dom.text.get('ro-d')!r}")
            else:
                check(mode == "avoid", f"t={t}: mode {mode!r}")
                want = expected_strengths(rulebase, frames["d"][i], frames["alpha"][i])
                check(set(lit) == set(want), f"t={t}: shaded {sorted(lit)}, expected {sorted(want)}")
                for cid, s in want.items():
                    check(abs(lit.get(cid, -1) - s) < 2e-3,
                          f"t={t}: {cid} strength {lit.get(cid)}, expected {s:.4f}")
                shown_d = dom.text.get("ro-d", "")
                check(shown_d.strip().endswith(" ft") and
                      abs(float(shown_d.split()[0]) - frames["d"][i]) < 0.0051,
                      f"t={t}: d shown as {shown_d!r}, data {frames['d'][i]}")
                check(len(dom.text.get("fired-rules", "")) > 0, f"t={t}: fired rules listed")
                shown_v = dom.text.get("ro-out-0", "").strip()
                check(shown_v.endswith(" ft/s") and
                      abs(float(shown_v.split()[0]) - frames["out"][i][0]) < 0.0011,
                      f"t={t}: the rules' v shown as {shown_v!r}, data {frames['out'][i][0]}")
        check(seen[first].by_id["uav"]["transform"] != seen[second].by_id["uav"]["transform"],
              "the slider moves the UAV")
        check(lit_cells(seen[first]).keys() != lit_cells(seen[second]).keys(),
              "the slider changes the shaded cells")

        # Play: 3 s of virtual time from the start.
        start = dump(chromium, page, "")
        played = dump(chromium, page, "?play=1", budget_ms=3000)
        t_played = float(played.body.get("data-time", "nan"))
        check(1.0 < t_played <= 3.5, f"play: {t_played} s after 3 s of virtual time")
        check(played.by_id["play"] and played.text.get("play", "").strip() == "Pause",
              f"play: the button reads {played.text.get('play')!r}")
        check(played.by_id["uav"]["transform"] != start.by_id["uav"]["transform"],
              "play moves the UAV")

        # fig9a: a static obstacle stays put; the page still shades its cells.
        page9 = os.path.join(work, "fig9a", "replay.html")
        data9 = embedded(page9)
        f9 = data9["frames"]
        i9 = next(i for i in range(len(f9["t"])) if f9["fired"][i])
        dom9 = dump(chromium, page9, f"?t={f9['t'][i9]}")
        want9 = expected_strengths(rulebase, f9["d"][i9], f9["alpha"][i9])
        check(set(lit_cells(dom9)) == set(want9), f"fig9a: shaded {sorted(lit_cells(dom9))}, "
              f"expected {sorted(want9)}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("replay in chromium: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
