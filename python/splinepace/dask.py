"""Many paths on a Dask cluster: splinepace.sample_many() on each partition of a dask DataFrame.

>>> from distributed import Client, LocalCluster
>>> import splinepace.dask
>>> client = Client(LocalCluster(n_workers=2))          # or Client("tcp://scheduler:8786")
>>> samples = splinepace.dask.sample_many(ddf, by="id", count=100)
>>> samples.compute()

Dask does the distribution (scheduling, moving data, retrying the tasks of a worker that died);
splinepace only samples the paths of a partition, on that worker's cores. Each worker needs
splinepace importable (the pip install of the README, or the same PYTHONPATH).
"""
import functools

import numpy as np
import pandas as pd

from . import _core, frame_columns, sample_many as _sample_many

__all__ = ["sample_many"]


def _meta(id_dtype, by, names, options):
    """The empty frame of the result's columns and types, from the options alone (nothing is computed)."""
    columns = _core.sample_columns(len(names), True, **options)
    meta = {by: pd.Series(dtype=id_dtype)}
    for name, whole in columns[1:]:  # the first is the path, here the id column
        meta[name] = pd.Series(dtype=np.int64 if whole else np.float64)
    return pd.DataFrame(meta)


def _partition(frame, by, names, dtypes, options, indexed):
    if indexed:
        frame = frame.reset_index()
    if len(frame) == 0:
        return pd.DataFrame({name: pd.Series(dtype=t) for name, t in dtypes.items()})
    return _sample_many(frame, by=by, coords=names, as_frame=True, **options)


def sample_many(ddf, by="id", coords=None, errors="raise", whole_paths=False, **options):
    """A dask DataFrame of the samples of every path of `ddf` (long format: the id column `by` and
    the coordinate columns `coords`, default x, y[, z]), with the options of sample(), lazily.

    Each partition is sampled by splinepace.sample_many() on its worker, so each partition must
    hold whole paths: when `ddf` is indexed by the id with known divisions (ddf.set_index(by), or
    dd.from_pandas of a frame indexed by it) Dask keeps a path's rows in one partition already;
    whole_paths=True says the partitions hold whole paths some other way (one file per group of
    paths); otherwise the rows are shuffled by id first (Dask's shuffle, which moves the data
    between workers). A path's rows keep their order. The result's partitions hold whole paths;
    its columns are the id and the sample columns. errors="skip" leaves bad paths out (the
    summary is not kept: compare the ids); errors="raise" fails the computation with the path's
    message.
    """
    indexed = ddf.index.name == by and ddf.known_divisions
    names = frame_columns(ddf.columns, coords)
    if by in names:
        raise _core.Error(f"sample_many: {by!r} is the id column and a coordinate column")
    frame = ddf[names] if indexed else ddf[[by] + names]
    options = dict(options, errors=errors)
    meta = _meta(ddf.index.dtype if indexed else ddf[by].dtype, by, names,
                 {k: v for k, v in options.items() if k != "errors"})
    if not indexed and not whole_paths:
        frame = frame.shuffle(on=by)
    # The task's arguments as a partial: a DataFrame among them would be taken for one to align.
    task = functools.partial(_partition, by=by, names=names, dtypes=dict(meta.dtypes), options=options,
                             indexed=indexed)
    return frame.map_partitions(task, meta=meta)
