"""Matplotlib figures of terms, control surfaces and UAV runs; each function returns the Figure.

>>> import fuzzynav as fz, fuzzynav.plot
>>> tipper = fz.Engine.load(fz.data_path("rules", "tipper.json"))
>>> fig = fz.plot.terms(tipper.inputs[0])
"""

import math
import os

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection

from ._core import membership as _membership
from . import uav as _uav

__all__ = ["terms", "surface", "run", "replay"]

_MODE_COLOURS = {"track": "tab:blue", "avoid": "tab:red", "rejoin": "tab:green"}


def _axes(ax, **kwargs):
    if ax is None:
        fig, ax = plt.subplots(**kwargs)
        return fig, ax
    return ax.figure, ax


def terms(variable, *, num=501, ax=None):
    """Plots the membership functions of a variable.

    Parameters
    ----------
    variable : fuzzynav.InputVariable or fuzzynav.OutputVariable
        For instance ``engine.inputs[0]``.
    num : int, optional
        Points over the variable's range.
    ax : matplotlib.axes.Axes, optional
        Draw there instead of in a new figure.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax, figsize=(6, 3))
    x = np.linspace(variable.min, variable.max, num)
    for term in variable.terms:
        if term.shape == "constant":
            ax.vlines(term.params[0], 0, term.height, label=term.name)
        elif term.shape == "linear":
            continue  # depends on the inputs: no curve over this variable
        else:
            ax.plot(x, _membership(term, x), label=term.name)
    ax.set_xlim(variable.min, variable.max)
    ax.set_ylim(-0.02, 1.05)
    ax.set_xlabel(variable.name)
    ax.set_ylabel("membership")
    ax.legend(loc="best", fontsize="small")
    ax.set_title(f"terms of {variable.name}")
    return fig


def surface(engine, x, y, output, *, fixed=None, num=61, kind="heatmap", ax=None):
    """Plots an output of an engine over a grid of two inputs.

    Parameters
    ----------
    engine : fuzzynav.Engine
    x, y : str
        The input names of the horizontal and vertical axes.
    output : str
        The output plotted.
    fixed : dict, optional
        Values of the other inputs (default: the middle of their range).
    num : int, optional
        Grid points along each axis.
    kind : {"heatmap", "3d"}, optional
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    names = engine.input_names
    for name in (x, y):
        if name not in names:
            raise ValueError(f"unknown input '{name}' (inputs: {', '.join(names)})")
    if output not in engine.output_names:
        raise ValueError(f"unknown output '{output}' (outputs: {', '.join(engine.output_names)})")
    inputs = {v.name: v for v in engine.inputs}
    xs = np.linspace(inputs[x].min, inputs[x].max, num)
    ys = np.linspace(inputs[y].min, inputs[y].max, num)
    gx, gy = np.meshgrid(xs, ys)
    columns = {}
    for name, var in inputs.items():
        if name == x:
            columns[name] = gx.ravel()
        elif name == y:
            columns[name] = gy.ravel()
        else:
            value = (fixed or {}).get(name, 0.5 * (var.min + var.max))
            columns[name] = np.full(gx.size, float(value))
    z = engine.evaluate_batch(columns)[output].reshape(gx.shape)
    if kind == "3d":
        if ax is None:
            fig = plt.figure(figsize=(6, 4.5))
            ax = fig.add_subplot(projection="3d")
        fig = ax.figure
        ax.plot_surface(gx, gy, z, cmap="viridis")
        ax.set_zlabel(output)
    elif kind == "heatmap":
        fig, ax = _axes(ax, figsize=(6, 4.5))
        mesh = ax.pcolormesh(gx, gy, z, shading="auto", cmap="viridis")
        fig.colorbar(mesh, ax=ax, label=output)
    else:
        raise ValueError(f"unknown kind '{kind}' (kinds: heatmap, 3d)")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(f"{engine.name}: {output}")
    return fig


def _outline(obstacle, i):
    """The world-frame outline of an obstacle at sample i (closed polyline)."""
    cx, cy, h = obstacle["x"][i], obstacle["y"][i], obstacle["heading"][i]
    if obstacle["shape"] == "circle":
        a = np.linspace(0.0, 2.0 * math.pi, 73)
        r = obstacle["radius"]
        return cx + r * np.cos(a), cy + r * np.sin(a)
    v = np.vstack([obstacle["vertices"], obstacle["vertices"][:1]])
    c, s = math.cos(h), math.sin(h)
    return cx + c * v[:, 0] - s * v[:, 1], cy + s * v[:, 0] + c * v[:, 1]


def run(result, *, ax=None, snapshots=3):
    """Plots a UAV run as the paper's Figure 9: path, obstacles, track coloured by mode.

    Parameters
    ----------
    result : fuzzynav.uav.Result
        What ``Scenario.run()`` returned.
    ax : matplotlib.axes.Axes, optional
    snapshots : int, optional
        Outlines drawn along the trail of each moving obstacle.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax, figsize=(9, 4))
    path = result.path
    ax.plot(path[:, 0], path[:, 1], "--", color="0.5", lw=1, label="planned path")
    n = len(result)
    for k, obstacle in enumerate(result.obstacles):
        ox, oy = _outline(obstacle, 0)
        ax.fill(ox, oy, color="0.3", alpha=0.6, label="obstacle" if k == 0 else None)
        if obstacle["moving"] and n > 1:
            ax.plot(obstacle["x"], obstacle["y"], ":", color="0.3", lw=1)
            for i in np.linspace(0, n - 1, snapshots + 1)[1:].astype(int):
                gx, gy = _outline(obstacle, i)
                ax.plot(gx, gy, color="0.3", lw=0.8, alpha=0.6)
    if n > 1:
        points = np.column_stack([result.x, result.y])
        segments = np.stack([points[:-1], points[1:]], axis=1)
        colours = [_MODE_COLOURS[_uav.MODES[m]] for m in result.mode[:-1]]
        ax.add_collection(LineCollection(segments, colors=colours, linewidths=2))
    for mode, colour in _MODE_COLOURS.items():
        ax.plot([], [], color=colour, lw=2, label=f"UAV ({mode})")
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("x (ft)")
    ax.set_ylabel("y (ft)")
    m = result.metrics
    ax.set_title(f"{result.name}: min clearance {m['min_clearance']:.1f} ft, "
                 f"collision {'yes' if m['collision'] else 'no'}")
    ax.legend(loc="best", fontsize="small")
    return fig


def replay(result, path):
    """Writes the interactive replay of a UAV run: a self-contained HTML page.

    The page is the one ``uav-sim`` writes as ``NAME/replay.html`` (made by the C++ report,
    ``Result.replay_html()``): a time slider and a play button over the run; at the slider's
    time the UAV, the obstacles and the sensor sector, the mode, the rules' d and alpha, the
    heading change commanded, and the avoider's rule tables (the paper's Tables 1 and 2) with
    each cell shaded by its firing strength. Nothing is fetched: it opens from ``file://``.

    Parameters
    ----------
    result : fuzzynav.uav.Result
        What ``Scenario.run()`` returned.
    path : str or os.PathLike
        The HTML file written (replaced if it exists).

    Returns
    -------
    str
        ``path``, as given.
    """
    html = result.replay_html()
    with open(os.fspath(path), "w", encoding="utf-8") as f:
        f.write(html)
    return path
