# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Progress, cancellation, Ctrl-C and the GIL."""

import os
import signal
import threading
import time

import numpy as np
import pytest

from cgal_nonlocal_smoothing import Cancelled, smooth
from conftest import noisy_cube

# Long enough (one to two seconds) for many polls of the progress callable (every 0.05 s).
SLOW = dict(k=30, iterations=2)


@pytest.fixture(scope="module")
def big():
    return noisy_cube(12000, seed=2)


@pytest.fixture(scope="module")
def reference(big):
    start = time.perf_counter()
    out = smooth(big, **SLOW)
    return out, time.perf_counter() - start


@pytest.mark.parametrize("threads", [None, 1])
def test_progress_is_called_with_growing_fractions_and_none_continues(big, reference, threads):
    seen = []
    out = smooth(big, **SLOW, threads=threads, progress=lambda f: seen.append((f, threading.get_ident())))
    assert np.array_equal(out, reference[0])
    fractions = [f for f, _ in seen]
    assert len(fractions) >= 2
    assert fractions == sorted(fractions) and 0 <= fractions[0] and fractions[-1] <= 1
    # Called on the calling thread, whichever thread the library reports from.
    assert {t for _, t in seen} == {threading.get_ident()}


@pytest.mark.parametrize("threads", [None, 1])
@pytest.mark.parametrize("answer", [False, 0, np.False_])
def test_a_false_answer_cancels_and_leaves_the_input_unchanged(big, reference, threads, answer):
    before = big.copy()
    calls = []

    def progress(f):
        calls.append(f)
        return answer if f > 0.1 else True

    start = time.perf_counter()
    with pytest.raises(Cancelled, match="no point was changed"):
        smooth(big, **SLOW, threads=threads, progress=progress)
    assert time.perf_counter() - start < reference[1]  # stopped early, not at the end
    assert np.array_equal(big, before)


class Boom(Exception):
    pass


@pytest.mark.parametrize("threads", [None, 1])
def test_an_exception_of_the_callable_cancels_and_is_re_raised(big, threads):
    before = big.copy()

    def progress(f):
        raise Boom("from the callable")

    with pytest.raises(Boom, match="from the callable"):
        smooth(big, **SLOW, threads=threads, progress=progress)
    assert np.array_equal(big, before)


@pytest.mark.parametrize("threads", [None, 1])
def test_ctrl_c_raises_keyboard_interrupt_without_a_progress_callable(big, reference, threads):
    before = big.copy()
    timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            smooth(big, **SLOW, threads=threads)
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 0.2 + 0.5 * reference[1]
    assert np.array_equal(big, before)


def test_the_gil_is_released_while_the_filter_runs(big):
    counter = [0]
    running = threading.Event()
    stop = threading.Event()

    def count():
        running.set()
        while not stop.is_set():
            counter[0] += 1

    thread = threading.Thread(target=count)
    thread.start()
    running.wait()
    start_count = counter[0]
    smooth(big, **SLOW, threads=1)
    during = counter[0] - start_count
    stop.set()
    thread.join()
    # Holding the GIL for the whole run would leave the counting thread a few switch intervals.
    assert during > 100000
