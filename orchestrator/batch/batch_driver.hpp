// One batch from start to end (`indisim batch`, docs/reference/batches.md): validates every run's
// configuration before anything starts, finds the workers asked for, runs the runs still missing
// from the result store over local and remote lanes, and writes results.csv and the report.
#pragma once

#include <atomic>
#include <string>

#include "orchestrator/batch/slurm_job.hpp"

namespace indisim::batch {

struct BatchRequest {
  std::string batch_file;
  std::string out_dir;  // empty: out/<batch name>
  int lanes = -1;       // -1: the core count, or none with workers
  int workers = 0;      // lanes of this many `indisim node worker` hosts too
  double workers_timeout_s = 30;
  int runs_per_lane = 1;
  std::string lane_mode = "processes";  // processes | inprocess (lane.hpp, LaneMode)
  bool resume = false;
  std::string keep_traces = "failed";  // none | failed | all
  bool skip_plots = false;             // the report's tables only (ReportPlots::skipped)
  int domain = 0;
  std::string shard;   // "I/N" (shard.hpp); empty: the whole batch
  SlurmOptions slurm;  // enabled: write the job array script instead of running
};

/// Runs the batch; returns the exit status (orchestrator/exit_codes.hpp). Polls
/// `interrupt_signal` (the number of a signal that arrived, 0 while none did). Throws
/// config::ConfigError for a bad configuration, before anything started.
int execute_batch(BatchRequest request, const std::atomic<int>& interrupt_signal);

}  // namespace indisim::batch
