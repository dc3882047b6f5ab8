#!/usr/bin/python3
"""scripts/sweep.sh interrupted (SIGINT, as Ctrl-C sends it, and SIGTERM, as a job killer does)
while points are running: it exits 130 only after every formation-sim it started has ended, leaves
no temporary file behind, nothing changes in its folder afterwards, and a rerun completes the
sweep.   Usage: sweep_interrupt_test.py FORMATION_SIM SOURCE_DIR"""
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

exe, src = sys.argv[1], sys.argv[2]
sweep = os.path.join(src, "scripts", "sweep.sh")
scenario = os.path.join(src, "scenarios", "paper_turn.yaml")
failures = 0


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += 0 if ok else 1


def command_line(pid):
    """The command line of process pid, b"" when it has already exited."""
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read()
    except OSError:
        return b""


def is_point_run(pid):
    """True when pid is a formation-sim run (a point), not a forked shell of the sweep whose
    command line merely names the executable."""
    argv = command_line(pid).split(b"\0")
    return len(argv) > 1 and argv[0].endswith(b"formation-sim") and argv[1] == b"run"


def processes_naming(text):
    """PIDs of the processes whose command line contains text."""
    return [int(pid) for pid in os.listdir("/proc")
            if pid.isdigit() and text.encode() in command_line(pid)]


def signal_and_wait(proc, sig):
    """Sends sig to proc and returns its stderr once it has exited (killed after 30 s)."""
    proc.send_signal(sig)
    try:
        return proc.communicate(timeout=30)[1]
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.communicate()[1]


def snapshot(folder):
    out = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            try:
                st = os.stat(path)
                out[path] = (st.st_size, st.st_mtime_ns)
            except FileNotFoundError:
                pass
    return out


# NMPC by SLSQP at N = 10 takes about a second per point: the signal lands while points are
# running (the default solver, sqp, finishes a point in a few tens of milliseconds).
args = [sweep, scenario, "--grid", "mpc.e_max=1,2,3,4", "--set", "controllers=[nmpc]",
        "--set", "mpc.horizon=10", "--set", "mpc.nmpc_solver=slsqp", "--jobs", "2", "--exe", exe]

for sig, name in ((signal.SIGINT, "SIGINT"), (signal.SIGTERM, "SIGTERM")):
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "sw")
        sweep_proc = subprocess.Popen(args + ["-o", out], stdout=subprocess.DEVNULL,
                                      stderr=subprocess.PIPE, start_new_session=True)
        deadline = time.time() + 20
        running = []
        while time.time() < deadline and not running:
            running = [p for p in processes_naming(out) if is_point_run(p)] \
                if os.path.isdir(out) else []
            time.sleep(0.05)
        check(bool(running), f"{name}: points are running before the signal")
        time.sleep(0.3)
        err = signal_and_wait(sweep_proc, sig)
        check(sweep_proc.returncode == 130, f"{name}: sweep exits 130 (got {sweep_proc.returncode})")
        left = processes_naming(out)
        check(not left, f"{name}: no process of the sweep outlives it (left: {left})")
        before = snapshot(out)
        temporaries = [p for p in before if ".tmp." in os.path.basename(p)]
        check(not temporaries, f"{name}: no temporary file left ({temporaries})")
        time.sleep(1.0)
        check(snapshot(out) == before, f"{name}: nothing in the folder changes after the exit")
        check(b"interrupted" in err, f"{name}: says it was interrupted")
        counts = re.search(rb"4 points: (\d+) done \(0 reused\), 0 failed, (\d+) interrupted"
                           rb"(, (\d+) not started)?\n", err)
        check(counts is not None and int(counts.group(2)) >= 1 and
              sum(int(g or 0) for g in counts.group(1, 2, 4)) == 4,
              f"{name}: the last line counts done, interrupted and not started points "
              f"({err.decode(errors='replace').strip().splitlines()[-1:]})")
        if sig == signal.SIGTERM:
            # Resume: the same command completes the sweep.
            rerun = subprocess.run(args + ["-o", out],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            check(rerun.returncode == 0, f"rerun completes (exit {rerun.returncode})")
            done_before = int(counts.group(1)) if counts else -1
            check(f"4 points: 4 done ({done_before} reused)".encode() in rerun.stderr,
                  f"rerun reuses the {done_before} points done before the signal")

# A signal before any point runs, while the sweep still checks its points' scenarios: a wrapper
# named formation-sim marks each `check` call and makes it slow (3 s: room for a loaded
# machine), so the signal lands there.
for sig, name in ((signal.SIGINT, "SIGINT"), (signal.SIGTERM, "SIGTERM")):
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "sw")
        marker = os.path.join(work, "checking")
        wrapper = os.path.join(work, "bin", "formation-sim")
        os.makedirs(os.path.dirname(wrapper))
        with open(wrapper, "w") as f:
            f.write(f'#!/bin/bash\n[[ $1 == check ]] && {{ : >"{marker}"; sleep 3; }}\n'
                    f'exec "{os.path.abspath(exe)}" "$@"\n')
        os.chmod(wrapper, 0o755)
        early_args = [sweep, scenario, "--grid", "mpc.e_max=1,2", "--exe", wrapper, "-o", out]
        sweep_proc = subprocess.Popen(early_args, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.PIPE, start_new_session=True)
        deadline = time.time() + 20
        while time.time() < deadline and not os.path.exists(marker):
            time.sleep(0.02)
        check(os.path.exists(marker), f"{name} while checking: the sweep is checking its points")
        err = signal_and_wait(sweep_proc, sig)
        check(sweep_proc.returncode == 130,
              f"{name} while checking: sweep exits 130 (got {sweep_proc.returncode})")
        check(b"interrupted before any point ran" in err,
              f"{name} while checking: says so ({err.decode(errors='replace').strip()[-200:]})")
        left = processes_naming(work)
        check(not left, f"{name} while checking: no process outlives it (left: {left})")
        files = sorted(os.path.relpath(p, out) for p in snapshot(out))
        check(not any(".tmp." in f or f.endswith(".h5") for f in files),
              f"{name} while checking: no temporary file and no point result ({files})")

print(f"sweep interrupt: {failures} failed")
sys.exit(1 if failures else 0)
