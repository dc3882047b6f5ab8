#!/usr/bin/python3
"""The run progress bar on stderr:
  progress_test.py FORMATION_SIM SOURCE_DIR
- stderr a pipe (not a terminal), a run of several seconds: nothing at all on stderr;
- stderr a pseudo-terminal: a bar appears (after the first second), redrawn in place with '\\r',
  far fewer redraws than steps (no per-step output); the run is then stopped with SIGINT;
- stderr a pseudo-terminal with --quiet: nothing.
Prints "N passed, M failed"."""
import os
import pty
import re
import select
import signal
import subprocess
import sys
import tempfile
import time

exe, src = sys.argv[1], sys.argv[2]
scenario = os.path.join(src, "scenarios", "paper_turn.yaml")
results = {"passed": 0, "failed": 0}


def report(ok, what):
    results["passed" if ok else "failed"] += 1
    print(("ok   " if ok else "FAIL ") + what)


def long_run(out, *extra):
    # At horizon 60 (a 120-variable QP) a step takes milliseconds: the run lasts minutes on any machine, so it
    # is still running (well past the first second) when the test stops it with SIGINT.
    return [exe, "run", scenario, "-o", out, "--controllers", "smpc", "--set", "duration=100000",
            "--set", "mpc.horizon=60", *extra]


def read_pty_until(master, proc, pattern, limit_s):
    """Reads the terminal until `pattern` shows or `limit_s` passes (a generous upper bound, not a
    timing assertion: the bar must appear once the run has lasted a second)."""
    data = b""
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline and proc.poll() is None:
        ready, _, _ = select.select([master], [], [], 0.2)
        if ready:
            try:
                data += os.read(master, 65536)
            except OSError:
                break
            if re.search(pattern, data):
                break
    return data


def drain(master):
    data = b""
    while True:
        ready, _, _ = select.select([master], [], [], 0.5)
        if not ready:
            return data
        try:
            chunk = os.read(master, 65536)
        except OSError:
            return data
        if not chunk:
            return data
        data += chunk


with tempfile.TemporaryDirectory() as work:
    # 1. Not a terminal: a run of ~3 s (stopped by SIGINT) writes nothing on stderr but the
    #    interruption notice.
    p = subprocess.Popen(long_run(os.path.join(work, "pipe.h5")), stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    time.sleep(3)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    report(p.returncode == 130, f"pipe: exit {p.returncode} after SIGINT")
    report(b"\r" not in err and b"steps" not in err and b"%" not in err,
           f"pipe: no progress output on stderr (got {err[:200]!r})")

    # 2. A terminal: the bar appears, then SIGINT.
    master, slave = pty.openpty()
    p = subprocess.Popen(long_run(os.path.join(work, "tty.h5")), stdout=subprocess.DEVNULL,
                         stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    seen = read_pty_until(master, p, rb"\d+/\d+ steps", 60)
    time.sleep(1)  # a few more redraws
    p.send_signal(signal.SIGINT)
    p.wait(timeout=120)
    seen += drain(master)
    os.close(master)
    report(p.returncode == 130, f"tty: exit {p.returncode} after SIGINT")
    draws = re.findall(rb"\r[^\r]*?(\d+)/(\d+) steps", seen)
    report(len(draws) >= 1, f"tty: a progress bar was drawn ({len(draws)} redraws)")
    if draws:
        done = max(int(d[0]) for d in draws)
        total = int(draws[-1][1])
        report(total == 500000, f"tty: total steps {total} = 100000 s / 0.2 s")
        report(len(draws) * 5 < done, f"tty: {len(draws)} redraws for {done} steps (not per step)")
        report(b"smpc (1/1)" in seen, "tty: the bar names the controller")

    # 3. A terminal with --quiet: nothing.
    master, slave = pty.openpty()
    p = subprocess.Popen(long_run(os.path.join(work, "quiet.h5"), "--quiet"),
                         stdout=subprocess.DEVNULL, stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    time.sleep(3)
    p.send_signal(signal.SIGINT)
    p.wait(timeout=120)
    seen = drain(master)
    os.close(master)
    report(p.returncode == 130, f"tty --quiet: exit {p.returncode}")
    report(b"steps" not in seen and b"%" not in seen, f"tty --quiet: no bar (got {seen[:200]!r})")

print(f"{results['passed']} passed, {results['failed']} failed")
sys.exit(1 if results["failed"] else 0)
