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
import shutil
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
    """A run that failed (exit status 1: a component hung or died, docs/reference/cli.md) or was killed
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
    """One `indisim batch` sweep (docs/reference/batches.md); run index = cell index (x slowest)."""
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
# tau_a = 0.08 s unless ideal, +-30 deg, K_p = 10 unless set, q doublets every 10 s), flown with two
# implementations of eq. (51) (docs/analysis.md section 5):
#   sampled   the controller sampled at T = 10 ms with the latest samples (the scenario's default);
#   eq51      eq. (51) as written, u(t) = delta(t - tau) + G_hat^-1 (nu(t) - omega_dot(t - tau)),
#             evaluated at seed 003's 10 kHz simulation rate with tau = 10 ms held by delay lines.
# Criterion, as tests/reference/citation_pitch_rate_test.cpp: unstable iff crashed or the elevator
# command still chatters 4 to 6 s after the first doublet, max |c(t) - 2 c(t - 10 ms) + c(t - 20 ms)|
# over t in [10, 12) s >= 0.01 rad (an unstable loop is then in its saturated limit cycle, about
# 1 rad; a stable one has decayed to about 1e-7). At T = 10 ms this is the second difference per
# step; at 10 kHz the same 10 ms spacing, evaluated at every sample.
PITCH = os.path.join(REPO, "config", "scenarios", "citation_pitch_rate.yaml")
CHATTER_THRESHOLD = 0.01  # rad
CHATTER_SPACING_S = 0.01  # s
IDEAL = ["plant.actuators.model=ideal"]
IMPLEMENTATIONS = {
    "sampled": [],
    "eq51": ["controller.period_s=0.0001", "controller.feedback_delay_samples=100"],
}
IMPLEMENTATION_LABELS = {"sampled": "sampled at 100 Hz, latest samples",
                         "eq51": "eq. (51) at 10 kHz, feedback delayed by tau = 10 ms"}
FIG7_LAMBDAS = [0.49, 0.50, 0.51]
FIG7_GAIN = 10.0  # 1/s: seed 003 section V's K_p (stated with Fig. 8; Fig. 7 names none)
FIG7_GAINS = {1.0: [0.490, 0.495, 0.500, 0.5025, 0.505, 0.510, 0.515],
              10.0: [0.500, 0.510, 0.515, 0.520, 0.525, 0.530, 0.535, 0.540]}
# Seed 003 Fig. 8: "around 0.065 ... at the starting instance, which slowly increases", crossing
# lambda_c* = 0.0743 "at around t = 27 s": the straight line through those two points, for 60 s.
PAPER_LAMBDA_C = 0.0743
FIG8_RAMP = {"from": 0.065, "to": 0.065 + (PAPER_LAMBDA_C - 0.065) * 60 / 27, "start_s": 0,
             "end_s": 60}
FIG8_SCAN = {"sampled": [0.060, 0.062, 0.063, 0.064, 0.065, 0.066, 0.068],
             "eq51": [0.070, 0.072, 0.073, 0.074, 0.075, 0.076, 0.078]}
FIG8D_LAMBDAS = [0.4, 1.0, 2.0]
# Seed 003 with tau = 10 ms, tau_a = 0.08 s, K_p = 10, F = 0: where the INDI takes u_0 and how it
# forms omega_dot_0 (`indisim analyze boundary` settings; each on top of the 100 Hz loop).
VARIANTS = [
    ("u(t_k), (q(t_k) - q(t_k-1)) / T: the co-simulation's default", []),
    ("u(t_k), exact q_dot(t_k)", ["controller.derivative=exact"]),
    ("u(t_k-1), (q(t_k) - q(t_k-1)) / T (actuator unit delay)",
     ["controller.actuator_unit_delay=true"]),
    ("u(t_k), (q(t_k-1) - q(t_k-2)) / T (derivative unit delay)",
     ["controller.derivative_unit_delay=true"]),
    ("u(t_k-1), (q(t_k-1) - q(t_k-2)) / T (both one sample older)",
     ["controller.feedback_delay_samples=1"]),
    ("u(t_k-1), exact q_dot(t_k-1)", ["controller.feedback_delay_samples=1",
                                     "controller.derivative=exact"]),
    ("eq. (51) at 1 kHz: tau = 10 samples of 1 ms, exact q_dot",
     ["controller.period_s=0.001", "controller.feedback_delay_samples=10",
      "controller.derivative=exact"]),
    ("eq. (51) at 10 kHz: tau = 100 samples of 0.1 ms, exact q_dot",
     ["controller.period_s=0.0001", "controller.feedback_delay_samples=100",
      "controller.derivative=exact"]),
    ("eq. (51) at 10 kHz: tau = 100 samples, backward difference over 0.1 ms",
     ["controller.period_s=0.0001", "controller.feedback_delay_samples=100"]),
]
LOOP_003 = ["plant.F=[[0]]", "plant.actuator.K_u=12.5", "controller.K_x=10"]


def read_columns(trace_path, names):
    with open(trace_path, newline="") as handle:
        reader = csv.reader(handle)
        header = next(reader)
        indices = [header.index(n) for n in names]
        return list(zip(*[[float(row[i]) for i in indices] for row in reader if row]))


def fly_pitch(indisim, scratch, name, assignments):
    """One in-process run of the pitch-rate scenario; returns its trace columns (every 10 ms) and
    verdict."""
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
    lag = max(1, round(CHATTER_SPACING_S / (t[1] - t[0])))
    chatter = max(abs(command_e[k] - 2 * command_e[k - lag] + command_e[k - 2 * lag])
                  for k in range(2 * lag, len(t)) if 10.0 <= t[k] < 12.0)
    crashed = crashed_flag(os.path.join(out, "summary.json"))
    rms = math.sqrt(sum((r - v) ** 2 for r, v in zip(q_ref, q)) / len(q))
    keep = slice(None, None, lag)
    result = {"t": list(t[keep]), "q": list(q[keep]), "q_ref": list(q_ref[keep]),
              "delta_e": list(elevator[keep]), "delta_e_cmd": list(command_e[keep]),
              "chatter": chatter, "crashed": crashed, "rms_q": rms,
              "stable": not crashed and chatter < CHATTER_THRESHOLD}
    shutil.rmtree(out)
    return result


def analysis_value(indisim, subcommand, key, arguments):
    result = subprocess.run([indisim, "analyze", subcommand] + arguments, check=True,
                            capture_output=True, text=True)
    for line in result.stdout.splitlines():
        name, _, value = line.partition(":")
        if name.strip() == key:
            return float(value)
    raise RuntimeError(f"indisim analyze {subcommand} printed no {key}")


def margin_value(indisim, key, arguments):
    return analysis_value(indisim, "margin", key, arguments)


def boundary(indisim, assignments, low=0.01, high=1.0):
    arguments = ["--low", repr(low), "--high", repr(high)]
    for item in assignments:
        arguments += ["--set", item]
    return analysis_value(indisim, "boundary", "lambda_sampled", arguments)


def seed003_runs(indisim, out):
    """Figs. 2, 6, 7 and 8 of seed 003; PNGs, seed003.csv and the bounds of each implementation."""
    import plot_stability  # scripts/ is on sys.path: this script's own folder
    period, tau_a = 0.01, 0.08
    lines = [("case", "implementation", "lambda", "K_p", "stable", "chatter_rad", "rms_q_rad_s",
              "crashed")]
    facts = {"lambda_c_star": margin_value(indisim, "lambda_c_star", [
        "--beta", "0", "--tau", repr(period), "--k-p", "10", "--tau-a", repr(tau_a)]),
             "lambda_c_exact": margin_value(indisim, "lambda_c_exact", [
        "--beta", "0", "--tau", repr(period), "--k-p", "10", "--tau-a", repr(tau_a)])}
    variants = [(label, boundary(indisim, LOOP_003 + settings)) for label, settings in VARIANTS]
    facts["sampled"] = variants[0][1]
    facts["eq51"] = boundary(indisim, LOOP_003 + IMPLEMENTATIONS["eq51"])
    ideal_bounds = {}
    for name, settings in IMPLEMENTATIONS.items():
        for k_p in FIG7_GAINS:
            ideal_bounds[(name, k_p)] = boundary(
                indisim, ["plant.F=[[0]]", "plant.actuator.model=ideal", f"controller.K_x={k_p!r}"]
                + settings, low=0.3)
    print(f"bounds: {facts}, ideal {ideal_bounds}", flush=True)
    subprocess.run([indisim, "analyze", "curves", "--figure", "open-loop", "--r-max", "2", "--out",
                    os.path.join(out, "seed003_fig4.csv")], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([indisim, "analyze", "curves", "--figure", "closed-loop", "--tau-a", "0.05",
                    "--k-p", "0,5,10,20", "--out", os.path.join(out, "seed003_fig5.csv")],
                   check=True, stdout=subprocess.DEVNULL)
    r02 = ["--beta", "0", "--tau", "0.01", "--tau-a", "0.05"]
    facts["r02"] = {key: margin_value(indisim, key, r02)
                    for key in ("lambda_star", "lambda1_star", "lambda2_star")}
    plot_stability.plot_seed003_fig2(os.path.join(out, "seed003_fig2.png"))
    pole_facts = plot_stability.plot_seed003_fig6(period, tau_a, os.path.join(out, "seed003_fig6.png"))

    with tempfile.TemporaryDirectory(prefix="indisim-study-") as scratch:
        fig7 = {}
        for name, settings in IMPLEMENTATIONS.items():
            for lam in FIG7_LAMBDAS:
                run = fly_pitch(indisim, scratch, f"fig7_{name}_{lam}", IDEAL + settings + [
                    f"controller.K_p={FIG7_GAIN!r}", f"controller.G_hat_scale={lam!r}"])
                fig7[(name, lam)] = run
                lines.append(("fig7", name, lam, FIG7_GAIN, int(run["stable"]), run["chatter"],
                              run["rms_q"], int(run["crashed"])))
        scan7 = {}
        for k_p, lambdas in FIG7_GAINS.items():
            for lam in lambdas:
                run = fly_pitch(indisim, scratch, "scan7", IDEAL + [
                    "duration_s=16", f"controller.K_p={k_p!r}", f"controller.G_hat_scale={lam!r}"])
                scan7[(k_p, lam)] = run["stable"]
                lines.append(("fig7_scan", "sampled", lam, k_p, int(run["stable"]), run["chatter"],
                              run["rms_q"], int(run["crashed"])))
        plot_stability.plot_seed003_fig7(fig7, scan7, ideal_bounds, FIG7_GAIN,
                                         os.path.join(out, "seed003_fig7.png"))

        ramp = "{" + ", ".join(f"{k}: {v!r}" for k, v in FIG8_RAMP.items()) + "}"
        fig8, scan8, deaths = {}, {}, {}
        for name, settings in IMPLEMENTATIONS.items():
            fig8[name] = fly_pitch(indisim, scratch, f"fig8_ramp_{name}",
                                   settings + [f"controller.G_hat_scale_ramp={ramp}"])
            for lam in FIG8_SCAN[name]:
                run = fly_pitch(indisim, scratch, "scan8",
                                settings + ["duration_s=16", f"controller.G_hat_scale={lam!r}"])
                scan8[(name, lam)] = run["stable"]
                lines.append(("fig8_scan", name, lam, 10.0, int(run["stable"]), run["chatter"],
                              run["rms_q"], int(run["crashed"])))
        fig8d = {}
        for lam in FIG8D_LAMBDAS:
            run = fly_pitch(indisim, scratch, f"fig8d_{lam}", [f"controller.G_hat_scale={lam!r}"])
            fig8d[lam] = run
            lines.append(("fig8d", "sampled", lam, 10.0, int(run["stable"]), run["chatter"],
                          run["rms_q"], int(run["crashed"])))
        deaths = plot_stability.plot_seed003_fig8(fig8, FIG8_RAMP, scan8, fig8d, facts,
                                                  IMPLEMENTATION_LABELS,
                                                  os.path.join(out, "seed003_fig8.png"))
        for name, (t_death, lam_death) in deaths.items():
            lines.append(("fig8_ramp_oscillation_dies", name, lam_death, 10.0, "", t_death, "", ""))
            print(f"fig8 ramp ({name}): the oscillation dies at t = {t_death:.2f} s, lambda = "
                  f"{lam_death:.4f}", flush=True)
    with open(os.path.join(out, "seed003.csv"), "w", newline="") as handle:
        csv.writer(handle).writerows(lines)
    for line in lines[1:]:
        print(",".join(str(v) for v in line), flush=True)
    return {"facts": facts, "variants": variants, "ideal_bounds": ideal_bounds, "fig7": fig7,
            "scan7": scan7, "fig8": fig8, "scan8": scan8, "deaths": deaths, "fig8d": fig8d,
            "poles": pole_facts}


MAP_ROWS = {
    "fig2a": "Fig. 2a T × F (F −10…30)", "fig2b": "Fig. 2b T × K_x (K_x 1…41)",
    "fig2c": "Fig. 2c T × K_u (K_u 1…100, log)", "fig3a": "Fig. 3 derivative unit delay",
    "fig3b": "Fig. 3 actuator unit delay", "fig3c": "Fig. 3 both unit delays",
    "fig4": "Fig. 4 T × γ (γ −1…3)",
}


def write_document(path, out, summary, seed003):
    """docs/studies/stability.md from the runs: the map agreement of `summary` and the seed 003
    results; the PNGs of OUT are copied next to it (stability/)."""
    figures = os.path.join(os.path.dirname(path), "stability")
    os.makedirs(figures, exist_ok=True)
    for name in os.listdir(out):
        if name.endswith(".png"):
            shutil.copy(os.path.join(out, name), os.path.join(figures, name))
    agreement = ["| map | cells not adjacent to the boundary | agreeing | all cells agreeing |",
                 "| --- | --- | --- | --- |"]
    for name, simulated, compared, agreeing, _ in summary[1:]:
        with open(os.path.join(out, f"{name}_simulated.csv"), newline="") as handle:
            rows = list(csv.DictReader(handle))
        every = sum(r["stable"] == r["simulated_stable"] for r in rows)
        agreement.append(f"| {MAP_ROWS[name]} | {compared} | {agreeing} "
                         f"({100 * agreeing / max(compared, 1):.0f} %) | {every} of {simulated} |")
    facts = seed003["facts"]
    variants = "\n".join(f"| {label} | {bound:.4f} |" for label, bound in seed003["variants"])
    fig7 = seed003["fig7"]
    ideal = seed003["ideal_bounds"]

    def verdict(run):
        if run["stable"]:
            return "stable"
        return ("unstable, saturated" if run["chatter"] >= 1.0 else
                "sustained oscillation, not saturated")

    fig7_rows = "\n".join(
        f"| {lam} | {verdict(fig7[('sampled', lam)])} (chatter {fig7[('sampled', lam)]['chatter']:.2g}"
        f" rad) | {verdict(fig7[('eq51', lam)])} (chatter {fig7[('eq51', lam)]['chatter']:.2g} rad) |"
        for lam in FIG7_LAMBDAS)
    scan8 = seed003["scan8"]

    def scan_text(name):
        unstable = [lam for (n, lam), stable in sorted(scan8.items()) if n == name and not stable]
        stable = [lam for (n, lam), stable in sorted(scan8.items()) if n == name and stable]
        return (f"unstable up to {max(unstable):g}, stable from {min(stable):g}"
                if unstable and stable else "see seed003.csv")

    deaths = seed003["deaths"]
    poles = seed003["poles"]
    fig8d = seed003["fig8d"]
    r02 = facts["r02"]
    death_sampled = ("never oscillates (stable from t = 0)" if deaths["sampled"][0] == 0 else
                     f"oscillates until t = {deaths['sampled'][0]:.1f} s (lambda_2 = "
                     f"{deaths['sampled'][1]:.4f})")
    text = f"""# Study: the stability analysis checked by co-simulation

<!-- Written by scripts/study_stability.py from its runs; edit the script, not this file. -->

The exact sampled-data analysis of seed 000's Fig. 1 loop (`indisim analyze`, docs/analysis.md) is
compared with what the co-simulation of the same loop does: `indisim run
config/scenarios/linear_siso.yaml --mode inprocess` (plant integrated by CVODE between control
instants with the command held, the INDI controller of controller/linear/linear_indi.hpp sampling at
`controller.period_s`), one run per grid cell, each run classified stable or unstable from its
trace. Seed 003's results are checked on the same analysis and on the nonlinear Citation.

Reproduce (this file and its figures; PNG, CSV and `summary.csv` also in DIR):

```
/usr/bin/python3 scripts/study_stability.py --indisim build/bin/indisim --out DIR --points 8 --analysis-points 160 --seed003 --document docs/studies/stability.md
```

`--runner batch` makes the script run each map as one `indisim batch` sweep instead (run index = cell
index; `--trace-pattern` says where the batch keeps traces).

## Classification criterion

`orchestrator/analysis/trace_classifier.hpp` (and, repeated, the script): a run is **unstable** iff
it crashed (`summary.json` `crashed`: non-finite or outside `plant.envelope.x_max = 1000`), a tracking
error is not finite, or the tracking-error envelope `max |x_ref − x|` over the last quarter of the
rows is at least that over the quarter before (growth ratio 1), unless the last envelope is below
1e-9 (converged to rounding). Why: the loop is linear and the reference a step, so after the
transient the error is a sum of modes ρᵢᵏ and the envelope over N rows changes by about ρᴺ; the
threshold 1 sits on the boundary itself, so only cells with |ρ − 1| ≲ 1/N can be misjudged, and
those are boundary-adjacent cells, which the 95 % criterion leaves out. Runs last 10 s.

## Seed 000 Figs. 2-4: maps

Fixed values are seed 000's (F = 2, K_u = 13, K_x = 7, T = 10 ms, G = Ĝ = 1). Shading: the analysis
on a fine grid (green stable), black line ρ = 1; markers: co-simulated cells (o stable, x unstable).
T from 5 ms to 0.2 s.

{chr(10).join(agreement)}

The co-simulation is the sampled-data loop the analysis models (same integer-ns period, ZOH, no
computational delay), so it follows that boundary and not a continuous-delay one.

| figure | PNG | what matches the paper | what does not, why |
| --- | --- | --- | --- |
| Fig. 2a T × F | ![](stability/fig2a.png) | the largest stable F falls as T grows ("smaller sampling time can control systems with less natural stability") | — |
| Fig. 2b T × K_x | ![](stability/fig2b.png) | higher K_x shrinks the stable region | K_x = 0 left out (marginal integrator, ρ = 1) |
| Fig. 2c T × K_u | ![](stability/fig2c.png) | lower K_u shrinks the stable region; unstable for K_u < F = 2 at every T (continuous-time limit) | — |
| Fig. 3 derivative delay | ![](stability/fig3a.png) | worst variant (smallest region) | — |
| Fig. 3 actuator delay | ![](stability/fig3b.png) | smaller region than baseline | — |
| Fig. 3 both delays | ![](stability/fig3c.png) | close to the baseline: equal delays keep the synchronisation | — |
| Fig. 4 T × γ | ![](stability/fig4.png) | stable over a wide γ range for small T, unstable for low and negative γ | γ = 0 (no control) is not a grid point: not expressible as `G_hat_scale` |

The paper's images are not in the seed text (captions and discussion only), so "matches" is against
its statements; docs/analysis.md section 2 gives the analytical numbers.

## Seed 003 sections III-IV: analysis

![](stability/seed003_fig2.png) ![](stability/seed003_fig6.png)

Fig. 2 (β = 1, λ = 1.1, τ = 0.2 ms): H(s) of eq. (16) and its Padé form H*(s) of eq. (18) are close
to unit gain with small phase below 1000 rad/s and agree there, as the paper says (the phase reaches
about 1 deg at 1000 rad/s). Eq. (17): in the sampled loop without actuator dynamics the derivative's
step response settles exactly at 1/(1 − τλβ) (`IndiLoop.StepResponseOfTheDerivativeSettlesAtEq17`),
and its pole at τ = 1/(λβ) is Proposition 1's margin. Fig. 6 (τ = 10 ms, τ_a = 0.08 s): the poles of
H1*(s) of eq. (41) at λ = 1 are {poles['poles_at_1'][0].real:.1f} and
{poles['poles_at_1'][1].real:.1f} 1/s (−1/τ_a and −2/τ, the paper's), they meet on the real axis at
λ = {poles['meet']:.4f} and cross into the right half plane at λ1* = {poles['lambda_1']:.4f}, as the
paper describes. The MIMO case of section III.C and eq. (35): a coupled mismatch ĜG⁻¹ = MΛM⁻¹ with
non-diagonal G decouples in the exact sampled loop into the SISO loops of its eigenvalues; the MIMO
spectral radius is the larger of theirs (`IndiLoop.CoupledMismatchDecouplesIntoTheLoopsOfItsEigenvalues`).

![](stability/seed003_fig4.png) ![](stability/seed003_fig5.png)

`indisim analyze curves --figure open-loop --r-max 2` and `--figure closed-loop --tau-a 0.05 --k-p
0,5,10,20`. Fig. 4, at r = 0.2: λ* = {r02['lambda_star']:.5f}, λ2* = {r02['lambda2_star']:.5f},
λ1* = {r02['lambda1_star']:.5f}. The paper states only "λ* ≈ 0.1" at r = 0.2 (its Fig. 4 is not in the
seed text), which λ* and λ2* match; λ1* lies below both, as the figure's ordering implies. Fig. 5:
λc* (corrected eq. (47), docs/analysis.md section 4) rises with τ and with k_p: matches the paper's
shape. Dashed: the exact sampled-data boundary of the same loop with T = τ.

## Seed 003 section V: which implementation the paper flew

The paper's boundaries (Fig. 7: λ = 0.5 at any K_p; Fig. 8: λc* ≈ 0.0743 at τ = 10 ms, τ_a = 0.08 s,
K_p = 10) are those of its continuous-delay model, in which the controller applies
u(t) = δ(t − τ) + Ĝ⁻¹(ν(t) − ω̇(t − τ)) (eq. (51)) with τ the sampling period. A controller sampled at
τ with a zero-order hold is a different loop, and its boundary depends on where it takes u_0 and how
it forms ω̇_0. Exact boundaries (`indisim analyze boundary`, F = 0, τ_a = 0.08 s, K_p = 10,
T = 10 ms unless said; continuous delay: eq. (45) exact {facts['lambda_c_exact']:.4f}, its Padé
estimate λc* {facts['lambda_c_star']:.4f}, the paper's 0.0743):

| implementation (u_0, ω̇_0) | boundary |
|---|---|
{variants}

No implementation sampled at 100 Hz comes near 0.0743; eq. (51) evaluated at seed 003's 10 kHz
simulation rate with its delay τ = 10 ms held in delay lines does (and approaches eq. (45)'s exact
root as the rate grows, `SampledBoundary.FinelySampledDelayedFeedbackTendsToContinuousDelayBound`).
The paper's text supports it: eq. (51) is written with the delayed measurements δ(t − τ), ω̇(t − τ),
"the simulation frequency is 10 kHz", and eq. (9) defines the sampling time as that delay. Its
"sampled at 100 Hz" is then the delay, not a hold. The co-simulation flies both: the scenario's
controller sampled at 100 Hz (`config/scenarios/citation_pitch_rate.yaml`), and eq. (51) at 10 kHz
(`--set controller.period_s=0.0001 --set controller.feedback_delay_samples=100`), the implementation
the study adopts for seed 003 section V.

### Fig. 7: no actuator dynamics, K_p = {FIG7_GAIN:g}

![](stability/seed003_fig7.png)

Seed 003 gives K_p = 10 for section V's runs (with Fig. 8) and none for Fig. 7. Exact boundaries:
sampled at 100 Hz {ideal[('sampled', FIG7_GAIN)]:.4f} (0.5 + K_p T/4; {ideal[('sampled', 1.0)]:.4f} at
K_p = 1), eq. (51) at 10 kHz {ideal[('eq51', FIG7_GAIN)]:.5f} ({ideal[('eq51', 1.0)]:.5f} at K_p = 1).
Each λ is its own 60 s run from trim (the paper switches λ inside one run):

| λ_2 | sampled at 100 Hz | eq. (51) at 10 kHz |
|---|---|---|
{fig7_rows}

The paper's statement (0.49 unstable with saturated elevators, 0.50 marginal with sustained but
unsaturated oscillation, 0.51 stable) holds for eq. (51) at K_p = 10; for the 100 Hz sampled loop it
holds only for K_p < 4 (boundary 0.5 + K_p T/4 below 0.51), where 0.50 is nevertheless slowly unstable
(the scan panel: K_p = 1 and 10).

### Fig. 8: τ_a = 0.08 s, K_p = 10, λ rising

![](stability/seed003_fig8.png)

The ramp is the paper's: λ_2 = 0.065 at 0 s, rising through λc* = 0.0743 at 27 s ("at around
t = 27 s, λ2 intersects with λc*"). Eq. (51) at 10 kHz oscillates (the command chattering, the
surfaces oscillating a few degrees behind the 0.08 s lag, q with them) until t =
{deaths['eq51'][0]:.1f} s (λ_2 = {deaths['eq51'][1]:.4f}, the end of the last 0.5 s window with chatter,
`oscillation_death()` in scripts/plot_stability.py), {deaths['eq51'][0] - 27:.1f} s after the paper's
27 s, against its exact boundary {facts['eq51']:.4f}; the loop sampled at 100 Hz {death_sampled}:
λ = 0.065 is already above its boundary {facts['sampled']:.4f}, so it cannot show the paper's Fig. 8.
Constant-λ runs (16 s, panel d): eq. (51) at 10 kHz {scan_text('eq51')}; sampled at 100 Hz
{scan_text('sampled')}. Tests: `SeedThreeFig8.EquationFiftyOneTurnsStableNearThePapersBound`,
`SeedThreeFig8.FirstOrderActuatorsFollowTheSampledBoundaryNotLambdaCStar`.

### Fig. 8d: constant mismatch

τ_a = 0.08 s, K_p = 10, 60 s, sampled at 100 Hz: rms q {fig8d[0.4]['rms_q']:.5f} rad/s at λ = 0.4,
{fig8d[1.0]['rms_q']:.5f} at λ = 1, {fig8d[2.0]['rms_q']:.5f} at λ = 2: the underestimated Ĝ tracks
best and the overestimate worst, as in the paper (section IV.C: λ < 1 moves the dominant pole of H1*
away from the imaginary axis).

Reproduce only seed 003 (about 40 runs, a few minutes):

```
/usr/bin/python3 scripts/study_stability.py --indisim build/bin/indisim --out DIR --maps "" --seed003
```

## Running under load

At a load average of about 20 on the 2 cores runs can fail on the wall-clock failure detection
("did not become ready", heartbeat), which says nothing about stability: the study script and the
reference tests widen `timeouts.*` and repeat such runs.
"""
    with open(path, "w") as handle:
        handle.write(text)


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
    parser.add_argument("--document", help="write this markdown file (docs/studies/stability.md) "
                        "from the runs; needs every map and --seed003")
    parser.add_argument("--trace-pattern", default="traces/{run_id}/trace.csv",
                        help="batch runner: trace path below the batch DIR")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    summary = [("map", "simulated_cells", "compared", "agreeing", "fraction")]
    seed003 = seed003_runs(args.indisim, args.out) if args.seed003 else None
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
    if args.document:
        if seed003 is None or len(summary) != len(MAPS) + 1:
            sys.exit("--document needs every map and --seed003")
        write_document(args.document, args.out, summary, seed003)


if __name__ == "__main__":
    sys.exit(main())
