#include "orchestrator/batch/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/config.hpp"
#include "common/data_files.hpp"
#include "common/output_file.hpp"

namespace indisim::batch {
namespace fs = std::filesystem;

namespace {

double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const auto above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

std::string shell_quote(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream stream(text);
  for (std::string line; std::getline(stream, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

MetricStats describe(const std::string& name, std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  MetricStats s;
  s.name = name;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  s.min = values.front();
  s.max = values.back();
  s.p5 = quantile(values, 0.05);
  s.p50 = quantile(values, 0.50);
  s.p95 = quantile(values, 0.95);
  return s;
}

std::vector<GroupReport> build_report(const std::vector<StoredRun>& rows,
                                      const std::vector<std::string>& sweep_keys) {
  std::vector<GroupReport> groups;
  std::map<std::vector<std::string>, std::size_t> group_of;
  std::vector<std::map<std::string, std::vector<double>>> values;
  std::vector<std::vector<std::string>> metric_order;
  for (const auto& row : rows) {
    std::vector<std::string> point;
    for (const auto& key : sweep_keys) {
      const auto found = std::find_if(row.varied.begin(), row.varied.end(),
                                      [&](const auto& kv) { return kv.first == key; });
      point.push_back(found == row.varied.end() ? std::string() : found->second);
    }
    auto [it, inserted] = group_of.try_emplace(point, groups.size());
    if (inserted) {
      GroupReport group;
      for (std::size_t i = 0; i < sweep_keys.size(); ++i)
        group.sweep.emplace_back(sweep_keys[i], point[i]);
      groups.push_back(std::move(group));
      values.emplace_back();
      metric_order.emplace_back();
    }
    const std::size_t g = it->second;
    ++groups[g].runs;
    if (row.status != orchestrator::RunStatus::completed) {
      ++groups[g].failed;
      continue;
    }
    if (row.crashed) ++groups[g].crashed;
    for (const auto& [name, value] : row.metrics) {
      if (!values[g].contains(name)) metric_order[g].push_back(name);
      values[g][name].push_back(value);
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const auto& name : metric_order[g])
      groups[g].metrics.push_back(describe(name, values[g][name]));
  }
  return groups;
}

std::string significant4(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string write_report(const fs::path& directory, ReportPlots plots) {
  if (!ResultStore::exists(directory))
    throw std::runtime_error("no result store in " + directory.string());
  const ResultStore store(directory);
  const auto sweep_keys = split_lines(store.meta("sweep_keys").value_or(""));
  std::vector<std::string> monte_carlo_keys;
  for (const auto& key : split_lines(store.meta("varied_keys").value_or(""))) {
    if (std::find(sweep_keys.begin(), sweep_keys.end(), key) == sweep_keys.end())
      monte_carlo_keys.push_back(key);
  }
  std::map<std::string, std::string> unit_of;
  for (const auto& line : split_lines(store.meta("metric_units").value_or(""))) {
    const auto tab = line.find('\t');
    if (tab != std::string::npos) unit_of[line.substr(0, tab)] = line.substr(tab + 1);
  }
  const auto rows = store.rows();
  const auto groups = build_report(rows, sweep_keys);

  // Plots are a convenience on top of the tables: a missing matplotlib is a warning, not a failure.
  std::string command =
      std::string(fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3") + " " +
      shell_quote(data_file("scripts/plot_batch.py").string()) + " " +
      shell_quote(directory.string());
  for (const auto& key : sweep_keys) command += " --sweep " + shell_quote(key);
  for (const auto& key : monte_carlo_keys) command += " --monte-carlo " + shell_quote(key);
  command += " > " + shell_quote((directory / "logs" / "plot_batch.log").string()) + " 2>&1";
  fs::create_directories(directory / "logs");
  fs::remove_all(directory / "plots");  // only this report's plots are linked
  std::string warning;
  if (plots == ReportPlots::drawn && std::system(command.c_str()) != 0)
    warning = "plots not made (see " + (directory / "logs" / "plot_batch.log").string() + ")";

  std::ostringstream csv;
  for (const auto& key : sweep_keys) csv << key << ",";
  csv << "metric,unit,count,mean,std,min,p5,p50,p95,max\n";
  std::ostringstream md;
  md << "# Batch report\n\n" << rows.size() << " runs in the store";
  if (const auto total = store.meta("run_count")) md << " of " << *total;
  md << ". Statistics over the completed runs, to 4 significant digits (report.csv has them "
        "exactly).\n";
  for (const auto& group : groups) {
    md << "\n## ";
    if (group.sweep.empty()) md << "All runs";
    for (std::size_t i = 0; i < group.sweep.size(); ++i) {
      md << (i ? ", " : "") << "`" << group.sweep[i].first << "` = " << group.sweep[i].second;
    }
    md << "\n\n"
       << group.runs << " runs, " << group.failed << " failed, " << group.crashed
       << " crashed.\n\n";
    if (group.metrics.empty()) continue;
    md << "| metric | unit | n | mean | std | min | p5 | p50 | p95 | max "
          "|\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& m : group.metrics) {
      const std::vector<double> cells{m.mean, m.std, m.min, m.p5, m.p50, m.p95, m.max};
      const auto unit = unit_of.find(m.name);
      const std::string unit_text = unit == unit_of.end() ? "" : unit->second;
      md << "| " << m.name << " | " << unit_text << " | " << m.count;
      for (const auto& [key, value] : group.sweep) csv << '"' << value << "\",";
      csv << m.name << "," << unit_text << "," << m.count;
      for (const double v : cells) {
        md << " | " << (m.count ? significant4(v) : "");
        csv << "," << (m.count ? config::format_double(v) : "");
      }
      md << " |\n";
      csv << "\n";
    }
  }
  std::vector<std::string> plot_files;
  if (fs::is_directory(directory / "plots")) {
    for (const auto& entry : fs::directory_iterator(directory / "plots")) {
      if (entry.path().extension() == ".png")
        plot_files.push_back(entry.path().filename().string());
    }
  }
  std::sort(plot_files.begin(), plot_files.end());
  if (!plot_files.empty()) {
    md << "\n## Plots\n\n";
    for (const auto& plot : plot_files) md << "![" << plot << "](plots/" << plot << ")\n";
  }
  write_file_atomically(directory / "report.csv", csv.str());
  write_file_atomically(directory / "report.md", md.str());
  return warning;
}

}  // namespace indisim::batch
