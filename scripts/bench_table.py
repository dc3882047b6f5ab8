#!/usr/bin/python3
"""Prints the tables of docs/performance.md from a formation-bench JSON file (medians of the
repetitions).

Usage: bench_table.py RESULT.json
QP ratios are to the Cholesky yardstick (Eigen LLT of H and a solve for g) of the same run; the
DAQP ratios are the reference figures of docs/performance.md divided by their Cholesky column.
Control-step ratios are to SMPC's control step at the same N in the same run (every controller).
"""
import json
import sys

# Reference figures (docs/performance.md): medians in microseconds, setup + solve, per horizon N.
DAQP_COLD = {5: 3.15, 10: 11.6, 20: 57.0, 40: 533.0}
DAQP_WARM = {5: 1.94, 10: 7.3, 20: 32.0, 40: 282.0}
REF_NLOPT = {5: 77.0, 10: 394.0, 20: 2900.0, 40: 18800.0}
REF_CHOLESKY = {5: 0.50, 10: 1.15, 20: 6.1, 40: 21.8}
# BM_ControlStep labels and how the table names them (AMPC and NMPC beside SMPC / MMPC).
CONTROLLERS = (("smpc", "SMPC"), ("mmpc", "MMPC (time)"), ("mmpc_state", "MMPC (state)"),
               ("ampc", "AMPC"), ("nmpc", "NMPC (sqp)"))


def load(path):
    with open(path) as f:
        data = json.load(f)
    medians = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        medians[b.get("run_name", b["name"])] = b
    return data.get("context", {}), medians


def get(m, name, key="us_per_item"):
    b = m.get(name)
    return None if b is None or key not in b else float(b[key])


def fmt(v, digits=2):
    if v is None:
        return "-"
    if v >= 100:
        return f"{v:,.0f}"
    return f"{v:.{digits}f}"


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    ctx, m = load(sys.argv[1])
    print(f"machine: {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, "
          f"build {ctx.get('library_build_type', '?')} libbenchmark")
    print()
    print("QP setup + solve per instance, medians in us (ratios to the Cholesky solve of the same H)")
    print()
    print("| N (vars) | instances | cold | warm | NLopt SLSQP (roundoff) | Cholesky | cold/Chol. (DAQP) "
          "| warm/Chol. (DAQP) | warm path | DAQP cold / warm [us] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n in (5, 10, 20, 40):
        cold = get(m, f"BM_QpCold/N:{n}")
        warm = get(m, f"BM_QpWarm/N:{n}")
        chol = get(m, f"BM_Cholesky/N:{n}")
        nl = get(m, f"BM_Nlopt/N:{n}")
        ro = get(m, f"BM_Nlopt/N:{n}", "roundoff_fraction")
        inst = get(m, f"BM_QpCold/N:{n}", "instances")
        hit = get(m, f"BM_QpWarm/N:{n}", "warm_fraction")
        rc = cold / chol if cold and chol else None
        rw = warm / chol if warm and chol else None
        nl_s = "-" if nl is None else f"{fmt(nl)} ({100 * ro:.0f}%)"
        print(f"| {n} ({2 * n}) | {fmt(inst, 0)} | {fmt(cold)} | {fmt(warm)} | {nl_s} | {fmt(chol)} "
              f"| {fmt(rc, 1)} ({DAQP_COLD[n] / REF_CHOLESKY[n]:.1f}) "
              f"| {fmt(rw, 1)} ({DAQP_WARM[n] / REF_CHOLESKY[n]:.1f}) "
              f"| {'-' if hit is None else f'{100 * hit:.0f}%'} | {DAQP_COLD[n]} / {DAQP_WARM[n]} |")
    print()
    print("Condensing per build, us: structured O(N^2) against the dense Gamma'Gamma product")
    print()
    print("| N | structured | dense | speed-up |")
    print("|---|---|---|---|")
    for n in (5, 10, 20, 40):
        s = get(m, f"BM_Condense/structured/N:{n}")
        d = get(m, f"BM_Condense/dense/N:{n}")
        print(f"| {n} | {fmt(s, 3)} | {fmt(d, 3)} | {fmt(d / s if s and d else None, 1)}x |")
    print()
    print("Control step of every controller (replaying its own paper-turn run, seed 1), "
          "medians in us per step;")
    print("ratios to SMPC's control step at the same N in this run: of the medians, and paired "
          "(median over the")
    print("repetitions of CPU(controller) / CPU(SMPC), passes interleaved one for one); "
          "step/QP: to its QPs alone")
    print()
    print("| controller | N | step | step/SMPC (medians) | step/SMPC (paired) | QP alone "
          "| step/QP (target <= 2 for MMPC) | optimal steps | iterations/step |")
    print("|---|---|---|---|---|---|---|---|---|")
    for kind, label in CONTROLLERS:
        for n in (5, 20, 40):
            name = f"BM_ControlStep/{kind}/N:{n}"
            st = get(m, name)
            if st is None:
                continue
            base = get(m, f"BM_ControlStep/smpc/N:{n}")
            paired = get(m, name, "ratio_to_smpc")
            q = get(m, f"BM_QpReplay/{kind}/N:{n}")
            opt = get(m, name, "optimal_fraction")
            it = get(m, name, "mean_iterations")
            diff = max(get(m, name, "replay_max_speed_diff") or 0.0,
                       get(m, name, "replay_max_turn_rate_diff") or 0.0)
            note = "" if diff == 0.0 else f" (replay differs: {diff:.1e})"
            print(f"| {label}{note} | {n} | {fmt(st)} | {fmt(st / base if st and base else None)} "
                  f"| {fmt(paired)} | {fmt(q)} | {fmt(st / q if st and q else None)} "
                  f"| {'-' if opt is None else f'{100 * opt:.1f}%'} | {fmt(it, 1)} |")
    print()
    run = m.get("BM_PaperTurnRun/real_time") or m.get("BM_PaperTurnRun")
    if run is not None:
        t = float(run["real_time"])
        unit = run.get("time_unit", "ms")
        print(f"Paper-turn run (SMPC + MMPC, 2 x 900 steps, metrics, HDF5 written): "
              f"{t:.1f} {unit} wall (target <= 50 ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
