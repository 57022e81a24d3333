"""The Python twin of examples/tipper.cpp: the tipper rulebase, an engine built in code, a batch.

Run by the tests (ctest -R example_py_tipper); exit status 1 if a check fails.
Usage: python3 examples/tipper.py [RULEBASE]
"""

import sys

import numpy as np

import fuzzynav as fz


def main() -> int:
    path = sys.argv[1] if len(sys.argv) > 1 else fz.data_path("rules", "tipper.json")
    # 1. From a rulebase file (.json .fll .fis .fcl): loaded, validated and compiled once.
    tipper = fz.Engine.load(path)
    tip = tipper.evaluate(service=3, food=8)
    print(f"service=3 food=8 -> tip={tip['tip']:.6f} tip_tsk={tip['tip_tsk']:.6f}")

    # 2. Built in code: one input, one Mamdani output, two rules.
    spec = fz.EngineSpec(
        "heater",
        inputs=[fz.InputVariable("temp", 0, 30, [fz.Term("cold", "ramp", [20, 5]),
                                                 fz.Term("warm", "ramp", [10, 25])])],
        outputs=[fz.OutputVariable("power", 0, 100,
                                   [fz.Term("low", "triangle", [0, 0, 50]),
                                    fz.Term("high", "triangle", [50, 100, 100])])],
        rule_blocks=[fz.RuleBlock(["if temp is cold then power is high",
                                   "if temp is warm then power is low"])])
    heater = fz.Engine(spec)

    # 3. Batch: rows are samples; two threads share the one immutable engine.
    temps = np.array([[5.0], [15.0], [25.0]])
    power = heater.evaluate_batch(temps, threads=2)
    for t, p in zip(temps[:, 0], power[:, 0]):
        print(f"temp={t:4.1f} -> power={p:.6f}")
    # Symmetric rules around 15 degrees: both fire at 1/3, the centroid is 50.
    return 0 if abs(power[1, 0] - 50.0) < 1e-9 and np.isfinite(tip["tip"]) else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except fz.FuzzyError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)
