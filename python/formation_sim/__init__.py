"""Read formation-sim result files (HDF5, docs/result-format.md) into pandas and dicts.

    import formation_sim as fs
    r = fs.load("results/paper_turn.h5")
    r.controllers                  # ['smpc', 'mmpc']
    r.frame("mmpc")                # DataFrame indexed by time (s), a column per dataset
    r.metrics("mmpc")["iae_m_s"]

Needs numpy, h5py, pandas and PyYAML (Debian's python3-numpy, python3-h5py, python3-pandas,
python3-yaml); the figures (python3 -m formation_sim.plot) matplotlib too. Installs with pip
(python/pyproject.toml). The whole API: docs/python.md.
"""
from ._h5 import NotAResultError
from .result import FORMAT, SINGLE_FOLLOWER, Result, load

__all__ = ["load", "Result", "NotAResultError", "FORMAT", "SINGLE_FOLLOWER"]

__version__ = "0.1.0"   # formation-sim's version (the top-level CMakeLists.txt)
