// The stepping functions of the sensors library do not allocate once their storage has grown to the
// retention: the stepping loop neither throws nor allocates, and this test proves it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "command_path/command_path.hpp"
#include "sensors/sensor_emulator.hpp"
#include "sensors/truth_history.hpp"
#include "tests/allocation_counter.hpp"

namespace indisim::sensors {
namespace {

constexpr Nanoseconds kMillisecond = 1'000'000;
constexpr Nanoseconds kControlPeriod = 10 * kMillisecond;

// A run of the PH-LAB-like emulator and a delayed, sampled command path: after a warm-up longer
// than the retention, appending truth, measuring, pushing and querying commands make no heap
// allocation.
TEST(SensorsNoAllocation, SteppingDoesNotAllocateAfterWarmUp) {
  SignalLayout truth;
  truth.add({"q", "rad_s"});
  truth.add({"delta_e", "rad"});
  ChannelParams rate, surface;
  rate.delay = seconds_to_ns(0.128);
  rate.sample_time = seconds_to_ns(0.0192);
  rate.noise_variance = 4e-7;
  rate.dropout_p = 0.05;
  surface.delay = seconds_to_ns(0.0397);
  surface.quantum = 1e-4;
  SensorEmulator emulator(SensorParams{"test", {rate, surface}, {}}, truth, 1);
  TruthHistory history(truth.size(), emulator.history_needed(kControlPeriod));
  command_path::CommandChannelParams command_channel;
  command_channel.delay = seconds_to_ns(0.0397);
  command_channel.sample_time = seconds_to_ns(0.005);
  const std::vector<double> initial{0.0};
  command_path::CommandPath path({command_channel}, initial);

  std::vector<Nanoseconds> times(11);
  std::vector<double> values(11 * truth.size());
  std::vector<double> measured(truth.size());
  std::vector<std::uint8_t> stale(truth.size());
  std::vector<Nanoseconds> sample_times(truth.size());
  std::vector<double> command(1), delivered(1);
  double sink = 0;
  const std::vector<Nanoseconds> first{0};
  const std::vector<double> first_values{0.0, 0.0};
  history.append(first, first_values);
  for (std::int64_t k = 1; k < 2000; ++k) {
    if (k == 100) g_count_allocations = true;  // 1 s of warm-up: longer than every retention
    const Nanoseconds t_k = k * kControlPeriod;
    for (std::size_t i = 0; i < times.size(); ++i) {
      times[i] = t_k - kControlPeriod + static_cast<Nanoseconds>(i) * kMillisecond;
      values[2 * i] = 1e-3 * static_cast<double>(times[i] % 7919);
      values[2 * i + 1] = 2e-3 * static_cast<double>(times[i] % 104729);
    }
    history.append(times, values);
    emulator.measure(t_k, history, measured, stale, sample_times);
    command[0] = measured[0];
    path.push(t_k, command);
    for (Nanoseconds t = t_k; t < t_k + kControlPeriod;
         t = path.next_switch(t, t_k + kControlPeriod)) {
      path.delivered(t, delivered);
      sink += delivered[0];
    }
  }
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace indisim::sensors
