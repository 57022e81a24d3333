#!/usr/bin/env bash
# Checks that every C/C++ file of the repository is formatted by clang-format (.clang-format at
# the top): `clang-format --dry-run --Werror` on each tracked file (git ls-files; a find outside
# build/, out/ and .git when the tree is not a git checkout). Fails naming the files that
# differ, and fails when clang-format is missing (scripts/install-deps.sh installs it).
#
#   scripts/check-format.sh          check (ctest runs this as format.clang_format)
#   scripts/check-format.sh --fix    reformat those files in place (clang-format -i)
#
# CLANG_FORMAT names another clang-format binary. A directory whose own .clang-format says
# `DisableFormat: true` is left alone (clang-format itself honours it).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
cd "$root"

fix=0
for arg in "$@"; do
  case "$arg" in
    --fix) fix=1 ;;
    -h|--help)
      sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0 ;;
    *)
      echo "check-format.sh: unknown argument '$arg' (usage: scripts/check-format.sh [--fix])" >&2
      exit 2 ;;
  esac
done

clang_format="${CLANG_FORMAT:-clang-format}"
if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "check-format.sh: '$clang_format' not found; scripts/install-deps.sh installs it" \
       "(Debian package clang-format), or set CLANG_FORMAT" >&2
  exit 1
fi

patterns=('*.c' '*.cc' '*.cpp' '*.cxx' '*.h' '*.hh' '*.hpp' '*.hxx' '*.inl' '*.ipp')
files=()
if [ "$(git rev-parse --show-toplevel 2>/dev/null || true)" = "$root" ]; then
  source_of_list="git ls-files"
  while IFS= read -r -d '' f; do
    [ -f "$f" ] && files+=("$f")   # a file deleted but not yet committed is not checked
  done < <(git ls-files -z -- "${patterns[@]}")
else
  source_of_list="find (not a git checkout)"
  name_args=()
  for p in "${patterns[@]}"; do
    name_args+=(${name_args[@]:+-o} -name "$p")
  done
  while IFS= read -r -d '' f; do
    files+=("${f#./}")
  done < <(find . \( -path ./build -o -path ./out -o -path ./.git \) -prune -o \
                  -type f \( "${name_args[@]}" \) -print0 | sort -z)
fi

if [ ${#files[@]} -eq 0 ]; then
  echo "check-format.sh: no C/C++ files found by $source_of_list in $root" >&2
  exit 1
fi

version="$("$clang_format" --version)"
if [ "$fix" -eq 1 ]; then
  "$clang_format" -i -- "${files[@]}"
  echo "check-format.sh: formatted ${#files[@]} files with $version"
  exit 0
fi

# One clang-format for every file (one per file is 40x slower); the files that differ are
# read back from its diagnostics (FILE:LINE:COLUMN: error: ...).
status=0
report="$("$clang_format" --dry-run --Werror -- "${files[@]}" 2>&1)" || status=$?
bad=()
if [ "$status" -ne 0 ]; then
  while IFS= read -r f; do
    bad+=("$f")
  done < <(printf '%s\n' "$report" | sed -nE 's/^(.+):[0-9]+:[0-9]+: (error|warning): .*/\1/p' |
           sort -u)
  if [ ${#bad[@]} -eq 0 ]; then
    echo "check-format.sh: $clang_format failed (exit $status) without naming a file:" >&2
    printf '%s\n' "$report" | head -n 30 >&2
    exit 1
  fi
fi

if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format.sh: ${#bad[@]} of ${#files[@]} C/C++ files are not clang-format clean" \
       "($version):"
  printf '  %s\n' "${bad[@]}"
  echo
  echo "What clang-format reports (the first 30 lines):"
  printf '%s\n' "$report" | head -n 30
  echo
  echo "Fix: scripts/check-format.sh --fix, or clang-format -i on the files above."
  exit 1
fi
echo "check-format.sh: all ${#files[@]} C/C++ files ($source_of_list) are clang-format clean" \
     "($version)"
