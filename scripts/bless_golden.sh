#!/usr/bin/env bash
# Regenerates the golden result files of the regression suite (tests/golden/) and the verdicts
# they produce (tests/golden/verdicts.txt). This file is the one definition of how they are made:
# the ctest label `golden` calls it too (second form) and diffs its output against tests/golden.
#
#   scripts/bless_golden.sh                    rebuild formation-sim if needed (in $FORMATION_BUILD_DIR,
#                                              default build/), regenerate tests/golden/, show the
#                                              diff against the previous golden files
#   scripts/bless_golden.sh --exe EXE --out DIR
#                                              only generate the files into DIR with EXE (no build)
#
# Re-bless only after an intended change of numerical behaviour that you have reviewed with
# `formation-sim diff tests/golden/X.h5 new.h5` and `formation-sim compare new.h5` (docs/testing.md,
# "Golden regression"). Never to make a failing golden test pass without knowing why it failed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

# name | scenario | --set overrides (space separated). Seed pinned; noise-free = no leader noise.
cases=(
  "paper_straight_noise|scenarios/paper_straight.yaml|seed=1"
  "paper_straight_noise_free|scenarios/paper_straight.yaml|seed=1 sensors.leader_position_noise=0"
  "paper_turn_noise|scenarios/paper_turn.yaml|seed=1"
  "paper_turn_noise_free|scenarios/paper_turn.yaml|seed=1 sensors.leader_position_noise=0"
)

exe=""
out=""
while [ $# -gt 0 ]; do
  case $1 in
    --exe) exe=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "bless_golden.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

# generate EXE DIR: every case's result file and DIR/verdicts.txt ("name verdict", from compare).
generate() {
  local exe=$1 dir=$2 entry name scenario sets args verdict
  mkdir -p "$dir"
  case $exe in /*) ;; */*) exe="$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")" ;; esac
  rm -f "$dir"/*.h5 "$dir/verdicts.txt"
  ln -sfn "$root/scenarios" "$dir/scenarios"
  ln -sfn "$root/configs" "$dir/configs"
  : >"$dir/verdicts.txt.tmp"
  for entry in "${cases[@]}"; do
    IFS='|' read -r name scenario sets <<<"$entry"
    args=()
    for s in $sets; do args+=(--set "$s"); done
    # From inside DIR, the scenarios reached through links to the checkout, argv[0] the bare
    # program name: the command_line attribute names neither a temporary folder nor this machine.
    (cd "$dir" && exec -a formation-sim "$exe" run "$scenario" -o "$name.h5" --quiet "${args[@]}")
    verdict=$("$exe" compare "$dir/$name.h5" --json |
              /usr/bin/python3 -c 'import json, sys; v = json.load(sys.stdin)["verdict"]; print(v or "")')
    if [ -z "$verdict" ]; then echo "bless_golden.sh: no verdict for $name" >&2; exit 3; fi
    echo "$name $verdict" >>"$dir/verdicts.txt.tmp"
  done
  mv "$dir/verdicts.txt.tmp" "$dir/verdicts.txt"
  rm -f "$dir/scenarios" "$dir/configs"
}

if [ -n "$exe" ] || [ -n "$out" ]; then
  [ -n "$exe" ] && [ -n "$out" ] || { echo "bless_golden.sh: --exe and --out go together" >&2; exit 2; }
  generate "$exe" "$out"
  exit 0
fi

build_dir=${FORMATION_BUILD_DIR:-build}
case $build_dir in /*) ;; *) build_dir="$root/$build_dir" ;; esac
[ -f "$build_dir/CMakeCache.txt" ] || cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" --target formation-sim -j2
exe="$build_dir/apps/formation-sim/formation-sim"
golden="$root/tests/golden"
staging=$(mktemp -d "$golden/.bless.XXXXXX")
trap 'rm -rf "$staging"' EXIT
generate "$exe" "$staging"
for entry in "${cases[@]}"; do
  name=${entry%%|*}
  if [ -f "$golden/$name.h5" ]; then
    echo "== $name: changes against the previous golden file"
    "$exe" diff "$golden/$name.h5" "$staging/$name.h5" || true
  fi
done
echo "== verdicts"
cat "$staging/verdicts.txt"
for entry in "${cases[@]}"; do
  name=${entry%%|*}
  mv "$staging/$name.h5" "$golden/$name.h5"
done
mv "$staging/verdicts.txt" "$golden/verdicts.txt"
echo "blessed: ${#cases[@]} result files and verdicts.txt in tests/golden/"
