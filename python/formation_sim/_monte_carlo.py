"""The /monte_carlo group of a result file (docs/monte-carlo.md, "The result file"), checked
before anything is drawn from it: its attributes (present, counts whole numbers that agree),
the lengths and types of its datasets, and their values. Every refusal is a NotAResultError
naming the file and the dataset or attribute (docs/python.md, "Monte Carlo summaries")."""
import math

import h5py
import numpy as np

from . import _h5
from ._h5 import NotAResultError

GROUP = "/monte_carlo"
# The group's attributes every Monte Carlo file has (older files store the counts as float64).
REQUIRED = ("completed", "status_text", "runs_requested", "runs_completed", "first_seed")
# The largest count a reader accepts: what int64 holds (the writer's type).
_MAX_COUNT = 2**63 - 1
# Per-run summaries that may be NaN in every run: a controller that never settles.
_MAY_BE_ALL_NAN = ("settle_time_s",)
# Per-run integer summaries (int64; float64 in older files).
_COUNT_SUMMARIES = ("qp_failures", "completed")


def _whole(path, where, value, low, high, what):
    """value as an int when it is a real scalar number, finite, whole and in [low, high];
    else NotAResultError naming where."""
    if isinstance(value, np.ndarray) and value.shape == (1,):
        value = value[0]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise NotAResultError(f"{path}: {where}: expected {what}, found "
                              f"{_shown(value)}")
    if isinstance(value, float) and (not math.isfinite(value) or value != math.floor(value)):
        raise NotAResultError(f"{path}: {where}: expected {what}, found {value!r}")
    if not low <= value <= high:
        raise NotAResultError(f"{path}: {where}: expected {what}, found {value!r}")
    return int(value)


def _shown(value):
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape}"
    return f"{type(value).__name__} {value!r}"[:80]


def check(path, f):
    """Checks the structure of f's /monte_carlo group (attributes, dataset types and shapes;
    no data read) and returns R, the number of runs it holds; None for a file without one."""
    group = f.get("monte_carlo")
    root_runs = f.attrs.get("monte_carlo_runs")
    if group is None and root_runs is None:
        return None
    if not isinstance(group, h5py.Group):
        raise NotAResultError(f"{path}: {GROUP}: expected a group, found "
                              f"{'nothing' if group is None else type(group).__name__.lower()}"
                              f" (root attribute monte_carlo_runs is given)")
    if root_runs is None:
        raise NotAResultError(f"{path}: root attribute monte_carlo_runs: missing beside the "
                              f"{GROUP} group")
    missing = [name for name in REQUIRED if name not in group.attrs]
    if missing:
        raise NotAResultError(f"{path}: {GROUP}: attribute {missing[0]} missing (a Monte "
                              f"Carlo group has {', '.join(REQUIRED)})")
    runs = _whole(path, "root attribute monte_carlo_runs", _h5.plain(root_runs), 0, _MAX_COUNT,
                  "a whole number of runs >= 0")
    counts = {}
    for name in ("runs_requested", "runs_completed"):
        counts[name] = _whole(path, f"{GROUP} attribute {name}", _h5.plain(group.attrs[name]),
                              0, _MAX_COUNT, "a whole number of runs >= 0")
    completed = _whole(path, f"{GROUP} attribute completed", _h5.plain(group.attrs["completed"]),
                       0, 1, "0 or 1")
    _whole(path, f"{GROUP} attribute first_seed", _h5.plain(group.attrs["first_seed"]), 0,
           2**64 - 1, "a seed, a whole number in [0, 2^64 - 1]")
    if not isinstance(_h5.plain(group.attrs["status_text"]), str):
        raise NotAResultError(f"{path}: {GROUP} attribute status_text: expected text, found "
                              f"{_shown(_h5.plain(group.attrs['status_text']))}")
    done, requested = counts["runs_completed"], counts["runs_requested"]
    if done != runs:
        raise NotAResultError(f"{path}: {GROUP} attribute runs_completed is {done}, but the "
                              f"root attribute monte_carlo_runs is {runs}")
    if done > requested:
        raise NotAResultError(f"{path}: {GROUP} attribute runs_completed is {done}, more than "
                              f"runs_requested ({requested})")
    if completed == 1 and done != requested:
        raise NotAResultError(f"{path}: {GROUP} attribute completed is 1 but runs_completed "
                              f"({done}) is not runs_requested ({requested})")
    datasets = _h5.datasets_under(group)
    names = [rel for rel, _ in datasets]
    if "seed" not in names:
        raise NotAResultError(f"{path}: {GROUP}/seed: dataset missing")
    controllers = [name for name in _h5.ordered_members(group)
                   if isinstance(group.get(name), h5py.Group) and name != "varied"]
    if not controllers:
        raise NotAResultError(f"{path}: {GROUP}: no controller group (/monte_carlo/<controller>"
                              f"/iae_m_s, ...)")
    for name in controllers:
        if f"{name}/iae_m_s" not in names:
            raise NotAResultError(f"{path}: {GROUP}/{name}/iae_m_s: dataset missing")
    for rel, ds in datasets:
        where = f"{GROUP}/{rel}"
        _h5.check_dataset(path, ds, where)
        if ds.shape[0] != done:
            raise NotAResultError(f"{path}: {where}: {ds.shape[0]} values, but {GROUP} "
                                  f"attribute runs_completed is {done}")
        if ds.ndim == 2 and not (rel.startswith("varied/") and ds.shape[1] == 2):
            raise NotAResultError(f"{path}: {where}: shape {ds.shape}, expected ({done},)"
                                  + (f" or ({done}, 2)" if rel.startswith("varied/") else ""))
    return done


def check_values(path, rel, values):
    """NotAResultError naming the dataset unless its values are ones the writer writes: seeds
    and counts whole numbers >= 0, run flags 0 or 1, and each summary finite in at least one run
    (settle time excepted: NaN when a controller never settles)."""
    where = f"{GROUP}/{rel}"
    metric = rel.rsplit("/", 1)[-1]
    if len(values) == 0:   # an interrupted Monte Carlo with no completed run
        return
    column = values.reshape(len(values), -1)
    if rel == "seed" or (not rel.startswith("varied/") and metric in _COUNT_SUMMARIES):
        as_float = column.astype(float) if column.dtype.kind == "f" else None
        if as_float is not None:
            bad = ~np.isfinite(as_float) | (as_float != np.floor(as_float)) | (as_float < 0)
        else:
            bad = column < 0
        if metric == "completed" and rel != "seed":
            bad = bad | ((column != 0) & (column != 1))
        if bad.any():
            i = int(np.argmax(bad.any(axis=1)))
            raise NotAResultError(f"{path}: {where}: run {i} holds {column[i, 0]!r}, expected "
                                  + ("0 or 1" if metric == "completed" and rel != "seed"
                                     else "a whole number >= 0"))
        return
    if metric in _MAY_BE_ALL_NAN or column.dtype.kind != "f":
        return
    if not np.isfinite(column).any():
        raise NotAResultError(f"{path}: {where}: no finite value in any of its {len(values)} "
                              f"runs")
