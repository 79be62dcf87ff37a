#include "orchestrator/node/orchestrator_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "common/component_names.hpp"
#include "common/dds/run_messages.hpp"
#include "common/output_file.hpp"
#include "orchestrator/row_assembler.hpp"
#include "orchestrator/run_watchdog.hpp"

namespace indisim::orchestrator {

using Clock = RunWatchdog::Clock;

namespace {

TraceSignals trace_signals(const scenario::Scenario& s) {
  TraceSignals out;
  for (const auto& signal : s.facts.truth)
    out.truth.push_back({signal.name, signal.unit_suffix, column_name(signal)});
  for (const auto& signal : s.facts.references)
    out.references.push_back({signal.name, signal.unit_suffix, column_name(signal, "_ref")});
  out.score = s.score_signals;
  for (const auto& signal : s.facts.actuators)
    out.actuators.push_back({signal.name, signal.unit_suffix, column_name(signal, "_cmd")});
  out.ranges = s.actuator_ranges;
  return out;
}

// A sample holding only the key of run `key`, for the writers keyed by (session, run).
template <class Sample>
Sample key_sample(const dds::RunKey& key) {
  Sample sample;
  sample.session(key.session);
  sample.run(key.run);
  return sample;
}

}  // namespace

struct OrchestratorNode::ActiveRun {
  struct StandbySeen {
    ComponentStatus status;
    bool heard = false;
    Clock::time_point last_heard;
  };
  enum class Phase { configuring, running, ending };

  explicit ActiveRun(const RunSpec& run_spec, Clock::time_point now)
      : spec(run_spec),
        schedule(run_spec.scenario->facts.swaps),
        rows(*run_spec.scenario, run_spec.trace_file, 2 * kLookahead + 2),
        watchdog(run_spec.scenario->timeouts, now),
        configured_at(now) {}

  RunSpec spec;
  Phase phase = Phase::configuring;
  SwapSchedule schedule;
  std::map<std::string, StandbySeen> standbys;  // by component name: shadowing or joining
  /// By component name, the participant its first status came from: its statuses and its frames
  /// must come from that participant (docs/reliability.md, "Forged or stray samples").
  std::map<std::string, dds::ParticipantId> writers;
  RowAssembler rows;
  RunWatchdog watchdog;
  std::int64_t granted = 0;
  Clock::time_point configured_at, first_step_at, ending_since;
  std::int64_t out_of_order = 0;
  std::int64_t foreign_before = 0;  // the node's foreign count when the run started
  bool abandoned = false;           // a process serving the run died: publish nothing more for it
  RunResult result;

  bool standby_ready(const std::string& name) const {
    if (name == kMainController) return true;
    const auto found = standbys.find(controller_component(name));
    return found != standbys.end() && found->second.heard &&
           found->second.status.state() != COMPONENT_FAILED &&
           found->second.status.state() != COMPONENT_CONFIGURING;
  }
};

OrchestratorNode::OrchestratorNode(dds::Participant& participant, dds::Dispatcher& dispatcher)
    : control_writer_(participant, participant.topic<RunControlPubSubType>(), "control"),
      grant_writer_(participant, participant.topic<StepGrantPubSubType>(), "step"),
      summary_writer_(participant, participant.topic<RunSummaryPubSubType>(), "control"),
      decision_writer_(participant, participant.topic<SwapDecisionPubSubType>(), "control") {
  truth_reader_ = std::make_unique<dds::Reader<TruthFrames>>(
      participant, participant.topic<TruthFramesPubSubType>(), "step", dispatcher,
      [this](const TruthFrames& frames, const dds::ParticipantId& writer) {
        on_truths(frames, writer);
      });
  measurement_reader_ = std::make_unique<dds::Reader<MeasurementFrames>>(
      participant, participant.topic<MeasurementFramesPubSubType>(), "step", dispatcher,
      [this](const MeasurementFrames& frames, const dds::ParticipantId& writer) {
        on_measurements(frames, writer);
      });
  command_reader_ = std::make_unique<dds::Reader<ActuatorCommands>>(
      participant, participant.topic<ActuatorCommandsPubSubType>(), "step", dispatcher,
      [this](const ActuatorCommands& commands, const dds::ParticipantId& writer) {
        on_commands(commands, writer);
      });
  status_reader_ = std::make_unique<dds::Reader<ComponentStatus>>(
      participant, participant.topic<ComponentStatusPubSubType>(), "status", dispatcher,
      [this](const ComponentStatus& status, const dds::ParticipantId& writer) {
        on_status(status, writer);
      });
  swap_reader_ = std::make_unique<dds::Reader<SwapRequest>>(
      participant, participant.topic<SwapRequestPubSubType>(), "control", dispatcher,
      [this](const SwapRequest& request) { on_swap_request(request); });
}

OrchestratorNode::~OrchestratorNode() {
  swap_reader_.reset();
  status_reader_.reset();
  command_reader_.reset();
  measurement_reader_.reset();
  truth_reader_.reset();
}

void OrchestratorNode::start(const RunSpec& spec) {
  auto run = std::make_unique<ActiveRun>(spec, Clock::now());
  const scenario::Scenario& s = *spec.scenario;
  for (const auto& name : s.facts.standby_controllers) {
    run->standbys[controller_component(name)] = ActiveRun::StandbySeen{};
  }
  run->result.run_id = spec.run_id;
  run->result.scenario = s.name();
  run->result.seed = s.facts.seed;
  run->result.warnings = s.warnings;
  run->result.signals = trace_signals(s);
  RunControl control = dds::configure_sample(spec.key, s.facts);
  std::lock_guard lock(mutex_);
  run->foreign_before = foreign_;
  runs_[spec.key] = std::move(run);
  control_writer_.write(control);
}

void OrchestratorNode::grant(ActiveRun& run) {
  const RunFacts& facts = run.spec.scenario->facts;
  std::int64_t limit = std::min(facts.steps, run.rows.next_row() + kLookahead);
  if (run.spec.pace > 0) {
    const double wall = seconds_between(run.first_step_at, Clock::now());
    const auto paced =
        static_cast<std::int64_t>(std::floor(wall * run.spec.pace / ns_to_seconds(facts.period))) +
        1;
    limit = std::min(limit, paced);
  }
  // Re-grant only when at most half a window is outstanding: one grant per kLookahead/2 steps.
  if (limit <= run.granted) return;
  if (run.spec.pace <= 0 && run.granted - run.rows.next_row() > kLookahead / 2) return;
  StepGrant sample;
  sample.session(run.spec.key.session);
  sample.run(run.spec.key.run);
  sample.step(limit);
  sample.t_sample_ns((limit - 1) * facts.period);
  sample.schedule(dds::to_samples(run.schedule));
  dds::ControllerWriters controllers;
  for (const auto& [component, writer] : run.writers) {
    if (const auto name = controller_of_component(component)) controllers[*name] = writer;
  }
  sample.controllers(dds::to_samples(controllers));
  run.granted = limit;
  grant_writer_.write(sample);
}

OrchestratorNode::ActiveRun* OrchestratorNode::running(std::uint32_t session, std::uint32_t run) {
  const dds::RunKey key{session, run};
  auto found = runs_.find(key);
  if (found == runs_.end()) {
    if (!ended_.contains(key)) ++foreign_;
    return nullptr;
  }
  return found->second->phase == ActiveRun::Phase::running ? found->second.get() : nullptr;
}

template <class Frames, class Add>
void OrchestratorNode::take(const Frames& frames, const Origin& origin, Add add) {
  std::lock_guard lock(mutex_);
  for (const auto& entry : frames.entries()) {
    ActiveRun* run = running(frames.session(), entry.run());
    if (run == nullptr) continue;
    if (!from_component(*run, origin, frames, entry)) continue;
    try {
      const std::optional<bool> fitted = add(*run, entry);
      if (!fitted) continue;
      if (!*fitted) ++run->out_of_order;
      complete_rows(*run);
    } catch (const OutputError& error) {
      run->result.output_failed = true;
      finish(*run, RunStatus::failed, error.what());
    } catch (const std::exception& error) {
      // Assembling, scoring or writing a row failed (a trace write, a frame that does not fit the
      // layout): the run ends failed with the message instead of the exception leaving the DDS
      // callback, which would abort the process.
      finish(*run, RunStatus::failed, error.what());
    }
  }
}

template <class Frames, class Entry>
bool OrchestratorNode::from_component(ActiveRun& run, const Origin& origin, const Frames& frames,
                                      const Entry& entry) {
  const auto bound = run.writers.find(origin.component);
  if (bound != run.writers.end() && bound->second == origin.writer) return true;
  // A frame from a participant that is not the component's: forged or stray. Passed over only
  // when it could not reach the trace anyway: a command under a name no status of the run has
  // used, for a step another controller is in charge of (the first grant follows the READY of
  // every component of the run, so the participant of each is known by then).
  if constexpr (std::is_same_v<Frames, ActuatorCommands>) {
    if (bound == run.writers.end() && frames.controller() != run.schedule.active_at(entry.step())) {
      return false;
    }
  }
  finish(run, RunStatus::failed,
         std::string("unexpected writer on ") + origin.topic + ": participant " +
             dds::format_participant_id(origin.writer) + " is not the run's " + origin.component);
  return false;
}

void OrchestratorNode::on_truths(const TruthFrames& frames, const dds::ParticipantId& writer) {
  take(frames, {writer, std::string(kPlantComponent), "truth_frames"},
       [](ActiveRun& run, const TruthFrame& frame) -> std::optional<bool> {
         return run.rows.add_truth(frame);
       });
}

void OrchestratorNode::on_measurements(const MeasurementFrames& frames,
                                       const dds::ParticipantId& writer) {
  take(frames, {writer, std::string(kSensorsComponent), "measurement_frames"},
       [](ActiveRun& run, const MeasurementFrame& frame) -> std::optional<bool> {
         return run.rows.add_measurement(frame);
       });
}

void OrchestratorNode::on_commands(const ActuatorCommands& commands,
                                   const dds::ParticipantId& writer) {
  take(commands, {writer, controller_component(commands.controller()), "actuator_commands"},
       [&](ActiveRun& run, const ActuatorCommand& command) -> std::optional<bool> {
         // The schedule of a step the command exists for is final: swaps are accepted only for
         // steps not granted yet.
         return run.rows.add_command(commands.controller(), run.schedule.active_at(command.step()),
                                     command);
       });
}

void OrchestratorNode::complete_rows(ActiveRun& run) {
  const RowAssembler::Outcome outcome = run.rows.complete();
  if (outcome.rows > 0) run.watchdog.progressed(Clock::now());
  switch (outcome.end) {
    case RowAssembler::Outcome::End::none:
      grant(run);
      return;
    case RowAssembler::Outcome::End::crashed:
      run.result.crashed = true;
      run.result.crash_reason = outcome.reason;
      run.result.at_crash = outcome.at_crash;
      finish(run, RunStatus::completed, "");
      return;
    case RowAssembler::Outcome::End::last_row:
      finish(run, RunStatus::completed, "");
      return;
    case RowAssembler::Outcome::End::inconsistent:
      finish(run, RunStatus::failed, outcome.reason);
      return;
  }
}

void OrchestratorNode::on_status(const ComponentStatus& status, const dds::ParticipantId& writer) {
  std::lock_guard lock(mutex_);
  auto found = runs_.find(dds::key_of(status));
  if (found == runs_.end()) return;
  ActiveRun& run = *found->second;
  // A component is the participant its first status of the run came from (each sends CONFIGURING
  // as soon as RUN_CONFIGURE reaches it). A status under its name from another participant is not
  // believed: neither its state nor its text counts, and the run fails saying whose it was.
  const auto [bound, first] = run.writers.try_emplace(status.component_name(), writer);
  if (!first && bound->second != writer) {
    finish(run, RunStatus::failed,
           "unexpected writer on component_status: participant " +
               dds::format_participant_id(writer) + " is not the run's " + status.component_name() +
               " (" + dds::format_participant_id(bound->second) + ")");
    return;
  }
  if (!run.watchdog.heard(status, Clock::now())) {
    on_standby_status(run, status);
    return;
  }
  if (status.state() == COMPONENT_FAILED && run.phase != ActiveRun::Phase::ending) {
    finish(run, RunStatus::failed, status.reason());
    return;
  }
  if (run.phase == ActiveRun::Phase::configuring) try_start(run, false);
}

void OrchestratorNode::on_standby_status(ActiveRun& run, const ComponentStatus& status) {
  // A standby: declared in the scenario, or a controller hot-plugged with `node controller --join`.
  const auto name = controller_of_component(status.component_name());
  if (!name) return;
  auto& seen = run.standbys[status.component_name()];
  // A controller becoming ready while the run goes on has joined it (declared standbys are ready
  // before the first step).
  const bool joined = run.phase == ActiveRun::Phase::running && status.state() == COMPONENT_READY &&
                      !(seen.heard && seen.status.state() == COMPONENT_READY);
  seen.status = status;
  seen.heard = true;
  seen.last_heard = Clock::now();
  // A failed standby is only left out: the trace stops waiting for its commands.
  if (status.state() == COMPONENT_FAILED && run.rows.leave_out(*name) &&
      run.phase == ActiveRun::Phase::running) {
    complete_rows(run);
  }
  if (!joined) return;
  JoinRecord join{*name, run.rows.next_row(), status.block_yaml(), ""};
  if (!join.block_yaml.empty()) join.file = "joins/" + *name + ".yaml";
  run.result.joins.push_back(std::move(join));
  spdlog::info("run {}: {} joined at step {}", run.spec.key.run, status.component_name(),
               run.rows.next_row());
}

void OrchestratorNode::try_start(ActiveRun& run, bool without_missing_standbys) {
  if (!run.watchdog.all_ready()) return;
  // The components checked their ends of the paths; these are the orchestrator's (a first grant
  // written before the writer has matched the plant's reader would be lost, and so would the first
  // frames of a writer this node's reader has not matched yet).
  int controllers = 1;
  for (const auto& [component, seen] : run.standbys) {
    const bool ready = seen.heard && seen.status.state() == COMPONENT_READY;
    if (!ready && !without_missing_standbys) return;
    controllers += ready;
  }
  if (grant_writer_.matched_readers() < 1 || truth_reader_->matched_writers() < 1 ||
      measurement_reader_->matched_writers() < 1 ||
      command_reader_->matched_writers() < controllers) {
    return;
  }
  for (const auto& [component, seen] : run.standbys) {
    const bool ready = seen.heard && seen.status.state() == COMPONENT_READY;
    const std::string name = *controller_of_component(component);
    run.result.standbys[name] = ready ? "shadowing" : "not ready: left out, its swaps dropped";
    if (!ready) run.rows.leave_out(name);
  }
  // A swap to a standby that is not there would stall the run: the active controller stays in
  // charge.
  run.schedule.keep_only([&](const std::string& name) { return run.standby_ready(name); });
  run.phase = ActiveRun::Phase::running;
  run.first_step_at = Clock::now();
  run.watchdog.progressed(run.first_step_at);
  run.result.startup_s = seconds_between(run.configured_at, run.first_step_at);
  grant(run);
}

std::string OrchestratorNode::refusal(const ActiveRun& run, const std::string& name,
                                      std::int64_t step) const {
  const scenario::Scenario& s = *run.spec.scenario;
  if (run.phase != ActiveRun::Phase::running && run.phase != ActiveRun::Phase::configuring) {
    return "the run is over";
  }
  if (step >= s.facts.steps) return "T is after the end of the run";
  if (step < std::max(run.granted, run.rows.next_row())) {
    return "T has passed: step " + std::to_string(step) + " may already be computed (steps up to " +
           std::to_string(run.granted - 1) + " are granted)";
  }
  if (!run.standby_ready(name)) return "no ready controller named '" + name + "' in this run";
  const auto& declared = s.facts.standby_controllers;
  if (name != kMainController &&
      std::find(declared.begin(), declared.end(), name) == declared.end()) {
    // A joined controller: it shadows a while before it may take over.
    const ComponentStatus& status = run.standbys.at(controller_component(name)).status;
    const std::int64_t first_step = status.step() - status.frames_in() + 1;
    if (step < first_step + s.hot_plug_shadow_steps) {
      return "a joined controller shadows " + std::to_string(s.hot_plug_shadow_steps) +
             " steps before it can take over";
    }
  }
  return "";
}

void OrchestratorNode::on_swap_request(const SwapRequest& request) {
  std::lock_guard lock(mutex_);
  auto found = runs_.find(dds::key_of(request));
  if (found == runs_.end()) return;  // another orchestrator's run
  ActiveRun& run = *found->second;
  const Nanoseconds period = run.spec.scenario->facts.period;
  const std::int64_t step = ceil_div(std::max<Nanoseconds>(0, request.t_sample_ns()), period);
  SwapDecision decision;
  decision.session(request.session());
  decision.run(request.run());
  decision.request_id(request.request_id());
  decision.step(step);
  decision.t_sample_ns(step * period);
  decision.reason(refusal(run, request.controller(), step));
  decision.accepted(decision.reason().empty());
  if (decision.accepted()) {
    run.schedule.hand_over(step, request.controller());
    spdlog::info("run {}: swap to {} at step {}", run.spec.key.run, request.controller(), step);
  }
  try {
    decision_writer_.write(decision);
    decision_writer_.forget(decision);  // a decision is final: its instance is done with
  } catch (const std::exception& error) {
    spdlog::error("cannot answer swap request: {}", error.what());
  }
}

void OrchestratorNode::finish(ActiveRun& run, RunStatus status, const std::string& reason) {
  if (run.phase == ActiveRun::Phase::ending) return;
  const RunFacts& facts = run.spec.scenario->facts;
  const auto now = Clock::now();
  const std::int64_t rows = run.rows.next_row();
  RunResult& r = run.result;
  r.status = status;
  r.reason = reason;
  r.steps = rows;
  r.sim_time_s = ns_to_seconds(rows * facts.period);
  if (run.phase == ActiveRun::Phase::running)
    r.wall_time_s = seconds_between(run.first_step_at, now);
  else
    r.startup_s = seconds_between(run.configured_at, now);
  const Scorer& scorer = run.rows.scorer();
  const auto rms = scorer.rms();
  r.rms.clear();
  for (std::size_t i = 0; i < facts.references.size(); ++i)
    r.rms.emplace_back(facts.references[i].name, rms[i]);
  r.rms.emplace_back("total", scorer.total());
  r.swaps.clear();
  for (const auto& swap : run.schedule.swaps()) {
    if (swap.step < rows)
      r.swaps.push_back(SwapRecord{ns_to_seconds(swap.step * facts.period), swap.step, swap.to});
  }
  r.max_abs.clear();
  for (std::size_t i = 0; i < facts.truth.size(); ++i) {
    r.max_abs.emplace_back(facts.truth[i].name, scorer.max_abs()[i]);
  }
  r.controller = run.rows.last_diagnostics();
  try {
    run.rows.close_trace();
  } catch (const OutputError& error) {
    r.status = RunStatus::failed;
    r.reason = error.what();
    r.output_failed = true;
  } catch (const std::exception& error) {
    r.status = RunStatus::failed;
    r.reason = error.what();
  }
  run.phase = ActiveRun::Phase::ending;
  run.ending_since = now;
  if (!run.abandoned) end_run(run);
}

void OrchestratorNode::end_run(ActiveRun& run) {
  RunControl control;
  control.session(run.spec.key.session);
  control.run(run.spec.key.run);
  control.command(RUN_END);
  control.t_sample_ns(run.rows.next_row() * run.spec.scenario->facts.period);
  control.reason(run.result.reason);
  try {
    control_writer_.write(control);
  } catch (const std::exception& error) {
    spdlog::error("cannot publish the end of run {}: {}", run.spec.key.run, error.what());
  }
}

void OrchestratorNode::fail(const dds::RunKey& key, const std::string& reason) {
  fail_from_outside(key, reason, false);
}

void OrchestratorNode::abandon(const dds::RunKey& key, const std::string& reason) {
  fail_from_outside(key, reason, true);
}

void OrchestratorNode::fail_from_outside(const dds::RunKey& key, const std::string& reason,
                                         bool abandoned) {
  std::lock_guard lock(mutex_);
  auto found = runs_.find(key);
  if (found == runs_.end()) return;
  found->second->abandoned = found->second->abandoned || abandoned;
  finish(*found->second, RunStatus::failed, reason);
}

std::uint64_t OrchestratorNode::unregistered_instances() const {
  std::lock_guard lock(mutex_);
  return control_writer_.unregistered() + grant_writer_.unregistered() +
         summary_writer_.unregistered() + decision_writer_.unregistered();
}

bool OrchestratorNode::active() const {
  std::lock_guard lock(mutex_);
  return !runs_.empty();
}

RunResult OrchestratorNode::conclude(ActiveRun& run) {
  run.result.lockstep = run.watchdog.counters();
  run.result.lockstep["orchestrator"] =
      ComponentCounters{run.rows.next_row(), run.out_of_order, foreign_ - run.foreign_before};
  RunTiming& timing = run.result.timing;
  timing.in_process = run.spec.in_process;
  timing.trace_s = run.rows.trace_busy_s();
  for (const auto& [component, counters] : run.result.lockstep) {
    const double busy_s = ns_to_seconds(counters.busy_ns);
    if (component == kPlantComponent) timing.plant_s = busy_s;
    if (component == kSensorsComponent) timing.sensors_s = busy_s;
    if (controller_of_component(component)) timing.controller_s += busy_s;
  }
  // Standbys are not among the components the watchdog hears: their last status says.
  for (const auto& [component, seen] : run.standbys) {
    if (seen.heard) timing.controller_s += ns_to_seconds(seen.status.busy_ns());
  }
  RunSummary summary;
  summary.session(run.spec.key.session);
  summary.run(run.spec.key.run);
  summary.step(run.rows.next_row());
  summary.t_sample_ns(run.rows.next_row() * run.spec.scenario->facts.period);
  summary.status(std::string(to_string(run.result.status)));
  summary.reason(run.result.reason);
  summary.summary_json(run.result.to_json());
  try {
    summary_writer_.write(summary);
  } catch (const std::exception&) {
    // Watchers miss this summary; summary.json and the result store still get it.
  }
  // The run's instances are done with: kept registered, the last samples of every run a lane
  // ever served would stay in these writers' histories and in every reader's, for the whole batch.
  control_writer_.forget(key_sample<RunControl>(run.spec.key));
  grant_writer_.forget(key_sample<StepGrant>(run.spec.key));
  summary_writer_.forget(key_sample<RunSummary>(run.spec.key));
  return std::move(run.result);
}

std::vector<std::pair<dds::RunKey, RunResult>> OrchestratorNode::poll() {
  std::vector<std::pair<dds::RunKey, RunResult>> finished;
  std::lock_guard lock(mutex_);
  control_writer_.forget_acknowledged();
  summary_writer_.forget_acknowledged();
  grant_writer_.forget_acknowledged();
  decision_writer_.forget_acknowledged();
  const auto now = Clock::now();
  for (auto it = runs_.begin(); it != runs_.end();) {
    ActiveRun& run = *it->second;
    if (run.phase == ActiveRun::Phase::configuring) {
      try_start(run, run.watchdog.ready_time_over(now));
      if (run.phase == ActiveRun::Phase::configuring && run.watchdog.ready_time_over(now)) {
        finish(run, RunStatus::failed, run.watchdog.not_ready());
      }
    } else if (run.phase == ActiveRun::Phase::running) {
      const std::string in_charge =
          controller_component(run.schedule.active_at(run.rows.next_row()));
      // A silent standby is left out rather than stalling the trace; one in charge is watched.
      const double heartbeat_s = run.spec.scenario->timeouts.heartbeat_s;
      bool left_out = false;
      for (const auto& [component, seen] : run.standbys) {
        if (component != in_charge && seen.heard &&
            seconds_between(seen.last_heard, now) > heartbeat_s) {
          left_out = run.rows.leave_out(*controller_of_component(component)) || left_out;
        }
      }
      if (left_out) complete_rows(run);  // which may end the run
      if (run.phase == ActiveRun::Phase::running) {
        const auto reason = run.watchdog.stalled(now, in_charge, run.rows.waiting_for(run.schedule),
                                                 run.rows.next_row());
        if (reason) {
          run.result.unresponsive = run.watchdog.silent(now, in_charge);
          finish(run, RunStatus::failed, *reason);
        } else if (run.spec.pace > 0)
          grant(run);
      }
    }
    if (run.phase == ActiveRun::Phase::ending) {
      // Final counters come with DONE; a dead component never sends it, so do not wait long, and
      // hardly at all for a failed run (its reason is known; the 5 s bound to end it counts). An
      // abandoned run was not told to end, so nothing will come.
      const double wait_for_done_s = run.abandoned                            ? 0.0
                                     : run.result.status == RunStatus::failed ? 0.3
                                                                              : 1.0;
      if (run.watchdog.all_final() || seconds_between(run.ending_since, now) > wait_for_done_s) {
        finished.emplace_back(it->first, conclude(run));
        ended_.add(it->first);
        it = runs_.erase(it);
        continue;
      }
    }
    ++it;
  }
  return finished;
}

void OrchestratorNode::shutdown(std::uint32_t session) {
  RunControl control;
  control.session(session);
  control.run(0xFFFFFFFFu);
  control.command(RUN_SHUTDOWN);
  control_writer_.write(control);
}

}  // namespace indisim::orchestrator
