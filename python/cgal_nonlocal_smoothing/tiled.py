# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""A run in tiles on Dask: ``smooth_tiled(input_path, output_path, client=...)``.

The cloud is cut into spatial tiles with halos by the tool's code (the rule of
CGAL::nonlocal_position_smooth_point_set_in_tiles() and ``nonlocal_smooth
--tile-points``), each tile is smoothed by one Dask task from its file, and the
output is assembled from the tasks' result files, so that the result is bitwise
that of the tool and no process holds the whole cloud.
"""

import os
import shutil
import tempfile

import numpy as np

from ._core import _assemble_tiles, _plan_tiles, smooth

# The tile and result files' entries (support/include/CGAL/Nonlocal_smoothing/support/io/tile_files.h): the input index, with bit 63 set for
# a core point, and x, y, z.
_ENTRY = np.dtype([("index", "<u8"), ("xyz", "<f8", (3,))])
_CORE = np.uint64(1) << np.uint64(63)


def _smooth_tile(tile_path, result_path, k, peer_window, sheet_fits, wide_fit_size, move_fraction, iterations,
                 threads):
    """One Dask task: smooths a tile file into its result file; returns the summed displacement."""
    entries = np.fromfile(tile_path, dtype=_ENTRY)
    points = np.ascontiguousarray(entries["xyz"])
    smoothed = smooth(points, k=k, peer_window=peer_window, sheet_fits=sheet_fits, wide_fit_size=wide_fit_size,
                      move_fraction=move_fraction, iterations=iterations, threads=threads)
    core = (entries["index"] & _CORE) != 0
    result = entries[core]
    result["xyz"] = smoothed[core]
    # Written under another name and renamed, so that a retried task never leaves half a file.
    partial = result_path + ".partial-%d" % os.getpid()
    result.tofile(partial)
    os.replace(partial, result_path)
    return float(np.linalg.norm(smoothed[core] - points[core], axis=1).sum())


def smooth_tiled(input_path, output_path, *, client=None, tile_points=1_000_000, k=None, peer_window=None,
                 wide_fit_size=None, iterations=None, threads_per_task=None, binary=None, retries=2):
    """Smooths the PLY file ``input_path`` into the PLY file ``output_path`` in tiles, one Dask task a tile.

    Parameters
    ----------
    client : distributed.Client, str or None
        The Dask client, a scheduler address ("tcp://host:8786"), or None for a LocalCluster of
        2 single-threaded workers, closed at the end.
    tile_points : int
        The most core points of a tile (each is read with its halo).
    k, peer_window, wide_fit_size, iterations : int or None
        The improved variant's parameters (as in ``smooth()``); None for the defaults, measured once
        for all tiles (as are the choice of the sheet-following fits and the fraction of the moves,
        ``sheet_fits`` and ``move_fraction`` of ``smooth()``).
    threads_per_task : int or None
        Threads of each task's smooth() (None: all cores of its worker).
    binary : bool or None
        Binary PLY output; None follows the input.
    retries : int
        How often Dask retries a failed task.

    Returns a dict: the points, tiles, halo points, K, peer window, the sheet fits ("always" or
    "never"), the wide fits' patch (0 for none), the move fraction, the median noise ball's excess
    over the noise that chose those two (0 where both were given), iterations, halo width and the
    mean displacement. Only x, y, z are written (doubles). The tiles' files go to a hidden scratch
    directory next to the output, which the workers must see (a shared file system on a cluster);
    it is removed at the end. A tile that fails for good raises its error, and no output is
    written. Raises OSError on an unreadable input and ValueError on bad parameters.
    """
    from distributed import Client, LocalCluster

    input_path = os.fspath(input_path)
    output_path = os.path.abspath(os.fspath(output_path))
    if not isinstance(tile_points, (int, np.integer)) or isinstance(tile_points, bool) or tile_points < 2:
        raise ValueError("tile_points must be an integer of at least 2")
    if iterations is None:
        iterations = 2  # CGAL::Nonlocal_smoothing::default_number_of_iterations(Variant::IMPROVED)
    own_cluster = own_client = None
    if client is None:
        own_cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
        client = own_client = Client(own_cluster)
    elif isinstance(client, str):
        client = own_client = Client(client)
    scratch = tempfile.mkdtemp(prefix="." + os.path.basename(output_path) + ".nonlocal-tiles-",
                               dir=os.path.dirname(output_path))
    try:
        plan = _plan_tiles(input_path, scratch, int(tile_points), k, peer_window, wide_fit_size, int(iterations))
        tiles = len(plan["reach"])
        futures = [client.submit(_smooth_tile, os.path.join(scratch, "tile-%d.bin" % t),
                                 os.path.join(scratch, "result-%d.bin" % t), plan["k"], plan["peer_window"],
                                 plan["sheet_fits"], plan["wide_fit_size"], plan["move_fraction"], plan["iterations"],
                                 threads_per_task, key="nonlocal-tile-%d-%s" % (t, scratch),
                                 retries=retries, pure=False)
                   for t in range(tiles)]
        displacement = 0.
        for t, future in enumerate(futures):
            try:
                displacement += future.result()
            except ValueError as error:
                raise ValueError("tile %d: %s" % (t, error)) from error
            except Exception as error:
                raise RuntimeError("tile %d failed: %s" % (t, error)) from error
        _assemble_tiles(scratch, plan, output_path, plan["binary_input"] if binary is None else bool(binary))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
    n = plan["points"]
    return {"points": n, "tiles": tiles, "points_in_halos": sum(plan["reach"]) - n, "k": plan["k"],
            "peer_window": plan["peer_window"], "sheet_fits": plan["sheet_fits"], "wide_fit_size": plan["wide_fit_size"],
            "move_fraction": plan["move_fraction"], "median_noise_excess": plan["median_noise_excess"],
            "iterations": plan["iterations"], "halo": plan["halo"],
            "mean_displacement": displacement / n, "dropped": plan["dropped"]}
