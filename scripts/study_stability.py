#!/usr/bin/env python3
"""Co-simulation study of the INDI stability maps (issue 5; seed 000 Figs. 2-4).

For each map, the exact sampled-data analysis (`indisim analyze map`) is evaluated on a fine grid for
the boundary and on the simulation grid for the cell-by-cell comparison; every cell of the simulation
grid is flown with `indisim run config/scenarios/linear_siso.yaml --mode inprocess` (or, with
`--runner batch`, one `indisim batch` sweep per map) and classified stable or unstable from its
trace. The PNG draws the analytical stable region and its rho = 1 contour with the simulated cells
over it; DIR/summary.csv lists the agreement on the cells not adjacent to the boundary.

Classification criterion: the one of orchestrator/analysis/trace_classifier.hpp, repeated here
(this script cannot link the C++ library): unstable iff crashed, a non-finite error, or
max|x_ref - x| over the last quarter of the rows >= that over the quarter before, unless the last
envelope is <= 1e-9.

Usage: /usr/bin/python3 scripts/study_stability.py --indisim build/bin/indisim --out DIR
           [--points N] [--analysis-points M] [--maps fig2a,fig3b,...] [--runner run|batch]
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(REPO, "config", "scenarios", "linear_siso.yaml")
DURATION_S = 10.0  # as tests/analysis/stability_cosim_test.cpp: windows of 2.5 s

# name: (x axis spec, y axis spec, fixed assignments, title); axis spec AXIS:FIRST:LAST[:log]
MAPS = {
    "fig2a": ("period_s:0.005:0.2", "F:-10:30", [], "seed 000 Fig. 2a: T vs F"),
    "fig2b": ("period_s:0.005:0.2", "K_x:1:41", [], "seed 000 Fig. 2b: T vs K_x"),
    "fig2c": ("period_s:0.005:0.2", "K_u:1:100:log", [], "seed 000 Fig. 2c: T vs K_u"),
    "fig3a": ("period_s:0.005:0.2", "K_u:1:100:log", ["controller.derivative_unit_delay=true"],
              "seed 000 Fig. 3: derivative unit delay"),
    "fig3b": ("period_s:0.005:0.2", "K_u:1:100:log", ["controller.actuator_unit_delay=true"],
              "seed 000 Fig. 3: actuator unit delay"),
    "fig3c": ("period_s:0.005:0.2", "K_u:1:100:log",
              ["controller.actuator_unit_delay=true", "controller.derivative_unit_delay=true"],
              "seed 000 Fig. 3: both unit delays"),
    "fig4": ("period_s:0.005:0.2", "gamma:-1:3", [], "seed 000 Fig. 4: T vs gamma"),
}
COLUMNS = {"period_s": "controller.period_s", "F": "plant.F", "K_x": "controller.K_x",
           "K_u": "plant.actuator.K_u", "gamma": "gamma"}
LABELS = {"period_s": "T [s]", "F": "F [1/s]", "K_x": "K_x [1/s]", "K_u": "K_u [1/s]",
          "gamma": "gamma = G / G_hat [-]"}


def grid_option(spec, points):
    parts = spec.split(":")
    option = f"{parts[0]}:{parts[1]}:{parts[2]}:{points}"
    return option + (":log" if len(parts) > 3 else "")


def analyze(indisim, x_spec, y_spec, fixed, points, path):
    """Runs `indisim analyze map` and returns {(x, y): rho} and the ordered cells."""
    command = [indisim, "analyze", "map", "--x", grid_option(x_spec, points), "--y",
               grid_option(y_spec, points), "--out", path, "--no-plot"]
    for assignment in fixed:
        command += ["--set", assignment]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    return [(float(r[0]), float(r[1]), float(r[2])) for r in rows[1:]]


def assignment(axis, value):
    if axis == "gamma":
        if value == 0.0:
            raise ValueError("gamma = 0 (no control) has no G_hat_scale; choose another grid")
        return f"controller.G_hat_scale={repr(1.0 / value)}"
    return f"{COLUMNS[axis]}={repr(value)}"


def read_errors(trace_path):
    with open(trace_path, newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        truth, ref = header.index("x"), header.index("x_ref")
        return [float(row[ref]) - float(row[truth]) for row in reader if row]


def classify(errors, crashed):
    """trace_classifier.hpp's criterion with its defaults; returns True for stable."""
    if crashed or any(not math.isfinite(e) for e in errors):
        return False
    window = int(math.floor(0.25 * len(errors)))
    if window < 2:
        raise ValueError(f"trace of {len(errors)} rows is too short")
    previous = max(abs(e) for e in errors[-2 * window:-window])
    last = max(abs(e) for e in errors[-window:])
    return last <= 1e-9 or last < previous


def crashed_flag(summary_path):
    with open(summary_path) as handle:
        text = handle.read()
    if '"status": "completed"' not in text:
        raise RuntimeError(f"{summary_path}: run did not complete")
    return '"crashed": true' in text


def run_with_retry(command, attempts=3):
    """A run that failed (exit status 1: a component hung or died, DESIGN.md "CLI") or was killed
    by a signal (`--mode inprocess` segfaults intermittently, see docs/studies/stability.md) says
    nothing about stability; it is repeated. Any other failure stops the study."""
    for attempt in range(attempts):
        result = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                text=True)
        if result.returncode == 0:
            return
        if result.returncode not in (1, -11) or attempt == attempts - 1:
            sys.exit(f"study_stability.py: {' '.join(command)} exited with "
                     f"{result.returncode}: {result.stderr.strip()}")
        print(f"retrying after a failed run: {result.stderr.strip()}", file=sys.stderr)


def simulate_run(indisim, cells, x_axis, y_axis, fixed, scratch):
    verdicts = []
    for index, (x, y, _) in enumerate(cells):
        out = os.path.join(scratch, f"cell{index}")
        command = [indisim, "run", SCENARIO, "--mode", "inprocess", "--out", out,
                   "--set", f"duration_s={DURATION_S}", "--set", assignment(x_axis, x),
                   "--set", assignment(y_axis, y)]
        for item in fixed:
            command += ["--set", item]
        run_with_retry(command)
        verdicts.append(classify(read_errors(os.path.join(out, "trace.csv")),
                                 crashed_flag(os.path.join(out, "summary.json"))))
    return verdicts


def simulate_batch(indisim, cells, x_axis, y_axis, fixed, scratch, trace_pattern):
    """One `indisim batch` sweep (DESIGN.md "Batches"); run index = cell index (x slowest)."""
    xs = sorted(set(c[0] for c in cells))
    ys = sorted(set(c[1] for c in cells))
    values = {x_axis: xs, y_axis: ys}
    keys = {}
    for axis in (x_axis, y_axis):
        if axis == "gamma":
            keys["controller.G_hat_scale"] = [1.0 / v for v in values[axis]]
        else:
            keys[COLUMNS[axis]] = values[axis]
    fixed_map = {"duration_s": DURATION_S}
    for item in fixed:
        key, value = item.split("=", 1)
        fixed_map[key] = value
    batch = os.path.join(scratch, "batch.yaml")
    with open(batch, "w") as handle:
        handle.write(f"base: {SCENARIO}\n")
        handle.write("set: {" + ", ".join(f"{k}: {v}" for k, v in fixed_map.items()) + "}\n")
        handle.write("sweep: {" + ", ".join(
            f"{k}: [{', '.join(repr(v) for v in vs)}]" for k, vs in keys.items()) + "}\n")
    out = os.path.join(scratch, "batch")
    subprocess.run([indisim, "batch", batch, "--out", out, "--keep-traces", "all"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "results.csv"), newline="") as handle:
        rows = {int(r["run_id"]): r for r in csv.DictReader(handle)}
    verdicts = []
    for index in range(len(cells)):
        row = rows[index]
        trace = os.path.join(out, trace_pattern.format(run_id=index))
        verdicts.append(classify(read_errors(trace), row["crashed"] in ("1", "true")))
    return verdicts


def adjacent(cells_grid, i, j):
    stable = cells_grid[i][j]
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            a, b = i + di, j + dj
            if 0 <= a < len(cells_grid) and 0 <= b < len(cells_grid[0]) \
                    and cells_grid[a][b] != stable:
                return True
    return False


def agreement(cells, verdicts):
    """As compare_with_simulation(): agreement on the cells not adjacent to the boundary."""
    xs = sorted(set(c[0] for c in cells))
    ys = sorted(set(c[1] for c in cells))
    grid = [[False] * len(ys) for _ in xs]
    for x, y, rho in cells:
        grid[xs.index(x)][ys.index(y)] = rho < 1.0
    compared = agreeing = 0
    for (x, y, rho), simulated in zip(cells, verdicts):
        if adjacent(grid, xs.index(x), ys.index(y)):
            continue
        compared += 1
        agreeing += (rho < 1.0) == simulated
    return compared, agreeing


def plot(fine, cells, verdicts, x_axis, y_axis, title, path):
    xs = sorted(set(c[0] for c in fine))
    ys = sorted(set(c[1] for c in fine))
    rho = {(c[0], c[1]): c[2] for c in fine}
    grid = [[rho[(x, y)] if rho[(x, y)] == rho[(x, y)] else 10.0 for x in xs] for y in ys]
    stable = [[1.0 if v < 1.0 else 0.0 for v in row] for row in grid]
    figure, axes = plt.subplots(figsize=(6.4, 4.8))
    axes.contourf(xs, ys, stable, levels=[-0.5, 0.5, 1.5], colors=["#f4c7c3", "#c8e6c9"])
    axes.contour(xs, ys, grid, levels=[1.0], colors="black", linewidths=1.2)
    for (x, y, _), simulated in zip(cells, verdicts):
        if simulated:
            axes.plot(x, y, "o", color="#1b5e20", markersize=4)
        else:
            axes.plot(x, y, "x", color="#b71c1c", markersize=5)
    if y_axis == "K_u":
        axes.set_yscale("log")
    axes.set_xlabel(LABELS[x_axis])
    axes.set_ylabel(LABELS[y_axis])
    axes.set_title(title + "\nshaded: analysis (green stable), line: rho = 1; "
                   "o/x: co-simulation stable/unstable", fontsize=9)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


# Seed 003 section V on the Citation pitch-rate loop (config/scenarios/citation_pitch_rate.yaml:
# T = 10 ms, tau_a = 0.08 s unless ideal, +-30 deg, K_p = 10 unless set, q doublets every 10 s).
# Criterion, as tests/reference/citation_pitch_rate_test.cpp: unstable iff crashed or the elevator
# command still chatters 4 to 6 s after the first doublet, max |second difference of delta_e_cmd|
# over t in [10, 12) s >= 0.01 rad (an unstable loop is then in its saturated limit cycle, about
# 1 rad per step; a stable one has decayed to about 1e-7).
PITCH = os.path.join(REPO, "config", "scenarios", "citation_pitch_rate.yaml")
CHATTER_THRESHOLD = 0.01  # rad
IDEAL = ["plant.actuators.model=ideal"]
FIG7_LAMBDAS = [0.49, 0.50, 0.51]
FIG7_GAINS = {1.0: [0.490, 0.495, 0.500, 0.5025, 0.505, 0.510, 0.515],
              10.0: [0.500, 0.510, 0.515, 0.520, 0.525, 0.530, 0.535, 0.540]}
FIG8_RAMP = {"from": 0.05, "to": 0.09, "start_s": 0, "end_s": 60}
FIG8_SCAN = [0.056, 0.058, 0.060, 0.062, 0.063, 0.064, 0.065, 0.066, 0.068, 0.070, 0.072, 0.074,
             0.076]
FIG8D_LAMBDAS = [0.4, 1.0, 2.0]


def read_columns(trace_path, names):
    with open(trace_path, newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        indices = [header.index(n) for n in names]
        return list(zip(*[[float(row[i]) for i in indices] for row in reader if row]))


def fly_pitch(indisim, scratch, name, assignments):
    """One in-process run of the pitch-rate scenario; returns its trace columns and verdict."""
    out = os.path.join(scratch, name)
    command = [indisim, "run", PITCH, "--mode", "inprocess", "--out", out]
    # The wall-clock failure detection (no number depends on it) widened, as these runs share the
    # cores with builds and batches: at a load of 20 a 2.5 s heartbeat is missed.
    for item in assignments + [f"timeouts.{key}=30" for key in ("heartbeat_s", "step_s")]:
        command += ["--set", item]
    run_with_retry(command, attempts=5)
    t, q, q_ref, elevator, command_e = read_columns(
        os.path.join(out, "trace.csv"),
        ["t", "q_rad_s", "q_ref_rad_s", "delta_e_rad", "delta_e_cmd_rad"])
    chatter = max(abs(command_e[k] - 2 * command_e[k - 1] + command_e[k - 2])
                  for k in range(2, len(t)) if 10.0 <= t[k] < 12.0)
    crashed = crashed_flag(os.path.join(out, "summary.json"))
    rms = math.sqrt(sum((r - v) ** 2 for r, v in zip(q_ref, q)) / len(q))
    return {"t": t, "q": q, "q_ref": q_ref, "delta_e": elevator, "delta_e_cmd": command_e,
            "chatter": chatter, "crashed": crashed, "rms_q": rms,
            "stable": not crashed and chatter < CHATTER_THRESHOLD}


def margin_value(indisim, key, arguments):
    result = subprocess.run([indisim, "analyze", "margin"] + arguments, check=True,
                            capture_output=True, text=True)
    for line in result.stdout.splitlines():
        name, _, value = line.partition(":")
        if name.strip() == key:
            return float(value)
    raise RuntimeError(f"indisim analyze margin printed no {key}")


def sampled_actuator_bound(indisim, scratch, tau_a, k_p, period):
    """The exact sampled-data bound with a first-order actuator (F = 0), docs/analysis.md section 5:
    column lambda_sampled_kp=K of `analyze curves --figure closed-loop` at tau = T (its last row)."""
    path = os.path.join(scratch, "closed_loop.csv")
    subprocess.run([indisim, "analyze", "curves", "--figure", "closed-loop", "--tau-a", repr(tau_a),
                    "--k-p", repr(k_p), "--tau-max", repr(period), "--points", "11", "--out", path,
                    "--no-plot"], check=True, stdout=subprocess.DEVNULL)
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    column = next(i for i, name in enumerate(rows[0]) if name.startswith("lambda_sampled"))
    return float(rows[-1][column])


def seed003_runs(indisim, out):
    """Figs. 7 and 8 of seed 003 on the Citation; PNGs, CSVs of the scans and seed003.csv."""
    import plot_stability  # scripts/ is on sys.path: this script's own folder
    period, tau_a = 0.01, 0.08
    lines = [("case", "lambda", "K_p", "stable", "chatter_rad", "rms_q_rad_s", "crashed")]
    with tempfile.TemporaryDirectory(prefix="indisim-study-") as scratch:
        bounds = {k_p: margin_value(indisim, "lambda_sampled_ideal",
                                    ["--beta", "0", "--tau", repr(period), "--k-p", repr(k_p)])
                  for k_p in FIG7_GAINS}
        lambda_c = margin_value(indisim, "lambda_c_star", ["--beta", "0", "--tau", repr(period),
                                                          "--k-p", "10", "--tau-a", repr(tau_a)])
        sampled = sampled_actuator_bound(indisim, scratch, tau_a, 10.0, period)
        print(f"bounds: sampled ideal {bounds}, lambda_c* {lambda_c:.4f}, sampled tau_a "
              f"{sampled:.4f}", flush=True)

        fig7 = {}
        for lam in FIG7_LAMBDAS:
            run = fly_pitch(indisim, scratch, f"fig7_{lam}",
                            IDEAL + ["controller.K_p=1", f"controller.G_hat_scale={lam!r}"])
            fig7[lam] = run
            lines.append(("fig7", lam, 1.0, int(run["stable"]), run["chatter"], run["rms_q"],
                          int(run["crashed"])))
        scan7 = {}
        for k_p, lambdas in FIG7_GAINS.items():
            for lam in lambdas:
                run = fly_pitch(indisim, scratch, "scan7", IDEAL + [
                    "duration_s=16", f"controller.K_p={k_p!r}", f"controller.G_hat_scale={lam!r}"])
                scan7[(k_p, lam)] = run["stable"]
                lines.append(("fig7_scan", lam, k_p, int(run["stable"]), run["chatter"],
                              run["rms_q"], int(run["crashed"])))
        plot_stability.plot_seed003_fig7(fig7, scan7, bounds, os.path.join(out, "seed003_fig7.png"))

        ramp = "{" + ", ".join(f"{k}: {v}" for k, v in FIG8_RAMP.items()) + "}"
        fig8 = fly_pitch(indisim, scratch, "fig8_ramp", [f"controller.G_hat_scale_ramp={ramp}"])
        scan8 = {}
        for lam in FIG8_SCAN:
            run = fly_pitch(indisim, scratch, "scan8",
                            ["duration_s=16", f"controller.G_hat_scale={lam!r}"])
            scan8[lam] = run["stable"]
            lines.append(("fig8_scan", lam, 10.0, int(run["stable"]), run["chatter"],
                          run["rms_q"], int(run["crashed"])))
        fig8d = {}
        for lam in FIG8D_LAMBDAS:
            run = fly_pitch(indisim, scratch, f"fig8d_{lam}", [f"controller.G_hat_scale={lam!r}"])
            fig8d[lam] = run
            lines.append(("fig8d", lam, 10.0, int(run["stable"]), run["chatter"], run["rms_q"],
                          int(run["crashed"])))
        death = plot_stability.plot_seed003_fig8(fig8, FIG8_RAMP, scan8, fig8d, lambda_c, sampled,
                                                 os.path.join(out, "seed003_fig8.png"))
        lines.append(("fig8_ramp_oscillation_dies", death[1], 10.0, "", death[0], "", ""))
        print(f"fig8 ramp: the oscillation dies at t = {death[0]:.2f} s, lambda = "
              f"{death[1]:.4f}", flush=True)
    with open(os.path.join(out, "seed003.csv"), "w", newline="") as handle:
        csv.writer(handle).writerows(lines)
    for line in lines[1:]:
        print(",".join(str(v) for v in line), flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--indisim", required=True, help="path of the indisim executable")
    parser.add_argument("--out", required=True, help="directory for PNG, CSV and summary.csv")
    parser.add_argument("--points", type=int, default=12, help="simulated points per axis")
    parser.add_argument("--analysis-points", type=int, default=200, help="analysis points per axis")
    parser.add_argument("--maps", default=",".join(MAPS),
                        help="comma-separated subset of maps (empty: none)")
    parser.add_argument("--seed003", action="store_true",
                        help="also seed 003 section V (Figs. 7, 8) on the Citation pitch-rate loop")
    parser.add_argument("--runner", choices=["run", "batch"], default="run")
    parser.add_argument("--trace-pattern", default="traces/{run_id}/trace.csv",
                        help="batch runner: trace path below the batch DIR")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    summary = [("map", "simulated_cells", "compared", "agreeing", "fraction")]
    if args.seed003:
        seed003_runs(args.indisim, args.out)
    for name in filter(None, args.maps.split(",")):
        x_spec, y_spec, fixed, title = MAPS[name]
        x_axis, y_axis = x_spec.split(":")[0], y_spec.split(":")[0]
        with tempfile.TemporaryDirectory(prefix="indisim-study-") as scratch:
            fine = analyze(args.indisim, x_spec, y_spec, fixed, args.analysis_points,
                           os.path.join(args.out, f"{name}_analysis.csv"))
            cells = analyze(args.indisim, x_spec, y_spec, fixed, args.points,
                            os.path.join(scratch, "cells.csv"))
            if args.runner == "run":
                verdicts = simulate_run(args.indisim, cells, x_axis, y_axis, fixed, scratch)
            else:
                verdicts = simulate_batch(args.indisim, cells, x_axis, y_axis, fixed, scratch,
                                          args.trace_pattern)
        with open(os.path.join(args.out, f"{name}_simulated.csv"), "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow([COLUMNS[x_axis], COLUMNS[y_axis], "spectral_radius", "stable",
                             "simulated_stable"])
            for (x, y, rho), simulated in zip(cells, verdicts):
                writer.writerow([repr(x), repr(y), repr(rho), int(rho < 1.0), int(simulated)])
        compared, agreeing = agreement(cells, verdicts)
        fraction = agreeing / compared if compared else 1.0
        summary.append((name, len(cells), compared, agreeing, f"{fraction:.4f}"))
        plot(fine, cells, verdicts, x_axis, y_axis, title, os.path.join(args.out, f"{name}.png"))
        print(f"{name}: {agreeing}/{compared} cells away from the boundary agree ({fraction:.1%})",
              flush=True)
    with open(os.path.join(args.out, "summary.csv"), "w", newline="") as handle:
        csv.writer(handle).writerows(summary)


if __name__ == "__main__":
    sys.exit(main())
