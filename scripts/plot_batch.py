#!/usr/bin/python3
"""Plots of an indisim batch (run by `indisim report DIR`; needs matplotlib: use /usr/bin/python3).

Reads DIR/results.csv and writes DIR/plots/:
  box_<metric>.png            every metric column (rms.*, max_abs.*) over the completed runs, one box
                              per sweep point (one box without a sweep), so groups are never pooled;
  scatter_<key>.png           with Monte Carlo variables: rms.total against each variable, one colour
                              per sweep point;
  sweep_<key>_<metric>.png    with a 1-D sweep: each rms metric against the swept value (runs as dots,
                              the mean per sweep point as a line);
  heatmap_<metric>.png        with a 2-D sweep: the mean of each rms metric over the grid.
Usage: plot_batch.py DIR [--sweep KEY]... [--monte-carlo KEY]...
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def safe(name):
    return "".join(c if c.isalnum() or c in "._-" else "_" for c in name)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("dir")
    parser.add_argument("--sweep", action="append", default=[])
    parser.add_argument("--monte-carlo", action="append", default=[], dest="monte_carlo")
    args = parser.parse_args()
    with open(os.path.join(args.dir, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "completed"]
    if not rows:
        print("no completed runs: nothing to plot")
        return 0
    metrics = [c for c in rows[0].keys() if c.startswith("rms.") or c.startswith("max_abs.")]
    out = os.path.join(args.dir, "plots")
    os.makedirs(out, exist_ok=True)

    # The sweep points in order of first appearance (run index order), as report.md lists them.
    def point_of(row):
        return tuple(row[key] for key in args.sweep)

    points = []
    for r in rows:
        if point_of(r) not in points:
            points.append(point_of(r))

    def point_label(point):
        return ", ".join(f"{key}={value}" for key, value in zip(args.sweep, point)) or "all runs"

    for metric in metrics:
        groups = [[v for v in (number(r[metric]) for r in rows if point_of(r) == p) if v is not None]
                  for p in points]
        kept = [(p, g) for p, g in zip(points, groups) if g]
        if not kept:
            continue
        fig, ax = plt.subplots(figsize=(max(6, 0.5 * len(kept) + 2), 4))
        ax.boxplot([g for _, g in kept], labels=[point_label(p) for p, _ in kept])
        ax.set_ylabel(metric)
        ax.set_title(f"{metric} over {sum(len(g) for _, g in kept)} runs")
        if len(kept) > 1 or args.sweep:
            ax.tick_params(axis="x", labelrotation=45, labelsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"box_{safe(metric)}.png"), dpi=100)
        plt.close(fig)

    for key in args.monte_carlo:
        fig, ax = plt.subplots(figsize=(6, 4))
        drawn = False
        for p in points:
            xy = [(number(r[key]), number(r["rms.total"])) for r in rows if point_of(r) == p]
            xy = [(x, y) for x, y in xy if x is not None and y is not None]
            if xy:
                ax.plot([x for x, _ in xy], [y for _, y in xy], ".", alpha=0.6,
                        label=point_label(p) if args.sweep else None)
                drawn = True
        if not drawn:
            plt.close(fig)
            continue
        ax.set_xlabel(key)
        ax.set_ylabel("rms.total")
        ax.set_title(f"rms.total against {key}")
        if args.sweep and len(points) <= 12:
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"scatter_{safe(key)}.png"), dpi=100)
        plt.close(fig)

    rms_metrics = [m for m in metrics if m.startswith("rms.")]
    if len(args.sweep) == 1:
        key = args.sweep[0]
        for metric in rms_metrics:
            points = [(number(r[key]), number(r[metric])) for r in rows]
            points = [(x, y) for x, y in points if x is not None and y is not None]
            if not points:
                continue
            xs = sorted({x for x, _ in points})
            means = [sum(y for x, y in points if x == v) / sum(1 for x, _ in points if x == v) for v in xs]
            fig, ax = plt.subplots(figsize=(6, 4))
            ax.plot([x for x, _ in points], [y for _, y in points], ".", alpha=0.4, label="runs")
            ax.plot(xs, means, "-o", label="mean")
            ax.set_xlabel(key)
            ax.set_ylabel(metric)
            ax.legend()
            fig.tight_layout()
            fig.savefig(os.path.join(out, f"sweep_{safe(key)}_{safe(metric)}.png"), dpi=100)
            plt.close(fig)
    elif len(args.sweep) == 2:
        kx, ky = args.sweep
        xs = sorted({r[kx] for r in rows}, key=lambda t: (number(t) is None, number(t) or 0, t))
        ys = sorted({r[ky] for r in rows}, key=lambda t: (number(t) is None, number(t) or 0, t))
        for metric in rms_metrics:
            grid = [[math.nan] * len(xs) for _ in ys]
            for j, y in enumerate(ys):
                for i, x in enumerate(xs):
                    vals = [number(r[metric]) for r in rows if r[kx] == x and r[ky] == y]
                    vals = [v for v in vals if v is not None]
                    if vals:
                        grid[j][i] = sum(vals) / len(vals)
            fig, ax = plt.subplots(figsize=(6, 5))
            image = ax.imshow(grid, origin="lower", aspect="auto")
            ax.set_xticks(range(len(xs)), xs, rotation=45)
            ax.set_yticks(range(len(ys)), ys)
            ax.set_xlabel(kx)
            ax.set_ylabel(ky)
            fig.colorbar(image, ax=ax, label=f"mean {metric}")
            fig.tight_layout()
            fig.savefig(os.path.join(out, f"heatmap_{safe(metric)}.png"), dpi=100)
            plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
