#!/usr/bin/python3
"""A sweep's figures: one metric against one swept key (a line per controller, a panel per
combination of the other swept keys' values), or, for a 2-D grid, a heat map of the MMPC / SMPC
ratio of a metric (default IAE) over the two swept keys.

    scripts/plot_sweep.py SWEEP.csv --x KEY [--metric iae_m_s] [-o FILE.png] [--logx]
    scripts/plot_sweep.py SWEEP.csv --map [X_KEY Y_KEY] [--metric iae_m_s] [-o FILE.png]
    scripts/plot_sweep.py SWEEP.csv          (a table with exactly two swept keys: the map)

SWEEP.csv is scripts/sweep.sh's table (or any file of `formation-sim run --summary-csv` rows):
columns scenario, controller, the --set keys, completed, then the metrics. A key counts as swept
when it takes more than one value; the others are fixed and named in the title. Values of --x
are plotted on a numeric axis when they are all numbers, else as categories in table order; the
map's axes are the values in table order. Axes carry the key's name and units: a scenario key's
units from `formation-sim schema` (--exe, default the build tree's, else formation-sim on PATH;
without it the labels have no units and a note says so), a metric's from its name's suffix
(_m_s m·s, _m m, _s s, _us µs). The map's cells hold mmpc / smpc of the metric: below 1 (blue)
MMPC is better; a point without both values is grey. Default output: <metric>_vs_<KEY>.png, or
<metric>_ratio_<X>_<Y>.png, beside the CSV. Exit 2 on unusable input.
"""

import argparse
import csv
import math
import os
import re
import shutil
import subprocess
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


METRIC_UNITS = [("_m_s", "m·s"), ("_us", "µs"), ("_m", "m"), ("_s", "s")]


def metric_units(name):
    """A metric's units from its name's suffix (docs/result-format.md, Metrics), or ""."""
    for suffix, units in METRIC_UNITS:
        if name.endswith(suffix):
            return units
    return ""


def schema_units(exe):
    """{dotted key: units} from `formation-sim schema` (its Markdown table), or None when the
    program cannot be run. List indices are written [] (leader.path[].turn_rate)."""
    try:
        out = subprocess.run([exe, "schema"], capture_output=True, text=True, timeout=30,
                             check=True).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    units = {}
    for line in out.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 3 and cells[0].startswith("`") and cells[0].endswith("`"):
            units[cells[0].strip("`")] = cells[2]
    return units


def key_units(key, units):
    """The units of a --set key (mpc.e_max, leader.path[1].turn_rate) in the schema's table."""
    if units is None:
        return ""
    return units.get(re.sub(r"\[[0-9]+\]", "[]", key), "")


def label(name, units):
    return f"{name} ({units})" if units and units != "1" else name


def default_exe():
    here = os.path.dirname(os.path.abspath(__file__))
    built = os.path.join(here, "..", "build", "apps", "formation-sim", "formation-sim")
    if os.access(built, os.X_OK):
        return built
    return shutil.which("formation-sim") or built


def ratio_grid(rows, x_key, y_key, metric, numerator="mmpc", denominator="smpc"):
    """x values, y values (table order) and the grid ratio[y][x] of numerator / denominator of
    `metric` per point; NaN where a point lacks either value or the denominator is 0."""
    xs = unique_in_order(r[x_key] for r in rows)
    ys = unique_in_order(r[y_key] for r in rows)
    values = {}
    for r in rows:
        v = as_number(r[metric]) if r[metric] else None
        if v is not None:
            values[(r[x_key], r[y_key], r["controller"])] = v
    grid = []
    for y in ys:
        line = []
        for x in xs:
            a, b = values.get((x, y, numerator)), values.get((x, y, denominator))
            line.append(a / b if a is not None and b not in (None, 0.0) else float("nan"))
        grid.append(line)
    return xs, ys, grid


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
    parser.add_argument("--x", help="the swept key for the horizontal axis (line plot)")
    parser.add_argument("--map", nargs="*", metavar="KEY",
                        help="heat map of mmpc / smpc of --metric over two swept keys "
                             "(default: the table's two swept keys)")
    parser.add_argument("--exe", default=None,
                        help="formation-sim, for the keys' units (default: the build tree's)")
    parser.add_argument("--metric", default="iae_m_s", help="metric column (default iae_m_s)")
    parser.add_argument("-o", "--output", help="PNG to write (default beside the CSV)")
    parser.add_argument("--logx", action="store_true", help="logarithmic x axis")
    parser.add_argument("--dpi", type=int, default=110)
    args = parser.parse_args(argv)

    try:
        header, rows, set_keys, metrics = read_sweep(args.csv)
        swept = [k for k in set_keys if len(unique_in_order(r[k] for r in rows)) > 1]
        if args.map is not None or args.x is None:
            keys = args.map or swept
            if args.x is not None:
                raise InputError("--x and --map: give one of the two")
            if len(keys) != 2:
                raise InputError(f"{args.csv}: the map needs two swept keys, found "
                                 f"{len(keys)} ({', '.join(keys) or 'none'}); give --map X Y "
                                 f"or --x KEY for a line plot")
            for k in keys:
                if k not in set_keys:
                    raise InputError(f"{args.csv}: --map {k}: not a --set key of this table "
                                     f"(keys: {', '.join(set_keys) or 'none'})")
            extra = [k for k in swept if k not in keys]
            if extra:
                raise InputError(f"{args.csv}: --map {' '.join(keys)}: {', '.join(extra)} "
                                 f"varies too (one map is one 2-D grid; filter the table)")
            args.map = keys
        elif args.x not in set_keys:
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

    units = schema_units(args.exe or default_exe())
    if units is None:
        print(f"plot_sweep.py: note: cannot run {args.exe or default_exe()} schema: axis labels "
              f"without the keys' units (give --exe)", file=sys.stderr)
    if args.map:
        return draw_map(args, rows, set_keys, units, plt)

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
        ax.set_xlabel(label(args.x, key_units(args.x, units)))
        ax.set_ylabel(label(args.metric, metric_units(args.metric)))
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
    return save(fig, out, args.dpi)


def draw_map(args, rows, set_keys, units, plt):
    """The heat map of mmpc / smpc of the metric over the two keys of args.map."""
    import matplotlib.colors as mcolors
    import matplotlib.ticker as mticker
    import numpy as np

    x_key, y_key = args.map
    xs, ys, grid = ratio_grid(rows, x_key, y_key, args.metric)
    ratio = np.array(grid, dtype=float)
    finite = ratio[np.isfinite(ratio)]
    # Centred on 1 (no difference), symmetric in log so 0.5 and 2 are equally far from white.
    spread = max(1.05, float(np.max(np.maximum(finite, 1.0 / finite)))) if finite.size else 2.0
    norm = mcolors.LogNorm(vmin=1.0 / spread, vmax=spread)
    cmap = plt.get_cmap("RdBu_r").copy()
    cmap.set_bad("0.8")
    fig, ax = plt.subplots(figsize=(1.2 * len(xs) + 3.2, 0.8 * len(ys) + 2.4),
                           constrained_layout=True)
    image = ax.pcolormesh(np.ma.masked_invalid(ratio), cmap=cmap, norm=norm,
                          edgecolors="white", linewidth=1)
    for j in range(len(ys)):
        for i in range(len(xs)):
            text = "n/a" if not np.isfinite(ratio[j, i]) else f"{ratio[j, i]:.4g}"
            ax.text(i + 0.5, j + 0.5, text, ha="center", va="center", fontsize="small")
    ax.set_xticks([i + 0.5 for i in range(len(xs))])
    ax.set_xticklabels(xs)
    ax.set_yticks([j + 0.5 for j in range(len(ys))])
    ax.set_yticklabels(ys)
    ax.set_xlabel(label(x_key, key_units(x_key, units)))
    ax.set_ylabel(label(y_key, key_units(y_key, units)))
    bar = fig.colorbar(image, ax=ax)
    bar.set_label(f"MMPC / SMPC {args.metric} (< 1: MMPC better)")
    plain = mticker.FormatStrFormatter("%.3g")  # 0.98, not 9.8 x 10^-1
    bar.ax.yaxis.set_major_formatter(plain)
    bar.ax.yaxis.set_minor_formatter(plain)
    others = [k for k in ["scenario"] + set_keys if k not in (x_key, y_key)]
    fixed = [f"{k}={rows[0][k]}" for k in others if len({r[k] for r in rows}) == 1]
    ax.set_title(f"{args.metric}: MMPC / SMPC" + (f"\n({', '.join(fixed)})" if fixed else ""),
                 fontsize="medium")
    out = args.output or os.path.join(os.path.dirname(os.path.abspath(args.csv)),
                                      f"{args.metric}_ratio_{x_key}_{y_key}.png")
    return save(fig, out, args.dpi)


def save(fig, out, dpi):
    """Writes the figure atomically (a temporary file renamed into place)."""
    folder = os.path.dirname(os.path.abspath(out))
    try:
        os.makedirs(folder, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".plot_sweep.", suffix=".png", dir=folder)
        os.close(fd)
        try:
            fig.savefig(tmp, dpi=dpi, format="png")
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
