#!/usr/bin/env bash
# The README's pip install, exactly, in a temporary venv: Debian's python3, a venv that sees the
# system's NumPy, pip without build isolation (offline: setuptools and wheel are Debian's). Then
# `import splinepace` from another folder, and a run.
# Usage: pip_install.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work/clone" "$work/elsewhere"
# A copy of the sources, as a clone would be (pip writes its build folders into the tree).
tar -C "$src" --exclude=./build --exclude=./.git --exclude=./web/dist --exclude='*/node_modules' --exclude='*.egg-info' \
    -cf - . | tar -C "$work/clone" -xf -
cd "$work/clone"
/usr/bin/python3 -m venv --system-site-packages .venv && .venv/bin/pip install --no-build-isolation .
cd "$work/elsewhere"
"$work/clone/.venv/bin/python" - <<'PY'
import numpy as np
import splinepace as sp

assert "/.venv/" in sp.__file__, sp.__file__
out = sp.sample(np.array([[0, 0], [1, 2], [3, 1], [4, 3]]), rule="ease", ease="ease-in-out", fps=60, duration=2)
assert len(out["x"]) == 121 and out["summary"]["time"]["fps"] == 60
print("splinepace", sp.__version__, "from", sp.__file__, ":", len(out["x"]), "samples")
PY
