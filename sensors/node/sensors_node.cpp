#include "sensors/node/sensors_node.hpp"

#include <spdlog/spdlog.h>

#include <thread>

#include "orchestrator/scenario.hpp"
#include "sensors/sensor_emulator.hpp"
#include "sensors/truth_history.hpp"

namespace indisim::sensors {

struct SensorsNode::Run {
  std::unique_ptr<SensorEmulator> emulator;
  std::unique_ptr<TruthHistory> history;
  Nanoseconds period = 0;
  std::int64_t next_step = 0;
  bool ready = false;
  dds::LockstepCounters counters;
  std::vector<double> values;
  std::vector<std::uint8_t> stale;
  std::vector<Nanoseconds> sample_times;
};

SensorsNode::SensorsNode(dds::Participant& participant, dds::Dispatcher& dispatcher,
                         const dds::NodeOptions& options)
    : options_(options),
      measurement_writer_(participant, participant.topic<MeasurementFramesPubSubType>(), "step"),
      status_(participant, "sensors", [this] { check_readiness(); }) {
  control_reader_ = std::make_unique<dds::Reader<RunControl>>(
      participant, participant.topic<RunControlPubSubType>(), "control", dispatcher,
      [this](const RunControl& control) { on_control(control); });
  truth_reader_ = std::make_unique<dds::Reader<TruthFrames>>(
      participant, participant.topic<TruthFramesPubSubType>(), "step", dispatcher,
      [this](const TruthFrames& frames) { on_truths(frames); }, [this] { flush_measurements(); });
}

SensorsNode::~SensorsNode() {
  truth_reader_.reset();
  control_reader_.reset();
}

void SensorsNode::check_readiness() {
  if (!truth_reader_) return;
  const bool matched =
      measurement_writer_.matched_readers() >= 2 && truth_reader_->matched_writers() >= 1;
  // The matched counts are read without holding mutex_: Fast DDS holds a reader's lock while it
  // calls the listener, which takes mutex_, so taking them in the other order here could deadlock.
  std::lock_guard lock(mutex_);
  for (auto& [key, run] : runs_) {
    if (run->ready || !matched) continue;
    run->ready = true;
    status_.update(key, COMPONENT_READY, -1, 0, run->counters);
  }
}

void SensorsNode::on_control(const RunControl& control) {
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
    auto params = load_sensor_params(root.child("sensors"), scenario.truth, scenario.actuators);
    run->emulator =
        std::make_unique<SensorEmulator>(std::move(params), scenario.truth, scenario.seed);
    run->history = std::make_unique<TruthHistory>(scenario.truth.size(),
                                                  run->emulator->history_needed(scenario.period));
    run->period = scenario.period;
    run->values.resize(scenario.truth.size());
    run->stale.resize(scenario.truth.size());
    run->sample_times.resize(scenario.truth.size());
  } catch (const std::exception& error) {
    spdlog::error("run {}: cannot configure the sensors: {}", key.run, error.what());
    status_.update(key, COMPONENT_FAILED, -1, 0, {}, std::string("sensors: ") + error.what());
    return;
  }
  status_.update(key, COMPONENT_CONFIGURING, -1, 0, run->counters);
  runs_[key] = std::move(run);
  lock.unlock();
  check_readiness();
}

void SensorsNode::on_truths(const TruthFrames& frames) {
  std::lock_guard lock(mutex_);
  for (const TruthFrame& truth : frames.entries()) {
    on_truth(dds::RunKey{frames.session(), truth.run()}, truth);
  }
}

void SensorsNode::on_truth(const dds::RunKey& key, const TruthFrame& truth) {
  auto found = runs_.find(key);
  if (found == runs_.end()) return;
  Run& run = *found->second;
  ++run.counters.frames_in;
  if (truth.step() != run.next_step ||
      truth.values().size() != truth.times_ns().size() * run.values.size()) {
    ++run.counters.out_of_order;
    return;
  }
  const Nanoseconds t_k = truth.step() * run.period;
  run.history->append(truth.times_ns(), truth.values());
  run.emulator->measure(t_k, *run.history, run.values, run.stale, run.sample_times);
  if (options_.test_step_sleep_us > 0) {
    std::this_thread::sleep_for(std::chrono::microseconds(options_.test_step_sleep_us));
  }
  MeasurementFrame& frame = measurement_writer_.add(key.session);
  frame.run(key.run);
  frame.step(truth.step());
  frame.t_sample_ns(t_k);
  frame.values(run.values);
  frame.stale(run.stale);
  frame.sample_times_ns(run.sample_times);
  frame.applied_command(truth.applied_command());
  frame.crashed(truth.crashed());
  status_.progress(key, truth.step(), t_k, run.counters);
  ++run.next_step;
}

void SensorsNode::flush_measurements() {
  std::lock_guard lock(mutex_);
  measurement_writer_.flush(
      [this](std::uint32_t session, const MeasurementFrame& frame, const char* what) {
        const dds::RunKey key{session, frame.run()};
        auto found = runs_.find(key);
        if (found == runs_.end()) return;
        status_.update(key, COMPONENT_FAILED, frame.step(), frame.t_sample_ns(),
                       found->second->counters, std::string("sensors: ") + what);
      });
}

}  // namespace indisim::sensors
