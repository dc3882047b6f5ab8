#!/usr/bin/python3
"""same_values.py OLD.h5 NEW.h5 [--ignore-root NAME]...: every dataset and every attribute of OLD
is in NEW with the same value (h5py, independent of formation-sim's reader). Numbers compare
by value, so a count stored as float64 in OLD equals the same count stored as int64 in NEW;
floats bit for bit (NaN equals NaN, -0.0 differs from 0.0). Timing datasets and metrics
(solve_time*, qp_time*) and the root created_utc are not compared. Prints what NEW adds and
what changed type, then "same values" and exits 0, or names the first difference and exits 1.
"""
import sys

import h5py
import numpy as np


def is_timing(name):
    leaf = name.rsplit("/", 1)[-1]
    return leaf.startswith("solve_time") or leaf.startswith("qp_time")


def same_number_arrays(x, y):
    x, y = np.asarray(x), np.asarray(y)
    if x.shape != y.shape:
        return False
    if x.dtype.kind in "OSU" or y.dtype.kind in "OSU":
        return x.tolist() == y.tolist()
    if x.dtype.kind in "iu" and y.dtype.kind in "iu":
        return np.array_equal(x, y)
    # One side float: compare as float64 (the integers are below 2^53), bit for bit.
    xf, yf = x.astype(np.float64), y.astype(np.float64)
    if x.dtype.kind in "iu" and not np.array_equal(xf.astype(x.dtype), x):
        return False
    if y.dtype.kind in "iu" and not np.array_equal(yf.astype(y.dtype), y):
        return False
    return (np.array_equal(xf, yf, equal_nan=True)
            and np.array_equal(np.signbit(xf), np.signbit(yf)))


def main(argv):
    ignore = {"created_utc"}
    args = []
    it = iter(argv)
    for a in it:
        if a == "--ignore-root":
            ignore.add(next(it))
        else:
            args.append(a)
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    old, new = args
    added, retyped = [], []
    with h5py.File(old, "r") as a, h5py.File(new, "r") as b:
        objects = [("/", a, b)]
        a.visititems(lambda n, o: objects.append((n, o, b.get(n))))
        b.visititems(lambda n, o: added.append(n) if n not in a else None)
        compared = 0
        for name, oa, ob in objects:
            if ob is None:
                print(f"{name}: missing in {new}")
                return 1
            for k, v in oa.attrs.items():
                if (name == "/" and k in ignore) or is_timing(k):
                    continue
                if k not in ob.attrs:
                    print(f"{name}@{k}: missing in {new}")
                    return 1
                if not same_number_arrays(v, ob.attrs[k]):
                    print(f"{name}@{k}: {v!r} in {old}, {ob.attrs[k]!r} in {new}")
                    return 1
                if np.asarray(v).dtype != np.asarray(ob.attrs[k]).dtype:
                    retyped.append(f"{name}@{k}")
                compared += 1
            for k in ob.attrs:
                if k not in oa.attrs:
                    added.append(f"{name}@{k}")
            if isinstance(oa, h5py.Dataset) and not is_timing(name):
                if not same_number_arrays(oa[()], ob[()]):
                    print(f"{name}: values differ")
                    return 1
                if oa.dtype != ob.dtype:
                    retyped.append(f"{name} ({oa.dtype} -> {ob.dtype})")
                compared += 1
    descriptions = [n for n in added if n.endswith("@description")]
    others = sorted({n.split("/", 1)[-1] if "/" in n.lstrip("/") else n
                     for n in added if not n.endswith("@description")})
    print(f"added in {new}: {len(descriptions)} description attributes; "
          f"{', '.join(others) or 'nothing else'}")
    print(f"stored with another type: {', '.join(retyped) or 'nothing'}")
    print(f"same values: {compared} datasets and attributes of {old}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
