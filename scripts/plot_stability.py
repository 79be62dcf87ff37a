#!/usr/bin/env python3
"""Draws a CSV written by `indisim analyze map` or `indisim analyze curves` as a PNG.

Usage: plot_stability.py CSV PNG [--title TITLE]

Also the figures of seed 003 section V on the Citation (plot_seed003_fig7, plot_seed003_fig8),
called by scripts/study_stability.py with the runs it flew.

A map CSV (columns: <x key>,<y key>,spectral_radius,stable) becomes a stable/unstable region plot
with the spectral-radius-one contour, like seed 000 Figs. 2-4. A curve CSV (first column the
abscissa, the others series) becomes a line plot, like seed 003 Figs. 4 and 5; series named
lambda_sampled_* are dashed and share the colour of the lambda_c_* series of the same k_p.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

UNITS = {
    "controller.period_s": "T [s]",
    "plant.F": "F [1/s]",
    "controller.K_x": "K_x [1/s]",
    "plant.actuator.K_u": "K_u [1/s]",
    "controller.G_hat_scale": "lambda = G_hat_scale [-]",
    "gamma": "gamma = G / G_hat [-]",
    "r": "r = tau / tau_a [-]",
    "tau_s": "tau [s]",
}


def read_table(path):
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    if len(rows) < 2:
        sys.exit(f"plot_stability.py: {path} has no data rows")
    header, data = rows[0], rows[1:]
    columns = {name: [float(row[i]) for row in data] for i, name in enumerate(header)}
    return header, columns


def is_geometric(values):
    unique = sorted(set(values))
    if len(unique) < 3 or unique[0] <= 0:
        return False
    ratios = [b / a for a, b in zip(unique, unique[1:])]
    return max(ratios) - min(ratios) < 1e-6 * max(ratios) and ratios[0] > 1.0 + 1e-9


def plot_map(header, columns, axes):
    x_name, y_name = header[0], header[1]
    xs = sorted(set(columns[x_name]))
    ys = sorted(set(columns[y_name]))
    radius = {}
    for x, y, rho in zip(columns[x_name], columns[y_name], columns["spectral_radius"]):
        radius[(x, y)] = rho
    # Rows of the grid are y values, columns x values; NaN (non-finite loop) counts as unstable.
    grid = [[radius.get((x, y), math.nan) for x in xs] for y in ys]
    stable = [[1.0 if (v == v and v < 1.0) else 0.0 for v in row] for row in grid]
    axes.pcolormesh(xs, ys, stable, shading="nearest", cmap="RdYlGn", vmin=-0.5, vmax=1.5)
    if len(xs) > 1 and len(ys) > 1:
        finite = [[v if v == v else 1e300 for v in row] for row in grid]
        axes.contour(xs, ys, finite, levels=[1.0], colors="black", linewidths=1.2)
    if is_geometric(xs):
        axes.set_xscale("log")
    if is_geometric(ys):
        axes.set_yscale("log")
    axes.set_xlabel(UNITS.get(x_name, x_name))
    axes.set_ylabel(UNITS.get(y_name, y_name))
    axes.text(0.02, 0.02, "green: stable (spectral radius < 1); black: radius = 1",
              transform=axes.transAxes, fontsize=8, backgroundcolor="white")


def plot_curves(header, columns, axes):
    x_name = header[0]
    colours = {}
    for name in header[1:]:
        key = name.split("=", 1)[1] if "=" in name else name
        dashed = name.startswith("lambda_sampled")
        colour = colours.get(key)
        points = [(x, y) for x, y in zip(columns[x_name], columns[name]) if y == y]
        if not points:
            continue
        line, = axes.plot([p[0] for p in points], [p[1] for p in points],
                          linestyle="--" if dashed else "-", color=colour, label=name)
        colours.setdefault(key, line.get_color())
    axes.set_xlabel(UNITS.get(x_name, x_name))
    axes.set_ylabel("lower bound on lambda [-]")
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize=8)


DEGREE = math.pi / 180.0


def plot_seed003_fig7(runs, scan, bounds, path):
    """runs: lambda -> run (ideal actuators, K_p = 1); scan: (K_p, lambda) -> stable; bounds:
    K_p -> exact sampled boundary. Panels: (a) elevator, (b) q, one colour per lambda (the paper
    switches lambda inside one run; here each lambda is its own run from trim), (c) the scan."""
    figure, axes = plt.subplots(3, 1, figsize=(7.6, 9.0))
    for (lam, run), shade in zip(sorted(runs.items()), ["#b71c1c", "#ef6c00", "#1b5e20"]):
        verdict = "stable" if run["stable"] else "unstable"
        label = f"lambda_2 = {lam}: {verdict}, rms q {run['rms_q']:.3g} rad/s"
        axes[0].plot(run["t"], [v / DEGREE for v in run["delta_e"]], color=shade, linewidth=0.6,
                     label=label)
        axes[1].plot(run["t"], run["q"], color=shade, linewidth=0.6, label=label)
    reference = next(iter(runs.values()))
    axes[1].plot(reference["t"], reference["q_ref"], "k--", linewidth=0.8, label="q_ref")
    axes[0].set_ylabel("delta_e [deg]")
    axes[1].set_ylabel("q [rad/s]")
    axes[1].set_ylim(-0.3, 0.3)
    axes[1].set_xlabel("t [s]")
    axes[0].set_title("seed 003 Fig. 7 on the Citation: no actuator dynamics, K_p = 1, T = 10 ms",
                      fontsize=9)
    for panel in axes[:2]:
        panel.legend(fontsize=7, loc="upper right")
    for row, (k_p, boundary) in enumerate(sorted(bounds.items())):
        for (gain, lam), stable in sorted(scan.items()):
            if gain != k_p:
                continue
            axes[2].plot(lam, row, "o" if stable else "x", color="#1b5e20" if stable else "#b71c1c",
                         markersize=6)
        axes[2].plot([boundary, boundary], [row - 0.3, row + 0.3], color="black", linewidth=1.5)
        axes[2].text(boundary, row + 0.33, f"sampled 0.5 + K_p T/4 = {boundary:.4f}", fontsize=7,
                     ha="center")
    axes[2].axvline(0.5, color="#1565c0", linestyle="--", linewidth=1,
                    label="Prop. 2 (continuous delay): 0.5")
    axes[2].set_yticks(range(len(bounds)))
    axes[2].set_yticklabels([f"K_p = {k:g}" for k in sorted(bounds)])
    axes[2].set_ylim(-0.6, len(bounds) - 0.3)
    axes[2].set_xlabel("lambda_2 = G_hat / G [-]   (o stable, x unstable in co-simulation, 16 s)")
    axes[2].legend(fontsize=7, loc="lower right")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def ramp_lambda(ramp, t):
    if t >= ramp["end_s"]:
        return ramp["to"]
    if t <= ramp["start_s"]:
        return ramp["from"]
    return ramp["from"] + (ramp["to"] - ramp["from"]) * (t - ramp["start_s"]) / (
        ramp["end_s"] - ramp["start_s"])


def oscillation_death(run, threshold, window_s=0.5, settle_s=2.0):
    """End of the last `window_s` window, outside the `settle_s` after each reference edge, in which
    max |second difference of delta_e_cmd| >= threshold: where the limit cycle stops (the edges
    excite short transients that a stable loop damps within settle_s)."""
    t, command, q_ref = run["t"], run["delta_e_cmd"], run["q_ref"]
    edges = [t[k] for k in range(1, len(t)) if q_ref[k] != q_ref[k - 1]]
    period = t[1] - t[0]
    per_window = int(round(window_s / period))
    last_end = 0.0
    for start in range(2, len(t) - per_window, per_window):
        begin, end = t[start], t[start] + window_s
        if any(edge <= end and begin < edge + settle_s for edge in edges):
            continue
        chatter = max(abs(command[k] - 2 * command[k - 1] + command[k - 2])
                      for k in range(start, start + per_window))
        if chatter >= threshold:
            last_end = end
    return last_end


def plot_seed003_fig8(ramp_run, ramp, scan, constant_runs, lambda_c, sampled, path,
                      threshold=0.01):
    """(a) lambda(t) of the ramp with both bounds, (b) elevator, (c) q of the ramp run, (d) the
    constant-lambda scan, (e) q for lambda 0.4, 1, 2 over one doublet (Fig. 8d). Returns
    (t, lambda) where the ramp run's oscillation dies."""
    t = ramp_run["t"]
    lambdas = [ramp_lambda(ramp, v) for v in t]
    death_t = oscillation_death(ramp_run, threshold)
    death = (death_t, ramp_lambda(ramp, death_t))
    figure, axes = plt.subplots(5, 1, figsize=(7.6, 13.0))
    axes[0].plot(t, lambdas, color="black", linewidth=1, label="lambda_2(t) (G_hat_scale_ramp)")
    axes[0].axhline(lambda_c, color="#1565c0", linestyle="--", linewidth=1,
                    label=f"lambda_c* (continuous delay, eq. 47 corrected) = {lambda_c:.4f}")
    axes[0].axhline(sampled, color="#2e7d32", linestyle="-.", linewidth=1,
                    label=f"exact sampled-data bound = {sampled:.4f}")
    axes[0].set_ylabel("lambda_2 [-]")
    axes[0].set_title("seed 003 Fig. 8 on the Citation: tau_a = 0.08 s, K_p = 10, T = 10 ms",
                      fontsize=9)
    axes[1].plot(t, [v / DEGREE for v in ramp_run["delta_e_cmd"]], color="#9e9e9e", linewidth=0.4,
                 label="delta_e command (clipped to +-30 deg by the plant)")
    axes[1].plot(t, [v / DEGREE for v in ramp_run["delta_e"]], color="#b71c1c", linewidth=0.6,
                 label="delta_e")
    axes[1].set_ylim(-40, 40)
    axes[1].set_ylabel("delta_e [deg]")
    axes[2].plot(t, ramp_run["q"], color="#b71c1c", linewidth=0.6, label="q")
    axes[2].plot(t, ramp_run["q_ref"], "k--", linewidth=0.8, label="q_ref")
    axes[2].set_ylabel("q [rad/s]")
    axes[2].set_xlabel("t [s]")
    for panel in axes[:3]:
        panel.axvline(death[0], color="#2e7d32", linewidth=0.8)
        panel.legend(fontsize=7, loc="upper right")
    axes[2].text(death[0], min(ramp_run["q_ref"]), f" oscillation dies: t = {death[0]:.1f} s, "
                 f"lambda_2 = {death[1]:.4f}", fontsize=7, color="#2e7d32")
    for lam, stable in sorted(scan.items()):
        axes[3].plot(lam, 0, "o" if stable else "x", color="#1b5e20" if stable else "#b71c1c",
                     markersize=6)
    axes[3].axvline(lambda_c, color="#1565c0", linestyle="--", linewidth=1, label="lambda_c*")
    axes[3].axvline(sampled, color="#2e7d32", linestyle="-.", linewidth=1,
                    label="exact sampled-data bound")
    axes[3].set_yticks([])
    axes[3].set_xlabel("constant lambda_2 [-]   (o stable, x unstable in co-simulation, 16 s)")
    axes[3].legend(fontsize=7)
    for (lam, run), colour in zip(sorted(constant_runs.items()), ["#1b5e20", "#1565c0", "#b71c1c"]):
        shown = [k for k, v in enumerate(run["t"]) if 1.5 <= v <= 8.0]
        axes[4].plot([run["t"][k] for k in shown], [run["q"][k] for k in shown], color=colour,
                     linewidth=0.9, label=f"lambda_2 = {lam:g}: rms q {run['rms_q']:.4g} rad/s "
                     "(60 s)")
    reference = next(iter(constant_runs.values()))
    shown = [k for k, v in enumerate(reference["t"]) if 1.5 <= v <= 8.0]
    axes[4].plot([reference["t"][k] for k in shown], [reference["q_ref"][k] for k in shown], "k--",
                 linewidth=0.8, label="q_ref")
    axes[4].set_xlabel("t [s]")
    axes[4].set_ylabel("q [rad/s]")
    axes[4].set_title("Fig. 8d: constant mismatch, first doublet", fontsize=9)
    axes[4].legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return death


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("png")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    header, columns = read_table(args.csv)
    figure, axes = plt.subplots(figsize=(6.4, 4.8), dpi=120)
    if "spectral_radius" in columns:
        plot_map(header, columns, axes)
    else:
        plot_curves(header, columns, axes)
    axes.set_title(args.title, fontsize=9)
    figure.tight_layout()
    figure.savefig(args.png)


if __name__ == "__main__":
    main()
