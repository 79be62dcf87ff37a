// A batch lane: one set of plant, sensors and controller processes (`indisim node ...`) reused
// from run to run, with the orchestrator node that drives up to `runs_per_lane` runs on it at once
// (keyed by run index, so the processes step several runs per message). The processes are children
// of the batch (LocalHost) or of a worker on another host (RemoteHost, worker_pool.hpp); their
// orchestrator node is in the batch process. In-process lanes (LaneMode::inprocess, local only)
// hold the three nodes and the orchestrator node in one child process instead (`indisim node
// lane`, in_process_lane.hpp), so that a run steps by calls within that process alone; the batch
// hands it runs and takes their results back over DDS, and stores them as it stores a process
// lane's.
//
// Isolation: each incarnation of a lane draws its own session id, so lanes never see each other's
// traffic and a restarted lane never sees samples of its previous processes.
// Faults: a component that dies (or a worker that falls silent) fails every run active on the
// lane with the reason; the lane is then restarted, or retired when its worker is gone (a worker
// out of contact is waited for until it answers again or counts as gone). A run that
// fails otherwise (timeout, hang, integrator error) stops new runs from entering the lane until its
// active runs ended; then the lane is restarted, so a hung process never takes more than the runs
// it held. `death_streak()` counts restarts caused by dead components since the lane last
// completed a run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "orchestrator/process_supervisor.hpp"
#include "orchestrator/run_result.hpp"
#include "scenario/scenario.hpp"

namespace indisim::batch {

/// How a lane's components are laid out in processes.
enum class LaneMode {
  processes,  // plant, sensors and controller: a process each (`indisim node plant` ...)
  inprocess,  // the three and the orchestrator in one process (`indisim node lane`)
};

/// Starts a lane's plant, sensors and controller as children of `supervisor`, serving `session`
/// on `domain`, logging to `log_dir`/`<log_prefix>-<component>.log` (`<log_prefix>-lane.log` for
/// an in-process lane, which resolves its runs from `batch_file`).
void spawn_lane_components(orchestrator::ProcessSupervisor& supervisor, std::uint32_t session,
                           int domain, const std::filesystem::path& log_dir,
                           const std::string& log_prefix, LaneMode mode,
                           const std::filesystem::path& batch_file = {});

/// Ends the lane components of `supervisor` (SIGTERM, SIGKILL after `grace_s`) and removes what
/// they left in /dev/shm: every stale Fast DDS file if one of them died, and the ports no process
/// maps (a killed component's senders re-create them without a lock file) while keeping those
/// this process maps, as its participant outlives the lane. The supervisor is then empty.
void stop_lane_components(orchestrator::ProcessSupervisor& supervisor, double grace_s);

/// Where a lane's component processes live.
class LaneHost {
 public:
  virtual ~LaneHost() = default;
  /// Starts plant, sensors and controller serving `session`.
  virtual void start(std::uint32_t session) = 0;
  /// Non-blocking: why the components stopped serving, once ("plant process died (signal 9)").
  virtual std::optional<std::string> check() = 0;
  /// Ends the components: they were told to shut down just before, unless check() reported a
  /// death (then they were not, and are terminated at once).
  virtual void stop() = 0;
  /// True when no component can ever start here again (the worker is gone).
  virtual bool gone() const = 0;
  /// False while the host is out of contact without being gone yet (a worker not heard for a
  /// while): a lane started now could not reach its components.
  virtual bool answering() const = 0;
  /// Where the lane runs, for messages ("" here, " on worker HOST").
  virtual std::string where() const = 0;
};

/// The components as children of this process.
class LocalHost final : public LaneHost {
 public:
  LocalHost(int lane_number, int domain, std::filesystem::path log_dir, LaneMode mode,
            std::filesystem::path batch_file)
      : lane_number_(lane_number),
        domain_(domain),
        log_dir_(std::move(log_dir)),
        mode_(mode),
        batch_file_(std::move(batch_file)) {}
  void start(std::uint32_t session) override;
  std::optional<std::string> check() override;
  void stop() override;
  bool gone() const override { return false; }
  bool answering() const override { return true; }
  std::string where() const override { return ""; }

 private:
  int lane_number_;
  int domain_;
  std::filesystem::path log_dir_;
  LaneMode mode_;
  std::filesystem::path batch_file_;
  std::unique_ptr<orchestrator::ProcessSupervisor> supervisor_;
};

struct LaneOptions {
  int domain = 0;
  int runs_per_lane = 1;
  LaneMode mode = LaneMode::processes;
};

/// One run handed to a lane.
struct RunOrder {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  std::size_t text_hash = 0;  // of its resolved scenario text, as the batch validated it
  /// Its scenario as validated (resolve_validated), for an orchestrator in this process.
  std::function<std::shared_ptr<const scenario::Scenario>()> scenario;
  std::filesystem::path trace_file;  // empty: no trace
};

/// How a run of a lane ended: what its row stores, and its summary.json.
struct EndedRun {
  std::uint64_t index = 0;
  orchestrator::RunResult result;
  std::string summary_json;
};

/// Who drives a lane's runs: its orchestrator node in this process (process lanes), or the one
/// of an in-process lane's process through the lane's order and result topics (lane.cpp).
class LaneRuns;

class Lane {
 public:
  Lane(int number, LaneOptions options, std::unique_ptr<LaneHost> host);
  ~Lane();
  Lane(const Lane&) = delete;
  Lane& operator=(const Lane&) = delete;

  /// True when the lane can take one more run now.
  bool accepts() const;
  /// Starts the run.
  void submit(const RunOrder& order);
  /// Detects dead components, restarts the lane when due; returns the runs that ended. Throws
  /// config::ConfigError when an in-process lane found a run's files changed since validation.
  std::vector<EndedRun> poll();
  std::size_t active() const { return active_.size(); }
  int death_streak() const { return death_streak_; }
  /// True when the lane's worker is gone: it takes no more runs.
  bool retired() const { return retired_; }
  /// Ends the lane's processes without reporting its active runs (SIGINT, end of batch).
  void stop();

 private:
  void launch();
  /// After stop(): retires the lane when its host is gone, launches it again when the host
  /// answers, else leaves it stopped for a later poll.
  void restart_when_answering();

  int number_;
  LaneOptions options_;
  std::unique_ptr<LaneHost> host_;
  std::uint32_t session_ = 0;
  std::unique_ptr<LaneRuns> runs_;
  std::set<std::uint64_t> active_;
  bool running_ = false;
  bool draining_ = false;
  bool retired_ = false;
  bool components_died_ = false;  // in this incarnation: nothing more is published to it
  int death_streak_ = 0;
};

}  // namespace indisim::batch
