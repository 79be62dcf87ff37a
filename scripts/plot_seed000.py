#!/usr/bin/python3
"""Figures and tables of the seed 000 study from the results of scripts/study_seed000.py.

Reads OUT/seed000_*/results.csv (the DESIGN.md results.csv `indisim batch` writes for each batch
file) and, for Fig. 9, the run_diagnostics table of OUT/seed000_delay_maps_asdf/results.sqlite (each
run's final controller diagnostic outputs, summary.json "controller"), and writes
  docs/studies/seed000/fig7_pch_rwp.png      rms.total over actuator x rate delay, INDI with PCH and
                                             the PH-LAB phenomena (seed 000 Fig. 7)
  docs/studies/seed000/fig8_boundaries.png   the rms.total = 0.2 boundaries with/without PCH and
                                             phenomena, and the four maps behind them (Fig. 8)
  docs/studies/seed000/fig9_identification_error.png
                                             final identified minus true delay mismatch (control
                                             periods) of INDI with PCH and ASDF (Fig. 9)
  docs/studies/seed000/fig10_asdf.png        the same with ASDF delay identification (Fig. 10)
and the Tables 3, 4 and 5 in markdown (ours beside the paper's, relative change against each
baseline) between the `<!-- tables:begin -->` and `<!-- tables:end -->` lines of
docs/studies/seed000.md (also printed), and the Fig. 9 error statistics (printed).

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


def our_tables(out):
    tables = {}
    for controller, _ in CONTROLLERS:
        tables[controller] = ([[NA] * 4 for _ in range(len(GROUPS) + 1)], [NA] * 4)
    for row in read_results(out, "seed000_tables"):
        cells, side = tables[row["controller.type"]]
        position = cell_of(flow(row["sensors"]))
        if position is None:
            side[0] = row["rms"]
        else:
            cells[position[0]][position[1]] = row["rms"]
    for row in read_results(out, "seed000_tables_wind"):
        cells, _ = tables[row["controller.type"]]
        cells[len(GROUPS)][0 if "wind_earth_m_s" in flow(row["plant.disturbances"]) else 1] = row["rms"]
    for row in read_results(out, "seed000_tables_50hz"):
        tables[row["controller.type"]][1][1] = row["rms"]
    for row in read_results(out, "seed000_tables_totals"):
        side = tables[row["controller.type"]][1]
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
        names = [name for name, _ in GROUPS] + ["Wind/Turb."]
        for i, name in enumerate(names):
            row = [f"{entry(cells[i][j], side[0])}<br>{entry(paper_cells[i][j], paper_side[0])}"
                   if not (i == len(GROUPS) and j >= 2) else "n.a." for j in range(4)]
            extra = ["", ""]
            if i < len(side_names):
                extra = [side_names[i], f"{entry(side[i], side[0])}<br>"
                                        f"{entry(paper_side[i], paper_side[0])}"]
            lines.append(f"| {name} | " + " | ".join(row + extra) + " |")
        lines.append("")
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


def heatmap(axes, actuator, rate, grid, title, relative_level):
    image = axes.pcolormesh(to_ms(actuator), to_ms(rate), grid, shading="nearest", cmap="viridis",
                            vmin=0.15, vmax=0.35)
    axes.contour(to_ms(actuator), to_ms(rate), grid, levels=[BOUNDARY], colors="red")
    axes.contour(to_ms(actuator), to_ms(rate), grid, levels=[relative_level], colors="orange",
                 linestyles="dashed")
    axes.plot([0, 250], [0, 250], "w:", linewidth=0.8)
    axes.set_title(title, fontsize=9)
    axes.set_xlabel("actuator measurement delay (ms)")
    axes.set_ylabel("angular rate measurement delay (ms)")
    return image


def figures(out):
    FIGURES.mkdir(parents=True, exist_ok=True)
    maps = delay_maps(out)
    profile_name = {"phlab": "with phenomena", "ideal": "without phenomena"}

    def level(label):
        return RELATIVE_BOUNDARY * maps[(label, "ideal")][2][0][0]

    figure, axes = plt.subplots(figsize=(5.5, 4.5))
    image = heatmap(axes, *maps[("PCH", "phlab")], "INDI with PCH, PH-LAB phenomena (Fig. 7)",
                    level("PCH"))
    figure.colorbar(image, label="rms.total (rad)")
    figure.tight_layout()
    figure.savefig(FIGURES / "fig7_pch_rwp.png", dpi=120)
    plt.close(figure)

    figure, axes = plt.subplots(2, 3, figsize=(14, 8.5))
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
        image = heatmap(panel, *maps[("PCH + ASDF", profile)], profile_name[profile],
                        level("PCH + ASDF"))
    figure.colorbar(image, ax=axes, label="rms.total (rad)")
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
    document = REPO / "docs" / "studies" / "seed000.md"
    if document.exists():
        text = document.read_text()
        begin, end = "<!-- tables:begin -->", "<!-- tables:end -->"
        if begin in text and end in text:
            head, rest = text.split(begin, 1)
            document.write_text(head + begin + "\n" + tables + "\n" + end + rest.split(end, 1)[1])
    errors = figures(out)
    print("\n".join(error_statistics(errors)))


if __name__ == "__main__":
    main()
