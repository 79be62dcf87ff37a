// Hardening against faults and bad input found by probing the product as an outside tester:
// each test reproduces one probe (a configuration the validator must refuse, an output that
// cannot be written, a result store that is damaged, a parent killed mid-run) and checks what
// `indisim` does instead: exit 2 naming the cause before anything starts, exit 1 with a reason,
// or nothing left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// Runs a configuration that must be refused: exit 2 within `within_s` (nothing expanded or
// started), the message parts in stderr, no summary.
void expect_refused(const std::vector<std::string>& arguments,
                    const std::vector<std::string>& message_parts, double within_s = 20) {
  TempDir dir;
  std::vector<std::string> full = arguments;
  full.insert(full.end(), {"--out", (dir / "run").string()});
  const auto started = std::chrono::steady_clock::now();
  const auto run = run_indisim(full, dir.path(), 60);
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(run.exit_code, 2) << run.standard_error;
  EXPECT_LE(took_s, within_s) << "refusing took " << took_s << " s";
  for (const auto& part : message_parts) {
    EXPECT_NE(run.standard_error.find(part), std::string::npos)
        << "'" << part << "' not in: " << run.standard_error.substr(0, 2000);
  }
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
}

std::vector<std::string> run_linear(const std::vector<std::string>& extra) {
  std::vector<std::string> arguments{"run", scenario_path("linear_siso"), "--mode", "inprocess"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

// A control period shorter than the plant's truth grid can represent (3 grid intervals of at
// least 1 ns each) is refused before anything starts, naming the key and the bound.
TEST(Hardening, ControlPeriodBelowTheTruthGridIsRejected) {
  for (const char* period : {"1e-9", "2e-9"}) {
    for (const char* mode : {"processes", "inprocess"}) {
      TempDir dir;
      const auto run =
          run_scenario(scenario_path("linear_siso"), dir / "run",
                       {"--mode", mode, "--set", std::string("controller.period_s=") + period}, 60);
      EXPECT_EQ(run.exit_code, 2) << mode << " " << period << ": " << run.standard_error;
      EXPECT_NE(run.standard_error.find("controller.period_s"), std::string::npos)
          << run.standard_error;
      EXPECT_NE(run.standard_error.find("at least 3 ns"), std::string::npos) << run.standard_error;
      EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
    }
  }
}

// A batch of two short runs of the linear demo in `dir`.
fs::path write_small_batch(const TempDir& dir) {
  const fs::path file = dir / "batch.yaml";
  std::ofstream(file) << "base: " << scenario_path("linear_siso") << "\n"
                      << "set: { duration_s: 0.5 }\n"
                      << "sweep: { controller.K_x: [3, 5] }\n";
  return file;
}

// --resume on a result store that exists but is empty (truncated to 0 bytes), is cut in the
// middle, has a page overwritten, or is no store at all is refused (exit 2, nothing run, naming
// the file) and the file is left as it was, instead of being taken for a new batch, continued
// over missing rows or written into. The damaged stores are made from a real one of two runs.
TEST(Hardening, ResumeOfADamagedOrForeignResultStoreIsRefusedAndLeavesIt) {
  TempDir dir;
  const fs::path batch_file = write_small_batch(dir);
  const auto made = run_indisim({"batch", batch_file.string(), "--out", (dir / "whole").string(),
                                 "--lanes", "1", "--no-plots"},
                                dir.path(), 120);
  ASSERT_EQ(made.exit_code, 0) << made.standard_error;
  const std::string whole = read_text(dir / "whole" / "results.sqlite");
  ASSERT_GE(whole.size(), 4u * 4096) << "a store of several pages";
  // SQLite's pages are 4096 bytes; page 1 holds the schema, so the damage lies beyond it.
  std::string overwritten = whole;
  std::fill_n(overwritten.begin() + 4096, 4096, '\xa5');
  const std::map<std::string, std::string> damaged{
      {"empty", ""},
      {"cut in the middle", whole.substr(0, whole.size() / 2)},
      {"page 2 overwritten", overwritten},
      {"no database", "not a database\n"}};
  for (const auto& [what, content] : damaged) {
    const fs::path out = dir / "out";
    fs::remove_all(out);
    fs::create_directories(out);
    std::ofstream(out / "results.sqlite", std::ios::binary) << content;
    const auto batch = run_indisim(
        {"batch", batch_file.string(), "--out", out.string(), "--resume"}, dir.path(), 120);
    EXPECT_EQ(batch.exit_code, 2) << what << ": " << batch.standard_error;
    EXPECT_NE(batch.standard_error.find("results.sqlite"), std::string::npos)
        << what << ": " << batch.standard_error;
    EXPECT_NE(batch.standard_error.find("is not a result store that can be continued"),
              std::string::npos)
        << what << ": " << batch.standard_error;
    EXPECT_TRUE(read_text(out / "results.sqlite") == content) << what << ": the store was changed";
    EXPECT_FALSE(fs::exists(out / "results.csv")) << what;
  }
}

// A scenario name is a name: a path in it would put the outputs (and the removal of old ones)
// outside out/.
TEST(Hardening, ScenarioNameThatIsAPathIsRejected) {
  for (const char* name : {"name=../../x", "name=/tmp/x", "name=..", "name=a/b"})
    expect_refused(run_linear({"--set", name}), {"name", "not a name"});
}

// A key given twice in one mapping is an error naming it (YAML forbids it; yaml-cpp would let
// the first win silently).
TEST(Hardening, DuplicateKeyIsRejectedWithItsPath) {
  TempDir dir;
  const auto file = dir / "dup.yaml";
  std::ofstream(file) << "include: [" << scenario_path("linear_siso") << "]\n"
                      << "controller:\n  period_s: 0.01\n  period_s: 0.02\n";
  expect_refused({"run", file.string()}, {"controller.period_s", "duplicate"});
}

// A duration that is not a whole number of control periods runs floor(duration / period) steps
// (the trace's definition) and says so in summary.json's warnings.
TEST(Hardening, DurationNotAMultipleOfThePeriodIsRoundedDownWithAWarning) {
  TempDir dir;
  const auto run = run_scenario(scenario_path("linear_siso"), dir / "run",
                                {"--mode", "inprocess", "--set", "duration_s=0.015"}, 60);
  ASSERT_EQ(run.exit_code, 0) << run.standard_error;
  const std::string summary = read_text(dir / "run" / "summary.json");
  EXPECT_EQ(json_raw_field(summary, "steps"), "1");
  EXPECT_NE(summary.find("not a multiple of controller.period_s"), std::string::npos) << summary;
}

// A heartbeat timeout shorter than two heartbeat periods (0.25 s each) would fail every run: it
// is refused, naming the key.
TEST(Hardening, HeartbeatTimeoutBelowTwoHeartbeatsIsRejected) {
  expect_refused(run_linear({"--set", "timeouts.heartbeat_s=0.2"}), {"timeouts.heartbeat_s"});
}

// A pace so slow that one control step outlasts the step timeout would be taken for a stall: it
// is refused, saying the least pace that works.
TEST(Hardening, PaceTooSlowForTheStepTimeoutIsRejected) {
  expect_refused(run_linear({"--pace", "0.001"}), {"--pace", "timeouts.step_s"});
}

// A seed outside the range seeds have in the scenario is refused before anything starts.
TEST(Hardening, SeedOutOfRangeIsRejectedUpFront) {
  expect_refused(run_linear({"--seed", "99999999999999999"}), {"--seed"});
}

// A list where a name is expected, and a directory given as the scenario, are configuration
// errors naming the key or the file (exit 2), not raw library messages.
TEST(Hardening, NonScalarValueOrDirectoryIsAConfigurationError) {
  expect_refused(run_linear({"--set", "sensors.profile=[a]"}), {"sensors.profile"});
  expect_refused(run_linear({"--set", "swaps=[{t_s: 1, to: [x]}]"}), {"swaps[0].to"});
  TempDir dir;
  expect_refused({"run", dir.path().string()}, {"is a directory"});
}

// Ten levels of aliases, each mapping ten keys to the previous (10^10 nodes once expanded), in a
// --set value or in an included file; thirteen files each including the next four times
// (4^12 reads); a file of megabytes: each is refused in seconds, saying which bound it exceeds.
std::string alias_bomb() {
  const auto level = [](int n, const std::string& value) {
    std::string text = "a" + std::to_string(n) + ": &a" + std::to_string(n) + " {";
    for (int i = 0; i < 10; ++i) text += (i ? ", k" : "k") + std::to_string(i) + ": " + value;
    return text + "}";
  };
  std::string text = "{" + level(0, "1");
  for (int n = 1; n <= 10; ++n) text += ", " + level(n, "*a" + std::to_string(n - 1));
  return text + "}";
}

TEST(Hardening, AliasBombInASetValueIsRejected) {
  expect_refused(run_linear({"--set", "plant.F=" + alias_bomb()}), {"plant.F", "aliases"});
}

TEST(Hardening, AliasBombInAnIncludedFileIsRejected) {
  TempDir dir;
  std::ofstream(dir / "bomb.yaml") << "bomb: " << alias_bomb() << "\n";
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << "include: [" << scenario_path("linear_siso") << ", bomb.yaml]\n";
  expect_refused({"run", file.string()}, {"expands to more than"});
}

TEST(Hardening, IncludeFanOutIsBounded) {
  TempDir dir;
  for (int i = 0; i < 13; ++i) {
    std::ofstream out(dir / ("part" + std::to_string(i) + ".yaml"));
    if (i < 12) {
      const std::string next = "part" + std::to_string(i + 1) + ".yaml";
      out << "include: [" << next << ", " << next << ", " << next << ", " << next << "]\n";
    }
    out << "description: part " << i << "\n";
  }
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << "include: [" << scenario_path("linear_siso") << ", part0.yaml]\n";
  expect_refused({"run", file.string()}, {"files included in total"});
}

TEST(Hardening, HugeConfigurationFileIsRejected) {
  TempDir dir;
  {
    std::ofstream out(dir / "huge.yaml");
    out << "description: [";
    for (int i = 0; i < 1'500'000; ++i) out << "1, ";
    out << "1]\n";
  }
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << "include: [" << scenario_path("linear_siso") << ", huge.yaml]\n";
  expect_refused({"run", file.string()}, {"huge.yaml", "larger than"});
}

// The trace of an undisturbed run of the linear demo (processes mode, 1 s), made once.
const std::string& undisturbed_trace() {
  static const std::string trace = [] {
    TempDir dir;
    const auto run = run_scenario(scenario_path("linear_siso"), dir / "run",
                                  {"--mode", "processes", "--set", "duration_s=1"}, 120);
    EXPECT_EQ(run.exit_code, 0) << run.standard_error;
    return read_text(dir / "run" / "trace.csv");
  }();
  return trace;
}

// `indisim run` of the linear demo in processes mode with `extra` options, and its three
// component processes, once the run steps: its trace (written under a temporary name until the
// end) has rows.
struct RunWithChildren {
  RunWithChildren(const fs::path& dir, const std::vector<std::string>& extra)
      : process(arguments(dir, extra), dir) {
    for (const char* name : {"node plant", "node sensors", "node controller"}) {
      children[name] = wait_for_child(process.pid(), name, 20);
    }
    const fs::path trace = dir / "trace.csv.partial";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    std::error_code error;
    while (!(fs::exists(trace) && fs::file_size(trace, error) > 0) && process.running() &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  static std::vector<std::string> arguments(const fs::path& dir,
                                            const std::vector<std::string>& extra) {
    fs::create_directories(dir);
    std::vector<std::string> all{
        "run", scenario_path("linear_siso"), "--out", dir.string(), "--mode", "processes"};
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  }
  bool all_started() const {
    return std::all_of(children.begin(), children.end(),
                       [](const auto& child) { return child.second > 0; });
  }
  /// Sends `signal` to the three components.
  void signal_all(int signal) const {
    for (const auto& [name, pid] : children) kill(pid, signal);
  }
  IndisimProcess process;
  std::map<std::string, pid_t> children;  // "node plant", ...
};

class HungComponent : public ::testing::TestWithParam<const char*> {};

// SIGSTOP of one component (it hangs, and cannot act on a SIGTERM): the run ends failed within
// timeouts.heartbeat_s (2.5 s) + 1 s of the stop, inside the bound timeouts.step_s (3 s) + 1 s,
// exit 1, naming it; no process of the run is left, nor any /dev/shm file without a live owner;
// a SIGCONT sent to it afterwards reaches nothing, and the next run repeats an undisturbed run's
// trace byte for byte.
TEST_P(HungComponent, IsNamedAndKilledAndLeavesNothing) {
  const std::string component = GetParam();
  const std::string& reference = undisturbed_trace();
  const auto shared_before = shared_memory_files();
  TempDir dir;
  RunWithChildren run(dir / "run", {"--set", "duration_s=300"});
  ASSERT_TRUE(run.all_started()) << run.process.standard_error();
  ASSERT_TRUE(run.process.running()) << run.process.standard_error();
  const pid_t hung = run.children.at("node " + component);
  const auto stopped_at = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(hung, SIGSTOP), 0);
  const int exit_code = run.process.wait(30);
  const double ended_after_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped_at).count();
  EXPECT_EQ(exit_code, 1) << run.process.standard_error();
  EXPECT_LE(ended_after_s, 2.5 + 1.0) << "the run ended " << ended_after_s << " s after the stop";
  const std::string summary = read_text(dir / "run" / "summary.json");
  const std::string reason = json_string_field(summary, "reason");
  EXPECT_NE(reason.find(component + (component == "controller" ? ":controller" : "") +
                        " stopped answering"),
            std::string::npos)
      << summary;
  for (const auto& [name, pid] : run.children) {
    EXPECT_FALSE(alive(pid)) << name << " is left";
    if (alive(pid)) kill(pid, SIGKILL);
  }
  const auto leftovers = leftover_shared_memory(shared_before);
  EXPECT_TRUE(leftovers.empty()) << leftovers.size() << " files left in /dev/shm, e.g. "
                                 << *leftovers.begin();
  kill(hung, SIGCONT);
  TempDir next;
  const auto after = run_scenario(scenario_path("linear_siso"), next / "run",
                                  {"--mode", "processes", "--set", "duration_s=1"}, 120);
  ASSERT_EQ(after.exit_code, 0) << after.standard_error;
  EXPECT_TRUE(read_text(next / "run" / "trace.csv") == reference);
}

INSTANTIATE_TEST_SUITE_P(Hardening, HungComponent,
                         ::testing::Values("plant", "sensors", "controller"));

// A cut of contact with every component shorter than timeouts.heartbeat_s (all three SIGSTOPped
// for 3 s, heartbeat timeout 4 s) passes unnoticed: the participant lease outlasts the heartbeat
// timeout, so no match is dropped, reliable delivery repairs what was held up, and the trace is
// byte-identical to an undisturbed run's. (With a lease shorter than the cut, the matches drop and
// the samples sent meanwhile are lost: the run stalls and one component is blamed.) The run is
// 2000 steps of about 120 trace bytes: its trace reaches the disk in 64 KB blocks, so the cut
// comes once the first block is there, and while less than half of the trace is: mid-run.
TEST(Hardening, CutShorterThanTheHeartbeatTimeoutPassesUnnoticed) {
  const std::vector<std::string> options{
      "--set", "duration_s=20", "--set", "timeouts.heartbeat_s=4", "--set", "timeouts.step_s=8"};
  TempDir dir;
  std::vector<std::string> undisturbed{"--mode", "processes"};
  undisturbed.insert(undisturbed.end(), options.begin(), options.end());
  const auto reference =
      run_scenario(scenario_path("linear_siso"), dir / "undisturbed", undisturbed, 120);
  ASSERT_EQ(reference.exit_code, 0) << reference.standard_error;
  const std::string reference_trace = read_text(dir / "undisturbed" / "trace.csv");
  RunWithChildren run(dir / "run", options);
  ASSERT_TRUE(run.all_started()) << run.process.standard_error();
  run.signal_all(SIGSTOP);
  std::error_code error;
  const auto written = fs::file_size(dir / "run" / "trace.csv.partial", error);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  run.signal_all(SIGCONT);
  ASSERT_FALSE(error) << "the run ended before the cut";
  EXPECT_GT(written, 0u) << "the cut came before the run stepped";
  EXPECT_LT(2 * written, reference_trace.size()) << "the cut came late in the run";
  ASSERT_EQ(run.process.wait(60), 0) << run.process.standard_error();
  EXPECT_TRUE(read_text(dir / "run" / "trace.csv") == reference_trace);
}

// A cut of contact with every component longer than timeouts.heartbeat_s (all three SIGSTOPped):
// the run fails naming all three, not the first one silent, and none of them is left.
TEST(Hardening, CutOfEveryComponentNamesThemAll) {
  TempDir dir;
  RunWithChildren run(dir / "run", {"--set", "duration_s=300"});
  ASSERT_TRUE(run.all_started()) << run.process.standard_error();
  ASSERT_TRUE(run.process.running()) << run.process.standard_error();
  run.signal_all(SIGSTOP);
  EXPECT_EQ(run.process.wait(30), 1) << run.process.standard_error();
  const std::string reason = json_string_field(read_text(dir / "run" / "summary.json"), "reason");
  EXPECT_NE(reason.find("contact lost with 3 components: controller:controller, plant, sensors"),
            std::string::npos)
      << reason;
  for (const auto& [name, pid] : run.children) {
    EXPECT_FALSE(alive(pid)) << name << " is left";
    if (alive(pid)) kill(pid, SIGKILL);
  }
}

// Lost packets between the processes (UDP only, shared memory off: Fast DDS's lossy test
// transport dropping 10 % and then 40 % of the DATA, HEARTBEAT and ACKNACK messages each process
// sends): a run of 20 steps completes with a trace byte-identical to the loss-free run's, every
// component took as many frames as in the loss-free run (none twice), and none had a frame out of
// order. Reliable delivery repairs every loss, and lockstep makes the numbers independent of when
// a frame arrives. (At 40 % a step takes about 0.3 s and discovery about 10 s: the timeouts are
// raised so that slowness is not taken for a stall.)
TEST(Hardening, LostPacketsChangeNoNumber) {
  const std::vector<std::string> options{
      "--mode", "processes",           "--set", "duration_s=0.2",
      "--set",  "timeouts.ready_s=60", "--set", "timeouts.step_s=30"};
  TempDir dir;
  const auto reference = run_scenario(scenario_path("linear_siso"), dir / "lossless", options, 120);
  ASSERT_EQ(reference.exit_code, 0) << reference.standard_error;
  const auto reference_counters = lockstep_counters(read_text(dir / "lossless" / "summary.json"));
  for (const char* loss : {"10", "40"}) {
    const fs::path out = dir / (std::string("loss") + loss);
    setenv("INDISIM_TEST_UDP_LOSS_PERCENT", loss, 1);
    const auto run = run_scenario(scenario_path("linear_siso"), out, options, 180);
    unsetenv("INDISIM_TEST_UDP_LOSS_PERCENT");
    ASSERT_EQ(run.exit_code, 0) << loss << " %: " << run.standard_error;
    EXPECT_TRUE(read_text(out / "trace.csv") == read_text(dir / "lossless" / "trace.csv"))
        << loss << " %";
    const auto counters = lockstep_counters(read_text(out / "summary.json"));
    ASSERT_EQ(counters.size(), 4u) << loss << " %";
    for (const auto& [component, counter] : counters) {
      EXPECT_EQ(counter.out_of_order, 0) << loss << " %: " << component;
      EXPECT_EQ(counter.foreign, 0) << loss << " %: " << component;
      EXPECT_EQ(counter.frames_in, reference_counters.at(component).frames_in)
          << loss << " %: " << component;
    }
  }
}

// No output is left empty or cut short behind a completed-looking run: every regular file in
// `dir` (logs aside) is non-empty and no temporary is left.
void expect_no_partial_outputs(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    EXPECT_GT(entry.file_size(), 0u) << entry.path() << " is empty";
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos)
        << entry.path() << " is left";
  }
}

// A trace that does not fit on the disk fails the run when its write fails, long before the run's
// end, with the trace's path and the system's reason; the summary (which fits once the trace is
// removed) says so, and no output is left empty or half-written. Both modes.
TEST(Hardening, TraceThatDoesNotFitFailsTheRunWhenItsWriteFails) {
  for (const char* mode : {"inprocess", "processes"}) {
    TempDir dir;
    SmallDisk disk(dir, "256k");
    if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
    // 30000 rows of about 100 bytes: 3 MB of trace against 256 KB of disk.
    const auto run =
        run_indisim({"run", scenario_path("linear_siso"), "--out", (disk.path() / "run").string(),
                     "--mode", mode, "--set", "duration_s=300"},
                    dir.path(), 120);
    EXPECT_EQ(run.exit_code, 1) << mode << ": " << run.standard_error;
    const std::string summary = read_text(disk.path() / "run" / "summary.json");
    EXPECT_EQ(json_string_field(summary, "status"), "failed") << summary << run.standard_error;
    const std::string reason = json_string_field(summary, "reason");
    EXPECT_NE(reason.find("trace.csv"), std::string::npos) << reason;
    EXPECT_NE(reason.find("No space left on device"), std::string::npos) << reason;
    const auto steps = json_raw_field(summary, "steps");
    EXPECT_LT(std::atoll(steps.c_str()), 30000) << "the failed write was reported at the end";
    expect_no_partial_outputs(disk.path() / "run");
  }
}

// On a full disk the first output (scenario.yaml) cannot be written: exit 1 naming the file and
// the system's reason, before any component starts, and no empty file left.
TEST(Hardening, OutputOnAFullDiskIsExit1WithPathAndReason) {
  TempDir dir;
  SmallDisk disk(dir, "64k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
  fs::create_directories(disk.path() / "run" / "logs");
  disk.fill();
  const auto run = run_indisim({"run", scenario_path("linear_siso"), "--out",
                                (disk.path() / "run").string(), "--mode", "inprocess"},
                               dir.path(), 60);
  EXPECT_EQ(run.exit_code, 1) << run.standard_error;
  EXPECT_NE(run.standard_error.find("scenario.yaml"), std::string::npos) << run.standard_error;
  EXPECT_NE(run.standard_error.find("No space left on device"), std::string::npos)
      << run.standard_error;
  EXPECT_FALSE(fs::exists(disk.path() / "run" / "summary.json"));
  EXPECT_FALSE(fs::exists(disk.path() / "run" / "trace.csv"));
  expect_no_partial_outputs(disk.path() / "run");
}

// The CSV of `indisim analyze` on a full disk: exit 1 naming the file and the system's reason,
// and no CSV, empty or cut short, left behind.
TEST(Hardening, AnalyzeCsvOnAFullDiskIsExit1WithPathAndReason) {
  TempDir dir;
  SmallDisk disk(dir, "64k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
  disk.fill();
  const fs::path csv = disk.path() / "curves.csv";
  const auto run = run_indisim({"analyze", "curves", "--figure", "open-loop", "--points", "2000",
                                "--out", csv.string(), "--no-plot"},
                               dir.path(), 60);
  EXPECT_EQ(run.exit_code, 1) << run.standard_error;
  EXPECT_NE(run.standard_error.find(csv.string()), std::string::npos) << run.standard_error;
  EXPECT_NE(run.standard_error.find("No space left on device"), std::string::npos)
      << run.standard_error;
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(csv.string() + ".partial"));
}

// SIGKILL of the parent `indisim run` (an OOM kill, a CI timeout) three times leaves the Fast DDS
// segments of its processes in /dev/shm (nothing of theirs is alive to remove them); the next
// invocation removes those whose owners are gone before it starts, so after one normal run
// /dev/shm holds no new file without a live owner. Files of other programs running meanwhile are
// held by their owners and do not count.
TEST(Hardening, KilledParentsLeaveNoSharedMemoryAfterTheNextRun) {
  const auto before = shared_memory_files();
  for (int kill_number = 0; kill_number < 3; ++kill_number) {
    TempDir dir;
    fs::create_directories(dir / "run");
    IndisimProcess run({"run", scenario_path("linear_siso"), "--out", (dir / "run").string(),
                        "--mode", "processes", "--set", "duration_s=300"},
                       dir / "run");
    std::vector<pid_t> children;
    for (const char* name : {"node plant", "node sensors", "node controller"}) {
      const pid_t pid = wait_for_child(run.pid(), name, 20);
      ASSERT_GT(pid, 0) << name << " did not start: " << run.standard_error();
      children.push_back(pid);
    }
    // Until the run steps: every participant has created its segments and ports.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (run.standard_output().find("started") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ASSERT_EQ(kill(run.pid(), SIGKILL), 0);
    ASSERT_NE(run.wait(10), -1);
    for (pid_t child : children) {
      for (int i = 0; i < 500 && alive(child); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      ASSERT_FALSE(alive(child)) << "a component outlived its parent";
    }
  }
  EXPECT_FALSE(leftover_shared_memory(before).empty())
      << "the kills left nothing behind: the test shows nothing";
  // The clean-up leaves lock files younger than 2 s (a process of another invocation may be
  // starting); the last kill's are older by the time the next run starts.
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  TempDir dir;
  const auto normal = run_scenario(scenario_path("linear_siso"), dir / "run",
                                   {"--mode", "processes", "--set", "duration_s=1"}, 120);
  ASSERT_EQ(normal.exit_code, 0) << normal.standard_error;
  const auto leftovers = leftover_shared_memory(before);
  std::string names;
  for (const auto& name : leftovers) names += name + " ";
  EXPECT_TRUE(leftovers.empty()) << "left in /dev/shm: " << names;
}

}  // namespace
}  // namespace indisim::test
