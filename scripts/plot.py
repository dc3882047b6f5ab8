#!/usr/bin/python3
"""Figures of a formation-sim result file (docs/result-format.md), all controllers on shared axes.

    scripts/plot.py RESULT.h5 -o FOLDER [--format png] [--dpi 110]

Controllers smpc, mmpc, ampc and nmpc have fixed colours (blue, orange, green, red; others
purple, brown, ...) and line styles in file order (solid, dashed, dash-dot, dotted).

A single-follower file (`follower:` scenario) gives, in FOLDER (created if missing), each PNG
written atomically (temporary file, then rename):
  paths.png              world-frame flight paths of the leader and each follower (paper Figs 6, 11)
  relative_x.png         relative x against time with the reference (16) and the target (Figs 7, 12)
  relative_y.png         relative y, the same (Figs 8, 13)
  speed.png              follower speed command with the speed limits (Figs 9, 14)
  turn_rate.png          follower yaw-rate command with the yaw-rate limits (Figs 10, 15)
  formation_error.png    ||(x - x_c, y - y_c)|| against time with the settle tolerance
  solve_time.png         per-step solve time against time, per controller, in microseconds
  solve_time_hist.png    histogram of the per-step solve time
  weights_<ctrl>.png     MMPC: T-S model weights (32)-(35) of the first transition at each step,
                         stacked, one band per characteristic point (only for controllers with a
                         model_set group: not SMPC, AMPC or NMPC)

A `followers:` file (/<ctrl> formation groups holding /<ctrl>/<follower> runs) gives:
  paths.png              one panel per controller (shared axes, to scale unless the flight is
                         over 5 times longer than wide): the leader in black and every follower
                         in its own colour, dots at the start
  separation.png         the smallest distance over every pair of aircraft (leader included,
                         from /<ctrl>/separation/*) against time, one line per controller
  relative_x_<f>.png, relative_y_<f>.png, speed_<f>.png, turn_rate_<f>.png,
  formation_error_<f>.png
                         the single-follower figures of follower <f>, every controller on shared
                         axes, with that follower's target and limits (its `followers:` entry
                         over the scenario's); where the run has target/{x,y} (retargeting
                         events) the target is drawn as a step line and the formation error is
                         taken to the target in force at each sample
  solve_time.png, solve_time_hist.png
                         every (controller, follower) run: colour = controller, style = run
  weights_<ctrl>_<f>.png MMPC's weights, per follower
The targets and limits come from the file's resolved_yaml (python3-yaml when installed, else a
small reader of the block and flow styles formation-sim writes).

Prints the paths it wrote. Exit 2 (with a message) on a file that is not a formation-sim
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
# One colour per controller, the same in every figure; the line style follows the order.
CONTROLLER_COLOURS = {"smpc": "tab:blue", "mmpc": "tab:orange", "ampc": "tab:green",
                      "nmpc": "tab:red"}
EXTRA_COLOURS = ["tab:purple", "tab:brown", "tab:pink", "tab:olive"]
LINE_STYLES = ["-", "--", "-.", ":"]
# One colour per follower in the flight-path panels of a `followers:` file.
FOLLOWER_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple",
                    "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]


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


def _load_yaml(resolved_yaml):
    """The resolved YAML parsed by PyYAML, or None when python3-yaml is not installed."""
    try:
        import yaml  # python3-yaml, when installed
    except ImportError:
        return None
    try:
        return yaml.safe_load(resolved_yaml) or {}
    except yaml.YAMLError as err:
        raise InputError(f"resolved_yaml attribute is not valid YAML: {err}") from err


def _number_pair(value):
    if (isinstance(value, list) and len(value) == 2
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        return (float(value[0]), float(value[1]))
    return None


def scenario_settings(resolved_yaml, require_target=True):
    """Limits, target and settle tolerance from the resolved_yaml root attribute.

    With require_target False (a `followers:` scenario, where each follower may have its own
    target) a missing formation.target gives target_m None instead of an error.
    """
    wanted = {
        "speed_limits_mps": ("limits", "speed"),
        "turn_rate_limits_radps": ("limits", "turn_rate"),
        "target_m": ("formation", "target"),
        "settle_tolerance_m": ("metrics", "settle_tolerance"),
    }
    doc = _load_yaml(resolved_yaml)
    if doc is not None:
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
            out[name] = 2.0 if value is None else float(value)   # the default tolerance
            continue
        if name == "target_m" and value is None and not require_target:
            out[name] = None
            continue
        pair = _number_pair(value)
        if pair is None:
            raise InputError(f"resolved_yaml: {dotted}: expected a pair of numbers, found {value!r}")
        out[name] = pair
    return out


# A small reader of the `followers:` list for when python3-yaml is missing: block maps and block
# lists by indentation, flow maps and lists (`- {name: f1, target: [1, 2]}`), plain or quoted
# scalars. Enough for the resolved YAML formation-sim writes, not a YAML parser.

def _flow_value(text, i=0):
    """Parses one flow value of `text` from index i: returns (value, next index)."""
    n = len(text)
    while i < n and text[i] in " \t":
        i += 1
    if i < n and text[i] in "[{":
        closing = "]" if text[i] == "[" else "}"
        is_map = text[i] == "{"
        items = {} if is_map else []
        i += 1
        while True:
            while i < n and text[i] in " \t,":
                i += 1
            if i >= n:
                raise ValueError(f"unclosed '{text[i - 1]}' in {text!r}")
            if text[i] == closing:
                return items, i + 1
            if is_map:
                key, i = _flow_scalar(text, i, ":")
                if i >= n or text[i] != ":":
                    raise ValueError(f"expected ':' after {key!r} in {text!r}")
                items[str(key)], i = _flow_value(text, i + 1)
            else:
                value, i = _flow_value(text, i)
                items.append(value)
    return _flow_scalar(text, i, ",]}")


def _flow_scalar(text, i, stops):
    n = len(text)
    while i < n and text[i] in " \t":
        i += 1
    if i < n and text[i] in "\"'":
        end = text.index(text[i], i + 1)
        return text[i + 1:end], end + 1
    j = i
    while j < n and text[j] not in stops:
        j += 1
    return _parse_scalar(text[i:j]), j


def _block_value(lines, i, indent):
    """Parses the block node whose lines start at lines[i] with this indent: (value, next i).
    `lines` holds [indent, text] pairs without comments or blank lines."""
    if lines[i][1].startswith("-"):
        items = []
        while i < len(lines) and lines[i][0] == indent and lines[i][1].startswith("-"):
            rest = lines[i][1][1:].lstrip()
            if not rest:
                if i + 1 < len(lines) and lines[i + 1][0] > indent:
                    value, i = _block_value(lines, i + 1, lines[i + 1][0])
                else:
                    value, i = None, i + 1
            elif rest[0] in "[{" or not re.match(r"^[^\s\"'\[{][^:]*:(\s|$)", rest):
                value, i = _flow_value(rest)[0], i + 1
            else:   # "- key: value": a map whose keys are indented like this first key
                key_indent = indent + len(lines[i][1]) - len(rest)
                lines[i] = [key_indent, rest]
                value, i = _block_value(lines, i, key_indent)
            items.append(value)
        return items, i
    out = {}
    while i < len(lines) and lines[i][0] == indent and not lines[i][1].startswith("-"):
        m = re.match(r"^(\"[^\"]*\"|'[^']*'|[^:]+):(?:\s+(.*))?$", lines[i][1])
        if not m:
            raise ValueError(f"expected 'key: value', found {lines[i][1]!r}")
        key = m.group(1).strip().strip("\"'")
        rest = (m.group(2) or "").strip()
        i += 1
        if rest:
            out[key] = _flow_value(rest)[0]
        elif i < len(lines) and (lines[i][0] > indent
                                 or (lines[i][0] == indent and lines[i][1].startswith("-"))):
            out[key], i = _block_value(lines, i, lines[i][0])
        else:
            out[key] = None
    return out, i


def fallback_yaml_section(text, section):
    """The value of the top-level key `section` (a list or map in block or flow style), None
    when absent."""
    lines = []
    for raw in text.splitlines():
        line = _strip_comment(raw)
        if line.strip() and line.strip() not in ("---", "..."):
            lines.append([len(line) - len(line.lstrip(" ")), line.strip()])
    for i, (indent, stripped) in enumerate(lines):
        m = re.match(r"^([^:\s]+):(?:\s+(.*))?$", stripped)
        if indent != 0 or not m or m.group(1).strip("\"'") != section:
            continue
        try:
            if m.group(2):
                return _flow_value(m.group(2))[0]
            if i + 1 < len(lines) and (lines[i + 1][0] > 0 or lines[i + 1][1].startswith("-")):
                return _block_value(lines, i + 1, lines[i + 1][0])[0]
        except (ValueError, IndexError) as err:
            raise InputError(f"resolved_yaml: {section}: cannot read it without python3-yaml "
                             f"({err})") from err
        return None
    return None


def follower_settings(resolved_yaml, names, scenario):
    """Per follower of a `followers:` scenario: its target (the entry's `target`, else
    formation.target; None when neither is given) and its speed and turn-rate limits (the
    entry's `limits` over the scenario's), from the resolved YAML."""
    doc = _load_yaml(resolved_yaml)
    entries = (doc.get("followers") if isinstance(doc, dict)
               else fallback_yaml_section(resolved_yaml, "followers"))
    by_name = {}
    for entry in entries if isinstance(entries, list) else []:
        if isinstance(entry, dict) and entry.get("name") is not None:
            by_name[str(entry["name"])] = entry
    out = {}
    for name in names:
        entry = by_name.get(name, {})
        limits = entry.get("limits") if isinstance(entry.get("limits"), dict) else {}
        settings = {"target_m": _number_pair(entry.get("target")) or scenario["target_m"]}
        for key, yaml_key in (("speed_limits_mps", "speed"), ("turn_rate_limits_radps", "turn_rate")):
            value = limits.get(yaml_key)
            pair = _number_pair(value)
            if value is not None and pair is None:
                raise InputError(f"resolved_yaml: followers: {name}: limits.{yaml_key}: expected "
                                 f"a pair of numbers, found {value!r}")
            settings[key] = pair or scenario[key]
        out[name] = settings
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


def _ordered_members(group):
    """Member names in creation order when the file tracks it (formation-sim's files do; h5py
    itself lists a root group by name), else by name."""
    import h5py
    names = []
    try:
        group.id.links.iterate(lambda n: names.append(n.decode("utf-8", "replace")),
                               idx_type=h5py.h5.INDEX_CRT_ORDER)
    except (RuntimeError, ValueError, KeyError):
        names = list(group)
    return names


RUN_DATASETS = ("time", "leader/x", "leader/y", "follower/x", "follower/y", "relative/x",
                "relative/y", "reference/x", "reference/y", "command/speed",
                "command/turn_rate", "solver/solve_time_us", "leader/speed")


def _numbers(path, g, name, label):
    """Dataset g[name] as a float array of one or two dimensions; InputError naming
    /label/name for a group, a non-numeric dtype, an empty or scalar dataspace, or a size the
    file cannot hold (a tiny file declaring 10^12 elements is refused before allocating)."""
    import h5py
    import numpy as np
    where = f"{path}: /{label}/{name}" if label else f"{path}: /{name}"
    obj = g.get(name)
    if not isinstance(obj, h5py.Dataset):
        raise InputError(f"{where}: expected a dataset, found "
                         f"{'nothing' if obj is None else type(obj).__name__.lower()}")
    if obj.dtype.kind not in "iuf":
        raise InputError(f"{where}: expected numbers, found dtype {obj.dtype}")
    if obj.shape is None or obj.shape == () or len(obj.shape) > 2:
        raise InputError(f"{where}: expected an array of 1 or 2 dimensions, found shape "
                         f"{obj.shape}")
    count = int(np.prod(obj.shape, dtype=object))
    stored = obj.id.get_storage_size()
    if count > 2**28 or count * obj.dtype.itemsize > 1024 * stored + 2**20:
        raise InputError(f"{where}: declares {count} elements but the file stores {stored} "
                         f"bytes of them")
    return np.asarray(obj[...], dtype=float)


def _read_run(path, g, label):
    """One closed-loop run (a result file's per-controller layout) of group g, named `label`."""
    import numpy as np

    def need(name):
        if name not in g:
            raise InputError(f"{path}: /{label}/{name}: dataset missing")
        return _numbers(path, g, name, label)

    c = {key: need(key) for key in RUN_DATASETS}
    k = len(c["command/speed"])
    if len(c["time"]) != k + 1:
        raise InputError(f"{path}: /{label}: time has {len(c['time'])} samples, "
                         f"command/speed {k} (expected K+1 and K)")
    c["settle_time_s"] = float(g.attrs.get("settle_time_s", float("nan")))
    if "model_set" in g:   # MMPC only; SMPC, AMPC and NMPC have none
        c["weights"] = need("model_set/weights")
        c["model_time"] = need("model_set/time")
        c["model_x"] = need("model_set/x")
        c["model_y"] = need("model_set/y")
        if c["weights"].ndim != 2 or c["weights"].shape != (k, len(c["model_time"])):
            raise InputError(f"{path}: /{label}/model_set/weights: shape "
                             f"{c['weights'].shape}, expected ({k}, "
                             f"{len(c['model_time'])})")
    if "target" in g:      # the formation target in force at each sample (retargeting events)
        for axis in ("x", "y"):
            c[f"target/{axis}"] = need(f"target/{axis}")
            if len(c[f"target/{axis}"]) != k + 1:
                raise InputError(f"{path}: /{label}/target/{axis}: "
                                 f"{len(c[f'target/{axis}'])} samples, expected {k + 1}")
    return c


def _is_entry(obj):
    import h5py
    return isinstance(obj, h5py.Group) and "completed" in obj.attrs


def _read_formation(path, g, name):
    """A formation group of a `followers:` file: time, the pairwise separations, and its
    follower runs (child groups with a `completed` attribute, in creation order)."""
    import h5py
    import numpy as np
    if "time" not in g:
        raise InputError(f"{path}: /{name}/time: dataset missing")
    time = _numbers(path, g, "time", name)
    sep = g.get("separation")
    if not isinstance(sep, h5py.Group) or not len(sep):
        raise InputError(f"{path}: /{name}/separation: no separation datasets")
    separation = {}
    for pair in _ordered_members(sep):
        values = _numbers(path, sep, pair, f"{name}/separation")
        if values.shape != time.shape:
            raise InputError(f"{path}: /{name}/separation/{pair}: {values.shape[0]} samples, "
                             f"expected {len(time)}")
        separation[pair] = values
    followers = {}
    for child in _ordered_members(g):
        if _is_entry(g[child]):
            followers[child] = _read_run(path, g[child], f"{name}/{child}")
    if not followers:
        raise InputError(f"{path}: /{name}: a formation group without follower groups")
    return {
        "time": time,
        "separation": separation,
        "min_separation_m": float(g.attrs.get("min_separation_m", float("nan"))),
        "followers": followers,
    }


def read_result(path):
    """Everything the figures need, as numpy arrays; InputError when it is not a result.

    Single-follower file: "controllers" maps each controller to its run, "followers" is None.
    `followers:` file: "followers" lists the follower names (file order), "controllers" maps
    each controller to its formation (time, separation, followers: {name: run}) and
    "follower_settings" gives each follower's target and limits.
    """
    import h5py

    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    try:
        f = h5py.File(path, "r")
    except OSError as err:
        raise InputError(f"{path}: not an HDF5 file ({err})") from err
    try:
        with f:
            return _read_open_result(path, f)
    except (KeyError, ValueError, TypeError, IndexError, OSError, RuntimeError) as err:
        # A malformed file h5py or numpy trips over: exit 2 with the file, never a traceback.
        raise InputError(f"{path}: not a readable formation-sim result ({err})") from err


def _read_open_result(path, f):
    """read_result's body, on the open file."""
    import h5py
    fmt = _attr_text(f.attrs.get("format", ""))
    if fmt != RESULT_FORMAT:
        raise InputError(f"{path}: not a formation-sim result (root attribute format is "
                         f"{fmt!r}, expected {RESULT_FORMAT!r})")
    if "resolved_yaml" not in f.attrs:
        raise InputError(f"{path}: root attribute resolved_yaml is missing")
    resolved = _attr_text(f.attrs["resolved_yaml"])
    order = controller_order(resolved)
    groups = [name for name in f if isinstance(f[name], h5py.Group) and "time" in f[name]]
    groups.sort(key=lambda n: (order.index(n) if n in order else len(order), n))
    if not groups:
        raise InputError(f"{path}: no controller group with a 'time' dataset")
    formation = [n for n in groups
                 if "num_followers" in f[n].attrs or any(_is_entry(o) for o in f[n].values())]
    result = {"name": _attr_text(f.attrs.get("scenario_name", os.path.basename(path)))}
    if not formation:
        result["settings"] = scenario_settings(resolved)
        result["controllers"] = {name: _read_run(path, f[name], name) for name in groups}
        result["followers"] = None
        return result
    if len(formation) != len(groups):
        single = [n for n in groups if n not in formation]
        raise InputError(f"{path}: /{single[0]} is a single-follower group beside the "
                         f"formation group /{formation[0]}")
    settings = scenario_settings(resolved, require_target=False)
    controllers = {name: _read_formation(path, f[name], name) for name in groups}
    followers = []
    for c in controllers.values():
        followers += [n for n in c["followers"] if n not in followers]
    per_follower = follower_settings(resolved, followers, settings)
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
    """Line style of the index-th controller: the first solid, then dashed, dash-dot, dotted."""
    return LINE_STYLES[index % len(LINE_STYLES)]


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


class _Figures:
    """The figures of one result: each method draws one kind for a set of runs {label: run}
    (label = the controller; its colour and style are the controller's)."""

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

    def relative(self, runs, target, suffix="", who=""):
        """Relative position with reference (16) and target (Figs 7-8, 12-13)."""
        for axis in ("x", "y"):
            fig, ax = self.new(f"relative {axis}{who} (follower relative to leader, track frame)",
                               "time [s]", f"relative {axis} [m]")
            ref_drawn = None
            for i, (cn, c) in enumerate(runs.items()):
                ref = c[f"reference/{axis}"]
                if (ref_drawn is None or ref.shape != ref_drawn.shape
                        or not self.np.allclose(ref, ref_drawn, rtol=0, atol=1e-9)):
                    ax.plot(c["time"], ref, color="gray", lw=2.5, alpha=0.6,
                            label="reference (16)" + ("" if ref_drawn is None
                                                      else f", {cn.upper()}"))
                    ref_drawn = ref
                ax.plot(c["time"], c[f"relative/{axis}"], color=colour_of(cn, i), lw=1.2,
                        ls=style_of(i), label=cn.upper())
            self.draw_target(ax, runs, target, axis)
            ax.legend(loc="best")
            self.save(fig, f"relative_{axis}{suffix}")

    def commands(self, runs, limits_of, suffix="", who=""):
        """Commands with their limits (Figs 9-10, 14-15)."""
        first = next(iter(runs.values()))
        for key, fname, label, unit, limits, limit_name in (
                ("command/speed", "speed", "follower speed command", "m/s",
                 limits_of["speed_limits_mps"], "speed limits"),
                ("command/turn_rate", "turn_rate", "follower yaw-rate command", "rad/s",
                 limits_of["turn_rate_limits_radps"], "yaw-rate limits")):
            fig, ax = self.new(label + who, "time [s]",
                               f"{label.split(' command')[0].replace('follower ', '')} [{unit}]")
            for i, (cn, c) in enumerate(runs.items()):
                ax.step(self.step_times(c), c[key], where="post", color=colour_of(cn, i), lw=1.1,
                        ls=style_of(i), label=cn.upper())
            if fname == "speed":
                ax.plot(first["time"], first["leader/speed"], color="black", lw=0.8, ls="-.",
                        label="leader speed")
            for j, lim in enumerate(limits):
                ax.axhline(lim, color="0.35", ls=(0, (1, 3)), lw=1.2,
                           label=f"{limit_name} [{limits[0]:g}, {limits[1]:g}] {unit}"
                           if j == 0 else None)
            span = limits[1] - limits[0]
            ax.set_ylim(limits[0] - 0.1 * span, limits[1] + 0.1 * span)
            ax.legend(loc="best")
            self.save(fig, f"{fname}{suffix}")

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
        for i, (cn, c) in enumerate(runs.items()):
            err = np.hypot(c["relative/x"] - self.target_series(c, target, "x"),
                           c["relative/y"] - self.target_series(c, target, "y"))
            settle = c["settle_time_s"]
            lab = cn.upper() + (f", settles at {settle:.1f} s" if math.isfinite(settle)
                                else ", not settled")
            for a in (ax, axz):
                a.plot(c["time"], err, color=colour_of(cn, i), lw=1.2, ls=style_of(i),
                       label=lab if a is ax else None)
                if math.isfinite(settle):
                    a.axvline(settle, color=colour_of(cn, i), lw=0.8, ls=":")
        for a in (ax, axz):
            a.axhline(tol, color="0.35", ls=(0, (1, 3)), lw=1.2,
                      label=f"settle tolerance {tol:g} m" if a is ax else None)
            a.set_ylabel("formation error [m]")
            a.grid(True, alpha=0.3)
        axz.set_ylim(0, 5 * tol)
        axz.set_title(f"zoom: 0 to {5 * tol:g} m", fontsize="medium")
        axz.set_xlabel("time [s]")
        ax.legend(loc="best")
        self.save(fig, f"formation_error{suffix}")

    def solve_times(self, runs):
        """Per-step solve time against time and as a histogram. `runs` maps a label to
        (controller, run); the colour is the controller's, the style the label's."""
        np = self.np
        controllers = list(dict.fromkeys(cn for cn, _ in runs.values()))
        labels = list(runs)

        def look(label):
            cn = runs[label][0]
            single = len(labels) == len(controllers)
            return (colour_of(cn, controllers.index(cn)),
                    style_of(0 if single else labels.index(label) % len(LINE_STYLES)))

        fig, ax = self.new("per-step solve time (blending, condensing, QP)", "time [s]",
                           "solve time [µs]")
        for label, (cn, c) in runs.items():
            st = c["solver/solve_time_us"]
            colour, ls = look(label)
            ax.plot(self.step_times(c), st, color=colour, ls=ls, lw=0.8, alpha=0.85,
                    label=f"{label} (mean {np.mean(st):.1f}, p99 {np.percentile(st, 99):.1f} µs)")
        ax.set_yscale("log")
        ax.legend(loc="best")
        self.save(fig, "solve_time")

        fig, ax = self.new("per-step solve time distribution", "solve time [µs]", "steps")
        all_times = np.concatenate([c["solver/solve_time_us"] for _, c in runs.values()])
        positive = all_times[all_times > 0]
        lo = positive.min() if positive.size else 0.1
        hi = max(all_times.max(), lo * 1.01)
        bins = np.geomspace(lo, hi, 80)
        for label, (cn, c) in runs.items():
            st = c["solver/solve_time_us"]
            colour, ls = look(label)
            ax.hist(np.clip(st, lo, hi), bins=bins, histtype="step", lw=1.4, color=colour, ls=ls,
                    label=f"{label} (median {np.median(st):.1f} µs, {len(st)} steps)")
        ax.set_xscale("log")
        ax.set_yscale("log")   # rare slow steps (scheduling) stay visible beside the bulk
        ax.legend(loc="best")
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


def _single_figures(result, fig):
    """Single-follower file: every controller's follower on shared axes."""
    ctrls = result["controllers"]
    target = fig.s["target_m"]
    first = next(iter(ctrls.values()))

    # Flight paths in the world frame (Figs 6, 11). The leader is the same for every controller.
    f, ax = fig.new("flight paths (world frame)", "x east [m]", "y north [m]", size=(7, 7))
    ax.plot(first["leader/x"], first["leader/y"], color="black", lw=1.6, label="leader")
    ax.plot(first["leader/x"][0], first["leader/y"][0], "o", color="black", ms=5)
    for i, (cn, c) in enumerate(ctrls.items()):
        ax.plot(c["follower/x"], c["follower/y"], color=colour_of(cn, i), lw=1.2,
                ls=style_of(i), label=f"follower, {cn.upper()}")
        ax.plot(c["follower/x"][0], c["follower/y"][0], "o", color=colour_of(cn, i), ms=5)
    ax.plot([], [], "o", color="gray", ms=5, label="start")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best")
    fig.save(f, "paths")

    fig.relative(ctrls, target)
    fig.commands(ctrls, fig.s)
    fig.formation_error(ctrls, target)
    fig.solve_times({cn.upper(): (cn, c) for cn, c in ctrls.items()})
    for cn, c in ctrls.items():
        if "weights" in c:
            fig.weights(c, cn.upper(), f"weights_{cn}")


def _formation_figures(result, fig):
    """`followers:` file: a paths panel per controller, the minimum separation, and the
    single-follower figures once per follower (every controller on shared axes)."""
    np = fig.np
    ctrls = result["controllers"]
    followers = result["followers"]
    fcolour = {name: FOLLOWER_COLOURS[i % len(FOLLOWER_COLOURS)]
               for i, name in enumerate(followers)}

    # Flight paths: one panel per controller (shared axes), the leader black, a colour per
    # follower; dots at the start.
    n = len(ctrls)
    xs = np.concatenate([c[k] for fm in ctrls.values() for c in fm["followers"].values()
                         for k in ("leader/x", "follower/x")])
    ys = np.concatenate([c[k] for fm in ctrls.values() for c in fm["followers"].values()
                         for k in ("leader/y", "follower/y")])
    aspect = (np.ptp(ys) + 1.0) / (np.ptp(xs) + 1.0)   # data height / width
    cols = 2 if n > 1 and aspect >= 0.6 else 1         # wide paths: panels one above another
    rows = (n + cols - 1) // cols
    to_scale = aspect >= 0.2   # a long, narrow flight gets a stretched y axis instead
    width = 6.5 if cols == 2 else 9.0
    height = max(3.0, width * min(aspect, 1.5) + 1.2) if to_scale else 3.0
    f, axes = fig.plt.subplots(rows, cols, figsize=(width * cols + 1.5, height * rows),
                               squeeze=False, sharex=True, sharey=True, constrained_layout=True)
    f.suptitle(f"{fig.name}: flight paths (world frame"
               + ("" if to_scale else "; y axis stretched, not to scale") + ")")
    for ax, (cn, formation) in zip(axes.flat, ctrls.items()):
        runs = formation["followers"]
        lead = next(iter(runs.values()))
        ax.plot(lead["leader/x"], lead["leader/y"], color="black", lw=1.6, label="leader")
        ax.plot(lead["leader/x"][0], lead["leader/y"][0], "o", color="black", ms=5)
        for name, c in runs.items():
            ax.plot(c["follower/x"], c["follower/y"], color=fcolour[name], lw=1.2, label=name)
            ax.plot(c["follower/x"][0], c["follower/y"][0], "o", color=fcolour[name], ms=5)
        ax.set_title(cn.upper())
        ax.set_xlabel("x east [m]")
        ax.set_ylabel("y north [m]")
        ax.grid(True, alpha=0.3)
        if to_scale:
            ax.set_aspect("equal", adjustable="box")   # shared axes: the box adapts
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize="small")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.save(f, "paths")

    # Minimum pairwise separation (leader included) against time, per controller.
    f, ax = fig.new("minimum separation over every pair of aircraft", "time [s]",
                    "minimum separation [m]")
    for i, (cn, formation) in enumerate(ctrls.items()):
        pairs = formation["separation"]
        stacked = np.vstack(list(pairs.values()))
        closest = np.argmin(stacked, axis=0)
        smallest = stacked[closest, np.arange(stacked.shape[1])]
        k = int(np.argmin(smallest))
        pair = list(pairs)[closest[k]]
        ax.plot(formation["time"], smallest, color=colour_of(cn, i), lw=1.2, ls=style_of(i),
                label=f"{cn.upper()} (min {smallest[k]:.1f} m at {formation['time'][k]:.1f} s, "
                      f"{pair})")
    ax.set_ylim(bottom=0)
    ax.legend(loc="best")
    fig.save(f, "separation")

    # Per follower: the single-follower figures across controllers.
    for name in followers:
        runs = {cn: formation["followers"][name] for cn, formation in ctrls.items()
                if name in formation["followers"]}
        settings = result["follower_settings"][name]
        fig.relative(runs, settings["target_m"], f"_{name}", f" of {name}")
        fig.commands(runs, settings, f"_{name}", f", {name}")
        fig.formation_error(runs, settings["target_m"], f"_{name}", f" of {name}")
    fig.solve_times({f"{cn.upper()} {name}": (cn, c) for cn, formation in ctrls.items()
                     for name, c in formation["followers"].items()})
    for cn, formation in ctrls.items():
        for name, c in formation["followers"].items():
            if "weights" in c:
                fig.weights(c, f"{cn.upper()} {name}", f"weights_{cn}_{name}")


def make_figures(result, folder, fmt="png", dpi=110):
    fig = _Figures(result["name"], result["settings"], folder, fmt, dpi)
    if result.get("followers"):
        _formation_figures(result, fig)
    else:
        _single_figures(result, fig)
    return fig.written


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
        import plot_monte_carlo  # beside this script; docs/monte-carlo.md
        written += plot_monte_carlo.figures(args.result, args.output, args.format, args.dpi, save)
    except OSError as err:
        print(f"plot.py: cannot write figures to {args.output}: {err}", file=sys.stderr)
        return EXIT_IO
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
