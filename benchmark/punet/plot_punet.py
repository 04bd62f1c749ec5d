#!/usr/bin/python3
"""Mean CD and P2M (x1e4) per resolution / noise level and method, from the means.csv that
nonlocal_punet_benchmark writes (the peers at their oracle-chosen grid point).

Usage: plot_punet.py RESULTS_DIR [RESULTS_DIR ...] [-o OUTPUT.png]
(default output: the first RESULTS_DIR's punet_means.png). With several directories, a later
one's row replaces an earlier one's for the same resolution, noise level and method, so that runs
of the peers and later runs of the default call plot together.
Needs Debian's python3-matplotlib.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")  # no display on CI machines
import matplotlib.pyplot as plt


def read_means(directories):
    """The rows of the directories' means.csv, later directories replacing earlier rows."""
    rows = {}
    for directory in directories:
        with open(os.path.join(directory, "means.csv"), newline="") as f:
            for r in csv.DictReader(f):
                key = (int(r["n"]), float(r["noise"]), r["method"])
                rows[key] = r  # a replaced row keeps its place in the order
    return list(rows.values())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", metavar="RESULTS_DIR")
    parser.add_argument("-o", "--output", help="the PNG to write")
    args = parser.parse_args()
    output = args.output or os.path.join(args.results[0], "punet_means.png")
    rows = read_means(args.results)
    if not rows:
        raise SystemExit("no row in means.csv")

    cells = sorted({(int(r["n"]), float(r["noise"])) for r in rows})
    methods = []
    for r in rows:  # in the methods file's order
        if r["method"] not in methods:
            methods.append(r["method"])
    value = {(int(r["n"]), float(r["noise"]), r["method"]): r for r in rows}

    fig, axes = plt.subplots(1, 2, figsize=(13, 4.8))
    width = 0.8 / len(methods)
    for ax, key, title in ((axes[0], "cd_x1e4", "CD (x1e4)"), (axes[1], "p2m_x1e4", "P2M (x1e4)")):
        for j, m in enumerate(methods):
            xs, ys = [], []
            for i, (n, noise) in enumerate(cells):
                r = value.get((n, noise, m))
                if r is not None:
                    xs.append(i - 0.4 + (j + 0.5) * width)
                    ys.append(float(r[key]))
            ax.bar(xs, ys, width, label=m)
        ax.set_xticks(range(len(cells)))
        ax.set_xticklabels(["%dk %g%%" % (n // 1000, noise * 100) for n, noise in cells])
        ax.set_title(title + ", mean over the shapes")
        ax.grid(axis="y", alpha=0.3)
    shapes = sorted({r["shapes"] for r in rows})
    axes[0].legend(fontsize=8, ncol=2)
    fig.suptitle("PUNet protocol, training split (%s shapes); peers oracle-tuned on the ground truth"
                 % "/".join(shapes))
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print("wrote", output)


if __name__ == "__main__":
    main()
