#!/usr/bin/env bash
# Builds fuzzynav (Release) and runs the main job: the paper's UAV, flying every shipped
# scenario in uav/scenarios/ (Figure 9 (a)-(e), a crossing obstacle, a hostile pursuer, a
# field of obstacles) with `uav-sim`, into out/: per scenario out/NAME/{trajectory.csv,
# metrics.json, figure.svg, replay.html (the interactive replay)}, the avoider's control
# surfaces, and out/index.html, one page with every figure, links to the replays and the
# metrics table (also printed here). Then a short tour of the `fuzzy` CLI
# on the example rulebases (check, eval, eval --csv, explain).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

jobs="${FUZZYNAV_JOBS:-2}"

banner() {
  printf '\n==== %s ====\n\n' "$*"
}
# fz ARGS...: shows and runs `fuzzy ARGS...` (the CLI built in build/release).
fz() {
  printf '$ fuzzy %s\n' "$*"
  "$fuzzy" "$@"
  echo
}

banner "dependencies"
scripts/install-deps.sh

banner "configure and build (preset release): the two CLIs the demo runs"
cmake --preset release
# Only what the demo needs: the tests (scripts/test.sh) take most of a full build.
cmake --build --preset release -j"$jobs" --target fuzzy_cli uav_sim

fuzzy=build/release/fuzzy/tools/fuzzy
uav_sim=build/release/uav/tools/uav-sim

banner "fuzzy surface: the avoider's control surfaces as SVG in out/"
mkdir -p out
for output in v dtheta; do
  fz surface rules/uav_avoidance.json --x d --y alpha --output "$output" \
    --svg "out/uav_avoidance_${output}.svg"
done

banner "uav-sim: every scenario in uav/scenarios/ into out/"
scenarios=(uav/scenarios/*.json)
printf '$ uav-sim %s --out out --figure ... --caption ... --check\n\n' "${scenarios[*]}"
uav_status=0
"$uav_sim" "${scenarios[@]}" --out out --check \
  --figure uav_avoidance_v.svg --caption "Table 1 as a surface: the speed v (ft/s) the \
avoider's rules command for an obstacle point at distance d (ft) and bearing alpha (rad, \
+ left of the course); 60 ft/s is the cruise speed, the slow-downs are near and ahead." \
  --figure uav_avoidance_dtheta.svg --caption "Table 2 as a surface: the heading change \
dtheta (rad, + left) the rules command for the same d and alpha, before the turn gain; an \
obstacle ahead on the left (alpha > 0) turns the UAV right, on the right turns it left." ||
  uav_status=$?
echo
echo "figures: out/NAME/figure.svg; interactive replays: out/NAME/replay.html; everything on one page: out/index.html"

banner "fuzzy check: every rulebase in rules/"
shopt -s nullglob
for rulebase in rules/*.json; do
  [ "$(basename "$rulebase")" = rulebase.schema.json ] && continue
  fz check "$rulebase"
done

if [ -f rules/tipper.json ]; then
  banner "fuzzy eval / explain / surface: rules/tipper.json"
  fz surface rules/tipper.json --x service --y food --output tip --svg out/tipper_tip.svg
  fz eval rules/tipper.json service=3 food=8
  fz eval rules/tipper.json service=9.5 food=2
  fz explain rules/tipper.json service=3 food=8
  echo '$ fuzzy eval rules/tipper.json --csv   (a 3 x 3 grid on stdin)'
  printf 'service,food\n0,0\n0,5\n0,10\n5,0\n5,5\n5,10\n10,0\n10,5\n10,10\n' |
    "$fuzzy" eval rules/tipper.json --csv
  echo
fi

if [ -f rules/dimmer.json ]; then
  banner "fuzzy eval / explain: rules/dimmer.json"
  for ambient in 0 0.2 0.5 0.8 1.3; do
    fz eval rules/dimmer.json ambient="$ambient"
  done
  fz explain rules/dimmer.json ambient=0.3
fi

banner "demo done"
# The pass rule of `uav-sim --check`: no collision, clearance kept, arrived, rejoined.
passed=$(/usr/bin/python3 - "${scenarios[@]}" <<'PY'
import json, pathlib, sys
ok = 0
for scenario in sys.argv[1:]:
    metrics = pathlib.Path("out") / pathlib.Path(scenario).stem / "metrics.json"
    if metrics.is_file():
        m = json.loads(metrics.read_text())
        ok += (not m["collision"]) and m["clearance_ok"] and m["arrived"] and m["rejoined"]
print(ok)
PY
)
echo "${passed}/${#scenarios[@]} scenarios passed --check; open out/index.html"
exit "$uav_status"
