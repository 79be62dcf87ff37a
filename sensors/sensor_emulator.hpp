// The sensor and data-bus emulator (docs/reference/scenarios.md "sensors"; seed 000 Table 2, seed
// 001 VIII.C, seed 004 3.2.2). Specified like Drake's DiscreteTimeDelay: each sentence below is
// tested.
//
// Inputs:  the truth history (TruthHistory) of every truth signal of the plant model.
// Outputs: at each control instant t_k, per measured signal: the value, a stale flag, and the
//          instant t_n of the sample it comes from.
// States:  per signal, the last delivered sample (for holds and dropouts).
// Parameters, per signal `sensors.<signal>.<field>` (any combination):
//   bias            constant offset, signal unit;
//   noise_variance  variance of additive Gaussian noise, signal unit squared (seed 000 Table 2
//                   gives σ²);
//   sample_time_s or sample_rate_hz, and phase_s: the signal is sampled at t_n = phase + n·Ts
//                   (n ≥ 0) and held; without a sample time, at every control instant;
//   delay_s         transport delay d ≥ 0, any value (not rounded to the control period);
//   quantum         quantisation step q > 0: value rounded to the nearest multiple of q (0: none);
//   dropout_p       probability in [0, 1) that a sample is lost: the previous value is held,
//                   flagged stale.
// Semantics:
//   - the value delivered at t_n is truth(t_n − d) (truth(0) while t_n < d), then bias, then
//     noise, then quantisation: q·round((truth + bias + noise)/q) (halves away from zero);
//   - the controller at t_k gets the latest sample with t_n ≤ t_k;
//   - before the first sample instant the output is truth(0) (no bias, noise or quantisation),
//     flagged stale, with sample time the history's first instant;
//   - a lost sample delivers the latest received sample (one taken between two control instants
//     counts), flagged stale, with that sample's instant; the flag stays until a sample arrives;
//   - noise and dropout draws for sample n of signal s are pure functions of (run seed, s, n):
//     streams "sensors.<s>.noise" (noise = sqrt(variance)·normal(n)) and "sensors.<s>.dropout"
//     (lost when uniform(n) < dropout_p) (common/random.hpp). For a signal sampled at every
//     control instant, n counts the calls to measure() from 0.
// The command path's keys `sensors.cmd.<actuator>.*` are part of the same block; their loader is
// command_path/command_path_params.hpp (the plant runs the command path and may load it alone).
// Bad parameters (negative variance or delay, a sample time that is not positive, dropout_p outside
// [0, 1), a phase without a sample time, an unknown signal or actuator name) throw
// config::ConfigError naming the key path. Names of the shared vocabulary (the registered vehicles'
// signals, vehicles/vehicle_catalogue.hpp) that this model does not have are left unread and
// declared to the LoadContext as belonging to another vehicle (warning; an error when given with
// --set).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "command_path/command_path_params.hpp"
#include "common/config.hpp"
#include "common/random.hpp"
#include "common/signals.hpp"
#include "common/time.hpp"
#include "sensors/truth_history.hpp"

namespace indisim::sensors {

struct ChannelParams {
  double bias = 0;              // signal unit
  double noise_variance = 0;    // signal unit squared
  Nanoseconds sample_time = 0;  // ns; 0: sampled at every control instant
  Nanoseconds phase = 0;        // ns
  Nanoseconds delay = 0;        // ns
  double quantum = 0;           // signal unit; 0: no quantisation
  double dropout_p = 0;         // probability per sample
};

struct SensorParams {
  std::string profile = "ideal";
  std::vector<ChannelParams> channels;  // one per truth signal, in truth-layout order
  /// The command path (sensors.cmd.*), one channel per actuator, in actuator-layout order.
  std::vector<command_path::CommandChannelParams> command;
  /// The longest transport delay of any measured signal or command channel.
  Nanoseconds longest_delay() const;
};

/// Loads the resolved `sensors` block (the named profile is merged in before, by the scenario
/// loader), `cmd` included. Signal names must be truth signals of the model or `cmd`; errors name
/// the key path.
SensorParams load_sensor_params(const config::ParamReader& block, const SignalLayout& truth,
                                const SignalLayout& actuators);

class SensorEmulator {
 public:
  /// `params.channels` must hold one entry per signal of `truth` (std::invalid_argument otherwise).
  SensorEmulator(SensorParams params, SignalLayout truth, std::uint64_t run_seed);

  /// The measured signals, in order: every truth signal of the model.
  const SignalLayout& measured() const { return truth_; }
  const SensorParams& params() const { return params_; }
  /// How much truth history the emulator needs to keep (for TruthHistory's retention): the samples
  /// taken at t_k lie in (t_k-1, t_k] and look back by their delay, so the longest measurement
  /// delay plus one control period.
  Nanoseconds history_needed(Nanoseconds control_period) const;

  /// Fills the measurement at control instant t_k. The history must hold the truth up to t_k.
  /// Call once per control instant, with t_k increasing. Does not allocate.
  void measure(Nanoseconds t_k, const TruthHistory& history, std::span<double> values,
               std::span<std::uint8_t> stale, std::span<Nanoseconds> sample_times);

 private:
  struct ChannelState {
    bool has_sample = false;       // a sample has been received (otherwise truth(0) is output)
    std::int64_t last_index = -1;  // index n of the latest sample instant already handled
    double held_value = 0;
    Nanoseconds held_time = 0;
    bool held_stale = true;
    double noise_std = 0;  // sqrt(noise_variance)
    RandomStream noise;
    RandomStream dropout;
  };
  /// The value of sample `n` (instant t_n) of channel `channel`: delayed truth, bias, noise,
  /// quantum.
  double sample_value(std::size_t channel, std::int64_t n, Nanoseconds t_n,
                      const TruthHistory& history) const;
  SensorParams params_;
  SignalLayout truth_;
  std::vector<ChannelState> state_;
};

}  // namespace indisim::sensors
