#!/usr/bin/env bash
# Every figure of docs/performance.md's sections "The process", "Side by side with DAQP",
# "Instruction counts" and "Tails", in one run (Release build; about 3 minutes on 2 cores):
#
#   FORMATION_DAQP_DIR=/path/to/daqp scripts/perf_report.sh
#
# FORMATION_DAQP_DIR: a checkout of DAQP's sources (github.com/darnstrom/daqp) outside this
# repository; it is built there with its own release settings (cmake -DCMAKE_BUILD_TYPE=Release,
# its defaults) if DIR/build/libdaqpstat.a is missing. Without it the DAQP section is skipped.
# FORMATION_BUILD_DIR: the build folder (default build/). valgrind is needed for the counts.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
daqp="${FORMATION_DAQP_DIR:-}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >&2
fi
targets=(formation-sim formation-phases formation-step-tails formation-qp-count)
if [ -n "$daqp" ]; then
  if [ ! -f "$daqp/build/libdaqpstat.a" ]; then
    cmake -S "$daqp" -B "$daqp/build" -DCMAKE_BUILD_TYPE=Release >&2
    cmake --build "$daqp/build" -j2 --target daqpstat >&2
  fi
  cmake "$build" -DFORMATION_DAQP_DIR="$daqp" >&2
  targets+=(formation-daqp-bench)
fi
cmake --build "$build" -j2 --target "${targets[@]}" >&2
bench="$build/apps/formation-bench"

echo "## Machine"
lscpu | grep -E "^(Model name|CPU\(s\)|CPU MHz|BogoMIPS)" || true
uptime
echo
echo "## The process"
"$root/scripts/process_breakdown.sh" "$root/scenarios/paper_turn.yaml" 21 2>/dev/null
if [ -n "$daqp" ]; then
  echo
  echo "## Side by side with DAQP (us per instance, thread CPU time, 5 rounds)"
  "$bench/formation-daqp-bench" 5
fi
echo
echo "## Instruction counts per solve (callgrind; noise-free paper-scenario QPs at N = 5)"
if command -v valgrind >/dev/null; then
  for mode in cold warm cholesky; do
    out="$(valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=/dev/null \
           "$bench/formation-qp-count" "$mode" 2>&1)"
    solves="$(echo "$out" | sed -n 's/^mode [a-z]* solves \([0-9]*\).*/\1/p')"
    ir="$(echo "$out" | sed -n 's/.*Collected : \([0-9]*\).*/\1/p')"
    echo "$mode: $((ir / solves)) instructions per solve ($solves solves) $(echo "$out" | grep -o 'hash [0-9a-f]*' || true)"
  done
else
  echo "(valgrind not installed)"
fi
echo
echo "## Tails (paper turn, per control step)"
"$bench/formation-step-tails" "$root/scenarios/paper_turn.yaml" 5
"$bench/formation-step-tails" "$root/scenarios/paper_turn.yaml" 40
