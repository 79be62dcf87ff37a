// Batches over several hosts, on one machine: worker hosts are network namespaces joined to the
// batch's namespace by veth pairs (no default route), found through initial peers or a Fast DDS
// discovery server; their lanes give exactly the rows of the same batch on one host.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>
#include <cstdio>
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
  /// Takes the hub's end of worker k's veth pair down (both directions cut) or up again.
  bool set_link(int k, bool up) const {
    return shell("ip -n " + hub() + " link set ixh" + tag_ + "v" + std::to_string(k) +
                 (up ? " up" : " down")) == 0;
  }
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

// Why kOwnSharedMemory cannot work here ("" when it can).
std::string why_no_own_shared_memory() {
  return shell("/usr/bin/unshare --mount -- /bin/sh -c 'mount -t tmpfs tmpfs /dev/shm'") == 0
             ? ""
             : "needs unshare (util-linux) and mount to give a worker its own /dev/shm";
}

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

// Workers 0 to count - 1, each with a /dev/shm of its own and knowing only the hub's address.
std::vector<std::unique_ptr<IndisimProcess>> start_isolated_workers(const Hosts& hosts, int count,
                                                                    const fs::path& dir) {
  std::vector<std::unique_ptr<IndisimProcess>> workers;
  for (int k = 0; k < count; ++k) {
    workers.push_back(
        start_worker(hosts, k, dir, {"--peers", Hosts::hub_address(k)}, kOwnSharedMemory));
  }
  return workers;
}

Completed run_hub_batch(const Hosts& hosts, const fs::path& file, const fs::path& out,
                        std::vector<std::string> extra, const fs::path& log,
                        double timeout_s = 300) {
  extra.insert(extra.end(), {"--domain", std::to_string(own_domain())});
  InNamespace inside(hosts.hub());
  return run_batch(file, out, extra, log, timeout_s);
}

// `indisim batch ARGS... --domain D` started in the hub namespace, its output in `log`.
std::unique_ptr<IndisimProcess> start_hub_batch(const Hosts& hosts,
                                                std::vector<std::string> arguments,
                                                const fs::path& log) {
  arguments.insert(arguments.begin(), "batch");
  // The report's tables only: its plots cost about a second and a half of CPU per batch.
  arguments.insert(arguments.end(), {"--domain", std::to_string(own_domain()), "--no-plots"});
  fs::create_directories(log);
  InNamespace inside(hosts.hub());
  return std::make_unique<IndisimProcess>(arguments, log);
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
  if (const auto why = why_no_own_shared_memory(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir;
  const auto file = write_batch(dir.path(), 2, 2.0);  // 10 runs
  const auto expected = single_host_rows(file, dir.path());
  ASSERT_EQ(expected.size(), 10u);
  const auto workers = start_isolated_workers(hosts, 2, dir.path());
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
  const auto batch = start_hub_batch(hosts,
                                     {file.string(), "--out", out.string(), "--lanes", "1",
                                      "--workers", "1", "--peers", Hosts::worker_address(0)},
                                     dir / "log");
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

// The id a worker printed when it started ("worker 1a2b3c4d on HOST offers ..."), "" before.
std::string worker_id(const IndisimProcess& worker) {
  const std::string log = worker.standard_output() + worker.standard_error();
  const auto at = log.find("worker ");
  return at == std::string::npos ? "" : log.substr(at + 7, 8);
}

// Stored rows of runs that did not complete.
std::size_t failed_stored(const fs::path& out) {
  if (!batch::ResultStore::exists(out)) return 0;
  const auto rows = batch::ResultStore(out).rows();
  return static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const auto& row) {
    return row.status != orchestrator::RunStatus::completed;
  }));
}

// A batch over two workers with a lane each (timeouts.heartbeat_s 1.5 s, each worker with its own
// /dev/shm, so the veth pair carries all its traffic): a partition of worker 0's link for 0.5 s,
// shorter than every timeout, passes unnoticed; one of worker 1's link for 3 s, longer than the
// heartbeat timeout and the 2 s after which a silent worker is gone, fails the run that worker
// held and no other, with a reason naming the worker and the lost contact. Worker 0 completes every
// other run, each row equal to the single-host batch's, and the batch exits 0 (every run has its
// row). Both workers outlive the batch: the cut one stopped its lane when the batch fell silent.
TEST(MultiHost, PartitionShorterThanTheTimeoutsPassesAndALongerOneFailsOnlyTheRunInFlight) {
  Hosts hosts(2);
  if (!hosts.skip_reason().empty()) GTEST_SKIP() << hosts.skip_reason();
  if (const auto why = why_no_own_shared_memory(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir;
  // ready_s: a fresh lane's processes may take longer than the default 4 s on a loaded machine.
  const auto file = write_batch(dir.path(), 4, 2.0,
                                "timeouts.heartbeat_s: 1.5, timeouts.ready_s: 30");  // 20 runs
  const auto expected = single_host_rows(file, dir.path());
  ASSERT_EQ(expected.size(), 20u);
  const auto workers = start_isolated_workers(hosts, 2, dir.path());
  const fs::path out = dir / "out";
  const auto batch =
      start_hub_batch(hosts,
                      {file.string(), "--out", out.string(), "--lanes", "0", "--workers", "2",
                       "--peers", Hosts::worker_address(0) + "," + Hosts::worker_address(1)},
                      dir / "log");
  const auto rows_reach = [&](std::size_t count) {
    return wait_until([&] { return stored_rows(out) >= count || !batch->running(); }, 120);
  };
  ASSERT_TRUE(rows_reach(2));
  ASSERT_TRUE(hosts.set_link(0, false));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_TRUE(hosts.set_link(0, true));
  ASSERT_TRUE(rows_reach(8));
  ASSERT_TRUE(batch->running()) << "the batch ended before the long partition";
  EXPECT_EQ(failed_stored(out), 0u) << "the short partition failed a run";
  const auto cut = std::chrono::steady_clock::now();
  ASSERT_TRUE(hosts.set_link(1, false));
  // Reported, not asserted (docs/reliability.md): from the cut to the failed run's row.
  const bool detected = wait_until([&] { return failed_stored(out) > 0; }, 10);
  std::printf("partition of worker 1 detected after %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - cut).count());
  std::this_thread::sleep_until(cut + std::chrono::seconds(3));
  ASSERT_TRUE(hosts.set_link(1, true));
  EXPECT_TRUE(detected);
  ASSERT_EQ(batch->wait(300), 0) << batch->standard_error();

  const auto rows = stable_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 20u);
  const std::string cut_worker = worker_id(*workers[1]);
  ASSERT_EQ(cut_worker.size(), 8u) << workers[1]->standard_output();
  int failed = 0;
  for (const auto& [run_id, row] : rows) {
    if (row.at("status") == "completed") {
      for (const auto& [column, value] : expected.at(run_id))
        EXPECT_EQ(row.at(column), value) << "run " << run_id << " " << column;
      continue;
    }
    ++failed;
    const std::string& reason = row.at("reason");
    std::printf("run %s failed: %s\n", run_id.c_str(), reason.c_str());
    EXPECT_NE(reason.find(cut_worker), std::string::npos) << "names the cut worker: " << reason;
    EXPECT_TRUE(reason.find("contact lost") != std::string::npos ||
                reason.find("stopped answering") != std::string::npos)
        << reason;
  }
  EXPECT_EQ(failed, 1) << "only the run in flight on the cut worker fails";
  for (int k = 0; k < 2; ++k) EXPECT_EQ(stop_worker(*workers[k]), 130) << k;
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
