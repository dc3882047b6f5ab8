#!/usr/bin/env python3
"""The process breakdown of docs/performance.md ("The process"): wall time of whole
formation-sim processes (medians of interleaved runs), the dynamic loader's share
(LD_DEBUG=statistics), page faults and what one costs here, and the phases of a run timed in
one process (formation-phases). Called by scripts/process_breakdown.sh, which builds the binaries.

    process_breakdown.py FORMATION_SIM FORMATION_PHASES SCENARIO [RUNS]

With BASE=<another formation-sim> in the environment, its --version and run join the
interleaved runs ("base: ..." rows): a before/after in the same run.
"""
import mmap
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def spawn(argv, env=None):
    """Wall ms, minor faults, max RSS (KiB) of one process, its output discarded."""
    t0 = time.perf_counter()
    pid = os.posix_spawn(argv[0], argv, env if env is not None else os.environ,
                         file_actions=[(os.POSIX_SPAWN_OPEN, 1, os.devnull, os.O_WRONLY, 0),
                                       (os.POSIX_SPAWN_OPEN, 2, os.devnull, os.O_WRONLY, 0)])
    _, status, ru = os.wait4(pid, 0)
    wall = (time.perf_counter() - t0) * 1e3
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"process_breakdown: {' '.join(argv)} failed")
    return wall, ru.ru_minflt, ru.ru_maxrss


def cpu_mhz():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        m = re.search(r"^CPU MHz:\s*([\d.]+)", out, re.M)
        if m:
            return float(m.group(1))
        m = re.search(r"BogoMIPS:\s*([\d.]+)", out)  # x86: twice the TSC rate
        return float(m.group(1)) / 2 if m else None
    except OSError:
        return None


def fault_cost_us(pages=2000, rounds=5):
    """Median µs of one minor page fault: a first write to a fresh anonymous 4 KiB page, kept
    off transparent huge pages (the loop's own cost, ~0.1 µs a page, is included)."""
    costs = []
    for _ in range(rounds):
        m = mmap.mmap(-1, pages * mmap.PAGESIZE)
        if hasattr(mmap, "MADV_NOHUGEPAGE"):
            m.madvise(mmap.MADV_NOHUGEPAGE)
        t0 = time.perf_counter()
        for i in range(0, pages * mmap.PAGESIZE, mmap.PAGESIZE):
            m[i] = 1
        costs.append((time.perf_counter() - t0) * 1e6 / pages)
        m.close()
    return statistics.median(costs)


def loader_stats(argv):
    env = dict(os.environ, LD_DEBUG="statistics")
    err = subprocess.run(argv, capture_output=True, text=True, env=env).stderr
    cyc = re.search(r"total startup time in dynamic loader:\s*(\d+)", err)
    rel = re.search(r"final number of relocations:\s*(\d+)", err)
    rr = re.search(r"number of relative relocations:\s*(\d+)", err)
    libs = subprocess.run(["ldd", argv[0]], capture_output=True, text=True).stdout.count("=>")
    return (int(cyc.group(1)) if cyc else 0, int(rel.group(1)) if rel else 0,
            int(rr.group(1)) if rr else 0, libs)


def main():
    sim, phases, scenario = sys.argv[1:4]
    runs = int(sys.argv[4]) if len(sys.argv) > 4 else 21
    tmp = tempfile.mkdtemp(prefix="formation-breakdown-")
    # Both binaries are timed as copies in one folder. The page cache holds a file the linker
    # has just written in small pages and a copied (or installed, or read from disk) one in large
    # folios, which a fault maps more of at once: a run of the same binary takes ~25 faults fewer
    # as a copy. Copies make a before/after fair.
    binaries = []
    for name, path in (("formation-sim", sim), ("base-formation-sim", os.environ.get("BASE"))):
        if path:
            copy = os.path.join(tmp, name)
            shutil.copy2(path, copy)
            binaries.append(copy)
    sim = binaries[0]
    out = os.path.join(tmp, "run.h5")
    cases = {
        "spawn /bin/true": ["/bin/true"],
        "--version": [sim, "--version"],
        "check": [sim, "check", scenario],
        "run": [sim, "run", scenario, "-o", out, "--quiet"],
    }
    # The same run writing to tmpfs, where the durable write's fsync and rename cost nothing:
    # the run's own cost apart from the disk.
    shm = tempfile.mkdtemp(prefix="formation-breakdown-", dir="/dev/shm") if os.path.isdir("/dev/shm") else None
    if shm:
        cases["run, output on tmpfs"] = [sim, "run", scenario, "-o", os.path.join(shm, "run.h5"), "--quiet"]
    base = binaries[1] if len(binaries) > 1 else None
    if base:
        cases["base: --version"] = [base, "--version"]
        cases["base: run"] = [base, "run", scenario, "-o", os.path.join(tmp, "base.h5"), "--quiet"]
        if shm:
            cases["base: run, output on tmpfs"] = [base, "run", scenario, "-o",
                                                   os.path.join(shm, "base.h5"), "--quiet"]
    samples = {k: [] for k in cases}
    for _ in range(runs):  # interleaved: load drifts over all cases alike
        for k, argv in cases.items():
            samples[k].append(spawn(argv))
    mhz = cpu_mhz()
    cyc, rel, rrel, libs = loader_stats([sim, "--version"])
    print(f"binary: {sys.argv[1]} ({os.path.getsize(sim) // 1024} KiB), {libs} shared libraries, "
          f"{rel} symbol relocations, {rrel} relative relocations")
    loader_ms = cyc / (mhz * 1e3) if mhz else float("nan")
    print(f"dynamic loader (LD_DEBUG=statistics): {cyc} cycles = {loader_ms:.2f} ms at {mhz} MHz")
    print(f"\nwhole processes, {runs} interleaved runs each (ms wall; minor page faults)")
    print("| process | median | p90 | min | faults |")
    print("|---|---|---|---|---|")
    for k, s in samples.items():
        w = sorted(x[0] for x in s)
        print(f"| {k} | {statistics.median(w):.2f} | {w[int(0.9 * (len(w) - 1))]:.2f} | {w[0]:.2f} | "
              f"{int(statistics.median(x[1] for x in s))} |")
    res = subprocess.run([phases, scenario, os.path.join(tmp, "phases.h5"), "20"],
                         capture_output=True, text=True, check=True).stdout.split("\n")
    print(f"\nphases of one run in one process (formation-phases; ms wall: first pass, median of 20 more)")
    print("| phase | first | median |")
    print("|---|---|---|")
    total = 0.0
    for line in res:
        if not line.strip():
            continue
        name, first, med = line.split()
        total += float(first)
        print(f"| {name} | {float(first) / 1e3:.2f} | {float(med) / 1e3:.2f} |")
    run_med = statistics.median(x[0] for x in samples["run"])
    floor_med = statistics.median(x[0] for x in samples["spawn /bin/true"])
    print(f"\nrun = spawn of /bin/true {floor_med:.2f} + phases (first pass) {total / 1e3:.2f} + "
          f"rest {run_med - floor_med - total / 1e3:.2f} ms (loading this binary, the heap and "
          f"command-line set-up, the exit)")
    # What a fault costs differs between machines by two orders of magnitude (~0.25 µs on bare
    # metal, ~10 µs in a virtual machine that manages the page tables in software), and with it
    # what the faults of a run weigh. A fault on a page of a file in the page cache costs
    # differently again: this is the anonymous kind (heap, stack, copied-on-write data).
    fault_us = fault_cost_us()
    extra = statistics.median(x[1] for x in samples["run"]) - \
        statistics.median(x[1] for x in samples["spawn /bin/true"])
    print(f"one page fault here: {fault_us:.1f} µs (first write to a fresh anonymous page); "
          f"the run takes {extra:.0f} faults more than /bin/true")
    for d in [tmp] + ([shm] if shm else []):
        for f in os.listdir(d):
            os.remove(os.path.join(d, f))
        os.rmdir(d)


if __name__ == "__main__":
    main()
