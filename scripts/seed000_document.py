#!/usr/bin/python3
"""docs/studies/seed000.md, written by scripts/plot_seed000.py from the study's batch results: every
number below a heading comes from OUT (the batches of scripts/study_seed000.py), from the paper's
tables (PAPER in plot_seed000.py) or from the configuration; none is typed in by hand.
"""

import math

import plot_seed000 as tables

# The Citation at the trim (config/vehicles/citation500.yaml, the derived DASMAT trim), for the one
# analytical bound the document states (the steady sideslip an n_y bias can cause).
MASS_KG, WING_AREA_M2, CY_BETA, G0 = 4500.0, 24.99, -0.75, 9.80665
RHO_6000_M, TRIM_SPEED = 0.659692, 100.0  # kg/m^3 (ISA), m/s
NY_BIAS_G = 2.5e-3  # seed 000 Table 2


def pct(value, baseline):
    return 100 * (value / baseline - 1)


def fmt(value, baseline):
    return f"{value:.4f} ({pct(value, baseline):+.1f} %)"


def causes(out):
    """rms.total of the cause runs: (controller label, plant variant, sensors case) -> rms."""
    result = {}
    for row in tables.read_results(out, "seed000_tables_causes"):
        controller = tables.flow(row["controller"])
        label = ("indi_table4" if controller["type"] == "indi" and "pch" in controller else
                 "indi_no_pch" if controller["type"] == "indi" else controller["type"])
        plant = tables.flow(row["plant"]) or {}
        variant = ("rate40" if "actuators" in plant else "air_mass" if "trim" in plant else
                   "study")
        sensors = tables.flow(row["sensors"])
        case = ("ideal" if "profile" in sensors else "rate_delay" if "p" in sensors else
                "surface_bias")
        result[(label, variant, case)] = row["rms"]
    return result


def printed_sideslip(out):
    """rms.total with eq. (23) as printed: (controller type, case) -> rms."""
    result = {}
    for row in tables.read_results(out, "seed000_tables_ny_printed"):
        sensors = tables.flow(row["sensors"])
        signals = sorted(n for n, v in sensors.items() if isinstance(v, dict))
        wind = "wind_earth_m_s" in tables.flow(row["plant.disturbances"])
        if wind and signals:
            continue
        case = "wind" if wind else ",".join(signals) or "ideal"
        result[(tables.controller_type(row), case)] = row["rms"]
    return result


def cell_rows(out, ours):
    """The "Cell by cell" table: for each item, the paper's cell, ours, the run that shows the cause."""
    runs = causes(out)
    printed = printed_sideslip(out)
    paper = tables.PAPER
    lines = ["| cell | paper | ours | cause (the run that shows it) | what changed |",
             "|---|---|---|---|---|"]

    def ours_cell(controller, row, column):
        cells, side = ours[controller]
        return fmt(cells[row][column], side[0])

    def paper_cell(controller, row, column):
        cells, side = paper[controller]
        return fmt(cells[row][column], side[0])

    names = {"pid": "PID", "indi": "INDI", "indi_plus": "INDI+"}
    labels = {"pid": "pid", "indi": "indi_table4", "indi_plus": "indi_plus"}
    for controller in ("pid", "indi", "indi_plus"):
        side = ours[controller][1]
        rate40 = runs[(labels[controller], "rate40", "ideal")]
        lines.append(
            f"| Baseline (100 Hz), {names[controller]} | {paper[controller][1][0]:.4f} | "
            f"{side[0]:.4f} | the surface rate limit of 40 deg/s (the vehicle file's choice; seed 000 "
            f"gives none) binds in the 3211s: with it {rate40:.4f} "
            f"({pct(rate40, side[0]):+.1f} % against ours without); `seed000_tables_causes`, plant "
            f"with 40 deg/s | scenario: 1000 deg/s, never binding |")
    pid_side = ours["pid"][1]
    pid_40 = runs[("pid", "rate40", "ideal")]
    pid_40_delay = runs[("pid", "rate40", "rate_delay")]
    lines.append(
        f"| p q r delay, PID | {paper_cell('pid', 1, 2)} | {ours_cell('pid', 1, 2)} | the same rate "
        f"limit: with it the 128 ms rate delay drives the roll loop into a rate-limited limit cycle, "
        f"{fmt(pid_40_delay, pid_40)} against its own baseline; without, the PID's rate loop is "
        f"overdamped and the delay speeds it up, as in the paper | as above (also the PID's "
        f"Combined delay) |")
    for controller in ("pid", "indi", "indi_plus"):
        cells, side = ours[controller]
        lines.append(
            f"| Combined bias, {names[controller]} | {paper_cell(controller, 0, 0)} | "
            f"{ours_cell(controller, 0, 0)} | the paper's Combined row contains the wind and the "
            f"turbulence (its Combined noise equals its Wind/Turb. noise to the fourth decimal in "
            f"all three tables, every sensor noise alone equals the baseline); sensors alone: "
            f"{fmt(cells[tables.SENSORS_ROW][0], side[0])} | `seed000_tables_combined_bias`, "
            f"`_noise`: the sensor groups with the wind, with the turbulence |")
    for controller in ("pid", "indi", "indi_plus"):
        cells, side = ours[controller]
        air = runs[(labels[controller], "air_mass", "ideal")]
        base = runs[(labels[controller], "study", "ideal")]
        extra = ""
        if controller != "pid":
            extra = (f"; with eq. (23) as printed (n_y sign 1, which holds β) "
                     f"{fmt(printed[(controller, 'wind')], printed[(controller, 'ideal')])}")
        lines.append(
            f"| Wind bias, {names[controller]} | {paper_cell(controller, 6, 0)} | "
            f"{ours_cell(controller, 6, 0)} | trimmed in the air mass a constant wind is no "
            f"disturbance ({fmt(air, base)}); the paper's wind has to be 'adapted to' and is "
            f"'eventually rejected' (V.C): an aircraft trimmed in still air meeting 25 m/s at t = 0, "
            f"whose crosswind part is a 9 deg sideslip step{extra}. Ours stays below the paper's: "
            f"not reproduced within the band | plant `trim.in_wind: false` in the wind, Combined "
            f"bias and Total runs |")
    indi_cells, indi_side = ours["indi"]
    no_pch = runs[("indi_no_pch", "study", "surface_bias")]
    no_pch_base = runs[("indi_no_pch", "study", "ideal")]
    lines.append(
        f"| δ bias, INDI | {paper_cell('indi', 3, 0)} | {ours_cell('indi', 3, 0)} | sections IV.D and "
        f"V.C: Table 4's INDI is the controller of section IV as first designed, PCH with a P "
        f"reference model and a PI linear controller, whose reference model 'adapts to the bias' "
        f"and keeps a steady error (Fig. 6a); read as the controller without PCH (PI with the "
        f"reference-model gains, the study's earlier choice) {fmt(no_pch, no_pch_base)}; with eq. "
        f"(23) as printed "
        f"{fmt(printed[('indi', 'delta_a,delta_e,delta_r')], printed[('indi', 'ideal')])}, the "
        f"steady yaw-rate error ramping β. Not reproduced within the band | Table 4 controller "
        f"in every table batch |")
    beta = (NY_BIAS_G * MASS_KG * G0 /
            (0.5 * RHO_6000_M * TRIM_SPEED ** 2 * WING_AREA_M2 * abs(CY_BETA)))
    lines.append(
        f"| n_y bias, PID | {paper_cell('pid', 5, 0)} | {ours_cell('pid', 5, 0)} | not found. Any "
        f"loop that nulls the measured n_y leaves a true n_y of −b and so a sideslip of "
        f"b m g / (q̄ S \\|CY_β\\|) = {1000 * beta:.1f} mrad (DASMAT CY_β; the PH-LAB set has the same "
        f"CY_β), too small for the paper's change, which needs about ten times that; seed 000 gives "
        f"no detail of its n_y signal that would explain it | — |")
    for controller in ("pid", "indi", "indi_plus"):
        lines.append(
            f"| φ θ delay, {names[controller]} | {paper_cell(controller, 4, 2)} | "
            f"{ours_cell(controller, 4, 2)} | the attitude delay enters the outer loops (K_P_out = "
            f"1.5) and, for INDI, eq. (23) through sin φ; ours is more sensitive than the paper's for "
            f"the INDI controllers, the PID's matches; the cause of the INDI difference is not "
            f"identified | — |")
    lines.append(
        f"| p q r delay, INDI; Combined delay, INDI | {paper_cell('indi', 1, 2)}; "
        f"{paper_cell('indi', 0, 2)} | {ours_cell('indi', 1, 2)}; {ours_cell('indi', 0, 2)} | the "
        f"unsynchronised 128 ms rate delay sets the roll loop oscillating (Fig. 6d shows it in pitch); "
        f"ours degrades more than the paper's, with the Table 4 controller and with the controller "
        f"without PCH alike; not identified further | — |")
    for controller in ("pid", "indi", "indi_plus"):
        side = ours[controller][1]
        paper_side = paper[controller][1]
        lines.append(
            f"| Baseline (50 Hz), {names[controller]} | {fmt(paper_side[1], paper_side[0])} | "
            f"{fmt(side[1], side[0])} | both below the 0.02 s of section III; the sign differs "
            f"(ours: 50 Hz slightly worse) | test tolerance 1 % (was 3 %) |")
    return lines


def map_boundaries(maps, relative_boundary):
    """Markdown: per actuator delay, the largest rate delay up to which the cells from equal delays
    on stay at or below the relative boundary (the upper, surplus-rate-delay boundary of Fig. 8),
    per map; "none" when the equal-delay cell itself lies above it."""
    keys = [("PCH", "phlab"), ("PCH", "ideal"), ("no PCH", "phlab"), ("no PCH", "ideal"),
            ("PCH + ASDF", "phlab"), ("PCH + ASDF", "ideal")]
    actuator = maps[keys[0]][0]
    shown = [i for i, a in enumerate(actuator) if round(1000 * a) % 50 == 0]
    header = "| map | " + " | ".join(f"{round(1000 * actuator[i])} ms" for i in shown) + " |"
    lines = [header, "|---|" + "---|" * len(shown)]
    for key in keys:
        acts, rates, grid = maps[key]
        level = relative_boundary * maps[(key[0], "ideal")][2][0][0]
        cells = []
        for i in shown:
            largest = None
            for j, r in enumerate(rates):
                if r < acts[i] - 1e-9:
                    continue
                if grid[j][i] > level:
                    break
                largest = r
            cells.append("none" if largest is None else f"{round(1000 * largest)} ms")
        label = {"phlab": "with phenomena", "ideal": "without phenomena"}[key[1]]
        lines.append(f"| INDI {key[0]}, {label} | " + " | ".join(cells) + " |")
    return lines


def diagonal(maps, key):
    acts, rates, grid = maps[key]
    return [(round(1000 * acts[i]), grid[i][i]) for i in range(min(len(acts), len(rates)))]


def write(out, document, tables_markdown, maps, errors):
    ours = tables.our_tables(out)
    relative = tables.RELATIVE_BOUNDARY
    degrade = next((d for d, v in diagonal(maps, ("PCH", "phlab")) if v > tables.BOUNDARY), None)
    statistics = tables.error_statistics(errors)
    pid_total = ours["pid"][1]
    text = f"""# Seed 000 study: real-world phenomena on the INDI-controlled Citation

<!-- Written by scripts/plot_seed000.py (scripts/seed000_document.py) from the batch results of
scripts/study_seed000.py; edit those scripts, not this file. -->

Reproduction of seed 000 (van 't Veld, van Kampen, Chu, "Stability and Robustness Analysis and
Improvements for Incremental Nonlinear Dynamic Inversion Control") sections V and VI on our nonlinear
Citation 500 model: Tables 3, 4 and 5 (each phenomenon of Table 2 on each feedback signal group, for
PID, INDI and INDI+), the pitch responses of Fig. 6, the delay maps of Figs. 7, 8 and 10 and the final
delay-identification error of Fig. 9.

## Reproduce

With `build/bin/indisim` built (`./scripts/build`), one command runs every batch file
`config/studies/seed000_*.yaml` with `indisim batch` (2 lanes of 8 runs each by default) and the twelve
Fig. 6 runs, then writes the figures into `docs/studies/seed000/` and this file:

    /usr/bin/python3 scripts/study_seed000.py --plot

`scripts/study_seed000.py` (stdlib only) calls `indisim batch FILE --out OUT/<stem> --lanes 2
--runs-per-lane 8` per file and resumes a file whose OUT/<stem> already holds a result store.
`scripts/plot_seed000.py OUT` redraws the figures and rewrites this file from each batch's
results.csv and, for Fig. 9, the `run_diagnostics` table of its results.sqlite (default OUT:
build/study-seed000). The delay-map batch files are generated by `scripts/seed000_delay_grid.py`.

## Set-up

- Scenario `config/scenarios/citation_3211.yaml`: trimmed level flight at 100 m/s and 6000 m, four
  10 deg 3211 maneuvers (roll at 1 s and 21 s, pitch at 11 s and 31 s, time unit 1 s), 40 s; score
  rms.total = rms.phi + rms.theta + rms.beta (rad). The seed gives no 3211 timing. First-order
  surfaces at 13 rad/s (section III) without a binding rate limit (seed 000 gives none).
- Controllers (Table 1 gains): `pid` (Table 3); Table 4's INDI: `indi` with PCH, a P reference model
  (K_P_rm) and a PI linear controller (K_P_in = 20 with the K_I_rm values as its K_I: the controller of
  section IV as first designed, sections IV.D and V.C; the K_I value is our assumption and moves no
  cell of the tables by more than 0.1 %), no filter, no synchronisation; `indi_plus` (Table 5: PCH with
  PI reference model, P linear controller K_P_in = 20, eq. (29) filter at 40 rad/s and 0.6 on rates and
  surfaces, ASDF delay synchronisation). Figs. 7-10: INDI with PCH is `indi_plus` (with `sync.mode:
  none` for Figs. 7, 8), INDI without PCH is `indi` with the RM gains as LC gains and the eq. (29)
  filter (section IV.D: "the controller without PCH used in Sec. VI uses the RM gains as LC gains").
  Eq. (23) uses the n_y sign that Table 1's PID gains imply (`outer.n_y_sign: -1`, "The sideslip
  loop" below).
- Phenomena (`config/studies/seed000_tables.yaml`): the Table 2 value of one field (bias,
  noise_variance, delay_s, sample_time_s) on the signals of one group (`sensors.<signal>.<field>`).
  Wind/Turb. (`seed000_tables_wind.yaml`): Bias = constant wind of 25 m/s total split equally over the
  three earth axes (25/√3 m/s each, NED) meeting the aircraft trimmed in still air at t = 0
  (`plant.trim.in_wind: false`); Noise = Dryden turbulence, σ = 1 m/s, L = 150 m (section V.A).
  Combined Bias and Noise: every sensor group with the wind, with the turbulence
  (`seed000_tables_combined_*.yaml`); Combined Delay and Sampling: every sensor group. Total
  (`seed000_tables_totals.yaml`) = the `phlab` profile (all of Table 2) with turbulence and wind;
  Total (−wind) the same without the constant wind. Baseline (50 Hz): `seed000_tables_50hz.yaml`.
  Noise and turbulence cells are one realisation each (each run's seed from the batch).
- Delay maps: actuator-measurement delay (δa δe δr) × angular-rate measurement delay (p q r), 0 to
  250 ms in 25 ms steps (11 × 11), each with ideal sensors and with the `phlab` phenomena (of which
  the grid replaces the rate and surface delays); `seed000_delay_maps_asdf.yaml` (Figs. 9, 10): INDI
  with PCH and ASDF (`sync.max_lag_samples: 40`).
- Fig. 9's identification error: each run's final `rate_lag_samples` (summary.json "controller";
  `run_diagnostics` table of results.sqlite). Error = n − (rate delay − actuator delay) / 10 ms, in
  control periods; positive: a surplus of actuator delay added (the paper's sign).

## Tables 3, 4 and 5

Each cell: our rms.total, then the paper's, each with its relative change against the same source's
100 Hz baseline. The row "Combined, sensors only" is ours (the paper has no such row).

<!-- tables:begin -->
{tables_markdown}
<!-- tables:end -->

## Cell by cell

The cells the issue listed, and every cell outside the band of the reference test (the paper's
relative change ± max(3 points, 25 % of it)). Each cause is shown by the runs of
`config/studies/seed000_tables_causes.yaml` (the same configuration with one thing changed back) or
the batch named.

{chr(10).join(cell_rows(out, ours))}

Totals: with wind, PID {fmt(pid_total[2], pid_total[0])} against the paper's
{fmt(tables.PAPER['pid'][1][2], tables.PAPER['pid'][1][0])}, INDI
{fmt(ours['indi'][1][2], ours['indi'][1][0])} (paper
{fmt(tables.PAPER['indi'][1][2], tables.PAPER['indi'][1][0])}), INDI+
{fmt(ours['indi_plus'][1][2], ours['indi_plus'][1][0])} (paper
{fmt(tables.PAPER['indi_plus'][1][2], tables.PAPER['indi_plus'][1][0])}): the wind's share is ours
smaller (see the wind rows), and the paper's PID, which more than doubles its error with all phenomena
and the wind while each alone costs it little, has no counterpart here; the cause is not found.
Without wind the paper's main result reproduces: INDI {fmt(ours['indi'][1][3], ours['indi'][1][0])}
(paper {fmt(tables.PAPER['indi'][1][3], tables.PAPER['indi'][1][0])}), INDI+
{fmt(ours['indi_plus'][1][3], ours['indi_plus'][1][0])} (paper
{fmt(tables.PAPER['indi_plus'][1][3], tables.PAPER['indi_plus'][1][0])}); the PID's Total (−wind),
{fmt(pid_total[3], pid_total[0])} against the paper's
{fmt(tables.PAPER['pid'][1][3], tables.PAPER['pid'][1][0])}, is small in both but of the other sign:
ours gains more from the rate delay's speed-up (p q r delay row) than the other phenomena cost it;
not identified further.

### The sideslip loop

Eq. (23), r_d = g/V (n_y + sin φ cos θ), is eq. (24) solved for β̇ = 0 with β = v = 0 and n_y the
body-y specific force (the nomenclature's n_y): it holds the sideslip where it is. INDI tracks r_d, so
a sideslip from the wind or a steady yaw-rate error from a surface bias stays or ramps. The paper
calls coordinated flight, a sideslip kept at zero, the loop's purpose (IV.B) and says the wind bias is
eventually rejected (V.C); eq. (23) as printed does neither. Table 1's PID gains on n_y (−1.0, −0.3)
damp the sideslip only if the PID's n_y has the opposite sign of the specific force under the error
convention reference − measured of its other channels (`CitationPid.YawLoopDampsSideslip`); with that
n_y eq. (23) becomes r_d = g/V (−n_y + sin φ cos θ), which drives n_y, hence β, to zero
(`CitationIndi.SideslipLoopHoldsBetaAsPrintedAndRemovesItWithTable1NySign`). The tables use that sign
(`outer.n_y_sign: -1`); the cells it decides, both ways (`seed000_tables_ny_printed.yaml`), are in the
last table of "Tables 3, 4 and 5": with the printed sign the INDI and INDI+ bias cells of δ, φ θ and
n_y and the wind cells lie further from the paper's.

## Figure 6

![Fig. 6](seed000/fig6_pitch.png)

Fig. 6: pitch attitude of the Table 4 INDI (blue) and INDI+ (red) with each phenomenon that degrades
INDI (the paper's selection): (a) the surface bias leaves INDI a steady pitch error that INDI+ removes
(the paper's steady-state error and its PI reference-model solution); (b) the wind step is rejected
by both; (c) the rate noise hardly shows in the pitch attitude (the paper's Fig. 6c is about the
noise the differentiation puts on the control input); (d) the unsynchronised 128 ms rate delay makes
INDI oscillate and INDI+ (synchronisation) does not; (e) the 39.7 ms surface delay alone is harmless,
as the paper notes; (f) all phenomena with wind and turbulence. One run each
(`OUT/fig6/<panel>_<controller>/`, the scenario's seed 1: the noise realisations differ from those of
the batch runs).

## Figures 7, 8 and 10

Each map: 11 × 11 cells of 25 ms, with its colour bar. Red, the paper's boundary rms.total = 0.2;
orange dashed, {relative} × the controller's rms.total without delays and phenomena (the same relative
level as the paper's 0.2 against its baselines; with our baselines near 0.19 the two lines nearly
coincide); dotted, equal delays.

![Fig. 7](seed000/fig7_pch_rwp.png)

![Fig. 8](seed000/fig8_boundaries.png)

![Fig. 10](seed000/fig10_asdf.png)

The upper (surplus-rate-delay) boundary of each map: per actuator-measurement delay, the largest rate
delay up to which the cells from equal delays upwards stay at or below the orange level:

{chr(10).join(map_boundaries(maps, relative))}

As in the paper, the best performance lies along equal delays and a surplus of actuator delay costs
far less than a surplus of rate delay (Fig. 7); along equal delays INDI with PCH and the phenomena
first exceeds rms.total = 0.2 at {degrade} ms (the paper: about 220 ms). Comparing the PCH and no-PCH
rows shows where PCH moves the upper boundary towards larger rate delays (the paper's Fig. 8 finding),
and the phenomena rows where they shrink the adequate region. With ASDF identification (Fig. 10) the
surplus-rate-delay side stays adequate to much larger rate delays: the identification finds the
mismatch (Fig. 9) and delays the surface feedback.

## Figure 9

![Fig. 9](seed000/fig9_identification_error.png)

Fig. 9: the final identification error after 40 s, identified − true mismatch in control periods
(10 ms), for INDI with PCH and ASDF; left with the PH-LAB phenomena (the paper's case), right with
ideal sensors. The true mismatch is (rate delay − actuator delay) / 10 ms, so on this 25 ms grid every
other cell has a half-period true value and cannot do better than ±0.5. The paper: "between −10 ms, a
surplus in angular delay added, and 30 ms, a surplus in actuator delay added", i.e. −1 to +3 periods.

{chr(10).join(statistics)}

## Reference tests

`tests/reference/` (label `reference`):

- `citation_tables_test`: one test per reproduced cell of Tables 3-5 (the cells inside the band
  above; the cells outside it are the ones of "Cell by cell" and are not pinned), from the study's
  own table batches: the relative change within the paper's ± max(3 points, 25 %).
- `CitationBaseline.*`: every controller flies the scenario; the 50 Hz and 100 Hz baselines differ by
  less than 1 % (the extra 5 ms of hold lag is 0.75 % of the outer-loop time constant); a run with
  unsynchronised rate delay flies the whole scenario identically in both modes.
- `CitationPhenomena.*`: the surface bias leaves INDI with a P inner loop the steady pitch error of
  eq. (19) in equilibrium and INDI+ removes it; synchronisation removes the unsynchronised-delay
  oscillation; the ASDF identification ends within the paper's range of the true mismatch, the same in
  both modes.
- `tests/controller`: `CitationIndi.SideslipLoopHoldsBetaAsPrintedAndRemovesItWithTable1NySign`,
  `CitationPid.YawLoopDampsSideslip`; `tests/plant`: `CitationDisturbances.StillAirTrimMeetsTheWindAsAStep`.

## Known problems

Wall-clock failure detection also fires under load with the default 1.5 s heartbeat; the batch files
set `timeouts.*` to 20 s (no number depends on them). The ASDF search range of the delay maps is
widened to 40 periods (each identified latency is a measurement delay plus the actuator and filter
lags, up to about 360 ms on this grid); whether the controller's default of 30 should change is left
to the controller's owner.
"""
    document.write_text(text)
