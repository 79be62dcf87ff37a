// Stable or unstable: the verdict on one co-simulation run, from its outputs (the co-simulation
// check of the stability maps).
//
// Criterion. A run is unstable iff
//  1. it crashed (summary.json "crashed": true: a non-finite truth or one outside the scenario's
//     envelope), or a tracking error in the trace is not finite; or
//  2. its tracking-error envelope does not decay: with e_k = ref_k - truth_k (every tracked signal)
//     and E(W) = max over the rows k in window W and the signals of |e_k|, the last window (the
//     final `window_fraction` of the rows) and the window of the same length just before it give
//     E_last >= growth_ratio · E_previous, unless E_last <= converged_floor.
// Why this works: the loops analysed are linear and the reference is a step (or a manoeuvre that
// has ended before the windows), so after the transient e_k is a sum of closed-loop modes ρ_i^k.
// Over a window of N rows the envelope changes by about ρ^N, ρ the spectral radius: it decays iff
// ρ < 1 once the window is longer than the slowest oscillation. growth_ratio = 1 puts the threshold
// on the boundary itself, so only cells with |ρ - 1| of order 1/N (boundary-adjacent ones on the
// maps) can be misjudged. The floor handles a loop that has converged to rounding level, where
// the ratio of two envelopes of rounding noise says nothing; a step error of order 1 reaches
// 1e-9 only after it decayed by nine orders of magnitude, which an unstable loop never does.
//
// Parameters (keys below the reader given to load_trace_classifier_params):
//   window_fraction   fraction of the rows in each of the two windows, (0, 0.5], default 0.25
//   growth_ratio      E_last / E_previous at or above which the run is unstable, (0, 10], default 1
//   converged_floor   envelope at or below which the run has converged, in the signal's unit,
//                     [0, 1], default 1e-9
#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace indisim::analysis {

struct TraceClassifierParams {
  double window_fraction = 0.25;
  double growth_ratio = 1.0;
  double converged_floor = 1e-9;
};

/// Reads the keys listed in the header comment below `reader`; throws config::ConfigError.
TraceClassifierParams load_trace_classifier_params(const config::ParamReader& reader);

struct TraceVerdict {
  bool stable = false;
  double envelope_previous = 0.0;  // E_previous (NaN when not computed: crash or too few rows)
  double envelope_last = 0.0;      // E_last (idem)
  std::string reason;              // why, in words ("crashed", "envelope grows 1.3x", ...)
};

/// Tracking errors ref - truth, one vector per row, of the signals named by their truth columns
/// (e.g. "x", "q_rad_s"); the reference column of "<sig>[_<unit>]" is "<sig>_ref[_<unit>]".
/// Throws std::runtime_error when the CSV lacks a column or a row is malformed.
std::vector<std::vector<double>> read_tracking_errors(
    std::istream& trace_csv, const std::vector<std::string>& truth_columns);

/// The verdict of the criterion above on per-row tracking errors. `crashed` is the run's flag.
/// A run that did not crash needs at least 2 rows per window; throws std::invalid_argument
/// otherwise.
TraceVerdict classify_tracking_errors(const std::vector<std::vector<double>>& errors, bool crashed,
                                      const TraceClassifierParams& params);

/// Reads DIR/summary.json ("crashed") and DIR/trace.csv and classifies the run. Throws
/// std::runtime_error when a file is missing or unreadable, or the run's status is not "completed"
/// (a failed run has no verdict).
TraceVerdict classify_run(const std::filesystem::path& run_dir,
                          const std::vector<std::string>& truth_columns,
                          const TraceClassifierParams& params);

}  // namespace indisim::analysis
