#!/usr/bin/python3
"""compare_csv.py A.csv B.csv : same header and the same rows in the same order, every column
compared as text except the timing columns (solve_time_*_us, qp_time_*_us), which differ from
run to run. Exit 0 when equal, 1 (naming the first difference) when not."""
import csv
import re
import sys

TIMING = re.compile(r"^(solve_time|qp_time)_.*_us$")


def rows(path):
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    return table[0], table[1:]


def main(a, b):
    header_a, rows_a = rows(a)
    header_b, rows_b = rows(b)
    if header_a != header_b:
        print(f"headers differ:\n  {header_a}\n  {header_b}", file=sys.stderr)
        return 1
    if len(rows_a) != len(rows_b):
        print(f"{a}: {len(rows_a)} rows, {b}: {len(rows_b)}", file=sys.stderr)
        return 1
    keep = [i for i, h in enumerate(header_a) if not TIMING.match(h)]
    if len(keep) == len(header_a):
        print("no timing columns found: not a summary CSV?", file=sys.stderr)
        return 1
    for n, (ra, rb) in enumerate(zip(rows_a, rows_b), start=2):
        for i in keep:
            if ra[i] != rb[i]:
                print(f"line {n}, column {header_a[i]}: {ra[i]!r} vs {rb[i]!r}", file=sys.stderr)
                return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
