#!/usr/bin/env python3
"""The horizon series of docs/performance.md (Long horizons) from a formation-bench JSON file:
prints the table (medians of BM_Horizon/N per path, and the median of the per-repetition ratio
structured/condensed) and draws MMPC's control step against N on log-log axes beside O(N) and
O(N^3) slopes.

    /usr/bin/python3 scripts/plot_horizon.py results/bench/formation-bench-....json [out.png]
"""
import json
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def series(path):
    with open(path) as f:
        data = json.load(f)
    runs = defaultdict(lambda: defaultdict(list))
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        if not name.startswith("BM_Horizon/") or b.get("run_type") == "aggregate":
            continue
        n = int(name.split("N:")[1].split("/")[0])
        for key in ("condensed_us", "structured_us", "structured_over_condensed",
                    "structured_max_speed_diff", "structured_mean_iterations"):
            runs[n][key].append(b[key])
    if not runs:  # aggregates only: take the medians
        for b in data["benchmarks"]:
            name = b.get("run_name", b["name"])
            if name.startswith("BM_Horizon/") and b.get("aggregate_name") == "median":
                n = int(name.split("N:")[1].split("/")[0])
                for key in ("condensed_us", "structured_us", "structured_over_condensed",
                            "structured_max_speed_diff", "structured_mean_iterations"):
                    runs[n][key].append(b[key])
    return {n: {k: statistics.median(v) for k, v in d.items()} for n, d in sorted(runs.items())}


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/horizon.png"
    s = series(sys.argv[1])
    if not s:
        print("plot_horizon.py: no BM_Horizon results in " + sys.argv[1], file=sys.stderr)
        return 2
    print("| N | condensed (us) | structured (us) | structured/condensed | iterations | "
          "max speed diff (m/s) |")
    print("|---|---|---|---|---|---|")
    for n, r in s.items():
        print(f"| {n} | {r['condensed_us']:.3g} | {r['structured_us']:.3g} | "
              f"{r['structured_over_condensed']:.3f} | {r['structured_mean_iterations']:.2f} | "
              f"{r['structured_max_speed_diff']:.1e} |")
    ns = list(s)
    c = [s[n]["condensed_us"] for n in ns]
    st = [s[n]["structured_us"] for n in ns]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.loglog(ns, c, "o-", label="condensed (dense active set)")
    ax.loglog(ns, st, "s-", label="structured (Riccati active set)")
    n0, n1 = ns[0], ns[-1]
    ax.loglog([n0, n1], [st[0], st[0] * n1 / n0], "k--", lw=0.8, label="O(N)")
    ax.loglog([n0, n1], [c[0], c[0] * (n1 / n0) ** 3], "k:", lw=0.8, label="O(N^3)")
    ax.set_xlabel("horizon N (samples)")
    ax.set_ylabel("MMPC control step, median (us)")
    ax.set_title("Paper turn, MMPC step against N")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("PNG: " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
