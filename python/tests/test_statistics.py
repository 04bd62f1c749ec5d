# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Statistics on request, defaults as the library's, thread counts giving the same result."""

import numpy as np
import pytest

from cgal_nonlocal_smoothing import smooth
from conftest import noisy_cube


def test_the_default_call_reports_the_library_defaults():
    points = noisy_cube(1200)
    out, stats = smooth(points, return_statistics=True)
    assert np.array_equal(out, smooth(points))
    assert stats["variant"] == "improved"
    assert stats["number_of_points"] == stats["number_of_distinct_points"] == 1200
    # The improved variant's K follows the measured noise-to-spacing ratio, within [12, the table's 50].
    assert 12 <= stats["number_of_neighbors"] <= 50
    assert stats["peer_window_size"] == 5 * stats["number_of_neighbors"]
    assert stats["similarity_threshold"] == 0
    assert stats["sheet_following_fits"] is True  # noise below the spacing
    # Patches of at most 16 points get wide fits of 4K points, of at least 45 points 2K (none between).
    k = stats["number_of_neighbors"]
    assert stats["wide_fit_size"] == (4 * k if k <= 16 else 2 * k if k >= 45 else 0)
    assert stats["iterations_done"] == 2 and len(stats["iterations"]) == 2
    # The cloud's noise-ball reading; a cube with flat faces and low noise keeps its full moves.
    assert stats["median_noise_excess"] > 0.5
    # The run's own error estimate: the noise it read is the input's error, and the result's is below.
    assert stats["noise_sigma"] > 0
    assert stats["estimated_error_before"] == stats["noise_sigma"]
    assert 0 <= stats["estimated_error_after"] < stats["estimated_error_before"]
    assert stats["move_fraction"] == 1.0
    assert stats["interrupted"] is False
    assert stats["bounding_box_diagonal"] == pytest.approx(np.linalg.norm(points.max(0) - points.min(0)), rel=1e-12)
    moved = np.linalg.norm(out - points, axis=1).mean()
    assert stats["mean_displacement"] == pytest.approx(moved, rel=1e-9)
    for it in stats["iterations"]:
        times = it["times"]
        assert min(times.values()) >= 0
        assert times["total"] == pytest.approx(sum(v for k, v in times.items() if k != "total"))
        assert 0 < it["mean_displacement"] <= it["max_displacement"]
        assert it["min_similar_patches"] <= it["mean_similar_patches"] <= it["max_similar_patches"]
        assert 0 <= it["wide_fits_adopted"] <= stats["number_of_distinct_points"]
        if stats["wide_fit_size"] == 0:
            assert it["wide_fits_adopted"] == 0


def test_the_wide_fits_can_be_sized_or_switched_off():
    points = noisy_cube(600)
    default, stats = smooth(points, k=12, return_statistics=True)
    assert stats["wide_fit_size"] == 48
    # On the cube's flat faces most points take their wide fit.
    assert all(it["wide_fits_adopted"] > 300 for it in stats["iterations"])
    assert np.array_equal(default, smooth(points, k=12, wide_fit_size=48))
    narrow, narrow_stats = smooth(points, k=12, wide_fit_size=0, return_statistics=True)
    assert narrow_stats["wide_fit_size"] == 0
    assert all(it["wide_fits_adopted"] == 0 for it in narrow_stats["iterations"])
    assert not np.array_equal(default, narrow)
    other, other_stats = smooth(points, k=12, wide_fit_size=30, return_statistics=True)
    assert other_stats["wide_fit_size"] == 30 and not np.array_equal(default, other)


def test_the_paper_variant_and_duplicates():
    points = np.concatenate([noisy_cube(300), noisy_cube(300)[:40]])
    out, stats = smooth(points, variant="paper", k=12, theta=0.02, return_statistics=True)
    assert stats["variant"] == "paper"
    assert stats["number_of_points"] == 340 and stats["number_of_distinct_points"] == 300
    assert stats["number_of_neighbors"] == 12 and stats["peer_window_size"] == 0
    assert stats["similarity_threshold"] == 0.02
    assert stats["iterations_done"] == 1
    assert stats["mean_similar_patches"] == stats["iterations"][0]["mean_similar_patches"] >= 1
    # Copies of a point get the same result.
    assert np.array_equal(out[300:], out[:40])


def test_default_parameters_given_explicitly_change_nothing():
    points = noisy_cube(400)
    default, stats = smooth(points, variant="default", return_statistics=True)
    k = stats["number_of_neighbors"]
    assert np.array_equal(default, smooth(points, variant="improved", k=k, iterations=2, radius=0.0, peer_window=5 * k))
    assert np.array_equal(smooth(points, variant="paper"),
                          smooth(points, variant="paper", k=50, iterations=1, theta=0.01, scheme=1, max_similar=0,
                                 descriptor_frame="principal_axes"))


@pytest.mark.parametrize("variant", ["improved", "paper"])
def test_thread_counts_give_bitwise_identical_results(variant):
    points = noisy_cube(800)
    runs = [smooth(points, variant=variant, k=15, threads=t) for t in (None, 1, 2, 3)]
    for out in runs[1:]:
        assert np.array_equal(out, runs[0])


def test_the_result_dtype_follows_the_input_with_statistics():
    out, stats = smooth(noisy_cube(200).astype(np.float32), k=10, return_statistics=True)
    assert out.dtype == np.float32 and isinstance(stats, dict)
