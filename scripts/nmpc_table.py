#!/usr/bin/python3
"""Prints the NMPC table of docs/performance.md from a formation-bench JSON file with BM_Nmpc/N
(scripts/bench_nmpc.sh): per N, the medians over the repetitions of the control step of SMPC and
NMPC by sqp, rti and slsqp in microseconds, and of their ratios to SMPC of the same passes.

Usage: nmpc_table.py RESULT.json
"""
import json
import statistics
import sys


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        data = json.load(f)
    runs = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" or not b["name"].startswith("BM_Nmpc/"):
            continue
        n = int(b["name"].split("N:")[1].split("/")[0])
        runs.setdefault(n, []).append(b)
    if not runs:
        print("nmpc_table.py: no BM_Nmpc entries in " + sys.argv[1], file=sys.stderr)
        return 3
    ctx = data.get("context", {})
    print(f"machine: {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz; "
          "medians of the repetitions")
    print()
    print("| N | reps | SMPC [us] | sqp [us] | rti [us] | slsqp [us] | sqp / SMPC | rti / SMPC "
          "| slsqp / SMPC | sqp iter. | slsqp evals | replay diff |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in sorted(runs):
        rs = runs[n]

        def med(key):
            return statistics.median(float(r[key]) for r in rs)

        print(f"| {n} | {len(rs)} | {med('smpc_us'):.2f} | {med('sqp_us'):.2f} | "
              f"{med('rti_us'):.2f} | {med('slsqp_us'):,.1f} | {med('sqp_over_smpc'):.2f} | "
              f"{med('rti_over_smpc'):.2f} | {med('slsqp_over_smpc'):.1f} | "
              f"{med('sqp_mean_iterations'):.2f} | {med('slsqp_mean_iterations'):.1f} | "
              f"{max(float(r['replay_max_command_diff']) for r in rs):.0e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
