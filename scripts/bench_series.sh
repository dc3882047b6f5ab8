#!/usr/bin/env bash
# One series of formation-bench (a --benchmark_filter), REPS repetitions (default 5), written as
# JSON to results/bench/NAME-<UTC time>.json, then turned into a table (and figure) by a Python
# script of scripts/. The shared body of scripts/bench_horizon.sh and scripts/bench_nmpc.sh.
#   scripts/bench_series.sh NAME FILTER TABLE_SCRIPT [ARG...]    # TABLE_SCRIPT JSON [ARG...]
# The build folder: FORMATION_BUILD_DIR (default build/); formation-bench is (re)built there.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 3 ] || { echo "usage: bench_series.sh NAME FILTER TABLE_SCRIPT [ARG...]" >&2; exit 2; }
name=$1 filter=$2 table=$3
shift 3
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
cmake --build "$build" -j2 --target formation-bench >&2
mkdir -p "$root/results/bench"
out="$root/results/bench/$name-$(date -u +%Y%m%dT%H%M%SZ).json"
"$build/apps/formation-bench/formation-bench" --benchmark_filter="$filter" \
  --benchmark_repetitions="${REPS:-5}" --benchmark_out="$out" --benchmark_out_format=json >&2
echo "JSON: ${out#"$root"/}"
/usr/bin/python3 "$root/scripts/$table" "$out" "$@"
