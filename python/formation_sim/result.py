"""formation_sim.load(path): a formation-sim result file (docs/result-format.md) as pandas
DataFrames and plain dicts; the conventions are in docs/python.md."""
import os

import h5py
import numpy as np
import pandas as pd

from . import _h5, _monte_carlo, _scenario
from ._h5 import NotAResultError

FORMAT = "formation-sim/1"
# The one follower of a single-follower (`follower:`) file, in Result.followers.
SINGLE_FOLLOWER = "follower"
# Per characteristic point (MMPC), not per sample: in Result.model_set, not in frames.
_PER_POINT = ("model_set/time", "model_set/x", "model_set/y")
# The time of each per-step sample: the frame's index already gives it.
_STEP_TIME = "command/time"


def load(path):
    """The result file at path as a Result; NotAResultError (a ValueError) naming the file and
    what is missing when it is not a formation-sim result, FileNotFoundError when absent."""
    return Result(path)


def _open(path):
    try:
        return h5py.File(path, "r")
    except OSError as err:
        raise NotAResultError(f"{path}: not an HDF5 file ({err})") from err


class Result:
    """One result file. The structure and every attribute are read by load(); the datasets
    are read from the file by each frame() / model_set() / monte_carlo call."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isfile(self.path):
            raise FileNotFoundError(2, "no such result file", self.path)
        with _open(self.path) as f:
            try:
                self._read_structure(f)
            except (KeyError, TypeError, IndexError, OSError, RuntimeError) as err:
                raise NotAResultError(f"{self.path}: not a readable formation-sim result "
                                      f"({err})") from err
        self._scenario = None
        self._monte_carlo = False   # not read yet

    # ---- structure ---------------------------------------------------------------------------

    def _read_structure(self, f):
        path = self.path
        fmt = _h5.text_attribute(f, "format", None)
        if fmt is None:
            raise NotAResultError(f"{path}: not a formation-sim result: root attribute "
                                  f"'format' is missing (expected {FORMAT!r})")
        if fmt != FORMAT:
            raise NotAResultError(f"{path}: not a formation-sim result: root attribute "
                                  f"format is {fmt!r}, expected {FORMAT!r}")
        if "resolved_yaml" not in f.attrs:
            raise NotAResultError(f"{path}: not a formation-sim result: root attribute "
                                  f"'resolved_yaml' is missing")
        self.attrs = {"/": _h5.attributes(f)}
        self.controllers = []
        self.followers = {}
        self._formation = {}
        for name in _h5.ordered_members(f):
            g = f.get(name)
            if (name == "monte_carlo" or not isinstance(g, h5py.Group)
                    or ("completed" not in g.attrs and "time" not in g)):
                continue
            self._require_time(g, f"/{name}")
            self.attrs[f"/{name}"] = _h5.attributes(g)
            runs = [child for child in _h5.ordered_members(g)
                    if isinstance(g.get(child), h5py.Group) and "completed" in g[child].attrs]
            for child in runs:
                self._require_time(g[child], f"/{name}/{child}")
                self.attrs[f"/{name}/{child}"] = _h5.attributes(g[child])
            self.controllers.append(name)
            self._formation[name] = bool(runs)
            self.followers[name] = runs if runs else [SINGLE_FOLLOWER]
        if not self.controllers and "monte_carlo" not in f:
            raise NotAResultError(f"{path}: not a formation-sim result: no controller group "
                                  f"(a group with a 'completed' attribute and a 'time' "
                                  f"dataset)")
        self._monte_carlo_runs = _monte_carlo.check(path, f)   # None: not a Monte Carlo file
        # A Monte Carlo interrupted before its first run completed holds /monte_carlo alone,
        # with empty arrays (docs/monte-carlo.md); any other file has a controller group.
        if not self.controllers and self._monte_carlo_runs != 0:
            raise NotAResultError(f"{path}: not a formation-sim result: no controller group "
                                  f"(a group with a 'completed' attribute and a 'time' "
                                  f"dataset)")
        if self._monte_carlo_runs is not None:
            self.attrs["/monte_carlo"] = _h5.attributes(f["monte_carlo"])

    def _require_time(self, g, where):
        if not isinstance(g.get("time"), h5py.Dataset):
            raise NotAResultError(f"{self.path}: not a formation-sim result: {where}/time: "
                                  f"dataset missing")

    def _group_path(self, controller, follower):
        if controller not in self.followers:
            raise KeyError(f"{self.path}: no controller {controller!r} (controllers: "
                           f"{', '.join(self.controllers)})")
        if follower is None:
            return f"/{controller}"
        if follower not in self.followers[controller]:
            raise KeyError(f"{self.path}: /{controller}: no follower {follower!r} "
                           f"(followers: {', '.join(self.followers[controller])})")
        return f"/{controller}" if not self._formation[controller] else \
            f"/{controller}/{follower}"

    # ---- root attributes -----------------------------------------------------------------------

    @property
    def name(self):
        """The scenario's name."""
        return self.attrs["/"].get("scenario_name", "")

    @property
    def scenario_text(self):
        """The resolved scenario as formation-sim wrote it (YAML text)."""
        return self.attrs["/"]["resolved_yaml"]

    @property
    def scenario(self):
        """The resolved scenario (includes, defaults and --set applied) as a dict."""
        if self._scenario is None:
            self._scenario = _scenario.parse(self.scenario_text, self.path)
        return self._scenario

    @property
    def command_line(self):
        """The command line that wrote the file; None for files that do not store it."""
        return self.attrs["/"].get("command_line")

    @property
    def included(self):
        """{path relative to the scenario's folder: text} of every included file; {} for
        files that do not store them."""
        paths = self.attrs["/"].get("included_files") or []
        texts = self.attrs["/"].get("included_yaml") or []
        return dict(zip(paths, texts))

    def is_formation(self, controller):
        """True when /<controller> holds several follower groups (a `followers:` file)."""
        self._group_path(controller, None)
        return self._formation[controller]

    def metrics(self, controller, follower=None):
        """The attributes of one run (metrics, completed, status_text) as a dict; with
        follower None on a `followers:` file, the formation group's."""
        return dict(self.attrs[self._group_path(controller, follower)])

    @property
    def metric_table(self):
        """{metric: {'units': ..., 'better': 'lower' | 'higher' | 'none'}} for every metric the
        file holds, in the writer's order, from the root attributes metric_names, metric_units
        and metric_better (docs/result-format.md, "Metrics"). Older files without them: the
        Monte Carlo per-run arrays with their units and 'better' None; {} for a single run."""
        root = self.attrs["/"]
        names = root.get("metric_names")
        if names is not None:
            units, better = root.get("metric_units") or [], root.get("metric_better") or []
            if not (isinstance(names, list) and len(units) == len(names) == len(better)):
                raise NotAResultError(f"{self.path}: root attributes metric_names, metric_units "
                                      f"and metric_better: expected three string arrays of "
                                      f"the same length")
            return {n: {"units": u, "better": b} for n, u, b in zip(names, units, better)}
        table = {}
        if self._monte_carlo_runs is not None:
            df = self.monte_carlo
            for column in df.columns:
                if "/" in column and not column.startswith("varied/"):
                    metric = column.split("/", 1)[1]
                    table.setdefault(metric, {"units": df.attrs["units"][column], "better": None})
        return table

    def summary(self):
        """Every run's metrics: one row per (controller, follower), one column per attribute."""
        rows, index = [], []
        for c in self.controllers:
            for fol in self.followers[c]:
                rows.append(self.metrics(c, fol))
                index.append((c, fol))
        return pd.DataFrame(rows, index=pd.MultiIndex.from_tuples(index,
                                                                    names=["controller",
                                                                           "follower"]))

    # ---- time series ---------------------------------------------------------------------------

    def frame(self, controller, follower=None):
        """The time series of one run as a DataFrame indexed by time (s), one column per
        dataset named by its path below the run's group ('relative/x', 'command/speed'; a
        2-D dataset gives 'model_set/weights[0]', ...). Per-step datasets (K samples) are
        at t_0 .. t_{K-1}, missing (NaN, <NA> for integers) at t_K. df.attrs['units'] and
        df.attrs['description'] map each column (and 'time') to its units and description.
        follower None on a `followers:` file: the formation group (time, separation/*)."""
        where = self._group_path(controller, follower)
        with _open(self.path) as f:
            try:
                return self._frame(f[where], where)
            except (KeyError, TypeError, IndexError, OSError, RuntimeError) as err:
                raise NotAResultError(f"{self.path}: {where}: not readable ({err})") from err

    def _frame(self, g, where):
        time = _h5.read_dataset(self.path, g.get("time"), f"{where}/time")
        if time.ndim != 1:
            raise NotAResultError(f"{self.path}: {where}/time: expected 1 dimension, found "
                                  f"shape {time.shape}")
        n = len(time)
        columns, left_out = {}, []
        units, descriptions = {"time": _units(g["time"])}, {"time": _description(g["time"])}
        for rel, ds in _h5.datasets_under(g):
            if rel in ("time", _STEP_TIME) or rel in _PER_POINT:
                continue
            _h5.check_dataset(self.path, ds, f"{where}/{rel}")
            if ds.shape[0] not in (n, n - 1):
                left_out.append(rel)
                continue
            values = _h5.read_dataset(self.path, ds, f"{where}/{rel}")
            names = [rel] if values.ndim == 1 else [f"{rel}[{j}]" for j in
                                                     range(values.shape[1])]
            parts = [values] if values.ndim == 1 else list(values.T)
            for name, part in zip(names, parts):
                columns[name] = _padded(part, n)
                units[name] = _units(ds)
                descriptions[name] = _description(ds)
        df = pd.DataFrame(columns, index=pd.Index(np.asarray(time, dtype=float), name="time"))
        df.attrs["units"] = units
        df.attrs["description"] = descriptions
        df.attrs["source"] = f"{self.path}:{where}"
        df.attrs["not_in_frame"] = left_out   # datasets of another length: array()
        return df

    def array(self, controller, dataset, follower=None):
        """One dataset of a run as stored (numpy array), e.g. 'model_set/weights'."""
        where = self._group_path(controller, follower)
        with _open(self.path) as f:
            return _h5.read_dataset(self.path, f[where].get(dataset), f"{where}/{dataset}")

    def model_set(self, controller, follower=None):
        """MMPC's characteristic points: a DataFrame indexed by point (0 .. S-1) with columns
        time (s), x, y (m); None for a controller without a model set."""
        where = self._group_path(controller, follower)
        with _open(self.path) as f:
            g = f[where]
            if "model_set" not in g:
                return None
            data, units = {}, {}
            for axis in ("time", "x", "y"):
                ds = g["model_set"].get(axis)
                data[axis] = _h5.read_dataset(self.path, ds, f"{where}/model_set/{axis}")
                units[axis] = _units(ds)
        df = pd.DataFrame(data, index=pd.RangeIndex(len(data["time"]), name="point"))
        df.attrs["units"] = units
        return df

    # ---- Monte Carlo ---------------------------------------------------------------------------

    @property
    def monte_carlo(self):
        """The per-run summaries of a Monte Carlo file as a DataFrame indexed by run, columns
        'seed', '<controller>/<metric>' and 'varied/<key>' (a 2-vector: 'varied/<key>[0]',
        '[1]'); df.attrs['units'], df.attrs['monte_carlo'] (the group's attributes: runs,
        paired statistics). None for a file without a /monte_carlo group. NotAResultError
        naming the dataset or attribute when the group is malformed (load() checks its
        attributes and shapes, this its values: docs/python.md)."""
        if self._monte_carlo is False:
            self._monte_carlo = self._read_monte_carlo()
        return self._monte_carlo

    def _read_monte_carlo(self):
        if self._monte_carlo_runs is None:
            return None
        with _open(self.path) as f:
            mc = f["monte_carlo"]
            columns, units = {}, {}
            for rel, ds in _h5.datasets_under(mc):
                values = _h5.read_dataset(self.path, ds, f"/monte_carlo/{rel}")
                _monte_carlo.check_values(self.path, rel, values)
                names = [rel] if values.ndim == 1 else [f"{rel}[{j}]" for j in
                                                         range(values.shape[1])]
                for name, part in zip(names, [values] if values.ndim == 1 else values.T):
                    columns[name] = part
                    units[name] = _units(ds)
        df = pd.DataFrame(columns, index=pd.RangeIndex(self._monte_carlo_runs, name="run"))
        df.attrs["units"] = units
        df.attrs["monte_carlo"] = dict(self.attrs["/monte_carlo"])
        return df

    def __repr__(self):
        counts = sorted({len(v) for v in self.followers.values()})
        mc = self.attrs["/"].get("monte_carlo_runs")
        return (f"<formation_sim.Result {self.name!r} ({self.path}): controllers "
                f"{', '.join(self.controllers)}; followers per controller "
                f"{'/'.join(map(str, counts))}" + (f"; Monte Carlo, {mc} runs" if mc else "")
                + ">")


def _units(ds):
    return _h5.text_attribute(ds, "units")


def _description(ds):
    return _h5.text_attribute(ds, "description")


def _padded(values, n):
    """values (n or n - 1 samples) as a column of n rows, missing at the end when short."""
    if len(values) == n:
        return values
    if values.dtype.kind in "iu":   # integers stay exact: a nullable column, <NA> at t_K
        data = np.append(values, values.dtype.type(0))
        mask = np.zeros(n, dtype=bool)
        mask[-1] = True
        return pd.arrays.IntegerArray(data, mask)
    return np.append(values.astype(float), np.nan)
