"""fuzzynav.uav.battery: the same runs as `uav-sim battery`, as a table."""

import csv
import os
import subprocess
import tempfile

import numpy as np
import pandas as pd
import pytest

import fuzzynav as fz

SIM = os.environ.get("FUZZYNAV_UAV_SIM")


def test_one_row_per_layout_model_and_avoider():
    t = fz.uav.battery(kinds=["static", "hostile"], count=3, avoiders=["fuzzy", "apf"])
    assert isinstance(t, pd.DataFrame)
    assert len(t) == 2 * 2 * 3 * 2
    assert set(t["avoider"]) == {"fuzzy", "apf"}
    assert set(t["model"]) == {"unicycle", "paper"}
    assert list(t["index"][:3]) == [0, 1, 2]
    # A pass means no collision, clearance kept, arrived and rejoined.
    assert not (t["passed"] & (t["collision"] | ~t["clearance_ok"] | ~t["arrived"])).any()
    assert (t["min_clearance"] >= 0).any()


def test_deterministic_and_independent_of_threads():
    a = fz.uav.battery(kinds="moving", count=4, models="unicycle", threads=1)
    b = fz.uav.battery(kinds="moving", count=4, models="unicycle", threads=2)
    pd.testing.assert_frame_equal(a, b)
    c = fz.uav.battery(kinds="moving", count=4, models="unicycle", seed=2)
    assert not np.array_equal(a["cross_track_rms"], c["cross_track_rms"])


def test_layouts_replay_the_rows():
    t, layouts = fz.uav.battery(kinds="static", count=2, models="paper", layouts=True)
    assert [s.name for s in layouts] == list(t["name"])
    r = layouts[1].run()
    assert r.metrics["cross_track_rms"] == t["cross_track_rms"][1]


def test_same_figures_as_the_cli():
    assert SIM, "FUZZYNAV_UAV_SIM (set by ctest) names the uav-sim to compare with"
    t = fz.uav.battery(kinds="clutter", count=3, avoiders="all")
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([SIM, "battery", "--kind", "clutter", "--count", "3", "--avoider", "all",
                        "--rulebase", os.path.join(os.environ["FUZZYNAV_SOURCE_DIR"], "rules",
                                                   "uav_avoidance.json"),
                        "--quiet", "--out", out], check=False)
        with open(os.path.join(out, "battery.csv")) as f:
            rows = list(csv.DictReader(f))
    assert len(rows) == len(t)
    for row, (_, mine) in zip(rows, t.iterrows()):
        assert row["avoider"] == mine["avoider"] and int(row["index"]) == mine["index"]
        assert float(row["cross_track_rms"]) == pytest.approx(mine["cross_track_rms"], abs=1e-3)
        assert bool(int(row["collision"])) == bool(mine["collision"])


@pytest.mark.parametrize("kwargs, message", [
    ({"kinds": "nope"}, "unknown kind 'nope'"),
    ({"models": "boat"}, "unknown model 'boat'"),
    ({"avoiders": "magic"}, "unknown avoider 'magic'"),
])
def test_bad_names_are_fuzzy_errors(kwargs, message):
    with pytest.raises(fz.FuzzyError, match=message):
        fz.uav.battery(count=1, **kwargs)
