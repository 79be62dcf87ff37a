// Wall time spent inside library calls (summary.json "timing", docs/reference/outputs.md): each
// component sums, per run, the monotonic time of its step calls into its library. A measurement
// only: nothing a run computes or writes into its trace depends on it.
//
// Test only: with INDISIM_TEST_NO_TIMING=1 in the environment (children inherit it) the clock is
// never read and every sum stays 0, which shows that timing changes no trace byte.
#pragma once

#include <chrono>
#include <cstdint>

namespace indisim {

/// False when INDISIM_TEST_NO_TIMING=1 (read once per process).
bool timing_enabled();

/// Adds the wall time from its construction to its destruction to `total_ns`.
class BusyTimer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit BusyTimer(std::int64_t& total_ns) : total_ns_(total_ns), enabled_(timing_enabled()) {
    if (enabled_) start_ = Clock::now();
  }
  ~BusyTimer() {
    if (enabled_) {
      total_ns_ +=
          std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start_).count();
    }
  }
  BusyTimer(const BusyTimer&) = delete;
  BusyTimer& operator=(const BusyTimer&) = delete;

 private:
  std::int64_t& total_ns_;
  bool enabled_;
  Clock::time_point start_;
};

}  // namespace indisim
