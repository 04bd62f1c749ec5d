# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Shared inputs: small noisy clouds, so that the whole suite runs in seconds."""

import numpy as np
import pytest


def noisy_cube(n, seed=1, noise=0.01):
    """n points on the surface of the unit cube (sharp edges), Gaussian noise of `noise`."""
    rng = np.random.default_rng(seed)
    p = rng.uniform(-0.5, 0.5, size=(n, 3))
    axis = rng.integers(0, 3, size=n)
    p[np.arange(n), axis] = rng.choice([-0.5, 0.5], size=n)
    return p + noise * rng.normal(size=p.shape)


@pytest.fixture
def cloud():
    """600 noisy points, float64, C-ordered."""
    return noisy_cube(600)


# Small K and one iteration keep each call in the tens of milliseconds.
FAST = dict(k=10, iterations=1)
