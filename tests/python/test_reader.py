"""formation_sim.load against h5py reads of the same files (the independent truth): frames,
metrics, scenario, Monte Carlo summaries, and the errors for files that are not results."""
import math
import shutil

import h5py
import numpy as np
import pandas as pd
import pytest
import yaml

import formation_sim as fs


def h5_datasets(group, prefix=""):
    """{path: dataset} below group, not entering groups with a `completed` attribute."""
    out = {}
    for name, obj in group.items():
        if isinstance(obj, h5py.Dataset):
            out[prefix + name] = obj
        elif "completed" not in obj.attrs:
            out.update(h5_datasets(obj, prefix + name + "/"))
    return out


def check_frame(df, group):
    """Every column of df equals its dataset in group; every per-sample dataset is a column."""
    time = group["time"][...]
    n = len(time)
    np.testing.assert_array_equal(df.index.to_numpy(), time)
    assert df.index.name == "time" and df.attrs["units"]["time"] == "s"
    seen = set()
    for path, ds in h5_datasets(group).items():
        if path in ("time", "command/time") or path in ("model_set/time", "model_set/x",
                                                         "model_set/y"):
            continue
        values = ds[...]
        assert values.shape[0] in (n, n - 1), path
        cols = [path] if values.ndim == 1 else [f"{path}[{j}]" for j in range(values.shape[1])]
        parts = [values] if values.ndim == 1 else list(values.T)
        for col, part in zip(cols, parts):
            got = df[col].to_numpy(dtype=float, na_value=np.nan)
            np.testing.assert_array_equal(got[:len(part)], part.astype(float), err_msg=col)
            if len(part) == n - 1:   # per step: missing at t_K
                assert pd.isna(df[col].iloc[-1]), col
            units = ds.attrs["units"]
            assert df.attrs["units"][col] == (units.decode() if isinstance(units, bytes)
                                              else units)
            seen.add(col)
    assert seen == set(df.columns)


def test_single_follower_file(files):
    r = fs.load(files["single"])
    with h5py.File(files["single"]) as f:
        assert r.controllers == ["smpc", "mmpc", "ampc", "nmpc"]
        assert r.followers == {c: ["follower"] for c in r.controllers}
        for c in r.controllers:
            assert not r.is_formation(c)
            df = r.frame(c)
            check_frame(df, f[c])
            assert df.equals(r.frame(c, "follower"))   # the one follower, by name too
            assert len(df) == 61   # 12 s / 0.2 s + 1
            for key, value in f[c].attrs.items():
                got = r.metrics(c)[key]
                if isinstance(value, float) and math.isnan(value):
                    assert math.isnan(got)
                else:
                    assert got == (value.decode() if isinstance(value, bytes) else value), key
        assert r.attrs["/"]["seed"] == f.attrs["seed"]
        assert r.attrs["/"]["dt"] == f.attrs["dt"]
        assert r.scenario == yaml.safe_load(f.attrs["resolved_yaml"]) | {
            "mpc": r.scenario["mpc"]}   # PyYAML 1.1 reads 1e-10 as a string; we as a float
        assert r.scenario["mpc"]["nmpc_tolerance"] == 1e-10
        assert r.scenario["duration"] == 12
        w = f["mmpc/model_set/weights"][...]
        df = r.frame("mmpc")
        np.testing.assert_array_equal(
            df[[f"model_set/weights[{j}]" for j in range(w.shape[1])]].to_numpy()[:-1], w)
        points = r.model_set("mmpc")
        np.testing.assert_array_equal(points["x"], f["mmpc/model_set/x"][...])
        assert r.model_set("smpc") is None
        np.testing.assert_array_equal(r.array("mmpc", "model_set/weights"), w)
    assert r.monte_carlo is None
    summary = r.summary()
    assert list(summary.index) == [(c, "follower") for c in r.controllers]
    assert summary.loc[("mmpc", "follower"), "iae_m_s"] == r.metrics("mmpc")["iae_m_s"]


def test_followers_file_reads_like_a_single_one(files):
    r = fs.load(files["formation"])
    with h5py.File(files["formation"]) as f:
        assert r.controllers == ["smpc", "mmpc"]
        names = ["f1", "f2", "f3", "f4"]
        assert r.followers == {"smpc": names, "mmpc": names}
        for c in r.controllers:
            assert r.is_formation(c)
            for name in names:
                check_frame(r.frame(c, name), f[c][name])
                assert r.metrics(c, name)["iae_m_s"] == f[c][name].attrs["iae_m_s"]
            formation = r.frame(c)   # follower None: the formation group itself
            check_frame(formation, f[c])
            assert "separation/leader-f1" in formation.columns
            assert r.metrics(c)["num_followers"] == f[c].attrs["num_followers"]
        # The same columns as in a single-follower file (retargeted followers add target/*).
        single = set(fs.load(files["single"]).frame("smpc").columns)
        assert single <= set(r.frame("mmpc", "f1").columns) | {"follower/speed"}
        assert any({"target/x", "target/y"} <= set(r.frame("mmpc", n).columns) for n in names)
    with pytest.raises(KeyError, match="no follower 'f9'.*f1, f2, f3, f4"):
        r.frame("smpc", "f9")
    with pytest.raises(KeyError, match="no controller 'nmpc'"):
        r.frame("nmpc")


def test_monte_carlo_summaries(files):
    r = fs.load(files["monte_carlo"])
    mc = r.monte_carlo
    with h5py.File(files["monte_carlo"]) as f:
        g = f["monte_carlo"]
        assert len(mc) == 5 and mc.index.name == "run"
        np.testing.assert_array_equal(mc["seed"], g["seed"][...])
        for c in ("smpc", "mmpc"):
            for metric, ds in g[c].items():
                np.testing.assert_array_equal(mc[f"{c}/{metric}"], ds[...])
        varied = g["varied/follower.relative"][...]
        np.testing.assert_array_equal(mc["varied/follower.relative[0]"], varied[:, 0])
        np.testing.assert_array_equal(mc["varied/follower.relative[1]"], varied[:, 1])
        assert mc.attrs["units"]["smpc/iae_m_s"] == "m s"
        assert mc.attrs["monte_carlo"]["runs_completed"] == g.attrs["runs_completed"]
        # Run 0 is the controller groups' run: its IAE is the group's metric.
        assert mc.loc[0, "mmpc/iae_m_s"] == f["mmpc"].attrs["iae_m_s"]


def test_integer_counts_and_descriptions(files, tmp_path):
    """Files with integer counts and dataset descriptions read the same: exact integers,
    <NA> at t_K for a per-step integer dataset, the descriptions in df.attrs."""
    path = tmp_path / "ints.h5"
    shutil.copyfile(files["single"], path)
    with h5py.File(path, "a") as dst:
        it = dst["smpc/solver/iterations"]
        values = it[...].astype(np.int64)
        del dst["smpc/solver/iterations"]
        dst["smpc/solver/iterations"] = values
        dst["smpc/solver/iterations"].attrs["units"] = "1"
        dst["smpc/solver/iterations"].attrs["description"] = "solver iterations"
        del dst["smpc"].attrs["qp_failures"]
        dst["smpc"].attrs["qp_failures"] = np.int64(0)   # an integer count
        # A dataset without a description (files older than the descriptions).
        if "description" in dst["smpc/relative/x"].attrs:
            del dst["smpc/relative/x"].attrs["description"]
    r = fs.load(path)
    df = r.frame("smpc")
    assert str(df["solver/iterations"].dtype) == "Int64"
    np.testing.assert_array_equal(df["solver/iterations"].iloc[:-1].to_numpy(dtype=np.int64),
                                  values)
    assert df["solver/iterations"].isna().iloc[-1]
    assert df.attrs["description"]["solver/iterations"] == "solver iterations"
    assert df.attrs["description"]["relative/x"] == ""   # absent: empty
    with h5py.File(path, "r") as f:
        stored = f["smpc/relative/y"].attrs.get("description")
    if stored is not None:   # written by the CLI: read as stored
        text = stored.decode() if isinstance(stored, bytes) else str(stored)
        assert df.attrs["description"]["relative/y"] == text
    assert r.metrics("smpc")["qp_failures"] == 0 and isinstance(r.metrics("smpc")["qp_failures"],
                                                                int)


def test_not_a_result(tmp_path, files):
    text = tmp_path / "table.csv"
    text.write_text("scenario,controller\n")
    with pytest.raises(ValueError, match=r"table\.csv: not an HDF5 file"):
        fs.load(text)
    other = tmp_path / "other.h5"
    with h5py.File(other, "w") as f:
        f.attrs["format"] = "something-else/2"
    with pytest.raises(fs.NotAResultError, match=r"other\.h5: not a formation-sim result: root "
                                                  r"attribute format is 'something-else/2'"):
        fs.load(other)
    empty = tmp_path / "empty.h5"
    h5py.File(empty, "w").close()
    with pytest.raises(ValueError, match=r"empty\.h5: .*'format' is missing"):
        fs.load(empty)
    no_groups = tmp_path / "no_groups.h5"
    shutil.copyfile(files["single"], no_groups)
    with h5py.File(no_groups, "a") as f:
        for name in list(f):
            del f[name]
    with pytest.raises(ValueError, match=r"no_groups\.h5: .*no controller group"):
        fs.load(no_groups)
    no_time = tmp_path / "no_time.h5"
    shutil.copyfile(files["single"], no_time)
    with h5py.File(no_time, "a") as f:
        del f["smpc/time"]
    with pytest.raises(ValueError, match=r"no_time\.h5: .*/smpc/time: dataset missing"):
        fs.load(no_time)
    with pytest.raises(FileNotFoundError):
        fs.load(tmp_path / "missing.h5")



def test_metric_table_from_the_file(files, tmp_path):
    """Names, units and directions come from the root attributes: equal, name by name, to the
    controller groups' attributes and the Monte Carlo datasets' own units (h5py); a copy without
    the attributes (an older file) falls back to the per-run arrays, direction unknown."""
    single = fs.load(files["single"]).metric_table
    with h5py.File(files["single"]) as f:
        held = [a for a in f["smpc"].attrs if a not in ("completed", "status_text")]
    assert list(single) == held
    assert single["iae_m_s"] == {"units": "m s", "better": "lower"}
    assert single["min_separation_m"]["better"] == "higher"
    assert single["num_models"]["better"] == "none"
    mc = fs.load(files["monte_carlo"])
    table = mc.metric_table
    with h5py.File(files["monte_carlo"]) as f:
        g = f["monte_carlo/smpc"]
        for name in g:
            assert table[name]["units"] == g[name].attrs["units"], name
    assert table["completed"]["better"] == "higher"
    assert table["first_noise_x_m"]["better"] == "none"
    old = str(tmp_path / "old.h5")
    shutil.copy(files["monte_carlo"], old)
    with h5py.File(old, "r+") as f:
        for a in ("metric_names", "metric_units", "metric_better"):
            del f.attrs[a]
    fallback = fs.load(old).metric_table
    assert set(fallback) == set(g_names(files["monte_carlo"]))
    assert fallback["iae_m_s"] == {"units": "m s", "better": None}


def g_names(path):
    with h5py.File(path) as f:
        return list(f["monte_carlo/smpc"])
