#!/usr/bin/python3
"""Seed 004 study: the eVTOL flight envelope with INDI + control allocation, by co-simulation.

Runs the four seed 004 scenarios (config/scenarios/evtol_*.yaml) and their variants in process, runs (or
reads) the batch config/studies/seed004_roll_disturbance.yaml, prints every number docs/studies/seed004.md
quotes and draws its figures into docs/studies/seed004/:

  fig06_takeoff_states.png, fig07_takeoff_actuators.png         section 4.1 (paper Figs. 6-7)
  fig08_climb_turn_states.png, fig09_climb_turn_actuators.png   section 4.2 (Figs. 8-9)
  fig10_back_transition_states.png, fig11_..._actuators.png     section 4.3 (Figs. 10-11)
  fig12_roll_disturbance_states.png, fig13_..._actuators.png    section 4.4, CA on and off (Figs. 12-13)
  roll_disturbance_batch.png                                    max |phi| against the disturbance
  directional_stability.png                                     section 4.1 with Table 5's K_psi_dot

    /usr/bin/python3 scripts/study_seed004.py [--indisim build/bin/indisim] [--out build/study-seed004]
        [--batch DIR]   (reuse a finished batch instead of running it)
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIOS = os.path.join(ROOT, "config", "scenarios")
BATCH = os.path.join(ROOT, "config", "studies", "seed004_roll_disturbance.yaml")
FIGURES = os.path.join(ROOT, "docs", "studies", "seed004")
SECTIONS = ["fl", "fr", "wl", "wr"]
DEG = 180.0 / math.pi
AIR_ANGLES = {"alpha_rad", "beta_rad", "gamma_rad"}

# name: (scenario, extra arguments)
RUNS = {
    "takeoff": ("evtol_takeoff_transition", []),
    "takeoff_ca_off": ("evtol_takeoff_transition", ["--set", "controller.allocation=pseudo_inverse"]),
    "takeoff_table5_yaw": ("evtol_takeoff_transition", ["--set", "controller.gains.K_psi_dot=3"]),
    "takeoff_measured": ("evtol_takeoff_transition", ["--set", "controller.actuator_feedback=measured"]),
    "climb_turn": ("evtol_climb_turn", []),
    "climb_turn_ideal": ("evtol_climb_turn", ["--set", "sensors.profile=ideal"]),
    "back_transition": ("evtol_back_transition", []),
    "back_transition_ideal": ("evtol_back_transition", ["--set", "sensors.profile=ideal"]),
    "roll_ca_on": ("evtol_roll_disturbance", []),
    "roll_ca_off": ("evtol_roll_disturbance", ["--set", "controller.allocation=pseudo_inverse"]),
    "roll_ca_on_measured": ("evtol_roll_disturbance", ["--set", "controller.actuator_feedback=measured"]),
    "roll_ca_off_measured": ("evtol_roll_disturbance",
                             ["--set", "controller.allocation=pseudo_inverse",
                              "--set", "controller.actuator_feedback=measured"]),
}
SEEDS = [1, 2, 3, 4, 5]  # the scenario variants whose outcome depends on the noise are flown with these


class Run:
    def __init__(self, directory):
        with open(os.path.join(directory, "trace.csv")) as f:
            rows = list(csv.DictReader(f))
        # in_charge names a controller; every other column is a number.
        self.columns = {name: [float(row[name]) for row in rows] for name in rows[0] if name != "in_charge"}
        with open(os.path.join(directory, "summary.json")) as f:
            self.summary = json.load(f)

    def __getitem__(self, name):
        return self.columns[name]

    @property
    def t(self):
        return self.columns["t"]

    def end(self):
        return self.t[-1] + 0.01

    def describe(self):
        state = "crashed at %.2f s (%s)" % (self.end(), self.summary["crash_reason"]) \
            if self.summary["crashed"] else "completed %.0f s" % self.end()
        return state


def run(indisim, out, name, scenario, extra, seed=None):
    directory = os.path.join(out, name if seed is None else "%s_seed%d" % (name, seed))
    command = [indisim, "run", os.path.join(SCENARIOS, scenario + ".yaml"), "--mode", "inprocess",
               "--out", directory] + extra
    if seed is not None:
        command += ["--seed", str(seed)]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return Run(directory)


def batch_rows(indisim, out, existing):
    directory = existing or os.path.join(out, "batch")
    if not existing:
        subprocess.run([indisim, "batch", BATCH, "--out", directory], check=True,
                       stdout=subprocess.DEVNULL)
    rows = []
    with open(os.path.join(directory, "results.csv")) as f:
        for row in csv.DictReader(f):
            amplitude = float(re.search(r"amplitude: ([-0-9.e]+)",
                                        row["plant.disturbances.moment_body_Nm.x"]).group(1))
            rows.append((row["controller.allocation"], amplitude, row["crashed"] == "true",
                         float(row["max_abs.phi"]) * DEG))
    return rows


def plot_states(plt, runs, path, title, panels):
    """panels: list of (ylabel, [(run label, column, scale, style), ...])."""
    figure, axes = plt.subplots(len(panels), 1, figsize=(9, 1.9 * len(panels)), sharex=True)
    for axis, (label, curves) in zip(axes, panels):
        for run_label, column, scale, style in curves:
            run_ = runs[run_label]
            if column in run_.columns:
                values = [v * scale for v in run_[column]]
                if column in AIR_ANGLES:  # undefined near hover: drawn from 10 m/s airspeed on
                    values = [v if speed >= 10 else float("nan")
                              for v, speed in zip(values, run_["V_m_s"])]
                axis.plot(run_.t, values, style, lw=0.9,
                          label="%s %s" % (run_label, column) if len(runs) > 1 else column)
        axis.set_ylabel(label)
        axis.grid(alpha=0.3)
        axis.legend(fontsize=6, loc="upper left", ncol=2)
    axes[0].set_title(title, fontsize=9)
    axes[-1].set_xlabel("t [s]")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def plot_actuators(plt, run_, path, title, vehicle_limits):
    figure, axes = plt.subplots(4, 1, figsize=(9, 8), sharex=True)
    colours = ["C0", "C1", "C2", "C3"]
    for section, colour in zip(SECTIONS, colours):
        axes[0].plot(run_.t, run_["T_%s_cmd_N" % section], "--", color=colour, lw=0.6)
        axes[0].plot(run_.t, run_["T_%s_N" % section], color=colour, lw=0.9, label="T_%s" % section)
        axes[1].plot(run_.t, [v * DEG for v in run_["tilt_%s_cmd_rad" % section]], "--", color=colour,
                     lw=0.6)
        axes[1].plot(run_.t, [v * DEG for v in run_["tilt_%s_rad" % section]], color=colour, lw=0.9,
                     label="tilt_%s" % section)
    for limit in vehicle_limits["thrust"]:
        axes[0].axhline(limit, color="k", lw=0.5, ls=":")
    for limit in vehicle_limits["tilt"]:
        axes[1].axhline(limit, color="k", lw=0.5, ls=":")
    axes[0].set_ylabel("thrust [N]\n(-- command)")
    axes[1].set_ylabel("tilt [deg]\n(-- command)")
    axes[2].plot(run_.t, run_["ca_active"], lw=0.7, label="CA active")
    axes[2].plot(run_.t, run_["n_saturated"], lw=0.7, label="actuators saturated")
    axes[2].set_ylabel("count")
    axes[3].plot(run_.t, run_["ca_iterations"], ".", ms=1.5, label="CA iterations")
    axes[3].set_ylabel("iterations")
    for axis in axes:
        axis.grid(alpha=0.3)
        axis.legend(fontsize=6, loc="upper left", ncol=4)
    axes[0].set_title(title, fontsize=9)
    axes[-1].set_xlabel("t [s]")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def after(run_, t0, column):
    return [v for t, v in zip(run_.t, run_[column]) if t >= t0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--indisim", default=os.path.join(ROOT, "build", "bin", "indisim"))
    parser.add_argument("--out", default=os.path.join(ROOT, "build", "study-seed004"))
    parser.add_argument("--batch", default=None, help="a finished batch directory to reuse")
    args = parser.parse_args()
    os.makedirs(FIGURES, exist_ok=True)

    runs = {name: run(args.indisim, args.out, name, scenario, extra)
            for name, (scenario, extra) in RUNS.items()}

    print("== runs (seed 1)")
    for name, run_ in runs.items():
        print("%-24s %s" % (name, run_.describe()))

    print("== seeds %s" % SEEDS)
    for name in ["takeoff", "takeoff_table5_yaw", "takeoff_ca_off", "climb_turn", "back_transition",
                 "roll_ca_on", "roll_ca_off"]:
        scenario, extra = RUNS[name]
        outcomes = [run(args.indisim, args.out, name, scenario, extra, seed) for seed in SEEDS]
        ends = ", ".join(("x%.1f" % o.end()) if o.summary["crashed"] else "ok" for o in outcomes)
        phi = ", ".join("%.1f" % (o.summary["max_abs"]["phi"] * DEG) for o in outcomes)
        print("%-22s %s   max|phi| deg: %s" % (name, ends, phi))

    takeoff = runs["takeoff"]
    cruise_v = after(takeoff, 40, "V_m_s")
    print("== section 4.1: h at 15 s %.1f m, V at 35 s %.1f m/s, alpha 40-50 s mean %.2f deg, "
          "h range 40-50 s %.1f..%.1f m" % (
              takeoff["h_m"][1500], takeoff["V_m_s"][3500],
              sum(after(takeoff, 40, "alpha_rad")) / len(cruise_v) * DEG,
              min(after(takeoff, 40, "h_m")), max(after(takeoff, 40, "h_m"))))
    for name in ["takeoff", "climb_turn_ideal", "back_transition_ideal", "climb_turn", "roll_ca_on"]:
        c = runs[name].summary["controller"]
        print("%-24s CA active steps %d, max iterations %d, steps at the cap %d" % (
            name, c["ca_active_steps"], c["ca_max_iterations"], c["ca_suboptimal_steps"]))
    ct = runs["climb_turn_ideal"]
    manoeuvre = [i for t, i in zip(ct.t, ct["ca_iterations"]) if 45 <= t]
    print("== section 4.2 (ideal sensors): max CA iterations from 45 s %d; gamma at 52 s %.2f deg, "
          "at 62 s %.2f deg; h loss in the turn %.1f m" % (
              max(manoeuvre), ct["gamma_rad"][5200] * DEG, ct["gamma_rad"][6200] * DEG,
              ct["h_m"][7500] - min(after(ct, 75, "h_m"))))
    for name in ["roll_ca_on", "roll_ca_off", "roll_ca_on_measured", "roll_ca_off_measured"]:
        s = runs[name].summary
        print("== section 4.4 %-22s max|phi| %.1f deg, max T_wr %.0f N, final h %.1f m" % (
            name, s["max_abs"]["phi"] * DEG, s["max_abs"]["T_wr"], runs[name]["h_m"][-1]))

    rows = batch_rows(args.indisim, args.out, args.batch)
    print("== batch: allocation amplitude crashed max|phi|")
    for allocation, amplitude, crashed, phi in rows:
        print("%-15s %6.0f %-5s %5.1f" % (allocation, amplitude, crashed, phi))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    limits = {"thrust": [0, 1200, 2700], "tilt": [-30, 0, 120]}
    state_panels = lambda label, extra: [
        ("h [m]", [(label, "h_m", 1, "-"), (label, "h_ref_m", 1, "k--")]),
        ("u [m/s]", [(label, "u_body_m_s", 1, "-"), (label, "u_body_ref_m_s", 1, "k--"),
                     (label, "V_m_s", 1, ":")]),
        ("w [m/s]", [(label, "w_body_m_s", 1, "-"), (label, "w_body_ref_m_s", 1, "k--")]),
        ("angles [deg]", [(label, "theta_rad", DEG, "-"), (label, "alpha_rad", DEG, "-"),
                          (label, "alpha_ref_rad", DEG, "k--"), (label, "gamma_rad", DEG, "-"),
                          (label, "gamma_ref_rad", DEG, "k:")]),
        ("roll, yaw [deg]", [(label, "phi_rad", DEG, "-"), (label, "phi_ref_rad", DEG, "k--"),
                             (label, "psi_rad", DEG, "-"), (label, "psi_ref_rad", DEG, "k:"),
                             (label, "beta_rad", DEG, "-")]),
    ] + extra
    figures = [
        ("takeoff", "fig06_takeoff_states.png", "fig07_takeoff_actuators.png",
         "Section 4.1 take-off and transition (MEMS IMU, CA on)"),
        ("climb_turn_ideal", "fig08_climb_turn_states.png", "fig09_climb_turn_actuators.png",
         "Section 4.2 climb, descent, coordinated turn (ideal sensors, CA on)"),
        ("back_transition_ideal", "fig10_back_transition_states.png",
         "fig11_back_transition_actuators.png",
         "Section 4.3 back-transition and landing (ideal sensors, CA on)"),
    ]
    for name, states, actuators, title in figures:
        plot_states(plt, {name: runs[name]}, os.path.join(FIGURES, states), title,
                    state_panels(name, []))
        plot_actuators(plt, runs[name], os.path.join(FIGURES, actuators), title, limits)
    pair = {"CA on": runs["roll_ca_on"], "CA off": runs["roll_ca_off"]}
    plot_states(plt, pair, os.path.join(FIGURES, "fig12_roll_disturbance_states.png"),
                "Section 4.4 roll moment step at 3 s with a climb command: CA on and off (MEMS IMU)",
                [("phi [deg]", [("CA on", "phi_rad", DEG, "-"), ("CA off", "phi_rad", DEG, "-")]),
                 ("w [m/s]", [("CA on", "w_body_m_s", 1, "-"), ("CA off", "w_body_m_s", 1, "-"),
                              ("CA on", "w_body_ref_m_s", 1, "k--")]),
                 ("h [m]", [("CA on", "h_m", 1, "-"), ("CA off", "h_m", 1, "-")]),
                 ("p [rad/s]", [("CA on", "p_rad_s", 1, "-"), ("CA off", "p_rad_s", 1, "-")])])
    figure, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for column, (label, run_) in enumerate(pair.items()):
        for section, colour in zip(SECTIONS, ["C0", "C1", "C2", "C3"]):
            axes[0][column].plot(run_.t, run_["T_%s_cmd_N" % section], "--", color=colour, lw=0.6)
            axes[0][column].plot(run_.t, run_["T_%s_N" % section], color=colour, lw=0.9,
                                 label="T_%s" % section)
        for limit in limits["thrust"]:
            axes[0][column].axhline(limit, color="k", lw=0.5, ls=":")
        axes[0][column].set_title("%s: thrust (-- command)" % label, fontsize=9)
        axes[1][column].plot(run_.t, run_["ca_iterations"], ".", ms=1.5, label="CA iterations")
        axes[1][column].plot(run_.t, run_["limits_exceeded"], lw=0.7, label="command beyond limits")
        axes[1][column].set_xlabel("t [s]")
        for axis in axes[:, column]:
            axis.grid(alpha=0.3)
            axis.legend(fontsize=6, loc="upper right")
    figure.tight_layout()
    figure.savefig(os.path.join(FIGURES, "fig13_roll_disturbance_actuators.png"), dpi=110)
    plt.close(figure)

    figure, axis = plt.subplots(figsize=(7, 4))
    for allocation, style in [("wls", "o-"), ("pseudo_inverse", "s-")]:
        points = sorted((a, phi, crashed) for alloc, a, crashed, phi in rows if alloc == allocation)
        axis.plot([p[0] for p in points], [p[1] for p in points], style, ms=3,
                  label="CA on (wls)" if allocation == "wls" else "CA off (pseudo-inverse)")
        axis.plot([p[0] for p in points if p[2]], [p[1] for p in points if p[2]], "kx", ms=6)
    axis.axvline(4705, color="k", lw=0.5, ls=":")
    axis.text(4725, 5, "hover roll authority\nat constant thrust", fontsize=7)
    axis.set_xlabel("roll moment step at 3 s [N m]")
    axis.set_ylabel("max |phi| [deg]  (x: lost, |phi| > 80 deg)")
    axis.grid(alpha=0.3)
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(os.path.join(FIGURES, "roll_disturbance_batch.png"), dpi=110)
    plt.close(figure)

    pair = {"K_psi_dot 6": runs["takeoff"], "K_psi_dot 3 (Table 5)": runs["takeoff_table5_yaw"]}
    plot_states(plt, pair, os.path.join(FIGURES, "directional_stability.png"),
                "Section 4.1 with the heading damping of Table 5 and with twice it (MEMS IMU)",
                [("V [m/s]", [(k, "V_m_s", 1, "-") for k in pair]),
                 ("beta [deg]", [(k, "beta_rad", DEG, "-") for k in pair]),
                 ("psi [deg]", [(k, "psi_rad", DEG, "-") for k in pair]),
                 ("r [rad/s]", [(k, "r_rad_s", 1, "-") for k in pair])])
    print("figures in", FIGURES)


if __name__ == "__main__":
    main()
