#!/usr/bin/env bash
# The horizon series of docs/performance.md (Long horizons): MMPC's control step on both QP
# paths (mpc.qp_formulation condensed and structured) for N = 5 ... 200, interleaved in one run,
# 5 repetitions; writes the JSON to results/bench/, prints the table and draws docs/horizon.png.
#   scripts/bench_horizon.sh            # about 3 minutes on 2 cores (N = 200 condensed: 15 s a pass)
#   REPS=3 scripts/bench_horizon.sh     # fewer repetitions
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
cmake --build "$build" -j2 --target formation-bench >&2
mkdir -p "$root/results/bench"
out="$root/results/bench/horizon-$(date -u +%Y%m%dT%H%M%SZ).json"
"$build/apps/formation-bench/formation-bench" --benchmark_filter='BM_Horizon/' \
  --benchmark_repetitions="${REPS:-5}" --benchmark_out="$out" --benchmark_out_format=json >&2
echo "JSON: ${out#"$root"/}"
/usr/bin/python3 "$root/scripts/plot_horizon.py" "$out" "$root/docs/horizon.png"
