# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""The build of the Python package (metadata in pyproject.toml): build_ext configures the project's
CMake with the Python module only, builds its target and puts the extension into the package.

Environment:
  NONLOCAL_PYTHON_BUILD_DIR  where the build goes (CMake's in cmake/, setuptools' in setuptools/),
                             kept between builds so that a second one (a wheel after `pip install`)
                             only packages; default build-python/ in the source tree
  CMAKE_BUILD_PARALLEL_LEVEL the compile jobs (CMake's own variable)
  NONLOCAL_CMAKE_ARGS        more CMake arguments, separated by blanks
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
# Not build/, the usual CMake build directory of the project.
BUILD = pathlib.Path(os.environ.get("NONLOCAL_PYTHON_BUILD_DIR") or ROOT / "build-python").resolve()


def project_version():
    """The version of project() in CMakeLists.txt, which the C++ package config and _core carry."""
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(\s*CGAL_nonlocal_smoothing\s+VERSION\s+([0-9][0-9.]*)", text)
    if not match:
        sys.exit("setup.py: no project(CGAL_nonlocal_smoothing VERSION x.y.z) in CMakeLists.txt")
    return match.group(1)


class CMake_extension(Extension):
    """The extension that CMake target `target` builds (no sources for setuptools to compile)."""

    def __init__(self, name, target):
        super().__init__(name, sources=[])
        self.target = target


class CMake_build_ext(build_ext):
    def build_extension(self, ext):
        if not isinstance(ext, CMake_extension):
            return super().build_extension(ext)
        build_dir = BUILD / "cmake"
        # The Release flags of the project's own build; only the module, none of the other targets.
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DNONLOCAL_BUILD_PYTHON=ON",
            "-DNONLOCAL_BUILD_TESTS=OFF",
            "-DNONLOCAL_BUILD_EXAMPLES=OFF",
            "-DNONLOCAL_BUILD_BENCHMARKS=OFF",
            "-DNONLOCAL_BUILD_TOOLS=OFF",
            "-DNONLOCAL_BUILD_DEMO_PLUGIN=OFF",
            # One program: nothing to share, and the module's translation units instantiate each
            # pipeline once anyway (cmake/NonlocalCompiledPipelines.cmake).
            "-DNONLOCAL_COMPILE_PIPELINES_ONCE=OFF",
            "-DPython_EXECUTABLE=" + sys.executable,
        ] + os.environ.get("NONLOCAL_CMAKE_ARGS", "").split()
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", ext.target], check=True)
        built = sorted((build_dir / "python" / "cgal_nonlocal_smoothing").glob("_core*.so"))
        if len(built) != 1:
            sys.exit("setup.py: expected one _core*.so in %s, found %s" % (build_dir, built))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


BUILD.mkdir(parents=True, exist_ok=True)
setup(
    version=project_version(),
    ext_modules=[CMake_extension("cgal_nonlocal_smoothing._core", "nonlocal_smoothing_python")],
    cmdclass={"build_ext": CMake_build_ext},
    # The egg-info too, so that a build writes nothing into the sources but BUILD.
    options={"build": {"build_base": str(BUILD / "setuptools")}, "egg_info": {"egg_base": str(BUILD)}},
)
