"""fuzzynav.Engine: loading, properties, evaluate, explain, membership, against hand values."""

import json
import math
import pickle

import numpy as np
import pytest

import fuzzynav as fz
from conftest import RULES_DIR


def ramp_engine(default=float("nan")):
    """x in [0, 10]; low = 1 - x/10, high = x/10; y = (0 low + 100 high) / (low + high) = 10 x."""
    return fz.Engine(fz.EngineSpec(
        "ramp",
        inputs=[fz.InputVariable("x", 0, 10, [fz.Term("low", "triangle", [0, 0, 10]),
                                              fz.Term("high", "triangle", [0, 10, 10])])],
        outputs=[fz.OutputVariable("y", 0, 100, [fz.Term("a", "constant", [0]),
                                                 fz.Term("b", "constant", [100])],
                                   defuzzifier="weighted-average", aggregation=None,
                                   default=default)],
        rule_blocks=[fz.RuleBlock(["if x is low then y is a", "if x is high then y is b"])]))


def test_version_and_names():
    assert fz.__version__ == "0.1.0" or fz.__version__.count(".") == 2
    assert "triangle" in fz.SHAPES and "gaussian-product" in fz.SHAPES
    assert "algebraic-product" in fz.TNORMS and "bounded-sum" in fz.SNORMS
    assert "weighted-average" in fz.DEFUZZIFIERS
    assert fz.FuzzyError.__module__ == "fuzzynav"
    assert issubclass(fz.FuzzyError, ValueError)


def test_load_properties(tipper):
    assert tipper.name == "tipper"
    assert tipper.input_names == ["service", "food"]
    assert tipper.output_names == ["tip", "tip_tsk"]
    service = tipper.inputs[0]
    assert service.name == "service" and service.range == (0.0, 10.0)
    assert [t.name for t in service.terms] == ["poor", "good", "excellent"]
    assert service.term("poor").shape == "trapezoid"
    assert tipper.outputs[0].defuzzifier == "centroid"
    assert "tipper" in repr(tipper) and "service, food -> tip, tip_tsk" in repr(tipper)


def test_load_accepts_pathlike_and_str(tipper):
    assert fz.Engine.load(str(RULES_DIR / "tipper.json")).spec == tipper.spec


def test_evaluate_forms_agree(tipper):
    a = tipper.evaluate(service=3, food=8)
    assert a == tipper.evaluate({"service": 3, "food": 8})
    assert a == tipper.evaluate([3, 8])
    assert a == tipper.evaluate({"service": 3}, food=8)
    assert set(a) == {"tip", "tip_tsk"}


@pytest.mark.parametrize("x", [0.0, 1.0, 2.5, 3.3, 7.0, 10.0])
def test_evaluate_hand_value(x):
    assert ramp_engine().evaluate(x=x)["y"] == pytest.approx(10.0 * x, abs=1e-12)


def test_nan_input_gives_default():
    assert math.isnan(ramp_engine().evaluate(x=float("nan"))["y"])
    assert ramp_engine(default=-1.0).evaluate(x=float("nan"))["y"] == -1.0


def test_mamdani_centroid_of_a_symmetric_set():
    # One rule, a symmetric consequent: the clipped set is symmetric about 5, its centroid is 5.
    engine = fz.Engine(fz.EngineSpec(
        "sym",
        inputs=[fz.InputVariable("u", 0, 1, [fz.Term("on", "ramp", [0, 1])])],
        outputs=[fz.OutputVariable("v", 0, 10, [fz.Term("mid", "triangle", [2, 5, 8])])],
        rule_blocks=[fz.RuleBlock(["if u is on then v is mid"])]))
    for u in (0.1, 0.5, 0.9, 1.0):
        assert engine.evaluate(u=u)["v"] == pytest.approx(5.0, abs=1e-12)
    assert math.isnan(engine.evaluate(u=0.0)["v"])  # nothing fires, no default


def test_explain_hand_values():
    why = ramp_engine().explain(x=2.5)
    assert why["inputs"] == {"x": 2.5}
    assert why["memberships"]["x"]["low"] == pytest.approx(0.75)
    assert why["memberships"]["x"]["high"] == pytest.approx(0.25)
    strengths = [r["strength"] for r in why["rules"]]
    assert strengths == pytest.approx([0.75, 0.25])
    assert why["rules"][0]["text"] == "if x is low then y is a"
    assert why["outputs"]["y"] == pytest.approx(25.0)
    degrees = {a["term"]: a["degree"] for a in why["sets"]["y"]["activated"]}
    assert degrees == pytest.approx({"a": 0.75, "b": 0.25})


def test_explain_sets_are_arrays(tipper):
    why = tipper.explain({"service": 3, "food": 8}, samples=51)
    s = why["sets"]["tip"]
    assert isinstance(s["x"], np.ndarray) and s["x"].shape == (51,)
    assert s["membership"].shape == (51,)
    assert why["outputs"] == tipper.evaluate(service=3, food=8)


def test_membership_against_formula(tipper):
    # service/good is triangle(2.5, 5, 7.5) in rules/tipper.json.
    x = np.linspace(-1, 11, 96)
    expected = np.clip(np.minimum((x - 2.5) / 2.5, (7.5 - x) / 2.5), 0, 1)
    np.testing.assert_allclose(tipper.membership("service", "good", x), expected, atol=1e-15)
    assert tipper.membership("service", "good", 5.0) == 1.0
    grid = x.reshape(8, 12)
    assert tipper.membership("service", "good", grid).shape == (8, 12)
    # An output's term: tip/average is triangle(10, 15, 20).
    assert tipper.membership("tip", "average", 12.5) == pytest.approx(0.5)
    t = fz.Term("t", "triangle", [0, 5, 10])
    assert t.membership(2.0) == pytest.approx(0.4)
    np.testing.assert_allclose(fz.membership(t, [2.0, 5.0, 9.0]), [0.4, 1.0, 0.2])


def test_json_round_trip(tipper):
    again = fz.Engine.from_json(tipper.to_json())
    assert again.spec == tipper.spec
    as_dict = json.loads(tipper.to_json())
    assert fz.Engine.from_json(as_dict).spec == tipper.spec
    assert fz.EngineSpec.from_json(as_dict) == tipper.spec


def test_save_and_load(tmp_path, tipper):
    path = tmp_path / "t.json"
    tipper.save(path)
    assert fz.Engine.load(path).spec == tipper.spec


def test_pickle(tipper):
    again = pickle.loads(pickle.dumps(tipper))
    assert again.spec == tipper.spec
    assert again.evaluate(service=1, food=2) == tipper.evaluate(service=1, food=2)


def test_spec_is_a_copy(tipper):
    spec = tipper.spec
    spec.name = "changed"
    assert tipper.name == "tipper"


def test_build_in_code_matches_json():
    spec = fz.EngineSpec(
        "dimmer",
        inputs=[fz.InputVariable("light", 0, 1, [fz.Term("dark", "ramp", [0.6, 0]),
                                                 fz.Term("bright", "ramp", [0.4, 1])])],
        outputs=[fz.OutputVariable("power", 0, 1, [fz.Term("low", "triangle", [0, 0.25, 0.5]),
                                                   fz.Term("high", "triangle", [0.5, 0.75, 1])])],
        rule_blocks=[fz.RuleBlock(["if light is dark then power is high",
                                   "if light is bright then power is low"],
                                  name="main", conjunction="minimum",
                                  activation=fz.Activation("general"))])
    spec.validate()
    engine = fz.Engine(spec)
    again = fz.Engine.from_json(engine.to_json())
    assert again.spec == spec
    # light = 0: only "dark" fires (degree 1): power is the centroid of high = 0.75.
    assert engine.evaluate(light=0.0)["power"] == pytest.approx(0.75, abs=1e-12)


def test_rule_table_in_code():
    table = fz.RuleTable("a", "b", "o", ["lo", "hi"], ["lo", "hi"],
                         [["z", "z"], ["z", "one"]])
    assert table.to_rules()[3] == "if a is hi and b is hi then o is one"
    lohi = [fz.Term("lo", "ramp", [1, 0]), fz.Term("hi", "ramp", [0, 1])]
    engine = fz.Engine(fz.EngineSpec(
        "table",
        inputs=[fz.InputVariable("a", 0, 1, lohi), fz.InputVariable("b", 0, 1, lohi)],
        outputs=[fz.OutputVariable("o", 0, 1, [fz.Term("z", "constant", [0]),
                                               fz.Term("one", "constant", [1])],
                                   defuzzifier="weighted-average", aggregation=None)],
        rule_blocks=[fz.RuleBlock(tables=[table])]))
    # a = b = 0.5: four rules at strength min(0.5, 0.5) = 0.5; o = (0 * 3 + 1) * 0.5 / 2 = 0.25.
    assert engine.evaluate(a=0.5, b=0.5)["o"] == pytest.approx(0.25)


def test_setters_use_rulebase_names():
    out = fz.OutputVariable("o", 0, 1)
    out.defuzzifier = "bisector"
    out.aggregation = None
    assert out.defuzzifier == "bisector" and out.aggregation is None
    block = fz.RuleBlock()
    block.implication = "algebraic-product"
    assert block.implication == "algebraic-product"


def test_foreign_formats_round_trip(tipper, tmp_path):
    assert fz.FORMATS == ("json", "fll", "fis", "fcl")
    fll = tipper.to_string("fll")
    assert fll.startswith("Engine: tipper")
    again = fz.Engine.parse(fll, "fll", exact=True)
    assert again.input_names == tipper.input_names
    path = tmp_path / "tipper.fll"
    tipper.save(path)
    assert path.read_text() == fll
    loaded = fz.Engine.load(path, exact=True)
    assert loaded.evaluate(service=3, food=8)["tip"] == pytest.approx(
        tipper.evaluate(service=3, food=8)["tip"], abs=1e-9)
    assert fz.Engine.load(path).spec.compatibility == "fuzzylite"
    assert fz.Engine.load(path, exact=True).spec.compatibility == "exact"
    assert fz.Engine.parse(tipper.to_string(), "json").spec == tipper.spec


def test_function_term():
    t = fz.Term("sq", "function", expression="x * x / 100")
    assert t.expression == "x * x / 100"
    assert "function" in fz.SHAPES
