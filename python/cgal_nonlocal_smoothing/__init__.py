# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Non-local smoothing of 3D point clouds on NumPy arrays.

``smooth(points, ...)`` runs CGAL::nonlocal_position_smooth_point_set() on an
(N, 3) float64 or float32 array and returns the smoothed copy; see
``help(cgal_nonlocal_smoothing.smooth)``.
"""

from ._core import Cancelled, __version__, smooth

__all__ = ["Cancelled", "smooth", "__version__"]
