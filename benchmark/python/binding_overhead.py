# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""The Python module's overhead against the C++ call, measured in one run.

    python3 benchmark/python/binding_overhead.py BUILD [--points 1000000] [--k 20] [--iterations 1]
        [--repeats 3] [--output FILE]

BUILD is a build tree configured with -DNONLOCAL_BUILD_PYTHON=ON in which the module and the
target nonlocal_cpp_call_time are built. A noisy cube of N points (fixed seed) is smoothed
alternately by the C++ program (the plain call on a std::vector<Point_3>, Parallel_tag, timed
inside the program) and by smooth() (timed around the Python call: argument checks, the copy of
the array, the worker thread, the progress polling, the statistics). Wall-clock and CPU time (all
threads of the process; less sensitive to other load on the machine) are both measured. The outputs
must be bitwise equal. Prints and writes the medians and their ratios.

It also measures the module's fixed cost on the same points: smooth() with a parameter that the
library rejects before its first pass (theta for the improved variant), which still checks the
arguments, copies the array and starts and joins the worker thread. With --repeats 0, only that.
"""

import argparse
import os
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
    fixed = []
    for _ in range(7):
        start = time.perf_counter()
        try:
            nls.smooth(points, theta=0.01)
        except ValueError:
            pass
        fixed.append(time.perf_counter() - start)
    fixed_line = (f"Fixed cost of the module on these points (argument checks, the copy of the array, the worker "
                  f"thread; a call rejected by the library before its first pass), median of 7: "
                  f"{1000 * statistics.median(fixed):.2f} ms.")
    print(fixed_line)
    if args.repeats == 0:
        return
    cpp_times, python_times, cpp_cpu, python_cpu = [], [], [], []
    with tempfile.TemporaryDirectory() as work:
        source, target = pathlib.Path(work) / "in.f64", pathlib.Path(work) / "out.f64"
        points.tofile(source)
        for repeat in range(args.repeats):
            done = subprocess.run([str(program), str(source), str(target), str(args.k), str(args.iterations)],
                                  check=True, capture_output=True, text=True)
            wall, cpu = done.stdout.split()
            cpp_times.append(float(wall))
            cpp_cpu.append(float(cpu))
            cpp_result = np.fromfile(target).reshape(-1, 3)

            start, cpu_start = time.perf_counter(), time.process_time()
            result = nls.smooth(points, k=args.k, iterations=args.iterations)
            python_times.append(time.perf_counter() - start)
            python_cpu.append(time.process_time() - cpu_start)
            if not np.array_equal(result, cpp_result):
                sys.exit("binding_overhead: the module's result differs from the C++ call's")
            print(f"repeat {repeat + 1}: C++ {cpp_times[-1]:.3f} s ({cpp_cpu[-1]:.3f} s CPU), "
                  f"Python {python_times[-1]:.3f} s ({python_cpu[-1]:.3f} s CPU)", flush=True)

    def runs(times):
        return ", ".join(f"{t:.2f}" for t in times)

    def overhead(python, cpp):
        return f"{100 * (python / cpp - 1):+.2f}%"

    cpp, python = statistics.median(cpp_times), statistics.median(python_times)
    cpp_c, python_c = statistics.median(cpp_cpu), statistics.median(python_cpu)
    pairs = [p / c for p, c in zip(python_times, cpp_times)]
    lines = [
        f"# Python module overhead ({time.strftime('%Y-%m-%d')}, {platform.machine()}, "
        f"{len(os.sched_getaffinity(0))} cores, load average {os.getloadavg()[0]:.1f} at the end)",
        "",
        f"{args.points} points (noisy cube), improved variant, K = {args.k}, {args.iterations} iteration(s), "
        f"Parallel_tag on all cores, {args.repeats} alternated runs; outputs bitwise equal.",
        "",
        "| | wall median (s) | wall runs (s) | CPU median (s) | CPU runs (s) |",
        "|---|---|---|---|---|",
        f"| C++ call (`std::vector<Point_3>`) | {cpp:.2f} | {runs(cpp_times)} | {cpp_c:.2f} | {runs(cpp_cpu)} |",
        f"| Python `smooth()` | {python:.2f} | {runs(python_times)} | {python_c:.2f} | {runs(python_cpu)} |",
        "",
        f"Overhead of the module: wall {overhead(python, cpp)} (ratio of medians; pairwise ratios "
        f"{', '.join(f'{r:.3f}' for r in pairs)}), CPU {overhead(python_c, cpp_c)}.",
        "",
        fixed_line,
    ]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.output:
        args.output.write_text(text)


if __name__ == "__main__":
    main()
