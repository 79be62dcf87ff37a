// The wall-clock watch over one run (docs/ARCHITECTURE.md "Failure handling"). It hears the status
// of the components every run has (plant, sensors, the main controller) and, when one of the
// scenario's `timeouts` passes, names the culprit:
//   ready_s      some component is not READY that long after the run was configured;
//   heartbeat_s  a component is silent that long while the run goes on (the main controller only
//                while it is in charge: a silent standby is only left out);
//   step_s       no new row that long: the component whose frame the next row waits for.
// Wall time decides only whether a run fails, never a number of it.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "idl/ComponentStatus.h"
#include "orchestrator/run_result.hpp"
#include "scenario/scenario.hpp"

namespace indisim::orchestrator {

class RunWatchdog {
 public:
  using Clock = std::chrono::steady_clock;

  RunWatchdog(const scenario::Timeouts& timeouts, Clock::time_point configured_at);

  /// Records the status of one of the run's components; false when it is none of them.
  bool heard(const ComponentStatus& status, Clock::time_point now);
  /// A new row was written (or the run started).
  void progressed(Clock::time_point now) { last_progress_ = now; }

  bool all_ready() const;
  /// Every component reported DONE or FAILED (its final counters).
  bool all_final() const;
  /// ready_s has passed since the run was configured.
  bool ready_time_over(Clock::time_point now) const;
  /// Why the run is not ready yet (once ready_time_over()): the components not READY, or else
  /// the grant path.
  std::string not_ready() const;
  /// While the run goes on: a heartbeat silent or no progress for too long, naming the culprit.
  /// `in_charge`: the component name of the controller in charge; `waiting_for`: the component
  /// whose frame row `next_row` waits for.
  std::optional<std::string> stalled(Clock::time_point now, const std::string& in_charge,
                                     const std::string& waiting_for, std::int64_t next_row) const;
  /// The components silent for more than heartbeat_s (a controller only while `in_charge`).
  std::vector<std::string> silent(Clock::time_point now, const std::string& in_charge) const;
  /// The last counters each component that was heard reported.
  std::map<std::string, ComponentCounters> counters() const;

 private:
  struct Seen {
    ComponentStatus status;
    Clock::time_point last_heard;
    bool heard = false;
  };
  scenario::Timeouts timeouts_;
  Clock::time_point configured_at_;
  Clock::time_point last_progress_;
  std::map<std::string, Seen> components_;
};

double seconds_between(RunWatchdog::Clock::time_point from, RunWatchdog::Clock::time_point to);

}  // namespace indisim::orchestrator
