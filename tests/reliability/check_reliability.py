#!/usr/bin/python3
"""Independent reader (h5py) of formation-sim result files for the reliability tests.

  check_reliability.py same_group FILE_A GROUP_A FILE_B GROUP_B
        every dataset and attribute of the two groups byte-identical (timing figures aside)
  check_reliability.py same_root FILE_A FILE_B
        root attributes identical except created_utc
  check_reliability.py prefix FILE_A GROUP FILE_B
        FILE_A's GROUP datasets are the first n samples / steps of FILE_B's (same group)
  check_reliability.py qp_failures FILE GROUP [FAILED_STEPS]
        completed = 1; qp_failures equals the count of non-zero solver/status; objective is NaN
        exactly there; commands respect (40); with FAILED_STEPS (k1,k2,...) those steps and
        only those failed, each with status 1 (infeasible)
  check_reliability.py stopped FILE GROUP SAMPLES|any STATUS_SUBSTRING
        completed = 0, status_text contains the text, SAMPLES samples (K+1) and SAMPLES-1 steps
  check_reliability.py completed FILE GROUP     completed = 1 and status_text "ok"
  check_reliability.py samples FILE GROUP       print the number of samples of the group
  check_reliability.py groups FILE G1,G2        the file's groups are exactly these
Exits 1 with a message on the first mismatch. (Adapted from tests/cli/check_result.py's `same`.)
"""
import sys

import h5py
import numpy as np

TIMING_DATASETS = {"solver/solve_time_us", "solver/qp_time_us"}


def fail(msg):
    print("check_reliability:", msg)
    sys.exit(1)


def is_timing_attr(name):
    return name.startswith("solve_time_") or name.startswith("qp_time_")


def datasets(group):
    out = {}
    group.visititems(lambda name, obj: out.__setitem__(name, obj) if isinstance(obj, h5py.Dataset)
                     else None)
    return out


def attrs_of(obj):
    return {k: obj.attrs[k] for k in obj.attrs}


def same_bytes(x, y):
    x, y = np.asarray(x), np.asarray(y)
    if x.dtype.kind in "OSU" or y.dtype.kind in "OSU":
        return x.shape == y.shape and np.array_equal(x, y)
    return x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes()


def compare_attrs(a, b, where, skip):
    aa, bb = attrs_of(a), attrs_of(b)
    keys_a = {k for k in aa if not skip(k)}
    keys_b = {k for k in bb if not skip(k)}
    if keys_a != keys_b:
        fail(f"{where}: attributes differ: {sorted(keys_a ^ keys_b)}")
    for k in sorted(keys_a):
        if not same_bytes(aa[k], bb[k]):
            fail(f"{where}: attribute {k}: {aa[k]!r} != {bb[k]!r}")


def same_group(fa, ga, fb, gb):
    with h5py.File(fa, "r") as a, h5py.File(fb, "r") as b:
        A, B = a[ga], b[gb]
        compare_attrs(A, B, ga, is_timing_attr)
        da, db = datasets(A), datasets(B)
        if set(da) != set(db):
            fail(f"datasets differ: {sorted(set(da) ^ set(db))}")
        for name in sorted(da):
            compare_attrs(da[name], db[name], f"{ga}/{name}", lambda k: False)
            if name in TIMING_DATASETS:
                if da[name].shape != db[name].shape:
                    fail(f"{name}: shape {da[name].shape} != {db[name].shape}")
                continue
            if not same_bytes(da[name][()], db[name][()]):
                fail(f"{ga}/{name} differs")
        subgroups = []
        A.visititems(lambda n, o: subgroups.append(n) if isinstance(o, h5py.Group) else None)
        for n in subgroups:
            compare_attrs(A[n], B[n], f"{ga}/{n}", lambda k: False)
    print(f"same_group ok: {fa}:{ga} == {fb}:{gb} ({len(da)} datasets)")


def same_root(fa, fb):
    with h5py.File(fa, "r") as a, h5py.File(fb, "r") as b:
        compare_attrs(a, b, "/", lambda k: k == "created_utc")
    print("same_root ok")


def prefix(fa, g, fb):
    with h5py.File(fa, "r") as a, h5py.File(fb, "r") as b:
        da, db = datasets(a[g]), datasets(b[g])
        n = a[g]["time"].shape[0]
        checked = 0
        for name in sorted(da):
            if name in TIMING_DATASETS or name.startswith("model_set"):
                continue
            x, y = da[name][()], db[name][()]
            m = x.shape[0]
            if m not in (n, n - 1) or y.shape[0] < m:
                fail(f"{name}: lengths {x.shape} vs {y.shape} (n = {n})")
            if x.tobytes() != y[:m].tobytes():
                i = int(np.argmax(~((x == y[:m]) | (np.isnan(x) & np.isnan(y[:m])))))
                fail(f"{g}/{name} differs first at index {i}: {x[i]!r} vs {y[i]!r}")
            checked += 1
    print(f"prefix ok: {checked} datasets of {n} samples")


def qp_failures(path, g, failed_steps=None):
    with h5py.File(path, "r") as f:
        G = f[g]
        if int(G.attrs["completed"]) != 1:
            fail(f"{g}: completed = {G.attrs['completed']}")
        status = G["solver/status"][()]
        objective = G["solver/objective"][()]
        failed = np.nonzero(status != 0)[0]
        if float(G.attrs["qp_failures"]) != len(failed):
            fail(f"qp_failures = {G.attrs['qp_failures']}, non-zero statuses: {len(failed)}")
        if not np.array_equal(np.nonzero(np.isnan(objective))[0], failed):
            fail("objective is not NaN exactly at the failed steps")
        lim = yaml_limits(f.attrs["resolved_yaml"])
        v = G["command/speed"][()]
        w = G["command/turn_rate"][()]
        v_prev = np.concatenate(([lim["v0"]], v[:-1]))
        if v.min() < lim["vmin"] or v.max() > lim["vmax"] or w.min() < lim["wmin"] or \
                w.max() > lim["wmax"] or np.max(np.abs(v - v_prev)) > lim["dv"] * (1 + 1e-12):
            fail("a command outside the limits (40)")
        if failed_steps is not None:
            want = np.array(sorted(failed_steps))
            if not np.array_equal(failed, want):
                fail(f"failed steps {failed.tolist()}, expected {want.tolist()}")
            if not np.all(status[want] == 1):
                fail(f"statuses at {want.tolist()}: {status[want].tolist()}, expected 1")
        print(f"qp_failures ok: {len(failed)} failed steps of {len(status)}, statuses "
              f"{sorted(set(int(s) for s in status[failed]))}")


def yaml_limits(text):
    """The few keys needed, from the resolved YAML (flat enough to read without a YAML lib)."""
    section, out = None, {}
    for line in (text.decode() if isinstance(text, bytes) else text).splitlines():
        if line and not line.startswith(" "):
            section = line.split(":")[0]
        key, _, value = line.strip().partition(":")
        value = value.split("#")[0].strip()
        if section == "limits" and key == "speed":
            out["vmin"], out["vmax"] = (float(x) for x in value.strip("[]").split(","))
        if section == "limits" and key == "turn_rate":
            out["wmin"], out["wmax"] = (float(x) for x in value.strip("[]").split(","))
        if section == "limits" and key == "speed_step":
            out["dv"] = float(value)
        if section == "follower" and key == "speed":
            out["v0"] = float(value)
    return out


def stopped(path, g, samples, text):
    with h5py.File(path, "r") as f:
        G = f[g]
        if int(G.attrs["completed"]) != 0:
            fail(f"{g}: completed = {G.attrs['completed']}, expected 0")
        status = G.attrs["status_text"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        if text not in status:
            fail(f"{g}: status_text {status!r} lacks {text!r}")
        n = G["time"].shape[0]
        if samples != "any" and n != int(samples):
            fail(f"{g}: {n} samples, expected {samples}")
        if G["command/speed"].shape[0] != n - 1:
            fail(f"{g}: {G['command/speed'].shape[0]} steps for {n} samples")
    print(f"stopped ok: {g} {n} samples, status {status!r}")


def completed(path, g):
    with h5py.File(path, "r") as f:
        G = f[g]
        status = G.attrs["status_text"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        if int(G.attrs["completed"]) != 1 or status != "ok":
            fail(f"{g}: completed = {G.attrs['completed']}, status {status!r}")
    print(f"completed ok: {g}")


def main():
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "same_group":
        same_group(*args)
    elif cmd == "same_root":
        same_root(*args)
    elif cmd == "prefix":
        prefix(*args)
    elif cmd == "qp_failures":
        qp_failures(args[0], args[1], [int(x) for x in args[2].split(",")] if len(args) > 2 else None)
    elif cmd == "stopped":
        stopped(*args)
    elif cmd == "completed":
        completed(*args)
    elif cmd == "samples":
        with h5py.File(args[0], "r") as f:
            print(f[args[1]]["time"].shape[0])
    elif cmd == "groups":
        with h5py.File(args[0], "r") as f:
            if sorted(f.keys()) != sorted(args[1].split(",")):
                fail(f"groups {sorted(f.keys())}, expected {args[1]}")
        print("groups ok")
    else:
        fail(f"unknown command {cmd}")


if __name__ == "__main__":
    main()
