"""fuzzynav.plot: each function returns a matplotlib Figure holding what it drew (Agg backend)."""

import json
import os
import re
import subprocess

import matplotlib
import numpy as np
import pytest

import fuzzynav as fz
import fuzzynav.plot

matplotlib.use("Agg")


def test_terms(tipper):
    fig = fz.plot.terms(tipper.inputs[0])
    assert isinstance(fig, matplotlib.figure.Figure)
    ax = fig.axes[0]
    assert [line.get_label() for line in ax.get_lines()] == ["poor", "good", "excellent"]
    good = ax.get_lines()[1]
    x, y = good.get_data()
    np.testing.assert_allclose(y, np.clip(np.minimum((x - 2.5) / 2.5, (7.5 - x) / 2.5), 0, 1),
                               atol=1e-15)
    fig.savefig(__import__("io").BytesIO(), format="png")


def test_terms_of_tsk_output(tipper):
    fig = fz.plot.terms(tipper.outputs[1])  # constants: drawn as vertical lines
    assert len(fig.axes[0].collections) == 3


def test_surface_heatmap_and_3d(tipper):
    fig = fz.plot.surface(tipper, "service", "food", "tip", num=21)
    mesh = fig.axes[0].collections[0]
    z = np.asarray(mesh.get_array()).reshape(21, 21)
    gx, gy = np.meshgrid(np.linspace(0, 10, 21), np.linspace(0, 10, 21))
    expected = tipper.evaluate_batch({"service": gx.ravel(), "food": gy.ravel()})["tip"]
    np.testing.assert_array_equal(z.ravel(), expected)
    fig3 = fz.plot.surface(tipper, "service", "food", "tip", num=11, kind="3d")
    assert isinstance(fig3, matplotlib.figure.Figure)
    with pytest.raises(ValueError, match="unknown input 'soup'"):
        fz.plot.surface(tipper, "soup", "food", "tip")


def test_run_figure():
    r = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a")).run()
    fig = fz.plot.run(r)
    ax = fig.axes[0]
    assert isinstance(fig, matplotlib.figure.Figure)
    assert "fig9a" in ax.get_title()
    track = [c for c in ax.collections if isinstance(c, matplotlib.collections.LineCollection)]
    assert len(track) == 1 and len(track[0].get_segments()) == len(r) - 1
    labels = [h.get_label() for h in ax.get_legend().legend_handles] \
        if hasattr(ax.get_legend(), "legend_handles") else \
        [t.get_text() for t in ax.get_legend().get_texts()]
    assert "planned path" in labels and "UAV (avoid)" in labels


def test_run_figure_moving_polygon():
    for name in fz.uav.scenario_names():
        r = fz.uav.Scenario.load(fz.uav.scenario_path(name))
        r.duration = min(r.duration, 10.0)
        fig = fz.plot.run(r.run())
        assert isinstance(fig, matplotlib.figure.Figure)
        matplotlib.pyplot.close(fig)


def _replay_data(html):
    m = re.search(r'<script type="application/json" id="replay-data">(.*?)</script>', html, re.S)
    return json.loads(m.group(1))


def test_replay_is_the_uav_sim_page(tmp_path):
    """plot.replay writes the page uav-sim writes for the same scenario, byte for byte."""
    exe = os.environ.get("FUZZYNAV_UAV_SIM")
    assert exe, "FUZZYNAV_UAV_SIM is not set (run through ctest)"
    r = fz.uav.Scenario.load(fz.uav.scenario_path("moving_crossing")).run()
    target = tmp_path / "replay.html"
    assert fz.plot.replay(r, target) == target
    page = target.read_text(encoding="utf-8")
    assert page == r.replay_html()
    subprocess.run([exe, fz.uav.scenario_path("moving_crossing"), "--out", str(tmp_path / "out"),
                    "--quiet"], check=True)
    assert page == (tmp_path / "out" / "moving_crossing" / "replay.html").read_text("utf-8")
    data = _replay_data(page)
    assert len(data["tables"]) == 2 and len(data["frames"]["t"]) < len(r)
    # The frames' d, alpha and commanded turn are the run's, at the kept samples.
    t = np.asarray(data["frames"]["t"])
    k = np.searchsorted(r.t, t - 1e-9)
    np.testing.assert_allclose(r.t[k], t, atol=1e-4)
    d = np.array([np.nan if v is None else v for v in data["frames"]["d"]])
    np.testing.assert_allclose(d, r.rule_d[k], rtol=1e-6, equal_nan=True)
    avoid = r.mode == fz.uav.MODES.index("avoid")
    assert np.isfinite(r.rule_d[avoid]).any() and np.isnan(r.rule_d[~avoid]).all()
    assert np.isfinite(r.heading_change[avoid]).all()


def test_replay_shows_the_rules_flown(tmp_path):
    """A run with another avoider shows that avoider's rulebase, also after pickling."""
    import pickle
    from conftest import RULES_DIR
    s = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a"))
    mamdani = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance_mamdani.json")
    r = s.run(avoider=mamdani)
    html = r.replay_html()
    assert html != s.run().replay_html()
    data = _replay_data(html)
    assert data["outputs"] == ["v", "dtheta"]
    # The Mamdani rulebase's crisp outputs at a frame, as its engine computes them.
    i = next(i for i, out in enumerate(data["frames"]["out"]) if out is not None)
    d, alpha = data["frames"]["d"][i], data["frames"]["alpha"][i]
    expected = mamdani.command(d, alpha)
    assert data["frames"]["out"][i][0] == pytest.approx(expected.speed, abs=1e-3)
    assert data["frames"]["out"][i][1] == pytest.approx(expected.heading_change, abs=1e-3)
    assert pickle.loads(pickle.dumps(r)).replay_html() == html
    with pytest.raises(TypeError):
        fz.plot.replay(r)  # the path is required
