#!/usr/bin/env bash
# scripts/demo ends with the statistical answer: its Monte Carlo part (--monte-carlo-only, the
# same lines the whole demo ends with) run with the formation-sim just built into a temporary
# folder; the last three lines are the three scenarios' verdicts, in order, each the verdict
# `compare --json` gives on the file the demo wrote, and the Monte Carlo figures exist.
# Usage: demo_test.sh FORMATION_SIM SOURCE_DIR
set -uo pipefail
exe=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
source "$src/tests/cli_checks.sh"  # passed/failed, ok, bad, expect_exit, expect_grep
expect_exit 0 "scripts/demo --monte-carlo-only" -- env FORMATION_SIM="$exe" FORMATION_RESULTS="$tmp/results" \
  bash "$src/scripts/demo" --monte-carlo-only
tail -n 3 out.txt >last3.txt
cat last3.txt
i=0
for name in paper_straight_mc paper_turn_mc lateral_map_mc; do
  i=$((i + 1))
  line=$(sed -n "${i}p" last3.txt)
  want=$("$exe" compare "results/$name.h5" --json |
         /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["monte_carlo"]["pairs"][0]["verdict"])')
  case $line in
    "$name: verdict (mmpc vs smpc): $want ("*) ok "line $i: $name's verdict '$want'" ;;
    *) bad "line $i: '$line' is not $name's verdict '$want'" ;;
  esac
  expect_exit 0 "$name: 200 runs" -- /usr/bin/python3 -c "
import h5py; assert h5py.File('results/$name.h5').attrs['monte_carlo_runs'] == 200"
  for f in mc_iae_difference mc_paired_iae mc_metrics; do
    expect_exit 0 "$name: figure $f" -- test -s "results/figures/$name/$f.png"
  done
done
expect_exit 0 "lateral map figure" -- test -s results/figures/lateral_map_mc/mc_map_follower_relative.png
echo "demo: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
