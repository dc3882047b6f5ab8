#!/usr/bin/python3
"""Writes a synthetic result file in the `followers:` layout with h5py, independent of
formation-sim's writer, from a real single-follower result (for plot_test.sh).

    followers_fixture.py SINGLE.h5 OUT.h5 [--flow]

Layout (docs/result-format.md, `followers:` form), for every controller group of SINGLE.h5:
  /<c>                 attributes completed, status_text, min_separation_m, num_followers;
                       datasets time, separation/<a>-<b> for leader-f1, leader-wing_2, f1-wing_2
  /<c>/f1              the single-follower group copied as is, plus target/{x,y}: a retargeting
                       event at t = RETARGET_S moves f1's target from (-50, -50) to (-40, -60)
  /<c>/wing_2          the same run mirrored: relative/reference/measured y negated, the world
                       path moved 150 m north (target (-50, 50)); its own speed limits [30, 50]
Groups track creation order (h5py track_order), as formation-sim's files do. The root attribute
resolved_yaml lists the followers with their targets and the event, in block style, or with
--flow in flow style (`- {name: f1, ...}`), for the plot script's fallback YAML reader.
"""
import sys

import h5py
import numpy as np

RETARGET_S = 10.0
FOLLOWERS = ("f1", "wing_2")
SHIFT_NORTH_M = 150.0

BLOCK_FOLLOWERS = """followers:
  - name: f1
    relative: [-100, -100]
    target: [-50, -50]
  - name: wing_2
    relative: [-100, 100]
    target: [-50, 50]
    limits:
      speed: [30, 50]
events:
  - time: 10
    follower: f1
    target: [-40, -60]
"""

FLOW_FOLLOWERS = """followers:
  - {name: f1, relative: [-100, -100], target: [-50, -50]}
  - {name: wing_2, relative: [-100, 100], target: [-50, 50], limits: {speed: [30, 50]}}
events:
  - {time: 10, follower: f1, target: [-40, -60]}
"""


def resolved_yaml(single_yaml, flow):
    """The single-follower resolved YAML without its follower and formation sections, with the
    followers list (and the event) instead."""
    out, skipping = [], False
    for line in single_yaml.splitlines():
        top = line[:1] not in ("", " ", "\t", "#")
        if top:
            skipping = line.split(":")[0] in ("follower", "formation", "followers", "events")
        if not skipping:
            out.append(line)
    return "\n".join(out) + "\n" + (FLOW_FOLLOWERS if flow else BLOCK_FOLLOWERS)


def ordered(group):
    """Member names in creation order (h5py lists a root group by name)."""
    names = []
    group.id.links.iterate(lambda n: names.append(n.decode()), idx_type=h5py.h5.INDEX_CRT_ORDER)
    return names


def copy_group(src, dst):
    for key, value in src.attrs.items():
        dst.attrs[key] = value
    for name in ordered(src):
        obj = src[name]
        if isinstance(obj, h5py.Group):
            copy_group(obj, dst.create_group(name, track_order=True))
        else:
            d = dst.create_dataset(name, data=obj[...])
            for key, value in obj.attrs.items():
                d.attrs[key] = value


def put(group, path, values, units):
    """A float64 dataset with units; intermediate groups track creation order too."""
    *parents, leaf = path.split("/")
    for name in parents:
        group = group[name] if name in group else group.create_group(name, track_order=True)
    d = group.create_dataset(leaf, data=np.asarray(values, dtype=np.float64))
    d.attrs["units"] = units


def mirrored(dst):
    """wing_2: relative y mirrored, the world path moved north."""
    for path in ("relative/y", "reference/y", "relative_measured/y"):
        dst[path][...] = -dst[path][...]
    dst["follower/y"][...] = dst["follower/y"][...] + SHIFT_NORTH_M


def main(single, out, flow):
    with h5py.File(single, "r") as src, h5py.File(out, "w", track_order=True) as dst:
        for key, value in src.attrs.items():
            dst.attrs[key] = value
        dst.attrs["resolved_yaml"] = resolved_yaml(src.attrs["resolved_yaml"], flow)
        controllers = [n for n in ordered(src["/"]) if isinstance(src[n], h5py.Group)]
        for c in controllers:
            g = src[c]
            time = g["time"][...]
            formation = dst.create_group(c, track_order=True)
            formation.attrs["completed"] = np.int32(1)
            formation.attrs["status_text"] = "ok"
            put(formation, "time", time, "s")
            for f in FOLLOWERS:
                sub = formation.create_group(f, track_order=True)
                copy_group(g, sub)
                if f == "wing_2":
                    mirrored(sub)
                    sub.attrs["min_separation_m"] = g.attrs["min_separation_m"]
            f1 = formation["f1"]
            tx = np.where(time >= RETARGET_S - 1e-9, -40.0, -50.0)
            ty = np.where(time >= RETARGET_S - 1e-9, -60.0, -50.0)
            put(f1, "target/x", tx, "m")
            put(f1, "target/y", ty, "m")
            pos = {"leader": (g["leader/x"][...], g["leader/y"][...])}
            for f in FOLLOWERS:
                pos[f] = (formation[f]["follower/x"][...], formation[f]["follower/y"][...])
            names = ["leader", *FOLLOWERS]
            smallest = np.inf
            for i, a in enumerate(names):
                for b in names[i + 1:]:
                    sep = np.hypot(pos[a][0] - pos[b][0], pos[a][1] - pos[b][1])
                    put(formation, f"separation/{a}-{b}", sep, "m")
                    smallest = min(smallest, float(sep.min()))
            formation.attrs["min_separation_m"] = np.float64(smallest)
            formation.attrs["num_followers"] = np.float64(len(FOLLOWERS))
    return 0


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--flow"]
    if len(args) != 2:
        sys.exit(__doc__)
    sys.exit(main(args[0], args[1], "--flow" in sys.argv[1:]))
