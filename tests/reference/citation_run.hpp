// Support for the reference tests: one `indisim run` of a scenario of config/scenarios (in process
// unless asked otherwise) with --set overrides, and what the tests read back from its outputs
// (summary.json, trace.csv and the resolved scenario.yaml, docs/reference/outputs.md); run_citation
// runs seed 000's Citation 3211 scenario.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace indisim::reference {

struct ScenarioRun {
  YAML::Node summary;                                // summary.json (JSON is YAML)
  YAML::Node scenario;                               // the fully resolved scenario.yaml
  std::map<std::string, std::vector<double>> trace;  // trace.csv columns by name

  double rms_total() const { return summary["rms"]["total"].as<double>(); }
  bool crashed() const { return summary["crashed"].as<bool>(); }
  const std::vector<double>& column(const std::string& name) const { return trace.at(name); }
  /// The final diagnostic output `key` of the controller in charge (summary.json "controller").
  double diagnostic(const std::string& key) const {
    return summary["controller"][key].as<double>();
  }
};

using CitationRun = ScenarioRun;

/// Runs config/scenarios/<scenario>.yaml with the given `--set` assignments in `mode` (inprocess or
/// processes); throws if indisim does not exit 0. The wall-clock failure detection (timeouts.*, no
/// number depends on it) is widened to 60 s, as these runs share the cores with builds. A run is
/// never repeated: a crash or a failure fails the test.
inline ScenarioRun run_reference_scenario(const std::string& scenario,
                                          std::vector<std::string> assignments,
                                          const std::string& mode = "inprocess") {
  for (const char* timeout : {"heartbeat_s", "step_s", "ready_s"})
    assignments.push_back(std::string("timeouts.") + timeout + "=60");
  static int serial = 0;
  const auto out =
      std::filesystem::temp_directory_path() /
      ("indisim_reference_" + std::to_string(::getpid()) + "_" + std::to_string(serial++));
  std::string command = std::string(INDISIM_BINARY) + " run " + INDISIM_CONFIG_DIR + "/scenarios/" +
                        scenario + ".yaml --mode " + mode + " --out " + out.string();
  for (const auto& assignment : assignments) command += " --set '" + assignment + "'";
  command += " > " + (out.string() + ".log") + " 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("indisim failed: " + command);
  ScenarioRun run;
  run.summary = YAML::LoadFile((out / "summary.json").string());
  run.scenario = YAML::LoadFile((out / "scenario.yaml").string());
  std::ifstream trace(out / "trace.csv");
  std::string line, cell;
  std::getline(trace, line);
  std::vector<std::string> names;
  for (std::stringstream header(line); std::getline(header, cell, ',');) names.push_back(cell);
  while (std::getline(trace, line)) {
    std::stringstream row(line);
    for (const auto& name : names) {
      std::getline(row, cell, ',');
      // in_charge names a controller; every other column is a number.
      if (name != "in_charge") run.trace[name].push_back(std::stod(cell));
    }
  }
  std::filesystem::remove_all(out);
  std::filesystem::remove(out.string() + ".log");
  return run;
}

/// Runs config/scenarios/citation_3211.yaml (see run_reference_scenario).
inline CitationRun run_citation(std::vector<std::string> assignments,
                                const std::string& mode = "inprocess") {
  return run_reference_scenario("citation_3211", std::move(assignments), mode);
}

/// The Table 2 delays of seed 000 on the two INDI feedback signals: rates 128 ms, surfaces 39.7 ms.
inline std::vector<std::string> table2_feedback_delays() {
  return {"sensors.p.delay_s=0.128",        "sensors.q.delay_s=0.128",
          "sensors.r.delay_s=0.128",        "sensors.delta_a.delay_s=0.0397",
          "sensors.delta_e.delay_s=0.0397", "sensors.delta_r.delay_s=0.0397"};
}

/// Root mean square of the body rates' deviation from their centred moving average over
/// 2 * half_window + 1 samples, from row `first` on: the oscillation that rides on the maneuver.
inline double rate_oscillation(const CitationRun& run, std::size_t first = 0,
                               std::size_t half_window = 15) {
  double sum = 0;
  std::size_t count = 0;
  for (const char* name : {"p_rad_s", "q_rad_s", "r_rad_s"}) {
    const auto& x = run.column(name);
    for (std::size_t i = std::max(first, half_window); i + half_window < x.size(); ++i) {
      double mean = 0;
      for (std::size_t j = i - half_window; j <= i + half_window; ++j) mean += x[j];
      mean /= static_cast<double>(2 * half_window + 1);
      sum += (x[i] - mean) * (x[i] - mean);
      ++count;
    }
  }
  return std::sqrt(sum / static_cast<double>(count));
}

}  // namespace indisim::reference
