// `indisim analyze ...`: the stability tools on the command line (docs/reference/cli.md).
//
//   indisim analyze closed-loop [--set KEY=VALUE]... [--variant V]
//       One configuration of seed 000's Fig. 1 loop: spectral radius, verdict, eigenvalues; for
//       SISO also the characteristic polynomial and Jury's verdict. Printed to stdout as
//       `name: value` lines.
//   indisim analyze map --x AXIS:FIRST:LAST:N[:log] --y AXIS:FIRST:LAST:N[:log] --out CSV
//       [--set KEY=VALUE]... [--variant V] [--png PNG] [--no-plot] [--plot-script PY]
//       [--python EXE]
//       A stability map (stability_map.hpp) written as CSV, then drawn to PNG (default: the CSV
//       path with .png) by scripts/plot_stability.py when a python with matplotlib is found.
//   indisim analyze margin [--lambda L] [--beta B] [--tau S] [--tau-a S] [--k-p K]
//       [--G MATRIX --G-hat MATRIX]
//       Seed 003's margins for one configuration: Proposition 1; with --tau-a eqs. (39), (40),
//       (43); with --k-p also lambda_c* and the exact sampled-data boundaries; Proposition 2 for
//       G, G_hat.
//   indisim analyze curves --figure open-loop|closed-loop --out CSV [--points N] [--r-max R]
//       [--tau-max S] [--tau-a S] [--k-p K,K,...] [--png PNG] [--no-plot] [--plot-script PY]
//       Seed 003 Fig. 4 (bounds against r) or Fig. 5 (lambda_c* and the sampled boundary
//       against tau).
// KEY=VALUE: the keys of load_indi_loop_params (sampled_loop.hpp), VALUE parsed as YAML flow; an
// unknown key is an error. V: baseline | derivative_delay | actuator_delay | both (seed 000
// Fig. 3). Bad arguments throw a CLI::ParseError with exit code 2 (app.exit(e) returns 2); an
// output file that cannot be written throws CLI::RuntimeError(1) after printing the reason.
#pragma once

#include <CLI/CLI.hpp>

namespace indisim::analysis {

/// Adds the `analyze` subcommand and its subcommands to `app`. Their callbacks run during
/// app.parse().
void register_analyze_commands(CLI::App& app);

}  // namespace indisim::analysis
