// Seed 000 Tables 3, 4 and 5 (van 't Veld, van Kampen & Chu), the cells this study reproduces:
// the batch files the study itself runs (config/studies/seed000_tables*.yaml: the full 40 s runs of
// the tables, 108 runs of indisim batch on two in-process lanes of eight runs) give, for each
// cell, rms.total relative to the same controller's 100 Hz baseline within
//   the paper's relative change +- max(3 percentage points, 25 % of it)
// (the paper's numbers are printed to four digits, its 3211 timing is not given: a few points is
// what an independent model and maneuver can be held to; 25 % for the large effects). The cells
// outside that band are not pinned; docs/studies/seed000.md gives each with its cause:
//   Table 3 PID: Combined bias, n_y bias, Wind bias, Total, Total (-wind);
//   Table 4 INDI: Combined bias, Combined delay, p q r delay, delta bias, Wind bias, Total;
//   Table 5 INDI+: Combined bias, p q r delay, phi theta delay, Wind bias, Total.
// The noise and turbulence cells are one realisation each (the batch's seeds).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tests/integration/indisim_process.hpp"

namespace indisim::test {
namespace {

struct Cell {
  const char* controller;  // pid, indi, indi_plus
  const char* row;         // the paper's row, or a side entry (baseline_50hz, total, ...)
  const char* column;      // bias, noise, delay, sampling; empty for a side entry
  double paper;            // rad, the paper's rms.total in this cell
  double paper_baseline;   // rad, the paper's 100 Hz baseline of the same table
};

// Seed 000 Tables 3 (PID), 4 (INDI) and 5 (INDI+): the reproduced cells.
const Cell kCells[] = {
    {"pid", "Combined", "noise", 0.1915, 0.1902},
    {"pid", "Combined", "delay", 0.1749, 0.1902},
    {"pid", "Combined", "sampling", 0.1891, 0.1902},
    {"pid", "p q r", "bias", 0.1902, 0.1902},
    {"pid", "p q r", "noise", 0.1902, 0.1902},
    {"pid", "p q r", "delay", 0.1758, 0.1902},
    {"pid", "p q r", "sampling", 0.189, 0.1902},
    {"pid", "phi theta", "bias", 0.1901, 0.1902},
    {"pid", "phi theta", "noise", 0.1902, 0.1902},
    {"pid", "phi theta", "delay", 0.1921, 0.1902},
    {"pid", "phi theta", "sampling", 0.1903, 0.1902},
    {"pid", "n_y", "noise", 0.1902, 0.1902},
    {"pid", "n_y", "delay", 0.1906, 0.1902},
    {"pid", "n_y", "sampling", 0.1902, 0.1902},
    {"pid", "Wind/Turb.", "noise", 0.1913, 0.1902},
    {"pid", "baseline_50hz", "", 0.1895, 0.1902},
    {"indi", "Combined", "noise", 0.1895, 0.1891},
    {"indi", "Combined", "sampling", 0.1892, 0.1891},
    {"indi", "p q r", "bias", 0.1891, 0.1891},
    {"indi", "p q r", "noise", 0.1891, 0.1891},
    {"indi", "p q r", "sampling", 0.1891, 0.1891},
    {"indi", "V", "bias", 0.1894, 0.1891},
    {"indi", "V", "noise", 0.1891, 0.1891},
    {"indi", "V", "delay", 0.1891, 0.1891},
    {"indi", "V", "sampling", 0.1891, 0.1891},
    {"indi", "delta", "noise", 0.1891, 0.1891},
    {"indi", "delta", "delay", 0.1914, 0.1891},
    {"indi", "delta", "sampling", 0.1891, 0.1891},
    {"indi", "phi theta", "bias", 0.1903, 0.1891},
    {"indi", "phi theta", "noise", 0.1891, 0.1891},
    {"indi", "phi theta", "delay", 0.1909, 0.1891},
    {"indi", "phi theta", "sampling", 0.1892, 0.1891},
    {"indi", "n_y", "bias", 0.1897, 0.1891},
    {"indi", "n_y", "noise", 0.1891, 0.1891},
    {"indi", "n_y", "delay", 0.1891, 0.1891},
    {"indi", "n_y", "sampling", 0.1891, 0.1891},
    {"indi", "Wind/Turb.", "noise", 0.1895, 0.1891},
    {"indi", "baseline_50hz", "", 0.1888, 0.1891},
    {"indi", "total_without_wind", "", 0.2396, 0.1891},
    {"indi_plus", "Combined", "noise", 0.1914, 0.191},
    {"indi_plus", "Combined", "delay", 0.1825, 0.191},
    {"indi_plus", "Combined", "sampling", 0.1895, 0.191},
    {"indi_plus", "p q r", "bias", 0.191, 0.191},
    {"indi_plus", "p q r", "noise", 0.191, 0.191},
    {"indi_plus", "p q r", "sampling", 0.1894, 0.191},
    {"indi_plus", "V", "bias", 0.1916, 0.191},
    {"indi_plus", "V", "noise", 0.191, 0.191},
    {"indi_plus", "V", "delay", 0.191, 0.191},
    {"indi_plus", "V", "sampling", 0.191, 0.191},
    {"indi_plus", "delta", "bias", 0.1929, 0.191},
    {"indi_plus", "delta", "noise", 0.191, 0.191},
    {"indi_plus", "delta", "delay", 0.1933, 0.191},
    {"indi_plus", "delta", "sampling", 0.191, 0.191},
    {"indi_plus", "phi theta", "bias", 0.1924, 0.191},
    {"indi_plus", "phi theta", "noise", 0.191, 0.191},
    {"indi_plus", "phi theta", "sampling", 0.1911, 0.191},
    {"indi_plus", "n_y", "bias", 0.1917, 0.191},
    {"indi_plus", "n_y", "noise", 0.191, 0.191},
    {"indi_plus", "n_y", "delay", 0.1911, 0.191},
    {"indi_plus", "n_y", "sampling", 0.191, 0.191},
    {"indi_plus", "Wind/Turb.", "noise", 0.1914, 0.191},
    {"indi_plus", "baseline_50hz", "", 0.1909, 0.191},
    {"indi_plus", "total_without_wind", "", 0.1846, 0.191},
};

/// Splits one results.csv line (RFC 4180 quotes: the YAML flow values hold commas).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::map<std::string, std::string>> read_results(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_fields(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto fields = csv_fields(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

// Table rows by the signals their sensor settings name (the order of the study's tables).
std::string row_of(const std::set<std::string>& signals) {
  static const std::map<std::set<std::string>, std::string> rows{
      {{"p", "q", "r"}, "p q r"},
      {{"V"}, "V"},
      {{"delta_a", "delta_e", "delta_r"}, "delta"},
      {{"phi", "theta"}, "phi theta"},
      {{"ny"}, "n_y"}};
  const auto found = rows.find(signals);
  return found == rows.end() ? "Combined" : found->second;
}

std::string column_of(const std::string& field) {
  if (field == "noise_variance") return "noise";
  if (field == "delay_s") return "delay";
  if (field == "sample_time_s") return "sampling";
  return field;
}

/// rms.total of every cell of the study's table batches, keyed controller / row / column; the
/// batches run once, for the first cell.
class SeedZeroTable : public ::testing::TestWithParam<Cell> {
 protected:
  static void SetUpTestSuite() {
    const TempDir dir;
    for (const std::string stem :
         {"seed000_tables", "seed000_tables_wind", "seed000_tables_combined_bias",
          "seed000_tables_combined_noise", "seed000_tables_50hz", "seed000_tables_totals"}) {
      const fs::path out = dir / stem;
      const Completed done =
          run_indisim({"batch", std::string(INDISIM_CONFIG_DIR) + "/studies/" + stem + ".yaml",
                       "--out", out.string(), "--lanes", "2", "--runs-per-lane", "8", "--lane-mode",
                       "inprocess", "--no-plots"},
                      dir.path(), 900);
      ASSERT_EQ(done.exit_code, 0) << stem << ": " << done.standard_error;
      for (const auto& row : read_results(out / "results.csv")) {
        ASSERT_EQ(row.at("status"), "completed") << stem << " run " << row.at("run_id");
        const std::string controller = YAML::Load(row.at("controller"))["type"].as<std::string>();
        const double rms = std::stod(row.at("rms.total"));
        std::string key;
        if (stem == "seed000_tables_50hz") {
          key = "baseline_50hz/";
        } else if (stem == "seed000_tables_totals") {
          const bool wind = YAML::Load(row.at("plant.disturbances"))["wind_earth_m_s"].IsDefined();
          key = wind ? "total/" : "total_without_wind/";
        } else if (stem == "seed000_tables_wind") {
          const bool wind = YAML::Load(row.at("plant.disturbances"))["wind_earth_m_s"].IsDefined();
          key = std::string("Wind/Turb./") + (wind ? "bias" : "noise");
        } else {
          const YAML::Node sensors = YAML::Load(row.at("sensors"));
          std::set<std::string> signals;
          std::string field;
          for (const auto& item : sensors) {
            if (!item.second.IsMap()) continue;
            signals.insert(item.first.as<std::string>());
            field = item.second.begin()->first.as<std::string>();
          }
          if (signals.empty()) {
            key = "baseline/";
          } else if (stem == "seed000_tables") {
            // The sensor groups combined are the paper's Combined delay and sampling; its Combined
            // bias and noise also contain the wind and the turbulence (the combined_* batches).
            const std::string row_name = row_of(signals);
            const std::string column = column_of(field);
            if (row_name == "Combined" && (column == "bias" || column == "noise")) continue;
            key = row_name + "/" + column;
          } else {
            key = "Combined/" + column_of(field);
          }
        }
        rms_[controller + "/" + key] = rms;
      }
    }
  }
  static std::map<std::string, double> rms_;
};
std::map<std::string, double> SeedZeroTable::rms_;

// The cell's relative change of rms.total against our baseline lies within the band of the
// header around the paper's relative change against its baseline.
TEST_P(SeedZeroTable, RelativeChangeLiesWithinTheBandOfThePapers) {
  const Cell& cell = GetParam();
  const std::string controller = cell.controller;
  const std::string key = controller + "/" + cell.row + "/" + cell.column;
  ASSERT_TRUE(rms_.count(key)) << key;
  const double ours = 100 * (rms_.at(key) / rms_.at(controller + "/baseline/") - 1);
  const double paper = 100 * (cell.paper / cell.paper_baseline - 1);
  const double band = std::max(3.0, 0.25 * std::abs(paper));
  EXPECT_NEAR(ours, paper, band) << key << ": ours " << ours << " %, paper " << paper << " %";
}

std::string cell_name(const ::testing::TestParamInfo<Cell>& info) {
  std::string name =
      std::string(info.param.controller) + "_" + info.param.row + "_" + info.param.column;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  while (!name.empty() && name.back() == '_') name.pop_back();
  return name;
}

INSTANTIATE_TEST_SUITE_P(Reproduced, SeedZeroTable, ::testing::ValuesIn(kCells), cell_name);

}  // namespace
}  // namespace indisim::test
