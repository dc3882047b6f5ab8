"""Malformed /monte_carlo groups (docs/python.md, "Monte Carlo summaries"): copies of a real
Monte Carlo file written by formation-sim, each changed in one way with h5py (an array cut
short, a count attribute larger, NaN, 1e300, negative or text, an attribute deleted, summaries
all NaN, a dataset of text), refused by formation_sim with the dataset or attribute named, and
by the figures' command line with exit 2 and one line on stderr; the real file, and one a
SIGTERM interrupted, are read."""
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

import formation_sim as fs

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _replace(f, path, values):
    attrs = dict(f[path].attrs)
    del f[path]
    f[path] = values
    for key, value in attrs.items():
        f[path].attrs[key] = value


def _set_attr(obj, name, value):
    if name in obj.attrs:
        del obj.attrs[name]
    obj.attrs[name] = value


def _truncate(path):
    def change(f):
        _replace(f, path, f[path][:-1])
    return change


def _attr(where, name, value):
    def change(f):
        _set_attr(f[where], name, value)
    return change


def _delete_attr(where, name):
    def change(f):
        del f[where].attrs[name]
    return change


def _fill(path, value):
    def change(f):
        _replace(f, path, np.full(f[path].shape, value, dtype=f[path].dtype))
    return change


# name: (change, where the file is refused: "load" or "monte_carlo", text of the message)
CASES = {
    "iae_cut_short": (_truncate("monte_carlo/smpc/iae_m_s"), "load",
                      "/monte_carlo/smpc/iae_m_s: 4 values, but /monte_carlo attribute "
                      "runs_completed is 5"),
    "seed_cut_short": (_truncate("monte_carlo/seed"), "load", "/monte_carlo/seed: 4 values"),
    "varied_cut_short": (_truncate("monte_carlo/varied/follower.relative"), "load",
                         "/monte_carlo/varied/follower.relative: 4 values"),
    "varied_three_columns": (
        lambda f: _replace(f, "monte_carlo/varied/follower.relative",
                           np.zeros((5, 3))), "load",
        "/monte_carlo/varied/follower.relative: shape (5, 3), expected (5,) or (5, 2)"),
    "metric_two_columns": (lambda f: _replace(f, "monte_carlo/mmpc/final_error_m",
                                              np.zeros((5, 2))), "load",
                           "/monte_carlo/mmpc/final_error_m: shape (5, 2), expected (5,)"),
    "runs_completed_larger": (_attr("monte_carlo", "runs_completed", np.int64(6)), "load",
                              "/monte_carlo attribute runs_completed is 6, but the root "
                              "attribute monte_carlo_runs is 5"),
    "all_counts_larger": (lambda f: (_set_attr(f, "monte_carlo_runs", np.int64(6)),
                                     _set_attr(f["monte_carlo"], "runs_completed", np.int64(6)),
                                     _set_attr(f["monte_carlo"], "runs_requested", np.int64(6))),
                          "load", "/monte_carlo/seed: 5 values, but /monte_carlo attribute "
                                  "runs_completed is 6"),
    "runs_completed_nan": (_attr("monte_carlo", "runs_completed", np.float64("nan")), "load",
                           "/monte_carlo attribute runs_completed: expected a whole number of "
                           "runs >= 0, found nan"),
    "runs_completed_1e300": (_attr("monte_carlo", "runs_completed", 1e300), "load",
                             "/monte_carlo attribute runs_completed: expected a whole number of "
                             "runs >= 0, found 1e+300"),
    "runs_completed_fraction": (_attr("monte_carlo", "runs_completed", 4.5), "load",
                                "runs_completed: expected a whole number of runs >= 0, found "
                                "4.5"),
    "runs_completed_negative": (_attr("monte_carlo", "runs_completed", np.int64(-5)), "load",
                                "runs_completed: expected a whole number of runs >= 0, found -5"),
    "runs_completed_text": (_attr("monte_carlo", "runs_completed", "5"), "load",
                            "runs_completed: expected a whole number of runs >= 0, found str "
                            "'5'"),
    "runs_requested_nan": (_attr("monte_carlo", "runs_requested", np.float64("nan")), "load",
                           "/monte_carlo attribute runs_requested: expected a whole number"),
    "runs_requested_smaller": (_attr("monte_carlo", "runs_requested", np.int64(4)), "load",
                               "runs_completed is 5, more than runs_requested (4)"),
    "complete_but_short": (_attr("monte_carlo", "runs_requested", np.int64(9)), "load",
                           "/monte_carlo attribute completed is 1 but runs_completed (5) is not "
                           "runs_requested (9)"),
    "root_runs_1e300": (_attr("/", "monte_carlo_runs", 1e300), "load",
                        "root attribute monte_carlo_runs: expected a whole number of runs >= 0, "
                        "found 1e+300"),
    "root_runs_missing": (_delete_attr("/", "monte_carlo_runs"), "load",
                          "root attribute monte_carlo_runs: missing beside the /monte_carlo "
                          "group"),
    "first_seed_negative": (_attr("monte_carlo", "first_seed", np.int64(-1)), "load",
                            "/monte_carlo attribute first_seed: expected a seed"),
    "completed_two": (_attr("monte_carlo", "completed", np.int64(2)), "load",
                      "/monte_carlo attribute completed: expected 0 or 1, found 2"),
    "status_text_number": (_attr("monte_carlo", "status_text", np.int64(0)), "load",
                           "/monte_carlo attribute status_text: expected text"),
    "group_is_a_dataset": (lambda f: (f.__delitem__("monte_carlo"),
                                      f.create_dataset("monte_carlo", data=np.zeros(5))),
                           "load", "/monte_carlo: expected a group, found dataset"),
    "no_controller_iae": (lambda f: f.__delitem__("monte_carlo/mmpc/iae_m_s"), "load",
                          "/monte_carlo/mmpc/iae_m_s: dataset missing"),
    "no_seed": (lambda f: f.__delitem__("monte_carlo/seed"), "load",
                "/monte_carlo/seed: dataset missing"),
    "iae_as_text": (lambda f: _replace(f, "monte_carlo/smpc/iae_m_s",
                                       np.array([b"a"] * 5, dtype="S1")), "load",
                    "/monte_carlo/smpc/iae_m_s: expected numbers, found dtype |S1"),
    "iae_all_nan": (_fill("monte_carlo/smpc/iae_m_s", np.nan), "monte_carlo",
                    "/monte_carlo/smpc/iae_m_s: no finite value in any of its 5 runs"),
    "final_error_all_nan": (_fill("monte_carlo/mmpc/final_error_m", np.nan), "monte_carlo",
                            "/monte_carlo/mmpc/final_error_m: no finite value"),
    "seed_negative": (lambda f: _replace(f, "monte_carlo/seed", -np.arange(1, 6)), "monte_carlo",
                      "/monte_carlo/seed: run 0 holds -1, expected a whole number >= 0"),
    "run_completed_three": (_fill("monte_carlo/smpc/completed", 3), "monte_carlo",
                            "/monte_carlo/smpc/completed: run 0 holds 3, expected 0 or 1"),
    "qp_failures_nan": (lambda f: _replace(f, "monte_carlo/mmpc/qp_failures",
                                           np.full(5, np.nan)), "monte_carlo",
                        "/monte_carlo/mmpc/qp_failures: run 0 holds nan"),
}
for _name in ("completed", "status_text", "runs_requested", "runs_completed", "first_seed"):
    CASES[f"no_{_name}"] = (_delete_attr("monte_carlo", _name), "load",
                            f"/monte_carlo: attribute {_name} missing")


def _malformed(files, tmp_path, name):
    change = CASES[name][0]
    path = tmp_path / f"{name}.h5"
    shutil.copyfile(files["monte_carlo"], path)
    with h5py.File(path, "a") as f:
        change(f)
    return path


def test_the_real_file_passes(files):
    """The checks hold on what formation-sim writes (the independent truth: the writer)."""
    r = fs.load(files["monte_carlo"])
    mc = r.monte_carlo
    with h5py.File(files["monte_carlo"]) as f:
        assert len(mc) == f["monte_carlo"].attrs["runs_completed"] == f.attrs["monte_carlo_runs"]


@pytest.mark.parametrize("name", sorted(CASES))
def test_reader_refuses(files, tmp_path, name):
    path = _malformed(files, tmp_path, name)
    _, stage, words = CASES[name]
    if stage == "load":
        with pytest.raises(fs.NotAResultError) as err:
            fs.load(path)
    else:
        r = fs.load(path)   # the controller groups stay readable
        assert r.frame("smpc") is not None
        with pytest.raises(fs.NotAResultError) as err:
            r.monte_carlo
    message = str(err.value)
    assert message.startswith(f"{path}: "), message
    assert words in message, message


def test_never_settled_is_not_malformed(files, tmp_path):
    """settle_time_s is NaN in every run when a controller never settles: read as stored."""
    path = tmp_path / "never_settles.h5"
    shutil.copyfile(files["monte_carlo"], path)
    with h5py.File(path, "a") as f:
        _fill("monte_carlo/smpc/settle_time_s", np.nan)(f)
    assert fs.load(path).monte_carlo["smpc/settle_time_s"].isna().all()


def _no_completed_run(files, tmp_path):
    """What a Monte Carlo interrupted before its first run completed writes (as formation-sim
    does, tests/reliability/monte_carlo_test.sh): /monte_carlo alone, its arrays empty."""
    path = tmp_path / "no_run.h5"
    shutil.copyfile(files["monte_carlo"], path)
    with h5py.File(path, "a") as f:
        for name in [n for n in f if n != "monte_carlo"]:
            del f[name]
        arrays = []
        f["monte_carlo"].visititems(lambda rel, obj: arrays.append(rel)
                                    if isinstance(obj, h5py.Dataset) else None)
        for rel in arrays:
            _replace(f, f"monte_carlo/{rel}", f[f"monte_carlo/{rel}"][:0])
        _set_attr(f["monte_carlo"], "runs_completed", np.int64(0))
        _set_attr(f["monte_carlo"], "completed", np.int32(0))
        _set_attr(f, "monte_carlo_runs", np.int64(0))
    return path


def test_no_completed_run_is_read_and_not_drawn(files, tmp_path):
    """The file of a Monte Carlo with no completed run is well formed (no controller, 0 runs);
    the figures' command line says there is nothing to draw (exit 2, one line)."""
    path = _no_completed_run(files, tmp_path)
    r = fs.load(path)
    assert r.controllers == [] and len(r.monte_carlo) == 0
    done = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "scripts", "plot.py"),
                           str(path), "-o", str(tmp_path / "figs")],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert done.returncode == 2, done.stderr
    assert done.stderr.splitlines() == [f"plot.py: {path}: no run to draw: a Monte Carlo "
                                        f"interrupted before its first run completed "
                                        f"(runs_completed = 0)"], done.stderr


@pytest.mark.parametrize("launch", ["script", "module"])
@pytest.mark.parametrize("name", ["iae_cut_short", "runs_completed_nan", "runs_completed_1e300",
                                  "no_runs_completed", "iae_all_nan", "varied_three_columns",
                                  "group_is_a_dataset"])
def test_plot_refuses(files, tmp_path, name, launch):
    """The figures' command line (scripts/plot.py, python3 -m formation_sim.plot): exit 2, one
    line on stderr naming the file and the dataset or attribute, no figure written."""
    path = _malformed(files, tmp_path, name)
    out = tmp_path / "figs"
    env = dict(os.environ, PYTHONPATH=os.path.join(SOURCE, "python"))
    command = ([os.path.join(SOURCE, "scripts", "plot.py")] if launch == "script"
               else ["-m", "formation_sim.plot"])
    done = subprocess.run(["/usr/bin/python3", *command, str(path), "-o", str(out)],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith(f"plot.py: {path}: "), lines[0]
    assert CASES[name][2] in lines[0], lines[0]
    assert not out.exists() or not any(out.iterdir())
    assert done.stdout == ""


def _interrupted_monte_carlo(exe, target, wait_s):
    """Starts a long Monte Carlo, sends SIGTERM after wait_s, returns the file it left."""
    proc = subprocess.Popen([exe, "run", os.path.join(SOURCE, "scenarios", "lateral_map_mc.yaml"),
                             "--set", "duration=8", "--runs", "20000", "--jobs", "1",
                             "-o", str(target), "--quiet"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    time.sleep(wait_s)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM, err
    partial = target.with_name(target.stem + ".partial.h5")   # an interrupted result goes there
    return partial if partial.exists() else target


def test_interrupted_file_is_read(exe, tmp_path):
    """A Monte Carlo stopped by SIGTERM (completed = 0, runs_completed < runs_requested) is a
    well-formed file: read, its summaries as long as runs_completed. A signal that comes while
    the runs are still being drawn (a loaded machine) leaves 0 completed runs: then the wait is
    doubled and the run repeated, so that the check is made on a file with completed runs."""
    for attempt, wait_s in enumerate((3.0, 6.0, 12.0, 24.0)):
        path = _interrupted_monte_carlo(exe, tmp_path / f"stopped{attempt}.h5", wait_s)
        r = fs.load(path)
        mc = r.monte_carlo
        attrs = mc.attrs["monte_carlo"]
        assert attrs["completed"] == 0
        assert attrs["runs_requested"] == 20000
        assert len(mc) == attrs["runs_completed"] == r.attrs["/"]["monte_carlo_runs"]
        if attrs["runs_completed"] > 0:
            break
    assert 0 < attrs["runs_completed"] < 20000


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))
