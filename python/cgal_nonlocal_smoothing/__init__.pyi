# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
# Type stubs of the package: smooth() of _core on NumPy arrays, and on Open3D point clouds.

from typing import Literal, Tuple, Unpack, overload

import numpy.typing as npt
from open3d.geometry import PointCloud  # type: ignore[import]  # optional at run time

from ._core import Cancelled as Cancelled
from ._core import IterationStatistics as IterationStatistics
from ._core import StageTimes as StageTimes
from ._core import Statistics as Statistics
from ._core import _Float, _SmoothOptions
from ._core import __version__ as __version__
from .tiled import smooth_tiled as smooth_tiled

__all__ = ["Cancelled", "smooth", "smooth_tiled", "__version__"]

@overload
def smooth(
    points: npt.NDArray[_Float], *, return_statistics: Literal[False] = False, **options: Unpack[_SmoothOptions]
) -> npt.NDArray[_Float]: ...
@overload
def smooth(
    points: npt.NDArray[_Float], *, return_statistics: Literal[True], **options: Unpack[_SmoothOptions]
) -> Tuple[npt.NDArray[_Float], Statistics]: ...
@overload
def smooth(
    points: PointCloud, *, return_statistics: Literal[False] = False, **options: Unpack[_SmoothOptions]
) -> PointCloud: ...
@overload
def smooth(
    points: PointCloud, *, return_statistics: Literal[True], **options: Unpack[_SmoothOptions]
) -> Tuple[PointCloud, Statistics]: ...
