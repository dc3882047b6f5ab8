"""Figures of formation-sim result files (docs/result-format.md), every controller on shared
axes; several files overlaid.

    python3 -m formation_sim.plot RESULT.h5 [MORE.h5 ...] [-o FOLDER] [--labels A,B,...]
                                  [--controllers smpc,mmpc] [--format png] [--dpi 110]

The same program is `formation-sim-plot` (the package's console script) and scripts/plot.py
(a launcher of this module, for the repository and the installed share/formation/). Reads the
files with formation_sim (docs/python.md). Without -o the figures go to <first file's
stem>_plots/ next to the first file (results/paper_turn.h5 -> results/paper_turn_plots/).

Controllers smpc, mmpc, ampc and nmpc have fixed colours (blue, orange, green, red; others
purple, brown, ...). One file: the line style follows the controller's order (solid, dashed,
dash-dot, dotted). Several files: the line style follows the file (the first solid, ...) and
each legend entry is "CONTROLLER (label)"; labels are --labels, else the file stems. The limits
and targets drawn are the first file's (a warning when another file's differ). --controllers
keeps those controllers, in that order.

Single-follower files (`follower:` scenarios) give, in FOLDER (created if missing), each
figure written atomically (temporary file, then rename):
  paths.png              left: world-frame flight paths of the leader and each follower (paper
                         Figs 6, 11); right: the followers in the leader's frame (ahead, left of
                         the leader), where formation offsets of tens of metres are visible,
                         with the target
  relative_x.png         relative x against time with the reference (16) and the target (Figs 7, 12)
  relative_y.png         relative y, the same (Figs 8, 13)
  speed.png              follower speed command with the speed limits and the leader's speed
                         (Figs 9, 14)
  turn_rate.png          follower yaw-rate command with the yaw-rate limits and the leader's
                         turn rate (from its heading) (Figs 10, 15); with more than two runs one
                         panel per run on shared axes
  formation_error.png    ||(x - x_c, y - y_c)|| against time with the settle tolerance
  solve_time.png         per-step solve time against time, per run, in microseconds
  solve_time_hist.png    histogram of the per-step solve time
  weights_<ctrl>.png     MMPC: T-S model weights (32)-(35) of the first transition at each step,
                         stacked, one band per characteristic point (only for controllers with a
                         model_set group: not SMPC, AMPC or NMPC); several files:
                         weights_<ctrl>_<label>.png

`followers:` files (/<ctrl> formation groups holding /<ctrl>/<follower> runs) give:
  paths.png              one row per run (controller, and file): the world frame (shared axes,
                         to scale unless the flight is over 5 times longer than wide; the leader
                         in black, every follower in its own colour, dots at the start) and the
                         leader's frame with the targets (crosses)
  separation.png         the smallest distance over every pair of aircraft (leader included,
                         from /<ctrl>/separation/*) against time, one line per run
  relative_x_<f>.png, relative_y_<f>.png, speed_<f>.png, turn_rate_<f>.png,
  formation_error_<f>.png
                         the single-follower figures of follower <f>, every run on shared axes,
                         with that follower's target and limits (its `followers:` entry over the
                         scenario's); where the run has target/{x,y} (retargeting events) the
                         target is drawn as a step line and the formation error is taken to the
                         target in force at each sample
  solve_time.png, solve_time_hist.png
                         every (run, follower): colour = controller, style = follower
  weights_<ctrl>_<f>.png MMPC's weights, per follower (several files: weights_<ctrl>_<label>_<f>)
Monte Carlo files add mc_iae_difference, mc_paired_iae, mc_metrics and mc_map_<key>
(formation_sim/plot_monte_carlo.py, docs/monte-carlo.md); several files: with the suffix
_<label>. A malformed /monte_carlo group (docs/python.md) is refused like any other bad
file.

Prints the paths it wrote. Exit 2 (with a one-line message) on a file that is not a
formation-sim result or bad options, 3 when the figures cannot be written or this interpreter
lacks h5py, pandas, PyYAML or matplotlib (it names the interpreter to use).
"""

import argparse
import math
import os
import re
import sys
import tempfile

EXIT_INPUT = 2
EXIT_IO = 3
# One colour per controller, the same in every figure.
CONTROLLER_COLOURS = {"smpc": "tab:blue", "mmpc": "tab:orange", "ampc": "tab:green",
                      "nmpc": "tab:red"}
EXTRA_COLOURS = ["tab:purple", "tab:brown", "tab:pink", "tab:olive"]
LINE_STYLES = ["-", "--", "-.", ":"]
# One colour per follower in the flight-path panels of a `followers:` file.
FOLLOWER_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple",
                    "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]
# What the figures read of each run; per-step datasets (K samples) are marked.
RUN_DATASETS = ("leader/x", "leader/y", "leader/heading", "leader/speed", "follower/x",
                "follower/y", "relative/x", "relative/y", "reference/x", "reference/y",
                "command/speed", "command/turn_rate", "solver/solve_time_us")
PER_STEP = ("command/speed", "command/turn_rate", "solver/solve_time_us")


# The program's name in its messages: parser.prog (plot.py, run as scripts/plot.py or as
# python3 -m formation_sim.plot; formation-sim-plot as the console script).
PROG = "plot.py"


class InputError(Exception):
    """A file is not a usable formation-sim result, or the options do not fit (exit 2)."""


def missing_module_message(err):
    """The message for an interpreter without one of the modules the figures need."""
    return (f"{PROG}: {sys.executable} cannot import {err.name or err}: run the script with "
            f"/usr/bin/python3 (Debian's python3-h5py, python3-pandas, python3-yaml, "
            f"python3-matplotlib; scripts/setup.sh installs them), e.g. /usr/bin/python3 "
            f"{sys.argv[0]} ...")


def reader():
    """The formation_sim package. Exits 3 naming the interpreter to use when this one lacks
    h5py, numpy, pandas, PyYAML or matplotlib."""
    try:
        import h5py  # noqa: F401
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
        import pandas  # noqa: F401
        import yaml  # noqa: F401
        import formation_sim
    except ImportError as err:
        print(missing_module_message(err), file=sys.stderr)
        sys.exit(EXIT_IO)
    return formation_sim


def monte_carlo_figures():
    """The Monte Carlo figures' module (formation_sim.plot_monte_carlo, docs/monte-carlo.md)."""
    from formation_sim import plot_monte_carlo
    return plot_monte_carlo


# ---- the scenario: limits, target, settle tolerance --------------------------------------------

def _number_pair(value):
    if (isinstance(value, list) and len(value) == 2
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        return (float(value[0]), float(value[1]))
    return None


def scenario_settings(scenario, require_target=True):
    """Limits, target and settle tolerance of the resolved scenario (a dict, Result.scenario).

    With require_target False (a `followers:` scenario, where each follower may have its own
    target) a missing formation.target gives target_m None instead of an error.
    """
    def lookup(section, key):
        node = scenario.get(section)
        return node.get(key) if isinstance(node, dict) else None

    out = {}
    for name, (section, key) in (("speed_limits_mps", ("limits", "speed")),
                                 ("turn_rate_limits_radps", ("limits", "turn_rate")),
                                 ("target_m", ("formation", "target"))):
        value = lookup(section, key)
        if name == "target_m" and value is None and not require_target:
            out[name] = None
            continue
        pair = _number_pair(value)
        if pair is None:
            raise InputError(f"resolved_yaml: {section}.{key}: expected a pair of numbers, "
                             f"found {value!r}")
        out[name] = pair
    tol = lookup("metrics", "settle_tolerance")
    out["settle_tolerance_m"] = 2.0 if tol is None else float(tol)   # the default tolerance
    return out


def follower_settings(scenario, names, settings):
    """Per follower of a `followers:` scenario: its target (the entry's `target`, else
    formation.target; None when neither is given) and its speed and turn-rate limits (the
    entry's `limits` over the scenario's)."""
    entries = scenario.get("followers")
    by_name = {}
    for entry in entries if isinstance(entries, list) else []:
        if isinstance(entry, dict) and entry.get("name") is not None:
            by_name[str(entry["name"])] = entry
    out = {}
    for name in names:
        entry = by_name.get(name, {})
        limits = entry.get("limits") if isinstance(entry.get("limits"), dict) else {}
        one = {"target_m": _number_pair(entry.get("target")) or settings["target_m"]}
        for key, yaml_key in (("speed_limits_mps", "speed"),
                              ("turn_rate_limits_radps", "turn_rate")):
            value = limits.get(yaml_key)
            pair = _number_pair(value)
            if value is not None and pair is None:
                raise InputError(f"resolved_yaml: followers: {name}: limits.{yaml_key}: "
                                 f"expected a pair of numbers, found {value!r}")
            one[key] = pair or settings[key]
        out[name] = one
    return out


# ---- reading a result file (through formation_sim) ---------------------------------------------

def _run(path, r, controller, follower):
    """One closed-loop run as numpy arrays keyed by dataset path (per-step ones K long)."""
    import numpy as np
    where = f"/{controller}" + (f"/{follower}" if r.is_formation(controller) else "")
    df = r.frame(controller, follower)

    def need(name):
        if name not in df.columns:
            raise InputError(f"{path}: {where}/{name}: dataset missing (or not of K or K+1 "
                             f"samples)")
        values = df[name].to_numpy(dtype=float, na_value=np.nan)
        if name in PER_STEP:
            if len(values) and not np.isnan(values[-1]):
                raise InputError(f"{path}: {where}/{name}: {len(values)} samples, expected "
                                 f"K = {len(values) - 1} (one per step)")
            values = values[:-1]
        return values

    c = {"time": df.index.to_numpy(dtype=float)}
    c.update({key: need(key) for key in RUN_DATASETS})
    c["settle_time_s"] = float(r.metrics(controller, follower).get("settle_time_s",
                                                                   float("nan")))
    points = r.model_set(controller, follower)
    if points is not None:   # MMPC only; SMPC, AMPC and NMPC have none
        cols = [f"model_set/weights[{j}]" for j in range(len(points))]
        stored = [col for col in df.columns if col.startswith("model_set/weights[")]
        if stored != cols:   # one column per characteristic point
            raise InputError(f"{path}: {where}/model_set/weights: expected ({len(c['time']) - 1}, "
                             f"{len(points)}) values, one column per characteristic point")
        c["weights"] = np.column_stack([df[col].to_numpy(dtype=float)[:-1] for col in cols])
        c["model_time"] = points["time"].to_numpy(dtype=float)
        c["model_x"] = points["x"].to_numpy(dtype=float)
        c["model_y"] = points["y"].to_numpy(dtype=float)
    if "target/x" in df.columns or "target/y" in df.columns:   # retargeting events
        c["target/x"], c["target/y"] = need("target/x"), need("target/y")
    return c


def _formation(path, r, controller):
    """A formation group of a `followers:` file: time, the pairwise separations, and its
    follower runs (in file order)."""
    df = r.frame(controller)
    pairs = [col for col in df.columns if col.startswith("separation/")]
    if not pairs:
        raise InputError(f"{path}: /{controller}/separation: no separation datasets")
    return {
        "time": df.index.to_numpy(dtype=float),
        "separation": {col.split("/", 1)[1]: df[col].to_numpy(dtype=float) for col in pairs},
        "min_separation_m": float(r.metrics(controller).get("min_separation_m",
                                                            float("nan"))),
        "followers": {name: _run(path, r, controller, name)
                      for name in r.followers[controller]},
    }


def read_result(path):
    """Everything the figures need of one file, as numpy arrays; InputError when it is not a
    result.

    Single-follower file: "controllers" maps each controller to its run, "followers" is None.
    `followers:` file: "followers" lists the follower names (file order), "controllers" maps
    each controller to its formation (time, separation, followers: {name: run}) and
    "follower_settings" gives each follower's target and limits. "result" is the
    formation_sim.Result.
    """
    fs = reader()
    try:
        r = fs.load(path)
        scenario = r.scenario
        r.monte_carlo   # a /monte_carlo group is checked in full here (NotAResultError)
        if not r.controllers:
            raise InputError(f"{path}: no run to draw: a Monte Carlo interrupted before its "
                             f"first run completed (runs_completed = 0)")
        return _read(path, r, scenario)
    except FileNotFoundError as err:
        raise InputError(f"{path}: no such file") from err
    except ValueError as err:   # NotAResultError, an unreadable resolved_yaml
        raise InputError(str(err)) from err
    except (KeyError, TypeError, IndexError, OSError, RuntimeError) as err:
        # A malformed file h5py or numpy trips over: exit 2 with the file, never a traceback.
        raise InputError(f"{path}: not a readable formation-sim result ({err})") from err


def _read(path, r, scenario):
    formation = [c for c in r.controllers if r.is_formation(c)]
    result = {"name": r.name or os.path.basename(path), "result": r}
    if not formation:
        result["settings"] = scenario_settings(scenario)
        result["controllers"] = {c: _run(path, r, c, None) for c in r.controllers}
        result["followers"] = None
        return result
    if len(formation) != len(r.controllers):
        single = [c for c in r.controllers if c not in formation]
        raise InputError(f"{path}: /{single[0]} is a single-follower group beside the "
                         f"formation group /{formation[0]}")
    settings = scenario_settings(scenario, require_target=False)
    controllers = {c: _formation(path, r, c) for c in r.controllers}
    followers = []
    for c in controllers.values():
        followers += [n for n in c["followers"] if n not in followers]
    per_follower = follower_settings(scenario, followers, settings)
    for name in followers:
        has_targets = any("target/x" in c["followers"].get(name, {})
                          for c in controllers.values())
        if per_follower[name]["target_m"] is None and not has_targets:
            raise InputError(f"{path}: resolved_yaml: followers: {name}: no target (neither "
                             f"the entry's target nor formation.target is given)")
    result.update(settings=settings, controllers=controllers, followers=followers,
                  follower_settings=per_follower)
    return result


# ---- figures --------------------------------------------------------------------------------

def colour_of(name, index):
    return CONTROLLER_COLOURS.get(name, EXTRA_COLOURS[index % len(EXTRA_COLOURS)])


def style_of(index):
    """Line style of the index-th controller (or file): solid, then dashed, dash-dot, dotted."""
    return LINE_STYLES[index % len(LINE_STYLES)]


def slug(text):
    """text as a file-name part: letters, digits, '-', '_' and '.' kept, others '_'."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", text) or "_"


def save(fig, folder, filename, dpi, written):
    """Write fig atomically as folder/filename."""
    final = os.path.join(folder, filename)
    fd, tmp = tempfile.mkstemp(prefix="." + filename + ".", suffix=".tmp", dir=folder)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, format=os.path.splitext(filename)[1][1:])
        os.replace(tmp, final)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    import matplotlib.pyplot as plt
    plt.close(fig)
    written.append(final)


def legend(where, axes=None, last=(), **kwargs):
    """A legend on `where` collecting the entries of `axes` (default: where itself), each
    label once, those starting with a prefix in `last` at the end."""
    seen = {}
    for ax in axes if axes is not None else [where]:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            if label and not label.startswith("_") and label not in seen:
                seen[label] = handle
    labels = sorted(seen, key=lambda lab: any(lab.startswith(p) for p in last))   # stable
    if labels:
        where.legend([seen[lab] for lab in labels], labels, **kwargs)


def leader_frame(c):
    """The follower's position in the leader's frame: (ahead, left) of the leader in m, from
    the true world positions and the leader's heading (docs/model.md, Relative kinematics)."""
    np = __import__("numpy")
    dx, dy = c["follower/x"] - c["leader/x"], c["follower/y"] - c["leader/y"]
    cos, sin = np.cos(c["leader/heading"]), np.sin(c["leader/heading"])
    return cos * dx + sin * dy, -sin * dx + cos * dy


class _Figures:
    """The figures of a set of runs {label: run}; each run carries its colour and style."""

    def __init__(self, name, settings, folder, fmt, dpi):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
        self.plt, self.np = plt, np
        self.name, self.s = name, settings
        self.folder, self.fmt, self.dpi = folder, fmt, dpi
        self.written = []

    def new(self, title, xlabel, ylabel, size=(8, 4.5)):
        fig, ax = self.plt.subplots(figsize=size, constrained_layout=True)
        ax.set_title(f"{self.name}: {title}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        return fig, ax

    def save(self, fig, stem):
        save(fig, self.folder, f"{stem}.{self.fmt}", self.dpi, self.written)

    @staticmethod
    def step_times(c):
        return c["time"][:-1]   # command k is applied over [t_k, t_k+1)

    @staticmethod
    def target_series(c, target, axis):
        """The target in force at each sample: target/<axis> when stored, else constant."""
        key = f"target/{axis}"
        if key in c:
            return c[key]
        return None if target is None else c["time"] * 0 + target[0 if axis == "x" else 1]

    def draw_target(self, ax, runs, target, axis):
        first = next((c for c in runs.values() if f"target/{axis}" in c), None)
        if first is not None:   # retargeting events: a step line
            ax.step(first["time"], first[f"target/{axis}"], where="post", color="black", ls=":",
                    lw=1.2, label=f"target {axis}_c (retargeted)")
        elif target is not None:
            value = target[0 if axis == "x" else 1]
            ax.axhline(value, color="black", ls=":", lw=1, label=f"target {axis}_c = {value:g} m")

    def leader_frame_panel(self, ax, runs, colour_of_run, targets, adjustable="datalim"):
        """The followers in the leader's frame: the leader at the origin (a triangle pointing
        ahead), each run from its start (dot), the targets as crosses."""
        ax.plot([0], [0], ">", color="black", ms=9, label="leader")
        for label, c in runs.items():
            ahead, left = leader_frame(c)
            colour, ls = colour_of_run(label, c)
            ax.plot(ahead, left, color=colour, ls=ls, lw=1.2, label=label)
            ax.plot(ahead[0], left[0], "o", color=colour, ms=5)
        for tx, ty in targets:
            ax.plot(tx, ty, "x", color="black", ms=9, mew=2, label="target")
        ax.set_xlabel("ahead of the leader [m]")
        ax.set_ylabel("left of the leader [m]")
        ax.set_aspect("equal", adjustable=adjustable)   # "box" for shared axes
        ax.grid(True, alpha=0.3)

    def relative(self, runs, target, suffix="", who=""):
        """Relative position with reference (16) and target (Figs 7-8, 12-13)."""
        for axis in ("x", "y"):
            fig, ax = self.new(f"relative {axis}{who} (follower relative to leader, track frame)",
                               "time [s]", f"relative {axis} [m]")
            ref_drawn = None
            for label, c in runs.items():
                ref = c[f"reference/{axis}"]
                if (ref_drawn is None or ref.shape != ref_drawn.shape
                        or not self.np.allclose(ref, ref_drawn, rtol=0, atol=1e-9)):
                    ax.plot(c["time"], ref, color="gray", lw=2.5, alpha=0.6,
                            label="reference (16)" + ("" if ref_drawn is None else f", {label}"))
                    ref_drawn = ref
                ax.plot(c["time"], c[f"relative/{axis}"], color=c["colour"], lw=1.2,
                        ls=c["style"], label=label)
            self.draw_target(ax, runs, target, axis)
            legend(ax, loc="best")
            self.save(fig, f"relative_{axis}{suffix}")

    def speed(self, runs, limits_of, suffix="", who=""):
        """Speed commands with their limits and the leader's speed (Figs 9, 14)."""
        first = next(iter(runs.values()))
        lo, hi = limits_of["speed_limits_mps"]
        fig, ax = self.new(f"follower speed command{who}", "time [s]", "speed [m/s]")
        for label, c in runs.items():
            ax.step(self.step_times(c), c["command/speed"], where="post", color=c["colour"],
                    lw=1.1, ls=c["style"], label=label)
        ax.plot(first["time"], first["leader/speed"], color="black", lw=0.8, ls="-.",
                label="leader speed")
        for lim in (lo, hi):
            ax.axhline(lim, color="0.35", ls=(0, (1, 3)), lw=1.2,
                       label=f"speed limits [{lo:g}, {hi:g}] m/s")
        ax.set_ylim(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo))
        legend(ax, loc="best")
        self.save(fig, f"speed{suffix}")

    def turn_rate(self, runs, limits_of, suffix="", who=""):
        """Yaw-rate commands with their limits and the leader's turn rate, from its unwrapped
        heading (Figs 10, 15). More than two runs: one panel per run on shared axes, so that
        four controllers' step lines do not hide one another."""
        np = self.np
        lo, hi = limits_of["turn_rate_limits_radps"]
        n = len(runs)
        panels = n if n > 2 else 1
        fig, axes = self.plt.subplots(panels, 1, figsize=(8, 4.5 if panels == 1 else
                                                          1.9 * panels + 1.0),
                                      sharex=True, sharey=True, squeeze=False,
                                      constrained_layout=True)
        axes = list(axes.flat)
        fig.suptitle(f"{self.name}: follower yaw-rate command{who}")
        for i, (label, c) in enumerate(runs.items()):
            ax = axes[i if panels > 1 else 0]
            ax.step(self.step_times(c), c["command/turn_rate"], where="post", color=c["colour"],
                    lw=1.1, ls=c["style"], label=label)
        first = next(iter(runs.values()))
        leader = np.diff(first["leader/heading"]) / np.diff(first["time"])
        for ax in axes:
            ax.step(self.step_times(first), leader, where="post", color="black", lw=1.0,
                    ls="-.", label="leader turn rate")
            for lim in (lo, hi):
                ax.axhline(lim, color="0.35", ls=(0, (1, 3)), lw=1.2,
                           label=f"yaw-rate limits [{lo:g}, {hi:g}] rad/s")
            ax.set_ylabel("yaw rate [rad/s]")
            ax.grid(True, alpha=0.3)
        axes[0].set_ylim(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo))
        axes[-1].set_xlabel("time [s]")
        if panels == 1:
            legend(axes[0], loc="best")
        else:
            for ax, label in zip(axes, runs):
                ax.set_title(label, fontsize="medium", loc="left")
            legend(axes[0], axes, ("leader", "yaw-rate limits"), loc="upper left",
                   bbox_to_anchor=(1.01, 1.0), fontsize="small")
        self.save(fig, f"turn_rate{suffix}")

    def formation_error(self, runs, target, suffix="", who=""):
        """Formation error against time with the settle tolerance; with retargeting
        events the error to the target in force at each sample."""
        np = self.np
        tol = self.s["settle_tolerance_m"]
        fig, (ax, axz) = self.plt.subplots(2, 1, figsize=(8, 6.5), constrained_layout=True,
                                           sharex=True)
        retargeted = any("target/x" in c for c in runs.values())
        where = ("target in force (retargeted)" if retargeted
                 else f"target ({target[0]:g}, {target[1]:g}) m")
        ax.set_title(f"{self.name}: formation error{who} ||(x - x_c, y - y_c)||, {where}")
        for label, c in runs.items():
            err = np.hypot(c["relative/x"] - self.target_series(c, target, "x"),
                           c["relative/y"] - self.target_series(c, target, "y"))
            settle = c["settle_time_s"]
            lab = label + (f", settles at {settle:.1f} s" if math.isfinite(settle)
                           else ", not settled")
            for a in (ax, axz):
                a.plot(c["time"], err, color=c["colour"], lw=1.2, ls=c["style"],
                       label=lab if a is ax else None)
                if math.isfinite(settle):
                    a.axvline(settle, color=c["colour"], lw=0.8, ls=":")
        for a in (ax, axz):
            a.axhline(tol, color="0.35", ls=(0, (1, 3)), lw=1.2,
                      label=f"settle tolerance {tol:g} m" if a is ax else None)
            a.set_ylabel("formation error [m]")
            a.grid(True, alpha=0.3)
        axz.set_ylim(0, 5 * tol)
        axz.set_title(f"zoom: 0 to {5 * tol:g} m", fontsize="medium")
        axz.set_xlabel("time [s]")
        legend(ax, loc="best")
        self.save(fig, f"formation_error{suffix}")

    def solve_times(self, runs):
        """Per-step solve time against time and as a histogram, one line per run {label: run}
        in the run's colour and style."""
        np = self.np
        fig, ax = self.new("per-step solve time (blending, condensing, QP)", "time [s]",
                           "solve time [µs]")
        for label, c in runs.items():
            st = c["solver/solve_time_us"]
            ax.plot(self.step_times(c), st, color=c["colour"], ls=c["style"], lw=0.8, alpha=0.85,
                    label=f"{label} (mean {np.mean(st):.1f}, p99 {np.percentile(st, 99):.1f} µs)")
        ax.set_yscale("log")
        legend(ax, loc="best")
        self.save(fig, "solve_time")

        fig, ax = self.new("per-step solve time distribution", "solve time [µs]", "steps")
        all_times = np.concatenate([c["solver/solve_time_us"] for c in runs.values()])
        positive = all_times[all_times > 0]
        lo = positive.min() if positive.size else 0.1
        hi = max(all_times.max(), lo * 1.01)
        bins = np.geomspace(lo, hi, 80)
        for label, c in runs.items():
            st = c["solver/solve_time_us"]
            ax.hist(np.clip(st, lo, hi), bins=bins, histtype="step", lw=1.4, color=c["colour"],
                    ls=c["style"], label=f"{label} (median {np.median(st):.1f} µs, "
                                         f"{len(st)} steps)")
        ax.set_xscale("log")
        ax.set_yscale("log")   # rare slow steps (scheduling) stay visible beside the bulk
        legend(ax, loc="best")
        self.save(fig, "solve_time_hist")

    def weights(self, c, title, stem):
        """MMPC model weights (32)-(35), one band per characteristic point."""
        w = c["weights"]
        fig, ax = self.new(f"{title} model weights (first transition of each step)", "time [s]",
                           "normalized weight [1]")
        cmap = self.plt.get_cmap("viridis", max(w.shape[1], 2))
        labels = [f"point {j + 1}: t = {c['model_time'][j]:g} s, "
                  f"({c['model_x'][j]:.1f}, {c['model_y'][j]:.1f}) m" for j in range(w.shape[1])]
        ax.stackplot(self.step_times(c), w.T, labels=labels,
                     colors=[cmap(j) for j in range(w.shape[1])], step="post", alpha=0.9)
        ax.set_ylim(0, 1.02)
        ax.set_xlim(c["time"][0], c["time"][-1])
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize="small",
                  title="characteristic point")
        self.save(fig, stem)


def _single_figures(runs, fig, weights_stem):
    """Single-follower files: every run {label: run} on shared axes."""
    target = fig.s["target_m"]
    first = next(iter(runs.values()))
    f, (ax, axl) = fig.plt.subplots(1, 2, figsize=(13, 6.5), constrained_layout=True)
    f.suptitle(f"{fig.name}: flight paths")
    # World frame (Figs 6, 11); the leader of the first run (the same program in each).
    ax.plot(first["leader/x"], first["leader/y"], color="black", lw=1.6, label="leader")
    ax.plot(first["leader/x"][0], first["leader/y"][0], "o", color="black", ms=5)
    for label, c in runs.items():
        ax.plot(c["follower/x"], c["follower/y"], color=c["colour"], lw=1.2, ls=c["style"],
                label=f"follower, {label}")
        ax.plot(c["follower/x"][0], c["follower/y"][0], "o", color=c["colour"], ms=5)
    ax.plot([], [], "o", color="gray", ms=5, label="start")
    ax.set_title("world frame")
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    ax.grid(True, alpha=0.3)
    ax.set_aspect("equal", adjustable="datalim")
    legend(ax, loc="best")
    # The leader's frame: formation offsets of tens of metres, invisible at the world scale.
    targets = sorted({(float(x), float(y)) for c in runs.values() if "target/x" in c
                      for x, y in zip(c["target/x"], c["target/y"])}) or [target]
    fig.leader_frame_panel(axl, runs, lambda label, c: (c["colour"], c["style"]), targets)
    axl.set_title("leader's frame")
    legend(axl, loc="best")
    fig.save(f, "paths")

    fig.relative(runs, target)
    fig.speed(runs, fig.s)
    fig.turn_rate(runs, fig.s)
    fig.formation_error(runs, target)
    fig.solve_times(runs)
    for label, c in runs.items():
        if "weights" in c:
            fig.weights(c, label, weights_stem(c))


def _formation_figures(formations, followers, per_follower, fig, weights_stem):
    """`followers:` files: a row of paths per run (world frame, leader's frame), the minimum
    separation, and the single-follower figures once per follower (every run on shared
    axes). `formations` maps a run label to its formation (with colour, style)."""
    np = fig.np
    fcolour = {name: FOLLOWER_COLOURS[i % len(FOLLOWER_COLOURS)]
               for i, name in enumerate(followers)}
    n = len(formations)
    xs = np.concatenate([c[k] for fm in formations.values() for c in fm["followers"].values()
                         for k in ("leader/x", "follower/x")])
    ys = np.concatenate([c[k] for fm in formations.values() for c in fm["followers"].values()
                         for k in ("leader/y", "follower/y")])
    aspect = (np.ptp(ys) + 1.0) / (np.ptp(xs) + 1.0)   # data height / width
    to_scale = aspect >= 0.2   # a long, narrow flight gets a stretched y axis instead
    height = max(3.0, min(6.0, 8.0 * min(aspect, 1.0) + 1.0)) if to_scale else 3.0
    f, axes = fig.plt.subplots(n, 2, figsize=(15, height * n), squeeze=False,
                               sharex="col", sharey="col", constrained_layout=True,
                               gridspec_kw={"width_ratios": [1.6, 1.0]})
    f.suptitle(f"{fig.name}: flight paths (world frame"
               + ("" if to_scale else ", y axis stretched, not to scale")
               + "; and in the leader's frame)")
    for (ax, axl), (label, formation) in zip(axes, formations.items()):
        runs = formation["followers"]
        lead = next(iter(runs.values()))
        ax.plot(lead["leader/x"], lead["leader/y"], color="black", lw=1.6, label="leader")
        ax.plot(lead["leader/x"][0], lead["leader/y"][0], "o", color="black", ms=5)
        for name, c in runs.items():
            ax.plot(c["follower/x"], c["follower/y"], color=fcolour[name], lw=1.2, label=name)
            ax.plot(c["follower/x"][0], c["follower/y"][0], "o", color=fcolour[name], ms=5)
        ax.set_title(f"{label}: world frame")
        ax.set_xlabel("x east [m]")
        ax.set_ylabel("y north [m]")
        ax.grid(True, alpha=0.3)
        if to_scale:
            ax.set_aspect("equal", adjustable="box")   # shared axes: the box adapts
        targets = set()
        for name, c in runs.items():
            if "target/x" in c:
                targets |= {(float(x), float(y)) for x, y in zip(c["target/x"], c["target/y"])}
            elif per_follower[name]["target_m"] is not None:
                targets.add(per_follower[name]["target_m"])
        fig.leader_frame_panel(axl, runs, lambda name, c: (fcolour[name], "-"), sorted(targets),
                               "box")
        axl.set_title(f"{label}: leader's frame")
    axes[0][0].plot([], [], "o", color="gray", ms=5, label="start")
    legend(axes[0][1], list(axes.flat), loc="upper left", bbox_to_anchor=(1.01, 1.0),
           fontsize="small")
    fig.save(f, "paths")

    # Minimum pairwise separation (leader included) against time, per run.
    f, ax = fig.new("minimum separation over every pair of aircraft", "time [s]",
                    "minimum separation [m]")
    for label, formation in formations.items():
        pairs = formation["separation"]
        stacked = np.vstack(list(pairs.values()))
        closest = np.argmin(stacked, axis=0)
        smallest = stacked[closest, np.arange(stacked.shape[1])]
        k = int(np.argmin(smallest))
        pair = list(pairs)[closest[k]]
        ax.plot(formation["time"], smallest, color=formation["colour"], lw=1.2,
                ls=formation["style"],
                label=f"{label} (min {smallest[k]:.1f} m at {formation['time'][k]:.1f} s, "
                      f"{pair})")
    ax.set_ylim(bottom=0)
    legend(ax, loc="best")
    fig.save(f, "separation")

    # Per follower: the single-follower figures across runs.
    for name in followers:
        runs = {}
        for label, formation in formations.items():
            if name in formation["followers"]:
                runs[label] = dict(formation["followers"][name], colour=formation["colour"],
                                   style=formation["style"])
        settings = per_follower[name]
        fig.relative(runs, settings["target_m"], f"_{name}", f" of {name}")
        fig.speed(runs, settings, f"_{name}", f", {name}")
        fig.turn_rate(runs, settings, f"_{name}", f", {name}")
        fig.formation_error(runs, settings["target_m"], f"_{name}", f" of {name}")
    solve = {}
    for label, formation in formations.items():
        for j, (name, c) in enumerate(formation["followers"].items()):
            solve[f"{label} {name}"] = dict(c, colour=formation["colour"], style=style_of(j))
    fig.solve_times(solve)
    for label, formation in formations.items():
        for name, c in formation["followers"].items():
            if "weights" in c:
                fig.weights(c, f"{label} {name}", f"{weights_stem(formation)}_{name}")


# ---- several files, options ---------------------------------------------------------------------

def default_output(first):
    """<stem>_plots next to the first file: results/paper_turn.h5 -> results/paper_turn_plots."""
    stem = os.path.splitext(os.path.basename(first))[0]
    return os.path.join(os.path.dirname(first), f"{stem}_plots")


def file_labels(paths, given):
    """--labels split at commas (one per file, each once), else the file stems (made unique)."""
    if given is not None:
        labels = [s.strip() for s in given.split(",")]
        if len(labels) != len(paths) or not all(labels):
            raise InputError(f"--labels: {len(labels)} label(s) for {len(paths)} file(s) "
                             f"({given!r}); give one non-empty label per file")
        twice = sorted({lab for lab in labels if labels.count(lab) > 1})
        if twice:
            raise InputError(f"--labels: {', '.join(twice)} given twice")
        return labels
    labels = []
    for p in paths:
        stem = os.path.splitext(os.path.basename(p))[0]
        label, k = stem, 2
        while label in labels:
            label, k = f"{stem}-{k}", k + 1
        labels.append(label)
    return labels


def select_controllers(results, paths, wanted):
    """Keeps the --controllers (in that order) of every file; InputError for a name in no
    file, or a file left with none."""
    if not wanted:
        return
    every = []
    for res in results:
        every += [c for c in res["controllers"] if c not in every]
    unknown = [c for c in wanted if c not in every]
    if unknown:
        raise InputError(f"--controllers: {', '.join(unknown)} in no file (the files have "
                         f"{', '.join(every)})")
    for path, res in zip(paths, results):
        keep = [c for c in wanted if c in res["controllers"]]
        if not keep:
            raise InputError(f"{path}: none of --controllers {','.join(wanted)} (it has "
                             f"{', '.join(res['controllers'])})")
        res["controllers"] = {c: res["controllers"][c] for c in keep}


def same_kind(results, paths):
    """InputError unless every file is a single-follower file, or every one a `followers:`
    file (the two kinds have different figures)."""
    if len({res["followers"] is None for res in results}) > 1:
        kinds = ", ".join(f"{p}: {'single follower' if res['followers'] is None else 'followers'}"
                          for p, res in zip(paths, results))
        raise InputError(f"cannot overlay single-follower and `followers:` files ({kinds})")


def make_figures(results, labels, folder, fmt="png", dpi=110):
    """The figures of one or several read_result() results, overlaid; returns the paths."""
    same_kind(results, labels)
    multi = len(results) > 1
    order = []
    for res in results:
        order += [c for c in res["controllers"] if c not in order]
    name = results[0]["name"]
    if multi:   # "paper_turn: N5 vs N10", or only the labels for different scenarios
        same = all(res["name"] == name for res in results)
        name = (f"{name}: " if same else "") + " vs ".join(labels)
    fig = _Figures(name, results[0]["settings"], folder, fmt, dpi)
    for res, label in zip(results[1:], labels[1:]):
        if res["settings"] != results[0]["settings"]:
            print(f"{PROG}: {label}: limits, target or settle tolerance differ from "
                  f"{labels[0]}'s; the figures draw {labels[0]}'s", file=sys.stderr)

    def weights_stem(run):
        return f"weights_{run['controller']}" + (f"_{slug(run['file_label'])}" if multi else "")

    runs = {}
    for i, (res, file_label) in enumerate(zip(results, labels)):
        for j, (cn, c) in enumerate(res["controllers"].items()):
            label = f"{cn.upper()} ({file_label})" if multi else cn.upper()
            runs[label] = dict(c, controller=cn, file_label=file_label,
                               colour=colour_of(cn, order.index(cn)),
                               style=style_of(i if multi else j))
    if results[0]["followers"] is None:
        _single_figures(runs, fig, weights_stem)
    else:
        followers, per_follower = [], {}
        for res in results:
            followers += [f for f in res["followers"] if f not in followers]
            for f, s in res["follower_settings"].items():
                per_follower.setdefault(f, s)
        _formation_figures(runs, followers, per_follower, fig, weights_stem)
    return fig.written


def main(argv=None):
    global PROG
    parser = argparse.ArgumentParser(
        description="Figures (PNG) of formation-sim result files, several overlaid.")
    PROG = parser.prog
    parser.add_argument("results", nargs="+", metavar="RESULT.h5",
                        help="formation-sim result files (HDF5)")
    parser.add_argument("-o", "--output", help="folder for the figures (default: "
                        "<stem>_plots next to the first file)")
    parser.add_argument("--labels", help="one label per file, comma-separated (default: the "
                        "file stems)")
    parser.add_argument("--controllers", help="comma-separated controllers to draw, in that "
                        "order (default: every controller of each file)")
    parser.add_argument("--format", default="png", choices=["png", "svg", "pdf"])
    parser.add_argument("--dpi", type=int, default=110)
    args = parser.parse_args(argv)
    reader()
    folder = args.output or default_output(args.results[0])
    try:
        labels = file_labels(args.results, args.labels)
        wanted = [c.strip() for c in args.controllers.split(",")] if args.controllers else []
        if any(not c for c in wanted):
            raise InputError(f"--controllers: an empty name in {args.controllers!r}")
        results = [read_result(p) for p in args.results]
        select_controllers(results, args.results, wanted)
        same_kind(results, args.results)
    except InputError as err:
        print(f"{PROG}: {err}", file=sys.stderr)
        return EXIT_INPUT
    monte_carlo = [res for res in results if res["result"].monte_carlo is not None]
    figures_mc = monte_carlo_figures() if monte_carlo else None
    try:
        os.makedirs(folder, exist_ok=True)
        written = make_figures(results, labels, folder, args.format, args.dpi)
        for res, label in zip(results, labels):
            suffix = f"_{slug(label)}" if len(results) > 1 else ""
            if figures_mc is not None:
                written += figures_mc.figures(res["result"], folder, args.format, args.dpi,
                                              save, suffix)
    except OSError as err:
        print(f"{PROG}: cannot write figures to {folder}: {err}", file=sys.stderr)
        return EXIT_IO
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
