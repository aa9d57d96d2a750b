"""Builds the extension splinepace._core with the project's CMake (see pyproject.toml).

The version is the CMake project's. The build directory is a temporary folder of setuptools'
(or SPLINEPACE_BUILD_TEMP); the build uses the portable flags (no -march=native), as any
distributed package must.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(splinepace VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(os.environ.get("SPLINEPACE_BUILD_TEMP") or self.build_temp).resolve() / "cmake"
        build.mkdir(parents=True, exist_ok=True)
        generator = ["-G", "Ninja"] if shutil.which("ninja") else []
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), *generator, "-DCMAKE_BUILD_TYPE=Release",
                        "-DSPLINEPACE_BUILD_TESTS=OFF", "-DSPLINEPACE_BUILD_BENCH=OFF", "-DSPLINEPACE_BUILD_CLI=OFF",
                        "-DSPLINEPACE_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "splinepace_python", "-j", str(os.cpu_count() or 1)],
                       check=True)
        built = list((build / "python" / "splinepace").glob("_core*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one built module in {build / 'python' / 'splinepace'}, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    version=project_version(),
    packages=["splinepace"],  # with splinepace.dask (needs python3-dask, python3-distributed)
    package_dir={"splinepace": "python/splinepace"},
    package_data={"splinepace": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("splinepace._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
