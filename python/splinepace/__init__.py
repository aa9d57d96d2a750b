"""splinepace: place sample points on cubic spline curves so that their spacing follows a rule.

>>> import numpy as np, splinepace as sp
>>> spline = sp.fit(np.array([[0, 0], [1, 2], [3, 1], [4, 3]]))
>>> out = sp.sample(spline, rule="uniform", count=5)
>>> out["s"][-1] == spline.length
True

The numbers come from the C++ library (the same code as the splinepace command). Errors raise
splinepace.Error, a ValueError, with the library's message. Many paths at once:
sample_many(); on a Dask cluster: splinepace.dask.sample_many().
"""
from ._core import (Error, Spline, __version__, accel_fractions, ease, fit, implicit, increments_positions, measure,
                    options, sample, svg_path)
from . import _core

__all__ = ["Error", "Spline", "accel_fractions", "ease", "fit", "implicit", "increments_positions", "measure",
           "options", "sample", "sample_many", "svg_path", "__version__"]


def _is_frame(obj):
    return hasattr(obj, "columns") and hasattr(obj, "iloc")


def frame_columns(columns, coords=None):
    """The coordinate columns of a DataFrame: coords (a list or "x,y"), else x, y and z if present."""
    if coords is None:
        return ["x", "y", "z"] if "z" in columns else ["x", "y"]
    names = coords.split(",") if isinstance(coords, str) else list(coords)
    if len(names) not in (2, 3):
        raise Error(f"coords names 2 or 3 columns (x,y or x,y,z), got {len(names)}")
    return names


def sample_many(paths, by=None, coords=None, as_frame=False, errors="raise", **options):
    """Sample many independent paths with one set of options, on all cores (threads=N to choose).

    paths: a sequence of (n_i, 2) or (n_i, 3) arrays, or a pandas DataFrame in long format with
    by= the id column and coords= its coordinate columns (default x, y[, z]); a path's rows keep
    their order, the paths come in the order their ids first appear. Every other keyword is an
    option of `splinepace sample` (as in sample()), the same for every path; each path gives the
    numbers sample() would give it alone, bitwise, whatever the thread count.

    Returns a dict of concatenated NumPy columns led by the path: "path" (the index into the
    sequence), or for a DataFrame the id under the by= name with its values, and "summary" (paths,
    samples, failures and the failed paths with their messages, the length range); with
    as_frame=True a pandas DataFrame (the summary in df.attrs["summary"]).

    errors="raise" stops at the first bad path (splinepace.Error naming it); "skip" leaves such
    paths out and lists them in summary["failed"].
    """
    if errors not in ("raise", "skip"):
        raise Error(f"errors={errors!r}: expected 'raise' or 'skip'")
    options["on_error"] = "skip" if errors == "skip" else "stop"
    labels = None
    if _is_frame(paths):
        import numpy as np
        import pandas as pd
        if by is None:
            raise Error("sample_many: a DataFrame needs by=, the column of the path ids")
        if by not in paths.columns:
            raise Error(f"sample_many: no column {by!r} in the DataFrame")
        names = frame_columns(paths.columns, coords)
        missing = [c for c in names if c not in paths.columns]
        if missing:
            raise Error(f"sample_many: no column {missing[0]!r} in the DataFrame (coords=)")
        codes, labels = pd.factorize(paths[by], sort=False)
        if (codes < 0).any():
            raise Error(f"sample_many: the {by} column has missing ids (row {int(np.argmax(codes < 0))})")
        order = np.argsort(codes, kind="stable")
        xyz = paths[names].to_numpy(dtype=float)[order]
        counts = np.bincount(codes, minlength=len(labels))
        arrays = np.split(xyz, np.cumsum(counts)[:-1])
        out = _core.sample_many(arrays, [str(v) for v in labels], **options)
    else:
        if by is not None or coords is not None:
            raise Error("sample_many: by= and coords= name the columns of a DataFrame; give the paths as arrays")
        out = _core.sample_many(list(paths), None, **options)
    if labels is not None:
        import numpy as np
        index = out.pop("path")
        values = np.asarray(labels)[index]
        out = {by: values, **out}
    if as_frame:
        import pandas as pd
        summary = out.pop("summary")
        frame = pd.DataFrame(out)
        frame.attrs["summary"] = summary
        return frame
    return out
