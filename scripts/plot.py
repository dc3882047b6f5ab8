#!/usr/bin/python3
"""Figures of one formation-sim result file (SPEC section 7), every controller on shared axes.

    scripts/plot.py RESULT.h5 -o FOLDER [--format png] [--dpi 110]

Writes into FOLDER (created if missing), each PNG atomically (temporary file, then rename):
  paths.png              world-frame flight paths of the leader and each follower (paper Figs 6, 11)
  relative_x.png         relative x against time with the reference (16) and the target (Figs 7, 12)
  relative_y.png         relative y, the same (Figs 8, 13)
  speed.png              follower speed command with the speed limits (Figs 9, 14)
  turn_rate.png          follower yaw-rate command with the yaw-rate limits (Figs 10, 15)
  formation_error.png    ||(x - x_c, y - y_c)|| against time with the settle tolerance (SPEC 4)
  solve_time.png         per-step solve time against time, per controller, in microseconds
  solve_time_hist.png    histogram of the per-step solve time
  weights_<ctrl>.png     MMPC: T-S model weights (32)-(35) of the first transition at each step,
                         stacked, one band per characteristic point (only for controllers with a
                         model_set group)
and prints the paths it wrote. Exit 2 (with a message) on a file that is not a formation-sim
result, 3 when the figures cannot be written.
"""

import argparse
import math
import os
import re
import sys
import tempfile

EXIT_INPUT = 2
EXIT_IO = 3
RESULT_FORMAT = "formation-sim/1"
# One colour per controller, the same in every figure.
CONTROLLER_COLOURS = {"smpc": "tab:blue", "mmpc": "tab:orange"}
EXTRA_COLOURS = ["tab:green", "tab:red", "tab:purple", "tab:brown"]


class InputError(Exception):
    """The file is not a usable formation-sim result (exit 2)."""


# ---- resolved YAML: limits, target, settle tolerance ----------------------------------------

def _parse_scalar(text):
    text = text.strip()
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "\"'":
        return text[1:-1]
    try:
        return float(text)
    except ValueError:
        return text


def _parse_flow_list(text):
    inner = text.strip()[1:-1]
    return [_parse_scalar(item) for item in inner.split(",") if item.strip()]


def _strip_comment(line):
    # A '#' starts a comment at the start of the line or after whitespace, outside quotes.
    quote = None
    for i, c in enumerate(line):
        if quote:
            if c == quote:
                quote = None
        elif c in "\"'":
            quote = c
        elif c == "#" and (i == 0 or line[i - 1] in " \t"):
            return line[:i]
    return line.rstrip()


def fallback_yaml_lookup(text, path):
    """The value at a two-level key path ("limits", "speed") of a block-style YAML document.

    A small reader for when python3-yaml is missing, enough for the resolved YAML that
    formation-sim writes: block maps by indentation, values that are scalars, flow lists
    `[a, b]` or block lists of scalars (`- a`). Returns None when the key is absent.
    """
    lines = [_strip_comment(raw) for raw in text.splitlines()]
    lines = [ln for ln in lines if ln.strip() and ln.strip() not in ("---", "...")]
    section, key = path
    in_section = False
    section_indent = 0
    child_indent = None
    for i, line in enumerate(lines):
        indent = len(line) - len(line.lstrip(" "))
        stripped = line.strip()
        if not in_section:
            m = re.match(r"^(\S[^:]*):\s*$", stripped)
            if m and m.group(1).strip().strip("\"'") == section:
                in_section, section_indent = True, indent
            continue
        if indent <= section_indent:
            return None   # left the section without finding the key
        if child_indent is None:
            child_indent = indent
        if indent != child_indent:
            continue
        m = re.match(r"^([^:]+):(?:\s+(.*))?$", stripped)
        if not m or m.group(1).strip().strip("\"'") != key:
            continue
        value = (m.group(2) or "").strip()
        if value.startswith("["):
            return _parse_flow_list(value)
        if value:
            return _parse_scalar(value)
        items = []   # a block list on the following, deeper lines
        for nxt in lines[i + 1:]:
            if len(nxt) - len(nxt.lstrip(" ")) < indent or not nxt.strip().startswith("-"):
                break
            items.append(_parse_scalar(nxt.strip()[1:]))
        return items
    return None


def scenario_settings(resolved_yaml):
    """Limits, target and settle tolerance from the resolved_yaml root attribute."""
    wanted = {
        "speed_limits_mps": ("limits", "speed"),
        "turn_rate_limits_radps": ("limits", "turn_rate"),
        "target_m": ("formation", "target"),
        "settle_tolerance_m": ("metrics", "settle_tolerance"),
    }
    try:
        import yaml  # python3-yaml, when installed
    except ImportError:
        yaml = None
    if yaml is not None:
        try:
            doc = yaml.safe_load(resolved_yaml) or {}
        except yaml.YAMLError as err:
            raise InputError(f"resolved_yaml attribute is not valid YAML: {err}") from err

        def lookup(path):
            node = doc.get(path[0]) if isinstance(doc, dict) else None
            return node.get(path[1]) if isinstance(node, dict) else None
    else:
        def lookup(path):
            return fallback_yaml_lookup(resolved_yaml, path)

    out = {}
    for name, path in wanted.items():
        value = lookup(path)
        dotted = ".".join(path)
        if name == "settle_tolerance_m":
            out[name] = 2.0 if value is None else float(value)   # SPEC 4 default
            continue
        if (not isinstance(value, list) or len(value) != 2
                or not all(isinstance(v, (int, float)) for v in value)):
            raise InputError(f"resolved_yaml: {dotted}: expected a pair of numbers, found {value!r}")
        out[name] = (float(value[0]), float(value[1]))
    return out


def controller_order(resolved_yaml):
    """The `controllers:` list of the resolved YAML (legend order); [] when absent."""
    m = re.search(r"^controllers:\s*\[([^\]]*)\]", resolved_yaml, re.MULTILINE)
    if m:
        return [c.strip().strip("\"'") for c in m.group(1).split(",") if c.strip()]
    m = re.search(r"^controllers:\s*\n((?:[ \t]*-.*\n?)+)", resolved_yaml, re.MULTILINE)
    if m:
        return [ln.strip()[1:].strip().strip("\"'") for ln in m.group(1).splitlines()]
    return []


# ---- reading the result file ------------------------------------------------------------------

def _attr_text(value):
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return str(value)


def read_result(path):
    """Everything the figures need, as numpy arrays; InputError when it is not a result."""
    import h5py
    import numpy as np

    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    try:
        f = h5py.File(path, "r")
    except OSError as err:
        raise InputError(f"{path}: not an HDF5 file ({err})") from err
    with f:
        fmt = _attr_text(f.attrs.get("format", ""))
        if fmt != RESULT_FORMAT:
            raise InputError(f"{path}: not a formation-sim result (root attribute format is "
                             f"{fmt!r}, expected {RESULT_FORMAT!r})")
        if "resolved_yaml" not in f.attrs:
            raise InputError(f"{path}: root attribute resolved_yaml is missing")
        resolved = _attr_text(f.attrs["resolved_yaml"])
        settings = scenario_settings(resolved)
        order = controller_order(resolved)
        groups = [name for name in f if isinstance(f[name], h5py.Group) and "time" in f[name]]
        groups.sort(key=lambda n: (order.index(n) if n in order else len(order), n))
        if not groups:
            raise InputError(f"{path}: no controller group with a 'time' dataset")

        def need(group, name):
            if name not in group:
                raise InputError(f"{path}: /{group.name.strip('/')}/{name}: dataset missing")
            return np.asarray(group[name][...], dtype=float)

        controllers = {}
        for name in groups:
            g = f[name]
            c = {key: need(g, key) for key in (
                "time", "leader/x", "leader/y", "follower/x", "follower/y", "relative/x",
                "relative/y", "reference/x", "reference/y", "command/speed",
                "command/turn_rate", "solver/solve_time_us", "leader/speed")}
            k = len(c["command/speed"])
            if len(c["time"]) != k + 1:
                raise InputError(f"{path}: /{name}: time has {len(c['time'])} samples, "
                                 f"command/speed {k} (expected K+1 and K)")
            c["settle_time_s"] = float(g.attrs.get("settle_time_s", float("nan")))
            if "model_set" in g:
                c["weights"] = need(g, "model_set/weights")
                c["model_time"] = need(g, "model_set/time")
                c["model_x"] = need(g, "model_set/x")
                c["model_y"] = need(g, "model_set/y")
                if c["weights"].ndim != 2 or c["weights"].shape != (k, len(c["model_time"])):
                    raise InputError(f"{path}: /{name}/model_set/weights: shape "
                                     f"{c['weights'].shape}, expected ({k}, "
                                     f"{len(c['model_time'])})")
            controllers[name] = c
        return {
            "name": _attr_text(f.attrs.get("scenario_name", os.path.basename(path))),
            "settings": settings,
            "controllers": controllers,
        }


# ---- figures --------------------------------------------------------------------------------

def colour_of(name, index):
    return CONTROLLER_COLOURS.get(name, EXTRA_COLOURS[index % len(EXTRA_COLOURS)])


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


def make_figures(result, folder, fmt="png", dpi=110):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    name = result["name"]
    s = result["settings"]
    ctrls = result["controllers"]
    written = []
    x_c, y_c = s["target_m"]
    first = next(iter(ctrls.values()))

    def new(title, xlabel, ylabel, size=(8, 4.5)):
        fig, ax = plt.subplots(figsize=size, constrained_layout=True)
        ax.set_title(f"{name}: {title}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        return fig, ax

    def step_times(c):
        return c["time"][:-1]   # command k is applied over [t_k, t_k+1)

    # Flight paths in the world frame (Figs 6, 11). The leader is the same for every controller.
    fig, ax = new("flight paths (world frame)", "x east [m]", "y north [m]", size=(7, 7))
    ax.plot(first["leader/x"], first["leader/y"], color="black", lw=1.6, label="leader")
    ax.plot(first["leader/x"][0], first["leader/y"][0], "o", color="black", ms=5)
    for i, (cn, c) in enumerate(ctrls.items()):
        ax.plot(c["follower/x"], c["follower/y"], color=colour_of(cn, i), lw=1.2,
                ls="-" if i == 0 else "--", label=f"follower, {cn.upper()}")
        ax.plot(c["follower/x"][0], c["follower/y"][0], "o", color=colour_of(cn, i), ms=5)
    ax.plot([], [], "o", color="gray", ms=5, label="start")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best")
    save(fig, folder, f"paths.{fmt}", dpi, written)

    # Relative position with reference (16) and target (Figs 7-8, 12-13).
    for axis, target in (("x", x_c), ("y", y_c)):
        fig, ax = new(f"relative {axis} (follower relative to leader, track frame)", "time [s]",
                      f"relative {axis} [m]")
        ref_drawn = None
        for i, (cn, c) in enumerate(ctrls.items()):
            ref = c[f"reference/{axis}"]
            if ref_drawn is None or not np.allclose(ref, ref_drawn, rtol=0, atol=1e-9):
                ax.plot(c["time"], ref, color="gray", lw=2.5, alpha=0.6,
                        label="reference (16)" + ("" if ref_drawn is None else f", {cn.upper()}"))
                ref_drawn = ref
            ax.plot(c["time"], c[f"relative/{axis}"], color=colour_of(cn, i), lw=1.2,
                    ls="-" if i == 0 else "--", label=cn.upper())
        ax.axhline(target, color="black", ls=":", lw=1, label=f"target {axis}_c = {target:g} m")
        ax.legend(loc="best")
        save(fig, folder, f"relative_{axis}.{fmt}", dpi, written)

    # Commands with their limits (Figs 9-10, 14-15).
    for key, fname, label, unit, limits, limit_name in (
            ("command/speed", "speed", "follower speed command", "m/s",
             s["speed_limits_mps"], "speed limits"),
            ("command/turn_rate", "turn_rate", "follower yaw-rate command", "rad/s",
             s["turn_rate_limits_radps"], "yaw-rate limits")):
        fig, ax = new(label, "time [s]", f"{label.split(' command')[0].replace('follower ', '')} "
                      f"[{unit}]")
        for i, (cn, c) in enumerate(ctrls.items()):
            ax.step(step_times(c), c[key], where="post", color=colour_of(cn, i), lw=1.1,
                    ls="-" if i == 0 else "--", label=cn.upper())
        if fname == "speed":
            ax.plot(first["time"], first["leader/speed"], color="black", lw=0.8, ls="-.",
                    label="leader speed")
        for j, lim in enumerate(limits):
            ax.axhline(lim, color="red", ls=":", lw=1.2,
                       label=f"{limit_name} [{limits[0]:g}, {limits[1]:g}] {unit}" if j == 0 else None)
        span = limits[1] - limits[0]
        ax.set_ylim(limits[0] - 0.1 * span, limits[1] + 0.1 * span)
        ax.legend(loc="best")
        save(fig, folder, f"{fname}.{fmt}", dpi, written)

    # Formation error against time with the settle tolerance (SPEC 4).
    tol = s["settle_tolerance_m"]
    fig, (ax, axz) = plt.subplots(2, 1, figsize=(8, 6.5), constrained_layout=True, sharex=True)
    ax.set_title(f"{name}: formation error ||(x - x_c, y - y_c)||, target ({x_c:g}, {y_c:g}) m")
    for i, (cn, c) in enumerate(ctrls.items()):
        err = np.hypot(c["relative/x"] - x_c, c["relative/y"] - y_c)
        settle = c["settle_time_s"]
        lab = cn.upper() + (f", settles at {settle:.1f} s" if math.isfinite(settle)
                            else ", not settled")
        for a in (ax, axz):
            a.plot(c["time"], err, color=colour_of(cn, i), lw=1.2, ls="-" if i == 0 else "--",
                   label=lab if a is ax else None)
            if math.isfinite(settle):
                a.axvline(settle, color=colour_of(cn, i), lw=0.8, ls=":")
    for a in (ax, axz):
        a.axhline(tol, color="red", ls=":", lw=1.2,
                  label=f"settle tolerance {tol:g} m" if a is ax else None)
        a.set_ylabel("formation error [m]")
        a.grid(True, alpha=0.3)
    axz.set_ylim(0, 5 * tol)
    axz.set_title(f"zoom: 0 to {5 * tol:g} m", fontsize="medium")
    axz.set_xlabel("time [s]")
    ax.legend(loc="best")
    save(fig, folder, f"formation_error.{fmt}", dpi, written)

    # Per-step solve time against time and as a histogram.
    fig, ax = new("per-step solve time (blending, condensing, QP)", "time [s]", "solve time [µs]")
    for i, (cn, c) in enumerate(ctrls.items()):
        st = c["solver/solve_time_us"]
        ax.plot(step_times(c), st, color=colour_of(cn, i), lw=0.8, alpha=0.85,
                label=f"{cn.upper()} (mean {np.mean(st):.1f}, p99 {np.percentile(st, 99):.1f} µs)")
    ax.set_yscale("log")
    ax.legend(loc="best")
    save(fig, folder, f"solve_time.{fmt}", dpi, written)

    fig, ax = new("per-step solve time distribution", "solve time [µs]", "steps")
    all_times = np.concatenate([c["solver/solve_time_us"] for c in ctrls.values()])
    positive = all_times[all_times > 0]
    lo = positive.min() if positive.size else 0.1
    hi = max(all_times.max(), lo * 1.01)
    bins = np.geomspace(lo, hi, 80)
    for i, (cn, c) in enumerate(ctrls.items()):
        st = c["solver/solve_time_us"]
        ax.hist(np.clip(st, lo, hi), bins=bins, histtype="step", lw=1.4, color=colour_of(cn, i),
                label=f"{cn.upper()} (median {np.median(st):.1f} µs, {len(st)} steps)")
    ax.set_xscale("log")
    ax.set_yscale("log")   # rare slow steps (scheduling) stay visible beside the bulk
    ax.legend(loc="best")
    save(fig, folder, f"solve_time_hist.{fmt}", dpi, written)

    # MMPC model weights (32)-(35), one band per characteristic point.
    for cn, c in ctrls.items():
        if "weights" not in c:
            continue
        w = c["weights"]
        fig, ax = new(f"{cn.upper()} model weights (first transition of each step)", "time [s]",
                      "normalized weight [1]")
        cmap = plt.get_cmap("viridis", max(w.shape[1], 2))
        labels = [f"point {j + 1}: t = {c['model_time'][j]:g} s, "
                  f"({c['model_x'][j]:.1f}, {c['model_y'][j]:.1f}) m" for j in range(w.shape[1])]
        ax.stackplot(step_times(c), w.T, labels=labels,
                     colors=[cmap(j) for j in range(w.shape[1])], step="post", alpha=0.9)
        ax.set_ylim(0, 1.02)
        ax.set_xlim(c["time"][0], c["time"][-1])
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize="small",
                  title="characteristic point")
        save(fig, folder, f"weights_{cn}.{fmt}", dpi, written)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Figures (PNG) of a formation-sim result file.")
    parser.add_argument("result", help="formation-sim result file (HDF5)")
    parser.add_argument("-o", "--output", required=True, help="folder for the figures")
    parser.add_argument("--format", default="png", choices=["png", "svg", "pdf"])
    parser.add_argument("--dpi", type=int, default=110)
    args = parser.parse_args(argv)
    try:
        result = read_result(args.result)
    except InputError as err:
        print(f"plot.py: {err}", file=sys.stderr)
        return EXIT_INPUT
    try:
        os.makedirs(args.output, exist_ok=True)
        written = make_figures(result, args.output, args.format, args.dpi)
    except OSError as err:
        print(f"plot.py: cannot write figures to {args.output}: {err}", file=sys.stderr)
        return EXIT_IO
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
