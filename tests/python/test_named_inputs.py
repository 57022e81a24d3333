"""Inputs by name (issue #18, defects 1-3): pandas columns and Series matched by label, values
that are not numbers rejected with the input and the value named, input names that clash
with parameter names."""

import subprocess

import numpy as np
import pandas as pd
import pytest

import fuzzynav as fz
from conftest import RULES_DIR


@pytest.fixture(scope="module")
def golden(cli):
    """tip and tip_tsk for (service, food) rows, from the C++ CLI (`fuzzy eval --csv`)."""
    def run(rows):
        csv = "service,food\n" + "".join(f"{s!r},{f!r}\n" for s, f in rows)
        out = subprocess.run([str(cli), "eval", str(RULES_DIR / "tipper.json"), "--csv"],
                             input=csv, capture_output=True, text=True, check=True).stdout
        lines = out.strip().split("\n")
        assert lines[0] == "service,food,tip,tip_tsk"
        return np.array([[float(v) for v in line.split(",")[2:]] for line in lines[1:]])
    return run


ROWS = [(3.0, 8.0), (9.0, 2.0), (1.0, 1.0), (7.5, 6.0)]


def frame(columns, index=None):
    """ROWS as a DataFrame with `columns` in the given order."""
    data = {"service": [r[0] for r in ROWS], "food": [r[1] for r in ROWS]}
    return pd.DataFrame({c: data[c] for c in columns}, index=index)


def test_golden_is_what_the_issue_says(golden):
    # service=3, food=8 -> tip 13.99 (the issue's value), not 25 (food and service swapped).
    assert golden([(3.0, 8.0)])[0, 0] == pytest.approx(13.99, abs=0.005)
    assert golden([(8.0, 3.0)])[0, 0] != pytest.approx(13.99, abs=0.5)


@pytest.mark.parametrize("columns", [["food", "service"], ["service", "food"]])
def test_dataframe_columns_are_matched_by_label(tipper, golden, columns):
    index = pd.Index(["a", "b", "c", "d"], name="table")
    df = frame(columns, index=index)
    out = tipper.evaluate_batch(df)
    assert isinstance(out, pd.DataFrame)
    assert list(out.columns) == tipper.output_names
    assert out.index.equals(index)
    expected = golden(ROWS)
    np.testing.assert_array_equal(out.to_numpy(), expected)
    np.testing.assert_array_equal(tipper.evaluate_batch(df, threads=2).to_numpy(), expected)


def test_dataframe_view_of_columns_the_issue_reported(tipper, golden):
    df = frame(["service", "food"])
    out = tipper.evaluate_batch(df[["food", "service"]])
    assert out["tip"].iloc[0] == golden([(3.0, 8.0)])[0, 0]
    assert out["tip"].iloc[0] == pytest.approx(13.99, abs=0.005)


def test_series_is_matched_by_index(tipper, golden):
    df = frame(["food", "service"])
    expected = golden(ROWS)
    for i in range(len(ROWS)):
        row = df.iloc[i]
        assert list(row.index) == ["food", "service"]
        got = tipper.evaluate(row)
        assert [got["tip"], got["tip_tsk"]] == list(expected[i])
        assert tipper.explain(row)["outputs"] == got
    # A Series built by hand, and a Series of object dtype.
    s = pd.Series({"food": 8, "service": 3})
    assert tipper.evaluate(s)["tip"] == expected[0, 0]
    assert tipper.evaluate(s.astype(object))["tip"] == expected[0, 0]


def test_plain_arrays_keep_input_order(tipper, golden):
    x = np.array(ROWS)  # columns service, food = tipper.input_names
    assert tipper.input_names == ["service", "food"]
    np.testing.assert_array_equal(tipper.evaluate_batch(x), golden(ROWS))
    assert tipper.evaluate([3.0, 8.0])["tip"] == golden(ROWS[:1])[0, 0]
    assert tipper.evaluate(np.array([3.0, 8.0]))["tip"] == golden(ROWS[:1])[0, 0]


def test_dataframe_and_series_name_errors(tipper):
    with pytest.raises(fz.FuzzyError, match=r"^evaluate_batch: missing input 'food'$"):
        tipper.evaluate_batch(frame(["service"]))
    extra = frame(["food", "service"]).assign(soup=1.0)
    with pytest.raises(fz.FuzzyError,
                       match=r"^evaluate_batch: unknown input 'soup' \(inputs: service, food\)"):
        tipper.evaluate_batch(extra)
    twice = pd.DataFrame([[1.0, 2.0, 3.0]], columns=["food", "service", "food"])
    with pytest.raises(fz.FuzzyError,
                       match=r"^evaluate_batch: input 'food' given more than once$"):
        tipper.evaluate_batch(twice)
    with pytest.raises(fz.FuzzyError, match=r"^evaluate_batch: input names must be str, got 0"):
        tipper.evaluate_batch(pd.DataFrame(np.array(ROWS)))
    with pytest.raises(fz.FuzzyError, match=r"^evaluate: missing input 'food'$"):
        tipper.evaluate(pd.Series({"service": 3.0}))
    with pytest.raises(fz.FuzzyError, match=r"^evaluate: unknown input 'soup'"):
        tipper.evaluate(pd.Series({"service": 3.0, "food": 1.0, "soup": 2.0}))
    with pytest.raises(fz.FuzzyError, match=r"^evaluate: input 'food' given more than once$"):
        tipper.evaluate(pd.Series({"service": 3.0, "food": 1.0}), food=2.0)
    with pytest.raises(fz.FuzzyError, match=r"^evaluate: got a table"):
        tipper.evaluate(frame(["service", "food"]))
    with pytest.raises(fz.FuzzyError, match=r"^evaluate_batch: got a Series"):
        tipper.evaluate_batch(frame(["service", "food"]).iloc[0])


def test_dict_of_columns_still_returns_a_dict(tipper, golden):
    out = tipper.evaluate_batch({"food": np.array([8.0]), "service": np.array([3.0])})
    assert isinstance(out, dict) and list(out) == ["tip", "tip_tsk"]
    assert out["tip"][0] == golden(ROWS[:1])[0, 0]


# ---------------------------------------------------------------- values that are not numbers

@pytest.mark.parametrize("value, shown", [
    ("3", r"'3' \(str\)"),
    (None, r"None \(NoneType\)"),
    (np.ones(3), r"array\(\[1\., 1\., 1\.\]\) \(ndarray\)"),
    ([3.0], r"\[3\.0\] \(list\)"),
    (b"3", r"b'3' \(bytes\)"),
])
def test_non_numbers_name_the_input_and_the_value(tipper, value, shown):
    pattern = r"^evaluate: input 'service' must be a number, got " + shown + "$"
    with pytest.raises(fz.FuzzyError, match=pattern):
        tipper.evaluate(service=value, food=8)
    with pytest.raises(fz.FuzzyError, match=pattern):
        tipper.evaluate({"service": value, "food": 8})
    with pytest.raises(fz.FuzzyError, match=pattern):
        tipper.evaluate([value, 8])
    with pytest.raises(fz.FuzzyError, match=pattern.replace("evaluate", "explain")):
        tipper.explain(service=value, food=8)


def test_numbers_of_every_kind_are_accepted(tipper):
    expected = tipper.evaluate(service=3.0, food=8.0)
    for service in (3, np.float32(3), np.int64(3), np.array(3.0), True * 3):
        assert tipper.evaluate(service=service, food=8) == expected


def test_non_numbers_in_batches(tipper):
    with pytest.raises(fz.FuzzyError,
                       match=r"^evaluate_batch: input 'service' must be a number, got None"):
        tipper.evaluate_batch({"service": [1.0, None], "food": [1.0, 2.0]})
    # A text column of a DataFrame is an object array: its first bad element is named.
    with pytest.raises(fz.FuzzyError,
                       match=r"^evaluate_batch: input 'food' must be a number, got '8' \(str\)$"):
        tipper.evaluate_batch(pd.DataFrame({"service": [3.0], "food": ["8"]}))
    with pytest.raises(fz.FuzzyError,
                       match=r"^evaluate_batch: input 'food' must be numbers, got an array of "
                             r"dtype <U1, first '8' \(str_\)$"):
        tipper.evaluate_batch({"service": [3.0], "food": np.array(["8"])})
    with pytest.raises(fz.FuzzyError, match=r"^evaluate_batch: input 'food' must be numbers"):
        tipper.evaluate_batch({"service": [3.0], "food": "8"})
    with pytest.raises(fz.FuzzyError, match=r"^evaluate_batch: the inputs must be numbers"):
        tipper.evaluate_batch([["3", "8"]])
    with pytest.raises(fz.FuzzyError, match=r"^evaluate_batch: the inputs must be a number, got"):
        tipper.evaluate_batch(np.array([[3.0, None]], dtype=object))
    # Object arrays of numbers are fine, and equal to the float ones.
    x = np.array(ROWS)
    np.testing.assert_array_equal(tipper.evaluate_batch(x.astype(object)),
                                  tipper.evaluate_batch(x))


def test_avoider_non_numbers_and_shapes():
    avoider = fz.uav.Avoider.load(RULES_DIR / "uav_avoidance.json")
    with pytest.raises(fz.FuzzyError,
                       match=r"^command_batch: d of shape \(3,\) and alpha of shape \(4,\) do not "
                             r"broadcast together$"):
        avoider.command_batch(np.ones(3), np.ones(4))
    with pytest.raises(fz.FuzzyError, match=r"^command_batch: input 'alpha' must be numbers"):
        avoider.command_batch(np.ones(3), "x")
    with pytest.raises(fz.FuzzyError,
                       match=r"^command: input 'd' must be a number, got '60' \(str\)$"):
        avoider.command("60", 0.3)
    with pytest.raises(fz.FuzzyError, match=r"^command: input 'alpha' must be a number, got None"):
        avoider.command(60.0, None)
    speed, turn = avoider.command_batch([20.0, 60.0], 0.3)
    assert (speed[1], turn[1]) == tuple(avoider.command(60, 0.3))


# -------------------------------------------------------- names that clash with parameters

def clash_engine():
    """Inputs called `inputs` and `samples`; out = the weighted average of 0 and 10 with
    weights 1 - inputs and samples: hand values below."""
    terms = [fz.Term("lo", "triangle", [0, 0, 1]), fz.Term("hi", "triangle", [0, 1, 1])]
    return fz.Engine(fz.EngineSpec(
        "clash",
        inputs=[fz.InputVariable("inputs", 0, 1, terms), fz.InputVariable("samples", 0, 1, terms)],
        outputs=[fz.OutputVariable("out", 0, 10, [fz.Term("zero", "constant", [0]),
                                                  fz.Term("ten", "constant", [10])],
                                   defuzzifier="weighted-average", aggregation=None)],
        rule_blocks=[fz.RuleBlock(["if inputs is lo then out is zero",
                                   "if samples is hi then out is ten"])]))


def test_inputs_named_like_parameters_by_keyword():
    e = clash_engine()
    # inputs=0.5: lo = 0.5; samples=0.25: hi = 0.25 -> out = (0 * 0.5 + 10 * 0.25) / 0.75.
    expected = 10 * 0.25 / 0.75
    assert e.evaluate(inputs=0.5, samples=0.25)["out"] == pytest.approx(expected, abs=1e-12)
    assert e.evaluate({"inputs": 0.5}, samples=0.25) == e.evaluate(inputs=0.5, samples=0.25)
    assert e.evaluate([0.5, 0.25]) == e.evaluate(inputs=0.5, samples=0.25)
    why = e.explain(inputs=0.5, samples=0.25)
    assert why["inputs"] == {"inputs": 0.5, "samples": 0.25}
    assert why["outputs"]["out"] == pytest.approx(expected, abs=1e-12)
    # The same names in **kwargs and positional arguments at once.
    assert e.evaluate({"samples": 0.25}, inputs=0.5) == e.evaluate(inputs=0.5, samples=0.25)
    assert e.explain({"samples": 0.25}, 11, inputs=0.5)["inputs"] == why["inputs"]
    # The number of points is then given positionally.
    assert e.explain(None, 11, inputs=0.5, samples=0.25)["outputs"] == why["outputs"]
    out = e.evaluate_batch({"inputs": [0.5], "samples": [0.25]})
    assert out["out"][0] == e.evaluate(inputs=0.5, samples=0.25)["out"]
    with pytest.raises(fz.FuzzyError, match=r"^evaluate: missing input 'samples'$"):
        e.evaluate(inputs=0.5)


def test_samples_keyword_still_counts_points_when_no_input_has_that_name(tipper):
    assert len(tipper.explain({"service": 3, "food": 8}, 11)["sets"]["tip"]["x"]) == 11
    assert len(tipper.explain({"service": 3, "food": 8}, samples=21)["sets"]["tip"]["x"]) == 21
    assert len(tipper.explain(service=3, food=8, samples=31)["sets"]["tip"]["x"]) == 31


def test_membership_takes_numbers_only(tipper):
    """Text is not parsed into numbers (numpy would read "3" as 3.0)."""
    with pytest.raises(fz.FuzzyError, match=r"^membership: input 'x' must be numbers, got '3'"):
        tipper.membership("service", "good", "3")
    with pytest.raises(fz.FuzzyError, match=r"^membership: input 'x' must be numbers"):
        fz.Term("t", "triangle", [0, 5, 10]).membership(np.array(["3"]))
    with pytest.raises(fz.FuzzyError, match=r"^membership: input 'x' must be a number, got None"):
        fz.membership(tipper.inputs[0].terms[1], [1.0, None])
    assert tipper.membership("service", "good", np.array([5, 10])).tolist() == [1.0, 0.0]
