// Which controller is in charge at each control step: the scenario's `swaps`, then the swaps
// accepted while the run goes on. The orchestrator decides it and sends it with every step grant;
// the plant applies the commands of the controller in charge, the orchestrator records the same
// commands in the trace.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/component_names.hpp"

namespace indisim {

struct ScheduledSwap {
  std::int64_t step = 0;  // first control step k whose command comes from `to`
  std::string to;         // controller name ("controller": the scenario's main block)
  bool operator==(const ScheduledSwap&) const = default;
};

class SwapSchedule {
 public:
  SwapSchedule() = default;
  /// Swaps in any order (stable: of two swaps at one step, the later one wins).
  explicit SwapSchedule(std::vector<ScheduledSwap> swaps);

  /// The controller in charge at `step`: the last swap at or before it, else the main controller.
  const std::string& active_at(std::int64_t step) const;
  /// Hands control to `to` from `step` on: every swap at or after `step` is dropped first, so the
  /// schedule can get shorter.
  void hand_over(std::int64_t step, std::string to);
  /// Drops every swap to a controller for which `keep(name)` is false.
  template <class Keep>
  void keep_only(Keep keep) {
    std::erase_if(swaps_, [&](const ScheduledSwap& swap) { return !keep(swap.to); });
  }
  /// By increasing step.
  const std::vector<ScheduledSwap>& swaps() const { return swaps_; }
  bool operator==(const SwapSchedule&) const = default;

 private:
  std::vector<ScheduledSwap> swaps_;
};

}  // namespace indisim
