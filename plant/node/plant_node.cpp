#include "plant/node/plant_node.hpp"

#include "command_path/command_path_params.hpp"
#include "common/busy_time.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/StepGrantPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"
#include "plant/plant_factory.hpp"
#include "plant/plant_runner.hpp"
#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::plant {
namespace {

struct PlantRun : dds::RunRecord {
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
  SwapSchedule schedule;  // the newest grant's
  dds::ControllerWriters
      controllers;              // the newest grant's: whom each controller's commands are from
  std::vector<double> command;  // the command being integrated
  std::vector<double> applied;  // command accepted at the previous step
  std::uint32_t signal_count = 0;
  TruthSegment segment;

  /// Frame next_frame may be produced: granted, and the run goes on.
  bool may_advance() const { return !stopped && next_frame < steps && next_frame < granted; }
  /// The input of frame next_frame, when it is here: none (empty) for frame 0, else the command
  /// of step next_frame - 1 from the controller in charge at that step.
  const std::vector<double>* input() const {
    static const std::vector<double> none;
    if (next_frame == 0) return &none;
    const auto found = pending.find(schedule.active_at(next_frame - 1));
    return found != pending.end() && found->second.step == next_frame - 1 ? &found->second.values
                                                                          : nullptr;
  }
};

class PlantComponent;
using PlantNode =
    dds::ComponentNode<PlantComponent, PlantRun, ActuatorCommandsPubSubType, TruthFramesPubSubType>;

class PlantComponent : public dds::ComponentBase<PlantNode> {
 public:
  static dds::NodeNames names(const dds::NodeOptions&) {
    return {std::string(kPlantComponent), std::string(kPlantComponent)};
  }
  explicit PlantComponent(PlantNode& node);
  dds::TransitionResult configure(const dds::RunKey& key, const RunFacts& facts, PlantRun& run);
  /// Takes the command of one controller; the runs advance once the samples available were taken.
  void step(const dds::RunKey& key, PlantRun& run, const ActuatorCommands& commands,
            const ActuatorCommand& command);
  void drained() { advance_sessions(); }
  void after_run_control() { advance_sessions(); }  // an ended run holds its session back no more

 private:
  void on_grant(PlantRun& run, const StepGrant& grant);
  /// Produces the next frame of every run of a session at once, as soon as the inputs of all its
  /// runs that may advance are here, and writes them in one sample.
  void advance_sessions();
  void advance(const dds::RunKey& key, PlantRun& run, const std::vector<double>& input);

  std::unique_ptr<dds::Reader<StepGrant>> grant_reader_;
};

PlantComponent::PlantComponent(PlantNode& node) : ComponentBase(node) {
  grant_reader_ = node.run_input<StepGrantPubSubType>(
      [this](const dds::RunKey&, PlantRun& run, const StepGrant& grant) { on_grant(run, grant); },
      [this] { advance_sessions(); });
  node.require_matched([this] { return grant_reader_->matched_writers(); }, 1);
}

dds::TransitionResult PlantComponent::configure(const dds::RunKey&, const RunFacts& facts,
                                                PlantRun& run) {
  config::LoadContext context;
  const config::ParamReader plant_block(YAML::Load(facts.block("plant").yaml), "plant", context);
  const config::ParamReader sensors_block(YAML::Load(facts.block("sensors").yaml), "sensors",
                                          context);
  PlantSetup setup = build_plant(plant_block, facts.seed);
  auto command_path = command_path::load_command_path_params(sensors_block, facts.actuators,
                                                             vehicles::is_vocabulary_signal);
  run.runner = std::make_unique<PlantRunner>(std::move(setup.disturbances), std::move(setup.model),
                                             setup.integrator, std::move(command_path),
                                             facts.period, setup.output_step);
  run.steps = facts.steps;
  run.period = facts.period;
  run.schedule = facts.swaps;
  run.input_writers = 1 + static_cast<int>(facts.standby_controllers.size());
  const Eigen::VectorXd initial = run.runner->model().initial_command();
  run.applied.assign(initial.data(), initial.data() + initial.size());
  run.command.resize(run.applied.size());
  run.signal_count = static_cast<std::uint32_t>(facts.truth.size());
  return dds::TransitionResult::success();
}

void PlantComponent::on_grant(PlantRun& run, const StepGrant& grant) {
  // Grants only grow, so the one with the largest step is the newest: its schedule replaces the
  // one held, also when it is shorter (a swap drops the swaps scheduled at or after its step).
  if (grant.step() < run.granted) return;
  run.granted = grant.step();
  run.schedule = dds::schedule_of(grant.schedule());
  run.controllers = dds::controller_writers_of(grant.controllers());
}

void PlantComponent::step(const dds::RunKey& key, PlantRun& run, const ActuatorCommands& commands,
                          const ActuatorCommand& command) {
  const std::string& controller = commands.controller();
  const std::int64_t expected = run.next_frame - 1;
  // In lockstep the controller in charge sends exactly one command per step, the one expected
  // next: any other command under its name, or a second one for a step, comes from a writer that
  // is not the run's controller (a forged or stray sample). Taking it would change the numbers
  // silently, so the run fails.
  const auto unexpected = [&](const std::string& what) {
    ++run.counters.out_of_order;
    node_.fail(key, run, expected, expected * run.period,
               "unexpected writer on actuator_commands: " + what + " (controller " + controller +
                   ", step " + std::to_string(command.step()) + ", expected " +
                   std::to_string(expected) + ")");
  };
  // The grants name the participant of every controller of the run the orchestrator has heard
  // (from its status); a command from another participant is forged, whatever its step. A name
  // the grants do not list yet (a standby left out, a controller still joining) is passed over,
  // unless it names the controller in charge, which the grants always list.
  const auto writer = run.controllers.find(controller);
  if (writer == run.controllers.end() || writer->second != node_.sender()) {
    if (writer != run.controllers.end() || controller == run.schedule.active_at(command.step())) {
      unexpected("participant " + dds::format_participant_id(node_.sender()) +
                 " is not a controller of the run");
    }
    return;
  }
  if (command.step() != expected || command.values().size() != run.command.size()) {
    // Standbys that joined late may lag; only the active controller's stray commands break
    // lockstep.
    if (controller == run.schedule.active_at(command.step())) unexpected("a command out of step");
    return;
  }
  PlantRun::Pending& pending = run.pending[controller];
  if (pending.step == expected) {
    unexpected("a second command for a step");
    return;
  }
  pending.step = expected;
  pending.values.assign(command.values().begin(), command.values().end());
}

void PlantComponent::advance_sessions() {
  auto& runs = node_.runs();
  // runs is ordered by (session, run): each session is one range.
  for (auto first = runs.begin(); first != runs.end();) {
    auto last = first;
    bool all_inputs_here = true;
    for (; last != runs.end() && last->first.session == first->first.session; ++last) {
      const PlantRun& run = *last->second;
      if (run.may_advance() && run.input() == nullptr) all_inputs_here = false;
    }
    if (all_inputs_here) {
      for (auto it = first; it != last; ++it) {
        if (it->second->may_advance()) advance(it->first, *it->second, *it->second->input());
      }
    }
    first = last;
  }
  node_.flush();
}

void PlantComponent::advance(const dds::RunKey& key, PlantRun& run,
                             const std::vector<double>& input) {
  std::optional<std::string> failure;
  if (run.next_frame == 0) {
    BusyTimer busy(run.counters.busy_ns);
    run.runner->initial_segment(run.segment);
  } else {
    const std::int64_t k = run.next_frame - 1;
    // Counted when integrated: the last step's command, held after the last row, never is, and it
    // may arrive before or after RUN_END (another writer), so counting arrivals would race.
    ++run.counters.frames_in;
    run.command = input;
    BusyTimer busy(run.counters.busy_ns);
    failure = run.runner->step(k, run.command, run.segment);
  }
  if (failure) {
    node_.fail(key, run, run.next_frame - 1, 0,
               "integrator failed with a finite state inside the envelope: " + *failure);
    return;
  }
  TruthFrame& frame = node_.emit(key, run, run.next_frame, run.next_frame * run.period);
  frame.signal_count(run.signal_count);
  frame.times_ns(run.segment.times);
  frame.values(run.segment.values);
  if (run.next_frame > 0) run.applied = run.command;
  frame.applied_command(run.applied);
  frame.crashed(run.segment.crashed);
  frame.crash_reason(run.segment.crash_reason);
  ++run.next_frame;
  if (run.segment.crashed) run.stopped = true;
}

}  // namespace

dds::NodeFactory* const make_plant_node = dds::make_node<PlantNode>;

}  // namespace indisim::plant
