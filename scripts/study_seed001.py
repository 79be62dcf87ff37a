#!/usr/bin/python3
"""Seed 001 on the Bebop 2: runs config/studies/seed001_*.yaml and draws docs/studies/seed001/.

Seed 001: Sun, Wang, Chu & de Visser, "Incremental nonlinear fault-tolerant control of a quadrotor
with complete loss of two opposing rotors". Each batch file goes to
`indisim batch FILE --out OUT/<stem> --keep-traces all|none` (continued with --resume when its store
exists); Fig. 12's scenario swaps controllers mid-run, which batch lanes do not support, so it is
two `indisim run`s (OUT/seed001_fig12/<aerodynamic model>). From the result stores and the kept
traces it draws

  fig7_chi_region.png   Proposition 1: Re(lambda(A1)) and r_B against |chi| (Table I), the derived
                        and the printed A1, the transmission zeros of the linearised model, and the
                        co-simulated outcome of every |chi| on both aerodynamic models;
  fig8_chi_steps.png    y2, eta1 and u1 - u2 for |chi| = 70, 105, 140 deg;
  fig12_chi_change.png  eta1 with |chi| changed from 90 to 180 deg at t = 5 s;
  fig13_trajectory.png  the set points A to G in 5 m/s of wind, INDI and LQR;
  table3_max_wind.png   the wind at the loss of control for Table III's gains, beside the paper's;

and writes every number it reports to docs/studies/seed001/numbers.md.

eta1 and y2 are projections of the desired thrust direction n_d (eqs. (24), (32), (48)), which the
trace does not hold: they are recomputed from the trace's measured columns with the controller's
position loop (eq. (23), rectangle-rule integral, derivative on the measured velocity), and checked
against the controller's own final eta1 in each kept summary.json.

    /usr/bin/python3 scripts/study_seed001.py [--indisim build/bin/indisim] [--out build/study-seed001]
        [--lanes N] [--runs-per-lane R] [--domain N] [--plot-only]
"""
import argparse
import csv
import json
import math
import pathlib
import subprocess

import numpy as np

REPO = pathlib.Path(__file__).resolve().parent.parent
DOCS = REPO / "docs" / "studies" / "seed001"
TRACED = {"seed001_chi_sweep", "seed001_fig8", "seed001_fig13"}
# Fig. 12 swaps to a standby controller mid-run, which batch lanes do not start: `indisim run`.
CHI_CHANGE = REPO / "config" / "scenarios" / "bebop_chi_change.yaml"
MODELS = ("sun_de_visser", "simple")

# Seed 001 Table I (config/vehicles/bebop2.yaml) and the public simulation's gravity.
IX, IY, IZ, IP = 1.45e-3, 1.26e-3, 2.52e-3, 8.0e-6
MASS, KAPPA, ARM, BETA = 0.410, 1.90e-6, 0.145, math.radians(52.6)
GAMMA, SIGMA, G = 1.5e-3, 0.01, 9.8124
# Table II outer loop.
K_P, K_I, K_D = 1.0, 0.1, 1.0
PERIOD = 0.002

# Seed 001 Table III (wind-tunnel flights).
PAPER_INDI = {(5, 1): 7.8, (10, 2): 8.3, (50, 30): 8.8, (100, 30): 8.2, (200, 50): 7.8}
PAPER_LQR = {1: 4.6, 3: 5.9, 10: 5.2, 20: 5.1, 30: 6.3}


def run_batch(indisim, batch_file, out, lanes, runs_per_lane, domain):
    resume = ["--resume"] if (out / "results.sqlite").exists() else []
    keep = "all" if batch_file.stem in TRACED else "none"
    command = [str(indisim), "batch", str(batch_file), "--out", str(out), "--lanes", str(lanes),
               "--runs-per-lane", str(runs_per_lane), "--keep-traces", keep, "--domain",
               str(domain), *resume]
    print(" ".join(command), flush=True)
    if subprocess.run(command).returncode != 0:
        raise SystemExit(f"{batch_file.name}: the batch did not complete; run again to resume it")
    failed = [r["run_id"] for r in results(out.parent, out.name) if r["status"] != "completed"]
    if failed:
        raise SystemExit(f"{batch_file.name}: runs {', '.join(failed)} failed (see {out}/logs)")


def run_chi_change(indisim, out, domain):
    for model in MODELS:
        directory = out / "seed001_fig12" / model
        if (directory / "summary.json").exists():
            continue
        command = [str(indisim), "run", str(CHI_CHANGE), "--mode", "inprocess", "--out",
                   str(directory), "--set", f"plant.aero.model={model}", "--domain", str(domain)]
        print(" ".join(command), flush=True)
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)


def results(out, stem):
    with open(out / stem / "results.csv") as f:
        return list(csv.DictReader(f))


def trace(out, stem, run_id, directory=None):
    directory = directory or out / stem / "traces" / str(run_id)
    with open(directory / "trace.csv") as f:
        rows = list(csv.DictReader(f))
    with open(directory / "summary.json") as f:
        summary = json.load(f)
    # in_charge names a controller; every other column is a number.
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0] if key != "in_charge"}, summary


# ---- Proposition 1 (controller/bebop2/internal_dynamics.hpp has the derivation) ----

def hover(s_n):
    r = -s_n * MASS * G * SIGMA / GAMMA
    w = math.sqrt(MASS * G / (2 * KAPPA))
    a = (IY - IZ) / IX * r - 2 * IP / IX * w * s_n
    c = (IZ - IX) / IY * r + 2 * IP / IY * w * s_n
    return r, w, a, c


ZETA = math.atan(IX / IY / math.tan(BETA))
G_P = KAPPA * ARM * math.sin(BETA) / IX
G_Q = KAPPA * ARM * math.cos(BETA) / IY


def a1(chi, derived=True, s_l=1.0, s_n=-1.0):
    r, _, a, c = hover(s_n)
    delta = c * math.cos(ZETA) * math.cos(chi) - a * math.sin(ZETA) * math.sin(chi)
    scale = s_l / math.sin(chi - ZETA)
    if derived:
        k = c * math.cos(ZETA) ** 2 - a * math.sin(ZETA) ** 2
        return scale * np.array([[-r * math.cos(chi - ZETA), -1.0], [r * k, delta]])
    lam = a * math.sin(ZETA) ** 2 + c * math.cos(ZETA) ** 2
    return scale * np.array([[-r * math.cos(chi - ZETA), 1.0], [-r * lam, delta]])


def transmission_zeros(chi, s_l=1.0, s_n=-1.0):
    """Zeros from u1 - u2 to y2 of the linearised reduced attitude (h1, h2, p, q; h3 = -1)."""
    r, _, a, c = hover(s_n)
    f = np.array([[0, r, 0, 1], [-r, 0, -1, 0], [0, 0, 0, a], [0, 0, c, 0]], float)
    b = np.array([[0], [0], [s_l * G_P], [G_Q]])
    h = np.array([[math.cos(s_l * chi), math.sin(s_l * chi), 0, 0]])
    # y2'' = h f^2 x + h f b du (h b = 0): du = -(h f b)^-1 h f^2 x on {h x = 0, h f x = 0}.
    closed = f - b @ (h @ f @ f) / float(h @ f @ b)
    basis = np.linalg.svd(np.vstack([h, h @ f]))[2][2:].T  # null space of [h; h f]
    return np.linalg.eigvals(basis.T @ closed @ basis)


def r_b(chi):
    return abs(G_P * math.sin(chi) - G_Q * math.cos(chi)) / min(G_P, G_Q)


def boundaries(function, low, high, points=2000):
    """The |chi| (deg) in (low, high) where function(|chi| in rad) changes sign, by bisection."""
    grid = np.linspace(low, high, points)
    signs = [function(math.radians(x)) > 0 for x in grid]
    out = []
    for i in range(1, len(grid)):
        if signs[i] != signs[i - 1]:
            a, b = grid[i - 1], grid[i]
            for _ in range(60):
                middle = 0.5 * (a + b)
                if (function(math.radians(middle)) > 0) == signs[i - 1]:
                    a = middle
                else:
                    b = middle
            out.append(0.5 * (a + b))
    return out


# ---- eta1 and y2 from a trace ----

def reduced_attitude(columns, chi_of_t, s_l=1.0):
    """y2 and eta1 per row (eqs. (32), (48)) from the measured columns, as the controller sees them."""
    t = columns["t"]
    integral = np.zeros(2)
    y2, eta1 = np.zeros(len(t)), np.zeros(len(t))
    for k in range(len(t)):
        e = np.array([columns["X_meas_m"][k] - columns["X_ref_m"][k],
                      columns["Y_meas_m"][k] - columns["Y_ref_m"][k]])
        integral += PERIOD * e
        v = np.array([columns["Vx_meas_m_s"][k], columns["Vy_meas_m_s"][k]])
        a = -K_P * e - K_D * v - K_I * integral
        n_d = np.array([a[0], a[1], -G])
        n_d /= np.linalg.norm(n_d)
        phi, theta, psi = (columns[name][k] for name in ("phi_meas_rad", "theta_meas_rad",
                                                         "psi_meas_rad"))
        cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                                  math.cos(psi), math.sin(psi))
        rot = np.array([[cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
                        [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
                        [-st, ct * sf, ct * cf]])
        h = rot.T @ n_d
        chi = s_l * chi_of_t(t[k])
        y2[k] = h[0] * math.cos(chi) + h[1] * math.sin(chi)
        eta1[k] = -h[0] * math.sin(chi) + h[1] * math.cos(chi)
    return y2, eta1


def tilt(columns):
    return np.arccos(np.clip(np.cos(columns["phi_rad"]) * np.cos(columns["theta_rad"]), -1, 1))


def classify(columns, summary):
    if summary["crashed"]:
        return "crashed"
    late = tilt(columns)[columns["t"] >= 7.0]
    return "diverged" if late.max() > 0.1 else "succeeded"


# ---- figures ----

def figure_region(plt, out, lines):
    chis = np.radians(np.linspace(math.degrees(ZETA) + 0.5, 180.0, 600))
    derived = [max(np.linalg.eigvals(a1(c)).real) for c in chis]
    printed = [max(np.linalg.eigvals(a1(c, derived=False)).real) for c in chis]
    zeros = [max(transmission_zeros(c).real) for c in chis]
    worst = max(abs(d - z) for d, z in zip(derived, zeros))
    deg = np.degrees(chis)
    low = math.degrees(ZETA) + 0.5
    b_derived = boundaries(lambda c: max(np.linalg.eigvals(a1(c)).real), low, 180.0)
    b_printed = boundaries(lambda c: max(np.linalg.eigvals(a1(c, derived=False)).real), low, 180.0)
    b_rb = boundaries(lambda c: r_b(c) - 1.0, low, 179.9)
    lines.append("## Proposition 1 (Fig. 7), Table I\n")
    lines.append(f"- zeta = {math.degrees(ZETA):.2f} deg; r_bar = {hover(-1)[0]:.2f} rad/s, "
                 f"omega_bar = {hover(-1)[1]:.1f} rad/s (eq. (60))")
    lines.append(f"- derived A1: stable for |chi| between {b_derived[0]:.1f} and "
                 f"{b_derived[1]:.1f} deg; max |Re(lambda(A1)) - Re(zero)| = {worst:.1e} 1/s")
    lines.append(f"- printed A1 (eqs. (50)-(51)): stable only between "
                 + " and ".join(f"{b:.1f}" for b in b_printed) + " deg")
    lines.append(f"- r_B >= 1 (eq. (40)) from {b_rb[0]:.1f} deg"
                 + (f" to {b_rb[1]:.1f} deg" if len(b_rb) > 1 else " to 180 deg"))
    admissible = (max(b_derived[0], b_rb[0]), b_derived[1])
    lines.append(f"- admissible region (both): {admissible[0]:.1f} to {admissible[1]:.1f} deg, "
                 f"centre {0.5 * sum(admissible):.1f} deg (seed 001: 105 deg, 'roughly in the center')")
    for key in ("105", "140"):
        lam = np.linalg.eigvals(a1(math.radians(float(key))))
        lines.append(f"- lambda(A1) at {key} deg: {lam[0]:.2f}, {lam[1]:.2f} 1/s")

    rows = results(out, "seed001_chi_sweep")
    outcome = {}
    for row in rows:
        columns, summary = trace(out, "seed001_chi_sweep", row["run_id"])
        outcome.setdefault(row["plant.aero.model"], []).append(
            (float(row["controller.chi_deg"]), classify(columns, summary)))
    lines.append("\nCo-simulated (X step of 3 m, 10 s; crashed / internal dynamics diverged = tilt "
                 "> 0.1 rad after 7 s / succeeded):\n")
    lines.append("| aerodynamic model | succeeded | diverged | crashed |")
    lines.append("|---|---|---|---|")
    for model, cases in outcome.items():
        cases.sort()
        groups = {kind: [c for c, k in cases if k == kind] for kind in
                  ("succeeded", "diverged", "crashed")}
        text = {kind: ", ".join(f"{c:g}" for c in groups[kind]) or "-" for kind in groups}
        lines.append(f"| {model} | {text['succeeded']} | {text['diverged']} | {text['crashed']} |")
        good = groups["succeeded"]
        if good:
            lines.append(f"\n{model}: succeeded from {min(good):g} to {max(good):g} deg against the "
                         f"predicted {admissible[0]:.1f} to {admissible[1]:.1f} deg: upper boundary "
                         f"{max(good) - admissible[1]:+.1f} deg (to the right), lower "
                         f"{min(good) - admissible[0]:+.1f} deg\n")

    figure, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    top.plot(deg, derived, "b-", label="Re λ(A1), derived")
    top.plot(deg, printed, "r:", label="Re λ(A1), printed eqs. (50)-(51)")
    top.plot(deg[::15], zeros[::15], "k.", ms=4, label="transmission zeros of the linearised model")
    top.axhline(0, color="k", lw=0.5)
    top.fill_between(deg, -40, 40, where=np.array(derived) > 0, color="0.85", label="unstable (derived)")
    top.set_ylim(-40, 40)
    top.set_ylabel("largest Re λ [1/s]")
    top.legend(fontsize=7, loc="upper left")
    bottom.plot(deg, [r_b(c) for c in chis], "b-", label="r_B (eq. (40))")
    bottom.axhline(1, color="r", lw=0.8)
    bottom.fill_between(deg, 0, 2, where=np.array([r_b(c) < 1 for c in chis]), color="#f4c7c3",
                        label="r_B < 1")
    marker = {"succeeded": ("o", "g"), "diverged": ("s", "orange"), "crashed": ("x", "r")}
    for level, (model, cases) in zip((0.3, 0.15), outcome.items()):
        for kind, (m, colour) in marker.items():
            xs = [c for c, k in cases if k == kind]
            bottom.plot(xs, [level] * len(xs), m, color=colour, ms=5,
                        label=f"co-simulation, {kind}" if level == 0.3 else None)
        bottom.text(deg[0], level + 0.04, model, fontsize=7)
    bottom.set_ylim(0, 1.7)
    bottom.set_xlabel("|χ| [deg]")
    bottom.set_ylabel("r_B [-]")
    bottom.legend(fontsize=7, loc="upper right")
    figure.suptitle("Seed 001 Fig. 7: internal dynamics and control effectiveness against |χ|")
    figure.tight_layout()
    figure.savefig(DOCS / "fig7_chi_region.png", dpi=110)


def figure_chi_steps(plt, out, lines):
    rows = results(out, "seed001_fig8")
    figure, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    lines.append("\n## Fig. 8 (X step at t = 1 s)\n")
    lines.append("| abs(chi) | outcome | crash | final X [m] | max abs(eta1) after 7 s | "
                 "replica - controller eta1 at the end |")
    lines.append("|---|---|---|---|---|---|")
    for row in rows:
        chi = float(row["controller.chi_deg"])
        columns, summary = trace(out, "seed001_fig8", row["run_id"])
        y2, eta1 = reduced_attitude(columns, lambda t: math.radians(chi))
        late = eta1[columns["t"] >= 7.0]
        check = eta1[-1] - summary["controller"]["eta1"]
        lines.append(f"| {chi:g} | {classify(columns, summary)} | {summary['crash_reason'] or '-'} | "
                     f"{columns['X_m'][-1]:.3f} | {abs(late).max() if len(late) else float('nan'):.3f} | "
                     f"{check:.1e} |")
        t = columns["t"]
        axes[0].plot(t, y2, label=f"|χ| = {chi:g} deg")
        axes[1].plot(t, eta1)
        axes[2].plot(t, columns["omega1_cmd_rad_s"] ** 2 - columns["omega3_cmd_rad_s"] ** 2)
    axes[0].set_ylabel("y2 [-]")
    axes[1].set_ylabel("η1 [-]")
    axes[2].set_ylabel("u1 - u2 [rad²/s²]")
    axes[2].set_xlabel("t [s]")
    axes[0].legend(fontsize=8)
    figure.suptitle("Seed 001 Fig. 8: X step of 3 m at t = 1 s, rotors 2 and 4 lost")
    figure.tight_layout()
    figure.savefig(DOCS / "fig8_chi_steps.png", dpi=110)


def figure_chi_change(plt, out, lines):
    figure, axis = plt.subplots(figsize=(8, 3.5))
    lines.append("\n## Fig. 12 (|chi| 90 -> 180 deg at t = 5 s)\n")
    for model in MODELS:
        columns, summary = trace(out, None, None, out / "seed001_fig12" / model)
        _, eta1 = reduced_attitude(columns, lambda t: math.radians(90 if t < 5 else 180))
        t = columns["t"]
        before = abs(eta1[t < 5]).max()
        after = abs(eta1[t >= 5]).max()
        above = t[(t >= 5) & (abs(eta1) > 0.1)]
        sink = (columns["Z_m"] - columns["Z_ref_m"])[t >= 5].max()
        lines.append(f"- {model}: max abs(eta1) {before:.4f} before 5 s, {after:.3f} "
                     f"after; above 0.1 from t = {above[0] if len(above) else float('nan'):.2f} s; "
                     f"height lost up to {sink:.2f} m; crashed {summary['crashed']} "
                     f"{summary['crash_reason']}")
        axis.plot(t, eta1, label=model)
    axis.axvline(5, color="k", lw=0.5)
    axis.set_xlabel("t [s]")
    axis.set_ylabel("η1 [-]")
    axis.legend(fontsize=8)
    axis.set_title("Seed 001 Fig. 12: |χ| = 90 deg, then 180 deg from t = 5 s")
    figure.tight_layout()
    figure.savefig(DOCS / "fig12_chi_change.png", dpi=110)


def figure_trajectory(plt, out, lines):
    rows = results(out, "seed001_fig13")
    figure = plt.figure(figsize=(10, 5))
    lines.append("\n## Fig. 13 (set points A to G in 5 m/s wind)\n")
    lines.append("| aerodynamic model | controller | crashed | rms X + Y + Z [m] | "
                 "max distance from the reference D -> E [m] |")
    lines.append("|---|---|---|---|---|")
    for i, model in enumerate(MODELS):
        axis = figure.add_subplot(1, 2, i + 1, projection="3d")
        for row in rows:
            if row["plant.aero.model"] != model:
                continue
            columns, summary = trace(out, "seed001_fig13", row["run_id"])
            t = columns["t"]
            d_to_e = (t >= 15) & (t < 18)
            distance = np.sqrt((columns["X_m"] - columns["X_ref_m"]) ** 2 +
                               (columns["Y_m"] - columns["Y_ref_m"]) ** 2 +
                               (columns["Z_m"] - columns["Z_ref_m"]) ** 2)
            lines.append(f"| {model} | {row['controller.type']} | {summary['crashed']} | "
                         f"{float(row['rms.total']):.3f} | {distance[d_to_e].max():.3f} |")
            axis.plot(columns["X_m"], columns["Y_m"], -columns["Z_m"], label=row["controller.type"])
        points = {"A": (0, 0, 1.5), "B": (1, 0, 1.5), "C": (1, 0, 2), "D": (0, 0, 2), "E": (0, 1, 2),
                  "F": (0, 1, 1.5), "G": (0, 0, 1.5)}
        for name, (x, y, h) in points.items():
            axis.scatter([x], [y], [h], color="k", s=10)
            axis.text(x, y, h + 0.05, name, fontsize=8)
        axis.set_xlabel("X [m]")
        axis.set_ylabel("Y [m]")
        axis.set_zlabel("height -Z [m]")
        axis.set_title(f"{model} aerodynamics", fontsize=9)
        axis.legend(fontsize=7)
    figure.suptitle("Seed 001 Fig. 13: set points A to G every 3 s, wind 5 m/s along -x")
    figure.tight_layout()
    figure.savefig(DOCS / "fig13_trajectory.png", dpi=110)


def figure_max_wind(plt, out, lines):
    indi = results(out, "seed001_table3_indi")
    lqr = results(out, "seed001_table3_lqr")
    lines.append("\n## Table III (wind at the loss of control, m/s)\n")
    lines.append("| gains | paper (flight) | ours, sun_de_visser | ours, simple |")
    lines.append("|---|---|---|---|")
    ours = {}
    for row in indi:
        key = ("INDI", int(float(row["controller.k_ap"])), int(float(row["controller.k_ad"])))
        ours[(key, row["plant.aero.model"])] = (float(row["max_abs.V_wind"]), row["crashed"])
    for row in lqr:
        key = ("LQR", int(float(row["controller.Q"])))
        ours[(key, row["plant.aero.model"])] = (float(row["max_abs.V_wind"]), row["crashed"])

    def cell(key, model):
        value, crashed = ours[(key, model)]
        return f"{value:.1f}" + ("" if crashed == "true" else " (no crash)")

    labels, paper, identified, simple = [], [], [], []
    for (k_ap, k_ad), v in PAPER_INDI.items():
        key = ("INDI", k_ap, k_ad)
        star = "*" if (k_ap, k_ad) == (50, 30) else ""
        lines.append(f"| INDI k_ap {k_ap}, k_ad {k_ad}{star} | {v} | {cell(key, 'sun_de_visser')} | "
                     f"{cell(key, 'simple')} |")
        labels.append(f"INDI {k_ap}/{k_ad}{star}")
        paper.append(v)
        identified.append(ours[(key, "sun_de_visser")][0])
        simple.append(ours[(key, "simple")][0])
    for q, v in PAPER_LQR.items():
        key = ("LQR", q)
        star = "*" if q == 20 else ""
        lines.append(f"| LQR Q {q}{star} | {v} | {cell(key, 'sun_de_visser')} | {cell(key, 'simple')} |")
        labels.append(f"LQR Q {q}{star}")
        paper.append(v)
        identified.append(ours[(key, "sun_de_visser")][0])
        simple.append(ours[(key, "simple")][0])
    lines.append("\nINDI k_ap x k_ad map, sun_de_visser (m/s):\n")
    kads = sorted({k[0][2] for k in ours if k[0][0] == "INDI"})
    kaps = sorted({k[0][1] for k in ours if k[0][0] == "INDI"})
    lines.append("| k_ap \\ k_ad | " + " | ".join(str(k) for k in kads) + " |")
    lines.append("|---|" + "---|" * len(kads))
    for k_ap in kaps:
        lines.append(f"| {k_ap} | " + " | ".join(
            f"{ours[(('INDI', k_ap, k_ad), 'sun_de_visser')][0]:.1f}" for k_ad in kads) + " |")

    onboard = results(out, "seed001_onboard")
    lines.append("\n## Section VIII.C (10 Hz position, on-board estimator; paper 8.4 m/s)\n")
    for model in MODELS:
        speeds = [float(r["max_abs.V_wind"]) for r in onboard if r["plant.aero.model"] == model]
        lines.append(f"- {model}: wind at the loss of control {min(speeds):.1f} to {max(speeds):.1f} "
                     f"m/s over {len(speeds)} noise seeds (mean {np.mean(speeds):.2f}); OptiTrack "
                     f"with the same gains: {ours[(('INDI', 50, 30), model)][0]:.1f} m/s")

    figure, axis = plt.subplots(figsize=(9, 4))
    x = np.arange(len(labels))
    axis.bar(x - 0.27, paper, 0.27, label="seed 001 Table III (wind-tunnel flights)")
    axis.bar(x, identified, 0.27, label="co-simulation, identified aerodynamics")
    axis.bar(x + 0.27, simple, 0.27, label="co-simulation, simple model")
    axis.set_xticks(x)
    axis.set_xticklabels(labels, rotation=30, fontsize=8, ha="right")
    axis.set_ylabel("wind at loss of control [m/s]")
    axis.set_ylim(0, 24)
    axis.legend(fontsize=8, loc="upper center", ncol=3)
    axis.set_title("Seed 001 Table III: maximum wind speed, two opposing rotors lost")
    figure.tight_layout()
    figure.savefig(DOCS / "table3_max_wind.png", dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--indisim", type=pathlib.Path, default=REPO / "build" / "bin" / "indisim")
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "build" / "study-seed001")
    parser.add_argument("--lanes", type=int, default=2)
    parser.add_argument("--runs-per-lane", type=int, default=8)
    # A DDS domain of the study's own keeps other simultaneous invocations' discovery traffic away.
    parser.add_argument("--domain", type=int, default=0)
    parser.add_argument("--plot-only", action="store_true", help="draw from the existing stores")
    args = parser.parse_args()
    if not args.plot_only:
        for batch_file in sorted((REPO / "config" / "studies").glob("seed001_*.yaml")):
            run_batch(args.indisim.resolve(), batch_file, args.out / batch_file.stem, args.lanes,
                      args.runs_per_lane, args.domain)
        run_chi_change(args.indisim.resolve(), args.out, args.domain)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    DOCS.mkdir(parents=True, exist_ok=True)
    lines = ["# Seed 001 study numbers (written by scripts/study_seed001.py)\n"]
    figure_region(plt, args.out, lines)
    figure_chi_steps(plt, args.out, lines)
    figure_chi_change(plt, args.out, lines)
    figure_trajectory(plt, args.out, lines)
    figure_max_wind(plt, args.out, lines)
    (DOCS / "numbers.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
