# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""The packaging tests build the package from the source tree as a user does, with the system's
Python and packages only (offline). CTest sets NONLOCAL_SOURCE_DIR, NONLOCAL_PYTHON_BUILD_DIR (the
build shared by the two tests, so the extension compiles once) and NONLOCAL_PACKAGING_DIR (where
the virtual environment goes)."""

import os
import pathlib
import re

import pytest


def _directory(name):
    value = os.environ.get(name)
    assert value, name + " must be set (by CTest)"
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def source_dir():
    return _directory("NONLOCAL_SOURCE_DIR")


@pytest.fixture(scope="session")
def packaging_dir():
    path = _directory("NONLOCAL_PACKAGING_DIR")
    path.mkdir(parents=True, exist_ok=True)
    return path


@pytest.fixture(scope="session")
def project_version(source_dir):
    text = (source_dir / "CMakeLists.txt").read_text()
    return re.search(r"project\(\s*CGAL_nonlocal_smoothing\s+VERSION\s+([0-9.]+)", text).group(1)


@pytest.fixture
def clean_env():
    """The environment of a user's shell: no PYTHONPATH to the build tree's module."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["PIP_NO_INPUT"] = "1"
    return env
