// The orchestrator's DDS node: configures runs, grants steps ahead (HLA-style lookahead, off the
// critical path), arbitrates swaps, and ends runs: completed, crashed (still completed) or failed
// with a reason. Rows are assembled and scored by a RowAssembler, timeouts watched by a
// RunWatchdog, per run.
//
// Inputs:  truth_frames, measurement_frames, actuator_commands (of the controller in charge and of
//          the scenario's standbys, whose commands the trace records too),
//          component_status, swap_request.
// Outputs: run_control (configure with the run facts, end, shutdown), step_grant (with the
//          controller schedule), run_summary, swap_decision; the result carries the diagnostic
//          outputs of the controller in charge at the last row.
// Rates:   grants at most `kLookahead` steps beyond the last row written; with `pace` > 0 also no
//          further than wall time allows (pace x real time). Neither changes any number.
// Failure detection (wall clock, RunWatchdog): a component FAILED; no new row for timeouts.step_s;
//          a component's heartbeat silent for timeouts.heartbeat_s; not ready within
//          timeouts.ready_s; or an external cause (a child process died).
// Swaps:   the controller schedule (scenario `swaps`, then accepted swap_requests) travels in every
//          step_grant. A request for time T is accepted only when its step s = ceil(T / period)
//          can still be honoured exactly: s >= granted, so no truth frame of step s, and hence no
//          command of it, exists yet anywhere. Standby controllers (`controllers.<NAME>`, and
//          controllers that join mid-run) shadow from their first step; one that is not ready
//          when the run starts is left out and the summary says so. The active controller dying
//          fails the run (no automatic handover).
// Writers: each component of a run is the participant its first status came from; a status, frame
//          or command under its name from another participant fails the run ("unexpected writer
//          on <topic>"), and every grant names the participant of each controller, so that the
//          plant does the same for commands.
// Lockstep counters of the orchestrator itself (summary.json "lockstep"): frames_in = rows
//          written; out_of_order = frames of a run that did not fit a row; foreign = frame
//          entries of another session, or of a run it never ran, that reached it while the run
//          went on (those of a run that already ended are late, not foreign).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/dds/node_support.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/ComponentStatusPubSubTypes.h"
#include "idl/MeasurementFramesPubSubTypes.h"
#include "idl/RunControlPubSubTypes.h"
#include "idl/RunSummaryPubSubTypes.h"
#include "idl/StepGrantPubSubTypes.h"
#include "idl/SwapDecisionPubSubTypes.h"
#include "idl/SwapRequestPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"
#include "orchestrator/run_result.hpp"
#include "scenario/scenario.hpp"

namespace indisim::orchestrator {

struct RunSpec {
  dds::RunKey key;
  std::shared_ptr<const scenario::Scenario> scenario;
  std::filesystem::path trace_file;  // empty: no trace
  double pace = 0;                   // 0: as fast as possible
  std::string run_id;
  /// Every component of the run is in this process (summary.json timing.overhead_ratio).
  bool in_process = false;
};

class OrchestratorNode {
 public:
  static constexpr std::int64_t kLookahead = 32;

  OrchestratorNode(dds::Participant& participant, dds::Dispatcher& dispatcher);
  ~OrchestratorNode();

  /// Publishes the run's configuration; the run then proceeds on its own.
  void start(const RunSpec& spec);
  /// Ends a run as failed from outside (SIGINT, a worker that fell silent); its components are
  /// told (RUN_END) and their final counters awaited briefly.
  void fail(const dds::RunKey& key, const std::string& reason);
  /// Ends a run as failed because a process serving it died; nothing more is published for it,
  /// since its supervisor ends the other processes. Why not tell them: a process killed while it
  /// held the lock of its Fast DDS shared-memory port leaves that lock taken, and every sample
  /// sent to it then waits 1 s for the lock (a timeout compiled into Fast DDS 2.9) until discovery
  /// drops the dead participant, which took 1 to 4 s on a loaded machine.
  void abandon(const dds::RunKey& key, const std::string& reason);
  /// Checks timeouts and pacing; returns the runs that finished since the last call.
  std::vector<std::pair<dds::RunKey, RunResult>> poll();
  bool active() const;
  /// How many instances of ended runs the node has unregistered so far on its run control,
  /// grant, summary and swap decision writers (dds::Writer::forget).
  std::uint64_t unregistered_instances() const;
  /// Tells every node serving `session` to exit.
  void shutdown(std::uint32_t session);

 private:
  struct ActiveRun;
  /// The run a frame entry of `session` is for, when it is running here; counts what is foreign.
  ActiveRun* running(std::uint32_t session, std::uint32_t run);
  /// Who wrote a frame sample, and whose it should be: the component and its topic.
  struct Origin {
    dds::ParticipantId writer;
    std::string component;  // "plant", "sensors", "controller:<name>"
    const char* topic;
  };
  /// Hands every entry of `frames` of a run running here from its component's participant to
  /// `add(run, entry)`: true when it went into a row, false when it did not fit (out of order),
  /// nullopt when it is not the run's to take (a standby's command); then writes the rows it
  /// completed.
  template <class Frames, class Add>
  void take(const Frames& frames, const Origin& origin, Add add);
  /// Whether `entry` of `frames` is the component's to take: true when it comes from the
  /// component's participant; else false, and the run fails unless the entry could not reach its
  /// trace anyway.
  template <class Frames, class Entry>
  bool from_component(ActiveRun& run, const Origin& origin, const Frames& frames,
                      const Entry& entry);
  void on_truths(const TruthFrames& frames, const dds::ParticipantId& writer);
  void on_measurements(const MeasurementFrames& frames, const dds::ParticipantId& writer);
  void on_commands(const ActuatorCommands& commands, const dds::ParticipantId& writer);
  void on_status(const ComponentStatus& status, const dds::ParticipantId& writer);
  void on_standby_status(ActiveRun& run, const ComponentStatus& status);
  void on_swap_request(const SwapRequest& request);
  /// Accepts (empty) or refuses (the reason) a swap to `name` at `step`.
  std::string refusal(const ActiveRun& run, const std::string& name, std::int64_t step) const;
  void try_start(ActiveRun& run, bool without_missing_standbys);
  void complete_rows(ActiveRun& run);
  void grant(ActiveRun& run);
  void finish(ActiveRun& run, RunStatus status, const std::string& reason);
  void fail_from_outside(const dds::RunKey& key, const std::string& reason, bool abandoned);
  void end_run(ActiveRun& run);
  /// Publishes the summary of an ended run and hands its result out.
  RunResult conclude(ActiveRun& run);

  dds::Writer<RunControl> control_writer_;
  dds::Writer<StepGrant> grant_writer_;
  dds::Writer<RunSummary> summary_writer_;
  dds::Writer<SwapDecision> decision_writer_;
  mutable std::mutex mutex_;
  std::map<dds::RunKey, std::unique_ptr<ActiveRun>> runs_;
  dds::EndedRuns ended_;
  std::int64_t foreign_ = 0;  // foreign frame entries since the node started
  std::unique_ptr<dds::Reader<TruthFrames>> truth_reader_;
  std::unique_ptr<dds::Reader<MeasurementFrames>> measurement_reader_;
  std::unique_ptr<dds::Reader<ActuatorCommands>> command_reader_;
  std::unique_ptr<dds::Reader<ComponentStatus>> status_reader_;
  std::unique_ptr<dds::Reader<SwapRequest>> swap_reader_;
};

}  // namespace indisim::orchestrator
