#!/usr/bin/python3
"""Runs the seed 000 real-world-phenomena study (config/studies/seed000_*.yaml) on the Citation.

Each batch file is handed to `indisim batch FILE --out OUT/<file stem>` (docs/reference/batches.md), which
writes OUT/<stem>/results.csv and results.sqlite (with the controllers' final diagnostic outputs in
its run_diagnostics table). A directory that already holds a result store is continued with
`--resume`, so an interrupted study runs only the runs that have no row; a completed row is never
run again. Seed 000 Fig. 6 (the pitch response of INDI and INDI+ to each phenomenon that degrades
INDI) takes one `indisim run` per curve into OUT/fig6/<case>_<controller>/ (kept, as the figure
needs the traces; an existing summary.json is not run again). --plot then calls
scripts/plot_seed000.py on OUT (figures into docs/studies/seed000/, tables into
docs/studies/seed000.md).

Usage (from the repository root, stdlib only):
  /usr/bin/python3 scripts/study_seed000.py [--indisim build/bin/indisim] [--out build/study-seed000]
      [--lanes N] [--runs-per-lane R] [--plot] [BATCH.yaml ...]
Without batch files it runs every config/studies/seed000_*.yaml.
"""

import argparse
import pathlib
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent
SCENARIO = REPO / "config" / "scenarios" / "citation_3211.yaml"
WIND = "plant.disturbances.wind_earth_m_s=[14.433756729740644, 14.433756729740644, 14.433756729740644]"
TURBULENCE = "plant.disturbances.turbulence={enabled: true, sigma_m_s: 1, length_m: 150}"
# Seed 000 Fig. 6: (panel, label, --set assignments). The constant wind meets the aircraft trimmed in
# still air; f is the Total of Tables 4 and 5 (Table 2's phenomena, the wind and the turbulence).
FIG6_CASES = [
    ("a", "actuator measurement bias", [f"sensors.{s}.bias=0.0045" for s in
                                        ("delta_a", "delta_e", "delta_r")]),
    ("b", "constant wind", [WIND, "plant.trim.in_wind=false"]),
    ("c", "angular rate noise", [f"sensors.{s}.noise_variance=4.0e-7" for s in "pqr"]),
    ("d", "angular rate delay", [f"sensors.{s}.delay_s=0.128" for s in "pqr"]),
    ("e", "actuator measurement delay", [f"sensors.{s}.delay_s=0.0397" for s in
                                         ("delta_a", "delta_e", "delta_r")]),
    ("f", "all phenomena", ["sensors.profile=phlab", WIND, TURBULENCE, "plant.trim.in_wind=false"]),
]
# The Table 4 INDI (config/studies/seed000_tables.yaml) and INDI+.
FIG6_CONTROLLERS = [
    ("indi", ["controller.type=indi", "controller.pch={enabled: true, K_P: [7, 6, 7], K_I: [0, 0, 0]}",
              "controller.inner={K_P: [20, 20, 20], K_I: [1.4, 1.2, 1.4]}"]),
    ("indi_plus", ["controller.type=indi_plus"]),
]


def run_batch_file(indisim, batch_file, out, lanes, runs_per_lane):
    resume = ["--resume"] if (out / "results.sqlite").exists() else []
    command = [str(indisim), "batch", str(batch_file), "--out", str(out), "--lanes", str(lanes),
               "--runs-per-lane", str(runs_per_lane), "--keep-traces", "failed", *resume]
    print(" ".join(command), flush=True)
    # Exit 1: the batch stopped early (every lane kept losing a component); the rows it has are
    # kept, and running the study again resumes it.
    if subprocess.run(command).returncode != 0:
        raise SystemExit(f"{batch_file.name}: indisim batch did not complete every run; run the "
                         "study again to resume it")


def run_fig6(indisim, out):
    for panel, _, assignments in FIG6_CASES:
        for controller, controller_assignments in FIG6_CONTROLLERS:
            run_dir = out / "fig6" / f"{panel}_{controller}"
            if (run_dir / "summary.json").exists():
                continue
            command = [str(indisim), "run", str(SCENARIO), "--mode", "inprocess", "--out",
                       str(run_dir)]
            for assignment in controller_assignments + assignments:
                command += ["--set", assignment]
            print(" ".join(command), flush=True)
            if subprocess.run(command, stdout=subprocess.DEVNULL).returncode != 0:
                raise SystemExit(f"Fig. 6 run {run_dir.name} failed")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("batch_files", nargs="*", type=pathlib.Path)
    parser.add_argument("--indisim", type=pathlib.Path, default=REPO / "build" / "bin" / "indisim")
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "build" / "study-seed000")
    parser.add_argument("--lanes", type=int, default=2, help="indisim batch --lanes")
    # Eight runs per lane travel as one wave (one sample per hop): about four times the runs per
    # second of one, with the same numbers (docs/studies/seed000.md).
    parser.add_argument("--runs-per-lane", type=int, default=8, help="indisim batch --runs-per-lane")
    parser.add_argument("--plot", action="store_true", help="then run scripts/plot_seed000.py")
    args = parser.parse_args()
    files = args.batch_files or sorted((REPO / "config" / "studies").glob("seed000_*.yaml"))
    for batch_file in files:
        run_batch_file(args.indisim.resolve(), batch_file.resolve(), args.out / batch_file.stem,
                       args.lanes, args.runs_per_lane)
    if not args.batch_files:
        run_fig6(args.indisim.resolve(), args.out)
    if args.plot:
        subprocess.run([sys.executable, str(REPO / "scripts" / "plot_seed000.py"), str(args.out)],
                       check=True)


if __name__ == "__main__":
    main()
