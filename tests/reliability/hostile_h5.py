#!/usr/bin/env python3
"""Hostile variants of a formation-sim result file, for the reader tests (docs/testing.md):
    hostile_h5.py GOOD.h5 FOLDER
writes FOLDER/<case>.h5 for each case below, each a copy of GOOD.h5 with one defect, and prints
"<case> <object path>" per line: the object a reader's error must name."""
import shutil
import sys

import h5py
import numpy as np


def replace(f, path, make):
    del f[path]
    make(f, path)


CASES = {
    # A hard link from a group to its parent: a reader that recurses never ends.
    "cycle": ("smpc/leader/loop", lambda f: f["smpc/leader"].__setitem__("loop", f["smpc"])),
    # A control character in a member name (ESC [31m recolours a terminal).
    "ctrl": ("a member named 'x\\x1b[31m'", lambda f: f["smpc"].create_group("x\x1b[31m")),
    # 10^12 float64 declared, nothing stored (chunked, never written): 8 TB if allocated.
    "huge": ("smpc/time", lambda f: replace(
        f, "smpc/time", lambda f, p: f.create_dataset(p, shape=(10**12,), dtype="f8",
                                                      chunks=(1024,)))),
    # Two dimensions whose product overflows 64 bits.
    "overflow": ("smpc/relative/x", lambda f: replace(
        f, "smpc/relative/x", lambda f, p: f.create_dataset(
            p, shape=(2**33, 2**33), dtype="f8", chunks=(1, 1)))),
    # Strings where numbers belong.
    "strings": ("smpc/time", lambda f: replace(
        f, "smpc/time", lambda f, p: f.create_dataset(p, data=np.array([b"a", b"b"])))),
    # An empty (null) dataspace.
    "null": ("smpc/time", lambda f: replace(
        f, "smpc/time", lambda f, p: f.create_dataset(p, data=h5py.Empty("f8")))),
    # A scalar where an array belongs.
    "scalar": ("smpc/time", lambda f: replace(
        f, "smpc/time", lambda f, p: f.create_dataset(p, data=1.0))),
    # A group where a dataset belongs.
    "group": ("smpc/time", lambda f: replace(f, "smpc/time", lambda f, p: f.create_group(p))),
}


def write_cases(cases, good, folder):
    """One damaged copy of `good` per case, FOLDER/NAME.h5; prints "NAME WHERE" lines."""
    for name, (where, damage) in cases.items():
        out = f"{folder}/{name}.h5"
        shutil.copyfile(good, out)
        with h5py.File(out, "r+") as f:
            damage(f)
        print(name, where)


if __name__ == "__main__":
    write_cases(CASES, sys.argv[1], sys.argv[2])
