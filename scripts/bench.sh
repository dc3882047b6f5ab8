#!/usr/bin/env bash
# The benchmark of docs/performance.md: builds formation-bench (Release) if needed, runs it with 5
# repetitions (medians), writes the JSON to results/bench/, and prints the tables of
# docs/performance.md.
#
#   scripts/bench.sh                       # everything (about 4-5 minutes on 2 cores)
#   scripts/bench.sh --benchmark_filter=Qp # extra arguments go to the benchmark binary
#   FORMATION_BUILD_DIR=build-perf scripts/bench.sh   # another build folder (default: build)
#   FORMATION_BENCH_NMPC40=1 scripts/bench.sh --benchmark_filter='ControlStep/(smpc|nmpc)/N:40'
#                                          # NMPC at N = 40 too (about 8 more minutes)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
if [ "$type" != "Release" ]; then
  echo "bench.sh: $build is configured as '$type', not Release: timings would mean little" >&2
  exit 2
fi
cmake --build "$build" -j2 --target formation-bench >&2
bench="$build/apps/formation-bench/formation-bench"
if [ ! -x "$bench" ]; then
  echo "bench.sh: $bench was not built (is libbenchmark-dev installed?)" >&2
  exit 3
fi

mkdir -p "$root/results/bench"
out="$root/results/bench/formation-bench-$(date -u +%Y%m%dT%H%M%SZ).json"
"$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out" --benchmark_out_format=json "$@" >&2
echo "JSON: ${out#"$root"/}"
/usr/bin/python3 "$root/scripts/bench_table.py" "$out"
