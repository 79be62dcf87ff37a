#include "orchestrator/cli/python_script.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/data_files.hpp"

extern char** environ;

namespace indisim::cli {
namespace {

// Runs argv without a shell; returns the exit status, or -1 when it could not be started.
// `quiet` sends the child's stderr to /dev/null (for probes whose failure is expected).
int run_process(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> pointers;
  for (const std::string& arg : argv) pointers.push_back(const_cast<char*>(arg.c_str()));
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, pointers[0], &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace

std::string script_path(const std::string& name) {
  return data_file("scripts/" + name).string();
}

std::optional<int> run_matplotlib_script(const std::string& python, const std::string& script,
                                         const std::vector<std::string>& arguments) {
  const std::vector<std::string> candidates =
      python.empty() ? std::vector<std::string>{"python3", "/usr/bin/python3"}
                     : std::vector<std::string>{python};
  for (const std::string& interpreter : candidates) {
    if (run_process({interpreter, "-c", "import matplotlib"}, true) != 0) continue;
    std::vector<std::string> argv{interpreter, script};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    return run_process(argv, false);
  }
  return std::nullopt;
}

}  // namespace indisim::cli
