#!/usr/bin/python3
"""A notebook-style tour of a formation-sim result in Python (docs/python.md): each `# %%`
cell can be run on its own in an editor that knows cells (VS Code, Spyder, Jupyter's
jupytext), or the whole file as a script:

    /usr/bin/python3 examples/python/explore_result.py [RESULT.h5] [--plot FOLDER]

Without RESULT it flies scenarios/paper_turn.yaml (SMPC and MMPC, 60 s) with formation-sim
(FORMATION_SIM, else formation-sim on PATH, else build/apps/formation-sim/formation-sim) into
a temporary folder. With --plot it writes relative_x.png there. Needs Debian's python3-h5py,
python3-pandas (and python3-matplotlib for --plot).
"""
# %% Setup: find the package and the executable
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "python"))
import formation_sim as fs  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("result", nargs="?", help="a result file (default: fly paper_turn)")
parser.add_argument("--plot", metavar="FOLDER", help="write relative_x.png into FOLDER")
args = parser.parse_args()


def formation_sim_exe():
    for exe in (os.environ.get("FORMATION_SIM"), shutil.which("formation-sim"),
                os.path.join(REPO, "build", "apps", "formation-sim", "formation-sim")):
        if exe and os.access(exe, os.X_OK):
            return exe
    sys.exit("explore_result.py: no formation-sim executable (build it, or set FORMATION_SIM)")


# %% Run a scenario when no file is given
path = args.result
if path is None:
    scratch = tempfile.TemporaryDirectory(prefix="explore_result.")   # removed at exit
    path = os.path.join(scratch.name, "paper_turn.h5")
    subprocess.run([formation_sim_exe(), "run", os.path.join(REPO, "scenarios", "paper_turn.yaml"),
                    "--set", "duration=60", "--controllers", "smpc,mmpc", "-o", path,
                    "--quiet"], check=True)

# %% Load it: controllers, followers, the scenario it flew
r = fs.load(path)
print(r)
print("scenario:", r.name, "| duration", r.scenario["duration"], "s | target",
      r.scenario.get("formation", {}).get("target"))

# %% The metrics of every run, as a table
import pandas as pd  # noqa: E402
pd.set_option("display.width", 120)
pd.set_option("display.max_columns", 10)
print(r.summary()[["iae_m_s", "settle_time_s", "final_error_m", "solve_time_p99_us"]])

# %% One run as a DataFrame indexed by time: the formation error over the last 10 s


def target_of(follower):
    """The follower's final target: its target/{x,y} samples, else its `followers:` entry's
    target, else formation.target."""
    entries = {e.get("name"): e for e in r.scenario.get("followers", [])}
    return entries.get(follower, {}).get("target") or r.scenario["formation"]["target"]


c = r.controllers[-1]
for follower in r.followers[c]:
    df = r.frame(c, follower)
    target = ((df["target/x"].iloc[-1], df["target/y"].iloc[-1]) if "target/x" in df
              else target_of(follower))
    error = ((df["relative/x"] - target[0]) ** 2 + (df["relative/y"] - target[1]) ** 2) ** 0.5
    late = error[error.index >= error.index[-1] - 10.0]
    print(f"{c} {follower}: error over the last 10 s: mean {late.mean():.2f} "
          f"{df.attrs['units']['relative/x']}, max {late.max():.2f} "
          f"{df.attrs['units']['relative/x']}; mean speed command "
          f"{df['command/speed'].mean():.2f} {df.attrs['units']['command/speed']}")

# %% Monte Carlo files: the per-run summaries
if r.monte_carlo is not None:
    mc = r.monte_carlo
    print(mc.filter(like="iae_m_s").describe())

# %% A figure: relative x of every controller, with pandas' plot
if args.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(args.plot, exist_ok=True)
    fig, ax = plt.subplots(figsize=(8, 4.5), constrained_layout=True)
    for name in r.controllers:
        follower = r.followers[name][0]
        r.frame(name, follower)["relative/x"].plot(ax=ax, label=f"{name.upper()} {follower}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("relative x [m]")
    ax.legend()
    out = os.path.join(args.plot, "relative_x.png")
    fig.savefig(out, dpi=80)
    print("wrote", out)
