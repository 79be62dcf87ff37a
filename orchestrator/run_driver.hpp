// One run from start to end (`indisim run`, `indisim node orchestrator`): validates the scenario,
// writes DIR/scenario.yaml, starts the components (as child processes, or in this process), drives
// the run with an OrchestratorNode, tears everything down and writes DIR/summary.json,
// DIR/trace.csv and DIR/joins/<NAME>.yaml (the block of each controller that joined).
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace indisim::orchestrator {

struct RunRequest {
  std::string scenario_file;
  std::vector<std::string> sets;   // --set KEY=VALUE
  std::int64_t seed = -1;          // < 0: the scenario's
  bool in_process = false;         // --mode inprocess
  bool spawn_components = true;    // false: the components run elsewhere
  std::string out_dir;             // empty: out/<scenario name>
  std::vector<std::string> swaps;  // --swap T:NAME
  double pace = 0;                 // 0: as fast as possible
  int domain = 0;
  std::map<std::string, int> test_slow;  // test only: component -> microseconds of sleep per step
};

/// Runs `request` to its end; returns the exit status (exit_codes.hpp). Polls `interrupt_signal`
/// (the number of a signal that arrived, 0 while none did). Throws config::ConfigError for a bad
/// configuration, before anything started.
int execute_run(const RunRequest& request, const std::atomic<int>& interrupt_signal);

}  // namespace indisim::orchestrator
