#!/usr/bin/python3
"""Builds and checks result files for the compare/diff tests with h5py, a reader and writer
independent of formation-sim's own (src/io/result_writer.cpp, result_reader.cpp).

  result_fixture.py set-metrics FILE CONTROLLER NAME=VALUE...   overwrite metric attributes
  result_fixture.py perturb FILE CONTROLLER DATASET INDEX DELTA add DELTA to one value
  result_fixture.py drop-metric FILE GROUP NAME...              delete metric attributes of
                                                                /GROUP, or its datasets NAME
                                                                (a Monte Carlo per-run metric)
  result_fixture.py non-result FILE                             an HDF5 file without 'format'
  result_fixture.py check-json JSON FILE VERDICT TOLERANCE      compare --json against h5py
"""
import json
import math
import sys

import h5py
import numpy as np


def set_metrics(path, controller, assignments):
    with h5py.File(path, "r+") as f:
        g = f[controller]
        for item in assignments:
            name, value = item.split("=", 1)
            if name not in g.attrs:
                sys.exit(f"{path}: /{controller} has no attribute {name}")
            g.attrs.modify(name, float(value))


def perturb(path, controller, dataset, index, delta):
    with h5py.File(path, "r+") as f:
        d = f[controller][dataset]
        values = d[...]
        values.flat[int(index)] += float(delta)
        d[...] = values


def drop_metric(path, group, names):
    with h5py.File(path, "r+") as f:
        g = f[group]
        for name in names:
            if name in g.attrs:
                del g.attrs[name]
            elif name in g:
                del g[name]
            else:
                sys.exit(f"{path}: /{group} has no attribute or dataset {name}")


def non_result(path):
    with h5py.File(path, "w") as f:
        f.create_dataset("data", data=np.arange(5.0))
        f.attrs["title"] = "some other program's file"


def same_number(json_value, h5_value):
    if json_value is None:
        return not math.isfinite(h5_value)
    return json_value == h5_value


def check_json(json_path, h5_path, verdict, tolerance):
    with open(json_path) as fp:
        doc = json.load(fp)
    problems = []
    with h5py.File(h5_path, "r") as f:
        groups = [k for k in f.keys() if isinstance(f[k], h5py.Group)]
        if sorted(doc["controllers"]) != sorted(groups):
            problems.append(f"controllers {doc['controllers']} != groups {groups}")
        metrics = {}
        for g in groups:
            attrs = {k: float(v) for k, v in f[g].attrs.items() if k != "status_text"}
            metrics[g] = attrs
            got = doc["metrics"][g]
            if set(got) != set(attrs):
                problems.append(f"{g}: metric names {sorted(got)} != {sorted(attrs)}")
            for k, v in attrs.items():
                if k in got and not same_number(got[k], v):
                    problems.append(f"{g}.{k}: json {got[k]} != h5py {v}")
        if "smpc" in metrics and "mmpc" in metrics:
            for k, s in metrics["smpc"].items():
                m = metrics["mmpc"].get(k)
                if m is None:
                    continue
                with np.errstate(divide="ignore", invalid="ignore"):
                    ratio = float(np.float64(m) / np.float64(s))
                if not same_number(doc["ratios"].get(k, "missing"), ratio):
                    problems.append(f"ratio {k}: json {doc['ratios'].get(k)} != {ratio}")
    if verdict == "null":
        verdict = None
    if doc["verdict"] != verdict:
        problems.append(f"verdict {doc['verdict']!r} != {verdict!r}")
    if doc["tolerance"] != float(tolerance):
        problems.append(f"tolerance {doc['tolerance']} != {tolerance}")
    for p in problems:
        print("check-json:", p)
    return 1 if problems else 0


def main(argv):
    cmd = argv[1]
    if cmd == "set-metrics":
        set_metrics(argv[2], argv[3], argv[4:])
    elif cmd == "perturb":
        perturb(*argv[2:7])
    elif cmd == "drop-metric":
        drop_metric(argv[2], argv[3], argv[4:])
    elif cmd == "non-result":
        non_result(argv[2])
    elif cmd == "check-json":
        return check_json(*argv[2:6])
    else:
        sys.exit(f"unknown command {cmd}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
