"""Many paths in one call: splinepace.sample_many() gives each path what sample() gives it alone,
bitwise, from a list of arrays or a pandas DataFrame; bad paths raise naming them or are skipped;
the command's --group-by, NDJSON and .npy output agree with it."""
import json
import os
import subprocess

import numpy as np
import pandas as pd
import pytest

import splinepace as sp

CLI = os.environ.get("SPLINEPACE_CLI", "splinepace")
COLUMNS = ["k", "segment", "t", "tau", "x", "y", "s", "L"]


def walks(n, dimension=2, seed=0, longest=30):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        m = int(rng.integers(2, longest))
        step = rng.uniform(-1, 1, size=(m, dimension))
        step[:, 0] += 1.3
        out.append(np.cumsum(step, axis=0))
    return out


def same(a, b):
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a.view(np.uint8), b.view(np.uint8))


@pytest.mark.parametrize("options", [
    dict(count=33),
    dict(count=200, method="fast", tolerance=1e-8),
    dict(count=21, method="paper", extra="reflect"),
    dict(spacing=0.7, fps=25),
    dict(count=40, rule="ease", ease="ease-out", duration=1.5),
    dict(count=30, rule="speed", speed_expr="1/(1+2*kappa)"),
])
@pytest.mark.parametrize("threads", [1, 2])
def test_each_path_is_what_sample_gives_it_alone(options, threads):
    paths = walks(50, seed=1)
    out = sp.sample_many(paths, threads=threads, **options)
    assert list(out)[0] == "path" and out["path"].dtype == np.int64
    for i, p in enumerate(paths):
        alone = sp.sample(p, **options)
        rows = out["path"] == i
        for c in alone:
            if c != "summary":
                assert same(out[c][rows], alone[c]), (i, c)
    assert out["summary"]["paths"] == 50 and out["summary"]["samples"] == len(out["k"])


def test_three_dimensional_paths_and_the_speed_function():
    paths = walks(20, dimension=3, seed=2)
    out = sp.sample_many(paths, count=17, method="fast")
    for i in (0, 7, 19):
        alone = sp.sample(paths[i], count=17, method="fast")
        assert same(out["z"][out["path"] == i], alone["z"])


def test_a_dataframe_is_the_same_as_its_paths_and_keeps_the_ids():
    paths = walks(12, seed=3)
    ids = [f"stroke-{i}" for i in range(12)]
    rows = [(pid, x, y) for pid, p in zip(ids, paths) for x, y in p]
    frame = pd.DataFrame(rows, columns=["stroke", "px", "py"]).sample(frac=1.0, random_state=0)  # rows shuffled...
    frame = frame.sort_index(kind="stable")  # ...and put back: a path's rows in order, as the input must have them
    out = sp.sample_many(frame, by="stroke", coords=["px", "py"], count=9)
    ref = sp.sample_many(paths, count=9)
    assert list(out)[0] == "stroke"
    assert list(out["stroke"]) == [ids[i] for i in ref["path"]]
    for c in COLUMNS:
        assert same(out[c], ref[c])
    f = sp.sample_many(frame, by="stroke", coords="px,py", count=9, as_frame=True)
    assert isinstance(f, pd.DataFrame) and list(f.columns) == ["stroke"] + COLUMNS
    assert f.attrs["summary"]["paths"] == 12
    # Integer ids keep their type; paths come in the order their ids first appear.
    g = pd.DataFrame({"id": [5, 5, 5, 2, 2], "x": [0, 1, 2, 0, 1], "y": [0, 1, 0, 0, 1]})
    h = sp.sample_many(g, by="id", count=3, as_frame=True)
    assert h["id"].dtype == np.int64 and list(h["id"]) == [5, 5, 5, 2, 2, 2]


def test_bad_paths_raise_naming_them_or_are_skipped():
    paths = walks(10, seed=4)
    paths[6] = np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 1.0]])
    with pytest.raises(sp.Error, match=r"path '6': points\[0\] and points\[1\] coincide"):
        sp.sample_many(paths, count=5)
    out = sp.sample_many(paths, count=5, errors="skip")
    assert 6 not in set(out["path"]) and len(out["k"]) == 9 * 5
    assert out["summary"]["failures"] == 1 and out["summary"]["failed"][0]["path"] == "6"
    frame = pd.DataFrame({"id": ["a", "a", "b", "b"], "x": [0, 1, 0, 0], "y": [0, 1, 0, 0]})
    with pytest.raises(sp.Error, match="path 'b'"):
        sp.sample_many(frame, by="id", count=3)
    with pytest.raises(sp.Error, match="needs by="):
        sp.sample_many(frame, count=3)
    with pytest.raises(sp.Error, match="no column 'q'"):
        sp.sample_many(frame, by="id", coords=["x", "q"], count=3)
    with pytest.raises(sp.Error, match="errors="):
        sp.sample_many(paths, count=3, errors="ignore")
    with pytest.raises(sp.Error, match="sample_many takes the paths themselves"):
        sp.sample_many(paths, count=3, in_="x.csv")


def write_many(tmp_path, paths):
    csv = tmp_path / "many.csv"
    nd = tmp_path / "many.ndjson"
    with open(csv, "w") as f:
        f.write("id,x,y\n")
        for i, p in enumerate(paths):
            for x, y in p:
                f.write(f"{i},{x!r},{y!r}\n")
    with open(nd, "w") as f:
        for i, p in enumerate(paths):
            f.write(json.dumps({"id": i, "points": p.tolist()}) + "\n")
    return str(csv), str(nd)


def test_the_command_agrees_and_npy_reads_back_to_the_csvs_numbers(tmp_path):
    paths = walks(30, seed=5)
    csv, nd = write_many(tmp_path, paths)
    out_csv, out_npy, out_nd = (str(tmp_path / n) for n in ("o.csv", "o.npy", "n.npy"))
    for args in (["--in", csv, "--group-by", "id", "--out", out_csv], ["--in", csv, "--group-by", "id", "--out", out_npy],
                 ["--in", nd, "--out", out_nd]):
        r = subprocess.run([CLI, "sample", *args, "--count", "23", "--method", "fast"], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    table = np.genfromtxt(out_csv, delimiter=",", names=True)
    records = np.load(out_npy)
    assert records.dtype.names == ("id", *COLUMNS)
    assert records.dtype["id"] == np.int64 and records.dtype["k"] == np.int64 and records.dtype["x"] == np.float64
    for name in records.dtype.names:
        assert np.array_equal(records[name], table[name]), name  # the CSV's shortest text reads back to the same double
    assert same(np.load(out_nd), records)
    ref = sp.sample_many(paths, count=23, method="fast")
    for c in COLUMNS:
        assert same(records[c], ref[c]), c
    assert same(records["id"], ref["path"])
    # sample() on the same files is the command in-process, the ids included.
    for given in (sp.sample(csv, group_by="id", count=23, method="fast"), sp.sample(nd, count=23, method="fast")):
        assert list(given)[0] == "id" and same(given["id"], records["id"])
        for c in COLUMNS:
            assert same(given[c], records[c]), c
    # Text ids are UTF-32 strings in the .npy.
    with open(tmp_path / "t.ndjson", "w") as f:
        f.write('{"id": "α-1", "points": [[0, 0], [1, 1]]}\n{"id": "b", "points": [[0, 0], [2, 1]]}\n')
    r = subprocess.run([CLI, "sample", "--in", str(tmp_path / "t.ndjson"), "--count", "2", "--out", str(tmp_path / "t.npy")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    t = np.load(tmp_path / "t.npy")
    assert list(t["id"]) == ["α-1", "α-1", "b", "b"] and t.dtype["id"] == np.dtype("<U3")
