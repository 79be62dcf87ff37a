// Child processes of `indisim run --mode processes` and of batch lanes.
//
// Each child runs `indisim node <component> ...` in its own process group (a terminal's Ctrl-C
// reaches only the parent, which then shuts the children down cleanly), dies with its parent
// (PR_SET_PDEATHSIG), and writes stdout and stderr to its log file.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace indisim::orchestrator {

class ProcessSupervisor {
 public:
  ProcessSupervisor() = default;
  ~ProcessSupervisor();
  ProcessSupervisor(const ProcessSupervisor&) = delete;
  ProcessSupervisor& operator=(const ProcessSupervisor&) = delete;

  /// Starts `indisim <arguments>` (this executable) as child `name`. Throws when fork/exec fails.
  void spawn(const std::string& name, const std::vector<std::string>& arguments,
             const std::filesystem::path& log_file);
  /// Non-blocking: the first child that ended since the last call, as "plant process died
  /// (signal 9)" or "plant process exited with status 3". Children that exited 0 after a shutdown
  /// are not reported.
  std::optional<std::string> check();
  /// Waits up to `grace_s` for every child to exit (they were told to), then sends SIGTERM to
  /// what is left and, kTerminateGrace_s later, SIGKILL. Once check() reported a death the others
  /// were not told (OrchestratorNode::abandon), so they get SIGTERM at once.
  void stop_all(double grace_s);
  /// SIGKILLs the children named `names` (hung: a SIGTERM would wait for a process that cannot
  /// act on it) and reaps them; the others then get SIGTERM at once from stop_all(). True when
  /// one was killed.
  bool kill_hung(const std::vector<std::string>& names);
  /// True when a child ended abnormally (killed by a signal): its shared memory may be left behind.
  bool any_abnormal_exit() const { return abnormal_exit_; }
  std::vector<pid_t> pids() const;

 private:
  static constexpr double kTerminateGrace_s = 1.0;  // s, SIGTERM to SIGKILL
  /// Reaps the children that exited until none runs or `grace_s` passed; true when none runs.
  bool reap_within(double grace_s);
  void signal_running(int signal);

  struct Child {
    std::string name;
    pid_t pid = -1;
    bool running = true;
  };
  std::vector<Child> children_;
  bool abnormal_exit_ = false;
  bool death_reported_ = false;
};

/// Removes the Fast DDS shared-memory segments and ports whose owners died (as `fastdds shm clean`
/// does): a killed process leaves them in /dev/shm.
void clean_stale_shared_memory();
/// The same at the start of an invocation that creates participants, so that what a killed
/// invocation left (its parent SIGKILLed: an OOM kill, a CI timeout) does not pile up, and also
/// the ports without a lock file that no process maps (re-created by a sender after their
/// listener died). Only files older than kStaleAge_s count: a process of another invocation
/// starting just now creates its lock file a moment before it takes the lock, and its port a
/// moment before the lock file, and that moment must not look like death.
void clean_stale_shared_memory_at_start();
inline constexpr double kStaleAge_s = 2.0;  // s
/// Removes the ports without a lock file that no other process maps (re-created by a sender after
/// their listener died), for an invocation whose participants are gone: the last invocation of a
/// sequence (a test suite) would otherwise leave those its senders re-created.
void remove_orphan_ports_at_exit();
/// The same for a process whose participant stays once its children stopped (a batch or a worker
/// after one of its lanes stopped), keeping the ports this process maps: its participant keeps
/// every port it has sent to open, and a participant that takes the same port number later listens
/// on that file. The ports the lane's senders re-create for a killed component would otherwise stay
/// until the next invocation on the host starts.
void remove_orphan_ports_of_stopped_children();
/// Removes the Fast DDS shared-memory segments and ports this process owns, and the ports without
/// a lock file that no other process maps (re-created by a sender after their listener left), for
/// a process that leaves without deleting its DDS participant (`indisim run` after a component
/// died).
void remove_own_shared_memory();

}  // namespace indisim::orchestrator
