"""The UAV simulation of "Path Tracking and Obstacle Avoidance of UAVs - Fuzzy Logic Approach".

>>> import fuzzynav as fz
>>> result = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a")).run()
>>> bool(result.metrics["collision"])
False

Units are feet, seconds and radians. :class:`Scenario` reads a scenario file
(``docs/uav-scenarios.md``), :meth:`Scenario.run` returns a :class:`Result` of numpy arrays
and a metrics dict, and :class:`Avoider` is the fuzzy controller on its own.
"""

from os import PathLike as _PathLike
from pathlib import Path as _Path
from typing import Any, Sequence, Union

from ._core import uav as _core_uav

MODES = _core_uav.MODES
Avoider = _core_uav.Avoider
Decision = _core_uav.Decision
Result = _core_uav.Result
Scenario = _core_uav.Scenario

__all__ = ["MODES", "Avoider", "Decision", "Result", "Scenario", "battery", "scenario_names",
           "scenario_path", "LAYOUT_KINDS", "AVOIDERS"]

#: The layout kinds of :func:`battery` (docs/uav-battery.md).
LAYOUT_KINDS = ("static", "moving", "hostile", "clutter", "narrow-gap", "near-end", "waypoints")
#: The avoiders :func:`battery` can fly (``fuzzy-nearest``: the fuzzy avoider before the battery).
AVOIDERS = ("fuzzy", "apf", "velocity-obstacle", "fuzzy-nearest")

for _cls in (Avoider, Decision, Result, Scenario):
    _cls.__module__ = "fuzzynav.uav"
del _cls


def _scenario_dir() -> _Path:
    return _Path(__file__).resolve().parent / "data" / "uav" / "scenarios"


def scenario_names() -> "list[str]":
    """The names of the scenarios shipped with the package (``["field", "fig9a", ...]``)."""
    return sorted(p.stem for p in _scenario_dir().glob("*.json"))


def scenario_path(name: str) -> _Path:
    """The file of the shipped scenario `name` (``"fig9a"``).

    Raises
    ------
    FileNotFoundError
        Naming the scenarios that exist.
    """
    path = _scenario_dir() / f"{name}.json"
    if not path.exists():
        raise FileNotFoundError(
            f"no scenario '{name}' (scenarios: {', '.join(scenario_names())})")
    return path


def _rulebase_path() -> _Path:
    return _Path(__file__).resolve().parent / "data" / "rules" / "uav_avoidance.json"


def battery(kinds: Union[str, Sequence[str]] = ("static",), count: int = 100, seed: int = 1,
            models: Union[str, Sequence[str]] = ("unicycle", "paper"),
            avoiders: Union[str, Sequence[str]] = ("fuzzy",),
            rulebase: Union[str, "_PathLike[str]", None] = None, threads: int = 0,
            layouts: bool = False) -> Any:
    """Fly random layouts with one or more avoiders, as ``uav-sim battery`` does.

    Parameters
    ----------
    kinds : str or sequence of str
        Layout kinds (:data:`LAYOUT_KINDS`), or ``"all"``.
    count : int
        Layouts per kind and model.
    seed : int
        The battery's seed: the same seed gives the same layouts and results on every run.
    models : str or sequence of str
        ``"unicycle"``, ``"paper"``, or both.
    avoiders : str or sequence of str
        :data:`AVOIDERS` to fly over the same layouts, or ``"all"`` (the three).
    rulebase : str or path, optional
        The fuzzy avoider's rulebase (default: the packaged ``uav_avoidance.json``).
    threads : int
        Threads (0: one per core). The C++ runs without the GIL.
    layouts : bool
        Also return the flown layouts (a list of :class:`Scenario`, in the order of the runs
        of the first avoider), e.g. to replay a failure: ``layouts[i].run()``.

    Returns
    -------
    pandas.DataFrame or numpy.recarray
        One row per run: kind, index, model, avoider, name, in_target_class, collision,
        min_clearance, clearance_ok, arrived, arrival_time (NaN when not), rejoined,
        cross_track_rms, cross_track_max, path_length_ratio, time_avoiding, passed.
        A DataFrame when pandas is installed, else a numpy record array.
        With ``layouts=True``, a tuple ``(table, layouts)``.

    Raises
    ------
    fuzzynav.FuzzyError
        For an unknown kind, model or avoider, naming the ones that exist.
    """
    def names(v: Union[str, Sequence[str]]) -> "list[str]":
        return [v] if isinstance(v, str) else list(v)
    kind_list = list(LAYOUT_KINDS) if kinds == "all" else names(kinds)
    avoider_list = ["fuzzy", "apf", "velocity-obstacle"] if avoiders == "all" else names(avoiders)
    columns, flown = _core_uav.battery(
        kind_list, int(count), int(seed), names(models), avoider_list,
        str(rulebase) if rulebase is not None else str(_rulebase_path()), int(threads))
    try:
        import pandas as pd  # type: ignore[import]
    except ImportError:  # pragma: no cover - pandas is a Debian package the tests install
        import numpy as np
        table: Any = np.rec.fromarrays([np.asarray(v) for v in columns.values()],
                                       formats=None, names=list(columns.keys()))
    else:
        table = pd.DataFrame(columns)
    return (table, flown) if layouts else table
