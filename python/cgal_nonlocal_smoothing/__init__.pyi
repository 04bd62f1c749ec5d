# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
# Type stubs of the package: smooth() of _core on NumPy arrays, and on Open3D point clouds.

from typing import Literal, Optional, Tuple, overload

import numpy.typing as npt
from open3d.geometry import PointCloud  # type: ignore[import]  # optional at run time

from ._core import Cancelled as Cancelled
from ._core import IterationStatistics as IterationStatistics
from ._core import StageTimes as StageTimes
from ._core import Statistics as Statistics
from ._core import _Float, _Progress
from ._core import __version__ as __version__
from .tiled import smooth_tiled as smooth_tiled

__all__ = ["Cancelled", "smooth", "smooth_tiled", "__version__"]

@overload
def smooth(
    points: npt.NDArray[_Float],
    *,
    variant: Literal["default", "improved", "paper"] = "default",
    k: Optional[int] = None,
    iterations: Optional[int] = None,
    radius: Optional[float] = None,
    peer_window: Optional[int] = None,
    sheet_fits: Optional[Literal["auto", "always", "never"]] = None,
    wide_fit_size: Optional[int] = None,
    move_fraction: Optional[float] = None,
    theta: Optional[float] = None,
    scheme: Optional[Literal[1, 2]] = None,
    max_similar: Optional[int] = None,
    descriptor_frame: Optional[Literal["principal_axes", "input_axes"]] = None,
    threads: Optional[int] = None,
    progress: Optional[_Progress] = None,
    return_statistics: Literal[False] = False,
) -> npt.NDArray[_Float]: ...
@overload
def smooth(
    points: npt.NDArray[_Float],
    *,
    variant: Literal["default", "improved", "paper"] = "default",
    k: Optional[int] = None,
    iterations: Optional[int] = None,
    radius: Optional[float] = None,
    peer_window: Optional[int] = None,
    sheet_fits: Optional[Literal["auto", "always", "never"]] = None,
    wide_fit_size: Optional[int] = None,
    move_fraction: Optional[float] = None,
    theta: Optional[float] = None,
    scheme: Optional[Literal[1, 2]] = None,
    max_similar: Optional[int] = None,
    descriptor_frame: Optional[Literal["principal_axes", "input_axes"]] = None,
    threads: Optional[int] = None,
    progress: Optional[_Progress] = None,
    return_statistics: Literal[True],
) -> Tuple[npt.NDArray[_Float], Statistics]: ...
@overload
def smooth(
    points: PointCloud,
    *,
    variant: Literal["default", "improved", "paper"] = "default",
    k: Optional[int] = None,
    iterations: Optional[int] = None,
    radius: Optional[float] = None,
    peer_window: Optional[int] = None,
    sheet_fits: Optional[Literal["auto", "always", "never"]] = None,
    wide_fit_size: Optional[int] = None,
    move_fraction: Optional[float] = None,
    theta: Optional[float] = None,
    scheme: Optional[Literal[1, 2]] = None,
    max_similar: Optional[int] = None,
    descriptor_frame: Optional[Literal["principal_axes", "input_axes"]] = None,
    threads: Optional[int] = None,
    progress: Optional[_Progress] = None,
    return_statistics: Literal[False] = False,
) -> PointCloud: ...
@overload
def smooth(
    points: PointCloud,
    *,
    variant: Literal["default", "improved", "paper"] = "default",
    k: Optional[int] = None,
    iterations: Optional[int] = None,
    radius: Optional[float] = None,
    peer_window: Optional[int] = None,
    sheet_fits: Optional[Literal["auto", "always", "never"]] = None,
    wide_fit_size: Optional[int] = None,
    move_fraction: Optional[float] = None,
    theta: Optional[float] = None,
    scheme: Optional[Literal[1, 2]] = None,
    max_similar: Optional[int] = None,
    descriptor_frame: Optional[Literal["principal_axes", "input_axes"]] = None,
    threads: Optional[int] = None,
    progress: Optional[_Progress] = None,
    return_statistics: Literal[True],
) -> Tuple[PointCloud, Statistics]: ...
