# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""`pip install --no-build-isolation --no-index .` into a fresh virtual environment made with
--system-site-packages (NumPy from the system), then the package is used from another directory."""

import shutil
import subprocess
import sys


def test_pip_install_from_the_source_tree(source_dir, packaging_dir, project_version, clean_env, tmp_path):
    venv = packaging_dir / "venv"
    shutil.rmtree(venv, ignore_errors=True)
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = str(venv / "bin" / "python")
    subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-cache-dir",
                    str(source_dir)], check=True, env=clean_env)

    # From a directory that holds no copy of the package.
    check = """
import pathlib, sys
import numpy as np
import cgal_nonlocal_smoothing as nls
package = pathlib.Path(nls.__file__).parent
assert package.is_relative_to(pathlib.Path(sys.prefix)), package
assert (package / "py.typed").is_file() and (package / "_core.pyi").is_file()
points = np.random.default_rng(1).uniform(size=(500, 3))
assert nls.smooth(points, k=10, iterations=1).shape == (500, 3)
print(nls.__version__)
"""
    run = subprocess.run([python, "-c", check], cwd=tmp_path, env=clean_env, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == project_version

    # The command line is installed with it.
    run = subprocess.run([python, "-m", "cgal_nonlocal_smoothing", "--version"], cwd=tmp_path, env=clean_env,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("cgal_nonlocal_smoothing " + project_version + " ")
