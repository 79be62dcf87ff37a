#include "controller/node/controller_node.hpp"

#include "common/busy_time.hpp"
#include "controller/controller_factory.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/MeasurementFramesPubSubTypes.h"
#include "scenario/composition.hpp"
#include "scenario/reference.hpp"

namespace indisim::controller {
namespace {

struct ControllerRun : dds::RunRecord {
  YAML::Node plant_block;  // outlives the controller, which may keep model knowledge from it
  std::unique_ptr<Controller> controller;
  std::unique_ptr<scenario::ReferenceGenerator> reference;
  Nanoseconds period = 0;
  std::int64_t next_step = 0;  // -1: joined mid-run, starts at the first frame it receives
  std::vector<double> reference_values;
  std::vector<double> command;
  std::vector<std::string> diagnostic_names;  // "<name>_<unit>", diagnostic_outputs() order
  std::vector<double> diagnostics;            // their values after the latest step
};

class ControllerComponent;
using ControllerNode = dds::ComponentNode<ControllerComponent, ControllerRun,
                                          MeasurementFramesPubSubType, ActuatorCommandsPubSubType>;

class ControllerComponent : public dds::ComponentBase<ControllerNode> {
 public:
  using ComponentBase::ComponentBase;
  static dds::NodeNames names(const dds::NodeOptions& options) {
    return {controller_component(options.controller_name), "controller " + options.controller_name};
  }
  static ActuatorCommands prototype(const dds::NodeOptions& options) {
    ActuatorCommands prototype;
    prototype.controller(options.controller_name);
    return prototype;
  }

  dds::TransitionResult configure(const dds::RunKey&, const RunFacts& facts, ControllerRun& run) {
    const dds::NodeOptions& options = node_.options();
    // A hot-plugged controller's file is the only configuration nobody validated yet: its keys are
    // checked here, against the same loaders.
    const bool own_file = !options.controller_yaml.empty();
    const YAML::Node file = own_file ? YAML::Load(options.controller_yaml) : YAML::Node();
    const auto [block_node, path] = block_of(facts, file);
    config::LoadContext context;
    const config::ParamReader block(block_node, path, context);
    if (own_file &&
        block.duration("period_s",
                       "control period T of the joined controller (must equal the run's), s",
                       facts.period) != facts.period) {
      block.fail("period_s", "a joined controller runs at the run's control period");
    }
    run.plant_block = YAML::Load(facts.block("plant").yaml);
    const ControllerContext controller_context{facts.truth, facts.references, facts.actuators,
                                               facts.period, &run.plant_block};
    run.controller = build_controller(block, facts.plant_model, controller_context);
    if (own_file) {
      context.check_unused(file);
      for (const auto& warning : context.warnings()) spdlog::warn("{}", warning);
    }
    config::LoadContext reference_context;
    run.reference = std::make_unique<scenario::ReferenceGenerator>(
        config::ParamReader(YAML::Load(facts.block("reference").yaml), "reference",
                            reference_context),
        facts.truth, facts.initial_truth);
    run.period = facts.period;
    if (options.join_run >= 0) {
      run.next_step = -1;
      YAML::Node record(YAML::NodeType::Map);
      record["controller"] = block_node;
      run.block_yaml = scenario::emit_yaml(record);
    }
    run.reference_values.resize(facts.references.size());
    run.command.resize(facts.actuators.size());
    const auto outputs = run.controller->diagnostic_outputs();
    if (outputs.size() > kMaxDiagnosticOutputs) {
      throw std::logic_error("controller " + options.controller_name + " declares " +
                             std::to_string(outputs.size()) + " diagnostic outputs, at most " +
                             std::to_string(kMaxDiagnosticOutputs) + " fit a command");
    }
    for (const auto& output : outputs) run.diagnostic_names.push_back(output.key());
    run.diagnostics.resize(outputs.size());
    return dds::TransitionResult::success();
  }

  void step(const dds::RunKey& key, ControllerRun& run, const MeasurementFrames&,
            const MeasurementFrame& frame) {
    ++run.counters.frames_in;
    // A hot-plugged controller starts from the latest measurement: its first step call
    // initialises it from that frame and the applied command, as step 0 does for the others.
    if (run.next_step < 0) run.next_step = frame.step();
    if (frame.step() != run.next_step) {
      ++run.counters.out_of_order;
      return;
    }
    const Nanoseconds t_k = frame.step() * run.period;
    {
      BusyTimer busy(run.counters.busy_ns);
      run.reference->evaluate(t_k, run.reference_values);
      ControllerInput input;
      input.step = frame.step();
      input.t = t_k;
      input.measured = frame.values();
      input.stale = frame.stale();
      input.reference = run.reference_values;
      input.applied_command = frame.applied_command();
      run.controller->step(input, run.command);
      run.controller->diagnostics(run.diagnostics);
    }
    ActuatorCommand& sample = node_.emit(key, run, frame.step(), t_k);
    sample.values(run.command);
    sample.diagnostic_names(run.diagnostic_names);
    sample.diagnostic_values(run.diagnostics);
    ++run.next_step;
  }

 private:
  /// The block the controller is built from and its key path: a hot-plugged controller's own
  /// file's `controller:` block, else the scenario's `controller` or `controllers.<NAME>`.
  std::pair<YAML::Node, std::string> block_of(const RunFacts& facts, const YAML::Node& file) const {
    const std::string& name = node_.options().controller_name;
    if (!node_.options().controller_yaml.empty()) {
      const YAML::Node own = file["controller"];
      if (!own.IsDefined() || !own.IsMap()) {
        throw config::ConfigError("controller", "the controller file has no `controller:` block");
      }
      return {own, "controller"};
    }
    const std::string path = name == kMainController ? "controller" : "controllers." + name;
    if (!facts.has_block(path)) {
      throw config::ConfigError(path, "the scenario has no such controller");
    }
    return {YAML::Load(facts.block(path).yaml), path};
  }
};

}  // namespace

dds::NodeFactory* const make_controller_node = dds::make_node<ControllerNode>;

}  // namespace indisim::controller
