#!/usr/bin/python3
"""Runs the seed 000 real-world-phenomena study (config/studies/seed000_*.yaml) on the Citation.

Each batch file is handed to `indisim batch FILE --out OUT/<file stem>` (DESIGN.md "Batches"), which
writes OUT/<stem>/results.csv and results.sqlite (with the controllers' final diagnostic outputs in
its run_diagnostics table). A directory that already holds a result store is continued with
`--resume`, so an interrupted study runs only the runs that have no row; a completed row is never
run again. --plot then calls scripts/plot_seed000.py on OUT (figures into docs/studies/seed000/,
tables into docs/studies/seed000.md).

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
    if args.plot:
        subprocess.run([sys.executable, str(REPO / "scripts" / "plot_seed000.py"), str(args.out)],
                       check=True)


if __name__ == "__main__":
    main()
