"""Pickle and copy (issue #18, defect 5): what is sent to other processes comes back equal."""

import copy
import pickle

import numpy as np
import pytest

import fuzzynav as fz
from conftest import RULES_DIR

RESULT_ARRAYS = ("t", "x", "y", "heading", "speed", "cross_track", "nearest", "detections",
                 "rule_d", "rule_alpha", "heading_change", "mode", "path")


def same_result(a, b):
    for name in RESULT_ARRAYS:
        x, y = getattr(a, name), getattr(b, name)
        assert x.dtype == y.dtype and x.shape == y.shape, name
        assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), name
    assert a.name == b.name and len(a) == len(b)
    assert a.metrics == b.metrics
    assert a.episodes == b.episodes
    assert a.scenario.to_json() == b.scenario.to_json()
    for p, q in zip(a.obstacles, b.obstacles, strict=True):
        assert p.keys() == q.keys()
        for key in p:
            if isinstance(p[key], np.ndarray):
                assert np.array_equal(p[key], q[key]), key
            else:
                assert p[key] == q[key], key
    assert a.to_csv() == b.to_csv()
    assert a.metrics_json() == b.metrics_json()
    assert a.to_svg() == b.to_svg()
    assert a.replay_html() == b.replay_html()  # the rulebase flown travels with the run


def test_engine_spec_pickles_to_an_equal_spec(tipper):
    spec = tipper.spec
    again = pickle.loads(pickle.dumps(spec))
    assert type(again) is fz.EngineSpec and again == spec
    assert fz.Engine(again).evaluate(service=3, food=8) == tipper.evaluate(service=3, food=8)
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):  # 0 and 1 too (not pybind11's own)
        assert pickle.loads(pickle.dumps(spec, protocol=protocol)) == spec


def test_an_invalid_spec_fails_when_pickled_with_the_place():
    spec = fz.EngineSpec("bad", inputs=[fz.InputVariable("a", 0, 1, [
        fz.Term("t", "triangle", [5, 2, 7])])])
    with pytest.raises(fz.FuzzyError, match=r"^/outputs: "):
        pickle.dumps(spec)


@pytest.mark.parametrize("make", [
    lambda e: e.spec,
    lambda e: e.inputs[0],
    lambda e: e.outputs[0],
    lambda e: e.inputs[0].terms[1],
    lambda e: e.rule_blocks[0],
    lambda e: e.rule_blocks[0].activation,
    lambda e: fz.RuleTable("service", "food", "tip", ["poor"], ["rancid"], [["cheap"]]),
], ids=["spec", "input", "output", "term", "block", "activation", "table"])
def test_copy_and_deepcopy_of_spec_parts(tipper, make):
    part = make(tipper)
    for c in (copy.copy(part), copy.deepcopy(part)):
        assert type(c) is type(part) and c == part and c is not part
        # A copy is independent of the original.
        if hasattr(c, "name"):
            c.name = "changed"
            assert part.name != "changed"


def test_engine_copies_are_the_immutable_engine(tipper):
    assert copy.copy(tipper) is tipper and copy.deepcopy(tipper) is tipper
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        assert pickle.loads(pickle.dumps(tipper, protocol=protocol)).spec == tipper.spec


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_every_protocol(protocol):
    """Protocols 0 and 1 terminated the interpreter before (pybind11's pickle needs 2)."""
    s = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a"))
    assert pickle.loads(pickle.dumps(s, protocol=protocol)).to_json() == s.to_json()
    r = s.run()
    same_result(pickle.loads(pickle.dumps(r, protocol=protocol)), r)


def test_scenario_pickles_through_its_json():
    s = fz.uav.Scenario.load(fz.uav.scenario_path("fig9c"))
    s.duration = 12.5
    s.seed = 7
    again = pickle.loads(pickle.dumps(s))
    assert type(again) is fz.uav.Scenario
    assert again.to_json() == s.to_json()
    assert again.duration == 12.5 and again.seed == 7 and again.name == s.name
    same_result(again.run(), s.run())
    for c in (copy.copy(s), copy.deepcopy(s)):
        assert c.to_json() == s.to_json()
        c.duration = 1.0
        assert s.duration == 12.5


@pytest.mark.parametrize("name", ["fig9a", "moving_crossing"])
def test_result_pickles_exactly(name):
    result = fz.uav.Scenario.load(fz.uav.scenario_path(name)).run()
    again = pickle.loads(pickle.dumps(result))
    assert type(again) is fz.uav.Result
    same_result(again, result)
    same_result(copy.deepcopy(result), result)
    same_result(copy.copy(result), result)


def test_result_of_another_avoider_keeps_its_numbers():
    """Pickling stores the numbers, not the recipe: a run with an avoider passed to run()
    comes back as flown, not as the scenario's own rulebase would fly it."""
    s = fz.uav.Scenario.load(fz.uav.scenario_path("fig9a"))
    mamdani = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance_mamdani.json")
    result = s.run(avoider=mamdani)
    same_result(pickle.loads(pickle.dumps(result)), result)


def test_decision_and_avoider_copy():
    avoider = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json", turn_gain=1.5)
    c = copy.deepcopy(avoider)
    assert c.params == avoider.params
    assert tuple(c.command(60.0, 0.3)) == tuple(avoider.command(60.0, 0.3))
    d = avoider.command(60.0, 0.3)
    assert tuple(copy.copy(d)) == tuple(d)
