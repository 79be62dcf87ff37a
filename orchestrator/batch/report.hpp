// Batch reports (`indisim report DIR`, also written at the end of every batch).
//
// For each sweep point (one group when the batch has no sweep) and each metric (rms.total,
// rms.<sig>, max_abs.<sig>) over the completed runs with a finite value: count, mean, std (sample,
// n − 1; 0 for one run), min, p5, p50, p95, max. Percentiles interpolate linearly between order
// statistics (p = (n − 1)·q, Hyndman and Fan type 7, numpy's default). Written as DIR/report.md (to
// 4 significant digits, with each metric's unit, linking the plots) and DIR/report.csv (exact);
// plots (DIR/plots/*.png: per metric a box plot with one box per sweep point, per Monte Carlo
// variable a scatter against rms.total) come from scripts/plot_batch.py (matplotlib).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "orchestrator/batch/result_store.hpp"

namespace indisim::batch {

struct MetricStats {
  std::string name;
  std::size_t count = 0;
  double mean = 0, std = 0, min = 0, p5 = 0, p50 = 0, p95 = 0, max = 0;
};

/// The non-empty lines of `text` (the list format of the store's meta "varied_keys", "sweep_keys").
std::vector<std::string> split_lines(const std::string& text);

/// `value` to 4 significant digits, as report.md prints every statistic ("%.4g":
/// 0.1037, 1.235e+04).
std::string significant4(double value);

/// Statistics of `values` (finite values only; count 0 when none).
MetricStats describe(const std::string& name, std::vector<double> values);

struct GroupReport {
  std::vector<std::pair<std::string, std::string>> sweep;  // key path -> value text
  std::size_t runs = 0, failed = 0, crashed = 0;
  std::vector<MetricStats> metrics;
};

/// Groups `rows` by the values of `sweep_keys`, in order of first appearance (run index order).
std::vector<GroupReport> build_report(const std::vector<StoredRun>& rows,
                                      const std::vector<std::string>& sweep_keys);

/// Whether a report draws its plots (DIR/plots/, a matplotlib script: about a second and a half of
/// CPU) or only writes its tables, for batches run by scripts that read the tables.
enum class ReportPlots { drawn, skipped };

/// Writes DIR/report.md and DIR/report.csv from DIR/results.sqlite (each complete or absent, as
/// common/output_file.hpp writes them) and, unless `plots` is skipped, runs the plot script;
/// throws when a file cannot be written. Plots of an earlier report are removed either way, so
/// report.md links only its own.
/// Returns a warning when the plots could not be made (the tables are written regardless).
std::string write_report(const std::filesystem::path& directory, ReportPlots plots);

}  // namespace indisim::batch
