#!/usr/bin/python3
"""One metric of a sweep against one swept key: a line per controller, a panel per combination
of the other swept keys' values.

    scripts/plot_sweep.py SWEEP.csv --x KEY [--metric iae_m_s] [-o FILE.png] [--logx]

SWEEP.csv is scripts/sweep.sh's table (or any file of `formation-sim run --summary-csv` rows):
columns scenario, controller, the --set keys, completed, then the metrics. A key counts as swept
when it takes more than one value; the others are fixed and named in the title. Values of --x
are plotted on a numeric axis when they are all numbers, else as categories in table order.
Default output: <metric>_vs_<KEY>.png beside the CSV. Exit 2 on unusable input.
"""

import argparse
import csv
import math
import os
import sys
import tempfile

EXIT_INPUT = 2
EXIT_IO = 3
CONTROLLER_COLOURS = {"smpc": "tab:blue", "mmpc": "tab:orange"}
EXTRA_COLOURS = ["tab:green", "tab:red", "tab:purple", "tab:brown"]


class InputError(Exception):
    pass


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def read_sweep(path):
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise InputError(f"{path}: empty file") from None
        rows = []
        for line_no, row in enumerate(reader, start=2):
            if not row:
                continue
            if len(row) != len(header):
                raise InputError(f"{path}:{line_no}: {len(row)} fields, the header has "
                                 f"{len(header)}")
            rows.append(dict(zip(header, row)))
    for col in ("scenario", "controller", "completed"):
        if col not in header:
            raise InputError(f"{path}: column '{col}' missing: not a formation-sim summary CSV "
                             f"(header: {','.join(header[:6])}...)")
    if not rows:
        raise InputError(f"{path}: no data rows")
    # The --set keys sit between `controller` and `completed` (formation-sim's column order).
    set_keys = header[header.index("controller") + 1:header.index("completed")]
    metrics = header[header.index("completed") + 1:]
    return header, rows, set_keys, metrics


def unique_in_order(values):
    seen, out = set(), []
    for v in values:
        if v not in seen:
            seen.add(v)
            out.append(v)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description="Plot a metric of a formation-sim sweep.")
    parser.add_argument("csv", help="sweep table (scripts/sweep.sh writes DIR/sweep.csv)")
    parser.add_argument("--x", required=True, help="the swept key for the horizontal axis")
    parser.add_argument("--metric", default="iae_m_s", help="metric column (default iae_m_s)")
    parser.add_argument("-o", "--output", help="PNG to write (default beside the CSV)")
    parser.add_argument("--logx", action="store_true", help="logarithmic x axis")
    parser.add_argument("--dpi", type=int, default=110)
    args = parser.parse_args(argv)

    try:
        header, rows, set_keys, metrics = read_sweep(args.csv)
        if args.x not in set_keys:
            raise InputError(f"{args.csv}: --x {args.x}: not a --set key of this table "
                             f"(keys: {', '.join(set_keys) or 'none'})")
        if args.metric not in metrics:
            raise InputError(f"{args.csv}: --metric {args.metric}: no such column "
                             f"(metrics: {', '.join(metrics)})")
        bad = [r for r in rows if r[args.metric] and as_number(r[args.metric]) is None]
        if bad:
            raise InputError(f"{args.csv}: --metric {args.metric}: value "
                             f"'{bad[0][args.metric]}' is not a number")
    except InputError as err:
        print(f"plot_sweep.py: {err}", file=sys.stderr)
        return EXIT_INPUT

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    group_keys = ["scenario"] + set_keys
    values = {k: unique_in_order(r[k] for r in rows) for k in group_keys}
    panel_keys = [k for k in group_keys if k != args.x and len(values[k]) > 1]
    fixed = [f"{k}={values[k][0]}" for k in group_keys if k != args.x and len(values[k]) == 1]
    controllers = unique_in_order(r["controller"] for r in rows)
    x_values = values[args.x]
    numeric_x = all(as_number(v) is not None for v in x_values)
    x_pos = ({v: as_number(v) for v in x_values} if numeric_x
             else {v: i for i, v in enumerate(x_values)})

    panels = unique_in_order(tuple(r[k] for k in panel_keys) for r in rows)
    n = len(panels)
    ncols = min(n, 3)
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.6 * ncols + 0.6, 3.6 * nrows + 0.8),
                             squeeze=False, constrained_layout=True)
    for p, panel in enumerate(panels):
        ax = axes[p // ncols][p % ncols]
        in_panel = [r for r in rows if tuple(r[k] for k in panel_keys) == panel]
        for i, cn in enumerate(controllers):
            pts = sorted((x_pos[r[args.x]], as_number(r[args.metric]) if r[args.metric] else
                          float("nan")) for r in in_panel if r["controller"] == cn)
            if not pts:
                continue
            ax.plot([q[0] for q in pts], [q[1] for q in pts], marker="o", ms=4,
                    ls="-" if i == 0 else "--",
                    color=CONTROLLER_COLOURS.get(cn, EXTRA_COLOURS[i % len(EXTRA_COLOURS)]),
                    label=cn.upper())
        ax.set_title(", ".join(f"{k}={v}" for k, v in zip(panel_keys, panel)) or "all points",
                     fontsize="medium")
        ax.set_xlabel(args.x)
        ax.set_ylabel(args.metric)
        ax.grid(True, alpha=0.3)
        if args.logx and numeric_x:
            ax.set_xscale("log")
        if not numeric_x:
            ax.set_xticks(range(len(x_values)))
            ax.set_xticklabels(x_values)
        ax.legend(loc="best", fontsize="small")
    for p in range(n, nrows * ncols):
        axes[p // ncols][p % ncols].set_visible(False)
    fig.suptitle(f"{args.metric} against {args.x}" + (f" ({', '.join(fixed)})" if fixed else ""))

    out = args.output or os.path.join(os.path.dirname(os.path.abspath(args.csv)),
                                      f"{args.metric}_vs_{args.x}.png")
    folder = os.path.dirname(os.path.abspath(out))
    try:
        os.makedirs(folder, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".plot_sweep.", suffix=".png", dir=folder)
        os.close(fd)
        try:
            fig.savefig(tmp, dpi=args.dpi, format="png")
            os.replace(tmp, out)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
    except OSError as err:
        print(f"plot_sweep.py: cannot write {out}: {err}", file=sys.stderr)
        return EXIT_IO
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
