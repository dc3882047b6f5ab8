#!/usr/bin/env bash
# The horizon series of docs/performance.md (Long horizons): MMPC's control step on both QP
# paths (mpc.qp_formulation condensed and structured) for N = 5 ... 200, interleaved in one run,
# 5 repetitions; writes the JSON to results/bench/, prints the table and draws docs/horizon.png.
#   scripts/bench_horizon.sh            # about 3 minutes on 2 cores (N = 200 condensed: 15 s a pass)
#   REPS=3 scripts/bench_horizon.sh     # fewer repetitions
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec "$root/scripts/bench_series.sh" horizon 'BM_Horizon/' plot_horizon.py "$root/docs/horizon.png"
