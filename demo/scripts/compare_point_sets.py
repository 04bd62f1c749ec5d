#!/usr/bin/env python3
"""Checks that the demo plugin smoothed a noisy cube or tube made by make_noisy_cube.py.

With --unchanged, fails unless no point moved at all. Otherwise fails (exit 1) unless: both files are XYZ point sets with the same number of points, all
coordinates finite, the points moved (mean displacement above --min-displacement bounding-box
diagonals), and the result is not farther from the cube's (tube's) surface than the input.
Standard library only.
"""
import argparse
import math
import sys


def read_xyz(path):
    points = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            fields = line.split()
            if not fields or fields[0].startswith("#"):
                continue
            if len(fields) not in (3, 6):
                raise ValueError("%s:%d: expected 3 or 6 numbers" % (path, number))
            points.append(tuple(float(v) for v in fields[:3]))
    return points


def distance_to_faces(p, axes):
    # Distance from p to the faces of the cube [-0.5, 0.5]^3 normal to the given axes.
    best = math.inf
    for axis in axes:
        for side in (-0.5, 0.5):
            d2 = (p[axis] - side) ** 2
            for other in range(3):
                if other != axis:
                    d2 += max(abs(p[other]) - 0.5, 0.0) ** 2
            best = min(best, d2)
    return math.sqrt(best)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("input")
    parser.add_argument("result")
    parser.add_argument("--min-displacement", type=float, default=1e-4)
    parser.add_argument("--open-ends", action="store_true",
                        help="the input is a square tube (make_noisy_cube.py --open-ends)")
    parser.add_argument("--unchanged", action="store_true",
                        help="check instead that no point moved (an interrupted run)")
    args = parser.parse_args()

    try:
        before, after = read_xyz(args.input), read_xyz(args.result)
    except (OSError, ValueError) as e:
        print("FAIL: %s" % e)
        return 1
    if not before or len(before) != len(after):
        print("FAIL: %d input points, %d result points" % (len(before), len(after)))
        return 1
    if not all(math.isfinite(c) for p in after for c in p):
        print("FAIL: non-finite coordinates in the result")
        return 1

    lo = [min(p[i] for p in before) for i in range(3)]
    hi = [max(p[i] for p in before) for i in range(3)]
    diagonal = math.dist(lo, hi)
    moved = [math.dist(a, b) for a, b in zip(before, after)]
    mean_moved = sum(moved) / len(moved) / diagonal
    axes = (0, 1) if args.open_ends else (0, 1, 2)
    d_before = sum(distance_to_faces(p, axes) for p in before) / len(before) / diagonal
    d_after = sum(distance_to_faces(p, axes) for p in after) / len(after) / diagonal
    print("points: %d" % len(before))
    print("mean displacement: %.3g bbox diagonals (max %.3g), %d of %d points moved"
          % (mean_moved, max(moved) / diagonal, sum(m > 0 for m in moved), len(moved)))
    print("mean distance to the surface: input %.3g, result %.3g bbox diagonals"
          % (d_before, d_after))
    if args.unchanged:
        if max(moved) > 0:
            print("FAIL: %d points moved" % sum(m > 0 for m in moved))
            return 1
        print("OK: unchanged")
        return 0
    if mean_moved < args.min_displacement:
        print("FAIL: the points did not move")
        return 1
    if d_after > d_before:
        print("FAIL: the result is farther from the surface than the input")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
