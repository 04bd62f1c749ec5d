# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Non-local smoothing of 3D point clouds on NumPy arrays and Open3D point clouds.

``smooth(points, ...)`` runs CGAL::nonlocal_position_smooth_point_set() on an (N, 3) float64 or
float32 array and returns the smoothed copy, or on an ``open3d.geometry.PointCloud`` and returns a
new cloud; see ``help(cgal_nonlocal_smoothing.smooth)``. ``smooth_tiled(input_path, output_path,
client=...)`` smooths a PLY file in spatial tiles, one Dask task a tile (it needs Debian's
python3-distributed). ``python3 -m cgal_nonlocal_smoothing INPUT OUTPUT [options]`` is the
nonlocal_smooth tool's command line (``--help``), with a tqdm progress bar.
"""

from . import _core
from ._core import Cancelled, __version__
from . import _open3d
from .tiled import smooth_tiled

__all__ = ["Cancelled", "smooth", "smooth_tiled", "__version__"]

_OPEN3D_DOC = """
Open3D
------
points may also be an open3d.geometry.PointCloud (Open3D is imported only
then). The result is a new PointCloud, the input unchanged: its points are
those smooth() returns for numpy.asarray(cloud.points), bitwise; the colours
are the input's; the normals, if the input has them, are re-estimated on the
smoothed points (PCA of the K nearest neighbours, K the filter's) and each
oriented as the input's normal of the same point; covariances are dropped.
With return_statistics=True: (cloud, statistics).
"""


def smooth(points, **kwargs):
    if _open3d.is_open3d_cloud(points):
        return _open3d.smooth_point_cloud(points, **kwargs)
    return _core.smooth(points, **kwargs)


smooth.__doc__ = _core.smooth.__doc__ + _OPEN3D_DOC
