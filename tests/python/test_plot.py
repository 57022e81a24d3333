"""fuzzynav.plot: each function returns a matplotlib Figure holding what it drew (Agg backend)."""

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
