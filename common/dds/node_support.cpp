#include "common/dds/node_support.hpp"
#include <cstdio>
#include <random>

namespace indisim::dds {

std::string format_run_id(const RunKey& key) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%08x-%u", key.session, key.run);
  return buffer;
}

std::uint32_t draw_session_id() {
  std::random_device device;
  std::uint32_t id = 0;
  while (id == 0) id = device();
  return id;
}

std::optional<RunKey> parse_run_id(const std::string& text) {
  unsigned session = 0;
  unsigned run = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%8x-%u%c", &session, &run, &tail) != 2 || session == 0) {
    return std::nullopt;
  }
  return RunKey{session, run};
}

StatusReporter::StatusReporter(Participant& participant, std::string component_name)
    : component_name_(std::move(component_name)),
      writer_(participant, participant.topic<ComponentStatusPubSubType>(), "status") {
  thread_ = std::thread([this] { heartbeat_loop(); });
}

StatusReporter::~StatusReporter() {
  stop_ticking();
  stopping_ = true;
  thread_.join();
}

void StatusReporter::start_ticking(std::function<void()> tick) {
  stop_ticking_ = false;
  tick_thread_ = std::thread([this, tick = std::move(tick)] {
    using namespace std::chrono_literals;
    while (!stop_ticking_) {
      std::this_thread::sleep_for(50ms);
      tick();
    }
  });
}

void StatusReporter::stop_ticking() {
  stop_ticking_ = true;
  if (tick_thread_.joinable()) tick_thread_.join();
}

void StatusReporter::publish_locked(ComponentStatus& status) {
  status.heartbeat(status.heartbeat() + 1);
  writer_.write(status);
}

void StatusReporter::update(const RunKey& key, ComponentState state, std::int64_t step,
                            std::int64_t t_ns, const LockstepCounters& counters,
                            const std::string& reason) {
  std::lock_guard lock(mutex_);
  ComponentStatus& status = statuses_[key];
  status.session(key.session);
  status.run(key.run);
  status.component_name(component_name_);
  status.state(state);
  status.step(step);
  status.t_sample_ns(t_ns);
  status.frames_in(counters.frames_in);
  status.frames_out_of_order(counters.out_of_order);
  status.frames_foreign(counters.foreign);
  status.busy_ns(counters.busy_ns);
  status.reason(reason);
  publish_locked(status);
  if (state == COMPONENT_DONE || state == COMPONENT_FAILED) {
    // Final: published once, reliably and TRANSIENT_LOCAL, and the orchestrator stops watching
    // heartbeats when it has it. Left in the heartbeat, every ended run of a lane was republished
    // every 250 ms for the rest of the batch.
    ComponentStatus instance;  // its key only: forget() keeps it until it can unregister
    instance.session(key.session);
    instance.run(key.run);
    instance.component_name(component_name_);
    writer_.forget(instance);
    statuses_.erase(key);
  }
}

void StatusReporter::progress(const RunKey& key, std::int64_t step, std::int64_t t_ns,
                              const LockstepCounters& counters) {
  std::lock_guard lock(mutex_);
  auto found = statuses_.find(key);
  if (found == statuses_.end()) return;
  found->second.step(step);
  found->second.t_sample_ns(t_ns);
  found->second.frames_in(counters.frames_in);
  found->second.frames_out_of_order(counters.out_of_order);
  found->second.frames_foreign(counters.foreign);
  found->second.busy_ns(counters.busy_ns);
}

void StatusReporter::describe(const RunKey& key, const std::string& block_yaml) {
  std::lock_guard lock(mutex_);
  statuses_[key].block_yaml(block_yaml);
}

void StatusReporter::heartbeat_loop() {
  using namespace std::chrono_literals;
  int ticks = 0;
  while (!stopping_) {
    std::this_thread::sleep_for(50ms);
    std::lock_guard lock(mutex_);
    // Ended runs are unregistered only while nothing written is unacknowledged (Writer::forget),
    // so the check comes before this tick's heartbeats, at least 50 ms after the last samples:
    // right after them, as long as one run of the node was active (every run of a batch lane but
    // the last), it never found them acknowledged, and every ended run stayed registered.
    writer_.forget_acknowledged();
    if (++ticks % (kHeartbeatPeriod / 50ms) != 0) continue;
    for (auto& [key, status] : statuses_) {
      try {
        publish_locked(status);
      } catch (const std::exception&) {
        // A heartbeat that cannot be written is a silence the orchestrator will notice.
      }
    }
  }
}

void EndedRuns::add(const RunKey& key) {
  if (!keys_.insert(key).second) return;
  order_.push_back(key);
  if (order_.size() > kCapacity) {
    keys_.erase(order_.front());
    order_.pop_front();
  }
}

}  // namespace indisim::dds
