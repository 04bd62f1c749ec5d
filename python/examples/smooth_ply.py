# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""Smooths the points of a PLY file with cgal_nonlocal_smoothing and shows them before and after.

    python3 smooth_ply.py IN.ply OUT.xyz [SLAB.png]

Reads x, y, z of the vertices of an ASCII or binary little-endian PLY (as CGAL and the
nonlocal_smooth tool write them) with NumPy, smooths them with the defaults, prints what the run
did, writes the result as XYZ with 17 digits (which round-trips doubles) and, with matplotlib, draws
a thin slab of the cloud before and after.
"""

import sys

import numpy as np

import cgal_nonlocal_smoothing as nls

# PLY scalar types and their NumPy codes.
PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
             "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply_points(path):
    """The (N, 3) float64 x, y, z of a PLY whose first element is 'vertex' with scalar properties."""
    with open(path, "rb") as f:
        header = []
        while not header or header[-1] != "end_header":
            header.append(f.readline().decode("ascii").strip())
        fmt = next(line.split()[1] for line in header if line.startswith("format"))
        elements = [line.split() for line in header if line.startswith(("element", "property"))]
        if elements[0][:2] != ["element", "vertex"]:
            raise ValueError(f"{path}: the first element is not 'vertex'")
        count = int(elements[0][2])
        fields = []
        for words in elements[1:]:
            if words[0] == "element":
                break
            if words[1] == "list":
                raise ValueError(f"{path}: list properties of vertices are not read by this example")
            fields.append((words[2], PLY_TYPES[words[1]]))
        if fmt == "ascii":
            table = np.loadtxt(f, max_rows=count, ndmin=2)
            names = [name for name, _ in fields]
            return table[:, [names.index(a) for a in "xyz"]]
        if fmt != "binary_little_endian":
            raise ValueError(f"{path}: {fmt} PLY is not read by this example")
        rows = np.fromfile(f, dtype=np.dtype([(name, "<" + code) for name, code in fields]), count=count)
        return np.column_stack([rows[a] for a in "xyz"]).astype(np.float64)


def draw_slab(before, after, path):
    """x, y of the points of a thin slab around the middle of z, before and after."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    diagonal = np.linalg.norm(before.max(0) - before.min(0))
    middle = 0.5 * (before[:, 2].min() + before[:, 2].max())
    slab = np.abs(before[:, 2] - middle) < 0.02 * diagonal  # the same points in both panels
    figure, axes = plt.subplots(1, 2, figsize=(10, 5), sharex=True, sharey=True)
    for ax, points, title in zip(axes, (before, after), ("before", "after")):
        ax.scatter(points[slab, 0], points[slab, 1], s=2)
        ax.set_title(f"{title} ({slab.sum()} points of a slab)")
        ax.set_aspect("equal")
    figure.savefig(path, dpi=100)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    before = read_ply_points(sys.argv[1])
    after, stats = nls.smooth(before, return_statistics=True)
    print(f"{stats['number_of_points']} points, variant {stats['variant']}, K = {stats['number_of_neighbors']}, "
          f"{stats['iterations_done']} iterations, "
          f"{sum(it['times']['total'] for it in stats['iterations']):.2f} s")
    print(f"mean displacement {stats['mean_displacement']:.6g} "
          f"({100 * stats['mean_displacement'] / stats['bounding_box_diagonal']:.3f}% of the bounding-box diagonal)")
    np.savetxt(sys.argv[2], after, fmt="%.17g")
    if len(sys.argv) == 4:
        draw_slab(before, after, sys.argv[3])
        print(f"slab before and after: {sys.argv[3]}")


if __name__ == "__main__":
    main()
