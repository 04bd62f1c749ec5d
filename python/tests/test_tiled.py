# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""smooth_tiled() on a LocalCluster of 2 workers: 8 tiles, bitwise the tool's run in tiles
(NONLOCAL_SMOOTH_TOOL, set by CTest) and close to the in-memory smooth(); the same result when a
worker is killed while tasks run; errors that leave no output."""

import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

from cgal_nonlocal_smoothing import smooth, smooth_tiled  # noqa: E402

SIGMA = 0.3


def wavy_sheet(side=100, seed=5):
    """side^2 points of a noisy wavy sheet of spacing 1 (noise 0.3 along z)."""
    rng = np.random.default_rng(seed)
    i, j = np.meshgrid(np.arange(side), np.arange(side), indexing="ij")
    x = i.ravel() + rng.uniform(-0.25, 0.25, side * side)
    y = j.ravel() + rng.uniform(-0.25, 0.25, side * side)
    z = 6. * np.sin(x / 15.) * np.cos(y / 20.) + rng.normal(0., SIGMA, side * side)
    return np.column_stack([x, y, z])


def write_ply(path, points):
    """Binary little-endian PLY with double x, y, z (test input)."""
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\n"
                 "property double y\nproperty double z\nend_header\n" % len(points)).encode())
        np.ascontiguousarray(points, dtype="<f8").tofile(f)


def read_ply(path):
    """The x, y, z doubles of a binary PLY written by CGAL (header, then x y z records)."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode()
    assert "binary_little_endian" in header and "property double x" in header
    return np.frombuffer(data[end:], dtype="<f8").reshape(-1, 3)


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as c, distributed.Client(c) as client:
        yield client


@pytest.fixture(scope="module")
def sheet(tmp_path_factory):
    d = tmp_path_factory.mktemp("tiled")
    points = wavy_sheet()
    write_ply(d / "sheet.ply", points)
    tool = os.environ.get("NONLOCAL_SMOOTH_TOOL")
    assert tool and os.access(tool, os.X_OK), "NONLOCAL_SMOOTH_TOOL must name the built nonlocal_smooth tool"
    subprocess.run([tool, str(d / "sheet.ply"), str(d / "tool.ply"), "-k", "12", "--tile-points", "1250",
                    "--quiet"], check=True)
    return d, points, read_ply(d / "tool.ply")


def test_equals_the_tool_and_the_single_run(cluster, sheet):
    d, points, tool_result = sheet
    report = smooth_tiled(d / "sheet.ply", d / "dask.ply", client=cluster, tile_points=1250, k=12)
    assert report["tiles"] == 8 and report["points"] == len(points) and report["points_in_halos"] > 0
    result = read_ply(d / "dask.ply")
    assert np.array_equal(result, tool_result)
    single = smooth(points, k=12)
    distance = np.linalg.norm(result - single, axis=1) / SIGMA
    # The few largest differences are points at the wide fits' threshold, taken in one run and not
    # in the other: the two fits are up to 1.5 sigma apart at K = 12 (the library's wide_fits.h).
    assert np.median(distance) < 0.02 and np.percentile(distance, 99) < 0.1 and distance.max() < 2.0
    assert report["wide_fit_size"] == 48
    # The noise balls' reading on a smooth sheet: about the noise itself, with the full moves.
    assert 0.9 < report["median_noise_excess"] < 1.1 and report["move_fraction"] == 1.0
    assert not [f for f in os.listdir(d) if "nonlocal-tiles" in f]


def test_without_wide_fits_equals_the_tool_and_stays_close_to_the_single_run(cluster, sheet):
    d, points, _ = sheet
    tool = os.environ["NONLOCAL_SMOOTH_TOOL"]
    subprocess.run([tool, str(d / "sheet.ply"), str(d / "tool_narrow.ply"), "-k", "12", "--wide-fit-size", "0",
                    "--tile-points", "1250", "--quiet"], check=True)
    report = smooth_tiled(d / "sheet.ply", d / "dask_narrow.ply", client=cluster, tile_points=1250, k=12,
                          wide_fit_size=0)
    assert report["wide_fit_size"] == 0
    result = read_ply(d / "dask_narrow.ply")
    assert np.array_equal(result, read_ply(d / "tool_narrow.ply"))
    # Without the wide fits' threshold the tiles differ from the single run by their statistics only.
    distance = np.linalg.norm(result - smooth(points, k=12, wide_fit_size=0), axis=1) / SIGMA
    assert np.median(distance) < 0.02 and np.percentile(distance, 99) < 0.1 and distance.max() < 0.5


def test_a_killed_worker_changes_nothing(sheet):
    d, _, tool_result = sheet
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as c, distributed.Client(c) as client:
        pids = client.run(os.getpid)
        errors = []
        run = threading.Thread(target=lambda: errors.append(_run_catching(
            smooth_tiled, d / "sheet.ply", d / "killed.ply", client=client, tile_points=1250, k=12)))
        run.start()
        killed = None
        deadline = time.time() + 60
        while killed is None and run.is_alive() and time.time() < deadline:
            busy = [w for w, keys in client.processing().items() if keys and w in pids]
            if busy:
                killed = pids[busy[0]]
                os.kill(killed, signal.SIGKILL)
            time.sleep(0.01)
        run.join(120)
        assert not run.is_alive()
        assert errors == [None]
        assert killed is not None, "no task was seen running"
        assert killed not in client.run(os.getpid).values()
    assert np.array_equal(read_ply(d / "killed.ply"), tool_result)


def _run_catching(f, *args, **kwargs):
    try:
        f(*args, **kwargs)
        return None
    except Exception as error:  # reported by the test's assertion
        return error


def test_a_tile_that_fails_leaves_no_output(cluster, tmp_path):
    # 1500 copies of 5 far points make a tile of 5 distinct points, too few to be smoothed.
    far = 1000. + np.column_stack([np.arange(1500) % 5, np.zeros(1500), np.zeros(1500)])
    points = np.vstack([wavy_sheet(60), far])
    write_ply(tmp_path / "bad.ply", points)
    with pytest.raises(ValueError, match="tile .*distinct points"):
        smooth_tiled(tmp_path / "bad.ply", tmp_path / "out.ply", client=cluster, tile_points=2500, k=12, retries=0)
    assert sorted(os.listdir(tmp_path)) == ["bad.ply"]


def test_bad_requests(cluster, tmp_path):
    with pytest.raises(OSError, match="cannot read"):
        smooth_tiled(tmp_path / "missing.ply", tmp_path / "out.ply", client=cluster)
    write_ply(tmp_path / "in.ply", wavy_sheet(40))
    with pytest.raises(ValueError, match="tile_points"):
        smooth_tiled(tmp_path / "in.ply", tmp_path / "out.ply", client=cluster, tile_points=1)
    with pytest.raises(ValueError, match="twice the peer window"):
        smooth_tiled(tmp_path / "in.ply", tmp_path / "out.ply", client=cluster, tile_points=50, k=12)
    assert sorted(os.listdir(tmp_path)) == ["in.ply"]
