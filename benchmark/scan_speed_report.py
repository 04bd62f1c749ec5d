#!/usr/bin/env python3
"""The scan targets from the CSV written by run_scan_speed.sh: per N, the time ratio of the default
call to jet_smooth_point_set (K = 100) and the call's memory per point ((peak RSS - RSS before the
call) / N), printed; time and memory against N, plotted.
Usage: scan_speed_report.py scan_speed.csv out.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def bytes_per_point(row):
    return (float(row["peak_rss_mb"]) - float(row["rss_before_mb"])) * 2**20 / int(row["n"])


def summary(rows):
    for n in sorted({int(r["n"]) for r in rows}):
        jet = [r for r in rows if int(r["n"]) == n and r["variant"] == "jet"]
        ours = [r for r in rows if int(r["n"]) == n and r["variant"] != "jet"]
        if not jet or not ours:
            continue
        j, o = jet[-1], ours[-1]
        print(f"N={n}: default call (K={o['K']}, window={o['window']}, {o['iters']} iterations) "
              f"{float(o['seconds']):.2f} s, jet K={j['K']} {float(j['seconds']):.2f} s, "
              f"ratio {float(o['seconds']) / float(j['seconds']):.2f}; "
              f"call memory {bytes_per_point(o):.0f} bytes per point (jet {bytes_per_point(j):.0f})")


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    summary(rows)
    fig, (time_axes, memory_axes) = plt.subplots(1, 2, figsize=(10, 4))
    for method, label in (("jet", "jet_smooth_point_set, K = 100"), ("improved", "default call")):
        mine = sorted((int(r["n"]), r) for r in rows if r["variant"] == method)
        if not mine:
            continue
        n = [m[0] for m in mine]
        time_axes.plot(n, [float(m[1]["seconds"]) for m in mine], "o-", label=label)
        memory_axes.plot(n, [bytes_per_point(m[1]) for m in mine], "o-", label=label)
    time_axes.set(xscale="log", yscale="log", xlabel="points", ylabel="seconds (2 cores)")
    memory_axes.set(xscale="log", xlabel="points", ylabel="bytes per point (peak RSS of the call)")
    memory_axes.axhline(500, color="grey", linestyle=":", label="500 bytes per point")
    for axes in (time_axes, memory_axes):
        axes.grid(True, which="both", alpha=0.3)
        axes.legend()
    fig.suptitle("fandisk, 1% noise")
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
