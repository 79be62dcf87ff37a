#include "orchestrator/batch/lane.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include "common/config.hpp"
#include "common/dds/dispatcher.hpp"
#include "common/dds/participant.hpp"
#include "common/output_file.hpp"
#include "idl/LaneOrderPubSubTypes.h"
#include "orchestrator/batch/in_process_lane.hpp"
#include "orchestrator/node/orchestrator_node.hpp"

namespace indisim::batch {

class LaneRuns {
 public:
  virtual ~LaneRuns() = default;
  virtual void start(const dds::RunKey& key, const std::string& run_id, const RunOrder& order) = 0;
  /// Ends a run as failed because a process serving it died (OrchestratorNode::abandon).
  virtual void abandon(const dds::RunKey& key, const std::string& reason) = 0;
  virtual std::vector<EndedRun> poll() = 0;
  /// Why the lane's runs can no longer end although its processes live, once; nullopt while they
  /// can.
  virtual std::optional<std::string> lost() { return std::nullopt; }
  /// Tells the lane's nodes to exit.
  virtual void shutdown() = 0;
};

namespace {

// Process lanes: the orchestrator node in this process, its work run in the listeners.
class LocalOrchestrator final : public LaneRuns {
 public:
  LocalOrchestrator(int domain, std::uint32_t session)
      : session_(session),
        participant_(dds::ParticipantOptions{domain, session, "orchestrator", false}),
        node_(std::make_unique<orchestrator::OrchestratorNode>(participant_, dispatcher_)) {}
  ~LocalOrchestrator() override {
    node_.reset();
    dispatcher_.stop();
  }
  void start(const dds::RunKey& key, const std::string& run_id, const RunOrder& order) override {
    node_->start(orchestrator::RunSpec{key, order.scenario(), order.trace_file, 0, run_id});
  }
  void abandon(const dds::RunKey& key, const std::string& reason) override {
    node_->abandon(key, reason);
  }
  std::vector<EndedRun> poll() override {
    std::vector<EndedRun> ended;
    for (auto& [key, result] : node_->poll()) {
      std::string summary = result.to_json();
      ended.push_back(EndedRun{key.run, std::move(result), std::move(summary)});
    }
    return ended;
  }
  void shutdown() override {
    node_->shutdown(session_);
    // Let the shutdown sample leave before the participant goes.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

 private:
  std::uint32_t session_;
  dds::Dispatcher dispatcher_{dds::Dispatcher::Mode::inline_in_listener};
  dds::Participant participant_;
  std::unique_ptr<orchestrator::OrchestratorNode> node_;
};

// In-process lanes: the orchestrator is in the lane process; runs go to it as LaneOrders and come
// back as LaneResults, in the lane's session.
class LinkedOrchestrator final : public LaneRuns {
 public:
  LinkedOrchestrator(int domain, std::uint32_t session)
      : session_(session),
        participant_(dds::ParticipantOptions{domain, session, "batch", false}),
        order_writer_(participant_, participant_.topic<LaneOrderPubSubType>(), "control") {
    result_reader_ = std::make_unique<dds::Reader<LaneResult>>(
        participant_, participant_.topic<LaneResultPubSubType>(), "control", dispatcher_,
        [this](const LaneResult& result) {
          std::lock_guard lock(mutex_);
          results_.push_back(result);
        });
  }
  ~LinkedOrchestrator() override {
    dispatcher_.stop();
    result_reader_.reset();
  }
  void start(const dds::RunKey& key, const std::string& run_id, const RunOrder& order) override {
    LaneOrder sample;
    sample.session(key.session);
    sample.run(key.run);
    sample.command(LANE_RUN);
    sample.run_id(run_id);
    sample.text_hash(order.text_hash);
    sample.trace_file(order.trace_file.string());
    order_writer_.write(sample);
    active_.emplace(key.run, Active{sample, order});
  }
  void abandon(const dds::RunKey& key, const std::string& reason) override {
    const auto found = active_.find(key.run);
    if (found == active_.end()) return;
    // What the batch knows of a run its lane process took with it: no row of it, and its trace
    // was still under its temporary name there.
    orchestrator::RunResult result;
    result.status = orchestrator::RunStatus::failed;
    result.reason = reason;
    const RunOrder& order = found->second.order;
    result.run_id = found->second.sample.run_id();
    result.seed = order.seed;
    // Its scenario's name and warnings, as the lane's orchestrator gave them, resolved again
    // from the batch file: summary.json says what ran, as a process lane's does.
    try {
      const auto scenario = order.scenario();
      result.scenario = scenario->name();
      result.warnings = scenario->warnings;
    } catch (const config::ConfigError&) {
      // The files changed since validation: the batch's next submission stops it with the reason.
    }
    if (!order.trace_file.empty()) {
      std::error_code ignored;
      std::filesystem::remove(temporary_path_of(order.trace_file), ignored);
    }
    std::string summary = result.to_json();
    abandoned_.push_back(EndedRun{key.run, std::move(result), std::move(summary)});
    active_.erase(found);
  }
  std::vector<EndedRun> poll() override {
    std::vector<EndedRun> ended = std::exchange(abandoned_, {});
    std::vector<LaneResult> results;
    {
      std::lock_guard lock(mutex_);
      results.swap(results_);
    }
    for (const auto& result : results) {
      const auto found = active_.find(result.run());
      if (found == active_.end()) continue;  // abandoned meanwhile
      if (!result.configuration_error().empty()) {
        throw config::ConfigError(result.configuration_key(), result.configuration_error());
      }
      order_writer_.forget(found->second.sample);
      active_.erase(found);
      ended.push_back(EndedRun{result.run(), row_result_of(result), result.summary_json()});
    }
    order_writer_.forget_acknowledged();
    return ended;
  }
  // The lane process's orchestrator watches its own nodes, but nothing of the lane watches that
  // process's threads: once its participant falls silent for a lease (a stopped process), Fast DDS
  // drops the match, and the runs it holds can never answer; nor can they when the two never
  // matched (the lane's ready timeout runs in the lane, from the order's arrival).
  std::optional<std::string> lost() override {
    const int matched = result_reader_->matched_writers();
    if (matched > 0) was_matched_ = true;
    if (matched > 0 || lost_reported_) return std::nullopt;
    if (was_matched_) {
      lost_reported_ = true;
      return std::string("lane process stopped answering (silent for a DDS lease)");
    }
    if (std::chrono::steady_clock::now() - started_ > kContactTimeout) {
      lost_reported_ = true;
      return std::string("lane process never answered (within ") +
             std::to_string(kContactTimeout.count()) + " s)";
    }
    return std::nullopt;
  }
  void shutdown() override {
    LaneOrder stop;
    stop.session(session_);
    stop.command(LANE_STOP);
    order_writer_.write(stop);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

 private:
  struct Active {
    LaneOrder sample;  // as written, for Writer::forget
    RunOrder order;
  };
  std::uint32_t session_;
  dds::Dispatcher dispatcher_{dds::Dispatcher::Mode::inline_in_listener};
  dds::Participant participant_;
  dds::Writer<LaneOrder> order_writer_;
  std::unique_ptr<dds::Reader<LaneResult>> result_reader_;
  std::mutex mutex_;
  std::vector<LaneResult> results_;  // received, not yet polled
  std::map<std::uint64_t, Active> active_;
  std::vector<EndedRun> abandoned_;
  // How long a lane process may take to match the batch from its start: discovery within one
  // host takes well under a second, seconds on a loaded machine.
  static constexpr std::chrono::seconds kContactTimeout{15};
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  bool was_matched_ = false;
  bool lost_reported_ = false;
};

}  // namespace

void spawn_lane_components(orchestrator::ProcessSupervisor& supervisor, std::uint32_t session,
                           int domain, const std::filesystem::path& log_dir,
                           const std::string& log_prefix, LaneMode mode,
                           const std::filesystem::path& batch_file) {
  const std::vector<std::string> components =
      mode == LaneMode::inprocess ? std::vector<std::string>{"lane"}
                                  : std::vector<std::string>{"plant", "sensors", "controller"};
  for (const auto& component : components) {
    std::vector<std::string> arguments{"node",      component,
                                       "--session", std::to_string(session),
                                       "--domain",  std::to_string(domain)};
    if (mode == LaneMode::inprocess) arguments.insert(arguments.end(), {"--batch", batch_file});
    supervisor.spawn(component, arguments, log_dir / (log_prefix + "-" + component + ".log"));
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
                        "lane" + std::to_string(lane_number_), mode_, batch_file_);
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
  if (options_.mode == LaneMode::inprocess)
    runs_ = std::make_unique<LinkedOrchestrator>(options_.domain, session_);
  else
    runs_ = std::make_unique<LocalOrchestrator>(options_.domain, session_);
  running_ = true;
  draining_ = false;
  spdlog::info("lane {} started{}, session {:08x}", number_, host_->where(), session_);
}

void Lane::stop() {
  if (!running_) return;
  running_ = false;
  if (runs_ && !components_died_) runs_->shutdown();
  components_died_ = false;
  runs_.reset();
  host_->stop();
  active_.clear();
}

bool Lane::accepts() const {
  return runs_ && !draining_ && active_.size() < static_cast<std::size_t>(options_.runs_per_lane);
}

void Lane::submit(const RunOrder& order) {
  char run_id[32];
  std::snprintf(run_id, sizeof run_id, "%08x-%llu", session_,
                static_cast<unsigned long long>(order.index));
  runs_->start(dds::RunKey{session_, static_cast<std::uint32_t>(order.index)}, run_id, order);
  active_.insert(order.index);
}

std::vector<EndedRun> Lane::poll() {
  std::vector<EndedRun> ended;
  if (!runs_) {
    if (!retired_ && !running_) restart_when_answering();
    return ended;
  }
  auto death = host_->check();
  if (!death) death = runs_->lost();
  if (death) {
    spdlog::warn("lane {}{}: {}", number_, host_->where(), *death);
    components_died_ = true;
    for (const auto index : active_) {
      runs_->abandon(dds::RunKey{session_, static_cast<std::uint32_t>(index)},
                     *death + " (lane " + std::to_string(number_) + host_->where() + ")");
    }
  }
  for (auto& run : runs_->poll()) {
    active_.erase(run.index);
    if (run.result.status != orchestrator::RunStatus::completed) {
      draining_ = true;
      // A remote lane's failure says where, as a death does (a lost contact names only the
      // components); a run the death ended says it already.
      const std::string at = " (lane " + std::to_string(number_) + host_->where() + ")";
      if (!host_->where().empty() && !run.result.reason.ends_with(at)) run.result.reason += at;
    } else if (!death) {
      death_streak_ = 0;
    }
    ended.push_back(std::move(run));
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
