"""Low-level HDF5 reading for formation_sim (docs/result-format.md): creation-order listing,
attribute values as plain Python, and checked dataset reads."""
import h5py
import numpy as np


class NotAResultError(ValueError):
    """The file is not a (readable) formation-sim result; the message names the file and what
    is missing or wrong."""


def ordered_members(group):
    """Member names in creation order (formation-sim's groups track it; h5py itself lists a
    root group by name), else by name."""
    names = []
    try:
        group.id.links.iterate(lambda n: names.append(n.decode("utf-8", "replace")),
                               idx_type=h5py.h5.INDEX_CRT_ORDER)
    except (RuntimeError, ValueError, KeyError):
        names = list(group)
    return names


def plain(value):
    """An attribute value as plain Python: str for strings, int or float for numeric scalars,
    a list of str for a string array, a numpy array for other arrays."""
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "OSU":
            return [plain(v) for v in value.tolist()]
        return value
    if isinstance(value, np.generic):
        return value.item()
    return value


def attributes(obj):
    """All attributes of an HDF5 object as a dict of plain values, in creation order when
    tracked."""
    names = []
    try:
        h5py.h5a.iterate(obj.id, lambda n: names.append(n.decode("utf-8", "replace")),
                         index_type=h5py.h5.INDEX_CRT_ORDER)
    except (RuntimeError, ValueError, KeyError, TypeError):
        names = list(obj.attrs)
    return {name: plain(obj.attrs[name]) for name in names}


def text_attribute(obj, name, default=""):
    value = obj.attrs.get(name)
    return default if value is None else str(plain(value))


def read_dataset(path, ds, where):
    """The values of dataset ds (numbers, 1 or 2 dimensions) as a numpy array of its own dtype;
    check_dataset first."""
    check_dataset(path, ds, where)
    return ds[...]


def check_dataset(path, ds, where):
    """NotAResultError naming path and where unless ds is a dataset of numbers of 1 or 2
    dimensions whose size the file can hold (a tiny file declaring 10^12 elements is refused
    before anything is allocated)."""
    if not isinstance(ds, h5py.Dataset):
        raise NotAResultError(f"{path}: {where}: expected a dataset, found "
                              f"{'nothing' if ds is None else type(ds).__name__.lower()}")
    if ds.dtype.kind not in "iuf":
        raise NotAResultError(f"{path}: {where}: expected numbers, found dtype {ds.dtype}")
    if ds.shape is None or ds.shape == () or len(ds.shape) > 2:
        raise NotAResultError(f"{path}: {where}: expected an array of 1 or 2 dimensions, "
                              f"found shape {ds.shape}")
    count = int(np.prod(ds.shape, dtype=object))
    stored = ds.id.get_storage_size()
    if count > 2**28 or count * ds.dtype.itemsize > 1024 * stored + 2**20:
        raise NotAResultError(f"{path}: {where}: declares {count} elements but the file "
                              f"stores {stored} bytes of them")


def datasets_under(group, prefix="", _seen=None):
    """(relative path, dataset) of every dataset below group in creation order, not entering
    child groups that are runs of their own (those with a `completed` attribute), and each
    group once (a hard-link cycle is not followed)."""
    seen = {h5py.h5o.get_info(group.id).addr} if _seen is None else _seen
    out = []
    for name in ordered_members(group):
        obj = group.get(name)
        rel = prefix + name
        if isinstance(obj, h5py.Dataset):
            out.append((rel, obj))
        elif isinstance(obj, h5py.Group) and "completed" not in obj.attrs:
            addr = h5py.h5o.get_info(obj.id).addr
            if addr not in seen:
                seen.add(addr)
                out += datasets_under(obj, rel + "/", seen)
    return out
