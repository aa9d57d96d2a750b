"""splinepace: place sample points on cubic spline curves so that their spacing follows a rule.

>>> import numpy as np, splinepace as sp
>>> spline = sp.fit(np.array([[0, 0], [1, 2], [3, 1], [4, 3]]))
>>> out = sp.sample(spline, rule="uniform", count=5)
>>> out["s"][-1] == spline.length
True

The numbers come from the C++ library (the same code as the splinepace command). Errors raise
splinepace.Error, a ValueError, with the library's message.
"""
from ._core import (Error, Spline, __version__, accel_fractions, ease, fit, implicit, increments_positions, measure,
                    options, sample, svg_path)

__all__ = ["Error", "Spline", "accel_fractions", "ease", "fit", "implicit", "increments_positions", "measure",
           "options", "sample", "svg_path", "__version__"]
