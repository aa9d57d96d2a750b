"""The Python module is the command in-process: the same options give the same numbers, bitwise,
the same summary (timings aside) and the same error messages.

Each case is a command line of `splinepace sample` (or measure, implicit); the Python call is
made from it as a user would write it: --in FILE as the first argument, every other option a
keyword argument ('_' for '-') with numbers as Python numbers and vectors as lists.
"""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import splinepace as sp

CLI = os.environ.get("SPLINEPACE_CLI", "splinepace")
EXAMPLES = os.environ.get("SPLINEPACE_EXAMPLES_DIR", "examples")
FIG8 = os.path.join(EXAMPLES, "figure8.csv")
INTEGER_COLUMNS = {"k", "segment", "lap"}


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("parity")

    def write(name, text):
        p = d / name
        p.write_text(text)
        return str(p)

    f = {"fig8": FIG8}
    f["closed"] = write("closed.csv", "".join(f"{math.cos(a) + 0.3 * math.cos(2 * a)!r},{math.sin(a)!r}\n"
                                                for a in np.linspace(0, 2 * math.pi, 13)[:-1]))
    f["helix"] = write("helix.csv", "x,y,z\n" + "".join(f"{math.cos(t)!r},{math.sin(t)!r},{0.3 * t!r}\n"
                                                         for t in np.linspace(0, 12, 25)))
    f["pts"] = write("pts.csv", "0,0\n1,2\n3,1\n4,3\n6,2.5\n7,0\n")
    f["tcb"] = write("tcb.csv", "x,y,tension,continuity,bias\n0,0,0,0,0\n1,2,0.5,0,0\n3,1,0,0.5,-0.3\n4,3,-0.2,0,0.4\n6,1,0,0,0\n")
    rng = np.random.default_rng(5)
    w = np.cumsum(rng.uniform(-1, 1, size=(2000, 2)) + [1.2, 0], axis=0)
    f["walk"] = write("walk.csv", "".join(f"{x!r},{y!r}\n" for x, y in w))
    f["inc"] = write("inc.txt", "".join(f"{abs(math.cos(math.pi * i / 21))!r}\n" for i in range(1, 43)))
    f["pos"] = write("pos.txt", "# u\n" + "".join(f"{(k / 30) ** 1.5!r}\n" for k in range(31)))
    f["feat"] = write("feat.csv", "s,size\n0,1\n0.5,3\n1,1.5\n")
    f["coincide"] = write("coincide.csv", "x,y\n0,0\n1,1\n1,1\n2,0\n")
    f["badpos"] = write("badpos.txt", "0\n0.5\n0.4\n1\n")
    f["table"] = write("table.csv", "id,lon,lat,name\na,0,0,start\nb,1,2,\"b, the second\"\nc,3,1,c\nd,4,3,end\n")
    return f


def expand(args, files):
    return [files[a[1:]] if a.startswith("@") else a for a in args]


def python_call(args):
    """(first argument, keyword arguments) of a command line, as a user would write them."""
    curve, kw, i = None, {}, 0
    while i < len(args):
        name = args[i][2:]
        if name in ("local", "spacing-fit", "verify", "frame-vectors"):  # flags
            kw[name.replace("-", "_")] = True
            i += 1
            continue
        value = args[i + 1]
        i += 2
        if name == "in":
            curve = value
            continue
        kw[name.replace("-", "_")] = typed(value)
    return curve, kw


def typed(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    if "," in text and all(_is_number(p) for p in text.split(",")):
        return [float(p) for p in text.split(",")]
    return text


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def run_cli(args):
    return subprocess.run([CLI] + args, capture_output=True, text=True)


def without_timings(summary):
    s = json.loads(json.dumps(summary))
    s.pop("timings_ms", None)
    for part in ("fast", "frame"):
        if part in s:
            s[part].pop("build_ms", None)
    return s


def bitwise_equal(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


SAMPLE_CASES = [
    ["--in", "@fig8", "--extra", "last", "--count", "41"],
    ["--in", "@fig8", "--extra", "last", "--count", "41", "--method", "paper"],
    ["--in", "@fig8", "--extra", "last", "--count", "1000", "--method", "fast", "--tolerance", "1e-7"],
    ["--in", "@fig8", "--extra", "last", "--rule", "accel", "--v0", "0.2", "--v1", "1", "--count", "30", "--duration", "2"],
    ["--in", "@fig8", "--extra", "last", "--rule", "ease", "--ease", "ease-in-out", "--fps", "60", "--duration", "2"],
    ["--in", "@fig8", "--extra", "last", "--rule", "ease", "--ease", "cubic-bezier(0.3,0.1,0.2,1)", "--count", "50",
     "--fps", "25", "--method", "fast"],
    ["--in", "@fig8", "--extra", "last", "--rule", "speed", "--speed-expr", "1/(1+10*kappa)", "--count", "61", "--fps", "24"],
    ["--in", "@fig8", "--extra", "last", "--rule", "speed", "--features", "@feat", "--speed-expr", "1/(size*(1+kappa))",
     "--count", "40"],
    ["--in", "@fig8", "--extra", "last", "--rule", "curvature", "--count", "41"],
    ["--in", "@fig8", "--extra", "last", "--rule", "curvature", "--count", "41", "--method", "paper"],
    ["--in", "@fig8", "--extra", "last", "--rule", "curvature", "--measure", "kappa", "--floor", "0.5", "--curv-measure",
     "dt", "--axis", "polyline", "--count", "41"],
    ["--in", "@fig8", "--extra", "last", "--rule", "increments", "--increments", "@inc"],
    ["--in", "@fig8", "--extra", "last", "--rule", "increments", "--increments-expr", "abs(cos(pi*i/21))", "--count", "43",
     "--method", "paper", "--fps", "10"],
    ["--in", "@fig8", "--extra", "last", "--rule", "positions", "--positions", "@pos", "--method", "paper", "--m1", "12",
     "--carry", "linear", "--correction", "index", "--grad", "parametric"],
    ["--in", "@fig8", "--extra", "last", "--method", "paper", "--length", "exact", "--count", "41", "--fps", "12"],
    ["--in", "@closed", "--end", "periodic", "--count", "100", "--laps", "3", "--fps", "30"],
    ["--in", "@closed", "--end", "periodic", "--rule", "ease", "--ease", "cubic-bezier(0.5,-0.6,0.5,1.6)", "--count", "80"],
    ["--in", "@helix", "--count", "200", "--fps", "50"],
    ["--in", "@helix", "--count", "500", "--method", "fast"],
    ["--in", "@helix", "--curve", "catmull-rom", "--alpha", "0.5", "--count", "100", "--rule", "ease", "--ease", "ease-out",
     "--fps", "30"],
    ["--in", "@pts", "--curve", "catmull-rom", "--alpha", "0", "--end", "periodic", "--count", "64"],
    ["--in", "@tcb", "--curve", "kochanek-bartels", "--count", "50"],
    ["--svg-path", "M 0 0 C 10 20, 30 20, 40 0 S 70 -20, 80 0", "--count", "41"],
    ["--svg-path", "M 0 0 C 10 20, 30 20, 40 0 S 70 -20, 80 0", "--extra", "reflect", "--count", "41", "--method", "paper"],
    ["--in", "@pts", "--end", "clamped", "--start-tangent", "-1,0", "--end-tangent", "1,-1", "--count", "17", "--param",
     "centripetal"],
    ["--in", "@pts", "--end", "not-a-knot", "--param", "uniform", "--count", "33", "--columns", "x,y,s"],
    ["--in", "@walk", "--count", "140001", "--threads", "2"],
    ["--in", "@walk", "--count", "70001", "--method", "fast", "--threads", "1", "--columns", "k,tau,s,L"],
    ["--in", "@fig8", "--extra", "last", "--spacing", "7.5", "--columns", "x,y,s"],
    ["--in", "@fig8", "--extra", "last", "--spacing", "7.5", "--spacing-fit", "--method", "fast", "--verify"],
    ["--in", "@pts", "--spacing", "0.25", "--fps", "30"],
    ["--in", "@closed", "--end", "periodic", "--spacing", "0.3", "--laps", "2", "--method", "fast"],
    ["--in", "@table", "--coords", "lon,lat", "--count", "20", "--columns", "time,x,y", "--duration", "1.5"],
    ["--in", "@helix", "--count", "300", "--frame", "rmf", "--frame-vectors", "--roll-expr", "20*s",
     "--axes", "z:forward,y:up"],
    ["--in", "@helix", "--count", "200", "--frame", "up:0,0,1", "--rule", "ease", "--ease", "ease-in-out"],
    ["--in", "@helix", "--count", "200", "--frame", "frenet", "--method", "fast"],
    ["--in", "@helix", "--count", "200", "--frame", "rmf", "--up", "1,0,0", "--threads", "2"],
    ["--in", "@closed", "--end", "periodic", "--count", "50", "--frame", "rmf"],
    ["--in", "@fig8", "--rule", "limits", "--v-max", "2", "--a-max", "0.05", "--a-normal", "0.01", "--fps", "10"],
    ["--in", "@helix", "--rule", "limits", "--v-max", "1", "--a-max", "0.5", "--axis-v-max", "0.8,0.8,0.5",
     "--v-start", "0.2", "--count", "120", "--method", "fast"],
    ["--in", "@closed", "--end", "periodic", "--rule", "limits", "--v-max", "1", "--a-max", "0.5", "--laps", "2",
     "--fps", "20"],
    ["--in", "@fig8", "--rule", "limits", "--v-max", "2", "--a-max", "0.05", "--a-normal", "0.01", "--j-max", "0.02",
     "--fps", "10"],
    ["--in", "@helix", "--rule", "limits", "--v-max", "1", "--axis-a-max", "0.5,0.5,0.4", "--j-max", "2",
     "--v-start", "0.2", "--count", "120", "--threads", "2"],
]

ERROR_CASES = [
    ["--in", "@fig8", "--count", "1"],
    ["--in", "@fig8", "--count", "5", "--rule", "ease"],
    ["--in", "@fig8", "--count", "5", "--method", "fast", "--tolerance", "1e-16"],
    ["--in", "@coincide", "--count", "5"],
    ["--in", "@fig8", "--count", "5", "--rule", "accel", "--v0", "-1"],
    ["--in", "@fig8", "--rule", "positions", "--positions", "@badpos"],
    ["--in", "@fig8", "--count", "5", "--columns", "x,z"],
    ["--in", "@fig8", "--extra", "last", "--count", "5", "--rule", "speed", "--speed-expr", "x"],
    ["--in", "@helix", "--count", "5", "--method", "paper"],
    ["--in", "@pts", "--count", "5", "--laps", "2"],
    ["--in", "@fig8", "--count", "5", "--v0", "1"],
    ["--in", "@fig8", "--count", "5", "--rule", "speed", "--speed-expr", "1/(1+kap"],
    ["--in", "@fig8"],
    ["--in", "@fig8", "--spacing", "0"],
    ["--in", "@fig8", "--spacing", "5", "--count", "5"],
    ["--in", "@fig8", "--spacing", "5", "--rule", "ease", "--ease", "ease"],
    ["--in", "@table", "--count", "5"],
    ["--in", "@fig8", "--extra", "last", "--rule", "speed", "--speed-expr", "abs(s-0.5)", "--count", "11", "--fps", "10"],
    ["--in", "@fig8", "--count", "5", "--carry", "linear"],
    ["--in", "@helix", "--count", "5", "--frame", "up:0,0,0"],
    ["--in", "@helix", "--count", "5", "--frame", "rmf", "--axes", "x:forward,x:up"],
    ["--in", "@helix", "--count", "5", "--frame-vectors"],
    ["--in", "@fig8", "--count", "5", "--frame", "rmf", "--frame-vectors"],
    ["--in", "@fig8", "--rule", "limits", "--v-max", "0", "--a-max", "1", "--fps", "10"],
    ["--in", "@fig8", "--rule", "limits", "--v-max", "1", "--fps", "10"],
    ["--in", "@fig8", "--rule", "limits", "--v-max", "1", "--a-max", "1", "--duration", "3", "--fps", "10"],
    ["--in", "@fig8", "--rule", "limits", "--v-max", "1", "--a-max", "1", "--v-start", "2", "--fps", "10"],
    ["--in", "@fig8", "--count", "5", "--v-max", "1"],
    ["--in", "@fig8", "--rule", "limits", "--v-max", "1", "--a-max", "1", "--j-max", "0", "--fps", "10"],
    ["--in", "@fig8", "--count", "5", "--j-max", "1"],
]


@pytest.mark.parametrize("case", SAMPLE_CASES, ids=lambda c: " ".join(c)[:70])
def test_sample_is_the_command_in_process(case, files, tmp_path):
    args = expand(case, files)
    csv_path, json_path = str(tmp_path / "out.csv"), str(tmp_path / "out.json")
    for out in (csv_path, json_path):
        r = run_cli(["sample"] + args + ["--out", out])
        assert r.returncode == 0, r.stderr
    curve, kw = python_call(args)
    got = sp.sample(curve, **kw)
    with open(csv_path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f]
    assert list(got.keys()) == header + ["summary"]
    for i, name in enumerate(header):
        text = [r[i] for r in rows]
        if name in INTEGER_COLUMNS:
            assert got[name].dtype == np.int64
            assert np.array_equal(got[name], np.array([int(t) for t in text])), name
        else:
            assert bitwise_equal(got[name], np.array([float(t) for t in text])), name
    with open(json_path) as f:
        doc = json.load(f)
    assert without_timings(got["summary"]) == without_timings(doc["summary"])
    assert len(doc["samples"]) == len(rows)
    for name in header:
        assert bitwise_equal([s[name] for s in doc["samples"]], got[name]), name


@pytest.mark.parametrize("case", ERROR_CASES, ids=lambda c: " ".join(c)[:70])
def test_errors_are_the_commands(case, files):
    args = expand(case, files)
    r = run_cli(["sample"] + args)
    assert r.returncode in (1, 2)
    message = r.stderr.strip()
    assert message.startswith("splinepace: error: ") and "\n" not in message
    curve, kw = python_call(args)
    with pytest.raises(sp.Error) as e:
        sp.sample(curve, **kw)
    assert "splinepace: error: " + str(e.value) == message


@pytest.mark.parametrize("command,case", [
    ("measure", ["--in", "@fig8", "--extra", "last"]),
    ("measure", ["--in", "@fig8", "--extra", "last", "--m1", "20"]),
    ("measure", ["--in", "@pts", "--curve", "catmull-rom", "--extra", "reflect"]),
    ("measure", ["--in", "@helix", "--end", "not-a-knot"]),
    ("measure", ["--svg-path", "M 0 0 L 1000.1 0 L 1000.1 0.0001"]),
    ("implicit", ["--in", "@fig8", "--extra", "last"]),
    ("implicit", ["--in", "@pts", "--local"]),
    ("implicit", ["--in", "@tcb", "--curve", "kochanek-bartels", "--local"]),
])
def test_measure_and_implicit_are_the_commands(command, case, files):
    args = expand(case, files)
    r = run_cli([command] + args)
    assert r.returncode == 0, r.stderr
    curve, kw = python_call(args)
    assert getattr(sp, command)(curve, **kw) == json.loads(r.stdout)


def test_measure_and_implicit_errors_are_the_commands(files):
    for command, case in [("implicit", ["--in", "@helix"]), ("measure", ["--in", "@coincide"]),
                          ("measure", ["--in", "@fig8", "--m1", "0"])]:
        args = expand(case, files)
        r = run_cli([command] + args)
        assert r.returncode in (1, 2)
        curve, kw = python_call(args)
        with pytest.raises(sp.Error) as e:
            getattr(sp, command)(curve, **kw)
        assert "splinepace: error: " + str(e.value) == r.stderr.strip()


def test_every_option_of_the_command_is_a_keyword_and_in_the_stub():
    """The options Python takes are the command's: its --help lists them, and the stub has each."""
    help_text = run_cli(["sample", "--help"]).stdout
    stub = open(os.path.join(os.path.dirname(sp.__file__), "__init__.pyi")).read()
    for name, value, group, text in sp.options()["sample"]:
        assert "--" + name in help_text
        keyword = "in_" if name == "in" else name.replace("-", "_")  # "in" is a Python keyword
        assert keyword + ":" in stub, name
        assert name.replace("-", "_") in sp.sample.__doc__, name
