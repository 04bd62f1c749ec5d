# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""smooth() on an open3d.geometry.PointCloud. Open3D is optional: it is imported only when such a
cloud is passed, and recognised before that by its type's name."""

from . import _core


def is_open3d_cloud(value) -> bool:
    cls = type(value)
    return cls.__name__ == "PointCloud" and cls.__module__.split(".")[0] == "open3d"


def smooth_point_cloud(cloud, **kwargs):
    """A new PointCloud: the smoothed points, the input's colours, its normals re-estimated on the
    smoothed points (K nearest neighbours, the filter's K) and oriented as the input's, no
    covariances (those of the input no longer hold)."""
    if ".t." in type(cloud).__module__ + ".":
        raise TypeError("smooth: points must be an open3d.geometry.PointCloud (the legacy one), got an "
                        "open3d.t.geometry.PointCloud; pass cloud.to_legacy()")
    import numpy as np
    import open3d as o3d

    return_statistics = kwargs.pop("return_statistics", False)
    points, stats = _core.smooth(np.asarray(cloud.points), return_statistics=True, **kwargs)
    result = o3d.geometry.PointCloud(cloud)  # the colours, and every attribute Open3D copies
    result.points = o3d.utility.Vector3dVector(points)
    if cloud.has_normals():
        old = np.asarray(cloud.normals)
        result.normals = o3d.utility.Vector3dVector()
        result.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=max(3, int(stats["number_of_neighbors"]))))
        normals = np.asarray(result.normals).copy()
        normals[np.einsum("ij,ij->i", normals, old) < 0] *= -1.0
        result.normals = o3d.utility.Vector3dVector(normals)
    if hasattr(result, "covariances") and result.has_covariances():
        result.covariances = o3d.utility.Matrix3dVector()
    if return_statistics:
        return result, stats
    return result
