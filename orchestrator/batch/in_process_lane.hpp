// An in-process batch lane (`indisim batch --lane-mode inprocess`): one child process,
// `indisim node lane`, holding a lane's plant, sensors, controller and orchestrator nodes on one
// dispatcher thread (orchestrator::SessionNodes, as `indisim run --mode inprocess` holds them),
// so that its runs step by local delivery alone. The batch keeps the run list, the supervision
// of the lane process, the result store, resume and the report; it hands the lane runs
// (LaneOrder: a run index, the lane resolves the scenario from the batch file as the batch
// validated it) and takes each run's result back (LaneResult: what the row stores and the
// summary.json text), both topics in the lane's session (docs/ARCHITECTURE.md, "In-process
// lanes").
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "common/dds/node_support.hpp"
#include "idl/LaneResultPubSubTypes.h"
#include "orchestrator/run_result.hpp"

namespace indisim::batch {

struct InProcessLaneOptions {
  int domain = 0;
  std::uint32_t session = 0;  // the lane's session, drawn by the batch
  std::string batch_file;     // the batch file its runs are resolved from
};

/// `indisim node lane`: serves the lane's runs until the batch orders it to stop (LANE_STOP) or a
/// signal; returns the exit code. Throws config::ConfigError when the batch file does not load.
int serve_in_process_lane(const InProcessLaneOptions& options,
                          const std::atomic<int>& interrupt_signal);

/// The LaneResult of run `key` that ended with `result`.
LaneResult lane_result_of(const dds::RunKey& key, const orchestrator::RunResult& result);

/// What a LaneResult says of its run, as far as the run's row needs it (status, reason, metrics,
/// diagnostics, steps, times, whether its trace failed); summary.json is its summary_json.
orchestrator::RunResult row_result_of(const LaneResult& result);

}  // namespace indisim::batch
