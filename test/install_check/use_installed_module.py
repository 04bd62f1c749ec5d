# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Imports the installed Python module (PYTHONPATH = the install's site-packages) and smooths a
noisy sphere; fails if the module is not the installed one, if its stubs are missing, or if the
result is not closer to the sphere than the input. Usage: use_installed_module.py PREFIX"""

import pathlib
import sys

import numpy as np

import cgal_nonlocal_smoothing as nls

prefix = pathlib.Path(sys.argv[1]).resolve()
package = pathlib.Path(nls.__file__).resolve().parent
assert prefix in package.parents, f"imported {package}, not from {prefix}"
for name in ("_core.pyi", "py.typed"):
    assert (package / name).is_file(), f"{name} is not installed next to the module"

rng = np.random.default_rng(7)
points = rng.normal(size=(3000, 3))
points /= np.linalg.norm(points, axis=1)[:, None]
noisy = points + 0.01 * rng.normal(size=points.shape)
smoothed, stats = nls.smooth(noisy, return_statistics=True)


def sphere_error(p):
    return np.abs(np.linalg.norm(p, axis=1) - 1).mean()


print(f"installed module {package}: sphere error {sphere_error(noisy):.5f} -> {sphere_error(smoothed):.5f}, "
      f"K = {stats['number_of_neighbors']}")
# Noise of 0.15 point spacings: the default patch size is the smallest (K = 12), which removes
# about half of the error.
assert sphere_error(smoothed) < 0.6 * sphere_error(noisy)
