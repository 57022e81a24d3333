#!/usr/bin/env bash
# Builds fuzzynav and runs every test through ctest (C++ unit tests, CLI tests, the
# install consumer, ...).
#
#   scripts/test.sh              the `release` preset (build/release)
#   scripts/test.sh --sanitize   the `asan` preset: AddressSanitizer + UBSan (build/asan)
#   scripts/test.sh --tsan       the `tsan` preset: ThreadSanitizer on the tests that share
#                                one Engine across threads and the batch (build/tsan)
#
# FUZZYNAV_JOBS sets the build and test parallelism (default 2).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

preset=release
for arg in "$@"; do
  case "$arg" in
    --sanitize) preset=asan ;;
    --tsan) preset=tsan ;;
    -h|--help)
      sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0 ;;
    *)
      echo "test.sh: unknown argument '$arg' (usage: scripts/test.sh [--sanitize | --tsan])" >&2
      exit 2 ;;
  esac
done
jobs="${FUZZYNAV_JOBS:-2}"

banner() {
  printf '\n==== %s ====\n\n' "$*"
}

banner "dependencies"
scripts/install-deps.sh

banner "configure (preset ${preset})"
cmake --preset "$preset"

banner "build (preset ${preset})"
cmake --build --preset "$preset" -j"$jobs"

banner "test (preset ${preset})"
ctest --preset "$preset" -j"$jobs"

banner "all tests passed (preset ${preset})"
