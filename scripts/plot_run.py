#!/usr/bin/python3
"""Time histories of one indisim run (run by `indisim plot RUN_DIR`; needs matplotlib: use /usr/bin/python3).

Reads RUN_DIR/trace.csv and RUN_DIR/summary.json (whose "signals" say which columns are truth,
reference and command, their units and the actuators' travel, and whose "swaps" say when control
changed hands) and writes into RUN_DIR:
  plot_tracking.png      every signal with a reference against it (scored ones marked, with rms);
  plot_measurements.png  every truth signal and the measurement the controllers received;
  plot_commands.png      every actuator command of the controller in charge, the standbys' own
                         commands (dashed) and the actuator's travel where the model limits it.
On every panel the controller in charge is shaded (when control changed hands) and each swap is a
vertical line. Figures are 1200 px wide and 100 * (1 + 2.5 * rows) px high, three panels a row
(one a row for tracking and commands).
Usage: plot_run.py RUN_DIR [--signals NAME,...]   (exit 2: a signal the run does not have)
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 100
WIDTH_IN = 12.0
ROW_IN = 2.5


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_trace(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [row for row in reader if row]
    columns = {}
    for i, name in enumerate(header):
        cells = [row[i] for row in rows]
        columns[name] = cells if name == "in_charge" else [number(c) for c in cells]
    return header, columns


def in_charge_segments(t, in_charge):
    """[(name, t_start, t_end)] of consecutive rows under one controller."""
    segments = []
    for k, name in enumerate(in_charge):
        if segments and segments[-1][0] == name:
            continue
        if segments:
            segments[-1][2] = t[k]
        segments.append([name, t[k], t[k]])
    if segments and len(t) > 1:
        segments[-1][2] = t[-1] + (t[-1] - t[-2])
    return segments


class Marks:
    """The controller in charge (shaded) and the swaps (vertical lines), drawn on every panel."""

    def __init__(self, t, in_charge, swaps):
        self.segments = in_charge_segments(t, in_charge) if in_charge else []
        names = []
        for name, _, _ in self.segments:
            if name not in names:
                names.append(name)
        cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        self.colours = {name: cycle[(i + 3) % len(cycle)] for i, name in enumerate(names)}
        self.shade = len(names) > 1
        self.swaps = swaps

    def draw(self, ax, label):
        """Shades and marks `ax`; `label`: name the controllers and swaps (the first panel)."""
        labelled = set()
        if self.shade:
            for name, start, end in self.segments:
                text = f"in charge: {name}" if label and name not in labelled else None
                labelled.add(name)
                ax.axvspan(start, end, color=self.colours[name], alpha=0.12, linewidth=0, label=text)
        for swap in self.swaps:
            ax.axvline(swap["t"], color="k", linestyle=":", linewidth=0.9)
            if label:
                ax.annotate(f"swap to {swap['to']}", (swap["t"], 1.0), xycoords=("data", "axes fraction"),
                            xytext=(2, -10), textcoords="offset points", fontsize=7)


def label_of(signal):
    return f"{signal['name']} [{signal['unit']}]" if signal["unit"] else signal["name"]


def figure(panels, per_row, title):
    rows = max(1, math.ceil(panels / per_row))
    fig, axes = plt.subplots(rows, per_row, figsize=(WIDTH_IN, 1 + ROW_IN * rows), dpi=DPI,
                             sharex=True, squeeze=False)
    for ax in axes.flat[panels:]:
        ax.set_visible(False)
    fig.suptitle(title)
    return fig, list(axes.flat[:panels])


def save(fig, axes, per_row, directory, name):
    for ax in axes:
        ax.grid(True, linewidth=0.3)
    for ax in axes[-per_row:]:
        ax.set_xlabel("t [s]")
    # Keep the top 0.5 in for the figure title, whatever the figure's height.
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.5 / fig.get_figheight()))
    path = os.path.join(directory, name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(path)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run_dir")
    parser.add_argument("--signals", default="",
                        help="comma-separated signal and actuator names to plot (default: all)")
    args = parser.parse_args()
    with open(os.path.join(args.run_dir, "summary.json")) as f:
        summary = json.load(f)
    signals = summary["signals"]
    header, columns = read_trace(os.path.join(args.run_dir, "trace.csv"))
    t = columns["t"]
    marks = Marks(t, columns.get("in_charge"), summary.get("swaps", []))
    title = f"{summary['scenario']} (run {summary['run_id']}, {summary['status']}" + \
        (", crashed: " + summary["crash_reason"] if summary.get("crashed") else "") + ")"

    known = [s["name"] for s in signals["truth"]] + [a["name"] for a in signals["actuators"]]
    wanted = [name for name in args.signals.split(",") if name]
    unknown = [name for name in wanted if name not in known]
    if unknown:
        print(f"plot_run.py: no signal {', '.join(unknown)} in this run; its signals: {', '.join(known)}",
              file=sys.stderr)
        return 2

    def chosen(items):
        return [s for s in items if not wanted or s["name"] in wanted]

    references = chosen(signals["references"])
    truth_of = {s["name"]: s for s in signals["truth"]}
    if references:
        fig, axes = figure(len(references), 1, "Tracking: " + title)
        for i, (ax, ref) in enumerate(zip(axes, references)):
            truth = truth_of[ref["name"]]
            ax.plot(t, columns[ref["column"]], "k--", linewidth=0.9, label="reference")
            ax.plot(t, columns[truth["column"]], linewidth=1.0, label="truth")
            rms = summary["rms"].get(ref["name"])
            scored = " (scored)" if ref["name"] in signals["score"] else ""
            ax.set_title(f"{ref['name']}{scored}, rms {rms:.4g} {ref['unit']}" if rms is not None
                         else ref["name"], fontsize=9)
            ax.set_ylabel(label_of(ref))
            marks.draw(ax, i == 0)
        axes[0].legend(fontsize=7, loc="upper right")
        save(fig, axes, 1, args.run_dir, "plot_tracking.png")

    truth_signals = chosen(signals["truth"])
    if truth_signals:
        fig, axes = figure(len(truth_signals), 3, "Measurements: " + title)
        for i, (ax, signal) in enumerate(zip(axes, truth_signals)):
            # <sig>_meas_<unit>: the truth column with the role after the name (outputs.md).
            name = signal["name"]
            measured = name + "_meas" + signal["column"][len(name):]
            ax.plot(t, columns[signal["column"]], linewidth=1.0, label="truth")
            ax.plot(t, columns[measured], linewidth=0.6, alpha=0.8, label="measured")
            ax.set_ylabel(label_of(signal), fontsize=8)
            marks.draw(ax, i == 0)
        axes[0].legend(fontsize=7, loc="upper right")
        save(fig, axes, 3, args.run_dir, "plot_measurements.png")

    actuators = chosen(signals["actuators"])
    if actuators:
        fig, axes = figure(len(actuators), 1, "Commands: " + title)
        for n, (ax, actuator) in enumerate(zip(axes, actuators)):
            ax.plot(t, columns[actuator["column"]], linewidth=1.0, label="command (in charge)")
            for name in header:
                if name.startswith(actuator["column"] + "@"):
                    ax.plot(t, columns[name], "--", linewidth=0.7, label=f"{name.split('@', 1)[1]} (own)")
            for bound in ("min", "max"):
                if actuator.get(bound) is not None:
                    ax.axhline(actuator[bound], color="r", linestyle="-.", linewidth=0.9,
                               label="travel" if bound == "min" else None)
            ax.set_ylabel(label_of(actuator))
            ax.set_title(actuator["name"], fontsize=9)
            marks.draw(ax, n == 0)
            ax.legend(fontsize=7, loc="upper right")
        save(fig, axes, 1, args.run_dir, "plot_commands.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
