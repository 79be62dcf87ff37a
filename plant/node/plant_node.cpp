#include "plant/node/plant_node.hpp"

#include <spdlog/spdlog.h>

#include <thread>

#include "orchestrator/scenario.hpp"
#include "plant/plant_factory.hpp"
#include "plant/plant_runner.hpp"
#include "sensors/sensor_emulator.hpp"

namespace indisim::plant {

struct PlantNode::Run {
  std::unique_ptr<PlantRunner> runner;
  std::int64_t steps = 0;
  Nanoseconds period = 0;
  std::int64_t granted = 0;     // frames with index < granted may be produced
  std::int64_t next_frame = 0;  // next truth frame to publish
  // The latest command of every controller (active and standbys), for step next_frame - 1.
  struct Pending {
    std::int64_t step = -1;
    std::vector<double> values;
  };
  std::map<std::string, Pending> pending;
  std::vector<std::pair<std::int64_t, std::string>> schedule;  // (first step, controller)
  std::vector<double> command;                                 // the command being integrated
  std::vector<double> applied;  // command accepted at the previous step
  bool ready = false;
  bool stopped = false;  // crashed or failed: integrate no further
  dds::LockstepCounters counters;
  std::uint32_t signal_count = 0;
  TruthSegment segment;

  const std::string& active_at(std::int64_t step) const {
    static const std::string main_controller = "controller";
    const std::string* active = &main_controller;
    for (const auto& [from, name] : schedule) {
      if (from <= step) active = &name;
    }
    return *active;
  }
  /// Frame next_frame may be produced: granted, and the run goes on.
  bool may_advance() const { return !stopped && next_frame < steps && next_frame < granted; }
  /// The input of frame next_frame, when it is here: none (empty) for frame 0, else the command
  /// of step next_frame - 1 from the controller in charge at that step.
  const std::vector<double>* input() const {
    static const std::vector<double> none;
    if (next_frame == 0) return &none;
    const auto found = pending.find(active_at(next_frame - 1));
    return found != pending.end() && found->second.step == next_frame - 1 ? &found->second.values
                                                                          : nullptr;
  }
};

PlantNode::PlantNode(dds::Participant& participant, dds::Dispatcher& dispatcher,
                     const dds::NodeOptions& options)
    : options_(options),
      truth_writer_(participant, participant.topic<TruthFramesPubSubType>(), "step"),
      status_(participant, "plant", [this] { check_readiness(); }) {
  control_reader_ = std::make_unique<dds::Reader<RunControl>>(
      participant, participant.topic<RunControlPubSubType>(), "control", dispatcher,
      [this](const RunControl& control) { on_control(control); },
      [this] { advance_sessions(); });  // a run that ended no longer holds its session back
  grant_reader_ = std::make_unique<dds::Reader<StepGrant>>(
      participant, participant.topic<StepGrantPubSubType>(), "step", dispatcher,
      [this](const StepGrant& grant) { on_grant(grant); }, [this] { advance_sessions(); });
  command_reader_ = std::make_unique<dds::Reader<ActuatorCommands>>(
      participant, participant.topic<ActuatorCommandsPubSubType>(), "step", dispatcher,
      [this](const ActuatorCommands& commands) { on_commands(commands); },
      [this] { advance_sessions(); });
}

PlantNode::~PlantNode() {
  command_reader_.reset();
  grant_reader_.reset();
  control_reader_.reset();
}

void PlantNode::check_readiness() {
  if (!command_reader_ || !grant_reader_) return;
  // Both ends of every path must have matched before the first sample (Fast DDS #2641, #3009).
  const bool matched = truth_writer_.matched_readers() >= 2 &&
                       command_reader_->matched_writers() >= 1 &&
                       grant_reader_->matched_writers() >= 1;
  // The matched counts are read without holding mutex_: Fast DDS holds a reader's lock while it
  // calls the listener, which takes mutex_, so taking them in the other order here could deadlock.
  std::lock_guard lock(mutex_);
  for (auto& [key, run] : runs_) {
    if (run->ready || !matched) continue;
    run->ready = true;
    status_.update(key, COMPONENT_READY, -1, 0, run->counters);
  }
}

void PlantNode::on_control(const RunControl& control) {
  const dds::RunKey key = dds::key_of(control);
  if (options_.session != 0 && key.session != options_.session) return;
  std::unique_lock lock(mutex_);
  if (control.command() == RUN_SHUTDOWN) {
    // Only nodes started for one invocation exit with it; shared nodes serve the next.
    if (options_.session != 0) shutdown_ = true;
    return;
  }
  if (control.command() == RUN_END) {
    auto found = runs_.find(key);
    if (found == runs_.end()) return;
    status_.update(key, COMPONENT_DONE, found->second->next_frame - 1, 0, found->second->counters);
    runs_.erase(found);
    return;
  }
  if (runs_.count(key)) return;  // a repeated configure (durability) changes nothing
  auto run = std::make_unique<Run>();
  try {
    const auto scenario =
        orchestrator::parse_scenario_text(control.scenario_yaml(), control.seed());
    config::LoadContext context;
    const config::ParamReader root(scenario.root, "", context);
    PlantSetup setup = build_plant(root.child("plant"), scenario.seed);
    const auto sensor_params =
        sensors::load_sensor_params(root.child("sensors"), scenario.truth, scenario.actuators);
    run->runner = std::make_unique<PlantRunner>(
        std::move(setup.disturbances), std::move(setup.model), setup.integrator,
        sensor_params.command, scenario.period, setup.output_step);
    run->steps = scenario.steps;
    run->period = scenario.period;
    const Eigen::VectorXd initial = run->runner->model().initial_command();
    run->applied.assign(initial.data(), initial.data() + initial.size());
    run->command.resize(run->applied.size());
    run->signal_count = static_cast<std::uint32_t>(scenario.truth.size());
  } catch (const std::exception& error) {
    spdlog::error("run {}: cannot configure the plant: {}", key.run, error.what());
    status_.update(key, COMPONENT_FAILED, -1, 0, {}, std::string("plant: ") + error.what());
    return;
  }
  status_.update(key, COMPONENT_CONFIGURING, -1, 0, run->counters);
  runs_[key] = std::move(run);
  lock.unlock();
  check_readiness();
}

void PlantNode::on_grant(const StepGrant& grant) {
  const dds::RunKey key = dds::key_of(grant);
  std::lock_guard lock(mutex_);
  auto found = runs_.find(key);
  if (found == runs_.end()) return;
  Run& run = *found->second;
  run.granted = std::max(run.granted, grant.step());
  const auto& steps = grant.swap_steps();
  const auto& names = grant.swap_controllers();
  if (steps.size() == names.size() && steps.size() >= run.schedule.size()) {
    run.schedule.clear();
    for (std::size_t i = 0; i < steps.size(); ++i) run.schedule.emplace_back(steps[i], names[i]);
  }
}

void PlantNode::on_commands(const ActuatorCommands& commands) {
  std::lock_guard lock(mutex_);
  for (const ActuatorCommand& command : commands.entries()) {
    on_command(dds::RunKey{commands.session(), command.run()}, commands.controller(), command);
  }
}

void PlantNode::on_command(const dds::RunKey& key, const std::string& controller,
                           const ActuatorCommand& command) {
  auto found = runs_.find(key);
  if (found == runs_.end()) return;
  Run& run = *found->second;
  const std::int64_t expected = run.next_frame - 1;
  if (command.step() != expected || command.values().size() != run.command.size()) {
    // Standbys that joined late may lag; only the active controller's stray commands break
    // lockstep.
    if (controller == run.active_at(command.step())) ++run.counters.out_of_order;
    return;
  }
  Run::Pending& pending = run.pending[controller];
  if (pending.step == expected) {
    ++run.counters.out_of_order;  // a second command for the same step
    return;
  }
  pending.step = expected;
  pending.values.assign(command.values().begin(), command.values().end());
}

void PlantNode::advance_sessions() {
  std::lock_guard lock(mutex_);
  // runs_ is ordered by (session, run): each session is one range.
  for (auto first = runs_.begin(); first != runs_.end();) {
    auto last = first;
    bool all_inputs_here = true;
    for (; last != runs_.end() && last->first.session == first->first.session; ++last) {
      const Run& run = *last->second;
      if (run.may_advance() && run.input() == nullptr) all_inputs_here = false;
    }
    if (all_inputs_here) {
      for (auto it = first; it != last; ++it) {
        if (it->second->may_advance()) advance(it->first, *it->second, *it->second->input());
      }
    }
    first = last;
  }
  truth_writer_.flush([this](std::uint32_t session, const TruthFrame& frame, const char* what) {
    const dds::RunKey key{session, frame.run()};
    auto found = runs_.find(key);
    if (found == runs_.end()) return;
    found->second->stopped = true;
    status_.update(key, COMPONENT_FAILED, frame.step(), frame.t_sample_ns(),
                   found->second->counters, std::string("plant: ") + what);
  });
}

void PlantNode::advance(const dds::RunKey& key, Run& run, const std::vector<double>& input) {
  std::optional<std::string> failure;
  if (run.next_frame == 0) {
    run.runner->initial_segment(run.segment);
  } else {
    const std::int64_t k = run.next_frame - 1;
    // Counted when integrated: the last step's command, held after the last row, never is, and it
    // may arrive before or after RUN_END (another writer), so counting arrivals would race.
    ++run.counters.frames_in;
    run.command = input;
    failure = run.runner->step(k, run.command, run.segment);
  }
  if (failure) {
    run.stopped = true;
    status_.update(key, COMPONENT_FAILED, run.next_frame - 1, 0, run.counters,
                   "plant: integrator failed with a finite state inside the envelope: " + *failure);
    return;
  }
  if (options_.test_step_sleep_us > 0) {
    std::this_thread::sleep_for(std::chrono::microseconds(options_.test_step_sleep_us));
  }
  TruthFrame& frame = truth_writer_.add(key.session);
  frame.run(key.run);
  frame.step(run.next_frame);
  frame.t_sample_ns(run.next_frame * run.period);
  frame.signal_count(run.signal_count);
  frame.times_ns(run.segment.times);
  frame.values(run.segment.values);
  if (run.next_frame > 0) run.applied = run.command;
  frame.applied_command(run.applied);
  frame.crashed(run.segment.crashed);
  frame.crash_reason(run.segment.crash_reason);
  status_.progress(key, run.next_frame, frame.t_sample_ns(), run.counters);
  ++run.next_frame;
  if (run.segment.crashed) run.stopped = true;
}

}  // namespace indisim::plant
