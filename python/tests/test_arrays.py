# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Array round trips: dtypes, memory layouts, views; wrong shapes and dtypes."""

import numpy as np
import pytest

from cgal_nonlocal_smoothing import smooth
from conftest import FAST


def test_float64_result_is_a_new_smoothed_array_and_the_input_is_unchanged(cloud):
    before = cloud.copy()
    out = smooth(cloud, **FAST)
    assert out.dtype == np.float64 and out.shape == cloud.shape and out.flags.c_contiguous
    assert not np.shares_memory(out, cloud)
    assert np.array_equal(cloud, before)
    assert not np.array_equal(out, cloud)
    assert np.isfinite(out).all()


@pytest.mark.parametrize("layout", ["fortran", "every_other_row", "reversed_rows", "columns_of_wider",
                                    "big_endian"])
def test_every_layout_gives_the_result_of_the_c_ordered_array(cloud, layout):
    expected = smooth(cloud, **FAST)
    if layout == "fortran":
        view = np.asfortranarray(cloud)
    elif layout == "every_other_row":
        wide = np.zeros((2 * len(cloud), 3))
        wide[::2] = cloud
        view = wide[::2]
    elif layout == "reversed_rows":
        view = cloud[::-1].copy()[::-1]  # the same values through a negative stride
        assert view.strides[0] < 0
    elif layout == "columns_of_wider":
        wide = np.zeros((len(cloud), 5))
        wide[:, 1:4] = cloud
        view = wide[:, 1:4]
    else:
        view = cloud.astype(">f8")
    assert not view.flags.c_contiguous or layout == "big_endian"
    before = view.copy()
    out = smooth(view, **FAST)
    assert out.dtype == np.float64
    assert np.array_equal(out, expected)
    assert np.array_equal(view, before)


def test_float32_is_computed_in_double_and_rounded(cloud):
    c32 = cloud.astype(np.float32)
    out = smooth(c32, **FAST)
    assert out.dtype == np.float32
    assert np.array_equal(out, smooth(c32.astype(np.float64), **FAST).astype(np.float32))
    assert np.array_equal(smooth(np.asfortranarray(c32), **FAST), out)


@pytest.mark.parametrize("points", [
    np.zeros((20, 3), dtype=np.int64),
    np.zeros((20, 3), dtype=np.float16),
    np.zeros((20, 3), dtype=np.complex128),
    np.zeros((20, 3), dtype=np.longdouble),
    np.zeros((20, 3), dtype=object),
], ids=lambda a: str(a.dtype))
def test_other_dtypes_are_type_errors(points):
    with pytest.raises(TypeError, match="dtype float64 or float32"):
        smooth(points)


@pytest.mark.parametrize("points", [[[0.0, 0.0, 0.0]] * 20, (1.0, 2.0, 3.0), None, "points"],
                         ids=["list", "tuple", "None", "str"])
def test_non_arrays_are_type_errors(points):
    with pytest.raises(TypeError, match="numpy.ndarray"):
        smooth(points)


@pytest.mark.parametrize("shape", [(20, 2), (20, 4), (60,), (3,), (20, 3, 1), (3, 20), ()])
def test_wrong_shapes_are_value_errors(shape):
    with pytest.raises(ValueError, match=r"shape \(N, 3\)"):
        smooth(np.zeros(shape))
