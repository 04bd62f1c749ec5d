# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Smooths a point cloud file with Open3D in and out: read, smooth(), write.

    python3 open3d_smooth.py IN OUT [--show]

IN and OUT are any format Open3D reads and writes (.ply, .pcd, .xyz, .pts, ...). The smoothed cloud
keeps the input's colours; its normals, if the input has them, are re-estimated on the smoothed
points. A progress bar is shown if tqdm is installed; --show opens Open3D's viewer on the input
(grey) and the result (its own colours, or red), side by side.
"""

import sys

import numpy as np
import open3d as o3d

import cgal_nonlocal_smoothing as nls


def progress_bar():
    """A callable for smooth(progress=...): a tqdm bar, or None without tqdm."""
    try:
        from tqdm import tqdm
    except ImportError:
        return None, None
    bar = tqdm(total=100, desc="smoothing", unit="%")

    def update(fraction):
        bar.update(int(100 * fraction) - bar.n)

    return bar, update


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--show"):
        sys.exit(__doc__)
    cloud = o3d.io.read_point_cloud(argv[1])
    if cloud.is_empty():
        sys.exit("%s: no points read" % argv[1])
    bar, update = progress_bar()
    try:
        smoothed, stats = nls.smooth(cloud, progress=update, return_statistics=True)
    finally:
        if bar is not None:
            bar.close()
    if not o3d.io.write_point_cloud(argv[2], smoothed):
        sys.exit("%s: cannot write" % argv[2])
    moved = np.linalg.norm(np.asarray(smoothed.points) - np.asarray(cloud.points), axis=1)
    print("%d points, K = %d, %d iterations, %s variant; mean displacement %.4g (%.3g%% of the "
          "bounding-box diagonal), largest %.4g" % (stats["number_of_points"], stats["number_of_neighbors"],
                                                    stats["iterations_done"], stats["variant"], moved.mean(),
                                                    100 * moved.mean() / stats["bounding_box_diagonal"], moved.max()))
    if len(argv) == 4:
        before = o3d.geometry.PointCloud(cloud).paint_uniform_color([0.6, 0.6, 0.6])
        after = o3d.geometry.PointCloud(smoothed)
        if not after.has_colors():
            after.paint_uniform_color([0.8, 0.1, 0.1])
        shift = 1.1 * (cloud.get_max_bound()[0] - cloud.get_min_bound()[0])
        o3d.visualization.draw_geometries([before, after.translate([shift, 0.0, 0.0])])


if __name__ == "__main__":
    main(sys.argv)
