#!/usr/bin/python3
"""Figures of formation-sim result files: a launcher of `python3 -m formation_sim.plot`
(python/formation_sim/plot.py, docs/python.md), for the repository and the installed
share/formation/ alike, where the package sits in ../python beside this script's folder.

    scripts/plot.py RESULT.h5 [MORE.h5 ...] [-o FOLDER] [--labels A,B,...]
                    [--controllers smpc,mmpc] [--format png] [--dpi 110]

The figures, options, messages and exit codes are the module's (scripts/plot.py -h). As a
module (importlib) it gives the module's functions: plot.read_result, plot.InputError, ...
"""
import os
import sys

_here = os.path.dirname(os.path.realpath(__file__))
for _folder in (os.path.join(os.path.dirname(_here), "python"), _here):
    if _folder not in sys.path:
        sys.path.insert(0, _folder)   # ends as [this folder, ../python, ...]

try:
    from formation_sim.plot import *  # noqa: E402,F401,F403
    from formation_sim.plot import main
except ImportError as _err:   # formation_sim itself needs h5py, numpy, pandas, PyYAML
    print(f"plot.py: {sys.executable} cannot import {_err.name or _err}: run the script with "
          f"/usr/bin/python3 (Debian's python3-h5py, python3-pandas, python3-yaml, "
          f"python3-matplotlib; scripts/setup.sh installs them), e.g. /usr/bin/python3 "
          f"{sys.argv[0]} ...", file=sys.stderr)
    sys.exit(3)

if __name__ == "__main__":
    sys.exit(main())
