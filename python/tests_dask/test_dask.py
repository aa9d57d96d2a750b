"""splinepace.dask on a real cluster: a LocalCluster of two worker processes on 127.0.0.1 gives
exactly what sample_many gives in process, skips a bad path when asked, and loses nothing when a
worker process is killed while the run is under way (the scheduler runs its tasks again)."""
import os
import signal

import numpy as np
import pandas as pd
import pytest

dd = pytest.importorskip("dask.dataframe")
distributed = pytest.importorskip("distributed")

import splinepace as sp  # noqa: E402
import splinepace.dask as spd  # noqa: E402

KEYS = ["id", "k"]


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def frame(paths, points, seed):
    """Random walks in long format: id, x, y (rows of a path together, in order)."""
    rng = np.random.default_rng(seed)
    step = rng.uniform(-1, 1, size=(paths, points, 2))
    step[:, :, 0] += 1.3
    xy = np.cumsum(step, axis=1).reshape(-1, 2)
    return pd.DataFrame({"id": np.repeat(np.arange(paths), points), "x": xy[:, 0], "y": xy[:, 1]})


def in_order(f):
    return f.sort_values(KEYS, kind="stable").reset_index(drop=True)


def test_a_cluster_gives_what_sample_many_gives_in_process(client):
    df = frame(20000, 12, seed=1)
    ddf = dd.from_pandas(df, npartitions=16)
    lazy = spd.sample_many(ddf, by="id", count=25, threads=1)
    assert list(lazy.columns) == ["id", "k", "segment", "t", "tau", "x", "y", "s", "L"]  # from meta, nothing computed
    got = in_order(lazy.compute())
    ref = in_order(sp.sample_many(df, by="id", count=25, as_frame=True))
    assert len(got) == 20000 * 25
    pd.testing.assert_frame_equal(got, ref, check_exact=True)
    # Every partition of the result holds whole paths.
    parts = lazy.map_partitions(lambda f: f.groupby("id").size()).compute()
    assert (parts == 25).all() and parts.index.is_unique


def test_a_bad_path_is_skipped_and_the_others_are_kept(client):
    df = frame(3000, 8, seed=2)
    bad = df.index[df["id"] == 1234]
    df.loc[bad[1], ["x", "y"]] = df.loc[bad[0], ["x", "y"]].to_numpy()  # its first point twice
    ddf = dd.from_pandas(df, npartitions=6)
    with pytest.raises(Exception, match="path '1234'"):
        spd.sample_many(ddf, by="id", count=10).compute()
    got = in_order(spd.sample_many(ddf, by="id", count=10, errors="skip").compute())
    ref = in_order(sp.sample_many(df, by="id", count=10, errors="skip", as_frame=True))
    assert 1234 not in set(got["id"]) and len(got) == 2999 * 10
    pd.testing.assert_frame_equal(got, ref, check_exact=True)


def test_a_killed_worker_loses_nothing_and_repeats_nothing(client):
    df = frame(24000, 30, seed=3)
    ddf = dd.from_pandas(df, npartitions=24)
    parts = spd.sample_many(ddf, by="id", count=120, threads=1).to_delayed()
    futures = client.compute(parts)
    # Once a partition is done, kill the worker process that holds it (and whatever it runs):
    # its results are lost with it, and the run is not over until they are made again.
    first = next(distributed.as_completed(futures))
    holders = list(client.who_has([first]).values())[0]
    assert holders, "a finished partition is held by a worker"
    pids = client.run(os.getpid)
    done = sum(f.done() for f in futures)
    os.kill(pids[holders[0]], signal.SIGKILL)
    assert done < len(futures), "the run was under way when the worker died"
    got = in_order(pd.concat(client.gather(futures)))
    assert pids[holders[0]] not in client.run(os.getpid).values(), "the nanny started a new worker process"
    ref = in_order(sp.sample_many(df, by="id", count=120, as_frame=True))
    assert not got.duplicated(KEYS).any()
    assert len(got) == 24000 * 120
    pd.testing.assert_frame_equal(got, ref, check_exact=True)


def test_a_frame_indexed_by_the_id_needs_no_shuffle(client):
    df = frame(5000, 10, seed=4)
    ddf = dd.from_pandas(df.set_index("id"), npartitions=7, sort=True)
    assert ddf.known_divisions
    lazy = spd.sample_many(ddf, by="id", count=12)
    assert "shuffle" not in str(lazy.dask.keys())  # the graph moves no rows between partitions
    got = in_order(lazy.compute())
    ref = in_order(sp.sample_many(df, by="id", count=12, as_frame=True))
    pd.testing.assert_frame_equal(got, ref, check_exact=True)
    # Partitions that hold whole paths some other way: one per range of ids.
    from dask import delayed
    whole = dd.from_delayed([delayed(lambda lo: df[(df["id"] >= lo) & (df["id"] < lo + 1000)])(lo)
                             for lo in range(0, 5000, 1000)], meta=df.iloc[:0])
    got = in_order(spd.sample_many(whole, by="id", count=12, whole_paths=True).compute())
    pd.testing.assert_frame_equal(got, ref, check_exact=True)
