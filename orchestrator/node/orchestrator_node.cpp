#include "orchestrator/node/orchestrator_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "orchestrator/reference.hpp"
#include "orchestrator/trace_writer.hpp"

namespace indisim::orchestrator {

using Clock = std::chrono::steady_clock;

namespace {

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

struct OrchestratorNode::ActiveRun {
  struct Slot {
    std::int64_t step = -1;
    bool has_truth = false, has_measurement = false, has_command = false;
    bool crashed = false;
    std::string crash_reason;
    std::vector<double> truth, measured, command;
    std::vector<std::uint8_t> stale;
    std::vector<std::string> diagnostic_names;  // of the command's controller, "<name>_<unit>"
    std::vector<double> diagnostic_values;
  };
  struct ComponentSeen {
    ComponentStatus status;
    Clock::time_point last_heard;
    bool heard = false;
  };
  enum class Phase { configuring, running, ending, finished };

  RunSpec spec;
  Phase phase = Phase::configuring;
  std::vector<ScheduledSwap> schedule;            // ordered by step
  std::map<std::string, ComponentSeen> standbys;  // "controller:<NAME>" shadowing or joining
  std::unique_ptr<ReferenceGenerator> reference;
  std::unique_ptr<Scorer> scorer;
  std::unique_ptr<TraceWriter> trace;
  std::vector<Slot> slots;
  std::vector<double> reference_values;
  std::int64_t next_row = 0;
  std::int64_t granted = 0;
  std::map<std::string, ComponentSeen> components;  // expected components
  Clock::time_point configured_at, first_step_at, last_progress, ending_since;
  std::int64_t out_of_order = 0;
  bool abandoned = false;  // a process serving the run died: publish nothing more for it
  RunResult result;

  const std::string& active_at(std::int64_t step) const {
    static const std::string main_controller = "controller";
    const std::string* active = &main_controller;
    for (const auto& swap : schedule) {
      if (swap.step <= step) active = &swap.to;
    }
    return *active;
  }
  bool standby_ready(const std::string& name) const {
    if (name == "controller") return true;
    const auto found = standbys.find("controller:" + name);
    return found != standbys.end() && found->second.heard &&
           found->second.status.state() != COMPONENT_FAILED &&
           found->second.status.state() != COMPONENT_CONFIGURING;
  }
  Slot& slot(std::int64_t step) { return slots[static_cast<std::size_t>(step) % slots.size()]; }
  Slot* slot_for(std::int64_t step) {
    if (step < next_row || step >= next_row + static_cast<std::int64_t>(slots.size()))
      return nullptr;
    Slot& s = slot(step);
    if (s.step != step) {
      s.step = step;
      s.has_truth = s.has_measurement = s.has_command = false;
      s.crashed = false;
    }
    return &s;
  }
};

OrchestratorNode::OrchestratorNode(dds::Participant& participant, dds::Dispatcher& dispatcher)
    : control_writer_(participant, participant.topic<RunControlPubSubType>(), "control"),
      grant_writer_(participant, participant.topic<StepGrantPubSubType>(), "step"),
      summary_writer_(participant, participant.topic<RunSummaryPubSubType>(), "control"),
      decision_writer_(participant, participant.topic<SwapDecisionPubSubType>(), "control") {
  truth_reader_ = std::make_unique<dds::Reader<TruthFrames>>(
      participant, participant.topic<TruthFramesPubSubType>(), "step", dispatcher,
      [this](const TruthFrames& frames) { on_truths(frames); });
  measurement_reader_ = std::make_unique<dds::Reader<MeasurementFrames>>(
      participant, participant.topic<MeasurementFramesPubSubType>(), "step", dispatcher,
      [this](const MeasurementFrames& frames) { on_measurements(frames); });
  command_reader_ = std::make_unique<dds::Reader<ActuatorCommands>>(
      participant, participant.topic<ActuatorCommandsPubSubType>(), "step", dispatcher,
      [this](const ActuatorCommands& commands) { on_commands(commands); });
  status_reader_ = std::make_unique<dds::Reader<ComponentStatus>>(
      participant, participant.topic<ComponentStatusPubSubType>(), "status", dispatcher,
      [this](const ComponentStatus& status) { on_status(status); });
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
  auto run = std::make_unique<ActiveRun>();
  run->spec = spec;
  const Scenario& s = *spec.scenario;
  config::LoadContext context;
  run->reference = std::make_unique<ReferenceGenerator>(
      config::ParamReader(s.root, "", context).child("reference"), s.truth, s.initial_truth);
  run->scorer = std::make_unique<Scorer>(s.truth, s.references, s.score_signals);
  if (!spec.trace_file.empty()) {
    run->trace =
        std::make_unique<TraceWriter>(spec.trace_file, s.truth, s.references, s.truth, s.actuators);
  }
  run->slots.resize(2 * kLookahead + 2);
  run->reference_values.resize(s.references.size());
  for (const char* name : {"plant", "sensors", "controller:controller"}) {
    run->components[name] = ActiveRun::ComponentSeen{};
  }
  for (const auto& name : s.standby_controllers) {
    run->standbys["controller:" + name] = ActiveRun::ComponentSeen{};
  }
  run->schedule = s.swaps;
  run->result.run_id = spec.run_id;
  run->result.scenario = s.name;
  run->result.seed = s.seed;
  run->result.warnings = s.warnings;
  run->configured_at = run->last_progress = Clock::now();

  RunControl control;
  control.session(spec.key.session);
  control.run(spec.key.run);
  control.command(RUN_CONFIGURE);
  control.seed(s.seed);
  control.scenario_yaml(s.text);
  control.period_ns(s.period);
  control.steps(s.steps);
  control.t_sample_ns(0);
  std::lock_guard lock(mutex_);
  runs_[spec.key] = std::move(run);
  control_writer_.write(control);
}

void OrchestratorNode::grant(ActiveRun& run) {
  const Scenario& s = *run.spec.scenario;
  std::int64_t limit = std::min(s.steps, run.next_row + kLookahead);
  if (run.spec.pace > 0) {
    const double wall = seconds_between(run.first_step_at, Clock::now());
    const auto paced =
        static_cast<std::int64_t>(std::floor(wall * run.spec.pace / ns_to_seconds(s.period))) + 1;
    limit = std::min(limit, paced);
  }
  // Re-grant only when at most half a window is outstanding: one grant per kLookahead/2 steps.
  if (limit <= run.granted) return;
  if (run.spec.pace <= 0 && run.granted - run.next_row > kLookahead / 2) return;
  StepGrant sample;
  sample.session(run.spec.key.session);
  sample.run(run.spec.key.run);
  sample.step(limit);
  sample.t_sample_ns((limit - 1) * s.period);
  for (const auto& swap : run.schedule) {
    sample.swap_steps().push_back(swap.step);
    sample.swap_controllers().push_back(swap.to);
  }
  run.granted = limit;
  grant_writer_.write(sample);
}

OrchestratorNode::ActiveRun* OrchestratorNode::running(std::uint32_t session, std::uint32_t run) {
  auto found = runs_.find(dds::RunKey{session, run});
  if (found == runs_.end() || found->second->phase != ActiveRun::Phase::running) return nullptr;
  return found->second.get();
}

void OrchestratorNode::on_truths(const TruthFrames& frames) {
  std::lock_guard lock(mutex_);
  for (const TruthFrame& frame : frames.entries()) {
    ActiveRun* run = running(frames.session(), frame.run());
    if (run == nullptr) continue;
    auto* slot = run->slot_for(frame.step());
    const std::size_t n = frame.signal_count();
    if (slot == nullptr || slot->has_truth || frame.times_ns().empty() ||
        n != run->spec.scenario->truth.size()) {
      ++run->out_of_order;
      continue;
    }
    const auto& values = frame.values();
    slot->truth.assign(values.end() - static_cast<std::ptrdiff_t>(n), values.end());  // at t_k
    slot->crashed = frame.crashed();
    slot->crash_reason = frame.crash_reason();
    slot->has_truth = true;
    complete_rows(*run);
  }
}

void OrchestratorNode::on_measurements(const MeasurementFrames& frames) {
  std::lock_guard lock(mutex_);
  for (const MeasurementFrame& frame : frames.entries()) {
    ActiveRun* run = running(frames.session(), frame.run());
    if (run == nullptr) continue;
    auto* slot = run->slot_for(frame.step());
    if (slot == nullptr || slot->has_measurement) {
      ++run->out_of_order;
      continue;
    }
    slot->measured.assign(frame.values().begin(), frame.values().end());
    slot->stale.assign(frame.stale().begin(), frame.stale().end());
    slot->has_measurement = true;
    complete_rows(*run);
  }
}

void OrchestratorNode::on_commands(const ActuatorCommands& commands) {
  std::lock_guard lock(mutex_);
  for (const ActuatorCommand& command : commands.entries()) {
    ActiveRun* run = running(commands.session(), command.run());
    // Standby commands never reach the trace: only the controller in charge at that step.
    if (run == nullptr || commands.controller() != run->active_at(command.step())) continue;
    auto* slot = run->slot_for(command.step());
    if (slot == nullptr || slot->has_command) {
      ++run->out_of_order;
      continue;
    }
    slot->command.assign(command.values().begin(), command.values().end());
    slot->diagnostic_names.assign(command.diagnostic_names().begin(),
                                  command.diagnostic_names().end());
    slot->diagnostic_values.assign(command.diagnostic_values().begin(),
                                   command.diagnostic_values().end());
    slot->has_command = true;
    complete_rows(*run);
  }
}

void OrchestratorNode::complete_rows(ActiveRun& run) {
  const Scenario& s = *run.spec.scenario;
  while (run.phase == ActiveRun::Phase::running) {
    ActiveRun::Slot& slot = run.slot(run.next_row);
    if (slot.step != run.next_row || !slot.has_truth || !slot.has_measurement ||
        !slot.has_command) {
      break;
    }
    const Nanoseconds t = run.next_row * s.period;
    run.reference->evaluate(t, run.reference_values);
    if (run.trace) {
      run.trace->write_row(t, slot.truth, run.reference_values, slot.measured, slot.stale,
                           slot.command);
    }
    run.scorer->add_row(slot.truth, run.reference_values);
    run.last_progress = Clock::now();
    ++run.next_row;
    if (slot.crashed) {
      run.result.crashed = true;
      run.result.crash_reason = slot.crash_reason;
      for (std::size_t i = 0; i < s.truth.size(); ++i) {
        run.result.at_crash.emplace_back(column_name(s.truth[i], "_at_crash"), slot.truth[i]);
      }
      finish(run, "completed", "");
      return;
    }
    if (run.next_row == s.steps) {
      finish(run, "completed", "");
      return;
    }
  }
  grant(run);
}

void OrchestratorNode::on_status(const ComponentStatus& status) {
  std::lock_guard lock(mutex_);
  auto found = runs_.find(dds::key_of(status));
  if (found == runs_.end()) return;
  ActiveRun& run = *found->second;
  auto component = run.components.find(status.component_name());
  if (component == run.components.end()) {
    // A standby: declared in the scenario, or a controller hot-plugged with `node controller
    // --join`.
    if (status.component_name().rfind("controller:", 0) != 0) return;
    auto& seen = run.standbys[status.component_name()];
    // A controller becoming ready while the run goes on has joined it (declared standbys are ready
    // before the first step).
    const bool joined = run.phase == ActiveRun::Phase::running &&
                        status.state() == COMPONENT_READY &&
                        !(seen.heard && seen.status.state() == COMPONENT_READY);
    seen.status = status;
    seen.last_heard = Clock::now();
    seen.heard = true;
    if (joined) {
      run.result.joins.push_back({status.component_name().substr(11), run.next_row});
      spdlog::info("run {}: {} joined at step {}", run.spec.key.run, status.component_name(),
                   run.next_row);
    }
    return;
  }
  component->second.status = status;
  component->second.last_heard = Clock::now();
  component->second.heard = true;
  if (run.phase == ActiveRun::Phase::finished) return;
  if (status.state() == COMPONENT_FAILED && run.phase != ActiveRun::Phase::ending) {
    finish(run, "failed", status.reason());
    return;
  }
  if (run.phase == ActiveRun::Phase::configuring) try_start(run, false);
}

void OrchestratorNode::try_start(ActiveRun& run, bool without_missing_standbys) {
  for (const auto& [name, seen] : run.components) {
    if (!seen.heard || seen.status.state() != COMPONENT_READY) return;
  }
  // The plant checked its end of the grant path; this is the writer's end (a first grant written
  // before the writer has matched the plant's reader would be lost).
  if (grant_writer_.matched_readers() < 1) return;
  for (const auto& [component, seen] : run.standbys) {
    const std::string name = component.substr(11);
    const bool ready = seen.heard && seen.status.state() == COMPONENT_READY;
    if (!ready && !without_missing_standbys) return;
    run.result.standbys[name] = ready ? "shadowing" : "not ready: left out, its swaps dropped";
  }
  // A swap to a standby that is not there would stall the run: the active controller stays in
  // charge.
  std::erase_if(run.schedule,
                [&](const ScheduledSwap& swap) { return !run.standby_ready(swap.to); });
  run.phase = ActiveRun::Phase::running;
  run.first_step_at = run.last_progress = Clock::now();
  run.result.startup_s = seconds_between(run.configured_at, run.first_step_at);
  grant(run);
}

void OrchestratorNode::on_swap_request(const SwapRequest& request) {
  std::lock_guard lock(mutex_);
  SwapDecision decision;
  decision.session(request.session());
  decision.run(request.run());
  decision.request_id(request.request_id());
  decision.accepted(false);
  decision.step(-1);
  auto found = runs_.find(dds::key_of(request));
  if (found == runs_.end()) return;  // another orchestrator's run
  ActiveRun& run = *found->second;
  const Scenario& s = *run.spec.scenario;
  const std::int64_t step = ceil_div(std::max<Nanoseconds>(0, request.t_sample_ns()), s.period);
  decision.step(step);
  decision.t_sample_ns(step * s.period);
  const std::string& name = request.controller();
  const auto standby = run.standbys.find("controller:" + name);
  const bool declared =
      name == "controller" || std::find(s.standby_controllers.begin(), s.standby_controllers.end(),
                                        name) != s.standby_controllers.end();
  if (run.phase != ActiveRun::Phase::running && run.phase != ActiveRun::Phase::configuring) {
    decision.reason("the run is over");
  } else if (step >= s.steps) {
    decision.reason("T is after the end of the run");
  } else if (step < std::max<std::int64_t>(run.granted - 1, run.next_row)) {
    decision.reason("T has passed: step " + std::to_string(step) +
                    " may already be integrated (steps up to " + std::to_string(run.granted - 1) +
                    " are granted)");
  } else if (!run.standby_ready(name)) {
    decision.reason("no ready controller named '" + name + "' in this run");
  } else if (!declared && step < standby->second.status.step() -
                                     standby->second.status.frames_in() + 1 +
                                     s.hot_plug_shadow_steps) {
    decision.reason("a joined controller shadows " + std::to_string(s.hot_plug_shadow_steps) +
                    " steps before it can take over");
  } else {
    std::erase_if(run.schedule, [&](const ScheduledSwap& swap) { return swap.step >= step; });
    run.schedule.push_back(ScheduledSwap{step, name});
    decision.accepted(true);
    spdlog::info("run {}: swap to {} at step {}", run.spec.key.run, name, step);
  }
  try {
    decision_writer_.write(decision);
  } catch (const std::exception& error) {
    spdlog::error("cannot answer swap request: {}", error.what());
  }
}

void OrchestratorNode::finish(ActiveRun& run, const std::string& status,
                              const std::string& reason) {
  if (run.phase == ActiveRun::Phase::ending || run.phase == ActiveRun::Phase::finished) return;
  const Scenario& s = *run.spec.scenario;
  const auto now = Clock::now();
  RunResult& r = run.result;
  r.status = status;
  r.reason = reason;
  r.steps = run.next_row;
  r.sim_time_s = ns_to_seconds(run.next_row * s.period);
  if (run.phase == ActiveRun::Phase::running)
    r.wall_time_s = seconds_between(run.first_step_at, now);
  else
    r.startup_s = seconds_between(run.configured_at, now);
  const auto rms = run.scorer->rms();
  r.rms.clear();
  for (std::size_t i = 0; i < s.references.size(); ++i)
    r.rms.emplace_back(s.references[i].name, rms[i]);
  r.rms.emplace_back("total", run.scorer->total());
  r.swaps.clear();
  for (const auto& swap : run.schedule) {
    if (swap.step < run.next_row)
      r.swaps.push_back(SwapRecord{ns_to_seconds(swap.step * s.period), swap.step, swap.to});
  }
  r.max_abs.clear();
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    r.max_abs.emplace_back(s.truth[i].name, run.scorer->max_abs()[i]);
  }
  // The diagnostic outputs that came with the command of the last row written (its controller was
  // in charge at that step); only step next_row + 2 kLookahead + 1, never granted, would reuse it.
  r.controller.clear();
  if (const ActiveRun::Slot* last = run.next_row > 0 ? &run.slot(run.next_row - 1) : nullptr;
      last != nullptr && last->step == run.next_row - 1) {
    for (std::size_t i = 0; i < last->diagnostic_names.size() && i < last->diagnostic_values.size();
         ++i)
      r.controller.emplace_back(last->diagnostic_names[i], last->diagnostic_values[i]);
  }
  if (run.trace) {
    try {
      run.trace->close();
    } catch (const std::exception& error) {
      r.status = "failed";
      r.reason = error.what();
    }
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
  control.seed(run.spec.scenario->seed);
  control.t_sample_ns(run.next_row * run.spec.scenario->period);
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
  finish(*found->second, "failed", reason);
}

bool OrchestratorNode::active() const {
  std::lock_guard lock(mutex_);
  return !runs_.empty();
}

std::vector<std::pair<dds::RunKey, RunResult>> OrchestratorNode::poll() {
  std::vector<std::pair<dds::RunKey, RunResult>> finished;
  std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  for (auto it = runs_.begin(); it != runs_.end();) {
    ActiveRun& run = *it->second;
    const Timeouts& timeouts = run.spec.scenario->timeouts;
    if (run.phase == ActiveRun::Phase::configuring) {
      try_start(run, seconds_between(run.configured_at, now) > timeouts.ready_s);
    }
    if (run.phase == ActiveRun::Phase::configuring &&
        seconds_between(run.configured_at, now) > timeouts.ready_s) {
      std::string missing;
      for (const auto& [name, seen] : run.components) {
        if (!seen.heard || seen.status.state() != COMPONENT_READY)
          missing += (missing.empty() ? "" : ", ") + name;
      }
      finish(run, "failed",
             missing + " did not become ready within " + config::format_double(timeouts.ready_s) +
                 " s");
    } else if (run.phase == ActiveRun::Phase::running) {
      const std::string active = "controller:" + run.active_at(run.next_row);
      for (const auto& [name, seen] : run.components) {
        // The main controller is watched only while it is in charge; a silent standby is left out.
        if (name.rfind("controller:", 0) == 0 && name != active) continue;
        if (seen.heard && seconds_between(seen.last_heard, now) > timeouts.heartbeat_s) {
          finish(run, "failed",
                 name + " stopped answering (no heartbeat for " +
                     config::format_double(timeouts.heartbeat_s) + " s)");
          break;
        }
      }
      if (run.phase == ActiveRun::Phase::running &&
          seconds_between(run.last_progress, now) > timeouts.step_s) {
        const auto& slot = run.slot(run.next_row);
        const bool here = slot.step == run.next_row;
        const std::string culprit = !(here && slot.has_truth) ? "plant"
                                    : !(here && slot.has_measurement)
                                        ? "sensors"
                                        : "controller:" + run.active_at(run.next_row);
        finish(run, "failed",
               culprit + " stopped answering at step " + std::to_string(run.next_row) +
                   " (no progress for " + config::format_double(timeouts.step_s) + " s)");
      }
      if (run.phase == ActiveRun::Phase::running && run.spec.pace > 0) grant(run);
    }
    if (run.phase == ActiveRun::Phase::ending) {
      bool all_done = true;
      for (const auto& [name, seen] : run.components) {
        all_done =
            all_done && seen.heard &&
            (seen.status.state() == COMPONENT_DONE || seen.status.state() == COMPONENT_FAILED);
      }
      // Final counters come with DONE; a dead component never sends it, so do not wait long, and
      // hardly at all for a failed run (its reason is known; the 5 s bound to end it counts). An
      // abandoned run was not told to end, so nothing will come.
      const double wait_for_done_s = run.abandoned                   ? 0.0
                                     : run.result.status == "failed" ? 0.3
                                                                     : 1.0;
      if (all_done || seconds_between(run.ending_since, now) > wait_for_done_s) {
        for (const auto& [name, seen] : run.components) {
          if (!seen.heard) continue;
          run.result.lockstep[name] =
              ComponentCounters{seen.status.frames_in(), seen.status.frames_out_of_order(),
                                seen.status.frames_foreign()};
        }
        run.result.lockstep["orchestrator"] = ComponentCounters{run.next_row, run.out_of_order, 0};
        RunSummary summary;
        summary.session(run.spec.key.session);
        summary.run(run.spec.key.run);
        summary.step(run.next_row);
        summary.t_sample_ns(run.next_row * run.spec.scenario->period);
        summary.status(run.result.status);
        summary.reason(run.result.reason);
        summary.summary_json(run.result.to_json());
        try {
          summary_writer_.write(summary);
        } catch (const std::exception&) {
        }
        finished.emplace_back(it->first, std::move(run.result));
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
