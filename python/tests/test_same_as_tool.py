# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""smooth() gives bitwise the output of the nonlocal_smooth tool (NONLOCAL_SMOOTH_TOOL, set by
CTest) on the same input: XYZ files with 17 significant digits, which round-trip doubles."""

import os
import subprocess

import numpy as np
import pytest

from cgal_nonlocal_smoothing import smooth
from conftest import noisy_cube


@pytest.fixture(scope="module")
def tool():
    path = os.environ.get("NONLOCAL_SMOOTH_TOOL")
    assert path and os.access(path, os.X_OK), "NONLOCAL_SMOOTH_TOOL must name the built nonlocal_smooth tool"
    return path


def run_tool(tool, points, tmp_path, options):
    source, target = tmp_path / "in.xyz", tmp_path / "out.xyz"
    np.savetxt(source, points, fmt="%.17g")
    assert np.array_equal(np.loadtxt(source), points)
    subprocess.run([tool, str(source), str(target), "--quiet", "--force", *options], check=True)
    return np.loadtxt(target)


CASES = [
    ({}, []),
    (dict(k=12, iterations=1, peer_window=40), ["-k", "12", "-n", "1", "--peer-window", "40"]),
    (dict(k=12, wide_fit_size=30), ["-k", "12", "--wide-fit-size", "30"]),
    (dict(k=12, wide_fit_size=0), ["-k", "12", "--wide-fit-size", "0"]),
    (dict(k=12, move_fraction=0.5), ["-k", "12", "--move-fraction", "0.5"]),
    (dict(k=12, radius=0.08, threads=1), ["-k", "12", "--radius", "0.08", "--sequential"]),
    (dict(variant="paper", k=12, theta=0.02, scheme=2, iterations=2, max_similar=60,
          descriptor_frame="input_axes", threads=2),
     ["--variant", "paper", "-k", "12", "--theta", "0.02", "--scheme", "2", "-n", "2", "--max-similar", "60",
      "--descriptor-frame", "input-axes", "--threads", "2"]),
    (dict(variant="paper"), ["--variant", "paper"]),
]


@pytest.mark.parametrize("kwargs, options", CASES, ids=[" ".join(o) or "defaults" for _, o in CASES])
def test_float64_equals_the_tool(tool, tmp_path, kwargs, options):
    points = noisy_cube(700, seed=3) * 3.7 + np.array([10.0, -2.0, 0.5])
    expected = run_tool(tool, points, tmp_path, options)
    assert np.array_equal(smooth(points, **kwargs), expected)


def test_float32_equals_the_tool_rounded(tool, tmp_path):
    points = noisy_cube(700, seed=4).astype(np.float32)
    expected = run_tool(tool, points.astype(np.float64), tmp_path, ["-k", "15"]).astype(np.float32)
    assert np.array_equal(smooth(points, k=15), expected)
