"""fuzzynav.uav: scenarios, runs as numpy arrays, the avoider alone; parity with uav-sim."""

import json
import math
import os
import subprocess

import numpy as np
import pytest

import fuzzynav as fz
from conftest import RULES_DIR

FIG9 = ["fig9a", "fig9b", "fig9c", "fig9d", "fig9e"]


@pytest.fixture(scope="module")
def fig9a():
    return fz.uav.Scenario.load(fz.uav.scenario_path("fig9a"))


@pytest.fixture(scope="module")
def fig9a_result(fig9a):
    return fig9a.run()


def test_shipped_scenarios():
    names = fz.uav.scenario_names()
    assert set(FIG9) <= set(names)
    with pytest.raises(FileNotFoundError, match="no scenario 'nope'"):
        fz.uav.scenario_path("nope")


def test_scenario_properties(fig9a):
    assert fig9a.name == "fig9a"
    assert fig9a.model == "paper"
    assert fig9a.sensor_range == 150.0
    assert fig9a.obstacle_count == 1
    assert fig9a.step == pytest.approx(0.02)
    assert "fig9a" in repr(fig9a)


def test_dict_and_json_round_trip(fig9a):
    again = fz.uav.Scenario.from_dict(fig9a.to_dict())
    assert again.to_json() == fig9a.to_json()
    assert fz.uav.Scenario.from_json(fig9a.to_json()).to_json() == fig9a.to_json()


def test_relative_rulebase_resolved_against_base_dir(fig9a, tmp_path):
    data = fig9a.to_dict()
    data["rulebase"] = "uav_avoidance.json"
    s = fz.uav.Scenario.from_dict(data, base_dir=RULES_DIR)
    assert os.path.samefile(s.rulebase, RULES_DIR / "uav_avoidance.json")


def test_result_arrays(fig9a, fig9a_result):
    r = fig9a_result
    n = len(r)
    assert n > 100
    for name in ("t", "x", "y", "heading", "speed", "cross_track", "nearest", "mode"):
        a = getattr(r, name)
        assert isinstance(a, np.ndarray) and a.shape == (n,), name
    assert r.mode.dtype == np.uint8
    assert set(np.unique(r.mode)) <= {0, 1, 2}
    assert fz.uav.MODES == ("track", "avoid", "rejoin")
    assert (r.mode == fz.uav.MODES.index("avoid")).any()
    np.testing.assert_allclose(r.t, fig9a.step * np.arange(n), rtol=0, atol=1e-9)


def test_result_against_geometry(fig9a_result):
    """fig9a: path along the x axis (left of travel = +y), a circle r = 50 at (1000, 0)."""
    r = fig9a_result
    np.testing.assert_allclose(r.cross_track, r.y, atol=1e-9)
    np.testing.assert_allclose(r.nearest, np.hypot(r.x - 1000.0, r.y) - 50.0, atol=1e-9)
    m = r.metrics
    assert m["collision"] is False
    assert m["min_clearance"] == pytest.approx(r.nearest.min(), abs=1e-9)
    assert m["cross_track_max"] == pytest.approx(np.abs(r.y).max(), abs=1e-9)
    assert m["cross_track_rms"] == pytest.approx(math.sqrt(np.mean(r.y ** 2)), rel=1e-9)
    assert m["avoidances"] == len(r.episodes) >= 1
    assert m["arrival_time"] is not None and m["arrival_time"] <= r.t[-1] + 1e-9
    # The speed is the norm of the velocity: compare with finite differences of the track.
    v = np.hypot(np.diff(r.x), np.diff(r.y)) / np.diff(r.t)
    mid = 0.5 * (r.speed[1:] + r.speed[:-1])
    assert np.median(np.abs(v - mid)) < 0.5
    ob = r.obstacles[0]
    assert ob["shape"] == "circle" and ob["radius"] == 50.0 and not ob["moving"]
    assert np.all(ob["x"] == 1000.0) and np.all(ob["y"] == 0.0)
    assert r.path.shape == (400, 2)
    np.testing.assert_allclose(r.path[0], [0, 0], atol=1e-9)
    np.testing.assert_allclose(r.path[-1], [2000, 0], atol=1e-9)


def test_runs_are_deterministic(fig9a, fig9a_result):
    again = fig9a.run()
    np.testing.assert_array_equal(again.x, fig9a_result.x)
    assert again.metrics == fig9a_result.metrics


def test_parity_with_uav_sim(fig9a_result, tmp_path):
    exe = os.environ.get("FUZZYNAV_UAV_SIM")
    assert exe, "FUZZYNAV_UAV_SIM is not set (run through ctest)"
    run = subprocess.run([exe, str(fz.uav.scenario_path("fig9a")), "--out", str(tmp_path),
                          "--quiet"], capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    csv = (tmp_path / "fig9a" / "trajectory.csv").read_text()
    assert csv == fig9a_result.to_csv()
    lines = csv.strip().split("\n")
    header = lines[0].split(",")
    assert header == ["t", "x", "y", "heading", "speed", "mode", "cross_track", "nearest"]
    rows = [line.split(",") for line in lines[1:]]
    assert len(rows) == len(fig9a_result)
    for j, name in enumerate(header):
        if name == "mode":
            assert [row[j] for row in rows] == [fz.uav.MODES[m] for m in fig9a_result.mode]
        else:
            np.testing.assert_array_equal(np.array([float(row[j]) for row in rows]),
                                          getattr(fig9a_result, name))
    metrics = json.loads((tmp_path / "fig9a" / "metrics.json").read_text())
    assert json.loads(fig9a_result.metrics_json()) == metrics


@pytest.mark.parametrize("name", FIG9)
def test_figure9_runs(name):
    r = fz.uav.Scenario.load(fz.uav.scenario_path(name)).run()
    assert r.name == name
    assert len(r.obstacles) >= 1
    assert r.to_svg().startswith("<?xml") or r.to_svg().lstrip().startswith("<svg")


def test_avoider_alone_matches_engine():
    engine = fz.Engine.load(RULES_DIR / "uav_avoidance.json")
    avoider = fz.uav.Avoider(engine)
    for d, alpha in [(20.0, 0.3), (60.0, -1.0), (140.0, 2.5), (5.0, 0.0), (100.0, -3.0)]:
        out = engine.evaluate(d=d, alpha=alpha)
        decision = avoider.command(d, alpha)
        assert decision.valid
        assert decision.speed == out["v"]
        assert decision.heading_change == out["dtheta"]
        speed, turn = decision
        assert (speed, turn) == (decision.speed, decision.heading_change)
    # alpha is wrapped to (-pi, pi] first.
    a = avoider.command(60.0, 0.3)
    b = avoider.command(60.0, 0.3 + 2 * math.pi)
    assert b.speed == pytest.approx(a.speed) and b.heading_change == pytest.approx(a.heading_change)


def test_avoider_batch_and_params():
    avoider = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json", engage_distance=120.0,
                                  release_distance=140.0)
    assert avoider.params["engage_distance"] == 120.0
    assert avoider.engine.name == fz.Engine.load(RULES_DIR / "uav_avoidance.json").name
    d = np.array([[20.0], [60.0], [120.0]])
    alpha = np.array([-1.0, 0.0, 1.0])
    speed, turn = avoider.command_batch(d, alpha)
    assert speed.shape == turn.shape == (3, 3)
    for i in range(3):
        for j in range(3):
            c = avoider.command(d[i, 0], alpha[j])
            assert (speed[i, j], turn[i, j]) == (c.speed, c.heading_change)
    with pytest.raises(fz.FuzzyError, match="engage_distance"):
        fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json", engage_distance=-1.0)


def test_avoider_rejects_engine_without_d_alpha(tipper):
    with pytest.raises(fz.FuzzyError):
        fz.uav.Avoider(tipper)


def test_run_with_custom_avoider(fig9a, fig9a_result):
    same = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json")
    np.testing.assert_array_equal(fig9a.run(avoider=same).x, fig9a_result.x)
    mamdani = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance_mamdani.json")
    other = fig9a.run(avoider=mamdani)
    assert len(other) != len(fig9a_result) or not np.array_equal(other.x, fig9a_result.x)


def test_avoider_takes_every_avoider_param():
    """The keywords are uav::AvoiderParams' fields; their defaults are the C++ defaults, which
    a scenario without an "avoider" block gets too."""
    defaults = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json").params
    assert set(defaults) == {"engage_distance", "release_distance", "release_time",
                             "hold_distance", "head_on_band", "weight_floor", "escape_speed",
                             "aim", "gap_clearance", "side_hysteresis", "turn_gain",
                             "turn_limit_clearance", "rejoin_look_ahead", "rejoin_turn_rate"}
    assert defaults["turn_limit_clearance"] == 50.0
    data = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a")).to_dict()
    data.pop("avoider", None)
    assert fz.uav.Scenario.from_dict(data, base_dir=RULES_DIR).avoider_params == defaults
    given = dict(engage_distance=110.0, release_distance=130.0, release_time=0.5,
                 hold_distance=20.0, head_on_band=0.05, weight_floor=2.0, escape_speed=50.0,
                 aim="nearest", gap_clearance=30.0, side_hysteresis=0.2, turn_gain=1.5,
                 turn_limit_clearance=0.0, rejoin_look_ahead=0.0, rejoin_turn_rate=1.0)
    avoider = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json", **given)
    assert avoider.params == given
    engine = fz.Engine.load(RULES_DIR / "uav_avoidance.json")
    assert fz.uav.Avoider(engine, **given).params == given
    # turn_gain scales the rules' heading change: command() is the raw controller output.
    assert avoider.command(60.0, 0.3).heading_change == engine.evaluate(d=60.0, alpha=0.3)["dtheta"]
    with pytest.raises(fz.FuzzyError, match=r"unknown aim 'edge' \(aims: nearest, silhouette\)"):
        fz.uav.Avoider(engine, aim="edge")
    with pytest.raises(fz.FuzzyError, match=r"unknown aim 'edge' \(aims: nearest, silhouette\)"):
        fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json", aim="edge")
    # The constructor and load take the same keywords, in the same order, with the same defaults.
    keywords = lambda doc: doc.split("*, ", 1)[1].split(")", 1)[0]
    assert keywords(fz.uav.Avoider.__init__.__doc__) == keywords(fz.uav.Avoider.load.__doc__)
    assert "aim: str = 'silhouette'" in keywords(fz.uav.Avoider.load.__doc__)
    with pytest.raises(fz.FuzzyError, match="turn_gain"):
        fz.uav.Avoider(engine, turn_gain=0.5)
    with pytest.raises(fz.FuzzyError, match="rejoin_turn_rate"):
        fz.uav.Avoider(engine, rejoin_turn_rate=0.0)
    with pytest.raises(fz.FuzzyError, match="turn_limit_clearance"):
        fz.uav.Avoider(engine, turn_limit_clearance=-1.0)
    with pytest.raises(fz.FuzzyError, match="hold_distance"):
        fz.uav.Avoider(engine, hold_distance=-1.0)


def test_avoider_params_change_the_flight():
    """The same scenario flown with aim='nearest' (the paper's reading) and a lower turn gain
    differs from the default flight; the flown params are the avoider's."""
    s = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a"))
    default = s.run()
    other = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json", aim="nearest", turn_gain=1.0)
    flown = s.run(avoider=other)
    assert flown.scenario.avoider_params["aim"] == "nearest"
    assert flown.scenario.avoider_params["turn_gain"] == 1.0
    assert len(flown) != len(default) or not np.array_equal(flown.x, default.x)
