#include "controller/node/controller_node.hpp"

#include <spdlog/spdlog.h>

#include <thread>

#include "controller/controller_factory.hpp"
#include "orchestrator/reference.hpp"
#include "orchestrator/scenario.hpp"

namespace indisim::controller {

struct ControllerNode::Run {
  YAML::Node plant_block;  // outlives the controller, which may keep model knowledge from it
  std::unique_ptr<Controller> controller;
  std::unique_ptr<orchestrator::ReferenceGenerator> reference;
  Nanoseconds period = 0;
  std::int64_t next_step = 0;  // -1: joined mid-run, starts at the first frame it receives
  bool ready = false;
  dds::LockstepCounters counters;
  std::vector<double> reference_values;
  std::vector<double> command;
  std::vector<std::string> diagnostic_names;  // "<name>_<unit>", diagnostic_outputs() order
  std::vector<double> diagnostics;            // their values after the latest step
};

ControllerNode::ControllerNode(dds::Participant& participant, dds::Dispatcher& dispatcher,
                               const dds::NodeOptions& options)
    : options_(options),
      command_writer_(participant, participant.topic<ActuatorCommandsPubSubType>(), "step",
                      [&] {
                        ActuatorCommands prototype;
                        prototype.controller(options.controller_name);
                        return prototype;
                      }()),
      status_(participant, "controller:" + options.controller_name, [this] { check_readiness(); }) {
  control_reader_ = std::make_unique<dds::Reader<RunControl>>(
      participant, participant.topic<RunControlPubSubType>(), "control", dispatcher,
      [this](const RunControl& control) { on_control(control); });
  measurement_reader_ = std::make_unique<dds::Reader<MeasurementFrames>>(
      participant, participant.topic<MeasurementFramesPubSubType>(), "step", dispatcher,
      [this](const MeasurementFrames& frames) { on_measurements(frames); },
      [this] { flush_commands(); });
}

ControllerNode::~ControllerNode() {
  measurement_reader_.reset();
  control_reader_.reset();
}

void ControllerNode::check_readiness() {
  if (!measurement_reader_) return;
  const bool matched =
      command_writer_.matched_readers() >= 2 && measurement_reader_->matched_writers() >= 1;
  // The matched counts are read without holding mutex_: Fast DDS holds a reader's lock while it
  // calls the listener, which takes mutex_, so taking them in the other order here could deadlock.
  std::lock_guard lock(mutex_);
  for (auto& [key, run] : runs_) {
    if (run->ready || !matched) continue;
    run->ready = true;
    status_.update(key, COMPONENT_READY, -1, 0, run->counters);
  }
}

void ControllerNode::on_control(const RunControl& control) {
  const dds::RunKey key = dds::key_of(control);
  if (options_.session != 0 && key.session != options_.session) return;
  if (options_.join_run >= 0 && key.run != static_cast<std::uint32_t>(options_.join_run)) return;
  std::unique_lock lock(mutex_);
  if (control.command() == RUN_SHUTDOWN) {
    // Only nodes started for one invocation exit with it; shared nodes serve the next.
    if (options_.session != 0) shutdown_ = true;
    return;
  }
  if (control.command() == RUN_END) {
    auto found = runs_.find(key);
    if (found == runs_.end()) return;
    status_.update(key, COMPONENT_DONE, found->second->next_step - 1, 0, found->second->counters);
    runs_.erase(found);
    return;
  }
  if (runs_.count(key)) return;
  auto run = std::make_unique<Run>();
  try {
    const auto scenario =
        orchestrator::parse_scenario_text(control.scenario_yaml(), control.seed());
    config::LoadContext context;
    const config::ParamReader root(scenario.root, "", context);
    const bool main = options_.controller_name == "controller";
    const bool own_block = !options_.controller_yaml.empty();
    const YAML::Node own =
        own_block ? YAML::Load(options_.controller_yaml)["controller"] : YAML::Node();
    if (own_block && (!own.IsDefined() || !own.IsMap())) {
      throw config::ConfigError("controller", "the controller file has no `controller:` block");
    }
    const config::ParamReader block =
        own_block ? config::ParamReader(own, "controller", context)
        : main    ? root.child("controller")
                  : root.child("controllers").child(options_.controller_name);
    if (!own_block && !main && !root.child("controllers").has(options_.controller_name)) {
      throw config::ConfigError("controllers." + options_.controller_name,
                                "the scenario has no such controller");
    }
    run->plant_block = YAML::Clone(scenario.root["plant"]);
    const ControllerContext controller_context{scenario.truth, scenario.references,
                                               scenario.actuators, scenario.period,
                                               &run->plant_block};
    run->controller = build_controller(block, scenario.plant_model, controller_context);
    run->reference = std::make_unique<orchestrator::ReferenceGenerator>(
        root.child("reference"), scenario.truth, scenario.initial_truth);
    run->period = scenario.period;
    if (options_.join_run >= 0) run->next_step = -1;
    run->reference_values.resize(scenario.references.size());
    run->command.resize(scenario.actuators.size());
    const auto outputs = run->controller->diagnostic_outputs();
    if (outputs.size() > kMaxDiagnosticOutputs) {
      throw std::logic_error("controller " + options_.controller_name + " declares " +
                             std::to_string(outputs.size()) + " diagnostic outputs, at most " +
                             std::to_string(kMaxDiagnosticOutputs) + " fit a command");
    }
    for (const auto& output : outputs) run->diagnostic_names.push_back(output.key());
    run->diagnostics.resize(outputs.size());
  } catch (const std::exception& error) {
    spdlog::error("run {}: cannot configure controller {}: {}", key.run, options_.controller_name,
                  error.what());
    status_.update(key, COMPONENT_FAILED, -1, 0, {},
                   "controller " + options_.controller_name + ": " + error.what());
    return;
  }
  status_.update(key, COMPONENT_CONFIGURING, -1, 0, run->counters);
  runs_[key] = std::move(run);
  lock.unlock();
  check_readiness();
}

void ControllerNode::on_measurements(const MeasurementFrames& frames) {
  std::lock_guard lock(mutex_);
  for (const MeasurementFrame& frame : frames.entries()) {
    on_measurement(dds::RunKey{frames.session(), frame.run()}, frame);
  }
}

void ControllerNode::on_measurement(const dds::RunKey& key, const MeasurementFrame& frame) {
  auto found = runs_.find(key);
  if (found == runs_.end()) return;
  Run& run = *found->second;
  ++run.counters.frames_in;
  // A hot-plugged controller starts from the latest measurement: its first step call initialises it
  // from that frame and the applied command, as step 0 does for the others.
  if (run.next_step < 0) run.next_step = frame.step();
  if (frame.step() != run.next_step) {
    ++run.counters.out_of_order;
    return;
  }
  const Nanoseconds t_k = frame.step() * run.period;
  run.reference->evaluate(t_k, run.reference_values);
  ControllerInput input;
  input.step = frame.step();
  input.t = t_k;
  input.measured = frame.values();
  input.stale = frame.stale();
  input.reference = run.reference_values;
  input.applied_command = frame.applied_command();
  run.controller->step(input, run.command);
  if (options_.test_step_sleep_us > 0) {
    std::this_thread::sleep_for(std::chrono::microseconds(options_.test_step_sleep_us));
  }
  run.controller->diagnostics(run.diagnostics);
  ActuatorCommand& sample = command_writer_.add(key.session);
  sample.run(key.run);
  sample.step(frame.step());
  sample.t_sample_ns(t_k);
  sample.values(run.command);
  sample.diagnostic_names(run.diagnostic_names);
  sample.diagnostic_values(run.diagnostics);
  status_.progress(key, frame.step(), t_k, run.counters);
  ++run.next_step;
}

void ControllerNode::flush_commands() {
  std::lock_guard lock(mutex_);
  command_writer_.flush([this](std::uint32_t session, const ActuatorCommand& command,
                               const char* what) {
    const dds::RunKey key{session, command.run()};
    auto found = runs_.find(key);
    if (found == runs_.end()) return;
    status_.update(key, COMPONENT_FAILED, command.step(), command.t_sample_ns(),
                   found->second->counters, "controller " + options_.controller_name + ": " + what);
  });
}

}  // namespace indisim::controller
