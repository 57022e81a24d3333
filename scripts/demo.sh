#!/usr/bin/env bash
# Builds fuzzynav (Release) and shows the `fuzzy` CLI on the example rulebases:
# `fuzzy check` on every rules/*.json, then `fuzzy eval`, `fuzzy eval --csv` and
# `fuzzy explain` on a few of them with sample inputs, and `fuzzy surface` SVGs in out/.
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

banner "configure and build (preset release)"
cmake --preset release
cmake --build --preset release -j"$jobs"

fuzzy=build/release/fuzzy/tools/fuzzy

banner "fuzzy check: every rulebase in rules/"
shopt -s nullglob
for rulebase in rules/*.json; do
  [ "$(basename "$rulebase")" = rulebase.schema.json ] && continue
  fz check "$rulebase"
done

if [ -f rules/tipper.json ]; then
  banner "fuzzy eval / explain: rules/tipper.json"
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

banner "fuzzy surface: control surfaces as SVG in out/"
mkdir -p out
fz surface rules/tipper.json --x service --y food --output tip --svg out/tipper_tip.svg
for output in v dtheta; do
  fz surface rules/uav_avoidance.json --x d --y alpha --output "$output" \
    --svg "out/uav_avoidance_${output}.svg"
done

banner "demo done"
