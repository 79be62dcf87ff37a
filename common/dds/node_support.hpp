// Pieces every DDS node shares: run keys, the status/heartbeat publisher, node options, the memory
// of ended runs.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "common/dds/participant.hpp"
#include "idl/ComponentStatus.h"
#include "idl/ComponentStatusPubSubTypes.h"

namespace indisim::dds {

/// Identifies one run of one invocation: (session, run index): the key of the control, status and
/// grant topics; a frame entry names its run, the sample carrying it the session.
struct RunKey {
  std::uint32_t session = 0;
  std::uint32_t run = 0;
  auto operator<=>(const RunKey&) const = default;
};

/// The printed run id "<session as 8 hex digits>-<run index>", as `indisim run` prints and records
/// it.
std::string format_run_id(const RunKey& key);
/// A fresh nonzero session id from the system's entropy: it keeps invocations and lanes apart and
/// is used in no number.
std::uint32_t draw_session_id();
/// Parses a printed run id; nullopt when malformed.
std::optional<RunKey> parse_run_id(const std::string& text);

template <class Sample>
RunKey key_of(const Sample& sample) {
  return RunKey{sample.session(), sample.run()};
}

/// Options of a node process (indisim node ...), also used in process.
struct NodeOptions {
  int domain = 0;
  std::uint32_t session = 0;  // 0: serve runs of any session
  std::string controller_name = "controller";
  /// >= 0: a hot-plugged controller serving only this run, from its next step.
  std::int64_t join_run = -1;
  /// A hot-plugged controller's own file: a YAML document with a `controller:` block (else the
  /// scenario's `controllers.<NAME>` block).
  std::string controller_yaml;
  int test_step_sleep_us = 0;  // test only: sleep before each output, to prove timing never matters
};

/// Lockstep counters of one component for one run (reported in ComponentStatus and summary.json;
/// component_node.hpp defines each).
struct LockstepCounters {
  std::int64_t frames_in = 0;
  std::int64_t out_of_order = 0;
  std::int64_t foreign = 0;
  /// Not a count: the wall time inside the component's library calls for the run (BusyTimer), ns,
  /// which travels with the counters to summary.json "timing".
  std::int64_t busy_ns = 0;
};

/// How often a component's status is published while nothing changes.
inline constexpr std::chrono::milliseconds kHeartbeatPeriod{250};

/// Publishes the component's status per run, immediately on change and as a heartbeat every 250 ms
/// until the run's final state (DONE or FAILED), which is published once.
/// The heartbeat has a thread of its own that takes no lock but the reporter's: a component busy
/// for long inside a step (holding its node's lock) still answers, so only a real hang goes silent.
class StatusReporter {
 public:
  StatusReporter(Participant& participant, std::string component_name);
  ~StatusReporter();

  const std::string& component_name() const { return component_name_; }
  /// Runs `tick` every 50 ms on a second thread until stop_ticking(), e.g. to check readiness; it
  /// may block on the node's lock without delaying the heartbeat.
  void start_ticking(std::function<void()> tick);
  void stop_ticking();
  void update(const RunKey& key, ComponentState state, std::int64_t step, std::int64_t t_ns,
              const LockstepCounters& counters, const std::string& reason = "");
  /// Progress only (no immediate publication): the heartbeat carries it.
  void progress(const RunKey& key, std::int64_t step, std::int64_t t_ns,
                const LockstepCounters& counters);
  /// The block the component runs `key` from, carried by every later status of the run.
  void describe(const RunKey& key, const std::string& block_yaml);

 private:
  void publish_locked(ComponentStatus& status);
  void heartbeat_loop();

  std::string component_name_;
  Writer<ComponentStatus> writer_;
  std::mutex mutex_;
  std::map<RunKey, ComponentStatus> statuses_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  std::atomic<bool> stop_ticking_{false};
  std::thread tick_thread_;
};

/// The runs a node served and ended, so that their last samples in flight count as late, not as
/// foreign (LockstepCounters). Bounded: the oldest are forgotten beyond kCapacity runs, long after
/// anything of theirs can still be in flight.
class EndedRuns {
 public:
  static constexpr std::size_t kCapacity = 65536;
  void add(const RunKey& key);
  bool contains(const RunKey& key) const { return keys_.contains(key); }

 private:
  std::set<RunKey> keys_;
  std::deque<RunKey> order_;  // oldest first
};

}  // namespace indisim::dds
