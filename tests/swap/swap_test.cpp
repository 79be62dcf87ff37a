// Live controller swap and hot-plug on the seed 002 missile: INDI and the incremental PI
// of seed 002 eqs. (43)-(44) are the same controller, so any sequence of swaps between them must
// leave the pitch-rate trace unchanged; a swap to a differently tuned controller must change it
// only from the swap step on.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kBinary = INDISIM_BINARY;
const std::string kScenario =
    std::string(INDISIM_CONFIG_DIR) + "/scenarios/missile_pitch_rate.yaml";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("indisim_swap_test_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int run_indisim(const std::string& arguments) {
  const int status = std::system((kBinary + " " + arguments + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The column named `name` of trace.csv as numbers.
std::vector<double> column(const fs::path& trace, const std::string& name) {
  const auto lines = lines_of(trace);
  std::vector<std::string> header;
  std::stringstream first(lines.at(0));
  for (std::string cell; std::getline(first, cell, ',');) header.push_back(cell);
  const auto index = std::find(header.begin(), header.end(), name) - header.begin();
  EXPECT_LT(static_cast<std::size_t>(index), header.size()) << name;
  std::vector<double> values;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::stringstream row(lines[i]);
    std::string cell;
    for (long c = 0; c <= index; ++c) std::getline(row, cell, ',');
    values.push_back(std::stod(cell));
  }
  return values;
}

// The cells of one CSV line.
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
  return cells;
}

// The lines of trace.csv without the standbys' own command columns (`<act>_cmd_<unit>@NAME`).
std::vector<std::string> lines_without_standby_columns(const fs::path& trace) {
  const auto lines = lines_of(trace);
  const auto header = cells_of(lines.at(0));
  std::vector<std::string> out;
  for (const auto& line : lines) {
    const auto cells = cells_of(line);
    std::string kept;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (header.at(c).find('@') == std::string::npos) kept += (kept.empty() ? "" : ",") + cells[c];
    }
    out.push_back(kept);
  }
  return out;
}

// `indisim ARGUMENTS` with stdout and stderr captured; returns the exit code and the output.
std::pair<int, std::string> run_indisim_output(const std::string& arguments) {
  FILE* pipe = popen((kBinary + " " + arguments + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// A run started in the background whose first line (the run id) was read; the rest of its output
// is read by finish().
struct BackgroundRun {
  FILE* pipe = nullptr;
  std::string run_id;

  explicit BackgroundRun(const std::string& arguments) {
    pipe = popen((kBinary + " " + arguments + " 2>&1").c_str(), "r");
    char line[512];
    if (pipe == nullptr || std::fgets(line, sizeof line, pipe) == nullptr) return;
    const std::string first(line);
    if (first.rfind("run ", 0) == 0) run_id = first.substr(4, first.find(' ', 4) - 4);
  }
  /// Waits for the exit; returns the exit code and the rest of the output.
  std::pair<int, std::string> finish() {
    std::string rest;
    char line[512];
    while (std::fgets(line, sizeof line, pipe) != nullptr) rest += line;
    const int status = pclose(pipe);
    pipe = nullptr;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, rest};
  }
  ~BackgroundRun() {
    if (pipe != nullptr) finish();
  }
};

// `indisim swap RUN NAME --at T`, asked again while the run answers that NAME is not ready yet
// (the run is still starting); returns the last answer.
std::pair<int, std::string> swap_once_ready(const std::string& run_id, const std::string& name,
                                            double at_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::pair<int, std::string> answer;
  do {
    std::ostringstream arguments;
    arguments << "swap " << run_id << " " << name << " --at " << at_s;
    answer = run_indisim_output(arguments.str());
    if (answer.second.find("no ready controller") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  } while (std::chrono::steady_clock::now() < deadline);
  return answer;
}

// A child `indisim ARGUMENTS...` with stdout and stderr in `log`.
pid_t spawn_indisim(const std::vector<std::string>& arguments, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    std::vector<std::string> storage{"indisim"};
    storage.insert(storage.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& argument : storage) argv.push_back(argument.data());
    argv.push_back(nullptr);
    execv(kBinary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits up to `timeout_s` for the child to exit: its exit code, or -1 (then it is killed).
int wait_exit(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

}  // namespace

class SwapEquivalence : public ::testing::TestWithParam<std::string> {};

// INDI alone, PI alone (--swap 0:pi_incremental), TDC alone (--swap 0:tdc_rate), INDI -> PI at
// 2.5 s -> INDI at 5 s and INDI -> TDC at 2.5 s -> PI at 5 s -> INDI at 7.5 s fly the same pitch
// rate to 1e-9 rad/s with the same noise seed (seed 002: "identical closed-loop response", and eq.
// (22): TDC is INDI), in each mode.
TEST_P(SwapEquivalence, IndiAndIncrementalPiGiveTheSamePitchRate) {
  const std::string mode = GetParam();
  const fs::path indi = fresh_dir(mode + "_indi"), pi = fresh_dir(mode + "_pi"),
                 both = fresh_dir(mode + "_both"), tdc = fresh_dir(mode + "_tdc"),
                 three = fresh_dir(mode + "_three");
  ASSERT_EQ(run_indisim("run " + kScenario + " --mode " + mode + " --out " + indi.string()), 0);
  ASSERT_EQ(run_indisim("run " + kScenario + " --mode " + mode + " --swap 0:pi_incremental --out " +
                        pi.string()),
            0);
  ASSERT_EQ(run_indisim("run " + kScenario + " --mode " + mode +
                        " --swap 2.5:pi_incremental,5:indi_rate --out " + both.string()),
            0);
  // The TDC joins as one more standby, defined on the command line.
  const std::string tdc_standby =
      " --set 'controllers.tdc_rate={type: tdc_rate, k_P: 50, u_previous: measured}'";
  ASSERT_EQ(run_indisim("run " + kScenario + " --mode " + mode + tdc_standby +
                        " --swap 0:tdc_rate --out " + tdc.string()),
            0);
  ASSERT_EQ(
      run_indisim("run " + kScenario + " --mode " + mode + tdc_standby +
                  " --swap 2.5:tdc_rate,5:pi_incremental,7.5:indi_rate --out " + three.string()),
      0);
  const auto q_indi = column(indi / "trace.csv", "q_rad_s");
  EXPECT_EQ(q_indi.size(), 1000u);
  EXPECT_LT(max_difference(q_indi, column(pi / "trace.csv", "q_rad_s")), 1e-9);
  EXPECT_LT(max_difference(q_indi, column(both / "trace.csv", "q_rad_s")), 1e-9);
  EXPECT_LT(max_difference(q_indi, column(tdc / "trace.csv", "q_rad_s")), 1e-9);
  EXPECT_LT(max_difference(q_indi, column(three / "trace.csv", "q_rad_s")), 1e-9);
  const std::string summary = read_file(both / "summary.json");
  EXPECT_NE(summary.find("{ \"t\": 2.5, \"step\": 250, \"to\": \"pi_incremental\" }"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("{ \"t\": 5, \"step\": 500, \"to\": \"indi_rate\" }"), std::string::npos)
      << summary;
}

// Seed 002 eq. (30) in closed loop (config/scenarios/missile_pitch_attitude.yaml): the
// second-order INDI of the pitch attitude alone, the incremental PID alone, and INDI -> PID at
// 2.5 s -> INDI at 5 s fly the same pitch attitude to 1e-9 rad.
TEST(AttitudeSwap, SecondOrderIndiAndEq30PidGiveTheSamePitchAttitude) {
  const std::string scenario =
      std::string(INDISIM_CONFIG_DIR) + "/scenarios/missile_pitch_attitude.yaml";
  const fs::path indi = fresh_dir("attitude_indi"), pid = fresh_dir("attitude_pid"),
                 both = fresh_dir("attitude_both");
  ASSERT_EQ(run_indisim("run " + scenario + " --mode inprocess --out " + indi.string()), 0);
  ASSERT_EQ(run_indisim("run " + scenario + " --mode inprocess --swap 0:pid_incremental --out " +
                        pid.string()),
            0);
  ASSERT_EQ(run_indisim("run " + scenario +
                        " --mode inprocess --swap 2.5:pid_incremental,5:indi_attitude --out " +
                        both.string()),
            0);
  const auto theta = column(indi / "trace.csv", "theta_rad");
  EXPECT_EQ(theta.size(), 800u);
  EXPECT_GT(*std::max_element(theta.begin(), theta.end()), 0.04) << "the doublet was flown";
  EXPECT_LT(max_difference(theta, column(pid / "trace.csv", "theta_rad")), 1e-9);
  EXPECT_LT(max_difference(theta, column(both / "trace.csv", "theta_rad")), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Modes, SwapEquivalence, ::testing::Values("inprocess", "processes"));

// A swap to a differently tuned controller (k_P 20 instead of 50) leaves every trace row before the
// swap step byte-identical to the unswapped run and changes the response from the swap step on.
TEST(SwapTiming, ChangesTheResponseOnlyFromTheSwapStep) {
  const fs::path plain = fresh_dir("plain"), swapped = fresh_dir("swapped");
  ASSERT_EQ(run_indisim("run " + kScenario + " --mode inprocess --out " + plain.string()), 0);
  ASSERT_EQ(
      run_indisim("run " + kScenario + " --mode inprocess --set controllers.indi_rate.k_P=20" +
                  " --swap 2.5:indi_rate --out " + swapped.string()),
      0);
  // The standby's own commands differ from the first row (its gain is another); the rest of the
  // row is the command of the controller in charge.
  const auto a = lines_without_standby_columns(plain / "trace.csv");
  const auto b = lines_without_standby_columns(swapped / "trace.csv");
  ASSERT_EQ(a.size(), b.size());
  // Row k (line k + 1) holds the command computed at t_k: the swap step 250 is the first row that
  // differs.
  for (std::size_t line = 0; line <= 250; ++line) ASSERT_EQ(a[line], b[line]) << "line " << line;
  EXPECT_NE(a[251], b[251]);
}

// Around the swaps INDI -> PI at 2.5 s -> INDI at 5 s the trace names the controller in charge
// (the slot name: `controller` until step 250, `pi_incremental` until 500, then `indi_rate`), and
// the standbys' own commands: each row's delta_e_cmd is, byte for byte, the command the controller
// in charge computed (its own column when it is a standby). The standby indi_rate has the main
// controller's law, gains and inputs, so its command equals the main one bit for bit while that is
// in charge; the PI is the same controller (seed 002 eqs. (43)-(44)), equal to 1e-9 rad (its
// different arithmetic). Both deployments write the same bytes.
TEST(SwapTrace, NamesTheControllerInChargeAndRecordsTheStandbyCommands) {
  std::vector<std::string> traces;
  for (const std::string mode : {"inprocess", "processes"}) {
    const fs::path out = fresh_dir("swap_trace_" + mode);
    ASSERT_EQ(run_indisim("run " + kScenario + " --mode " + mode +
                          " --swap 2.5:pi_incremental,5:indi_rate --out " + out.string()),
              0);
    traces.push_back(read_file(out / "trace.csv"));
    if (mode != "inprocess") continue;
    const auto lines = lines_of(out / "trace.csv");
    ASSERT_EQ(lines.size(), 1001u);
    const auto header = cells_of(lines[0]);
    auto index = [&](const std::string& name) {
      const auto found = std::find(header.begin(), header.end(), name);
      EXPECT_NE(found, header.end()) << name;
      return static_cast<std::size_t>(found - header.begin());
    };
    const std::size_t in_charge = index("in_charge"), command = index("delta_e_cmd_rad"),
                      pi = index("delta_e_cmd_rad@pi_incremental"),
                      indi = index("delta_e_cmd_rad@indi_rate");
    for (std::size_t k = 0; k < 1000; ++k) {
      const auto row = cells_of(lines[k + 1]);
      const std::string expected = k < 250   ? "controller"
                                   : k < 500 ? "pi_incremental"
                                             : "indi_rate";
      ASSERT_EQ(row.at(in_charge), expected) << "row " << k;
      const std::size_t own = k >= 250 && k < 500 ? pi : indi;
      ASSERT_EQ(row[command], row[own]) << "row " << k;
      ASSERT_NEAR(std::stod(row[pi]), std::stod(row[command]), 1e-9) << "row " << k;
    }
  }
  EXPECT_TRUE(traces[0] == traces[1]) << "the processes trace differs from the inprocess one";
}

// A controller process started mid-run with `indisim node controller --join RUN` shadows and then
// takes over at the step `indisim swap RUN NAME --at T` asked for; a swap to a time that has passed
// is refused.
TEST(HotPlug, JoinedControllerTakesOverAtTheRequestedStep) {
  const fs::path out = fresh_dir("hotplug");
  const fs::path controller_file = out / "dev_controller.yaml";
  std::ofstream(controller_file)
      << "controller:\n  type: indi_rate\n  k_P: 20\n  u_previous: measured\n";
  // --pace 2: 10 s simulated take 5 s of wall time, room to join and swap while the run goes on.
  FILE* run = popen(
      (kBinary + " run " + kScenario + " --mode processes --pace 2 --out " + out.string() + " 2>&1")
          .c_str(),
      "r");
  ASSERT_NE(run, nullptr);
  char line[512];
  ASSERT_NE(std::fgets(line, sizeof line, run), nullptr);
  std::string first(line);
  ASSERT_EQ(first.rfind("run ", 0), 0u) << first;
  const std::string run_id = first.substr(4, first.find(' ', 4) - 4);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // join while the run goes on
  const pid_t joiner = fork();
  if (joiner == 0) {
    execl(kBinary.c_str(), "indisim", "node", "controller", "--join", run_id.c_str(), "--name",
          "dev", "--controller-file", controller_file.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_NE(run_indisim("swap " + run_id + " dev --at 0.1"),
            0);  // t = 0.1 s has passed at about 3 s simulated
  EXPECT_EQ(run_indisim("swap " + run_id + " dev --at 7"), 0);
  std::string rest;
  while (std::fgets(line, sizeof line, run) != nullptr) rest += line;
  EXPECT_EQ(WEXITSTATUS(pclose(run)), 0) << rest;
  // The joined controller leaves with its run.
  EXPECT_EQ(wait_exit(joiner, 5), 0);
  const std::string summary = read_file(out / "summary.json");
  EXPECT_NE(summary.find("{ \"t\": 7, \"step\": 700, \"to\": \"dev\" }"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("\"joins\": [ { \"name\": \"dev\""), std::string::npos) << summary;
  // The run records the joined block, so that it can be repeated.
  EXPECT_NE(summary.find("\"file\": \"joins/dev.yaml\""), std::string::npos) << summary;
  const std::string joined = read_file(out / "joins" / "dev.yaml");
  EXPECT_NE(joined.find("k_P: 20"), std::string::npos) << joined;
  const fs::path plain = fresh_dir("hotplug_plain");
  ASSERT_EQ(run_indisim("run " + kScenario + " --mode inprocess --out " + plain.string()), 0);
  const auto a = lines_of(plain / "trace.csv");
  const auto b = lines_of(out / "trace.csv");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t l = 0; l <= 700; ++l) ASSERT_EQ(a[l], b[l]) << "line " << l;
  EXPECT_NE(a[701], b[701]);
}

// The linear demo with three differently tuned standbys a, b, c (K_x = 3, 12 and 5 against the
// main controller's 7) and the given `swaps:` list, 1 s long (100 steps of 10 ms).
fs::path linear_with_standbys(const fs::path& dir, const std::string& swaps) {
  const fs::path file = dir / "scenario.yaml";
  std::ofstream(file) << "include: [" << INDISIM_CONFIG_DIR << "/scenarios/linear_siso.yaml]\n"
                      << "duration_s: 1\n"
                      << "controllers:\n"
                      << "  a: {type: indi, K_x: 3}\n"
                      << "  b: {type: indi, K_x: 12}\n"
                      << "  c: {type: indi, K_x: 5}\n"
                      << "swaps: " << swaps << "\n";
  return file;
}

class ShorterSchedule : public ::testing::TestWithParam<std::string> {};

// The scenario hands control to a at step 60 and to b at step 80; a request while the run goes on
// hands it to c at step 50, which replaces both (a swap drops every swap scheduled at or after its
// step). The plant must then fly c from step 50 on, as the orchestrator records it: the trace is
// byte-identical to that of a run that schedules only 50 -> c, whose plant integrates c's commands
// from step 50 (so the trace's commands are those the plant applied), and summary.json lists that
// one swap.
TEST_P(ShorterSchedule, RequestBeforeEveryScheduledSwapReplacesThemInThePlantToo) {
  const std::string mode = GetParam();
  const fs::path reference = fresh_dir(mode + "_shorter_reference");
  const fs::path scheduled = fresh_dir(mode + "_shorter_scheduled");
  const fs::path reference_file = linear_with_standbys(reference, "[{t_s: 0.5, to: c}]");
  ASSERT_EQ(run_indisim("run " + reference_file.string() + " --mode inprocess --out " +
                        (reference / "out").string()),
            0);
  const fs::path scheduled_file =
      linear_with_standbys(scheduled, "[{t_s: 0.6, to: a}, {t_s: 0.8, to: b}]");
  // --pace 0.2: step 50 comes 2.5 s of wall time after the first step. The request goes out once
  // the run has started, so that the plant holds the longer schedule of the first grants.
  BackgroundRun run("run " + scheduled_file.string() + " --mode " + mode + " --pace 0.2 --out " +
                    (scheduled / "out").string());
  ASSERT_FALSE(run.run_id.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto answer = swap_once_ready(run.run_id, "c", 0.5);
  EXPECT_EQ(answer.first, 0) << answer.second;
  const auto [exit_code, output] = run.finish();
  ASSERT_EQ(exit_code, 0) << output;
  const std::string summary = read_file(scheduled / "out" / "summary.json");
  EXPECT_NE(summary.find("\"swaps\": [ { \"t\": 0.5, \"step\": 50, \"to\": \"c\" } ]"),
            std::string::npos)
      << summary;
  const auto expected = lines_of(reference / "out" / "trace.csv");
  const auto got = lines_of(scheduled / "out" / "trace.csv");
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t line = 0; line < got.size(); ++line)
    ASSERT_EQ(got[line], expected[line]) << "line " << line;
}

INSTANTIATE_TEST_SUITE_P(Modes, ShorterSchedule, ::testing::Values("inprocess", "processes"));

// A controller file with a misspelt key (kP for k_P) is refused when the controller joins, naming
// the key, instead of flying the default gain; a controller whose type belongs to another vehicle
// (the Citation's pid joining the missile) is a configuration error too, naming controller.type.
// Both join one missile run at once: each joining process exits 2 with its key in its output, and
// the run completes without either.
TEST(HotPlug, JoinWithAnUnknownKeyOrATypeOfAnotherVehicleIsRefusedNamingTheKey) {
  const fs::path out = fresh_dir("hotplug_refused");
  const std::vector<std::pair<std::string, std::string>> joins{
      {"controller:\n  type: indi_rate\n  kP: 5\n", "controller.kP"},
      {"controller:\n  type: pid\n", "controller.type"}};
  // 6 s of wall time: the joiners have that long to find the run.
  BackgroundRun run("run " + kScenario + " --mode processes --set duration_s=6 --pace 1 --out " +
                    (out / "run").string());
  ASSERT_FALSE(run.run_id.empty());
  std::vector<pid_t> joiners;
  for (std::size_t i = 0; i < joins.size(); ++i) {
    const fs::path controller_file = out / ("dev" + std::to_string(i) + ".yaml");
    std::ofstream(controller_file) << joins[i].first;
    joiners.push_back(
        spawn_indisim({"node", "controller", "--join", run.run_id, "--name",
                       "dev" + std::to_string(i), "--controller-file", controller_file.string()},
                      out / ("joiner" + std::to_string(i) + ".log")));
  }
  for (std::size_t i = 0; i < joins.size(); ++i) {
    EXPECT_EQ(wait_exit(joiners[i], 20), 2) << joins[i].second;
    const std::string log = read_file(out / ("joiner" + std::to_string(i) + ".log"));
    EXPECT_NE(log.find(joins[i].second), std::string::npos) << log;
  }
  const auto [exit_code, output] = run.finish();
  EXPECT_EQ(exit_code, 0) << output;
  EXPECT_NE(read_file(out / "run" / "summary.json").find("\"joins\": []"), std::string::npos);
}

// A join to a run that does not exist gives up after --timeout with exit 2, naming the run.
TEST(HotPlug, JoinToARunThatDoesNotExistFailsAfterTheTimeout) {
  const fs::path out = fresh_dir("hotplug_no_run");
  const auto started = std::chrono::steady_clock::now();
  const pid_t joiner = spawn_indisim(
      {"node", "controller", "--join", "0badcafe-0", "--name", "dev", "--timeout", "1"},
      out / "joiner.log");
  EXPECT_EQ(wait_exit(joiner, 10), 2);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 6);
  const std::string log = read_file(out / "joiner.log");
  EXPECT_NE(log.find("0badcafe-0"), std::string::npos) << log;
}
