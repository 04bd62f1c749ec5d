# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
# Type stubs of the compiled module; the docstrings are in the module (help(smooth)).

from typing import Callable, List, Literal, Optional, Tuple, TypedDict, TypeVar, Union, overload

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
