#include "orchestrator/batch/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/config.hpp"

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

std::string write_report(const fs::path& directory) {
  if (!ResultStore::exists(directory))
    throw std::runtime_error("no result store in " + directory.string());
  const ResultStore store(directory);
  const auto sweep_keys = split_lines(store.meta("sweep_keys").value_or(""));
  const auto rows = store.rows();
  const auto groups = build_report(rows, sweep_keys);
  auto number = [](double v) { return config::format_double(v); };

  std::ofstream csv(directory / "report.csv", std::ios::trunc);
  for (const auto& key : sweep_keys) csv << key << ",";
  csv << "metric,count,mean,std,min,p5,p50,p95,max\n";
  std::ofstream md(directory / "report.md", std::ios::trunc);
  md << "# Batch report\n\n" << rows.size() << " runs in the store";
  if (const auto total = store.meta("run_count")) md << " of " << *total;
  md << ".\n";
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
    md << "| metric | n | mean | std | min | p5 | p50 | p95 | max "
          "|\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& m : group.metrics) {
      const std::vector<double> cells{m.mean, m.std, m.min, m.p5, m.p50, m.p95, m.max};
      md << "| " << m.name << " | " << m.count;
      for (const auto& [key, value] : group.sweep) csv << '"' << value << "\",";
      csv << m.name << "," << m.count;
      for (const double v : cells) {
        md << " | " << (m.count ? number(v) : "");
        csv << "," << (m.count ? number(v) : "");
      }
      md << " |\n";
      csv << "\n";
    }
  }
  if (!csv || !md) throw std::runtime_error("cannot write the report in " + directory.string());
  md.close();

  // Plots are a convenience on top of the tables: a missing matplotlib is a warning, not a failure.
  std::string command =
      std::string(fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3") + " " +
      shell_quote(INDISIM_PLOT_SCRIPT) + " " + shell_quote(directory.string());
  for (const auto& key : sweep_keys) command += " --sweep " + shell_quote(key);
  command += " > " + shell_quote((directory / "logs" / "plot_batch.log").string()) + " 2>&1";
  fs::create_directories(directory / "logs");
  const int status = std::system(command.c_str());
  if (status != 0)
    return "plots not made (see " + (directory / "logs" / "plot_batch.log").string() + ")";
  return {};
}

}  // namespace indisim::batch
