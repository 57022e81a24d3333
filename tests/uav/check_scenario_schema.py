"""uav/scenario.schema.json: it is a valid draft 2020-12 schema, every shipped scenario
validates against it, and documents the loader rejects (tests/uav/test_scenario.cpp) are
rejected by the schema too. Run by ctest: check_scenario_schema.py SCHEMA SCENARIO_DIR."""

import copy
import glob
import json
import os
import sys

import jsonschema

schema_path, scenario_dir = sys.argv[1], sys.argv[2]
with open(schema_path) as f:
    schema = json.load(f)
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

failures = []
files = sorted(glob.glob(os.path.join(scenario_dir, "*.json")))
if len(files) < 8:
    failures.append(f"only {len(files)} scenarios in {scenario_dir}")
for path in files:
    with open(path) as f:
        doc = json.load(f)
    errors = [e.message for e in validator.iter_errors(doc)]
    if errors:
        failures.append(f"{path}: {errors}")

with open(os.path.join(scenario_dir, "fig9a.json")) as f:
    base = json.load(f)


def mutated(edit):
    doc = copy.deepcopy(base)
    edit(doc)
    return doc


invalid = {
    "unknown key": mutated(lambda d: d.update(bogus=1)),
    "negative radius": mutated(lambda d: d["obstacles"].append({"shape": {"radius": -3}, "position": [0, 0]})),
    "unknown model": mutated(lambda d: d["vehicle"].update(model="bicycle")),
    "missing duration": mutated(lambda d: d.pop("duration")),
    "step too large": mutated(lambda d: d.update(step=2)),
    "line with 3 points": mutated(lambda d: d["path"].update(points=[[0, 0], [1, 0], [2, 0]])),
    "unknown motion": mutated(lambda d: d["obstacles"].append(
        {"shape": {"radius": 3}, "position": [0, 0], "motion": {"type": "teleport"}})),
}
for what, doc in invalid.items():
    if validator.is_valid(doc):
        failures.append(f"schema accepts an invalid scenario: {what}")

for f in failures:
    print("FAIL:", f)
print(f"{len(files)} scenarios validated; {'FAILED' if failures else 'passed'}")
sys.exit(1 if failures else 0)
