// `indisim batch FILE --slurm --submit` on a real single-node Slurm cluster: munged, slurmctld and
// slurmd started by the test with a generated slurm.conf (one node, 2 CPUs) in a temporary
// directory and stopped at the end. The job array's two tasks run at once on the node, the merge
// runs as the dependent job, and the merged rows equal a single-host batch of the same file.
// Skipped, saying why, only where the daemons cannot start: not root, or the Debian packages
// slurm-wlm and munge (scripts/bootstrap) missing.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <regex>

#include "batch_helpers.hpp"

namespace indisim::test {
namespace {

// The standard output of a shell command.
std::string shell_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[512];
  while (const auto n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  pclose(pipe);
  return out;
}

std::string find_program(const std::string& name) {
  for (const char* dir : {"/usr/sbin", "/usr/bin", "/usr/local/sbin", "/usr/local/bin"}) {
    const fs::path path = fs::path(dir) / name;
    if (access(path.c_str(), X_OK) == 0) return path.string();
  }
  return {};
}

// A daemon in the foreground as a child of the test, its output in `log`.out and `log`.err;
// SIGTERM, then SIGKILL after 10 s, on destruction.
class Daemon {
 public:
  Daemon(const std::vector<std::string>& command, const fs::path& log)
      : pid_(spawn_logged(command, log.string() + ".out", log.string() + ".err")) {}
  ~Daemon() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    for (int i = 0; i < 1000; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

 private:
  pid_t pid_ = -1;
};

// A one-node cluster in `dir`: munge key and socket, slurm.conf, state and spool directories.
// Its own ports (from this process id, so two checkouts testing at once do not meet) and
// SLURM_CONF in this process's environment, which the indisim and sbatch children inherit.
class SingleNodeCluster {
 public:
  explicit SingleNodeCluster(const fs::path& dir) : dir_(dir) {
    if (geteuid() != 0) {
      skip_reason_ = "not root: munged, slurmctld and slurmd run as root in this test";
      return;
    }
    for (const char* program :
         {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel"}) {
      programs_[program] = find_program(program);
      if (programs_[program].empty()) {
        skip_reason_ = std::string(program) +
                       " is not installed (scripts/bootstrap installs the Debian packages "
                       "slurm-wlm and munge)";
        return;
      }
    }
    for (const char* sub : {"state", "spool", "log"}) fs::create_directories(dir_ / sub);
    {
      std::ifstream random("/dev/urandom", std::ios::binary);
      std::string key(1024, '\0');
      random.read(key.data(), static_cast<std::streamsize>(key.size()));
      std::ofstream(dir_ / "munge.key", std::ios::binary) << key;
    }
    fs::permissions(dir_ / "munge.key", fs::perms::owner_read, fs::perm_options::replace);
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    const std::string node = std::string(host).substr(0, std::string(host).find('.'));
    const int port = 16800 + 2 * (getpid() % 40);
    const std::string d = dir_.string();
    std::ofstream(dir_ / "slurm.conf")
        << "ClusterName=indisimtest\nSlurmctldHost=" << node << "(127.0.0.1)\n"
        << "SlurmUser=root\nSlurmdUser=root\n"
        << "SlurmctldPort=" << port << "\nSlurmdPort=" << port + 1 << "\n"
        << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << d << "/munge.socket\n"
        << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
        << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
        << "SlurmctldLogFile=" << d << "/log/slurmctld.log\nSlurmdLogFile=" << d
        << "/log/slurmd.log\n"
        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
        << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
        << "SchedulerType=sched/backfill\nMpiDefault=none\nReturnToService=2\n"
        << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
        << "NodeName=" << node << " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
        << "PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
    setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
    munged_ = std::make_unique<Daemon>(
        std::vector<std::string>{
            programs_["munged"], "-F", "-f", "--socket=" + d + "/munge.socket",
            "--key-file=" + d + "/munge.key", "--log-file=" + d + "/log/munged.log",
            "--pid-file=" + d + "/munged.pid", "--seed-file=" + d + "/munged.seed"},
        dir_ / "log" / "munged");
    wait_until([&] { return fs::exists(dir_ / "munge.socket"); }, 10);
    slurmctld_ = std::make_unique<Daemon>(
        std::vector<std::string>{programs_["slurmctld"], "-D", "-c", "-f", d + "/slurm.conf"},
        dir_ / "log" / "slurmctld");
    slurmd_ = std::make_unique<Daemon>(
        std::vector<std::string>{programs_["slurmd"], "-D", "-c", "-f", d + "/slurm.conf"},
        dir_ / "log" / "slurmd");
  }
  ~SingleNodeCluster() {
    if (slurmctld_) {
      std::system((programs_["scancel"] + " --quiet --user=root > /dev/null 2>&1").c_str());
      wait_until([&] { return squeue("").empty(); }, 10);
    }
    slurmd_.reset();
    slurmctld_.reset();
    munged_.reset();
    unsetenv("SLURM_CONF");
  }
  SingleNodeCluster(const SingleNodeCluster&) = delete;
  SingleNodeCluster& operator=(const SingleNodeCluster&) = delete;

  /// Why the cluster cannot start here; empty when it was started.
  const std::string& skip_reason() const { return skip_reason_; }
  /// True once the node is idle (the daemons talk to each other).
  bool ready(double timeout_s) {
    return wait_until(
        [&] { return shell_output(programs_["sinfo"] + " -h -o %t").rfind("idle", 0) == 0; },
        timeout_s);
  }
  /// squeue's job ids of `jobs` (comma-separated; all when empty) still pending or running.
  std::string squeue(const std::string& jobs) {
    return shell_output(programs_["squeue"] + " -h -o %i" + (jobs.empty() ? "" : " -j " + jobs));
  }
  std::string logs() const {
    std::string out;
    for (const char* name :
         {"munged.err", "slurmctld.err", "slurmctld.log", "slurmd.err", "slurmd.log"})
      out += std::string("--- ") + name + "\n" + read_text(dir_ / "log" / name);
    return out;
  }

 private:
  fs::path dir_;
  std::string skip_reason_;
  std::map<std::string, std::string> programs_;
  std::unique_ptr<Daemon> munged_, slurmctld_, slurmd_;
};

// The time of the first and the last line of a spdlog file ("[2026-12-18 10:02:06.917] ..."), in
// seconds since the epoch.
std::pair<double, double> log_span(const fs::path& file) {
  std::ifstream in(file);
  std::vector<double> times;
  const std::regex stamp(R"(^\[(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d)\.(\d{3})\])");
  for (std::string line; std::getline(in, line);) {
    std::smatch match;
    if (!std::regex_search(line, match, stamp)) continue;
    std::tm tm{};
    std::istringstream(match[1].str()) >> std::get_time(&tm, "%Y-%m-%d %H:%M:%S");
    times.push_back(static_cast<double>(timegm(&tm)) + std::stod(match[2].str()) / 1000);
  }
  if (times.empty()) return {0, -1};
  return {times.front(), times.back()};
}

// Two array tasks (one CPU each on the 2-CPU node) run their shards at the same time, the merge job
// follows them, and the merged rows equal the single-host batch's row for row.
TEST(SlurmCluster, JobArrayOnOneNodeMergesToTheSingleHostRows) {
  TempDir dir;
  const auto started = std::chrono::steady_clock::now();
  SingleNodeCluster cluster(dir / "cluster");
  if (!cluster.skip_reason().empty()) GTEST_SKIP() << cluster.skip_reason();
  ASSERT_TRUE(cluster.ready(60)) << "the Slurm daemons did not bring the node up\n"
                                 << cluster.logs();
  const double cluster_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const auto file = write_batch(dir.path(), 2, 2.0);  // 10 runs
  const auto single =
      run_batch(file, dir / "single", {"--lanes", "1", "--domain", std::to_string(own_domain())},
                dir / "log_single");
  ASSERT_EQ(single.exit_code, 0) << single.standard_error;
  const auto reference = stable_rows(dir / "single" / "results.csv");
  ASSERT_EQ(reference.size(), 10u);

  const auto submitted_at = std::chrono::steady_clock::now();
  const fs::path out = dir / "cluster_out";
  const auto submitted = run_batch(file, out,
                                   {"--slurm", "--shards", "2", "--submit", "--sbatch-args",
                                    "--cpus-per-task=1", "--domain", std::to_string(own_domain())},
                                   dir / "log_submit", 60);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.standard_output << submitted.standard_error;
  std::smatch array, merge;
  ASSERT_TRUE(
      std::regex_search(submitted.standard_output, array, std::regex("submitted job array (\\d+)")))
      << submitted.standard_output;
  ASSERT_TRUE(
      std::regex_search(submitted.standard_output, merge, std::regex("submitted merge job (\\d+)")))
      << submitted.standard_output;
  const std::string jobs = array[1].str() + "," + merge[1].str();
  ASSERT_TRUE(wait_until([&] { return cluster.squeue(jobs).empty(); }, 300))
      << "the jobs did not end: " << cluster.squeue(jobs) << "\n"
      << cluster.logs();
  const double jobs_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - submitted_at).count();

  const std::string merge_log =
      read_text(out / "logs" / ("slurm-merge-" + merge[1].str() + ".out"));
  EXPECT_NE(merge_log.find("10 of 10 runs have a row"), std::string::npos) << merge_log;
  EXPECT_EQ(stable_rows(out / "results.csv"), reference)
      << read_text(out / "logs" / ("slurm-" + array[1].str() + "_0.out"))
      << read_text(out / "logs" / ("slurm-" + array[1].str() + "_1.out"));

  // The two tasks overlapped in time on the one node: their samples stayed apart while both ran.
  const auto [start0, end0] = log_span(out / "shards" / "0" / "logs" / "batch.log");
  const auto [start1, end1] = log_span(out / "shards" / "1" / "logs" / "batch.log");
  EXPECT_TRUE(start0 < end1 && start1 < end0)
      << "task 0 ran [" << start0 << ", " << end0 << "], task 1 [" << start1 << ", " << end1 << "]";
  std::printf("cluster up in %.1f s; array of 2 tasks and merge done %.1f s after submission\n",
              cluster_s, jobs_s);
}

}  // namespace
}  // namespace indisim::test
