#include "sensors/node/sensors_node.hpp"

#include "common/busy_time.hpp"
#include "idl/MeasurementFramesPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"
#include "sensors/sensor_emulator.hpp"
#include "sensors/truth_history.hpp"

namespace indisim::sensors {
namespace {

struct SensorsRun : dds::RunRecord {
  std::unique_ptr<SensorEmulator> emulator;
  std::unique_ptr<TruthHistory> history;
  Nanoseconds period = 0;
  std::int64_t next_step = 0;
  std::vector<double> values;
  std::vector<std::uint8_t> stale;
  std::vector<Nanoseconds> sample_times;
};

class SensorsComponent;
using SensorsNode = dds::ComponentNode<SensorsComponent, SensorsRun, TruthFramesPubSubType,
                                       MeasurementFramesPubSubType>;

class SensorsComponent : public dds::ComponentBase<SensorsNode> {
 public:
  using ComponentBase::ComponentBase;
  static dds::NodeNames names(const dds::NodeOptions&) {
    return {std::string(kSensorsComponent), std::string(kSensorsComponent)};
  }

  dds::TransitionResult configure(const dds::RunKey&, const RunFacts& facts, SensorsRun& run) {
    config::LoadContext context;
    const config::ParamReader block(YAML::Load(facts.block("sensors").yaml), "sensors", context);
    auto params = load_sensor_params(block, facts.truth, facts.actuators);
    run.emulator = std::make_unique<SensorEmulator>(std::move(params), facts.truth, facts.seed);
    run.history = std::make_unique<TruthHistory>(facts.truth.size(),
                                                 run.emulator->history_needed(facts.period));
    run.period = facts.period;
    run.output_readers = 2 + static_cast<int>(facts.standby_controllers.size());
    run.values.resize(facts.truth.size());
    run.stale.resize(facts.truth.size());
    run.sample_times.resize(facts.truth.size());
    return dds::TransitionResult::success();
  }

  void step(const dds::RunKey& key, SensorsRun& run, const TruthFrames&, const TruthFrame& truth) {
    ++run.counters.frames_in;
    if (truth.step() != run.next_step ||
        truth.values().size() != truth.times_ns().size() * run.values.size()) {
      ++run.counters.out_of_order;
      return;
    }
    const Nanoseconds t_k = truth.step() * run.period;
    {
      BusyTimer busy(run.counters.busy_ns);
      run.history->append(truth.times_ns(), truth.values());
      run.emulator->measure(t_k, *run.history, run.values, run.stale, run.sample_times);
    }
    MeasurementFrame& frame = node_.emit(key, run, truth.step(), t_k);
    frame.values(run.values);
    frame.stale(run.stale);
    frame.sample_times_ns(run.sample_times);
    frame.applied_command(truth.applied_command());
    frame.crashed(truth.crashed());
    ++run.next_step;
  }
};

}  // namespace

dds::NodeFactory* const make_sensors_node = dds::make_node<SensorsNode>;

}  // namespace indisim::sensors
