# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""smooth_tiled() on a LocalCluster against the single-process runs, measured in one run.

    python3 benchmark/python/tiled_dask.py BUILD [--points 1000000] [--tile-points 250000]
        [--workers 2] [--output FILE]

BUILD is a build tree with the Python module, the tool and make_noisy_ply built. A noisy fandisk
sample of N points (1% noise, fixed seed; binary PLY) is smoothed by
  1. the tool in one process, in memory (`nonlocal_smooth in.ply out.ply`),
  2. the tool in tiles (`--tile-points T`), one process,
  3. smooth_tiled() with the same tiles on a LocalCluster of W single-threaded workers,
with the default parameters except that the tiled runs use the K the in-memory run chose. Wall
time and peak memory (the tool's from /usr/bin/time; each worker's own peak, read in the worker)
are printed and written; 2 and 3 must give the same file.
"""

import argparse
import os
import pathlib
import re
import resource
import subprocess
import sys
import tempfile
import time


def peak_rss_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.


def timed(command):
    """Runs command under /usr/bin/time -v; returns (seconds, peak RSS MiB, stdout)."""
    start = time.time()
    p = subprocess.run(["/usr/bin/time", "-v", *command], check=True, capture_output=True, text=True)
    rss = float(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1)) / 1024.
    return time.time() - start, rss, p.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("--points", type=int, default=1000000)
    parser.add_argument("--tile-points", type=int, default=250000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--output", type=pathlib.Path)
    args = parser.parse_args()
    build = args.build.resolve()
    sys.path.insert(0, str(build / "python"))
    os.environ["PYTHONPATH"] = str(build / "python") + os.pathsep + os.environ.get("PYTHONPATH", "")
    from distributed import Client, LocalCluster
    from cgal_nonlocal_smoothing import smooth_tiled

    tool = build / "tools" / "nonlocal_smooth"
    mesh = build / "cgal_data" / "data" / "meshes" / "fandisk_large.off"
    lines = []

    def report(line):
        print(line, flush=True)
        lines.append(line)

    with tempfile.TemporaryDirectory(dir=build) as work:
        work = pathlib.Path(work)
        source = work / "in.ply"
        subprocess.run([build / "benchmark" / "make_noisy_ply", mesh, str(args.points), "0.01", "1", source], check=True)
        report("machine: %d cores, load before the run: %s" % (os.cpu_count(), open("/proc/loadavg").read().split()[:3]))
        report("%d points of fandisk, 1%% noise; tiles of at most %d points" % (args.points, args.tile_points))

        seconds, rss, out = timed([tool, source, work / "single.ply"])
        k = re.search(r"K = (\d+)", out).group(1)
        report("tool, in memory:        %8.1f s, peak %7.1f MiB (K = %s)" % (seconds, rss, k))
        seconds, rss, out = timed([tool, source, work / "tiles.ply", "-k", k, "--tile-points", str(args.tile_points)])
        tiles = re.search(r"tiles +(\d+) of", out).group(1)
        report("tool, %s tiles:         %8.1f s, peak %7.1f MiB" % (tiles, seconds, rss))

        with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                          dashboard_address=":0") as cluster, Client(cluster) as client:
            start = time.time()
            r = smooth_tiled(source, work / "dask.ply", client=client, tile_points=args.tile_points, k=int(k))
            seconds = time.time() - start
            workers = sorted(client.run(peak_rss_mib).values())
        report("smooth_tiled, %d workers: %8.1f s, peak per worker %s MiB, driver %.1f MiB (%d tiles, %d halo points)"
               % (args.workers, seconds, ", ".join("%.1f" % w for w in workers), peak_rss_mib(), r["tiles"],
                  r["points_in_halos"]))
        same = (work / "tiles.ply").read_bytes() == (work / "dask.ply").read_bytes()
        report("smooth_tiled output equals the tool's run in tiles: %s" % same)
    if args.output:
        args.output.write_text("\n".join(lines) + "\n")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
