#!/usr/bin/python3
"""Draws doc/fig/fandisk_cross_section.png: a thin slab of a point cloud, ground truth, noisy input
and results of nonlocal_smooth, side by side (inputs made by doc/fig/make_figure.sh).

Usage: /usr/bin/python3 doc/fig/make_figure.py OUT.png LABEL=FILE.xyz [LABEL=FILE.xyz ...]
The slab is |z - z0| < w with z0, w given by --z0/--width (in the cloud's frame)."""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("clouds", nargs="+", help="LABEL=FILE.xyz")
    ap.add_argument("--axis", type=int, default=2, help="slab normal axis (0, 1, 2)")
    ap.add_argument("--z0", type=float, default=0.0)
    ap.add_argument("--width", type=float, default=0.03)
    args = ap.parse_args()

    panels = []
    for c in args.clouds:
        label, path = c.split("=", 1)
        pts = np.loadtxt(path, usecols=(0, 1, 2))
        sel = np.abs(pts[:, args.axis] - args.z0) < args.width
        others = [a for a in range(3) if a != args.axis]
        panels.append((label.replace("\\n", "\n"), pts[sel][:, others]))

    allp = np.vstack([p for _, p in panels])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    pad = 0.03 * (hi - lo).max()
    fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.4), squeeze=False)
    for ax, (label, p) in zip(axes[0], panels):
        ax.scatter(p[:, 0], p[:, 1], s=2.0, c="#1f4e9c", linewidths=0)
        ax.set_title(label, fontsize=10)
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(args.out, dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()
