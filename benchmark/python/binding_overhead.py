# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""The Python module's overhead against the C++ call, measured in one run.

    python3 benchmark/python/binding_overhead.py BUILD [--points 1000000] [--k 20] [--iterations 1]
        [--repeats 3] [--output FILE]

BUILD is a build tree configured with -DNONLOCAL_BUILD_PYTHON=ON in which the module and the
target nonlocal_cpp_call_time are built. A noisy cube of N points (fixed seed) is smoothed
alternately by the C++ program (the plain call on a std::vector<Point_3>, Parallel_tag, timed
inside the program) and by smooth() (timed around the Python call: argument checks, the copy of
the array, the worker thread, the progress polling, the statistics). The outputs must be bitwise
equal. Prints and writes the medians and their ratio.
"""

import argparse
import pathlib
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np


def noisy_cube(n, seed=1, noise=0.01):
    rng = np.random.default_rng(seed)
    p = rng.uniform(-0.5, 0.5, size=(n, 3))
    axis = rng.integers(0, 3, size=n)
    p[np.arange(n), axis] = rng.choice([-0.5, 0.5], size=n)
    return p + noise * rng.normal(size=p.shape)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--k", type=int, default=20)
    parser.add_argument("--iterations", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--output", type=pathlib.Path)
    args = parser.parse_args()

    sys.path.insert(0, str(args.build / "python"))
    import cgal_nonlocal_smoothing as nls

    program = args.build / "benchmark" / "python" / "nonlocal_cpp_call_time"
    points = noisy_cube(args.points)
    cpp_times, python_times = [], []
    with tempfile.TemporaryDirectory() as work:
        source, target = pathlib.Path(work) / "in.f64", pathlib.Path(work) / "out.f64"
        points.tofile(source)
        for repeat in range(args.repeats):
            done = subprocess.run([str(program), str(source), str(target), str(args.k), str(args.iterations)],
                                  check=True, capture_output=True, text=True)
            cpp_times.append(float(done.stdout))
            cpp_result = np.fromfile(target).reshape(-1, 3)

            start = time.perf_counter()
            result = nls.smooth(points, k=args.k, iterations=args.iterations)
            python_times.append(time.perf_counter() - start)
            if not np.array_equal(result, cpp_result):
                sys.exit("binding_overhead: the module's result differs from the C++ call's")
            print(f"repeat {repeat + 1}: C++ {cpp_times[-1]:.3f} s, Python {python_times[-1]:.3f} s", flush=True)

    cpp, python = statistics.median(cpp_times), statistics.median(python_times)
    lines = [
        f"# Python module overhead ({time.strftime('%Y-%m-%d')}, {platform.machine()}, "
        f"{len(__import__('os').sched_getaffinity(0))} cores)",
        "",
        f"{args.points} points (noisy cube), improved variant, K = {args.k}, {args.iterations} iteration(s), "
        f"Parallel_tag, {args.repeats} alternated runs; outputs bitwise equal.",
        "",
        "| | median (s) | runs (s) |",
        "|---|---|---|",
        f"| C++ call (`std::vector<Point_3>`) | {cpp:.3f} | {', '.join(f'{t:.3f}' for t in cpp_times)} |",
        f"| Python `smooth()` | {python:.3f} | {', '.join(f'{t:.3f}' for t in python_times)} |",
        "",
        f"Overhead of the module: {100 * (python / cpp - 1):+.2f}% (ratio of medians {python / cpp:.4f}).",
    ]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.output:
        args.output.write_text(text)


if __name__ == "__main__":
    main()
