#!/usr/bin/env bash
# One scenario flown with MMPC's time schedule (the paper's (32)) and with its state schedule
# (docs/model.md):
#   scripts/schedule_side_by_side.sh SCENARIO.yaml [OUT_FOLDER] [--set KEY=VALUE ...]
# Runs the scenario twice (mpc.schedule=time, then state) into OUT_FOLDER (default results/),
# as <name>_schedule_time.h5 and <name>_schedule_state.h5, and prints both summary tables and
# one line per schedule with MMPC's settle time and IAE. Exit codes as formation-sim run's.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${FORMATION_SIM:-$here/../build/apps/formation-sim/formation-sim}
[ $# -ge 1 ] || { echo "usage: $0 SCENARIO.yaml [OUT_FOLDER] [--set KEY=VALUE ...]" >&2; exit 2; }
scenario=$1; shift
out=results
if [ $# -ge 1 ] && [ "${1#--}" = "$1" ]; then out=$1; shift; fi
mkdir -p "$out"
name=$(basename "$scenario" .yaml)
for schedule in time state; do
  echo "== mpc.schedule=$schedule"
  "$exe" run "$scenario" -o "$out/${name}_schedule_$schedule.h5" --set mpc.schedule=$schedule "$@"
done
echo "== MMPC by schedule"
for schedule in time state; do
  /usr/bin/python3 - "$out/${name}_schedule_$schedule.h5" "$schedule" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    names = [n for n in f if "completed" in f[n].attrs]
    for n in names:
        if n != "mmpc" and not n.startswith("mmpc"):
            continue
        groups = [f[n]] if "iae_m_s" in f[n].attrs else [f[n][c] for c in f[n] if "completed" in f[n][c].attrs]
        for g in groups:
            a = g.attrs
            print(f"{sys.argv[2]:>6}  {g.name:<16} settle {a['settle_time_s']:8.2f} s  "
                  f"IAE {a['iae_m_s']:10.2f} m s  overshoot y {a['overshoot_y_m']:7.2f} m")
PY
done
