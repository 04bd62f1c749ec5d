# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""smooth() on an open3d.geometry.PointCloud (Debian's python3-open3d): a new cloud whose points
are bitwise those of the array call, with the input's colours and re-estimated normals."""

import subprocess
import sys

import numpy as np
import pytest

from cgal_nonlocal_smoothing import smooth
from conftest import FAST, noisy_cube


def test_open3d_is_imported_only_for_its_clouds():
    check = ("import sys, numpy, cgal_nonlocal_smoothing as m; m.smooth(numpy.random.rand(100, 3), k=10, iterations=1); "
             "assert 'open3d' not in sys.modules")
    subprocess.run([sys.executable, "-c", check], check=True)


try:
    import open3d as o3d
except ImportError as e:  # pragma: no cover - depends on the machine
    pytest.skip("open3d cannot be imported (%s); Debian: python3-open3d" % e, allow_module_level=True)


def cube_cloud(n=600, normals=True, colours=True):
    points = noisy_cube(n, seed=11)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    if colours:
        cloud.colors = o3d.utility.Vector3dVector(np.random.default_rng(2).uniform(size=(n, 3)))
    if normals:
        # The faces' outward normals, as a scanner or a previous estimate would give them.
        axis = np.argmax(np.abs(points), axis=1)
        n_true = np.zeros_like(points)
        n_true[np.arange(n), axis] = np.sign(points[np.arange(n), axis])
        cloud.normals = o3d.utility.Vector3dVector(n_true)
    return cloud


def test_points_are_the_array_calls_bitwise():
    cloud = cube_cloud()
    before = np.asarray(cloud.points).copy()
    result = smooth(cloud, **FAST)
    assert isinstance(result, o3d.geometry.PointCloud) and result is not cloud
    assert np.array_equal(np.asarray(result.points), smooth(before, **FAST))
    assert np.array_equal(np.asarray(cloud.points), before), "the input cloud must not change"


def test_colours_kept_normals_reestimated_and_oriented_as_the_input():
    cloud = cube_cloud()
    result, stats = smooth(cloud, return_statistics=True, **FAST)
    assert stats["number_of_points"] == len(cloud.points)
    assert np.array_equal(np.asarray(result.colors), np.asarray(cloud.colors))
    assert result.has_normals()
    new, old = np.asarray(result.normals), np.asarray(cloud.normals)
    assert np.allclose(np.linalg.norm(new, axis=1), 1.0)
    assert np.all(np.einsum("ij,ij->i", new, old) >= 0)
    # Re-estimated, not copied: away from the edges they are close to, but not exactly, the faces'.
    agreement = np.einsum("ij,ij->i", new, old)
    assert np.median(agreement) > 0.99 and not np.array_equal(new, old)


def test_a_cloud_without_normals_gets_none():
    result = smooth(cube_cloud(normals=False, colours=False), **FAST)
    assert not result.has_normals() and not result.has_colors()
    assert len(result.points) == 600


def test_errors_are_the_array_calls():
    with pytest.raises(ValueError, match="number_of_neighbors = 10 distinct points"):
        smooth(cube_cloud(n=8), **FAST)
    with pytest.raises(TypeError, match="to_legacy"):
        smooth(o3d.t.geometry.PointCloud.from_legacy(cube_cloud()), **FAST)
