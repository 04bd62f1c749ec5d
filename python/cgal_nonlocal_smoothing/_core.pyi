# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
# Type stubs of the compiled module; the docstrings are in the module (help(smooth)).

from typing import Callable, List, Literal, Optional, Tuple, TypedDict, TypeVar, Unpack, overload

import numpy as np
import numpy.typing as npt

__version__: str

class Cancelled(Exception): ...

_Float = TypeVar("_Float", np.float32, np.float64)

class StageTimes(TypedDict):
    neighbors: float
    descriptors: float
    frames: float
    search_index: float
    update: float
    total: float

class IterationStatistics(TypedDict):
    mean_similar_patches: float
    min_similar_patches: int
    max_similar_patches: int
    mean_displacement: float
    max_displacement: float
    wide_fits_adopted: int
    times: StageTimes

class Statistics(TypedDict):
    variant: Literal["improved", "paper"]
    number_of_points: int
    number_of_distinct_points: int
    number_of_neighbors: int
    peer_window_size: int
    sheet_following_fits: bool
    wide_fit_size: int
    move_fraction: float
    median_noise_excess: float
    noise_sigma: float
    estimated_error_before: float
    estimated_error_after: float
    estimated_error_full_moves: float
    similarity_threshold: float
    bounding_box_diagonal: float
    iterations_done: int
    interrupted: bool
    mean_displacement: float
    mean_similar_patches: float
    iterations: List[IterationStatistics]

_Progress = Callable[[float], Optional[bool]]

# The keywords of smooth() besides return_statistics (each one left out takes the library's
# default; the docstring gives them): one list for every overload, here and in the package's stub.
class _SmoothOptions(TypedDict, total=False):
    variant: Literal["default", "improved", "paper"]
    k: Optional[int]
    iterations: Optional[int]
    radius: Optional[float]
    peer_window: Optional[int]
    sheet_fits: Optional[Literal["auto", "always", "never"]]
    wide_fit_size: Optional[int]
    move_fraction: Optional[float]
    theta: Optional[float]
    scheme: Optional[Literal[1, 2]]
    max_similar: Optional[int]
    descriptor_frame: Optional[Literal["principal_axes", "input_axes"]]
    threads: Optional[int]
    progress: Optional[_Progress]

@overload
def smooth(
    points: npt.NDArray[_Float], *, return_statistics: Literal[False] = False, **options: Unpack[_SmoothOptions]
) -> npt.NDArray[_Float]: ...
@overload
def smooth(
    points: npt.NDArray[_Float], *, return_statistics: Literal[True], **options: Unpack[_SmoothOptions]
) -> Tuple[npt.NDArray[_Float], Statistics]: ...
