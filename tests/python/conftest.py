"""Fixtures of the formation_sim tests: result files made by the formation-sim executable
(FORMATION_SIM, set by ctest; else build/apps/formation-sim/formation-sim) in a temporary
folder, once per session."""
import os
import subprocess
import sys

import pytest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "python"))


def _exe():
    exe = os.environ.get("FORMATION_SIM",
                         os.path.join(SOURCE, "build", "apps", "formation-sim", "formation-sim"))
    if not os.access(exe, os.X_OK):
        pytest.skip(f"no formation-sim executable at {exe} (set FORMATION_SIM)")
    return exe


@pytest.fixture(scope="session")
def exe():
    return _exe()


@pytest.fixture(scope="session")
def files(tmp_path_factory, exe):
    """{kind: path}: a single-follower file with all four controllers, a `followers:` file
    (reconfigure_vee, 2 controllers), a Monte Carlo file with a varied 2-vector."""
    out = tmp_path_factory.mktemp("results")
    runs = {
        "single": ["scenarios/paper_turn.yaml", "--set", "duration=12",
                   "--controllers", "smpc,mmpc,ampc,nmpc"],
        "formation": ["scenarios/reconfigure_vee.yaml", "--set", "duration=64",
                      "--controllers", "smpc,mmpc"],
        "monte_carlo": ["scenarios/lateral_map_mc.yaml", "--set", "duration=8",
                        "--runs", "5"],
    }
    paths = {}
    for kind, args in runs.items():
        path = str(out / f"{kind}.h5")
        subprocess.run([exe, "run", os.path.join(SOURCE, args[0]), *args[1:], "-o", path,
                        "--quiet"], check=True)
        paths[kind] = path
    return paths
