# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Every bad input is a ValueError (or a TypeError for a wrong type), with the C++ library's
message where the library checks it, and the input is left as it was."""

import re

import numpy as np
import pytest

from cgal_nonlocal_smoothing import smooth
from conftest import noisy_cube

LIB = "nonlocal_position_smooth_point_set: "
PAPER_ONLY = " is a parameter of the paper's variant (variant(Variant::PAPER)) only"


def raises_exactly(exception, message, points, **kwargs):
    before = points.copy()
    with pytest.raises(exception, match="^" + re.escape(message) + "$"):
        smooth(points, **kwargs)
    assert np.array_equal(points, before, equal_nan=True)


def test_empty_input():
    raises_exactly(ValueError, LIB + "empty point range", np.zeros((0, 3)))


def test_too_few_points_for_the_default_k():
    raises_exactly(ValueError, LIB + "need more than number_of_neighbors = 50 distinct points, got 50",
                   noisy_cube(50))


def test_too_few_distinct_points():
    points = np.repeat(noisy_cube(8), 10, axis=0)  # 80 points, 8 positions
    raises_exactly(ValueError, LIB + "need more than number_of_neighbors = 10 distinct points, got 8",
                   points, k=10)


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_coordinates(value):
    points = noisy_cube(100)
    points[7, 1] = value
    raises_exactly(ValueError, LIB + "point 7 has a non-finite coordinate", points, k=10)


def test_all_points_identical():
    raises_exactly(ValueError, LIB + "all points are identical", np.ones((30, 3)), k=10)


@pytest.mark.parametrize("kwargs, message", [
    (dict(k=2), "number_of_neighbors must be at least 3"),
    (dict(k=0), "number_of_neighbors must be at least 3"),
    (dict(iterations=0), "number_of_iterations must be at least 1"),
    (dict(radius=-0.1), "neighbor_radius must be non-negative and finite"),
    (dict(radius=np.nan), "neighbor_radius must be non-negative and finite"),
    (dict(radius=np.inf), "neighbor_radius must be non-negative and finite"),
    (dict(k=10, peer_window=9), "peer_window_size must be at least number_of_neighbors"),
    (dict(peer_window=11), "peer_window_size must be at least number_of_neighbors"),  # default K >= 12
    (dict(k=10, wide_fit_size=10), "wide_fit_size must be 0 or larger than number_of_neighbors"),
    (dict(wide_fit_size=5), "wide_fit_size must be 0 or larger than number_of_neighbors"),  # default K >= 12
    (dict(k=10, wide_fit_size=40, radius=0.1),
     "wide_fit_size applies to k-nearest patches: it cannot be combined with neighbor_radius"),
    (dict(move_fraction=0.0), "move_fraction must lie in (0, 1]"),
    (dict(move_fraction=1.5), "move_fraction must lie in (0, 1]"),
    (dict(move_fraction=np.nan), "move_fraction must lie in (0, 1]"),
    (dict(variant="paper", theta=0.0), "similarity_threshold must be positive and finite"),
    (dict(variant="paper", theta=-1), "similarity_threshold must be positive and finite"),
    (dict(variant="paper", theta=np.inf), "similarity_threshold must be positive and finite"),
    (dict(variant="paper", theta=np.nan), "similarity_threshold must be positive and finite"),
    (dict(variant="paper", scheme=0), "unknown iteration_scheme"),
    (dict(variant="paper", scheme=3), "unknown iteration_scheme"),
    (dict(variant="paper", scheme=2**40), "unknown iteration_scheme"),
    (dict(variant="paper", scheme=-1), "unknown iteration_scheme"),
    (dict(variant="paper", scheme=-2**70), "unknown iteration_scheme"),
])
def test_bad_parameter_values_have_the_library_message(kwargs, message):
    raises_exactly(ValueError, LIB + message, noisy_cube(200), **kwargs)


@pytest.mark.parametrize("variant", ["default", "improved"])
@pytest.mark.parametrize("kwargs, name", [
    (dict(theta=0.01), "similarity_threshold"),
    (dict(scheme=1), "iteration_scheme"),
    (dict(max_similar=0), "maximum_similar_patches"),
    (dict(descriptor_frame="principal_axes"), "descriptor_frame"),
])
def test_parameters_of_the_paper_variant_are_rejected_by_the_improved_one(variant, kwargs, name):
    # Even with their default values: the library rejects what is given, as in C++.
    raises_exactly(ValueError, LIB + name + PAPER_ONLY, noisy_cube(200), variant=variant, **kwargs)


def test_the_peer_window_is_rejected_by_the_paper_variant():
    raises_exactly(ValueError, LIB + "peer_window_size is a parameter of the improved variant (Variant::IMPROVED) only",
                   noisy_cube(200), variant="paper", peer_window=250)


def test_the_wide_fits_are_rejected_by_the_paper_variant():
    raises_exactly(ValueError, LIB + "wide_fit_size is a parameter of the improved variant (Variant::IMPROVED) only",
                   noisy_cube(200), variant="paper", wide_fit_size=40)


def test_the_move_fraction_is_rejected_by_the_paper_variant():
    raises_exactly(ValueError, LIB + "move_fraction is a parameter of the improved variant (Variant::IMPROVED) only",
                   noisy_cube(200), variant="paper", move_fraction=0.5)


def test_the_sheet_fits_are_rejected_by_the_paper_variant():
    raises_exactly(ValueError, LIB + "sheet_following is a parameter of the improved variant (Variant::IMPROVED) only",
                   noisy_cube(200), variant="paper", sheet_fits="never")


def test_the_other_variant_is_checked_before_the_input():
    # As in C++: the parameter is rejected before the points are read.
    raises_exactly(ValueError, LIB + "similarity_threshold" + PAPER_ONLY, np.zeros((0, 3)), theta=0.01)


@pytest.mark.parametrize("kwargs, message", [
    (dict(variant="Paper"), "smooth: variant must be 'default', 'improved' or 'paper', got 'Paper'"),
    (dict(variant="paper", descriptor_frame="input-axes"),
     "smooth: descriptor_frame must be 'principal_axes' or 'input_axes', got 'input-axes'"),
    (dict(k=-1), "smooth: k = -1 is out of the range of the C++ parameter number_of_neighbors, [0, 4294967295]"),
    (dict(k=2**32), "smooth: k = 4294967296 is out of the range of the C++ parameter number_of_neighbors, "
                    "[0, 4294967295]"),
    (dict(iterations=-2), "smooth: iterations = -2 is out of the range of the C++ parameter number_of_iterations, "
                          "[0, 4294967295]"),
    (dict(variant="paper", max_similar=-1), "smooth: max_similar = -1 is out of the range of the C++ parameter "
                                            "maximum_similar_patches, [0, 18446744073709551615]"),
    (dict(variant="paper", max_similar=2**64), "smooth: max_similar = 18446744073709551616 is out of the range of "
                                               "the C++ parameter maximum_similar_patches, [0, 18446744073709551615]"),
    (dict(threads=0), "smooth: threads must be at least 1 (or None: all cores)"),
    (dict(sheet_fits="yes"), "smooth: sheet_fits must be 'auto', 'always' or 'never', got 'yes'"),
])
def test_values_that_the_cpp_types_cannot_hold(kwargs, message):
    raises_exactly(ValueError, message, noisy_cube(200), **kwargs)


@pytest.mark.parametrize("kwargs", [
    dict(k="10"), dict(k=10.0), dict(k=True), dict(iterations=1.5), dict(radius="0.1"), dict(radius=True),
    dict(variant=1), dict(variant="paper", scheme="2"), dict(threads=2.0), dict(progress=3),
])
def test_wrong_argument_types(kwargs):
    points = noisy_cube(200)
    with pytest.raises(TypeError):
        smooth(points, **kwargs)


def test_unknown_and_positional_parameters():
    with pytest.raises(TypeError):
        smooth(noisy_cube(200), neighbors=10)
    with pytest.raises(TypeError):
        smooth(noisy_cube(200), "paper")


def test_a_cap_above_the_number_of_points_changes_nothing():
    # A cap above the number of points is no cap in effect: the result of the default 0 (up to the
    # order of the sums, which a cap may change).
    points = noisy_cube(200)
    assert np.allclose(smooth(points, variant="paper", k=10, max_similar=100000),
                       smooth(points, variant="paper", k=10), rtol=0, atol=1e-12)


def test_numpy_integers_and_floats_are_accepted():
    points = noisy_cube(200)
    assert np.array_equal(smooth(points, k=np.int32(10), iterations=np.uint8(1), radius=np.float32(0.0)),
                          smooth(points, k=10, iterations=1))


def test_the_largest_cap_is_no_cap():
    # The largest size_t is a valid cap; like any cap of at least the number of points, it keeps
    # every similar patch (no std::length_error from reserving it).
    points = noisy_cube(200)
    assert np.allclose(smooth(points, variant="paper", k=10, max_similar=2**64 - 1),
                       smooth(points, variant="paper", k=10), rtol=0, atol=1e-12)
