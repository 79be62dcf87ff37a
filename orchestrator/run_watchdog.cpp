#include "orchestrator/run_watchdog.hpp"

#include <vector>

#include "common/component_names.hpp"
#include "common/config.hpp"
#include "common/dds/node_support.hpp"

namespace indisim::orchestrator {

double seconds_between(RunWatchdog::Clock::time_point from, RunWatchdog::Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

RunWatchdog::RunWatchdog(const scenario::Timeouts& timeouts, Clock::time_point configured_at)
    : timeouts_(timeouts), configured_at_(configured_at), last_progress_(configured_at) {
  for (const std::string& name : {std::string(kPlantComponent), std::string(kSensorsComponent),
                                  controller_component(kMainController)}) {
    components_[name] = Seen{};
  }
}

bool RunWatchdog::heard(const ComponentStatus& status, Clock::time_point now) {
  auto found = components_.find(status.component_name());
  if (found == components_.end()) return false;
  found->second.status = status;
  found->second.last_heard = now;
  found->second.heard = true;
  return true;
}

bool RunWatchdog::all_ready() const {
  for (const auto& [name, seen] : components_) {
    if (!seen.heard || seen.status.state() != COMPONENT_READY) return false;
  }
  return true;
}

bool RunWatchdog::all_final() const {
  for (const auto& [name, seen] : components_) {
    const bool final =
        seen.status.state() == COMPONENT_DONE || seen.status.state() == COMPONENT_FAILED;
    if (!seen.heard || !final) return false;
  }
  return true;
}

bool RunWatchdog::ready_time_over(Clock::time_point now) const {
  return seconds_between(configured_at_, now) > timeouts_.ready_s;
}

std::string RunWatchdog::not_ready() const {
  std::string missing;
  for (const auto& [name, seen] : components_) {
    if (!seen.heard || seen.status.state() != COMPONENT_READY) {
      missing += (missing.empty() ? "" : ", ") + name;
    }
  }
  if (missing.empty()) missing = "the step_grant path";
  return missing + " did not become ready within " + config::format_double(timeouts_.ready_s) +
         " s";
}

std::optional<std::string> RunWatchdog::stalled(Clock::time_point now, const std::string& in_charge,
                                                const std::string& waiting_for,
                                                std::int64_t next_row) const {
  // Every silent component is named: a network cut silences several at once, and naming the
  // first would blame one of them.
  const std::vector<std::string> silent = this->silent(now, in_charge);
  const std::string silence =
      " (no heartbeat for " + config::format_double(timeouts_.heartbeat_s) + " s)";
  if (silent.size() == 1) return silent.front() + " stopped answering" + silence;
  if (silent.size() > 1) {
    std::string names;
    for (const auto& name : silent) names += (names.empty() ? "" : ", ") + name;
    return "contact lost with " + std::to_string(silent.size()) + " components: " + names + silence;
  }
  if (seconds_between(last_progress_, now) > timeouts_.step_s) {
    return waiting_for + " stopped answering at step " + std::to_string(next_row) +
           " (no progress for " + config::format_double(timeouts_.step_s) + " s)";
  }
  return std::nullopt;
}

std::vector<std::string> RunWatchdog::silent(Clock::time_point now,
                                             const std::string& in_charge) const {
  // Once one component is silent past the timeout, every other one that has missed two
  // heartbeats is silent too: a cut silences them at the same instant, but their heartbeats'
  // phases differ by up to a period, so the others would pass the timeout up to a period later,
  // and naming only the first would blame it alone.
  constexpr double kMissed_s = 2 * std::chrono::duration<double>(dds::kHeartbeatPeriod).count();
  std::vector<std::string> out;
  bool any_past_timeout = false;
  for (const auto& [name, seen] : components_) {
    if (controller_of_component(name) && name != in_charge) continue;
    if (!seen.heard) continue;
    const double silence = seconds_between(seen.last_heard, now);
    if (silence > kMissed_s) out.push_back(name);
    any_past_timeout = any_past_timeout || silence > timeouts_.heartbeat_s;
  }
  if (!any_past_timeout) out.clear();
  return out;
}

std::map<std::string, ComponentCounters> RunWatchdog::counters() const {
  std::map<std::string, ComponentCounters> out;
  for (const auto& [name, seen] : components_) {
    if (!seen.heard) continue;
    out[name] = ComponentCounters{seen.status.frames_in(), seen.status.frames_out_of_order(),
                                  seen.status.frames_foreign(), seen.status.busy_ns()};
  }
  return out;
}

}  // namespace indisim::orchestrator
