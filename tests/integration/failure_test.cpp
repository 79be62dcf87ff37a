// Failure semantics (docs/reference/cli.md, exit status and `indisim run`): when a
// component dies mid-run or never becomes ready, `indisim run` ends within 5 s (wall clock: that
// bound is the contract) with exit 1, status failed and a reason naming the component; SIGINT gives
// exit 130 after a clean shutdown. In every case no component process of the run is left and no new
// /dev/shm file that no live process uses remains (Fast DDS leaves segments behind a killed
// process).
#include <gtest/gtest.h>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kEndBound_s = 5.0;  // s: a run ends this soon after a component died or hung

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A run long enough (300 s simulated, tens of seconds of wall time) that a kill lands in the
// middle.
std::unique_ptr<IndisimProcess> start_long_run(const TempDir& dir,
                                               const std::vector<std::string>& extra = {}) {
  std::vector<std::string> arguments{"run",    scenario_path("linear_siso"),
                                     "--out",  (dir / "run").string(),
                                     "--mode", "processes",
                                     "--set",  "duration_s=300"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  fs::create_directories(dir / "run");
  return std::make_unique<IndisimProcess>(arguments, dir / "run");
}

struct Children {
  std::vector<pid_t> pids;
  bool complete = false;
};

Children wait_for_components(pid_t run) {
  Children children;
  for (const char* name : {"node plant", "node sensors", "node controller"}) {
    const pid_t pid = wait_for_child(run, name, 20);
    if (pid < 0) return children;
    children.pids.push_back(pid);
  }
  children.complete = true;
  return children;
}

// After the run ended: none of its component processes is alive and it left no shared memory
// behind.
void expect_clean_end(const TempDir& dir, const Children& children,
                      const std::set<std::string>& shm_before) {
  for (pid_t pid : children.pids)
    EXPECT_FALSE(alive(pid)) << "component process " << pid << " is left";
  const std::string run_id = json_string_field(read_text(dir / "run" / "summary.json"), "run_id");
  EXPECT_TRUE(processes_of_run(run_id).empty()) << "a process of run " << run_id << " is left";
  const auto leftovers = leftover_shared_memory(shm_before);
  std::string names;
  for (const auto& name : leftovers) names += name + " ";
  EXPECT_TRUE(leftovers.empty()) << "left in /dev/shm: " << names;
}

// SIGKILL of the `indisim node <component>` child in the middle of a run.
void kill_component_mid_run(const std::string& component) {
  TempDir dir;
  const auto shm_before = shared_memory_files();
  auto run = start_long_run(dir);
  const Children children = wait_for_components(run->pid());
  ASSERT_TRUE(children.complete) << "the components did not start";
  // Startup (ready handshake) takes well under 2 s here; the summary's steps > 0 below proves the
  // kill came after the first step.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(run->running()) << run->standard_error();
  const pid_t victim = child_matching(run->pid(), "node " + component);
  ASSERT_GT(victim, 0);
  const auto killed_at = Clock::now();
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  const int exit_code = run->wait(30);
  const double ended_after_s = seconds_since(killed_at);
  EXPECT_EQ(exit_code, 1) << run->standard_error();
  EXPECT_LE(ended_after_s, kEndBound_s) << "the run ended " << ended_after_s << " s after the kill";
  const std::string summary = read_text(dir / "run" / "summary.json");
  EXPECT_EQ(json_string_field(summary, "status"), "failed");
  EXPECT_NE(json_string_field(summary, "reason").find(component), std::string::npos) << summary;
  const long long steps = std::stoll(json_raw_field(summary, "steps"));
  EXPECT_GT(steps, 0) << "the kill came before the first step";
  EXPECT_LT(steps, 30000) << "the run was over before the kill";
  expect_clean_end(dir, children, shm_before);
}

// Killing the plant mid-run fails the run within 5 s, names the plant, and leaves nothing behind.
TEST(Failure, KilledPlantFailsTheRunWithinFiveSecondsAndLeavesNothing) {
  kill_component_mid_run("plant");
}

// Killing the sensor emulator mid-run fails the run within 5 s, names it, and leaves nothing
// behind.
TEST(Failure, KilledSensorsFailTheRunWithinFiveSecondsAndLeaveNothing) {
  kill_component_mid_run("sensors");
}

// Killing the controller mid-run fails the run within 5 s, names it, and leaves nothing behind.
TEST(Failure, KilledControllerFailsTheRunWithinFiveSecondsAndLeavesNothing) {
  kill_component_mid_run("controller");
}

// A controller killed as soon as it is spawned never becomes ready: the run fails within 5 s of the
// kill without a single step, naming the controller.
TEST(Failure, ComponentThatNeverBecomesReadyFailsTheRunWithinFiveSeconds) {
  TempDir dir;
  const auto shm_before = shared_memory_files();
  auto run = start_long_run(dir);
  const pid_t victim = wait_for_child(run->pid(), "node controller", 20);
  ASSERT_GT(victim, 0);
  const auto killed_at = Clock::now();
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  Children children;
  children.pids.push_back(victim);
  for (const char* name : {"node plant", "node sensors"}) {
    if (const pid_t pid = child_matching(run->pid(), name); pid > 0) children.pids.push_back(pid);
  }
  const int exit_code = run->wait(30);
  const double ended_after_s = seconds_since(killed_at);
  EXPECT_EQ(exit_code, 1) << run->standard_error();
  EXPECT_LE(ended_after_s, kEndBound_s);
  const std::string summary = read_text(dir / "run" / "summary.json");
  EXPECT_EQ(json_string_field(summary, "status"), "failed");
  EXPECT_NE(json_string_field(summary, "reason").find("controller"), std::string::npos) << summary;
  EXPECT_EQ(json_raw_field(summary, "steps"), "0");
  expect_clean_end(dir, children, shm_before);
}

// SIGINT (Ctrl-C) to `indisim run` mid-run: exit 130 within 5 s after a clean shutdown that still
// writes the summary, and no component process or shared memory of the run is left.
TEST(Failure, InterruptEndsTheRunWithExit130AndLeavesNothing) {
  TempDir dir;
  const auto shm_before = shared_memory_files();
  auto run = start_long_run(dir);
  const Children children = wait_for_components(run->pid());
  ASSERT_TRUE(children.complete);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(run->running());
  const auto interrupted_at = Clock::now();
  ASSERT_EQ(kill(run->pid(), SIGINT), 0);
  const int exit_code = run->wait(30);
  EXPECT_EQ(exit_code, 130) << run->standard_error();
  EXPECT_LE(seconds_since(interrupted_at), kEndBound_s);
  const std::string summary = read_text(dir / "run" / "summary.json");
  EXPECT_EQ(json_string_field(summary, "status"), "failed");
  EXPECT_NE(json_string_field(summary, "reason").find("interrupt"), std::string::npos) << summary;
  expect_clean_end(dir, children, shm_before);
}

// --pace 1 holds the run to real time and "changes no number" (docs/reference/cli.md): a paced 3 s
// run completes with the same trace as the unpaced one.
TEST(Failure, PacedRunCompletesWithTheUnpacedTrace) {
  TempDir dir;
  const std::vector<std::string> common{"--set", "duration_s=3"};
  const auto fast = run_scenario(scenario_path("linear_siso"), dir / "fast", common);
  ASSERT_EQ(fast.exit_code, 0) << fast.standard_output;
  auto paced_arguments = common;
  paced_arguments.insert(paced_arguments.end(), {"--pace", "1"});
  const auto paced = run_scenario(scenario_path("linear_siso"), dir / "paced", paced_arguments);
  EXPECT_EQ(paced.exit_code, 0) << paced.standard_output;
  EXPECT_TRUE(read_text(dir / "paced" / "trace.csv") == read_text(dir / "fast" / "trace.csv"));
}

}  // namespace
}  // namespace indisim::test
