"""Tests of the Python module against properties the C++ tests also check."""
import math
import os

import numpy as np
import pytest

import splinepace as sp


def figure8():
    path = os.path.join(os.environ.get("SPLINEPACE_EXAMPLES_DIR", "examples"), "figure8.csv")
    with open(path) as f:
        rows = [line.split(",") for line in f if line.strip() and not line.startswith("#") and line[0] not in "xy"]
    return np.array(rows, dtype=float)


def test_figure_eight_constant_speed():
    spline = sp.fit(figure8(), extra="last")
    assert spline.dimension == 2 and spline.segments == 18
    assert spline.length == pytest.approx(609.4715014447673, rel=1e-12)
    out = sp.sample(spline, rule="uniform", count=41)
    assert out["x"].shape == (41,) and out["k"][-1] == 41
    assert out["x"][-1] == 0.0 and out["y"][-1] == 0.0  # exactly P19
    np.testing.assert_allclose(np.diff(out["s"]), spline.length / 40, rtol=1e-12)
    assert math.hypot(out["x"][20], out["y"][20]) == pytest.approx(4.487e-4, rel=1e-3)
    assert out["summary"]["length"] == spline.length


def test_points_are_fitted_with_the_given_options():
    out = sp.sample(figure8(), extra="last", count=5)
    assert out["summary"]["length"] == pytest.approx(609.4715014447673, rel=1e-12)


def test_paper_method_reproduces_the_notes():
    out = sp.sample(figure8(), extra="last", count=41, method="paper")
    s = out["summary"]["paper"]
    assert s["max_rel_spacing_error"] == pytest.approx(0.785, rel=0.01)
    assert s["rms_rel_spacing_error"] == pytest.approx(0.175, rel=0.01)
    assert math.hypot(out["x"][20], out["y"][20]) == pytest.approx(0.527, rel=0.01)


def test_spline_evaluation_and_arc_length_inverse():
    spline = sp.fit(figure8(), extra="last")
    tau = np.linspace(0, spline.tau_end, 7)
    pts = spline.evaluate(tau)
    assert pts.shape == (7, 2)
    np.testing.assert_allclose(spline.tau(spline.s(tau)), tau, atol=1e-9)
    d = spline.derivative(tau, order=1)
    assert np.all(np.linalg.norm(d, axis=1) > 0)


def test_rules():
    spline = sp.fit(figure8(), extra="last")
    L = spline.length
    a = sp.sample(spline, rule="accel", count=21)
    np.testing.assert_allclose(a["s"] / L, (np.arange(21) / 20) ** 2, atol=1e-10)
    e = sp.sample(spline, rule="ease", ease="ease-in-out", count=11)
    np.testing.assert_allclose(e["s"] / L, sp.ease("ease-in-out", np.arange(11) / 10), atol=1e-10)
    c = sp.sample(spline, rule="curvature", count=41)
    assert math.hypot(c["x"][20], c["y"][20]) == pytest.approx(7.3, abs=0.075)
    d = [abs(math.cos(math.pi * i / 21)) for i in range(1, 43)]
    i1 = sp.sample(spline, rule="increments", increments=d)
    i2 = sp.sample(spline, rule="increments", increments_expr="abs(cos(pi*i/21))", count=43)
    np.testing.assert_allclose(i1["s"], i2["s"], atol=1e-9)
    p = sp.sample(spline, rule="positions", positions=sp.increments_positions(d))
    np.testing.assert_allclose(p["s"], i1["s"], atol=1e-9)


def test_a_python_speed_function_works_like_the_expression():
    spline = sp.fit(figure8(), extra="last")
    by_text = sp.sample(spline, rule="speed", speed="1/(1+10*kappa)", count=21)
    by_function = sp.sample(spline, rule="speed", speed=lambda p: 1 / (1 + 10 * p.kappa), count=21)
    np.testing.assert_allclose(by_text["s"], by_function["s"], rtol=1e-12)


def test_three_dimensions():
    pts = np.array([[0, 0, 0], [1, 1, 0], [2, 0, 1], [3, 1, 1]], dtype=float)
    out = sp.sample(pts, count=5)
    assert "z" in out and out["summary"]["dimension"] == 3
    with pytest.raises(sp.Error, match="planar"):
        sp.sample(pts, count=5, method="paper")


def test_errors_are_value_errors_with_the_library_message():
    with pytest.raises(sp.Error, match="coincide"):
        sp.fit(np.array([[0, 0], [1, 1], [1, 1]]))
    with pytest.raises(ValueError):
        sp.sample(figure8(), count=1)
    with pytest.raises(sp.Error, match="unknown option"):
        sp.sample(figure8(), count=5, bogus=1)
    with pytest.raises(sp.Error, match="the speed is 0"):
        sp.sample(figure8(), rule="speed", speed=lambda p: p.x, count=5)
    with pytest.raises(sp.Error, match="shape"):
        sp.fit(np.zeros((3, 4)))


def test_other_curves_and_svg_paths():
    pts = np.array([[0, 0], [1, 2], [3, 1], [4, 3]], dtype=float)
    cr = sp.fit(pts, curve="catmull-rom", alpha=0.5)
    kb = sp.fit(pts, curve="kochanek-bartels", alpha=0.5, tcb=[(0, 0, 0)] * 4)
    assert cr.length == pytest.approx(kb.length, rel=1e-14)
    np.testing.assert_allclose(cr.evaluate(np.array(cr.knots)), pts, atol=1e-12)
    heart = sp.svg_path("M 10 40 C 10 60, 40 60, 40 40 C 40 60, 70 60, 70 40 Q 70 20 40 0 Q 10 20 10 40 Z")
    assert heart.closed and heart.segments == 4
    out = sp.sample(heart, count=11)
    np.testing.assert_allclose(np.diff(out["s"]), heart.length / 10, rtol=1e-12)
    with pytest.raises(sp.Error, match="arcs"):
        sp.svg_path("M 0 0 A 1 1 0 0 1 2 0")


def test_paper_method_on_other_curves_with_a_run_out():
    wave = sp.svg_path("M 0 0 C 10 20, 30 20, 40 0 S 70 -20, 80 0 L 100 -10", extra="reflect")
    plain = sp.svg_path("M 0 0 C 10 20, 30 20, 40 0 S 70 -20, 80 0 L 100 -10")
    assert wave.length == pytest.approx(plain.length, rel=1e-15)  # the run-out is not part of the path
    out = sp.sample(wave, count=41, method="paper")
    assert (out["x"][-1], out["y"][-1]) == (100.0, -10.0)
    # First-order method: well under half an ideal step here (21 steps before the bracket fix).
    assert out["summary"]["paper"]["max_rel_spacing_error"] < 0.5
    pts = np.array([[0, 0], [10, 20], [30, 25], [45, 5], [60, -10], [80, 0]], dtype=float)
    cr = sp.fit(pts, curve="catmull-rom", extra="reflect")
    assert cr.segments == 5
    assert sp.sample(cr, count=41, method="paper")["summary"]["paper"]["max_rel_spacing_error"] < 0.5
    with pytest.raises(sp.Error, match="use --extra reflect"):
        sp.svg_path("M 0 0 C 1 1 2 1 3 0", extra="last")
