"""The UAV simulation of "Path Tracking and Obstacle Avoidance of UAVs - Fuzzy Logic Approach".

>>> import fuzzynav as fz
>>> result = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a")).run()
>>> bool(result.metrics["collision"])
False

Units are feet, seconds and radians. :class:`Scenario` reads a scenario file
(``docs/uav-scenarios.md``), :meth:`Scenario.run` returns a :class:`Result` of numpy arrays
and a metrics dict, and :class:`Avoider` is the fuzzy controller on its own.
"""

from pathlib import Path as _Path

from ._core import uav as _core_uav

MODES = _core_uav.MODES
Avoider = _core_uav.Avoider
Decision = _core_uav.Decision
Result = _core_uav.Result
Scenario = _core_uav.Scenario

__all__ = ["MODES", "Avoider", "Decision", "Result", "Scenario", "scenario_names", "scenario_path"]

for _cls in (Avoider, Decision, Result, Scenario):
    _cls.__module__ = "fuzzynav.uav"
del _cls


def _scenario_dir() -> _Path:
    return _Path(__file__).resolve().parent / "data" / "uav" / "scenarios"


def scenario_names() -> list:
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
