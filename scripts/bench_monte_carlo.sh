#!/usr/bin/env bash
# Monte Carlo throughput (docs/performance.md, "Monte Carlo throughput"): every figure there and in
# docs/results.md's Monte Carlo section.
#   1. `run scenarios/paper_turn.yaml --runs 1000` with --jobs 2 and --jobs 1, REPEAT times each
#      (medians): runs per second, the control steps' own time per run, wall x jobs per run, the
#      overhead per run and the ratio wall x jobs / steps' time (target <= 1.5 with --jobs 2),
#      from run's `timing:` line; beside it the whole process's wall (start, parse, drawing the
#      runs included). With BASE=OTHER_EXE the same for that binary, interleaved run by run
#      (the before/after of a change in the same conditions).
#   2. The same flights as one process per run (N runs, 1 at a time, per run), interleaved.
#   3. Peak RSS of --runs 10000 (target: under 300 MB).
#   4. The three Monte Carlo scenarios and their `compare` verdicts.
#   With CALLGRIND=1 first: the instruction split of `--runs 50 --jobs 1` under callgrind
#   (instructions in the control steps, ModelSetController::step inclusive, against the whole
#   process), for EXE and BASE; with PERF=1 the time shares of the parts (perf, --runs 150 --jobs
#   1: the steps, the closed loop around them, the metrics, the bootstrap, the file).
#   QUICK=1 runs part 1 (and the split) only.
# Usage: [BASE=build-base/apps/formation-sim/formation-sim] [CALLGRIND=1] [PERF=1] [QUICK=1] \
#        scripts/bench_monte_carlo.sh [build/apps/formation-sim/formation-sim] [REPEAT=3] [N=50]
set -euo pipefail
exe=${1:-build/apps/formation-sim/formation-sim}
repeat=${2:-3}
n=${3:-50}
base=${BASE:-}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
field() { sed -E "s/.*$1 ([0-9.e+-]+).*/\\1/" "$2" | median; }

binaries=(new)
declare -A path=([new]=$exe)
if [[ -n $base ]]; then binaries+=(base); path[base]=$base; fi

echo "== machine: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ ${CALLGRIND:-0} == 1 ]]; then
  echo "== callgrind: run scenarios/paper_turn.yaml --runs 50 --jobs 1 (instructions)"
  for b in "${binaries[@]}"; do
    valgrind --tool=callgrind --callgrind-out-file="$out/cg.$b" "${path[$b]}" run \
      scenarios/paper_turn.yaml --runs 50 --jobs 1 -o "$out/cg.h5" --quiet >/dev/null 2>&1
    callgrind_annotate --inclusive=yes --threshold=100 "$out/cg.$b" 2>/dev/null | awk -v b="$b" '
      /PROGRAM TOTALS/ {gsub(",", "", $1); total = $1}
      /ModelSetController::step\(/ && !step {gsub(",", "", $1); step = $1}
      END {printf "%-4s total %.4g, in the steps %.4g, elsewhere %.4g: total / steps %.3f\n",
                  b, total, step, total - step, total / step}'
  done
fi

if [[ ${PERF:-0} == 1 ]]; then
  echo "== perf (time shares, callers included): run scenarios/paper_turn.yaml --runs 150 --jobs 1"
  for b in "${binaries[@]}"; do
    perf record -q -o "$out/perf.$b" --call-graph dwarf,16384 "${path[$b]}" run \
      scenarios/paper_turn.yaml --runs 150 --jobs 1 -o "$out/perf.h5" --quiet >/dev/null 2>&1
    perf report -i "$out/perf.$b" --children --sort sym 2>/dev/null | awk -v b="$b" '
      $3 == "[.]" && ($4 ~ /^formation::(ModelSetController::step|run_closed_loop|compute_metrics|bootstrap_mean_ci95|write_result_file|timing_stats|make_controller)$/ ||
                      $4 ~ /summary_of|steady_clock::now/) && !seen[$4]++ {
        printf "%-4s %7s  %s\n", b, $1, $4}'
  done
fi

# The timing: line: "timing: R runs in W s wall (X runs/s, J jobs); control steps S ms per run,
# wall x jobs P ms per run (overhead O ms per run, ratio Q)".
for r in $(seq "$repeat"); do
  for jobs in 2 1; do
    for b in "${binaries[@]}"; do
      start=$(date +%s.%N)
      "${path[$b]}" run scenarios/paper_turn.yaml --runs 1000 --jobs "$jobs" -o "$out/mc.h5" |
        grep '^timing:' >"$out/line"
      end=$(date +%s.%N)
      cat "$out/line" >>"$out/mc.$b.$jobs"
      steps=$(sed -E 's/.*control steps ([0-9.e+-]+) ms.*/\1/' "$out/line")
      echo "($end - $start) * 1000 * $jobs / 1000 / $steps" | bc -l >>"$out/proc.$b.$jobs"
    done
  done
done
echo "== in one process: run scenarios/paper_turn.yaml --runs 1000 (median of $repeat, interleaved)"
printf '%-5s %-5s %10s %18s %22s %19s %8s %16s\n' binary jobs "runs/s" "steps ms per run" \
  "wall x jobs ms per run" "overhead ms per run" ratio "process ratio"
for jobs in 2 1; do
  for b in "${binaries[@]}"; do
    f=$out/mc.$b.$jobs
    printf '%-5s %-5s %10s %18s %22s %19s %8s %16s\n' "$b" "$jobs" \
      "$(sed -E 's/.*\(([0-9.e+]+) runs\/s.*/\1/' "$f" | median)" "$(field 'control steps' "$f")" \
      "$(field 'wall x jobs' "$f")" "$(field overhead "$f")" "$(field ratio "$f")" \
      "$(median <"$out/proc.$b.$jobs" | xargs printf '%.2f')"
  done
done
echo "(ratio = wall x jobs / control steps' time of the timing: line, the file written included;"
echo " process ratio = the same with the whole process's wall)"
for b in "${binaries[@]}"; do
  echo "RATIO $b --jobs 2 (target <= 1.5): $(field ratio "$out/mc.$b.2")"
done
[[ ${QUICK:-0} == 1 ]] && exit 0

: >"$out/one.txt"
for r in $(seq "$repeat"); do
  start=$(date +%s.%N)
  for i in $(seq "$n"); do "$exe" run scenarios/paper_turn.yaml --set seed="$i" -o "$out/one.h5" --quiet; done
  end=$(date +%s.%N)
  echo "($end - $start) * 1000 / $n" | bc -l >>"$out/one.txt"
done
echo "== one process per run ($n runs, 1 at a time): ms per run (median of $repeat)"
echo "one process per run ms:     $(median <"$out/one.txt")"
echo "== peak RSS, --runs 10000 --jobs 2 (target < 300 MB)"
/usr/bin/time -f "peak RSS: %M KB, %e s" "$exe" run scenarios/paper_turn.yaml --runs 10000 --jobs 2 \
  -o "$out/big.h5" --quiet
echo "== verdicts of the Monte Carlo scenarios"
for s in paper_straight_mc paper_turn_mc lateral_map_mc; do
  "$exe" run "scenarios/$s.yaml" --jobs 2 -o "$out/$s.h5" --quiet
  echo "$s: $("$exe" compare "$out/$s.h5" | grep '^verdict (')"
done
