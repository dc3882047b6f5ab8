#!/usr/bin/env bash
# What metrics.settle_hold (default 5 s) changes: every scenario of scenarios/ flown with
# settle_hold 0 (the rule before it: settled from the last entry into the band, however late) and
# with the default, metric attributes compared by `formation-sim diff --metrics-only`; then the
# Monte Carlo scenarios' per-run settle times, and the lateral map's never-settled counts by start
# (the figures of docs/results.md). About 3 minutes on 2 cores.
#
#   scripts/settle_hold_effect.sh [FORMATION_SIM] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exe="${1:-$root/build/apps/formation-sim/formation-sim}"
out="${2:-$root/results/settle_hold}"
mkdir -p "$out"
for f in "$root"/scenarios/*.yaml; do
  n=$(basename "$f" .yaml)
  "$exe" run "$f" -o "$out/$n.hold0.h5" --quiet --force --set metrics.settle_hold=0
  "$exe" run "$f" -o "$out/$n.h5" --quiet --force
  echo "== $n"
  "$exe" diff "$out/$n.hold0.h5" "$out/$n.h5" --metrics-only | grep -v '^note' || true
done
/usr/bin/python3 - "$out" <<'PY'
import math, os, sys
import h5py
import numpy as np
out = sys.argv[1]
for name in sorted(os.listdir(out)):
    if not name.endswith("_mc.h5"):
        continue
    with h5py.File(os.path.join(out, name)) as new, \
         h5py.File(os.path.join(out, name[:-3] + ".hold0.h5")) as old:
        mc_new, mc_old = new["monte_carlo"], old["monte_carlo"]
        for c in ("smpc", "mmpc"):
            a, b = mc_old[c]["settle_time_s"][()], mc_new[c]["settle_time_s"][()]
            changed = ~((a == b) | (np.isnan(a) & np.isnan(b)))
            print(f"{name} {c}: {len(a)} runs, never settled {int(np.isnan(a).sum())} (hold 0) -> "
                  f"{int(np.isnan(b).sum())} (hold 5 s); {int(changed.sum())} changed")
        s, m = mc_new["smpc"]["settle_time_s"][()], mc_new["mmpc"]["settle_time_s"][()]
        ties = int(((s == m) | (np.isnan(s) & np.isnan(m))).sum())
        print(f"{name}: settle ties smpc/mmpc {ties} of {len(s)}")
        if name.startswith("lateral_map"):
            y = mc_new["smpc"]["initial_relative_y_m"][()]
            edges = [-200, -100, -50, 0, 50, 100, math.inf]
            for lo, hi in zip(edges, edges[1:]):
                sel = (y >= lo) & (y < hi)
                print(f"  start y [{lo}, {hi}): {int(sel.sum())} runs, SMPC never settles "
                      f"{int(np.isnan(s[sel]).sum())}")
PY
