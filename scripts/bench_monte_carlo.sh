#!/usr/bin/env bash
# Monte Carlo throughput (docs/performance.md, Monte Carlo): every figure of docs/results.md's
# Monte Carlo section.
#   1. `run scenarios/paper_turn.yaml --runs 1000 --jobs 2`, REPEAT times (median): runs per
#      second, the control steps' own time per run and the overhead per run (its `timing:` line).
#   2. The same flights as one process per run (N runs, extrapolated per run), interleaved.
#   3. Peak RSS of --runs 10000 (target: under 300 MB).
#   4. The three Monte Carlo scenarios and their `compare` verdicts.
# Usage: scripts/bench_monte_carlo.sh [build/apps/formation-sim/formation-sim] [REPEAT] [N]
set -euo pipefail
exe=${1:-build/apps/formation-sim/formation-sim}
repeat=${2:-3}
n=${3:-50}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
: >"$out/mc.txt"
: >"$out/proc.txt"
for r in $(seq "$repeat"); do
  "$exe" run scenarios/paper_turn.yaml --runs 1000 --jobs 2 -o "$out/mc.h5" | grep '^timing:' >>"$out/mc.txt"
  start=$(date +%s.%N)
  for i in $(seq "$n"); do "$exe" run scenarios/paper_turn.yaml --set seed="$i" -o "$out/one.h5" --quiet; done
  end=$(date +%s.%N)
  echo "($end - $start) * 1000 / $n" | bc -l >>"$out/proc.txt"
done
echo "== in one process: run scenarios/paper_turn.yaml --runs 1000 --jobs 2 (median of $repeat)"
cat "$out/mc.txt"
echo "runs/s:                     $(sed -E 's/.*\(([0-9.e+]+) runs\/s.*/\1/' "$out/mc.txt" | median)"
echo "control steps ms per run:   $(sed -E 's/.*control steps ([0-9.e+]+) ms.*/\1/' "$out/mc.txt" | median)"
echo "wall x jobs ms per run:     $(sed -E 's/.*wall x jobs ([0-9.e+]+) ms.*/\1/' "$out/mc.txt" | median)"
echo "ratio (target <= 1.5):      $(sed -E 's/.*ratio ([0-9.e+]+)\).*/\1/' "$out/mc.txt" | median)"
echo "== one process per run ($n runs, 1 at a time): ms per run (median of $repeat)"
echo "one process per run ms:     $(median <"$out/proc.txt")"
echo "== peak RSS, --runs 10000 --jobs 2 (target < 300 MB)"
/usr/bin/time -f "peak RSS: %M KB, %e s" "$exe" run scenarios/paper_turn.yaml --runs 10000 --jobs 2 \
  -o "$out/big.h5" --quiet
echo "== verdicts of the Monte Carlo scenarios"
for s in paper_straight_mc paper_turn_mc lateral_map_mc; do
  "$exe" run "scenarios/$s.yaml" --jobs 2 -o "$out/$s.h5" --quiet
  echo "$s: $("$exe" compare "$out/$s.h5" | grep '^verdict:')"
done
