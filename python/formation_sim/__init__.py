"""Read formation-sim result files (HDF5, docs/result-format.md) into pandas and dicts.

    import formation_sim as fs
    r = fs.load("results/paper_turn.h5")
    r.controllers                  # ['smpc', 'mmpc']
    r.frame("mmpc")                # DataFrame indexed by time (s), a column per dataset
    r.metrics("mmpc")["iae_m_s"]

Needs Debian's python3-h5py, python3-numpy and python3-pandas (python3-yaml for
Result.scenario, else a small built-in reader). The whole API: docs/python.md.
"""
from ._h5 import NotAResultError
from .result import FORMAT, SINGLE_FOLLOWER, Result, load

__all__ = ["load", "Result", "NotAResultError", "FORMAT", "SINGLE_FOLLOWER"]
