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
    """A new figure with constrained layout (saved figures keep their labels), or ax's."""
    if ax is None:
        fig, ax = plt.subplots(layout="constrained", **kwargs)
        return fig, ax
    return ax.figure, ax


def _formula(params, names):
    """A linear term's z = c1 x1 + ... + cn xn + k as text."""
    parts = []
    for c, name in zip(params[:-1], names):
        if c == 0:
            continue
        sign = "-" if c < 0 else "+"
        mag = abs(c)
        term = name if mag == 1 else f"{mag:g}\u00b7{name}"
        parts.append((sign, term))
    k = params[-1]
    if k != 0 or not parts:
        parts.append(("-" if k < 0 else "+", f"{abs(k):g}"))
    text = ("-" if parts[0][0] == "-" else "") + parts[0][1]
    for sign, term in parts[1:]:
        text += f" {sign} {term}"
    return text


def terms(variable, *, num=501, ax=None, inputs=None):
    """Plots the membership functions of a variable.

    Curves for the input shapes; a constant (singleton) output term is a stem at its value in
    its own colour, labelled with its name; a linear (first-order Takagi-Sugeno) term depends
    on the inputs, not on this variable, so it is written out as its formula instead (on an
    axes-free panel when every term is linear).

    Parameters
    ----------
    variable : fuzzynav.InputVariable or fuzzynav.OutputVariable
        For instance ``engine.inputs[0]``.
    num : int, optional
        Points over the variable's range.
    ax : matplotlib.axes.Axes, optional
        Draw there instead of in a new figure.
    inputs : sequence of str, optional
        The engine's input names, for the formulas of linear terms (``engine.input_names``;
        default x1, x2, ...).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _axes(ax, figsize=(6, 3))
    lo, hi = variable.min, variable.max
    x = np.linspace(lo, hi, num)
    linear = [t for t in variable.terms if t.shape == "linear"]
    drawn = 0
    stems = False
    for k, term in enumerate(variable.terms):
        colour = f"C{k % 10}"
        if term.shape == "linear":
            continue
        if term.shape == "constant":
            v = term.params[0]
            ax.vlines(v, 0, term.height, colors=colour, lw=2, label=term.name)
            ax.plot([v], [term.height], "o", color=colour)
            ax.annotate(term.name, (v, term.height), xytext=(0, 4), textcoords="offset points",
                        ha="center", va="bottom", fontsize="small", color=colour)
            stems = True
        else:
            ax.plot(x, _membership(term, x), color=colour, label=term.name)
        drawn += 1
    note = ""
    if linear:
        count = len(linear[0].params) - 1
        names = list(inputs) if inputs is not None else [f"x{i + 1}" for i in range(count)]
        note = "\n".join(f"{t.name} = {_formula(t.params, names)}" for t in linear)
    if drawn == 0:
        ax.set_axis_off()
        ax.set_title(f"terms of {variable.name} (linear: functions of the inputs)")
        ax.text(0.02, 0.95, note, transform=ax.transAxes, va="top", ha="left",
                family="monospace")
        return fig
    # A little room each side, so that a stem at the range's end is not hidden on the frame.
    pad = 0.03 * (hi - lo) if hi > lo else 0.5
    ax.set_xlim(lo - pad, hi + pad)
    ax.set_ylim(-0.02, 1.15 if stems else 1.05)
    ax.set_xlabel(variable.name)
    ax.set_ylabel("membership")
    ax.legend(loc="best", fontsize="small")
    ax.set_title(f"terms of {variable.name}")
    if note:
        ax.text(0.01, -0.35, "linear terms:\n" + note, transform=ax.transAxes, va="top",
                ha="left", fontsize="small", family="monospace")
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
            fig = plt.figure(figsize=(6, 4.5), layout="constrained")
            ax = fig.add_subplot(projection="3d")
            # Constrained layout does not see a 3-D axes' z label: shrink the box so it fits.
            ax.set_box_aspect(None, zoom=0.85)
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


def _mark_point(obstacle, i):
    """Where an obstacle's time mark goes at sample i: a circle's centre, a polygon's vertex
    mean (as the SVG figure does)."""
    if obstacle["shape"] == "circle":
        return obstacle["x"][i], obstacle["y"][i]
    ox, oy = _outline(obstacle, i)
    return float(np.mean(ox[:-1])), float(np.mean(oy[:-1]))


def _boundary_distance(obstacle, px, py):
    """Distance from the UAV at each sample to the obstacle's boundary there (0 inside), ft."""
    if obstacle["shape"] == "circle":
        return np.maximum(0.0, np.hypot(px - obstacle["x"], py - obstacle["y"])
                          - obstacle["radius"])
    v = np.asarray(obstacle["vertices"], dtype=float)
    c, s = np.cos(obstacle["heading"])[:, None], np.sin(obstacle["heading"])[:, None]
    wx = obstacle["x"][:, None] + c * v[:, 0] - s * v[:, 1]  # (samples, vertices)
    wy = obstacle["y"][:, None] + s * v[:, 0] + c * v[:, 1]
    ax, ay = wx, wy
    bx, by = np.roll(wx, -1, axis=1), np.roll(wy, -1, axis=1)
    dx, dy = bx - ax, by - ay
    len2 = np.where(dx * dx + dy * dy > 0, dx * dx + dy * dy, 1.0)
    u = np.clip(((px[:, None] - ax) * dx + (py[:, None] - ay) * dy) / len2, 0.0, 1.0)
    return np.min(np.hypot(ax + u * dx - px[:, None], ay + u * dy - py[:, None]), axis=1)


def _nice_step(raw):
    """The 1-2-5 step nearest above raw (> 0)."""
    mag = 10.0 ** math.floor(math.log10(raw))
    norm = raw / mag
    return (1.0 if norm <= 1.0 else 2.0 if norm <= 2.0 else 5.0 if norm <= 5.0 else 10.0) * mag


def _tick_samples(t):
    """The time marks: multiples of a 1-2-5 step giving about six over the run (none at the
    start or the end), each at the sample nearest it; (step, sample indices)."""
    if len(t) < 2 or not t[-1] > t[0]:
        return 0.0, []
    step = _nice_step((t[-1] - t[0]) / 6.0)
    marks = np.arange((math.floor(t[0] / step) + 1.0) * step, t[-1] - 1e-9 * step, step)
    idx = np.clip(np.searchsorted(t, marks), 1, len(t) - 1)
    idx = np.where(marks - t[idx - 1] <= t[idx] - marks, idx - 1, idx)
    return step, list(dict.fromkeys(int(i) for i in idx))


def _time_label(value):
    return f"{value:g} s"


def run(result, *, ax=None, snapshots=3):
    """Plots a UAV run as the paper's Figure 9: path, obstacles, track coloured by mode.

    A moving obstacle is drawn hollow and dashed where it starts, faint along its trail and
    where it ends, and in orange where it was when the UAV came closest to it, joined to the
    UAV's position then. Time marks at the same instants (a 1-2-5 step, about six per run) sit
    on the UAV's track and on every moving obstacle's trail.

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
    fig, ax = _axes(ax, figsize=(9, 4.5))
    path = result.path
    ax.plot(path[:, 0], path[:, 1], "--", color="0.5", lw=1, label="planned path")
    n = len(result)
    step, ticks = _tick_samples(result.t)
    edge = "#a8322d"
    labelled = set()

    def once(label):
        if label in labelled:
            return None
        labelled.add(label)
        return label

    for obstacle in result.obstacles:
        ox, oy = _outline(obstacle, 0)
        if not (obstacle["moving"] and n > 1):
            ax.fill(ox, oy, color="0.3", alpha=0.6, label=once("obstacle"))
            continue
        ax.plot(ox, oy, "--", color=edge, lw=1.2, label=once("moving obstacle at start"))
        ax.plot(obstacle["x"], obstacle["y"], ":", color=edge, lw=1, label=once("obstacle trail"))
        for i in np.linspace(0, n - 1, snapshots + 2)[1:-1].astype(int):
            gx, gy = _outline(obstacle, i)
            ax.plot(gx, gy, color=edge, lw=0.8, alpha=0.35)
        fx, fy = _outline(obstacle, n - 1)
        ax.fill(fx, fy, color=edge, alpha=0.25, label=once("moving obstacle at the end"))
        gap = _boundary_distance(obstacle, result.x, result.y)
        k = int(np.nanargmin(gap))
        cx, cy = _outline(obstacle, k)
        ax.plot(cx, cy, color="tab:orange", lw=1.6, label=once("at closest approach"))
        mx, my = _mark_point(obstacle, k)
        ax.plot([mx, result.x[k]], [my, result.y[k]], "--", color="tab:orange", lw=1)
        for i in ticks:
            x, y = _mark_point(obstacle, i)
            ax.plot(x, y, "o", ms=4, mfc="white", mec=edge)
            ax.annotate(_time_label(result.t[i]), (x, y), xytext=(0, 5),
                        textcoords="offset points", ha="center", fontsize=7, color=edge)
    if n > 1:
        points = np.column_stack([result.x, result.y])
        segments = np.stack([points[:-1], points[1:]], axis=1)
        colours = [_MODE_COLOURS[_uav.MODES[m]] for m in result.mode[:-1]]
        ax.add_collection(LineCollection(segments, colors=colours, linewidths=2))
    for mode, colour in _MODE_COLOURS.items():
        ax.plot([], [], color=colour, lw=2, label=f"UAV ({mode})")
    for j, i in enumerate(ticks):
        ax.plot(result.x[i], result.y[i], "o", ms=4, mfc="white", mec="0.1",
                label=f"every {_time_label(step)}" if j == 0 else None)
        ax.annotate(_time_label(result.t[i]), (result.x[i], result.y[i]), xytext=(0, 5),
                    textcoords="offset points", ha="center", fontsize=7, color="0.1")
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
