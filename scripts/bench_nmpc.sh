#!/usr/bin/env bash
# The NMPC table of docs/performance.md (NMPC): one control step of SMPC and of NMPC by sqp, rti
# and slsqp (mpc.nmpc_solver) along their paper-turn replays, N = 5, 10, 20, passes interleaved in
# one run (BM_Nmpc of formation-bench), 5 repetitions; writes the JSON to results/bench/ and prints
# the table (medians of the repetitions; ratios to SMPC of the same passes).
#   scripts/bench_nmpc.sh              # about 1-2 minutes on 2 cores (slsqp at N = 20: 6 s a pass)
#   REPS=3 scripts/bench_nmpc.sh       # fewer repetitions
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec "$root/scripts/bench_series.sh" nmpc 'BM_Nmpc/' nmpc_table.py
