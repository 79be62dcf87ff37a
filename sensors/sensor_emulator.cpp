#include "sensors/sensor_emulator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>
#include <stdexcept>

#include "common/names.hpp"
#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::sensors {
namespace {

// The warning or --set error for keys of signals this model does not have names them "not used by"
// this.
constexpr const char* kOtherVehicle = "this vehicle's model (it has no such signal)";

ChannelParams load_channel(const config::ParamReader& reader, const SignalInfo& signal) {
  const std::string unit = signal.unit_suffix;
  const std::string unit_squared = unit.empty() ? std::string() : "(" + unit + ")^2";
  // "of the measured p, rad_s": what each key acts on, and the signal's unit where it has one.
  const std::string of_signal = " of the measured " + signal.name;
  const std::string in_unit = unit.empty() ? std::string() : ", " + unit;
  ChannelParams channel;
  channel.bias =
      reader.real("bias", "constant offset" + of_signal + in_unit, 0.0, {.unit = unit.c_str()});
  channel.noise_variance =
      reader.real("noise_variance",
                  "variance σ² of the additive Gaussian noise" + of_signal +
                      (unit_squared.empty() ? std::string() : ", " + unit_squared),
                  0.0, {.unit = unit_squared.c_str(), .min = 0});
  const config::SampleClock clock = reader.sample_clock("the measured " + signal.name);
  channel.sample_time = clock.sample_time;
  channel.phase = clock.phase;
  channel.delay = reader.duration("delay_s", "transport delay" + of_signal + ", s", 0, {.min = 0});
  channel.quantum = reader.real("quantum", "quantisation step" + of_signal + " (0: none)" + in_unit,
                                0.0, {.unit = unit.c_str(), .min = 0});
  channel.dropout_p =
      reader.real("dropout_p", "probability in [0, 1) that a sample" + of_signal + " is lost", 0.0,
                  {.min = 0, .max = 1, .max_open = true});
  return channel;
}

}  // namespace

Nanoseconds SensorParams::longest_delay() const {
  Nanoseconds longest = 0;
  for (const auto& channel : channels) longest = std::max(longest, channel.delay);
  for (const auto& channel : command) longest = std::max(longest, channel.delay);
  return longest;
}

SensorParams load_sensor_params(const config::ParamReader& block, const SignalLayout& truth,
                                const SignalLayout& actuators) {
  SensorParams params;
  params.profile = block.text(
      "profile", "the named sensor profile (config/sensors/NAME.yaml) under this block's keys",
      params.profile);
  params.channels.assign(truth.size(), ChannelParams{});
  std::set<std::string> other_vehicle_keys;

  for (const auto& name : block.keys()) {
    if (name == "profile" || name == "cmd") continue;
    if (const auto index = truth.find(name)) {
      params.channels[*index] = load_channel(block.child(name), truth[*index]);
    } else if (vehicles::is_vocabulary_signal(name)) {
      const auto keys = block.leaf_keys(name);
      other_vehicle_keys.insert(keys.begin(), keys.end());
    } else {
      block.fail(name,
                 "unknown signal (not in the signal vocabulary)" + suggestion(name, truth.names()));
    }
  }
  // `indisim keys` lists the keys of every signal, also of those the block leaves at their
  // defaults (all of them under the ideal profile); a run reads nothing more.
  if (block.context().catalog != nullptr) {
    for (const auto& signal : truth) {
      if (!block.has(signal.name)) (void)load_channel(block.child(signal.name), signal);
    }
  }
  params.command =
      command_path::load_command_path_params(block, actuators, vehicles::is_vocabulary_signal);

  if (!other_vehicle_keys.empty()) {
    block.context().tolerate(block.path(), other_vehicle_keys, kOtherVehicle);
  }
  return params;
}

SensorEmulator::SensorEmulator(SensorParams params, SignalLayout truth, std::uint64_t run_seed)
    : params_(std::move(params)), truth_(std::move(truth)) {
  if (params_.channels.size() != truth_.size()) {
    throw std::invalid_argument("SensorEmulator: one channel per truth signal is required");
  }
  state_.reserve(truth_.size());
  for (std::size_t i = 0; i < truth_.size(); ++i) {
    ChannelState state;
    state.noise_std = std::sqrt(params_.channels[i].noise_variance);
    state.noise = RandomStream(run_seed, "sensors." + truth_[i].name + ".noise");
    state.dropout = RandomStream(run_seed, "sensors." + truth_[i].name + ".dropout");
    state_.push_back(state);
  }
}

Nanoseconds SensorEmulator::history_needed(Nanoseconds control_period) const {
  Nanoseconds longest = 0;
  for (const auto& channel : params_.channels) longest = std::max(longest, channel.delay);
  return longest + control_period;
}

double SensorEmulator::sample_value(std::size_t channel, std::int64_t n, Nanoseconds t_n,
                                    const TruthHistory& history) const {
  const ChannelParams& params = params_.channels[channel];
  const ChannelState& state = state_[channel];
  // history.at returns truth(0) for instants before the first point, i.e. while t_n < d.
  double value = history.at(channel, t_n - params.delay) + params.bias;
  if (state.noise_std > 0)
    value += state.noise_std * state.noise.normal(static_cast<std::uint64_t>(n));
  if (params.quantum > 0) value = params.quantum * std::round(value / params.quantum);
  return value;
}

void SensorEmulator::measure(Nanoseconds t_k, const TruthHistory& history, std::span<double> values,
                             std::span<std::uint8_t> stale, std::span<Nanoseconds> sample_times) {
  assert(values.size() == truth_.size() && stale.size() == truth_.size() &&
         sample_times.size() == truth_.size());
  for (std::size_t i = 0; i < truth_.size(); ++i) {
    const ChannelParams& params = params_.channels[i];
    ChannelState& state = state_[i];
    const bool own_clock = params.sample_time > 0;
    // The latest sample instant at or before t_k (-1: none yet); without a clock, this call's
    // instant.
    std::int64_t latest = state.last_index + 1;
    if (own_clock) {
      latest = t_k < params.phase ? -1 : floor_div(t_k - params.phase, params.sample_time);
    }
    if (latest > state.last_index) {
      // The newest sample that was not lost among those since the previous call: a sample lost on
      // the bus leaves the previously received one in place.
      std::int64_t received = -1;
      for (std::int64_t n = latest; n > state.last_index; --n) {
        const bool lost = params.dropout_p > 0 &&
                          state.dropout.uniform(static_cast<std::uint64_t>(n)) < params.dropout_p;
        if (!lost) {
          received = n;
          break;
        }
      }
      if (received >= 0) {
        const Nanoseconds t_n = own_clock ? params.phase + received * params.sample_time : t_k;
        state.held_value = sample_value(i, received, t_n, history);
        state.held_time = t_n;
        state.has_sample = true;
      }
      state.held_stale = received != latest;
      state.last_index = latest;
    }
    values[i] = state.has_sample ? state.held_value : history.initial(i);
    stale[i] = state.has_sample ? static_cast<std::uint8_t>(state.held_stale) : std::uint8_t{1};
    sample_times[i] = state.has_sample ? state.held_time : history.initial_time();
  }
}

}  // namespace indisim::sensors
