#!/usr/bin/python3
"""Figures and tables of the seed 000 study from the results of scripts/study_seed000.py.

Reads OUT/seed000_*/results.csv (the results.csv `indisim batch` writes for each batch file,
docs/reference/batches.md) and, for Fig. 9, the run_diagnostics table of
OUT/seed000_delay_maps_asdf/results.sqlite (each run's final controller diagnostic outputs,
summary.json "controller"), and writes
  docs/studies/seed000/fig7_pch_rwp.png      rms.total over actuator x rate delay, INDI with PCH and
                                             the PH-LAB phenomena (seed 000 Fig. 7)
  docs/studies/seed000/fig8_boundaries.png   the rms.total = 0.2 boundaries with/without PCH and
                                             phenomena, and the four maps behind them (Fig. 8)
  docs/studies/seed000/fig9_identification_error.png
                                             final identified minus true delay mismatch (control
                                             periods) of INDI with PCH and ASDF (Fig. 9)
  docs/studies/seed000/fig10_asdf.png        the same with ASDF delay identification (Fig. 10)
  docs/studies/seed000/fig6_pitch.png        pitch attitude of INDI and INDI+ with each phenomenon
                                             (Fig. 6), from the runs in OUT/fig6
and docs/studies/seed000.md (scripts/seed000_document.py): the Tables 3, 4 and 5 in markdown (ours
beside the paper's, relative change against each baseline, also printed), the causes of the
differences from the cause runs, the map boundaries and the Fig. 9 error statistics.

Usage: /usr/bin/python3 scripts/plot_seed000.py OUT     (matplotlib and PyYAML; the pyenv python
has neither)
"""

import csv
import math
import pathlib
import sqlite3
import sys

import matplotlib
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

import study_seed000  # noqa: E402  (the Fig. 6 cases; same directory)

REPO = pathlib.Path(__file__).resolve().parent.parent
FIGURES = REPO / "docs" / "studies" / "seed000"
BOUNDARY = 0.2  # seed 000 section VI.A: the RMS at which oscillatory behaviour starts
# The paper's 0.2 lies 5 % above its baselines (0.189-0.191); ours are 0.204-0.207, so each map also
# gets the boundary at the same relative level, 1.05 x its controller's rms without delays and
# phenomena (the map cell at 0 ms, 0 ms of the ideal-sensor map).
RELATIVE_BOUNDARY = 1.05
CONTROL_PERIOD_S = 0.01  # the scenario's 100 Hz: the unit of rate_lag_samples

GROUPS = [("Combined", None), ("p, q, r", {"p", "q", "r"}), ("V", {"V"}),
          ("δa, δe, δr", {"delta_a", "delta_e", "delta_r"}), ("φ, θ", {"phi", "theta"}),
          ("n_y", {"ny"})]
FIELDS = [("Bias", "bias"), ("Noise", "noise_variance"), ("Delay", "delay_s"),
          ("Sampling", "sample_time_s")]
CONTROLLERS = [("pid", "Table 3: PID"), ("indi", "Table 4: INDI"), ("indi_plus", "Table 5: INDI+")]
NA = None
# Seed 000 Tables 3-5: rows Combined, p q r, V, delta, phi theta, n_y, Wind/Turb.; columns Bias,
# Noise, Delay, Sampling; then Baseline (100 Hz), Baseline (50 Hz), Total, Total (-wind).
PAPER = {
    "pid": ([[0.2294, 0.1915, 0.1749, 0.1891], [0.1902, 0.1902, 0.1758, 0.189], [NA] * 4, [NA] * 4,
             [0.1901, 0.1902, 0.1921, 0.1903], [0.2032, 0.1902, 0.1906, 0.1902],
             [0.2428, 0.1913, NA, NA]], [0.1902, 0.1895, 0.4265, 0.1928]),
    "indi": ([[0.2665, 0.1895, 0.2083, 0.1892], [0.1891, 0.1891, 0.2068, 0.1891],
              [0.1894, 0.1891, 0.1891, 0.1891], [0.2129, 0.1891, 0.1914, 0.1891],
              [0.1903, 0.1891, 0.1909, 0.1892], [0.1897, 0.1891, 0.1891, 0.1891],
              [0.2554, 0.1895, NA, NA]], [0.1891, 0.1888, 0.2604, 0.2396]),
    "indi_plus": ([[0.2585, 0.1914, 0.1825, 0.1895], [0.191, 0.191, 0.1811, 0.1894],
                   [0.1916, 0.191, 0.191, 0.191], [0.1929, 0.191, 0.1933, 0.191],
                   [0.1924, 0.191, 0.193, 0.1911], [0.1917, 0.191, 0.1911, 0.191],
                   [0.2573, 0.1914, NA, NA]], [0.191, 0.1909, 0.2479, 0.1846]),
}


def flow(text):
    """A varied value of results.csv: the YAML flow text of the batch file's value."""
    return yaml.safe_load(text)


def read_results(out, stem):
    """The rows of OUT/stem/results.csv, each with "rms" (NaN unless completed) and "diagnostics"
    (the run_diagnostics rows of its results.sqlite: name -> value)."""
    with open(out / stem / "results.csv", newline="") as stream:
        rows = list(csv.DictReader(stream))
    diagnostics = {}
    with sqlite3.connect(f"file:{out / stem / 'results.sqlite'}?mode=ro", uri=True) as store:
        for run_id, name, value in store.execute(
                "SELECT run_id, name, value FROM run_diagnostics ORDER BY run_id, position"):
            diagnostics.setdefault(run_id, {})[name] = value
    for row in rows:
        completed = row["status"] == "completed"
        row["rms"] = float(row["rms.total"]) if completed and row["rms.total"] else math.nan
        row["diagnostics"] = diagnostics.get(int(row["run_id"]), {}) if completed else {}
    return rows


def cell_of(sensors):
    """(group row, field column) of a Tables 3-5 sensor cell, or None for the baseline."""
    fields = {field for settings in sensors.values() if isinstance(settings, dict)
              for field in settings}
    if not fields:
        return None
    column = [key for _, key in FIELDS].index(fields.pop())
    signals = {name for name, settings in sensors.items() if isinstance(settings, dict)}
    row = next((i for i, (_, group) in enumerate(GROUPS) if group == signals), 0)
    return row, column


def controller_type(row):
    """The controller type of a results.csv row (swept as controller.type or as a controller block)."""
    return row["controller.type"] if "controller.type" in row else flow(row["controller"])["type"]


WIND_ROW = len(GROUPS)  # the Wind/Turb. row
SENSORS_ROW = len(GROUPS) + 1  # ours only: the sensor groups combined, without wind and turbulence


def our_tables(out):
    """{controller: (rows x 4 cells, [baseline 100 Hz, 50 Hz, total, total without wind])}; rows as
    the paper's (GROUPS, then Wind/Turb.) and the sensors-only Combined row."""
    tables = {}
    for controller, _ in CONTROLLERS:
        tables[controller] = ([[NA] * 4 for _ in range(SENSORS_ROW + 1)], [NA] * 4)
    for row in read_results(out, "seed000_tables"):
        cells, side = tables[controller_type(row)]
        position = cell_of(flow(row["sensors"]))
        if position is None:
            side[0] = row["rms"]
        else:
            # The paper's Combined Delay and Sampling have no wind or turbulence counterpart: the
            # sensor groups combined are those cells; Combined Bias and Noise are below.
            sensors_only = position[0] == 0 and position[1] < 2
            cells[SENSORS_ROW if sensors_only else position[0]][position[1]] = row["rms"]
    for row in read_results(out, "seed000_tables_wind"):
        cells, _ = tables[controller_type(row)]
        cells[WIND_ROW][0 if "wind_earth_m_s" in flow(row["plant.disturbances"]) else 1] = row["rms"]
    # The paper's Combined Bias and Noise contain the wind and the turbulence (the batch files say why).
    for stem in ("seed000_tables_combined_bias", "seed000_tables_combined_noise"):
        for row in read_results(out, stem):
            tables[controller_type(row)][0][0][cell_of(flow(row["sensors"]))[1]] = row["rms"]
    for row in read_results(out, "seed000_tables_50hz"):
        tables[controller_type(row)][1][1] = row["rms"]
    for row in read_results(out, "seed000_tables_totals"):
        side = tables[controller_type(row)][1]
        side[2 if "wind_earth_m_s" in flow(row["plant.disturbances"]) else 3] = row["rms"]
    return tables


def entry(value, baseline):
    if value is None:
        return "n.a."
    if math.isnan(value):
        return "failed"
    return f"{value:.4f} ({100 * (value / baseline - 1):+.1f} %)"


def markdown_tables(out):
    ours = our_tables(out)
    lines = []
    side_names = ["Baseline (100 Hz)", "Baseline (50 Hz)", "Total", "Total (−wind)"]
    for controller, title in CONTROLLERS:
        cells, side = ours[controller]
        paper_cells, paper_side = PAPER[controller]
        lines += [f"**{title}** — rms.total (rad); each cell: ours / paper, with the relative change "
                  "against the same source's 100 Hz baseline", "",
                  "| | Bias | Noise | Delay | Sampling | | |",
                  "|---|---|---|---|---|---|---|"]
        names = [name for name, _ in GROUPS] + ["Wind/Turb.", "Combined, sensors only"]
        for i, name in enumerate(names):
            paper_row = paper_cells[i] if i < len(paper_cells) else [NA] * 4
            row = [f"{entry(cells[i][j], side[0])}<br>{entry(paper_row[j], paper_side[0])}"
                   if not (i >= WIND_ROW and j >= 2) else "n.a." for j in range(4)]
            extra = ["", ""]
            if i < len(side_names):
                extra = [side_names[i], f"{entry(side[i], side[0])}<br>"
                                        f"{entry(paper_side[i], paper_side[0])}"]
            lines.append(f"| {name} | " + " | ".join(row + extra) + " |")
        lines.append("")
    lines += ["**The sideslip loop** — the cells that eq. (23)'s n_y sign decides, rms.total (rad) and "
              "the change against the same controller's baseline:", "", sideslip_table(out, ours), ""]
    return "\n".join(lines)


def sideslip_table(out, ours):
    """Markdown: the cells the sideslip loop decides, with eq. (23) as printed (n_y sign 1, from
    seed000_tables_ny_printed) beside the tables' n_y sign of Table 1 (-1) and the paper."""
    cells = [("Bias, δa δe δr", 3, {"delta_a", "delta_e", "delta_r"}), ("Bias, φ θ", 4, {"phi", "theta"}),
             ("Bias, n_y", 5, {"ny"}), ("Bias, wind", WIND_ROW, None)]
    printed = {}
    for row in read_results(out, "seed000_tables_ny_printed"):
        sensors = flow(row["sensors"])
        signals = {name for name, settings in sensors.items() if isinstance(settings, dict)}
        wind = "wind_earth_m_s" in flow(row["plant.disturbances"])
        key = (controller_type(row), "wind" if wind and not signals else
               frozenset(signals) if not wind else None)
        printed[key] = row["rms"]
    lines = ["| cell | controller | eq. (23) as printed (n_y sign 1) | n_y sign of Table 1 (-1, "
             "the tables) | paper |", "|---|---|---|---|---|"]
    for label, row_index, signals in cells:
        for controller, title in CONTROLLERS[1:]:
            base_printed = printed[(controller, frozenset())]
            value_printed = printed[(controller, "wind" if signals is None else frozenset(signals))]
            table_cells, side = ours[controller]
            paper_cells, paper_side = PAPER[controller]
            lines.append(f"| {label} | {title.split(': ')[1]} | {entry(value_printed, base_printed)} | "
                         f"{entry(table_cells[row_index][0], side[0])} | "
                         f"{entry(paper_cells[row_index][0], paper_side[0])} |")
    return "\n".join(lines)


def delay_maps(out, value=lambda row: row["rms"]):
    """{(controller label, profile): (actuator delays, rate delays, grid of value(row))}, each grid
    row one rate delay."""
    rows = read_results(out, "seed000_delay_maps") + read_results(out, "seed000_delay_maps_asdf")
    maps = {}
    for row in rows:
        controller = flow(row["controller"])
        label = ("no PCH" if controller["type"] == "indi"
                 else "PCH + ASDF" if controller["sync"]["mode"] == "asdf" else "PCH")
        sensors = flow(row["sensors"])
        key = (label, row["sensors.profile"])
        delays = (sensors["delta_a"]["delay_s"], sensors["p"]["delay_s"])
        maps.setdefault(key, {})[delays] = value(row)
    result = {}
    for key, points in maps.items():
        actuator = sorted({a for a, _ in points})
        rate = sorted({r for _, r in points})
        result[key] = (actuator, rate, [[points[(a, r)] for a in actuator] for r in rate])
    return result


def identification_error(row):
    """Final identified minus true delay mismatch (control periods) of one run: rate_lag_samples
    against (rate delay - actuator delay) / T; positive: a surplus of actuator delay added (seed
    000 Fig. 9's sign). NaN for a run that did not complete."""
    if "rate_lag_samples" not in row["diagnostics"]:
        return math.nan
    sensors = flow(row["sensors"])
    true_mismatch = (sensors["p"]["delay_s"] - sensors["delta_a"]["delay_s"]) / CONTROL_PERIOD_S
    return row["diagnostics"]["rate_lag_samples"] - true_mismatch


def to_ms(values):
    return [1000 * v for v in values]


def heatmap(axes, actuator, rate, grid, title, relative_level, legend=True):
    """One delay map with its colour bar; the legend names the two contour lines and the diagonal."""
    image = axes.pcolormesh(to_ms(actuator), to_ms(rate), grid, shading="nearest", cmap="viridis",
                            vmin=0.15, vmax=0.35)
    axes.figure.colorbar(image, ax=axes, label="rms.total (rad)")
    axes.contour(to_ms(actuator), to_ms(rate), grid, levels=[BOUNDARY], colors="red")
    axes.contour(to_ms(actuator), to_ms(rate), grid, levels=[relative_level], colors="orange",
                 linestyles="dashed")
    axes.plot([0, 250], [0, 250], "w:", linewidth=0.8)
    if legend:
        axes.legend(handles=[
            Line2D([], [], color="red", label=f"rms.total = {BOUNDARY} (the paper's boundary)"),
            Line2D([], [], color="orange", linestyle="dashed",
                   label=f"rms.total = {relative_level:.3f} ({RELATIVE_BOUNDARY} x no delay)"),
            Line2D([], [], color="grey", linestyle="dotted", label="equal delays")],
            fontsize=6.5, loc="upper left", framealpha=0.8)
    axes.set_title(title, fontsize=9)
    axes.set_xlabel("actuator measurement delay (ms)")
    axes.set_ylabel("angular rate measurement delay (ms)")
    return image


def fig6(out):
    """Seed 000 Fig. 6: pitch attitude of INDI (Table 4) and INDI+ with each phenomenon."""
    figure, axes = plt.subplots(3, 2, figsize=(12, 10), sharex=True)
    for panel_axes, (panel, label, _) in zip(axes.flat, study_seed000.FIG6_CASES):
        reference_drawn = False
        for (controller, _), style in zip(study_seed000.FIG6_CONTROLLERS, ["b-", "r-"]):
            with open(out / "fig6" / f"{panel}_{controller}" / "trace.csv", newline="") as stream:
                rows = list(csv.DictReader(stream))
            t = [float(row["t"]) for row in rows]
            trim = float(rows[0]["theta_ref_rad"])
            if not reference_drawn:
                panel_axes.plot(t, [math.degrees(float(row["theta_ref_rad"]) - trim)
                                    for row in rows], "k--", linewidth=0.8, label="reference")
                reference_drawn = True
            panel_axes.plot(t, [math.degrees(float(row["theta_rad"]) - trim) for row in rows],
                            style, linewidth=0.9,
                            label="INDI (Table 4)" if controller == "indi" else "INDI+ (Table 5)")
        panel_axes.set_title(f"Fig. 6{panel}: {label}", fontsize=9)
        panel_axes.set_ylabel("theta - theta_trim (deg)")
        panel_axes.grid(alpha=0.3)
        panel_axes.legend(fontsize=7, loc="lower left")
    for panel_axes in axes[-1]:
        panel_axes.set_xlabel("t (s)")
    figure.tight_layout()
    figure.savefig(FIGURES / "fig6_pitch.png", dpi=100)
    plt.close(figure)


def figures(out):
    FIGURES.mkdir(parents=True, exist_ok=True)
    maps = delay_maps(out)
    profile_name = {"phlab": "with phenomena", "ideal": "without phenomena"}

    def level(label):
        return RELATIVE_BOUNDARY * maps[(label, "ideal")][2][0][0]

    figure, axes = plt.subplots(figsize=(5.5, 4.5))
    heatmap(axes, *maps[("PCH", "phlab")], "INDI with PCH, PH-LAB phenomena (Fig. 7)",
            level("PCH"))
    figure.tight_layout()
    figure.savefig(FIGURES / "fig7_pch_rwp.png", dpi=120)
    plt.close(figure)

    figure, axes = plt.subplots(2, 3, figsize=(16, 9))
    styles = {("PCH", "phlab"): "r-", ("PCH", "ideal"): "r--", ("no PCH", "phlab"): "b-",
              ("no PCH", "ideal"): "b--"}
    for (key, style), panel in zip(styles.items(), [axes[0, 0], axes[0, 1], axes[1, 0], axes[1, 1]]):
        heatmap(panel, *maps[key], f"INDI {key[0]}, {profile_name[key[1]]}", level(key[0]))
        actuator, rate, grid = maps[key]
        axes[0, 2].contour(to_ms(actuator), to_ms(rate), grid, levels=[level(key[0])],
                           colors=style[0], linestyles="solid" if style[1:] == "-" else "dashed")
        axes[0, 2].plot([], [], style, label=f"{key[0]}, {profile_name[key[1]]}")
    axes[0, 2].plot([0, 250], [0, 250], "k:", linewidth=0.8)
    axes[0, 2].set_xlim(0, 250)
    axes[0, 2].set_ylim(0, 250)
    axes[0, 2].legend(fontsize=8)
    axes[0, 2].set_title("boundaries at 1.05 x the no-delay rms (the paper's 0.2, Fig. 8)",
                         fontsize=9)
    axes[0, 2].set_xlabel("actuator measurement delay (ms)")
    axes[0, 2].set_ylabel("angular rate measurement delay (ms)")
    axes[1, 2].axis("off")
    figure.tight_layout()
    figure.savefig(FIGURES / "fig8_boundaries.png", dpi=110)
    plt.close(figure)

    figure, axes = plt.subplots(1, 2, figsize=(11, 4.8), constrained_layout=True)
    figure.suptitle("INDI with PCH and ASDF delay identification (Fig. 10)", fontsize=10)
    for panel, profile in zip(axes, ["phlab", "ideal"]):
        heatmap(panel, *maps[("PCH + ASDF", profile)], profile_name[profile], level("PCH + ASDF"))
    figure.savefig(FIGURES / "fig10_asdf.png", dpi=110)
    plt.close(figure)

    errors = delay_maps(out, identification_error)
    figure, axes = plt.subplots(1, 2, figsize=(12, 5.2), constrained_layout=True)
    figure.suptitle("Final delay identification error after 40 s, INDI with PCH and ASDF (Fig. 9):"
                    " identified - true mismatch, control periods of 10 ms", fontsize=10)
    for panel, profile in zip(axes, ["phlab", "ideal"]):
        actuator, rate, grid = errors[("PCH + ASDF", profile)]
        image = panel.pcolormesh(to_ms(actuator), to_ms(rate), grid, shading="nearest",
                                 cmap="RdBu_r", vmin=-6, vmax=6)
        for i, r in enumerate(rate):
            for j, a in enumerate(actuator):
                if not math.isnan(grid[i][j]):
                    # round() + 0.0: no "-0.0" for a float residue of an exact zero.
                    panel.text(1000 * a, 1000 * r, f"{round(grid[i][j], 6) + 0.0:+.1f}",
                               ha="center", va="center",
                               fontsize=5.5, color="white" if abs(grid[i][j]) > 4 else "black")
        panel.plot([0, 250], [0, 250], "k:", linewidth=0.8)
        panel.set_title(profile_name[profile], fontsize=9)
        panel.set_xlabel("actuator measurement delay (ms)")
        panel.set_ylabel("angular rate measurement delay (ms)")
    figure.colorbar(image, ax=axes, label="identified - true mismatch (periods; + = surplus "
                                          "actuator delay added)")
    figure.savefig(FIGURES / "fig9_identification_error.png", dpi=110)
    plt.close(figure)
    return errors


def error_statistics(errors):
    """Markdown lines: range and spread of the Fig. 9 error per profile."""
    lines = []
    for profile in ["phlab", "ideal"]:
        actuator, rate, grid = errors[("PCH + ASDF", profile)]
        cells = [(grid[i][j], a, r) for i, r in enumerate(rate) for j, a in enumerate(actuator)]
        values = [e for e, _, _ in cells if not math.isnan(e)]
        within = [e for e, a, r in cells if not math.isnan(e) and a + r <= 0.2 + 1e-9]
        lines.append(
            f"- {profile}: {len(values)} of {len(cells)} cells completed; error from "
            f"{min(values):+.1f} to {max(values):+.1f} periods, |error| <= 1.5 in "
            f"{sum(abs(e) <= 1.5 for e in values)}, -1 to +3 (the paper's -10 to 30 ms) in "
            f"{sum(-1 - 1e-9 <= e <= 3 + 1e-9 for e in values)}; up to 200 ms total delay: "
            f"{min(within):+.1f} to {max(within):+.1f}")
    return lines


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else REPO / "build" / "study-seed000")
    tables = markdown_tables(out)
    print(tables)
    errors = figures(out)
    fig6(out)
    import seed000_document  # same directory; imports this module for the tables
    seed000_document.write(out, REPO / "docs" / "studies" / "seed000.md", tables,
                           delay_maps(out), errors)
    print("\n".join(error_statistics(errors)))


if __name__ == "__main__":
    main()
