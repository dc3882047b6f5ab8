#!/usr/bin/python3
"""Independent reader (h5py) of formation-sim result files, for the CLI tests.

  check_result.py layout FILE CONTROLLER...   every dataset/attribute of docs/result-format.md
  check_result.py same FILE_A FILE_B          identical data, timing figures and created_utc aside
  check_result.py noise_free FILE             relative_measured equals relative (noise 0)
  check_result.py attr FILE NAME              print a root attribute
  check_result.py command_line FILE ARG...    the command_line attribute, split as a POSIX shell
                                              does (shlex), is argv[0] followed by ARG...
  check_result.py includes FILE BASE PATH...  included_files are PATH... (relative to BASE) and
                                              included_yaml their texts as on disk
Exits 1 with a message on the first mismatch.
"""
import os
import shlex
import sys

import h5py
import numpy as np

SAMPLE_SERIES = ["time", "leader/x", "leader/y", "leader/heading", "leader/speed", "follower/x",
                 "follower/y", "follower/heading", "relative/x", "relative/y",
                 "relative/heading_error", "relative_measured/x", "relative_measured/y",
                 "reference/x", "reference/y"]
STEP_SERIES = ["command/speed", "command/turn_rate", "solver/solve_time_us", "solver/qp_time_us",
               "solver/iterations", "solver/status", "solver/objective", "correction/x",
               "correction/y"]
# The suffix of a metric's name gives its units (docs/result-format.md, "Metrics").
UNIT_SUFFIXES = [("_m_s", "m s"), ("_us", "us"), ("_mps2", "m/s^2"), ("_rps2", "rad/s^2"),
                 ("_m", "m"), ("_s", "s")]
BETTER = {"lower", "higher", "none"}
ROOT_ATTRS = ["format", "scenario_name", "scenario_yaml", "resolved_yaml", "version",
              "dependencies", "created_utc", "seed", "dt", "command_line", "included_files",
              "included_yaml"]
INTEGER_SERIES = {"solver/iterations", "solver/status"}     # int64 (counts, codes)
INTEGER_METRICS = {"qp_failures", "qp_iterations_max", "num_models", "completed",
                   "packets_lost"}
TIMING = {"solver/solve_time_us", "solver/qp_time_us"}


def fail(msg):
    print("check_result:", msg)
    sys.exit(1)


def text_list(values):
    return [v.decode() if isinstance(v, bytes) else str(v) for v in values]


def metric_table(f):
    """{name: (units, better)} from the root attributes metric_names, metric_units and
    metric_better, each checked: three string arrays of one length, units as the name's suffix
    says (no suffix: a count, units ''), better lower, higher or none."""
    for a in ("metric_names", "metric_units", "metric_better"):
        if a not in f.attrs:
            fail(f"root attribute {a} missing")
    names, units, better = (text_list(f.attrs[a]) for a in
                            ("metric_names", "metric_units", "metric_better"))
    if not len(names) == len(units) == len(better) or len(set(names)) != len(names):
        fail(f"metric_names/units/better: lengths {len(names)}, {len(units)}, {len(better)}")
    for n, u, b in zip(names, units, better):
        want = next((unit for suffix, unit in UNIT_SUFFIXES if n.endswith(suffix)), "")
        if u != want or b not in BETTER:
            fail(f"metric {n}: units {u!r} (expected {want!r}), better {b!r}")
    table = dict(zip(names, zip(units, better)))
    # A Monte Carlo file also names its per-run-only metrics (/monte_carlo/<controller>/<name>,
    # e.g. the pairing checks): those no controller group holds as an attribute.
    mc = f.get("monte_carlo")
    if mc is not None:
        per_run = {n for c in mc if isinstance(mc[c], h5py.Group) and c != "varied" for n in mc[c]}
        attrs = {a for c in f if c != "monte_carlo" for a in f[c].attrs}
        missing = set(table) - per_run - attrs
        if missing:
            fail(f"metric_names {sorted(missing)}: in no group of the file")
        table = {n: v for n, v in table.items() if n in attrs}
    return table


def check_group(g, c, dt, metrics):
    """One controller's (or one follower's) group: the per-controller layout."""
    k_plus_1 = g["time"].shape[0]
    if not np.allclose(g["time"][:], dt * np.arange(k_plus_1), rtol=0, atol=1e-9):
        fail(f"{c}/time is not k dt")
    for name in SAMPLE_SERIES + STEP_SERIES:
        if name not in g:
            fail(f"{c}/{name} missing")
        d = g[name]
        dtype = np.int64 if name in INTEGER_SERIES else np.float64
        if d.dtype != dtype or "units" not in d.attrs:
            fail(f"{c}/{name}: dtype {d.dtype}, attrs {list(d.attrs)}")
        want = k_plus_1 if name in SAMPLE_SERIES else k_plus_1 - 1
        if d.shape != (want,):
            fail(f"{c}/{name}: shape {d.shape}, expected ({want},)")
    def every_dataset(name, obj):
        if isinstance(obj, h5py.Dataset):
            text = obj.attrs.get("description")
            if not isinstance(text, str) or not text.endswith(".") or len(text) > 100:
                fail(f"{c}/{name}: description {text!r} (one short sentence expected)")
    g.visititems(every_dataset)
    if "command/time" not in g or not np.array_equal(g["command/time"][:], g["time"][:-1]):
        fail(f"{c}/command/time is not the time of the K command samples")
    held = {a for a in g.attrs if a not in ("completed", "status_text")}
    if held != set(metrics):
        fail(f"{c}: metric attributes {sorted(held)}, but the file's metric_names are "
             f"{sorted(metrics)}")
    for m in list(metrics) + ["completed"]:
        integer = isinstance(g.attrs[m], np.integer)
        if integer != (m in INTEGER_METRICS):
            fail(f"{c}@{m}: type {type(g.attrs[m]).__name__}")
    if int(g.attrs["completed"]) != 1:
        fail(f"{c}: completed = {g.attrs['completed']}")
    names = list(g["solver"].attrs["status_names"])
    if names[0] != "optimal":
        fail(f"{c}: status_names {names}")
    psi = g["relative/heading_error"][:]
    if np.any(psi <= -np.pi) or np.any(psi > np.pi):
        fail(f"{c}: heading_error not wrapped")
    if c.split("/")[0] == "mmpc":
        s = g["model_set/time"].shape[0]
        if s != int(g.attrs["num_models"]):
            fail("model_set size differs from num_models")
        w = g["model_set/weights"]
        if w.shape != (k_plus_1 - 1, s):
            fail(f"weights shape {w.shape}")
        if not np.allclose(w[:].sum(axis=1), 1.0, atol=1e-12):
            fail("weights rows do not sum to 1")
    elif "model_set" in g:
        fail(f"{c} has a model_set")


def layout(path, controllers):
    with h5py.File(path, "r") as f:
        for a in ROOT_ATTRS:
            if a not in f.attrs:
                fail(f"root attribute {a} missing")
        if f.attrs["format"] != "formation-sim/1":
            fail(f"format is {f.attrs['format']!r}")
        groups = sorted(k for k in f.keys())
        if groups != sorted(controllers):
            fail(f"controller groups {groups}, expected {sorted(controllers)}")
        dt = float(f.attrs["dt"])
        metrics = metric_table(f)
        for c in controllers:
            check_group(f[c], c, dt, metrics)
    print(f"layout ok: {path} ({', '.join(controllers)})")


def command_line(path, args):
    with h5py.File(path, "r") as f:
        words = shlex.split(f.attrs["command_line"])
    if words[1:] != args or not words[0].endswith("formation-sim"):
        fail(f"command_line splits to {words}, expected formation-sim then {args}")
    print(f"command_line ok: {len(words)} words")


def includes(path, base, files):
    with h5py.File(path, "r") as f:
        paths = [str(p) for p in f.attrs["included_files"]]
        texts = [str(t) for t in f.attrs["included_yaml"]]
    if paths != files:
        fail(f"included_files {paths}, expected {files}")
    for p, t in zip(paths, texts):
        with open(os.path.join(base, p), encoding="utf-8") as src:
            if src.read() != t:
                fail(f"included_yaml of {p} differs from the file")
    print(f"includes ok: {paths}")


def followers(path, controllers, names):
    """The `followers:` layout: /<controller> with the pairwise separations, recomputed here
    from the aircraft positions, and /<controller>/<follower> each with the per-controller
    layout."""
    with h5py.File(path, "r") as f:
        if sorted(f.keys()) != sorted(controllers):
            fail(f"controller groups {sorted(f.keys())}, expected {sorted(controllers)}")
        dt = float(f.attrs["dt"])
        metrics = metric_table(f)
        for c in controllers:
            g = f[c]
            members = [k for k in g.keys() if "completed" in g[k].attrs]
            if members != names:
                fail(f"{c}: followers {members}, expected {names}")
            for n in names:
                check_group(g[n], f"{c}/{n}", dt, metrics)
            tracks = [("leader", g[names[0]]["leader/x"][:], g[names[0]]["leader/y"][:])]
            tracks += [(n, g[n]["follower/x"][:], g[n]["follower/y"][:]) for n in names]
            smallest = np.inf
            pairs = 0
            for i in range(len(tracks)):
                for j in range(i + 1, len(tracks)):
                    key = f"separation/{tracks[i][0]}-{tracks[j][0]}"
                    if key not in g:
                        fail(f"{c}/{key} missing")
                    want = np.hypot(tracks[i][1] - tracks[j][1], tracks[i][2] - tracks[j][2])
                    if not np.allclose(g[key][:], want, rtol=1e-12, atol=1e-9):
                        fail(f"{c}/{key} differs from the positions")
                    smallest = min(smallest, want.min())
                    pairs += 1
            if len(g["separation"].keys()) != pairs:
                fail(f"{c}: {len(g['separation'].keys())} separations, expected {pairs}")
            if not np.isclose(g.attrs["min_separation_m"], smallest, rtol=1e-12):
                fail(f"{c}: min_separation_m {g.attrs['min_separation_m']} != {smallest}")
            if int(g.attrs["completed"]) != 1 or int(g.attrs["num_followers"]) != len(names):
                fail(f"{c}: completed/num_followers attributes")
            if not isinstance(g.attrs["num_followers"], np.integer):
                fail(f"{c}: num_followers is not stored as an integer")
            for key in ["time"] + [f"separation/{k}" for k in g["separation"].keys()]:
                if not str(g[key].attrs.get("description", "")).endswith("."):
                    fail(f"{c}/{key}: no description")
    print(f"followers ok: {path} ({', '.join(controllers)}; {', '.join(names)})")


def same_group(a, group_a, b, group_b):
    """Every dataset of one group equals the other's, bit for bit (timing aside)."""
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        ga, gb = fa[group_a], fb[group_b]
        names_a, names_b = [], []
        ga.visit(lambda n: names_a.append(n) if isinstance(ga[n], h5py.Dataset) else None)
        gb.visit(lambda n: names_b.append(n) if isinstance(gb[n], h5py.Dataset) else None)
        if names_a != names_b:
            fail(f"datasets differ: {sorted(set(names_a) ^ set(names_b))}")
        for n in names_a:
            if any(n.endswith(t) for t in TIMING):
                continue
            if ga[n][()].tobytes() != gb[n][()].tobytes():
                fail(f"{group_a}/{n} differs from {group_b}/{n}")
    print(f"same_group ok: {a}:{group_a} == {b}:{group_b}")


def target_switch(path, group, k, x, y):
    """target/{x,y} change to (x, y) exactly at sample k."""
    with h5py.File(path, "r") as f:
        tx, ty = f[group]["target/x"][:], f[group]["target/y"][:]
        if not (tx[k] == x and ty[k] == y and (tx[k - 1] != x or ty[k - 1] != y)):
            fail(f"{group}: target at {k - 1}, {k}: ({tx[k-1]}, {ty[k-1]}), ({tx[k]}, {ty[k]})")
    print(f"target_switch ok: {group} at sample {k}")


def attr_equal(x, y):
    """Bit-equal numbers (NaN equals NaN), equal strings and string lists."""
    x, y = np.asarray(x), np.asarray(y)
    if x.dtype.kind in "OSU" or y.dtype.kind in "OSU":
        return x.tolist() == y.tolist()
    return x.tobytes() == y.tobytes()


def same(a, b):
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        for attr in ROOT_ATTRS:
            if attr != "created_utc" and not attr_equal(fa.attrs[attr], fb.attrs[attr]):
                fail(f"root attribute {attr} differs")
        names_a, names_b = [], []
        fa.visit(names_a.append)
        fb.visit(names_b.append)
        if names_a != names_b:
            fail("different object lists")
        for n in names_a:
            oa, ob = fa[n], fb[n]
            if isinstance(oa, h5py.Dataset) and not any(n.endswith(t) for t in TIMING):
                if oa[()].tobytes() != ob[()].tobytes():
                    fail(f"{n} differs")
            if isinstance(oa, h5py.Group):
                for k, v in oa.attrs.items():
                    if "time" in k and k.endswith("_us"):
                        continue
                    if not attr_equal(v, ob.attrs[k]):
                        fail(f"{n} attribute {k} differs")
    print(f"same ok: {a} == {b}")


def noise_free(path):
    with h5py.File(path, "r") as f:
        for c in f.keys():
            for ax in "xy":
                d = np.abs(f[f"{c}/relative_measured/{ax}"][:] - f[f"{c}/relative/{ax}"][:]).max()
                if d > 1e-9:
                    fail(f"{c}: measured differs from true by {d} with zero noise")
    print(f"noise_free ok: {path}")


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "layout":
        layout(sys.argv[2], sys.argv[3:])
    elif cmd == "followers":
        followers(sys.argv[2], sys.argv[3].split(","), sys.argv[4].split(","))
    elif cmd == "same_group":
        same_group(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5])
    elif cmd == "target_switch":
        target_switch(sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]),
                      float(sys.argv[6]))
    elif cmd == "same":
        same(sys.argv[2], sys.argv[3])
    elif cmd == "noise_free":
        noise_free(sys.argv[2])
    elif cmd == "command_line":
        command_line(sys.argv[2], sys.argv[3:])
    elif cmd == "includes":
        includes(sys.argv[2], sys.argv[3], sys.argv[4:])
    elif cmd == "attr":
        with h5py.File(sys.argv[2], "r") as f:
            print(f.attrs[sys.argv[3]])
    else:
        fail(f"unknown command {cmd}")
