"""fuzzynav.plot: each function returns a matplotlib Figure holding what it drew (Agg backend)."""

import json
import math
import os
import re
import subprocess
import warnings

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


def test_terms_singletons_are_labelled_stems():
    from conftest import RULES_DIR
    engine = fz.Engine.load(RULES_DIR / "uav_avoidance.json")
    dtheta = engine.outputs[1]
    fig = fz.plot.terms(dtheta)
    ax = fig.axes[0]
    stems = ax.collections
    assert len(stems) == 7
    colours = {tuple(np.round(c.get_colors()[0], 6)) for c in stems}
    assert len(colours) == 7  # one colour per singleton
    # Each stem at its singleton value (pi/12 steps) and labelled with its name.
    values = sorted(float(c.get_segments()[0][0][0]) for c in stems)
    np.testing.assert_allclose(values, [k * math.pi / 12 for k in (-3, -2, -1, 0, 1, 2, 3)],
                               atol=1e-12)
    names = [t.get_text() for t in ax.texts]
    assert names == ["NL", "NM", "NS", "O", "PS", "PM", "PL"]
    # The stems at the range's ends (+-pi/4) are inside the frame, not on it.
    lo, hi = ax.get_xlim()
    assert lo < -math.pi / 4 and hi > math.pi / 4


def test_terms_of_linear_outputs_write_their_formulas():
    from conftest import RULES_DIR
    engine = fz.Engine.load(RULES_DIR / "tsk_first_order.json")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no "no artists with labels" or empty-axes warning
        fig = fz.plot.terms(engine.outputs[0], inputs=engine.input_names)
        fig.savefig(__import__("io").BytesIO(), format="png")
    ax = fig.axes[0]
    assert not ax.axison  # no empty axes
    text = ax.texts[0].get_text().splitlines()
    # rules/tsk_first_order.json: coast [0.5, 1.0, 5], accelerate [2.5, 3.0, 60].
    assert text[0] == "coast = 0.5\u00b7speed_error + grade + 5"
    assert text[-1] == "accelerate = 2.5\u00b7speed_error + 3\u00b7grade + 60"


def _inside(fig, artist):
    renderer = fig.canvas.get_renderer()
    box = artist.get_window_extent(renderer)
    whole = fig.bbox
    return (box.x0 >= whole.x0 - 0.5 and box.y0 >= whole.y0 - 0.5 and box.x1 <= whole.x1 + 0.5
            and box.y1 <= whole.y1 + 0.5)


def test_saved_figures_keep_their_labels(tipper):
    """savefig without bbox_inches keeps every axis label inside the figure (constrained
    layout), the 3-D surface's z label included."""
    import io
    r = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a")).run()
    figures = [fz.plot.run(r), fz.plot.terms(tipper.inputs[0]),
               fz.plot.surface(tipper, "service", "food", "tip", num=11)]
    for fig in figures:
        assert fig.get_layout_engine() is not None
        fig.savefig(io.BytesIO(), format="png")
        ax = fig.axes[0]
        assert _inside(fig, ax.xaxis.label) and _inside(fig, ax.yaxis.label)
    fig3 = fz.plot.surface(tipper, "service", "food", "tip", num=11, kind="3d")
    fig3.savefig(io.BytesIO(), format="png")
    ax3 = fig3.axes[0]
    for label in (ax3.xaxis.label, ax3.yaxis.label, ax3.zaxis.label):
        assert _inside(fig3, label), label.get_text()


def test_run_figure_marks_the_movers_start_times_and_closest_approach():
    r = fz.uav.Scenario.load(fz.uav.scenario_path("moving_crossing")).run()
    fig = fz.plot.run(r)
    ax = fig.axes[0]
    lines = {line.get_label(): line for line in ax.get_lines()}
    start = lines["moving obstacle at start"]
    assert start.get_linestyle() == "--"
    # uav/scenarios/moving_crossing.json: a circle of radius 35 from (1000, 500) at (0, -30)
    # ft/s. Its closest approach, computed here from that motion and the UAV's track:
    cx, cy = 1000.0, 500.0 - 30.0 * r.t
    k = int(np.argmin(np.hypot(r.x - cx, r.y - cy) - 35.0))
    approach = [line for line in ax.get_lines()
                if line.get_color() == "tab:orange" and len(line.get_xdata()) == 2]
    assert len(approach) == 1
    np.testing.assert_allclose(approach[0].get_xdata(), [cx, r.x[k]], atol=1e-9)
    np.testing.assert_allclose(approach[0].get_ydata(), [cy[k], r.y[k]], atol=1e-9)
    # Time marks: the 1-2-5 step above a sixth of the run's 33.48 s is 10 s: 10, 20 and 30 s,
    # on both tracks.
    assert r.t[-1] == pytest.approx(33.48)
    texts = [t.get_text() for t in ax.texts]
    assert sorted(texts) == sorted(["10 s", "20 s", "30 s"] * 2)
    assert "every 10 s" in lines
