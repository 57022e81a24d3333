"""evaluate_batch: the same numbers as `fuzzy eval --csv` (the C++ CLI) and as evaluate()."""

import io
import math
import subprocess

import numpy as np
import pytest

import fuzzynav as fz
from conftest import RULES_DIR, SOURCE_DIR

RULEBASES = sorted(p for p in RULES_DIR.glob("*.json") if p.name != "rulebase.schema.json")
# Foreign formats too: the CLI and Engine.load read them through the same fuzzy::load.
RULEBASES += [SOURCE_DIR / "tests" / "cli" / "data" / n for n in ("ramp.fll",)]
SEED = 20261214


def random_inputs(engine, n, seed=SEED):
    """n rows over each input's range widened by 10% each side, plus NaN and the range ends."""
    rng = np.random.default_rng(seed)
    columns = []
    for v in engine.inputs:
        span = v.max - v.min
        columns.append(rng.uniform(v.min - 0.1 * span, v.max + 0.1 * span, n))
    x = np.column_stack(columns)
    x[0, :] = [v.min for v in engine.inputs]
    x[1, :] = [v.max for v in engine.inputs]
    x[2, 0] = np.nan
    return x


def same(a, b):
    """Bitwise-equal doubles, NaN equal to NaN."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def test_there_are_rulebases():
    assert len(RULEBASES) >= 5


@pytest.mark.parametrize("path", RULEBASES, ids=lambda p: p.stem)
def test_parity_with_cli(cli, path):
    engine = fz.Engine.load(path)
    x = random_inputs(engine, 300)
    csv = io.StringIO()
    csv.write(",".join(engine.input_names) + "\n")
    for row in x:
        csv.write(",".join(repr(float(v)) for v in row) + "\n")
    run = subprocess.run([str(cli), "eval", str(path), "--csv"], input=csv.getvalue(),
                         capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.strip().split("\n")
    assert lines[0].split(",") == engine.input_names + engine.output_names
    table = np.array([[float(f) for f in line.split(",")] for line in lines[1:]])
    k = len(engine.input_names)
    assert same(table[:, :k], x)
    expected = table[:, k:]
    assert same(engine.evaluate_batch(x), expected)
    assert same(engine.evaluate_batch(x, threads=2), expected)
    as_dict = engine.evaluate_batch({n: x[:, i] for i, n in enumerate(engine.input_names)})
    assert list(as_dict) == engine.output_names
    for j, name in enumerate(engine.output_names):
        assert same(as_dict[name], expected[:, j])


@pytest.mark.parametrize("path", RULEBASES, ids=lambda p: p.stem)
def test_batch_equals_scalar(path):
    engine = fz.Engine.load(path)
    x = random_inputs(engine, 200, seed=SEED + 1)
    batch = engine.evaluate_batch(x)
    assert batch.shape == (200, len(engine.output_names))
    for i, row in enumerate(x):
        got = engine.evaluate(dict(zip(engine.input_names, row.tolist())))
        assert same([got[n] for n in engine.output_names], batch[i])


def test_input_layouts_agree(tipper):
    x = random_inputs(tipper, 500)
    expected = tipper.evaluate_batch(x)
    assert same(tipper.evaluate_batch(np.asfortranarray(x)), expected)
    assert same(tipper.evaluate_batch(x.tolist()), expected)
    assert same(tipper.evaluate_batch(x.astype(np.float32).astype(np.float64)),
                tipper.evaluate_batch(x.astype(np.float32)))
    strided = np.zeros((500, 4))
    strided[:, ::2] = x
    assert same(tipper.evaluate_batch(strided[:, ::2]), expected)
    assert same(tipper.evaluate_batch(x, threads=0), expected)


def test_empty_and_one_input_batches(tipper):
    assert tipper.evaluate_batch(np.zeros((0, 2))).shape == (0, 2)
    dimmer = fz.Engine.load(RULES_DIR / "dimmer.json")
    one = dimmer.evaluate_batch(np.array([0.1, 0.5, 0.9]))
    assert one.shape == (3, len(dimmer.output_names))
    name = dimmer.input_names[0]
    assert math.isclose(one[1, 0], dimmer.evaluate({name: 0.5})[dimmer.output_names[0]])
