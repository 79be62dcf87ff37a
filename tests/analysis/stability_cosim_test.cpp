// Integration tests: the co-simulation of seed 000's Fig. 1 loop
// (config/scenarios/linear_siso.yaml; a map's cells as one `indisim batch` sweep, single cases with
// `indisim run --mode inprocess`), classified by the trace classifier, agrees with the exact
// sampled-data analysis (orchestrator/analysis/stability_map.hpp) on coarse grids of every seed 000
// map. Each cell is one run of 10 s simulated time (at least 50 control steps at T = 0.2 s, windows
// of 2.5 s, longer than the slowest oscillation of the stable cells, about 1.4 s at K_u = 3).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "orchestrator/analysis/stability_map.hpp"
#include "orchestrator/analysis/trace_classifier.hpp"

namespace indisim::analysis {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(INDISIM_CONFIG_DIR) + "/scenarios/linear_siso.yaml";

class ScratchDir {
 public:
  ScratchDir() {
    std::random_device device;
    path_ = fs::temp_directory_path() / ("indisim-stability-cosim-" + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string run_command(const std::vector<std::string>& assignments, const fs::path& out,
                        int domain = 0) {
  std::string command = std::string(INDISIM_BINARY) + " run " + kScenario +
                        " --mode inprocess --out " + out.string() + " --set duration_s=10" +
                        " --domain " + std::to_string(domain);
  for (const std::string& assignment : assignments) command += " --set " + assignment;
  return command + " > " + (out.string() + ".log") + " 2>&1";
}

// One co-simulation run with `--set` assignments; the run's verdict by the default criterion.
// A run that did not exit 0 is repeated, at most twice: a failed run (exit 1, e.g. a missed
// heartbeat under load) or one killed by a signal (see InprocessRunsNeverCrash below) says
// nothing about stability; a
// configuration error (exit 2) fails the same way every time and is reported.
TraceVerdict simulate(const std::vector<std::string>& assignments, const fs::path& out) {
  const std::string command = run_command(assignments, out);
  int status = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    status = std::system(command.c_str());
    if (status == 0) return classify_run(out, {"x"}, {});
  }
  throw std::runtime_error("'" + command + "' exited with " + std::to_string(status));
}

IndiLoopParams scenario_loop(const std::vector<std::string>& assignments) {
  YAML::Node root = YAML::LoadFile(kScenario);
  for (const std::string& assignment : assignments) {
    const auto equals = assignment.find('=');
    const std::string path = assignment.substr(0, equals);
    YAML::Node node = root;
    std::size_t begin = 0;
    // yaml-cpp nodes are handles: walking down with operator[] and assigning edits the tree.
    for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', begin)) {
      node.reset(node[path.substr(begin, dot - begin)]);
      begin = dot + 1;
    }
    node[path.substr(begin)] = YAML::Load(assignment.substr(equals + 1));
  }
  config::LoadContext context;
  return load_indi_loop_params(config::ParamReader(root, "", context));
}

// The scenario key and value that set `axis` to `value`.
std::pair<std::string, double> axis_key(MapAxis axis, double value) {
  if (axis == MapAxis::gamma) return {"controller.G_hat_scale", 1.0 / value};
  return {map_axis_column(axis), value};
}

std::string axis_assignment(MapAxis axis, double value) {
  const auto [key, scenario_value] = axis_key(axis, value);
  return key + "=" + config::format_double(scenario_value);
}

// run_id -> status of a batch's results.csv (both come before any quoted field).
std::map<int, std::string> batch_statuses(const fs::path& results) {
  std::ifstream in(results);
  std::map<int, std::string> statuses;
  std::string line;
  std::getline(in, line);  // header: run_id,seed,status,...
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string run_id, seed, status;
    std::getline(fields, run_id, ',');
    std::getline(fields, seed, ',');
    std::getline(fields, status, ',');
    statuses[std::stoi(run_id)] = status;
  }
  return statuses;
}

// Simulates every cell of the map over the scenario with `fixed` assignments and returns the
// agreement on the cells not adjacent to the analytical boundary. The cells are one `indisim batch`
// sweep (docs/reference/batches.md) over the two axes, whose run i is cell i (both x slowest,
// stability_map.hpp): one set of component processes flies all 25 runs, so a cell costs its
// physics rather than a start and a shutdown of its own. A run that did not complete (a missed
// heartbeat under load) says nothing about stability and is flown again alone.
MapAgreement simulate_map(const std::vector<std::string>& fixed, const AxisGrid& x,
                          const AxisGrid& y) {
  const StabilityMap map = evaluate_stability_map(scenario_loop(fixed), x, y);
  const ScratchDir scratch;
  const auto sweep_values = [](const AxisGrid& grid) {
    std::string key, values;
    for (const double value : grid.values()) {
      const auto [name, scenario_value] = axis_key(grid.axis, value);
      key = name;
      values += (values.empty() ? "" : ", ") + config::format_double(scenario_value);
    }
    return key + ": [" + values + "]";
  };
  const fs::path batch_file = scratch.path() / "batch.yaml";
  {
    std::ofstream batch(batch_file);
    batch << "base: " << kScenario << "\nset: {duration_s: 10";
    for (const std::string& assignment : fixed) {
      const auto equals = assignment.find('=');
      batch << ", " << assignment.substr(0, equals) << ": " << assignment.substr(equals + 1);
    }
    batch << "}\nsweep: {" << sweep_values(x) << ", " << sweep_values(y) << "}\n";
  }
  const fs::path out = scratch.path() / "batch";
  const std::string command = std::string(INDISIM_BINARY) + " batch " + batch_file.string() +
                              " --out " + out.string() + " --keep-traces all --no-plots > " +
                              out.string() + ".log 2>&1";
  // Runs that failed are flown again below; a batch that wrote no results (its lanes did not start
  // under load) is repeated once, then an error.
  for (int attempt = 0; attempt < 2 && !fs::exists(out / "results.csv"); ++attempt)
    std::system(command.c_str());
  if (!fs::exists(out / "results.csv")) {
    std::ifstream log(out.string() + ".log"), spec(batch_file);
    std::stringstream text;
    text << spec.rdbuf() << log.rdbuf();
    throw std::runtime_error("'" + command + "' wrote no results:\n" + text.str());
  }
  const std::map<int, std::string> statuses = batch_statuses(out / "results.csv");
  std::vector<bool> simulated;
  for (std::size_t index = 0; index < map.cells.size(); ++index) {
    const MapCell& cell = map.cells[index];
    const auto status = statuses.find(static_cast<int>(index));
    TraceVerdict verdict;
    if (status != statuses.end() && status->second == "completed") {
      verdict = classify_run(out / "traces" / std::to_string(index), {"x"}, {});
    } else {
      std::vector<std::string> assignments = fixed;
      assignments.push_back(axis_assignment(x.axis, cell.x));
      assignments.push_back(axis_assignment(y.axis, cell.y));
      verdict = simulate(assignments, scratch.path() / ("cell" + std::to_string(index)));
    }
    simulated.push_back(verdict.stable);
    if (verdict.stable != cell.stable())
      std::cout << "disagreement: " << map_axis_column(x.axis) << "=" << cell.x << " "
                << map_axis_column(y.axis) << "=" << cell.y << " rho=" << cell.spectral_radius
                << " simulated: " << verdict.reason << "\n";
  }
  return compare_with_simulation(map, simulated);
}

// Analysis and co-simulation agree on at least 95 % of the compared cells, and at least a fifth of
// the 25 cells are compared (the actuator-delay map's stable band leaves only 5 cells of the
// coarse grid away from its two boundaries).
void expect_agreement(const MapAgreement& agreement) {
  EXPECT_GE(agreement.compared, 5) << "too few cells away from the boundary";
  EXPECT_GE(agreement.fraction(), 0.95)
      << agreement.agreeing << " of " << agreement.compared << " cells agree";
}

// Coarse 5 x 5 grids: T from 10 ms to 0.2 s (every map's boundary lies in this range, seed 000
// Figs. 2-4; integer ns), the other axis as in docs/analysis.md section 2.
const AxisGrid kPeriod{MapAxis::period_s, 0.01, 0.2, 5, false};
const AxisGrid kActuatorGain{MapAxis::K_u, 1.0, 100.0, 5, true};

// Seed 000 Fig. 2a (T, F): the simulated verdicts follow the analytical boundary.
TEST(StabilityCosim, PeriodVersusPlantDynamicsMatchesAnalysis) {
  expect_agreement(simulate_map({}, kPeriod, {MapAxis::F, -10.0, 30.0, 5, false}));
}

// Seed 000 Fig. 2b (T, K_x); K_x from 1 because K_x = 0 is a marginal integrator (rho = 1).
TEST(StabilityCosim, PeriodVersusOuterLoopGainMatchesAnalysis) {
  expect_agreement(simulate_map({}, kPeriod, {MapAxis::K_x, 1.0, 41.0, 5, false}));
}

// Seed 000 Fig. 2c (T, K_u), no unit delays.
TEST(StabilityCosim, PeriodVersusActuatorGainMatchesAnalysis) {
  expect_agreement(simulate_map({}, kPeriod, kActuatorGain));
}

// Seed 000 Fig. 3a-c: the three unit-delay variants of the (T, K_u) map.
TEST(StabilityCosim, DerivativeUnitDelayMapMatchesAnalysis) {
  expect_agreement(simulate_map({"controller.derivative_unit_delay=true"}, kPeriod, kActuatorGain));
}
TEST(StabilityCosim, ActuatorUnitDelayMapMatchesAnalysis) {
  expect_agreement(simulate_map({"controller.actuator_unit_delay=true"}, kPeriod, kActuatorGain));
}
TEST(StabilityCosim, BothUnitDelaysMapMatchesAnalysis) {
  expect_agreement(
      simulate_map({"controller.actuator_unit_delay=true", "controller.derivative_unit_delay=true"},
                   kPeriod, kActuatorGain));
}

// Seed 000 Fig. 4 (T, gamma = G / Ghat): gamma from -0.5 (reversed effectiveness) to 3, avoiding
// gamma = 0 (no control, not expressible as a scale).
TEST(StabilityCosim, PeriodVersusEffectivenessUncertaintyMatchesAnalysis) {
  expect_agreement(simulate_map({}, kPeriod, {MapAxis::gamma, -0.5, 3.0, 5, false}));
}

// Two cases on either side of the bound at T = 10 ms, F = 2, K_x = 7 with an ideal actuator:
// lambda = 0.45 is below Proposition 1's 0.5 and diverges, lambda = 0.55 is above the exact sampled
// boundary (about 0.5 + K_x T / 4 = 0.52) and converges; the analysis says the same.
TEST(StabilityCosim, IdealActuatorMismatchBelowHalfDivergesAboveConverges) {
  const ScratchDir scratch;
  for (const double lambda : {0.45, 0.55}) {
    const std::vector<std::string> assignments{
        "plant.actuator.model=ideal", "controller.G_hat_scale=" + config::format_double(lambda)};
    const bool expected = lambda > 0.5;
    EXPECT_EQ(indi_spectral_radius(scenario_loop(assignments)) < 1.0, expected) << lambda;
    const TraceVerdict verdict =
        simulate(assignments, scratch.path() / ("lambda" + config::format_double(lambda)));
    EXPECT_EQ(verdict.stable, expected) << "lambda " << lambda << ": " << verdict.reason;
  }
}

// Every run of a stable scenario completes (exit 0): no run ends by a signal, at start or at
// teardown. 60 runs: a start-up or teardown race that strikes 1 run in 15 escapes them with a
// probability of (14/15)^60 = 1.6 %. Three at a time, since a run mostly waits (for discovery, for
// its components' exit) and such a race lies within one run's process; each of the three on a DDS
// domain of its own (no other test uses 210 to 212), so that they do not discover one another.
TEST(StabilityCosim, InprocessRunsNeverCrash) {
  const ScratchDir scratch;
  constexpr int kRuns = 60;
  constexpr int kAtOnce = 3;
  std::vector<int> statuses(kRuns, -1);
  std::vector<std::thread> workers;
  for (int first = 0; first < kAtOnce; ++first) {
    workers.emplace_back([&, first] {
      for (int run = first; run < kRuns; run += kAtOnce) {
        statuses[run] =
            std::system(run_command({"controller.period_s=0.07"},
                                    scratch.path() / ("run" + std::to_string(run)), 210 + first)
                            .c_str());
      }
    });
  }
  for (auto& worker : workers) worker.join();
  for (int run = 0; run < kRuns; ++run) EXPECT_EQ(statuses[run], 0) << "run " << run;
}

}  // namespace
}  // namespace indisim::analysis
