#include "orchestrator/process_supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

namespace indisim::orchestrator {

ProcessSupervisor::~ProcessSupervisor() {
  stop_all(0.5);
}

void ProcessSupervisor::spawn(const std::string& name, const std::vector<std::string>& arguments,
                              const std::filesystem::path& log_file) {
  std::vector<std::string> argv_storage{"indisim"};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const std::string log = log_file.string();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    // Child: async-signal-safe calls only until exec.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  children_.push_back(Child{name, pid, true});
}

std::optional<std::string> ProcessSupervisor::check() {
  for (auto& child : children_) {
    if (!child.running) continue;
    int status = 0;
    const pid_t result = waitpid(child.pid, &status, WNOHANG);
    if (result != child.pid) continue;
    child.running = false;
    death_reported_ = true;
    if (WIFSIGNALED(status)) {
      abnormal_exit_ = true;
      return child.name + " process died (signal " + std::to_string(WTERMSIG(status)) + ")";
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
      return child.name + " process exited with status " + std::to_string(WEXITSTATUS(status));
    }
    return child.name + " process exited";
  }
  return std::nullopt;
}

bool ProcessSupervisor::kill_hung(const std::vector<std::string>& names) {
  bool killed = false;
  for (auto& child : children_) {
    if (!child.running || std::find(names.begin(), names.end(), child.name) == names.end())
      continue;
    kill(child.pid, SIGKILL);
    waitpid(child.pid, nullptr, 0);
    child.running = false;
    killed = true;
  }
  if (killed) abnormal_exit_ = death_reported_ = true;
  return killed;
}

void ProcessSupervisor::stop_all(double grace_s) {
  if (!death_reported_ && reap_within(grace_s)) return;
  signal_running(SIGTERM);
  if (reap_within(kTerminateGrace_s)) return;
  signal_running(SIGKILL);
  for (auto& child : children_) {
    if (!child.running) continue;
    waitpid(child.pid, nullptr, 0);
    child.running = false;
    abnormal_exit_ = true;
  }
}

bool ProcessSupervisor::reap_within(double grace_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (true) {
    bool any_running = false;
    for (auto& child : children_) {
      if (!child.running) continue;
      int status = 0;
      if (waitpid(child.pid, &status, WNOHANG) == child.pid) {
        child.running = false;
        if (WIFSIGNALED(status)) abnormal_exit_ = true;
      } else {
        any_running = true;
      }
    }
    if (!any_running) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void ProcessSupervisor::signal_running(int signal) {
  for (const auto& child : children_) {
    if (child.running) kill(child.pid, signal);
  }
}

std::vector<pid_t> ProcessSupervisor::pids() const {
  std::vector<pid_t> out;
  for (const auto& child : children_) {
    if (child.running) out.push_back(child.pid);
  }
  return out;
}

namespace {

const std::filesystem::path kSharedMemory = "/dev/shm";
const std::regex kPortLock("^fastrtps_port[0-9]{1,5}_el$");
const std::regex kPort("^fastrtps_port[0-9]{1,5}$");

// The lock files of the Fast DDS segments ("fastrtps_<16 chars>") and ports ("fastrtps_port<N>")
// in /dev/shm: "<name>_el", which the segment's or port's live owner holds with flock.
std::vector<std::string> fast_dds_lock_files() {
  const std::regex segment_lock("^fastrtps_[0-9a-z]{16}_el$");
  std::error_code error;
  std::vector<std::string> lock_files;
  for (const auto& entry : std::filesystem::directory_iterator(kSharedMemory, error)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, segment_lock) || std::regex_match(name, kPortLock))
      lock_files.push_back(name);
  }
  return lock_files;
}

// Removes the segment or port of `lock_name`, its semaphore (ports) and the lock file.
void remove_fast_dds_files(const std::string& lock_name) {
  std::error_code error;
  const std::string base = lock_name.substr(0, lock_name.size() - 3);
  std::filesystem::remove(kSharedMemory / base, error);
  if (std::regex_match(lock_name, kPortLock)) {
    std::filesystem::remove(kSharedMemory / ("sem." + base + "_mutex"), error);
  }
  std::filesystem::remove(kSharedMemory / lock_name, error);
}

// Whose mappings keep a port without a listener: a process that leaves without deleting its
// participant ignores its own (they go with it); one whose participant stays keeps them.
enum class OwnMappings { ignored, kept };

// The names of the /dev/shm files that processes map (from /proc/PID/maps), this one's only when
// `own` is kept.
std::set<std::string> shared_memory_mapped(OwnMappings own) {
  const std::string self = std::to_string(getpid());
  const std::string prefix = kSharedMemory.string() + "/";
  std::set<std::string> mapped;
  std::error_code error;
  for (const auto& process : std::filesystem::directory_iterator("/proc", error)) {
    const std::string pid = process.path().filename().string();
    if ((own == OwnMappings::ignored && pid == self) ||
        pid.find_first_not_of("0123456789") != std::string::npos)
      continue;
    std::ifstream maps(process.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      if (const auto at = line.find(prefix); at != std::string::npos)
        mapped.insert(line.substr(at + prefix.size()));
    }
  }
  return mapped;
}

// What `fastdds shm clean` (fastdds-tools, shm/clean.py) does, without its Python start-up: that
// takes seconds on a loaded machine and pushed failed runs past their 5 s bound. A lock file that
// can be taken has no live owner, so its files go; one modified less than `min_age_s` ago is left.
void clean_stale_lock_files(double min_age_s) {
  const auto now = std::filesystem::file_time_type::clock::now();
  for (const auto& lock_name : fast_dds_lock_files()) {
    if (min_age_s > 0) {
      std::error_code error;
      const auto modified = std::filesystem::last_write_time(kSharedMemory / lock_name, error);
      if (error || std::chrono::duration<double>(now - modified).count() < min_age_s) continue;
    }
    const int fd = open((kSharedMemory / lock_name).c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) remove_fast_dds_files(lock_name);
    close(fd);  // releases the lock
  }
}

// A sender re-creates a port whose listener is gone (Fast DDS opens ports with open-or-create),
// without a lock file; such a port that no other process maps has no user left, and nothing
// would ever remove it (a full test suite left about 40 of these files, with their semaphores).
// Ports modified less than `min_age_s` ago are left: a listener creates its port an instant
// before its lock file. /proc is read once, and only when there is such a port.
void remove_orphan_ports(double min_age_s, OwnMappings own) {
  const auto now = std::filesystem::file_time_type::clock::now();
  std::optional<std::set<std::string>> mapped;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(kSharedMemory, error)) {
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, kPort) || std::filesystem::exists(kSharedMemory / (name + "_el")))
      continue;
    if (min_age_s > 0) {
      std::error_code age_error;
      const auto modified = std::filesystem::last_write_time(entry.path(), age_error);
      if (age_error || std::chrono::duration<double>(now - modified).count() < min_age_s) continue;
    }
    if (!mapped) mapped = shared_memory_mapped(own);
    if (mapped->count(name) == 0) remove_fast_dds_files(name + "_el");
  }
}

}  // namespace

void clean_stale_shared_memory() {
  clean_stale_lock_files(0);
}

void clean_stale_shared_memory_at_start() {
  clean_stale_lock_files(kStaleAge_s);
  remove_orphan_ports(kStaleAge_s, OwnMappings::ignored);
}

void remove_orphan_ports_at_exit() {
  remove_orphan_ports(0, OwnMappings::ignored);
}

void remove_orphan_ports_of_stopped_children() {
  remove_orphan_ports(0, OwnMappings::kept);
}

void remove_own_shared_memory() {
  // This process's locks, from /proc/locks: "1: FLOCK  ADVISORY  WRITE <pid> 00:1b:26001 0 EOF"
  // (device in hex, inode in decimal); a waiter's line has "->" and does not parse.
  std::set<std::pair<dev_t, ino_t>> own;
  std::ifstream table("/proc/locks");
  std::string line;
  while (std::getline(table, line)) {
    char kind[16] = {};
    long pid = 0;
    unsigned int device_major = 0, device_minor = 0;
    unsigned long inode = 0;
    if (std::sscanf(line.c_str(), "%*d: %15s %*s %*s %ld %x:%x:%lu", kind, &pid, &device_major,
                    &device_minor, &inode) == 5 &&
        std::string(kind) == "FLOCK" && pid == getpid()) {
      own.emplace(makedev(device_major, device_minor), static_cast<ino_t>(inode));
    }
  }
  for (const auto& lock_name : fast_dds_lock_files()) {
    struct stat file {};
    if (stat((kSharedMemory / lock_name).c_str(), &file) == 0 &&
        own.count({file.st_dev, file.st_ino}) > 0)
      remove_fast_dds_files(lock_name);
  }
  remove_orphan_ports(0, OwnMappings::ignored);
}

}  // namespace indisim::orchestrator
