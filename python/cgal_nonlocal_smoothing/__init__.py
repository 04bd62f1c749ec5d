# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Non-local smoothing of 3D point clouds on NumPy arrays.

``smooth(points, ...)`` runs CGAL::nonlocal_position_smooth_point_set() on an
(N, 3) float64 or float32 array and returns the smoothed copy; see
``help(cgal_nonlocal_smoothing.smooth)``. ``smooth_tiled(input_path, output_path,
client=...)`` smooths a PLY file in spatial tiles, one Dask task a tile (it needs
Debian's python3-distributed).
"""

from ._core import Cancelled, __version__, smooth
from .tiled import smooth_tiled

__all__ = ["Cancelled", "smooth", "smooth_tiled", "__version__"]
