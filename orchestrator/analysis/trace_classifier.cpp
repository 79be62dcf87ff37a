#include "orchestrator/analysis/trace_classifier.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "orchestrator/run_status.hpp"

namespace indisim::analysis {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::size_t column_index(const std::vector<std::string>& header, const std::string& name) {
  const auto found = std::find(header.begin(), header.end(), name);
  return found == header.end() ? header.size() : static_cast<std::size_t>(found - header.begin());
}

// The reference column of a truth column: "_ref" goes between the signal name and its unit
// ("q_rad_s" -> "q_ref_rad_s", "x" -> "x_ref"). Signal names may hold underscores ("delta_e"), so
// every split point is tried, shortest signal name first.
std::size_t reference_index(const std::vector<std::string>& header, const std::string& truth) {
  for (std::size_t split = 1; split <= truth.size(); ++split) {
    if (split < truth.size() && truth[split] != '_') continue;
    const std::size_t index =
        column_index(header, truth.substr(0, split) + "_ref" + truth.substr(split));
    if (index < header.size()) return index;
  }
  throw std::runtime_error("trace has no reference column for '" + truth + "'");
}

double envelope(const std::vector<std::vector<double>>& errors, std::size_t begin,
                std::size_t end) {
  double largest = 0.0;
  for (std::size_t row = begin; row < end; ++row)
    for (const double e : errors[row]) largest = std::max(largest, std::abs(e));
  return largest;
}

}  // namespace

TraceClassifierParams load_trace_classifier_params(const config::ParamReader& reader) {
  TraceClassifierParams p;
  p.window_fraction = reader.real(
      "window_fraction", "fraction of the trace rows in each of the two comparison windows",
      p.window_fraction, {.min = 0.0, .max = 0.5, .min_open = true});
  p.growth_ratio = reader.real(
      "growth_ratio",
      "ratio E_last/E_previous of the error envelopes at or above which the run is unstable",
      p.growth_ratio, {.min = 0.0, .max = 10.0, .min_open = true});
  p.converged_floor =
      reader.real("converged_floor",
                  "error envelope at or below which the run has converged, in the signal's unit",
                  p.converged_floor, {.min = 0.0, .max = 1.0});
  return p;
}

std::vector<std::vector<double>> read_tracking_errors(
    std::istream& trace_csv, const std::vector<std::string>& truth_columns) {
  std::string line;
  if (!std::getline(trace_csv, line)) throw std::runtime_error("trace is empty");
  const std::vector<std::string> header = split_csv_line(line);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (truth, reference) column indices
  for (const std::string& truth : truth_columns) {
    const std::size_t index = column_index(header, truth);
    if (index == header.size()) throw std::runtime_error("trace has no column '" + truth + "'");
    pairs.emplace_back(index, reference_index(header, truth));
  }
  std::vector<std::vector<double>> errors;
  while (std::getline(trace_csv, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_csv_line(line);
    if (fields.size() != header.size())
      throw std::runtime_error("trace row " + std::to_string(errors.size() + 1) + " has " +
                               std::to_string(fields.size()) + " fields, header " +
                               std::to_string(header.size()));
    std::vector<double> row;
    row.reserve(pairs.size());
    for (const auto& [truth, reference] : pairs) {
      // strtod reads "nan" and "inf", which a diverged run may have written.
      row.push_back(std::strtod(fields[reference].c_str(), nullptr) -
                    std::strtod(fields[truth].c_str(), nullptr));
    }
    errors.push_back(std::move(row));
  }
  return errors;
}

TraceVerdict classify_tracking_errors(const std::vector<std::vector<double>>& errors, bool crashed,
                                      const TraceClassifierParams& params) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (crashed) return {false, nan, nan, "crashed"};
  for (const auto& row : errors)
    for (const double e : row)
      if (!std::isfinite(e)) return {false, nan, nan, "non-finite tracking error"};
  const auto window = static_cast<std::size_t>(
      std::floor(params.window_fraction * static_cast<double>(errors.size())));
  if (window < 2)
    throw std::invalid_argument("trace of " + std::to_string(errors.size()) +
                                " rows is too short for two windows of at least 2 rows");
  const std::size_t rows = errors.size();
  TraceVerdict verdict;
  verdict.envelope_previous = envelope(errors, rows - 2 * window, rows - window);
  verdict.envelope_last = envelope(errors, rows - window, rows);
  if (verdict.envelope_last <= params.converged_floor) {
    verdict.stable = true;
    verdict.reason = "converged";
  } else if (verdict.envelope_last >= params.growth_ratio * verdict.envelope_previous) {
    verdict.stable = false;
    verdict.reason = "envelope grows " +
                     config::format_double(verdict.envelope_last / verdict.envelope_previous) + "x";
  } else {
    verdict.stable = true;
    verdict.reason = "envelope decays " +
                     config::format_double(verdict.envelope_last / verdict.envelope_previous) + "x";
  }
  return verdict;
}

TraceVerdict classify_run(const std::filesystem::path& run_dir,
                          const std::vector<std::string>& truth_columns,
                          const TraceClassifierParams& params) {
  const std::filesystem::path summary_path = run_dir / "summary.json";
  YAML::Node summary;
  try {
    // JSON is YAML flow syntax, so yaml-cpp reads summary.json.
    summary = YAML::LoadFile(summary_path.string());
  } catch (const YAML::Exception& error) {
    throw std::runtime_error("cannot read " + summary_path.string() + ": " + error.what());
  }
  const std::string status = summary["status"] ? summary["status"].as<std::string>() : "";
  if (orchestrator::run_status_named(status) != orchestrator::RunStatus::completed)
    throw std::runtime_error(summary_path.string() + ": status '" + status +
                             "', a run that did not complete has no verdict");
  const bool crashed = summary["crashed"] && summary["crashed"].as<bool>();
  std::ifstream trace(run_dir / "trace.csv");
  if (!trace) throw std::runtime_error("cannot open " + (run_dir / "trace.csv").string());
  return classify_tracking_errors(read_tracking_errors(trace, truth_columns), crashed, params);
}

}  // namespace indisim::analysis
