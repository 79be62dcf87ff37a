#include "common/dds/run_messages.hpp"

#include <algorithm>

namespace indisim::dds {
namespace {

std::vector<::Signal> to_samples(const SignalLayout& layout) {
  std::vector<::Signal> out(layout.size());
  for (std::size_t i = 0; i < layout.size(); ++i) {
    out[i].name(layout[i].name);
    out[i].unit(layout[i].unit_suffix);
  }
  return out;
}

SignalLayout layout_of(const std::vector<::Signal>& signals) {
  SignalLayout out;
  for (const auto& signal : signals) out.add(SignalInfo{signal.name(), signal.unit()});
  return out;
}

}  // namespace

std::vector<::ScheduledSwap> to_samples(const SwapSchedule& schedule) {
  std::vector<::ScheduledSwap> out(schedule.swaps().size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].step(schedule.swaps()[i].step);
    out[i].controller(schedule.swaps()[i].to);
  }
  return out;
}

SwapSchedule schedule_of(const std::vector<::ScheduledSwap>& swaps) {
  std::vector<indisim::ScheduledSwap> out;
  out.reserve(swaps.size());
  for (const auto& swap : swaps) out.push_back({swap.step(), swap.controller()});
  return SwapSchedule(std::move(out));
}

RunControl configure_sample(const RunKey& key, const indisim::RunFacts& facts) {
  ::RunFacts sample;
  sample.scenario(facts.scenario);
  sample.seed(facts.seed);
  sample.period_ns(facts.period);
  sample.steps(facts.steps);
  sample.plant_model(facts.plant_model);
  sample.truth(to_samples(facts.truth));
  sample.initial_truth(facts.initial_truth);
  sample.actuators(to_samples(facts.actuators));
  sample.references(to_samples(facts.references));
  sample.swaps(to_samples(facts.swaps));
  sample.standby_controllers(facts.standby_controllers);
  for (const auto& block : facts.blocks) {
    ::ConfigBlock& out = sample.blocks().emplace_back();
    out.path(block.path);
    out.yaml(block.yaml);
  }
  RunControl control;
  control.session(key.session);
  control.run(key.run);
  control.command(RUN_CONFIGURE);
  control.facts(std::move(sample));
  control.t_sample_ns(0);
  return control;
}

indisim::RunFacts facts_of(const RunControl& control) {
  const ::RunFacts& sample = control.facts();
  indisim::RunFacts facts;
  facts.scenario = sample.scenario();
  facts.seed = sample.seed();
  facts.period = sample.period_ns();
  facts.steps = sample.steps();
  facts.plant_model = sample.plant_model();
  facts.truth = layout_of(sample.truth());
  facts.initial_truth = sample.initial_truth();
  facts.actuators = layout_of(sample.actuators());
  facts.references = layout_of(sample.references());
  facts.swaps = schedule_of(sample.swaps());
  facts.standby_controllers = sample.standby_controllers();
  for (const auto& block : sample.blocks()) facts.blocks.push_back({block.path(), block.yaml()});
  return facts;
}

std::vector<::ControllerWriter> to_samples(const ControllerWriters& writers) {
  std::vector<::ControllerWriter> samples;
  for (const auto& [name, participant] : writers) {
    ::ControllerWriter& sample = samples.emplace_back();
    sample.controller(name);
    std::copy(std::begin(participant.value), std::end(participant.value),
              sample.participant().begin());
  }
  return samples;
}

ControllerWriters controller_writers_of(const std::vector<::ControllerWriter>& writers) {
  ControllerWriters out;
  for (const auto& sample : writers) {
    ParticipantId participant;
    std::copy(sample.participant().begin(), sample.participant().end(), participant.value);
    out[sample.controller()] = participant;
  }
  return out;
}

}  // namespace indisim::dds
