#!/usr/bin/env bash
# The process breakdown of docs/performance.md ("The process"): builds formation-sim and
# formation-phases (Release) if needed, then prints the loader statistics, the wall time of whole
# processes (--version, check, run; medians of interleaved runs) and the phases of a run.
#
#   scripts/process_breakdown.sh                          # scenarios/paper_turn.yaml, 21 runs each
#   scripts/process_breakdown.sh scenarios/X.yaml 41      # another scenario, more runs
#   FORMATION_BUILD_DIR=build-perf scripts/process_breakdown.sh
#   BASE=/path/to/older/formation-sim scripts/process_breakdown.sh   # before/after, interleaved
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
scenario="${1:-$root/scenarios/paper_turn.yaml}"
runs="${2:-21}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j2 --target formation-sim formation-phases >&2
/usr/bin/python3 "$root/scripts/process_breakdown.py" "$build/apps/formation-sim/formation-sim" \
  "$build/apps/formation-bench/formation-phases" "$scenario" "$runs"
