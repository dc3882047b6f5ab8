#!/usr/bin/python3
"""Independent check of a formation-sim result file with h5py (docs/result-format.md).

usage: results_check_h5.py RESULT.h5 EXPECT.json

EXPECT.json (written by tests/io/results_file_test.cpp) holds the root strings, command_line,
included_files [[path, text]...], seed, dt, and per controller: completed, status_text, metrics
[[name, value, dtype]...], status_names, and datasets [{path, units, description, dtype, shape,
values}] (dtype float64, int64 or uint64; no description attribute when it is empty). Values are compared exactly (NaN equals NaN). Prints every
mismatch and exits 1, or prints OK.
"""
import json
import math
import sys

import h5py
import numpy as np


def main(h5_path, json_path):
    with open(json_path, encoding="utf-8") as f:
        want = json.load(f)
    errors = []

    def check(cond, message):
        if not cond:
            errors.append(message)

    def same_number(a, b):
        return (math.isnan(a) and math.isnan(b)) or a == b

    with h5py.File(h5_path, "r") as f:
        root = f.attrs
        expected_root = set(want["strings"]) | {"seed", "dt", "command_line", "included_files",
                                                "included_yaml"}
        check(set(root.keys()) == expected_root,
              f"root attributes {sorted(root.keys())}, expected {sorted(expected_root)}")
        for name, value in want["strings"].items():
            got = root.get(name)
            check(isinstance(got, str), f"root attribute {name}: {type(got).__name__}, expected str")
            check(got == value, f"root attribute {name} differs "
                                f"({len(got or '')} vs {len(value)} characters)")
        check(root.get("command_line") == want["command_line"],
              f"command_line {root.get('command_line')!r}, expected {want['command_line']!r}")
        paths = [str(x) for x in np.asarray(root.get("included_files"), dtype=object).ravel()]
        texts = [str(x) for x in np.asarray(root.get("included_yaml"), dtype=object).ravel()]
        check([list(t) for t in zip(paths, texts)] == want["included_files"] and
              len(paths) == len(texts), f"included_files {paths} (or their texts) differ")
        seed = root.get("seed")
        check(isinstance(seed, np.uint64), f"seed: {type(seed).__name__}, expected numpy.uint64")
        check(int(seed) == want["seed"], f"seed {seed}, expected {want['seed']}")
        dt = root.get("dt")
        check(isinstance(dt, np.float64), f"dt: {type(dt).__name__}, expected numpy.float64")
        check(dt == want["dt"], f"dt {dt}, expected {want['dt']}")

        names = [c["name"] for c in want["controllers"]]
        check(sorted(f.keys()) == sorted(names), f"root groups {list(f.keys())}, expected {names}")
        for c in want["controllers"]:
            name = c["name"]
            g = f.get(name)
            if not isinstance(g, h5py.Group):
                errors.append(f"/{name}: missing group")
                continue
            attrs = g.attrs
            expected_attrs = {m[0] for m in c["metrics"]} | {"completed", "status_text"}
            check(set(attrs.keys()) == expected_attrs,
                  f"/{name} attributes {sorted(attrs.keys())}, expected {sorted(expected_attrs)}")
            for metric, value, dtype in c["metrics"]:
                got = attrs.get(metric)
                check(type(got) is np.dtype(dtype).type,
                      f"/{name}@{metric}: {type(got).__name__}, expected numpy.{dtype}")
                check(got is not None and same_number(float(got), value),
                      f"/{name}@{metric} = {got}, expected {value}")
            completed = attrs.get("completed")
            check(isinstance(completed, np.integer),
                  f"/{name}@completed: {type(completed).__name__}, expected an integer")
            check(completed == c["completed"], f"/{name}@completed = {completed}")
            check(attrs.get("status_text") == c["status_text"]
                  and isinstance(attrs.get("status_text"), str),
                  f"/{name}@status_text = {attrs.get('status_text')!r}")

            solver = g.get("solver")
            if not isinstance(solver, h5py.Group):
                errors.append(f"/{name}/solver: missing group")
            else:
                sn = solver.attrs.get("status_names")
                got = [] if sn is None else list(np.asarray(sn, dtype=object).ravel())
                check(all(isinstance(s, str) for s in got),
                      f"/{name}/solver@status_names elements are not all str: {got!r}")
                check(sn is not None and np.asarray(sn).ndim == 1,
                      f"/{name}/solver@status_names is not a 1-D array")
                check(got == c["status_names"],
                      f"/{name}/solver@status_names = {got}, expected {c['status_names']}")

            found = []
            g.visititems(lambda p, obj: found.append(p) if isinstance(obj, h5py.Dataset) else None)
            wanted_paths = [d["path"] for d in c["datasets"]]
            check(sorted(found) == sorted(wanted_paths),
                  f"/{name} datasets {sorted(found)}, expected {sorted(wanted_paths)}")
            for d in c["datasets"]:
                where = f"/{name}/{d['path']}"
                ds = g.get(d["path"])
                if not isinstance(ds, h5py.Dataset):
                    errors.append(f"{where}: missing dataset")
                    continue
                check(ds.dtype == np.dtype(d["dtype"]),
                      f"{where}: dtype {ds.dtype}, expected {d['dtype']}")
                description = ds.attrs.get("description")
                if d["description"]:
                    check(description == d["description"],
                          f"{where}@description = {description!r}, expected {d['description']!r}")
                else:
                    check(description is None, f"{where}@description present: {description!r}")
                check(list(ds.shape) == d["shape"], f"{where}: shape {ds.shape}, expected {d['shape']}")
                units = ds.attrs.get("units")
                check(isinstance(units, str) and units == d["units"],
                      f"{where}@units = {units!r}, expected {d['units']!r}")
                values = ds[()].ravel()
                if values.dtype.kind in "iu":  # integers: exact as Python ints
                    check([int(v) for v in values] == [int(v) for v in d["values"]],
                          f"{where}: values differ")
                    continue
                expected = np.array(d["values"], dtype=np.float64)
                check(values.shape == expected.shape
                      and np.array_equal(values, expected, equal_nan=True)
                      and np.array_equal(np.signbit(values), np.signbit(expected)),
                      f"{where}: values differ")

    if errors:
        for e in errors:
            print("MISMATCH:", e)
        return 1
    print("OK", h5_path)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
