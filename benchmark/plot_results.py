#!/usr/bin/python3
"""Plots and target summary from the benchmark's CSV files (Debian python3-matplotlib, numpy).

  plot_results.py RESULTS_DIR [--scaling SCALING_DIR] [--render MODEL:LEVEL]
                  [--feature-rich fandisk_large] [--replace CSV ...] [--methods a,b,...]

Reads RESULTS_DIR/results.csv (nonlocal_quality_benchmark); the rows of each --replace CSV (a later
run of the same protocol, e.g. of the default call alone) replace the rows of the same model, N,
noise and method, and --methods keeps only the methods listed. Writes into RESULTS_DIR:
  error_vs_noise.png  CD, MSE10 and P2S mean against the noise level, one panel per model;
  time_vs_n.png       (into SCALING_DIR) wall seconds against N, from SCALING_DIR/results.csv
                      (a run with --n a,b,c);
  render_MODEL.png    noisy / best of ours / best peer (lowest CD), coloured by point-to-surface
                      error, from RESULTS_DIR/clouds (a run with --save-clouds MODEL:LEVEL);
  targets.md          the benchmark's targets checked against the table, with margins.
"""
import argparse
import csv
import math
import os
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

POSITION_PEERS = ("jet", "wlop", "pcl_mls")


def read_rows(path):
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            for k in ("n", "out_points"):
                r[k] = int(r[k])
            for k in ("noise", "cd_1e5", "mse10_1e3", "mse10_paper_1e3", "p2s_mean_1e3", "p2s_p95_1e3",
                      "seconds", "seconds_per_iter", "peak_rss_mb"):
                r[k] = float(r[k])
            r["skipped"] = r["notes"].startswith("skipped")
            rows.append(r)
    return rows


def merge_rows(rows, later):
    """rows with each row of later replacing the row of the same model, N, noise and method (in
    its place), or appended."""
    key = lambda r: (r["model"], r["n"], r["noise"], r["method"])
    merged = {key(r): r for r in rows}
    for r in later:
        merged[key(r)] = r
    return list(merged.values())


def method_order(rows):
    seen = []
    for r in rows:
        if r["method"] not in seen:
            seen.append(r["method"])
    return seen


PEER_COLOURS = ["tab:green", "tab:purple", "tab:brown", "tab:olive", "tab:cyan", "tab:gray", "tab:pink"]


def styles(rows):
    """One look per method: ours in solid lines (the paper's variant in blues, the default variant in
    reds, darker = more iterations), peers dotted with squares in distinct colours, noisy dashed black."""
    family = {r["method"]: r["family"] for r in rows}
    methods = method_order(rows)
    paper = [m for m in methods if family[m] == "nonlocal" and m.startswith("paper")]
    default = [m for m in methods if family[m] == "nonlocal" and m not in paper]
    peers = [m for m in methods if family[m] not in ("nonlocal", "noisy")]
    out = {}
    for m in methods:
        if family[m] == "noisy":
            out[m] = dict(color="black", linestyle="--", marker="x")
        elif m in paper or m in default:
            group, cmap = (paper, "Blues") if m in paper else (default, "Reds")
            shade = 0.45 + 0.5 * group.index(m) / max(1, len(group) - 1)
            out[m] = dict(color=plt.get_cmap(cmap)(shade), linestyle="-", marker="o")
        else:
            out[m] = dict(color=PEER_COLOURS[peers.index(m) % len(PEER_COLOURS)], linestyle=":", marker="s")
    return out


def plot_error_vs_noise(rows, out):
    models = list(dict.fromkeys(r["model"] for r in rows))
    methods = method_order(rows)
    look = styles(rows)
    metrics = [("cd_1e5", "CD (x1e-5)"), ("mse10_1e3", "MSE10 (x1e-3)"), ("p2s_mean_1e3", "P2S mean (x1e-3)")]
    fig, axes = plt.subplots(len(metrics), len(models), figsize=(4.2 * len(models), 3.3 * len(metrics)), squeeze=False)
    for j, model in enumerate(models):
        for i, (key, label) in enumerate(metrics):
            ax = axes[i][j]
            for m in methods:
                pts = sorted((r["noise"] * 100, r[key]) for r in rows
                             if r["model"] == model and r["method"] == m and not r["skipped"])
                if pts:
                    ax.plot(*zip(*pts), label=m, **look[m])
            ax.set_xlabel("noise (% of bbox diagonal)")
            ax.set_ylabel(label)
            ax.set_yscale("log")
            if i == 0:
                ax.set_title(model)
            ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="center right", fontsize=8)
    fig.tight_layout(rect=(0, 0, 0.86, 1))
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_time_vs_n(rows, out):
    """Wall time and peak RSS against N, log-log, one line per method (skipped sizes left out)."""
    methods = method_order(rows)
    family = {r["method"]: r["family"] for r in rows}
    look = styles(rows)
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    for ax, key, label in ((axes[0], "seconds", "wall seconds (2 threads)"),
                           (axes[1], "peak_rss_mb", "peak RSS of the process (MiB)")):
        for m in methods:
            if family[m] == "noisy":
                continue
            pts = sorted((r["n"], r[key]) for r in rows if r["method"] == m and not r["skipped"])
            if pts:
                ax.plot(*zip(*pts), label=m, **look[m])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("number of points N")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("time and memory vs N (%s, noise %g%%, one call of each method)" % (rows[0]["model"], rows[0]["noise"] * 100))
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_render(rows, clouds, model, level, out, ours_name):
    """noisy / ours (the named row, else our best by CD) / the best peer by CD, coloured by P2S."""
    sel = [r for r in rows if r["model"] == model and abs(r["noise"] - level) < 1e-12 and not r["skipped"]]
    ours = next((r for r in sel if r["method"] == ours_name), None) or \
        min((r for r in sel if r["family"] == "nonlocal"), key=lambda r: r["cd_1e5"], default=None)
    peer = min((r for r in sel if r["family"] not in ("nonlocal", "noisy")), key=lambda r: r["cd_1e5"], default=None)
    picks = [r for r in [next((r for r in sel if r["family"] == "noisy"), None), ours, peer] if r]
    data = [np.loadtxt(os.path.join(clouds, "%s_%s.xyz" % (model, r["method"]))) for r in picks]
    # Colour scale from the smoothed clouds (the noisy one saturates), so ours and the peer differ visibly.
    vmax = 1.3 * max(np.percentile(d[:, 3], 95) for d in data[1:]) if len(data) > 1 else np.percentile(data[0][:, 3], 99)
    rng = np.random.default_rng(0)
    fig = plt.figure(figsize=(5.5 * len(picks), 6.2))
    for i, (r, d) in enumerate(zip(picks, data)):
        if len(d) > 25000:
            d = d[rng.choice(len(d), 25000, replace=False)]
        ax = fig.add_subplot(1, len(picks), i + 1, projection="3d")
        size = 3.0 if len(d) < 10000 else 0.8
        sc = ax.scatter(d[:, 0], d[:, 1], d[:, 2], c=np.minimum(d[:, 3], vmax), s=size, cmap="viridis",
                        vmin=0, vmax=vmax, linewidths=0)
        ax.view_init(elev=20, azim=-60)
        try:
            ax.set_box_aspect(np.ptp(d[:, :3], axis=0), zoom=1.2)
        except TypeError:  # matplotlib < 3.6
            ax.set_box_aspect(np.ptp(d[:, :3], axis=0))
        ax.set_axis_off()
        ax.set_title("%s\nCD %.2f  P2S mean %.2f (x1e-3)" % (r["method"], r["cd_1e5"], r["p2s_mean_1e3"]), fontsize=10)
    fig.subplots_adjust(left=0, right=1, top=0.88, bottom=0.12, wspace=0)
    cax = fig.add_axes([0.3, 0.07, 0.4, 0.025])
    cb = fig.colorbar(sc, cax=cax, orientation="horizontal", extend="max")
    cb.set_label("point-to-surface distance (unit bbox diagonal; larger values in the top colour)")
    fig.suptitle("%s, N = %d, noise %g%%" % (model, picks[0]["n"], level * 100))
    fig.savefig(out, dpi=110)
    plt.close(fig)


def pct(a, b):
    """How much a is above (+) or below (-) b, in percent of b."""
    return 100.0 * (a - b) / b


def targets(rows, feature_rich, out):
    groups = defaultdict(list)
    for r in rows:
        if not r["skipped"]:
            groups[(r["model"], r["n"], r["noise"])].append(r)
    ours = [m for m in method_order(rows) if any(r["method"] == m and r["family"] == "nonlocal" for r in rows)]
    lines = ["# Targets of the benchmark, checked against results.csv", "",
             "Margins are ours relative to the best peer of the group, in percent (negative = ours lower = better).", ""]
    lines += ["## 1. Beat every position-based peer (jet, WLOP, MLS) on CD and MSE10, every model, noise 1.0% and 1.5%", "",
              "| ours | groups won (of checked) | worst CD margin | worst MSE10 margin |", "|---|---|---|---|"]
    for m in ours:
        won = checked = 0
        worst_cd = worst_mse = -math.inf
        for key, g in groups.items():
            if key[2] < 0.0099:
                continue
            o = next((r for r in g if r["method"] == m), None)
            peers = [r for r in g if r["family"] in POSITION_PEERS]
            if not o or not peers:
                continue
            bcd = min(r["cd_1e5"] for r in peers)
            bmse = min(r["mse10_1e3"] for r in peers)
            checked += 1
            won += o["cd_1e5"] < bcd and o["mse10_1e3"] < bmse
            worst_cd = max(worst_cd, pct(o["cd_1e5"], bcd))
            worst_mse = max(worst_mse, pct(o["mse10_1e3"], bmse))
        lines.append("| %s | %d / %d | %+.1f%% | %+.1f%% |" % (m, won, checked, worst_cd, worst_mse))
    lines += ["", "## 2. Match or beat bilateral (best bilateral row) on the feature-rich models (%s), CD and MSE10" %
              ", ".join(feature_rich), "", "| ours | model | noise | CD margin | MSE10 margin |", "|---|---|---|---|---|"]
    for m in ours:
        for key, g in sorted(groups.items()):
            if key[0] not in feature_rich:
                continue
            o = next((r for r in g if r["method"] == m), None)
            bil = [r for r in g if r["family"] == "bilateral"]
            if o and bil:
                lines.append("| %s | %s | %g%% | %+.1f%% | %+.1f%% |" % (
                    m, key[0], key[2] * 100, pct(o["cd_1e5"], min(r["cd_1e5"] for r in bil)),
                    pct(o["mse10_1e3"], min(r["mse10_1e3"] for r in bil))))
    lines += ["", "## 3. Runtime per iteration within 5x of jet_smooth_point_set at the same K", "",
              "| ours | median ratio (s/iter ours / s jet) | max ratio |", "|---|---|---|"]
    for m in ours:
        ratios = []
        for g in groups.values():
            o = next((r for r in g if r["method"] == m), None)
            j = [r for r in g if r["family"] == "jet"]
            if o and j:
                ratios.append(o["seconds_per_iter"] / min(r["seconds_per_iter"] for r in j))
        if ratios:
            lines.append("| %s | %.2f | %.2f |" % (m, float(np.median(ratios)), max(ratios)))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--scaling", default=None)
    ap.add_argument("--render", default=None, help="MODEL:LEVEL saved with --save-clouds")
    ap.add_argument("--feature-rich", default="fandisk_large")
    ap.add_argument("--ours", default="default-i2", help="our row in the rendering (default: the library's default call)")
    ap.add_argument("--replace", nargs="+", default=[], metavar="CSV",
                    help="results.csv of later runs whose rows replace the same model, N, noise and method")
    ap.add_argument("--methods", default=None, help="comma-separated methods to keep (default: all)")
    a = ap.parse_args()
    rows = read_rows(os.path.join(a.results, "results.csv"))
    for path in a.replace:
        rows = merge_rows(rows, read_rows(path))
    if a.methods:
        keep = a.methods.split(",")
        rows = [r for r in rows if r["method"] in keep]
    plot_error_vs_noise(rows, os.path.join(a.results, "error_vs_noise.png"))
    targets(rows, a.feature_rich.split(","), os.path.join(a.results, "targets.md"))
    if a.scaling:
        plot_time_vs_n(read_rows(os.path.join(a.scaling, "results.csv")), os.path.join(a.scaling, "time_vs_n.png"))
    if a.render:
        model, level = a.render.rsplit(":", 1)
        plot_render(rows, os.path.join(a.results, "clouds"), model, float(level),
                    os.path.join(a.results, "render_%s.png" % model), a.ours)
    print("wrote plots and targets.md in", a.results)


if __name__ == "__main__":
    main()
