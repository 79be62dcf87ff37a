// Shared helpers of the integration tests: run the built `indisim` executable in a private
// temporary directory, read its outputs (summary.json, trace.csv) and inspect the processes and
// /dev/shm files it leaves. Header-only so each test file stays self-contained; nothing here knows
// the numbers of a run.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace indisim::test {
namespace fs = std::filesystem;

inline std::string scenario_path(const std::string& name) {
  return std::string(INDISIM_CONFIG_DIR) + "/scenarios/" + name + ".yaml";
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// A fresh directory under the system temp directory, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    std::random_device device;
    path_ = fs::temp_directory_path() /
            ("indisim_integration_" + std::to_string(getpid()) + "_" + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

/// Exit status as a shell reports it: the exit code, or 128 + signal number.
inline int decode_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

/// Starts `command` (its first word a path) as a child with stdin from /dev/null and stdout and
/// stderr into the files given; returns its pid. Throws when it cannot start.
inline pid_t spawn_logged(std::vector<std::string> command, const fs::path& stdout_file,
                          const fs::path& stderr_file) {
  std::vector<char*> argv;
  for (auto& argument : command) argv.push_back(argument.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start " + command[0]);
  return pid;
}

/// One `indisim ARGS...` child of this test, its stdout and stderr in files of `log_dir`.
/// `launcher` non-empty: `LAUNCHER... indisim ARGS...` (its first word a path), e.g. to start it in
/// a namespace of its own; the launcher must exec indisim in its own process, so pid() stays it.
class IndisimProcess {
 public:
  IndisimProcess(const std::vector<std::string>& arguments, const fs::path& log_dir,
                 const std::vector<std::string>& launcher = {})
      : stdout_file_(log_dir / "stdout.txt"), stderr_file_(log_dir / "stderr.txt") {
    std::vector<std::string> command = launcher;
    command.push_back(INDISIM_BINARY);
    command.insert(command.end(), arguments.begin(), arguments.end());
    pid_ = spawn_logged(command, stdout_file_, stderr_file_);
  }
  ~IndisimProcess() {
    if (running()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  IndisimProcess(const IndisimProcess&) = delete;
  IndisimProcess& operator=(const IndisimProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const { return exit_code_ < 0; }
  /// Waits up to `timeout_s` for the exit; returns the exit code, or -1 on timeout.
  int wait(double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (running()) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_code_ = decode_status(status);
        break;
      }
      if (std::chrono::steady_clock::now() >= deadline) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return exit_code_;
  }
  std::string standard_output() const { return read_text(stdout_file_); }
  std::string standard_error() const { return read_text(stderr_file_); }

 private:
  fs::path stdout_file_, stderr_file_;
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

struct Completed {
  int exit_code = -1;
  std::string standard_output;
  std::string standard_error;
};

/// Runs `indisim ARGS...` to its end (at most `timeout_s`, then it is killed and -1 returned).
inline Completed run_indisim(const std::vector<std::string>& arguments, const fs::path& log_dir,
                             double timeout_s = 120) {
  IndisimProcess process(arguments, log_dir);
  Completed out;
  out.exit_code = process.wait(timeout_s);
  out.standard_output = process.standard_output();
  out.standard_error = process.standard_error();
  return out;
}

/// `indisim run SCENARIO --out DIR EXTRA...` with outputs and logs in DIR (created).
inline Completed run_scenario(const std::string& scenario, const fs::path& out_dir,
                              const std::vector<std::string>& extra = {}, double timeout_s = 120) {
  fs::create_directories(out_dir);
  std::vector<std::string> arguments{"run", scenario, "--out", out_dir.string()};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return run_indisim(arguments, out_dir, timeout_s);
}

// ---- summary.json (the fields the tests read; the file is the orchestrator's flat JSON) ----

inline std::string json_string_field(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": \"((?:[^\"\\\\]|\\\\.)*)\"");
  std::smatch match;
  return std::regex_search(json, match, pattern) ? match[1].str() : std::string("<missing>");
}

inline std::string json_raw_field(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": ([^,\\n}]+)");
  std::smatch match;
  return std::regex_search(json, match, pattern) ? match[1].str() : std::string("<missing>");
}

struct LockstepCounters {
  long long frames_in = -1, out_of_order = -1, foreign = -1;
};

/// summary.json "lockstep": component -> counters.
inline std::map<std::string, LockstepCounters> lockstep_counters(const std::string& json) {
  std::map<std::string, LockstepCounters> out;
  const std::regex pattern(
      "\"([^\"]+)\": \\{ \"frames_in\": (-?\\d+), \"out_of_order\": (-?\\d+), \"foreign\": "
      "(-?\\d+) \\}");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    out[(*it)[1].str()] = LockstepCounters{std::stoll((*it)[2].str()), std::stoll((*it)[3].str()),
                                           std::stoll((*it)[4].str())};
  }
  return out;
}

// ---- trace.csv ----

struct Trace {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> times;  // column t as printed

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return i;
    }
    throw std::runtime_error("trace has no column " + name);
  }
};

/// The fields of one CSV line (RFC 4180 quoting: a quoted field may hold commas and "" quotes).
inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        fields.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

inline Trace read_trace(const fs::path& file) {
  Trace trace;
  std::ifstream in(file);
  std::string line;
  const auto split = split_csv_line;
  if (!std::getline(in, line)) return trace;
  trace.columns = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::vector<double> row;
    for (const auto& cell : cells) row.push_back(std::strtod(cell.c_str(), nullptr));
    trace.times.push_back(cells.empty() ? "" : cells[0]);
    trace.rows.push_back(std::move(row));
  }
  return trace;
}

/// The cells of `column` in a trace's text, one per row (the header not included).
inline std::vector<std::string> column_cells(const std::string& csv, const std::string& column) {
  std::stringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  const auto header = split_csv_line(line);
  const auto at = std::find(header.begin(), header.end(), column) - header.begin();
  if (at == static_cast<long>(header.size()))
    throw std::runtime_error("trace has no column " + column);
  std::vector<std::string> cells;
  while (std::getline(lines, line)) cells.push_back(split_csv_line(line).at(at));
  return cells;
}

/// A trace's text without `column` (header and rows), so that traces of runs in which another slot
/// was in charge can be compared byte for byte in every other column.
inline std::string without_column(const std::string& csv, const std::string& column) {
  std::stringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  const auto header = split_csv_line(line);
  const auto at = std::find(header.begin(), header.end(), column) - header.begin();
  std::string out;
  auto append_without = [&](const std::string& row) {
    const auto cells = split_csv_line(row);
    for (std::size_t i = 0, written = 0; i < cells.size(); ++i) {
      if (static_cast<long>(i) == at) continue;
      out += (written++ ? "," : "") + cells[i];
    }
    out += '\n';
  };
  append_without(line);
  while (std::getline(lines, line)) append_without(line);
  return out;
}

// ---- processes and shared memory ----

inline std::string command_line_of(pid_t pid) {
  std::string text = read_text("/proc/" + std::to_string(pid) + "/cmdline");
  for (char& c : text) {
    if (c == '\0') c = ' ';
  }
  return text;
}

inline pid_t parent_of(pid_t pid) {
  // /proc/PID/stat: "pid (comm) state ppid ..."; comm may hold spaces, so parse after the last ')'.
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(stat.substr(close + 1));
  std::string state;
  pid_t ppid = -1;
  rest >> state >> ppid;
  return ppid;
}

inline std::vector<pid_t> all_pids() {
  std::vector<pid_t> out;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos) {
      out.push_back(static_cast<pid_t>(std::stol(name)));
    }
  }
  return out;
}

/// The child of `parent` whose command line contains `needle` (e.g. "node plant"), or -1.
inline pid_t child_matching(pid_t parent, const std::string& needle) {
  for (pid_t pid : all_pids()) {
    if (parent_of(pid) == parent && command_line_of(pid).find(needle) != std::string::npos)
      return pid;
  }
  return -1;
}

/// Waits up to `timeout_s` for that child; -1 when it did not appear.
inline pid_t wait_for_child(pid_t parent, const std::string& needle, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (const pid_t pid = child_matching(parent, needle); pid > 0) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return -1;
}

/// Every live process (zombies excluded) whose command line is one of this run's component nodes:
/// `indisim node ... --session <decimal session>`; the session is the hex prefix of the run id.
inline std::vector<pid_t> processes_of_run(const std::string& run_id) {
  std::vector<pid_t> out;
  const auto dash = run_id.find('-');
  if (dash == std::string::npos) return out;
  const std::string needle =
      "--session " + std::to_string(std::stoul(run_id.substr(0, dash), nullptr, 16)) + " ";
  for (pid_t pid : all_pids()) {
    if (command_line_of(pid).find(needle) != std::string::npos) out.push_back(pid);
  }
  return out;
}

inline bool alive(pid_t pid) {
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  return close != std::string::npos && stat.size() > close + 2 && stat[close + 2] != 'Z';
}

inline std::set<std::string> shared_memory_files() {
  std::set<std::string> out;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/dev/shm", error))
    out.insert(entry.path().filename().string());
  return out;
}

/// Fast DDS files in /dev/shm now that were not in `before` and that no live process owns: what a
/// run left behind. Each segment and port has a lock file "<name>_el" that its live owner holds
/// with flock (the rule `fastdds shm clean` applies), so a new lock file that can be taken belongs
/// to a dead process. Files of other programs running at the same time are held, so they do not
/// count.
inline std::set<std::string> leftover_shared_memory(const std::set<std::string>& before) {
  std::set<std::string> out;
  for (const auto& name : shared_memory_files()) {
    if (before.count(name) || name.size() < 3 || name.compare(name.size() - 3, 3, "_el") != 0)
      continue;
    const int fd = open(("/dev/shm/" + name).c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) continue;  // removed meanwhile
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) out.insert(name);
    close(fd);
  }
  return out;
}

/// A small tmpfs of its own in `dir` (needs root, as the test suite runs; `mounted()` false
/// otherwise), unmounted on destruction, before the directory is removed.
class SmallDisk {
 public:
  SmallDisk(const TempDir& dir, const std::string& size) : path_(dir / "disk") {
    fs::create_directories(path_);
    const std::string command =
        "mount -t tmpfs -o size=" + size + " tmpfs " + path_.string() + " 2>/dev/null";
    mounted_ = std::system(command.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) std::system(("umount " + path_.string()).c_str());
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }
  const fs::path& path() const { return path_; }
  /// Fills the disk to the last block with the file `filler` (removing it frees the space again).
  void fill() const {
    std::ofstream out(path_ / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (out.write(block.data(), block.size())) {
    }
  }
  void free_space() const { fs::remove(path_ / "filler"); }

 private:
  fs::path path_;
  bool mounted_ = false;
};

}  // namespace indisim::test
