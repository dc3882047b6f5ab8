#!/usr/bin/env python3
"""Hostile variants of a Monte Carlo result file's /monte_carlo group (docs/monte-carlo.md, "The
result file"), for the reader tests (docs/testing.md):
    hostile_mc_h5.py GOOD.h5 FOLDER
GOOD.h5 is a complete Monte Carlo file of smpc and mmpc with at least 3 runs and a varied
2-vector. Writes FOLDER/<case>.h5 for each case below, a copy of GOOD.h5 with one defect, and
prints "<case> <text>" per line: the text (the dataset or attribute) a reader's error must
name."""
import sys

import numpy as np

from hostile_h5 import write_cases  # the same damaged-copy writer, beside this file

MC = "monte_carlo"


def set_attr(name, value):
    def damage(f):
        f[MC].attrs[name] = value
    return damage


def del_attr(name):
    def damage(f):
        del f[MC].attrs[name]
    return damage


def rewrite(path, make):
    """Replaces the dataset /monte_carlo/<path> by make(old values), attributes kept."""
    def damage(f):
        old = f[MC][path]
        data, attrs = old[()], dict(old.attrs)
        del f[MC][path]
        new = f[MC].create_dataset(path, data=make(data))
        for k, v in attrs.items():
            new.attrs[k] = v
    return damage


def varied_key(f):
    return next(k for k in f[MC]["varied"] if f[MC]["varied"][k].ndim == 2)


def shorter_varied(f):
    key = varied_key(f)
    rewrite("varied/" + key, lambda v: v[:-1])(f)


def drop(path):
    def damage(f):
        del f[MC][path]
    return damage


CASES = {
    # Arrays of different lengths.
    "short_array": ("'/monte_carlo/smpc/iae_m_s': 2 values", rewrite("smpc/iae_m_s", lambda v: v[:2])),
    "long_array": ("'/monte_carlo/mmpc/completed'", rewrite("mmpc/completed", lambda v: np.concatenate([v, v]))),
    "short_seed": ("'/monte_carlo/seed'", rewrite("seed", lambda v: v[:-1])),
    "short_varied": ("'/monte_carlo/varied/", shorter_varied),
    # Run counts that disagree with the arrays, or are no counts.
    "runs_larger": ("attribute 'runs_completed'", set_attr("runs_completed", np.int64(10**6))),
    "runs_over_requested": ("attribute 'runs_completed'", set_attr("runs_completed", np.int64(10**9))),
    "runs_nan": ("attribute 'runs_completed'", set_attr("runs_completed", np.float64("nan"))),
    "runs_1e300": ("attribute 'runs_completed'", set_attr("runs_completed", np.float64(1e300))),
    "requested_nan": ("attribute 'runs_requested'", set_attr("runs_requested", np.float64("nan"))),
    "requested_negative": ("attribute 'runs_requested'", set_attr("runs_requested", np.int64(-3))),
    "root_runs": ("'monte_carlo_runs'", lambda f: f.attrs.__setitem__("monte_carlo_runs", np.int64(99))),
    "completed_but_short": ("attribute 'completed'", set_attr("runs_requested", np.int64(10**6))),
    # A group without its attributes.
    "no_completed": ("attribute 'completed'", del_attr("completed")),
    "no_status": ("attribute 'status_text'", del_attr("status_text")),
    "no_runs_requested": ("attribute 'runs_requested'", del_attr("runs_requested")),
    "no_runs_completed": ("attribute 'runs_completed'", del_attr("runs_completed")),
    "no_first_seed": ("attribute 'first_seed'", del_attr("first_seed")),
    "float_first_seed": ("attribute 'first_seed'", set_attr("first_seed", np.float64(1.0))),
    # Types and values no run writes.
    "seed_float": ("'/monte_carlo/seed'", rewrite("seed", lambda v: v.astype("f8"))),
    "seed_gap": ("'/monte_carlo/seed'", rewrite("seed", lambda v: v + np.uint64(1) * (np.arange(len(v)) > 0))),
    "no_seed": ("'/monte_carlo/seed'", drop("seed")),
    "no_iae": ("'/monte_carlo/mmpc/iae_m_s'", drop("mmpc/iae_m_s")),
    "metrics_differ": ("different metrics", drop("mmpc/final_error_m")),
    "completed_2": ("'/monte_carlo/smpc/completed'", rewrite("smpc/completed", lambda v: v * 0 + 2)),
    "matrix": ("'/monte_carlo/smpc/final_error_m'", rewrite("smpc/final_error_m", lambda v: np.stack([v, v], axis=1))),
    # All-NaN summaries.
    "iae_all_nan": ("'/monte_carlo/smpc/iae_m_s'", rewrite("smpc/iae_m_s", lambda v: v * np.nan)),
    "iae_inf": ("'/monte_carlo/mmpc/iae_m_s'", rewrite("mmpc/iae_m_s", lambda v: v + np.inf)),
}


if __name__ == "__main__":
    write_cases(CASES, sys.argv[1], sys.argv[2])
