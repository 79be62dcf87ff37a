#include "common/swap_schedule.hpp"

#include <algorithm>

namespace indisim {

SwapSchedule::SwapSchedule(std::vector<ScheduledSwap> swaps) : swaps_(std::move(swaps)) {
  std::stable_sort(swaps_.begin(), swaps_.end(),
                   [](const ScheduledSwap& a, const ScheduledSwap& b) { return a.step < b.step; });
}

const std::string& SwapSchedule::active_at(std::int64_t step) const {
  static const std::string main_controller(kMainController);
  const std::string* active = &main_controller;
  for (const auto& swap : swaps_) {
    if (swap.step > step) break;
    active = &swap.to;
  }
  return *active;
}

void SwapSchedule::hand_over(std::int64_t step, std::string to) {
  std::erase_if(swaps_, [&](const ScheduledSwap& swap) { return swap.step >= step; });
  swaps_.push_back(ScheduledSwap{step, std::move(to)});
}

}  // namespace indisim
