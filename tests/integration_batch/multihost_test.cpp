// Batches over several hosts, on one machine: worker hosts are network namespaces joined to the
// batch's namespace by veth pairs (no default route), found through initial peers or a Fast DDS
// discovery server; their lanes give exactly the rows of the same batch on one host.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>
#include <cstdlib>

#include "batch_helpers.hpp"

namespace indisim::test {
namespace {

int shell(const std::string& command) {
  return std::system((command + " > /dev/null 2>&1").c_str());
}

// A hub namespace (the batch host) and `workers` worker namespaces, worker k joined to the hub by a
// veth pair on 10.213.k.0/24 (hub .1, worker .2). Names carry the pid; the destructor kills what
// runs inside them and deletes them, also after a failed assertion.
class Hosts {
 public:
  explicit Hosts(int workers) : tag_(std::to_string(getpid())) {
    if (geteuid() != 0 || shell("command -v ip") != 0) {
      skip_reason_ = "needs root and the ip command (iproute2) to make network namespaces";
      return;
    }
    names_.push_back("ixh" + tag_);
    for (int k = 0; k < workers; ++k) names_.push_back("ixw" + tag_ + "-" + std::to_string(k));
    for (const auto& name : names_) {
      if (shell("ip netns add " + name) != 0) {
        skip_reason_ = "cannot create network namespace " + name + " (ip netns add)";
        return;
      }
      created_.push_back(name);
      shell("ip -n " + name + " link set lo up");
    }
    for (int k = 0; k < workers; ++k) {
      const std::string hub_end = "ixh" + tag_ + "v" + std::to_string(k);
      const std::string worker_end = "ixw" + tag_ + "v" + std::to_string(k);
      const bool ok =
          shell("ip link add " + hub_end + " type veth peer name " + worker_end) == 0 &&
          shell("ip link set " + hub_end + " netns " + hub()) == 0 &&
          shell("ip link set " + worker_end + " netns " + worker(k)) == 0 &&
          shell("ip -n " + hub() + " addr add " + hub_address(k) + "/24 dev " + hub_end) == 0 &&
          shell("ip -n " + worker(k) + " addr add " + worker_address(k) + "/24 dev " +
                worker_end) == 0 &&
          shell("ip -n " + hub() + " link set " + hub_end + " up") == 0 &&
          shell("ip -n " + worker(k) + " link set " + worker_end + " up") == 0;
      if (!ok) {
        skip_reason_ = "cannot join the namespaces with a veth pair";
        return;
      }
    }
  }
  ~Hosts() {
    for (const auto& name : created_) {
      shell("ip netns pids " + name + " | xargs -r kill -9");
      shell("ip netns del " + name);
    }
  }
  Hosts(const Hosts&) = delete;
  Hosts& operator=(const Hosts&) = delete;

  const std::string& skip_reason() const { return skip_reason_; }
  const std::string& hub() const { return names_.front(); }
  const std::string& worker(int k) const { return names_.at(k + 1); }
  static std::string hub_address(int k) { return "10.213." + std::to_string(k) + ".1"; }
  static std::string worker_address(int k) { return "10.213." + std::to_string(k) + ".2"; }

 private:
  std::string tag_;
  std::vector<std::string> names_;
  std::vector<std::string> created_;
  std::string skip_reason_;
};

// While alive, this thread (and the processes it starts) is in network namespace `name`.
class InNamespace {
 public:
  explicit InNamespace(const std::string& name) : home_(open("/proc/self/ns/net", O_RDONLY)) {
    const int target = open(("/var/run/netns/" + name).c_str(), O_RDONLY);
    if (target < 0 || setns(target, CLONE_NEWNET) != 0)
      throw std::runtime_error("cannot enter network namespace " + name);
    close(target);
  }
  ~InNamespace() {
    setns(home_, CLONE_NEWNET);
    close(home_);
  }
  InNamespace(const InNamespace&) = delete;
  InNamespace& operator=(const InNamespace&) = delete;

 private:
  int home_;
};

// Namespaces on one machine share /dev/shm, through which Fast DDS discovers participants even
// without initial peers or a discovery server (README); a worker started with this launcher gets a
// /dev/shm of its own (a mount namespace with a fresh tmpfs), so it is found only the way a worker
// on another machine is. (The samples cross the veth pair over UDP either way: about 1.8 MB per
// worker in the batch below.)
const std::vector<std::string> kOwnSharedMemory{
    "/usr/bin/unshare", "--mount", "--",
    "/bin/sh",          "-c",      "mount -t tmpfs tmpfs /dev/shm && exec \"$0\" \"$@\""};

std::unique_ptr<IndisimProcess> start_worker(const Hosts& hosts, int k, const fs::path& dir,
                                             const std::vector<std::string>& discovery,
                                             const std::vector<std::string>& launcher = {}) {
  const fs::path log = dir / ("worker" + std::to_string(k));
  fs::create_directories(log);
  std::vector<std::string> arguments{"node",      "worker",    "--lanes",
                                     "1",         "--domain",  std::to_string(own_domain()),
                                     "--log-dir", log.string()};
  arguments.insert(arguments.end(), discovery.begin(), discovery.end());
  InNamespace inside(hosts.worker(k));
  return std::make_unique<IndisimProcess>(arguments, log, launcher);
}

Completed run_hub_batch(const Hosts& hosts, const fs::path& file, const fs::path& out,
                        std::vector<std::string> extra, const fs::path& log,
                        double timeout_s = 300) {
  extra.insert(extra.end(), {"--domain", std::to_string(own_domain())});
  InNamespace inside(hosts.hub());
  return run_batch(file, out, extra, log, timeout_s);
}

// SIGINT ends a worker cleanly (exit 130) after it stopped its lanes' processes.
int stop_worker(IndisimProcess& worker) {
  kill(worker.pid(), SIGINT);
  return worker.wait(15);
}

// The rows of the batch on this host alone (2 local lanes).
std::map<std::string, Row> single_host_rows(const fs::path& file, const fs::path& dir) {
  const auto result = run_batch(file, dir / "single", {"--lanes", "2"}, dir / "log_single");
  EXPECT_EQ(result.exit_code, 0) << result.standard_error;
  return stable_rows(dir / "single" / "results.csv");
}

// Two workers, each in its own namespace with its own /dev/shm and each knowing only the hub's
// address, serve every lane of a batch in the hub namespace (--lanes 0), four runs per lane in one
// sample per hop: the rows equal those of one host at one run per lane.
TEST(MultiHost, WorkersFoundThroughInitialPeersGiveTheRowsOfOneHost) {
  Hosts hosts(2);
  if (!hosts.skip_reason().empty()) GTEST_SKIP() << hosts.skip_reason();
  if (shell("/usr/bin/unshare --mount -- /bin/sh -c 'mount -t tmpfs tmpfs /dev/shm'") != 0)
    GTEST_SKIP() << "needs unshare (util-linux) and mount to give a worker its own /dev/shm";
  TempDir dir;
  const auto file = write_batch(dir.path(), 2, 2.0);  // 10 runs
  const auto expected = single_host_rows(file, dir.path());
  ASSERT_EQ(expected.size(), 10u);
  std::vector<std::unique_ptr<IndisimProcess>> workers;
  for (int k = 0; k < 2; ++k) {
    workers.push_back(
        start_worker(hosts, k, dir.path(), {"--peers", Hosts::hub_address(k)}, kOwnSharedMemory));
  }
  const auto result =
      run_hub_batch(hosts, file, dir / "multi",
                    {"--lanes", "0", "--workers", "2", "--runs-per-lane", "4", "--peers",
                     Hosts::worker_address(0) + "," + Hosts::worker_address(1)},
                    dir / "log_multi");
  ASSERT_EQ(result.exit_code, 0) << result.standard_error << result.standard_output;
  const auto rows = stable_rows(dir / "multi" / "results.csv");
  EXPECT_EQ(rows, expected);
  for (const auto& [run_id, row] : rows) EXPECT_EQ(row.at("status"), "completed") << run_id;
  // Both workers ran lanes: each has component logs.
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(fs::exists(dir / ("worker" + std::to_string(k)) / "lane0-plant.log")) << k;
    EXPECT_EQ(stop_worker(*workers[k]), 130) << k;
  }
}

// A worker and a batch that know only a Fast DDS discovery server (in the hub namespace) find each
// other through it and give the rows of one host.
TEST(MultiHost, WorkerFoundThroughDiscoveryServerGivesTheRowsOfOneHost) {
  Hosts hosts(1);
  if (!hosts.skip_reason().empty()) GTEST_SKIP() << hosts.skip_reason();
  if (shell("command -v fastdds") != 0) GTEST_SKIP() << "needs fastdds (package fastdds-tools)";
  TempDir dir;
  const auto file = write_batch(dir.path(), 2, 2.0);
  const auto expected = single_host_rows(file, dir.path());
  ASSERT_EQ(expected.size(), 10u);
  const std::string server = Hosts::hub_address(0) + ":11811";
  // The server runs in the hub namespace until the namespace's processes are killed.
  ASSERT_EQ(std::system(("ip netns exec " + hosts.hub() + " fastdds discovery -i 0 -l " +
                         Hosts::hub_address(0) + " -p 11811 > " + (dir / "server.log").string() +
                         " 2>&1 &")
                            .c_str()),
            0);
  const auto worker = start_worker(hosts, 0, dir.path(), {"--discovery-server", server});
  const auto result = run_hub_batch(
      hosts, file, dir / "multi", {"--lanes", "1", "--workers", "1", "--discovery-server", server},
      dir / "log_multi");
  ASSERT_EQ(result.exit_code, 0) << result.standard_error << result.standard_output;
  EXPECT_EQ(stable_rows(dir / "multi" / "results.csv"), expected);
  EXPECT_TRUE(fs::exists(dir / "worker0" / "lane0-plant.log")) << "the worker ran a lane";
  EXPECT_EQ(stop_worker(*worker), 130);
}

// A remote lane's plant killed mid-run fails that run with the plant's death as reason; the worker
// killed later fails the run it held; the local lane completes the rest, so every run has its row
// and the batch exits 0.
TEST(MultiHost, DeadRemoteComponentOrWorkerFailsOnlyItsRun) {
  Hosts hosts(1);
  if (!hosts.skip_reason().empty()) GTEST_SKIP() << hosts.skip_reason();
  TempDir dir;
  const auto file = write_batch(dir.path(), 4, 40.0);  // 20 runs of 4000 steps
  auto worker = start_worker(hosts, 0, dir.path(), {"--peers", Hosts::hub_address(0)});
  const fs::path out = dir / "out";
  fs::create_directories(dir / "log");
  std::unique_ptr<IndisimProcess> batch;
  {
    InNamespace inside(hosts.hub());
    batch = std::make_unique<IndisimProcess>(
        std::vector<std::string>{"batch", file.string(), "--out", out.string(), "--lanes", "1",
                                 "--workers", "1", "--peers", Hosts::worker_address(0), "--domain",
                                 std::to_string(own_domain())},
        dir / "log");
  }
  auto wait_rows = [&](std::size_t count) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (stored_rows(out) < count && batch->running() &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  wait_rows(2);
  const pid_t plant = child_matching(worker->pid(), "node plant");
  ASSERT_GT(plant, 0);
  kill(plant, SIGKILL);
  wait_rows(6);
  ASSERT_TRUE(batch->running());
  kill(worker->pid(), SIGKILL);
  ASSERT_EQ(batch->wait(300), 0) << batch->standard_error();
  const auto rows = stable_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 20u);
  // The worker's silence (2 s) or its components' heartbeats (2.5 s) end the run it held: either
  // reason says "stopped answering".
  int plant_deaths = 0, worker_losses = 0;
  for (const auto& [run_id, row] : rows) {
    if (row.at("status") == "completed") continue;
    const std::string& reason = row.at("reason");
    plant_deaths += reason.find("plant process died") != std::string::npos;
    worker_losses += reason.find("stopped answering") != std::string::npos;
  }
  EXPECT_EQ(plant_deaths, 1);
  EXPECT_GE(worker_losses, 1);
  EXPECT_LE(worker_losses, 2) << "only the runs that entered the dead worker's lane fail";
  EXPECT_GE(rows.size() - plant_deaths - worker_losses, 16u);
}

// Bad discovery values exit 2 with the reason, before anything runs.
TEST(MultiHost, BadDiscoveryValuesExitTwo) {
  TempDir dir;
  const auto file = write_batch(dir.path(), 1, 2.0);
  const std::vector<std::vector<std::string>> cases{{"--peers", "10.0.0.300"},
                                                    {"--peers", "10.0.0.1,"},
                                                    {"--discovery-server", "10.0.0.1"},
                                                    {"--discovery-server", "10.0.0.1:70000"},
                                                    {"--lanes", "0"}};
  for (const auto& extra : cases) {
    const auto result = run_batch(file, dir / "out", extra, dir / "log", 60);
    EXPECT_EQ(result.exit_code, 2) << extra[0] << " " << extra[1];
    EXPECT_FALSE(result.standard_error.empty());
    EXPECT_FALSE(batch::ResultStore::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace indisim::test
