"""Builds the mintime package's C++ module with CMake for `pip install .` (pyproject.toml).

The module (_mintime) and the type stub are CMake's targets mintime_python and
mintime_python_stub, built for the interpreter running pip, in setuptools' temporary folder; with
MINTIME_CMAKE_BUILD_DIR set, in that already configured build folder instead (no reconfiguration:
the folder must have been configured for the same interpreter version, as ./setup's build/ is
for Debian's python3). The version is the CMake project's.
"""

import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def cmake_version():
    """The VERSION of CMakeLists.txt's project()."""
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        return re.search(r"project\(mintime VERSION ([0-9.]+)", f.read()).group(1)


class CMakeBuild(build_ext):
    """build_ext by CMake: configure (unless MINTIME_CMAKE_BUILD_DIR), build, copy into the package."""

    def build_extension(self, extension):
        build = os.environ.get("MINTIME_CMAKE_BUILD_DIR")
        if not build:
            build = os.path.abspath(os.path.join(self.build_temp, "cmake"))
            subprocess.run(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                            "-DMINTIME_BUILD_TESTS=OFF", "-DMINTIME_BUILD_PYTHON=ON",
                            f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", build, "-j", str(os.cpu_count() or 1), "--target", "mintime_python",
                        "mintime_python_stub"], check=True)
        built = os.path.join(build, "python", "mintime")
        target = os.path.dirname(os.path.abspath(self.get_ext_fullpath(extension.name)))
        os.makedirs(target, exist_ok=True)
        module = next(f for f in os.listdir(built) if f.startswith("_mintime") and f.endswith(".so"))
        shutil.copy2(os.path.join(built, module), os.path.join(target, os.path.basename(self.get_ext_fullpath(
            extension.name))))
        shutil.copy2(os.path.join(built, "__init__.pyi"), os.path.join(target, "__init__.pyi"))


setup(version=cmake_version(), ext_modules=[Extension("mintime._mintime", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
