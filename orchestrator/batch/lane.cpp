#include "orchestrator/batch/lane.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <thread>

namespace indisim::batch {

void spawn_lane_components(orchestrator::ProcessSupervisor& supervisor, std::uint32_t session,
                           int domain, const std::filesystem::path& log_dir,
                           const std::string& log_prefix, LaneMode mode) {
  const std::vector<std::string> components =
      mode == LaneMode::inprocess ? std::vector<std::string>{"lane"}
                                  : std::vector<std::string>{"plant", "sensors", "controller"};
  for (const auto& component : components) {
    supervisor.spawn(component,
                     {"node", component, "--session", std::to_string(session), "--domain",
                      std::to_string(domain)},
                     log_dir / (log_prefix + "-" + component + ".log"));
  }
}

void stop_lane_components(orchestrator::ProcessSupervisor& supervisor, double grace_s) {
  supervisor.stop_all(grace_s);
  if (supervisor.any_abnormal_exit()) orchestrator::clean_stale_shared_memory();
  orchestrator::remove_orphan_ports_of_stopped_children();
}

void LocalHost::start(std::uint32_t session) {
  supervisor_ = std::make_unique<orchestrator::ProcessSupervisor>();
  spawn_lane_components(*supervisor_, session, domain_, log_dir_,
                        "lane" + std::to_string(lane_number_), mode_);
}

std::optional<std::string> LocalHost::check() {
  return supervisor_ ? supervisor_->check() : std::nullopt;
}

void LocalHost::stop() {
  if (!supervisor_) return;
  stop_lane_components(*supervisor_, 2.0);
  supervisor_.reset();
}

Lane::Lane(int number, LaneOptions options, std::unique_ptr<LaneHost> host)
    : number_(number), options_(options), host_(std::move(host)) {
  launch();
}

Lane::~Lane() {
  stop();
}

void Lane::launch() {
  session_ = dds::draw_session_id();
  host_->start(session_);
  dispatcher_ = std::make_unique<dds::Dispatcher>(dds::Dispatcher::Mode::inline_in_listener);
  participant_ = std::make_unique<dds::Participant>(
      dds::ParticipantOptions{options_.domain, session_, "orchestrator", false});
  node_ = std::make_unique<orchestrator::OrchestratorNode>(*participant_, *dispatcher_);
  running_ = true;
  draining_ = false;
  spdlog::info("lane {} started{}, session {:08x}", number_, host_->where(), session_);
}

void Lane::stop() {
  if (!running_) return;
  running_ = false;
  if (node_ && !components_died_) {
    node_->shutdown(session_);
    // Let the shutdown sample leave before the participant goes.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  components_died_ = false;
  node_.reset();
  participant_.reset();
  host_->stop();
  if (dispatcher_) dispatcher_->stop();
  dispatcher_.reset();
  active_.clear();
}

bool Lane::accepts() const {
  return node_ && !draining_ && active_.size() < static_cast<std::size_t>(options_.runs_per_lane);
}

void Lane::submit(std::uint64_t index, std::shared_ptr<const scenario::Scenario> scenario,
                  const std::filesystem::path& trace_file) {
  char run_id[32];
  std::snprintf(run_id, sizeof run_id, "%08x-%llu", session_,
                static_cast<unsigned long long>(index));
  const dds::RunKey key{session_, static_cast<std::uint32_t>(index)};
  node_->start(orchestrator::RunSpec{key, std::move(scenario), trace_file, 0, run_id});
  active_.insert(index);
}

std::vector<std::pair<std::uint64_t, orchestrator::RunResult>> Lane::poll() {
  std::vector<std::pair<std::uint64_t, orchestrator::RunResult>> ended;
  if (!node_) {
    if (!retired_ && !running_) restart_when_answering();
    return ended;
  }
  const auto death = host_->check();
  if (death) {
    spdlog::warn("lane {}{}: {}", number_, host_->where(), *death);
    components_died_ = true;
    for (const auto index : active_) {
      node_->abandon(dds::RunKey{session_, static_cast<std::uint32_t>(index)},
                     *death + " (lane " + std::to_string(number_) + host_->where() + ")");
    }
  }
  for (auto& [key, result] : node_->poll()) {
    active_.erase(key.run);
    if (result.status != orchestrator::RunStatus::completed) {
      draining_ = true;
      // A remote lane's failure says where, as a death does (a lost contact names only the
      // components); a run the death ended says it already.
      const std::string at = " (lane " + std::to_string(number_) + host_->where() + ")";
      if (!host_->where().empty() && !result.reason.ends_with(at)) result.reason += at;
    } else if (!death) {
      death_streak_ = 0;
    }
    ended.emplace_back(key.run, std::move(result));
  }
  if (death) {
    ++death_streak_;
    draining_ = true;
  }
  if (draining_ && active_.empty()) {
    stop();
    restart_when_answering();
  }
  return ended;
}

void Lane::restart_when_answering() {
  if (host_->gone()) {
    spdlog::warn("lane {}{}: retired, its worker is gone", number_, host_->where());
    retired_ = true;
  } else if (host_->answering()) {
    spdlog::info("lane {}{}: restarting its processes", number_, host_->where());
    launch();
  }
  // Else a worker out of contact (a partition): runs given to it now would only fail too, so the
  // lane waits, taking none, until the worker answers again or counts as gone.
}

}  // namespace indisim::batch
