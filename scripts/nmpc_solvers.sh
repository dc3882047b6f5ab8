#!/usr/bin/env bash
# NMPC's three solvers (mpc.nmpc_solver: sqp, rti, slsqp) on the paper's scenarios beside SMPC
# (docs/results.md, NMPC's solvers): seed 1, leader-position noise 0.5 m and 0; settle time, IAE
# and the mean and median control-step time of each run (the run's own summary, so the times
# carry the machine's load: the benchmark medians are scripts/bench_nmpc.sh's).
#   scripts/nmpc_solvers.sh            # about 30 s
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
exe="$build/apps/formation-sim/formation-sim"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for scenario in paper_straight paper_turn; do
  for noise in 0.5 0; do
    "$exe" run "$root/scenarios/$scenario.yaml" -o "$work/smpc.h5" --controllers smpc --quiet \
      --set sensors.leader_position_noise=$noise --summary-csv "$work/smpc-$scenario-$noise.csv"
    for solver in sqp rti slsqp; do
      "$exe" run "$root/scenarios/$scenario.yaml" -o "$work/$solver.h5" --controllers nmpc --quiet \
        --set sensors.leader_position_noise=$noise --set mpc.nmpc_solver=$solver \
        --summary-csv "$work/$solver-$scenario-$noise.csv"
    done
  done
done
/usr/bin/python3 - "$work" <<'PY'
import csv, sys, os
work = sys.argv[1]
print("| scenario | noise | controller | settle [s] | IAE [m s] | step mean / p50 [us] |")
print("|---|---|---|---|---|---|")
for scenario in ("paper_straight", "paper_turn"):
    for noise in ("0.5", "0"):
        for name in ("smpc", "sqp", "rti", "slsqp"):
            with open(os.path.join(work, f"{name}-{scenario}-{noise}.csv")) as f:
                row = list(csv.DictReader(f))[-1]
            label = "SMPC" if name == "smpc" else f"NMPC {name}"
            print(f"| {scenario} | {noise} m | {label} | {float(row['settle_time_s']):.1f} | "
                  f"{float(row['iae_m_s']):.1f} | {float(row['solve_time_mean_us']):.1f} / "
                  f"{float(row['solve_time_p50_us']):.1f} |")
PY
