// A run is reachable from outside indisim over the wire protocol of docs/PROTOCOL.md: from another
// DDS implementation (the Eclipse Cyclone DDS example of examples/cyclone_controller/, built here
// with a plain cmake invocation) and from `indisim echo`. Skipped with the reason when Cyclone DDS
// is not installed (Debian packages cyclonedds-dev, cyclonedds-tools).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <regex>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// Where the example is built: the working directory of the tests is the build tree, so the
// second test reuses the first one's build.
const fs::path kExampleBuild = fs::absolute("examples/cyclone_controller");

int shell(const std::string& command) {
  return decode_status(std::system(command.c_str()));
}

/// Builds the Cyclone example; the reason when it cannot (no Cyclone DDS), "" once built.
std::string build_cyclone_example(const fs::path& log) {
  const std::string source = std::string(INDISIM_SOURCE_DIR) + "/examples/cyclone_controller";
  const std::string cmake = std::string("'") + INDISIM_CMAKE + "'";
  const std::string configure = cmake + " -S '" + source + "' -B '" + kExampleBuild.string() +
                                "' -DCMAKE_BUILD_TYPE=Release > '" + log.string() + "' 2>&1";
  if (shell(configure) != 0) {
    const std::string output = read_text(log);
    if (output.find("CycloneDDS") != std::string::npos)
      return "Eclipse Cyclone DDS is not installed (Debian packages cyclonedds-dev and "
             "cyclonedds-tools, see scripts/bootstrap): " +
             output;
    ADD_FAILURE() << "the example does not configure:\n" << output;
    return "configuration failed";
  }
  EXPECT_EQ(
      shell(cmake + " --build '" + kExampleBuild.string() + "' >> '" + log.string() + "' 2>&1"), 0)
      << read_text(log);
  return "";
}

/// `command` (its first word a path) to its end, at most `timeout_s` (then killed, exit -1), with
/// its output in files of `log_dir` (created).
Completed run_program(const std::vector<std::string>& command, const fs::path& log_dir,
                      double timeout_s) {
  fs::create_directories(log_dir);
  const pid_t pid = spawn_logged(command, log_dir / "stdout.txt", log_dir / "stderr.txt");
  Completed out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) != pid) {
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      status = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  out.exit_code = status < 0 ? -1 : decode_status(status);
  out.standard_output = read_text(log_dir / "stdout.txt");
  out.standard_error = read_text(log_dir / "stderr.txt");
  return out;
}

const fs::path& created(const fs::path& dir) {
  fs::create_directories(dir);
  return dir;
}

/// `indisim run linear_siso` held to `pace` times real time in the background, and its run id.
struct PacedRun {
  PacedRun(const fs::path& out, double pace)
      : process({"run", scenario_path("linear_siso"), "--out", out.string(), "--pace",
                 std::to_string(pace)},
                created(out)) {
    const std::regex started("run ([0-9a-f]{8}-[0-9]+) started");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::smatch match;
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string output = process.standard_output();
      if (std::regex_search(output, match, started)) {
        id = match[1].str();
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "the run printed no id: " << process.standard_error();
  }
  IndisimProcess process;
  std::string id;
};

/// The truth x(t_k) a printed truth frame ends at: its last grid point's value of signal 0.
double last_x(const YAML::Node& frame) {
  const auto signals = frame["signal_count"].as<std::size_t>();
  const YAML::Node values = frame["values"];
  return values[values.size() - signals].as<double>();
}

// The seed 000 linear INDI law in C on Cyclone DDS, joined as a standby and swapped in at t = 6 s,
// computes with the same operations in the same order as the built-in indi, so the run's trace is
// the built-in run's to the last byte (the same law on the same numbers) but for the column naming
// the slot in charge, which names it from step 600; the run records the controller and the swap.
TEST(CycloneController, TakesOverTheLinearScenarioAndFliesItToTheBuiltInIndisBytes) {
  TempDir dir;
  if (const std::string reason = build_cyclone_example(dir / "build.log"); !reason.empty())
    GTEST_SKIP() << reason;
  const Completed reference = run_scenario(scenario_path("linear_siso"), dir / "builtin");
  ASSERT_EQ(reference.exit_code, 0) << reference.standard_output << reference.standard_error;

  PacedRun run(dir / "cyclone", 2.0);
  ASSERT_FALSE(run.id.empty());
  const Completed controller =
      run_program({(kExampleBuild / "cyclone_controller").string(), "--join", run.id, "--name",
                   "cyclone", "--take-over-at", "6", "--timeout", "10"},
                  dir / "controller", 60);
  ASSERT_EQ(run.process.wait(60), 0) << run.process.standard_error();
  ASSERT_EQ(controller.exit_code, 0) << controller.standard_error;
  EXPECT_NE(controller.standard_output.find("swap to cyclone accepted: step 600"),
            std::string::npos)
      << controller.standard_output;

  const std::string summary = read_text(dir / "cyclone" / "summary.json");
  EXPECT_NE(summary.find("\"to\": \"cyclone\""), std::string::npos) << summary;
  // Joined while the run went on (recorded with its block), or, when the run was slow to start,
  // ready before the first step and so a standby from the start.
  EXPECT_TRUE(fs::exists(dir / "cyclone" / "joins" / "cyclone.yaml") ||
              summary.find("\"cyclone\": \"shadowing\"") != std::string::npos)
      << summary;
  const std::string trace = read_text(dir / "cyclone" / "trace.csv");
  EXPECT_EQ(without_column(trace, "in_charge"),
            without_column(read_text(dir / "builtin" / "trace.csv"), "in_charge"))
      << "the Cyclone controller's commands differ from the built-in indi's";
  const auto in_charge = column_cells(trace, "in_charge");
  ASSERT_GT(in_charge.size(), 600u);
  EXPECT_EQ(in_charge[599], "controller");
  EXPECT_EQ(in_charge[600], "cyclone") << "step 600 is the first the swap hands to the joined one";
}

// A Cyclone DDS subscriber decodes the truth frames Fast DDS publishes: each printed frame is the
// step the run's trace holds at that row, with the same truth x(t_k) to the last bit (both are
// printed exactly: 17 significant digits and the trace's round-trip form).
TEST(CycloneSubscriber, ReadsTheTruthFramesOfARunningRun) {
  TempDir dir;
  if (const std::string reason = build_cyclone_example(dir / "build.log"); !reason.empty())
    GTEST_SKIP() << reason;
  PacedRun run(dir / "run", 4.0);
  ASSERT_FALSE(run.id.empty());
  const Completed reader = run_program({(kExampleBuild / "cyclone_truth_frames").string(), "--run",
                                        run.id, "--count", "5", "--timeout", "10"},
                                       dir / "reader", 30);
  ASSERT_EQ(reader.exit_code, 0) << reader.standard_error;
  ASSERT_EQ(run.process.wait(60), 0) << run.process.standard_error();

  const Trace trace = read_trace(dir / "run" / "trace.csv");
  const std::vector<YAML::Node> frames = YAML::LoadAll(reader.standard_output);
  ASSERT_EQ(frames.size(), 5u) << reader.standard_output;
  for (const YAML::Node& frame : frames) {
    const auto step = frame["step"].as<std::size_t>();
    ASSERT_LT(step, trace.rows.size());
    EXPECT_EQ(frame["t_sample_ns"].as<long long>(), static_cast<long long>(step) * 10000000);
    EXPECT_EQ(last_x(frame), trace.rows[step][trace.column("x")]) << "step " << step;
  }
}

// `indisim echo` prints the samples of a running run as YAML documents with the IDL's field
// names: the truth frames of the run (only its own entries, the same truth as its trace) and its
// durable RUN_CONFIGURE with the run facts.
TEST(Echo, PrintsTheTruthFramesAndTheRunControlOfARunningRunAsYaml) {
  TempDir dir;
  PacedRun run(dir / "run", 2.0);
  ASSERT_FALSE(run.id.empty());
  IndisimProcess truth({"echo", "truth_frames", "--run", run.id, "--count", "3", "--timeout", "10"},
                       created(dir / "truth"));
  IndisimProcess control(
      {"echo", "run_control", "--run", run.id, "--count", "1", "--timeout", "10"},
      created(dir / "control"));
  const int truth_exit = truth.wait(30);
  const int control_exit = control.wait(30);
  ASSERT_EQ(run.process.wait(60), 0) << run.process.standard_output();
  ASSERT_EQ(truth_exit, 0) << truth.standard_error();
  ASSERT_EQ(control_exit, 0) << control.standard_error();

  const std::uint32_t session = std::stoul(run.id.substr(0, 8), nullptr, 16);
  const Trace trace = read_trace(dir / "run" / "trace.csv");
  const std::vector<YAML::Node> samples = YAML::LoadAll(truth.standard_output());
  ASSERT_EQ(samples.size(), 3u) << truth.standard_output();
  for (const YAML::Node& sample : samples) {
    EXPECT_EQ(sample["session"].as<std::uint32_t>(), session);
    ASSERT_EQ(sample["entries"].size(), 1u);
    const YAML::Node frame = sample["entries"][0];
    EXPECT_EQ(frame["run"].as<unsigned>(), 0u);
    EXPECT_EQ(frame["values"].size(),
              frame["times_ns"].size() * frame["signal_count"].as<std::size_t>());
    const auto step = frame["step"].as<std::size_t>();
    ASSERT_LT(step, trace.rows.size());
    EXPECT_EQ(last_x(frame), trace.rows[step][trace.column("x")]) << "step " << step;
  }
  const YAML::Node configure = YAML::Load(control.standard_output());
  EXPECT_EQ(configure["command"].as<std::string>(), "RUN_CONFIGURE");
  EXPECT_EQ(configure["facts"]["plant_model"].as<std::string>(), "linear");
  EXPECT_EQ(configure["facts"]["period_ns"].as<long long>(), 10000000);
}

}  // namespace
}  // namespace indisim::test
