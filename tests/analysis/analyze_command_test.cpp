// `indisim analyze ...`: parsing, outputs, and exit code 2 for bad arguments.
#include "orchestrator/cli/analyze_command.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "orchestrator/analysis/sampled_loop.hpp"

namespace indisim::analysis {
namespace {

struct Outcome {
  int exit_code;
  std::string out;
  std::string err;
};

// Parses the arguments like main would (CLI11's app.exit() maps errors to exit codes).
Outcome run(std::vector<std::string> args) {
  CLI::App app("indisim");
  register_analyze_commands(app);
  std::ostringstream out, err;
  std::streambuf* saved_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* saved_err = std::cerr.rdbuf(err.rdbuf());
  int code = 0;
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::Error& error) {
    code = app.exit(error, out, err);
  }
  std::cout.rdbuf(saved_out);
  std::cerr.rdbuf(saved_err);
  return {code, out.str(), err.str()};
}

// closed-loop prints the spectral radius that the library computes for the configuration given by
// --set.
TEST(AnalyzeCommand, ClosedLoopPrintsTheLibrarySpectralRadius) {
  const Outcome outcome = run({"analyze", "closed-loop", "--set", "plant.F=4", "--set",
                               "controller.period_s=0.05", "--variant", "derivative_delay"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  IndiLoopParams loop;
  loop.F(0, 0) = 4.0;
  loop.period_s = 0.05;
  loop.derivative_unit_delay = true;
  const double radius = indi_spectral_radius(loop);
  EXPECT_NE(outcome.out.find("spectral_radius: " + config::format_double(radius)),
            std::string::npos)
      << outcome.out;
  EXPECT_NE(outcome.out.find(std::string("stable: ") + (radius < 1.0 ? "true" : "false")),
            std::string::npos);
  EXPECT_NE(outcome.out.find("jury_stable: "), std::string::npos);
}

// A misspelt key, a bad value and a malformed axis are usage errors with exit code 2 naming the
// problem.
TEST(AnalyzeCommand, BadArgumentsExitWithTwoAndNameTheProblem) {
  const Outcome unknown = run({"analyze", "closed-loop", "--set", "controller.K_xx=3"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("controller.K_xx"), std::string::npos) << unknown.err;
  const Outcome bad_value = run({"analyze", "closed-loop", "--set", "controller.period_s=-1"});
  EXPECT_EQ(bad_value.exit_code, 2);
  EXPECT_NE(bad_value.err.find("controller.period_s"), std::string::npos) << bad_value.err;
  const Outcome scalar_parent =
      run({"analyze", "closed-loop", "--set", "plant=3", "--set", "plant.F=2"});
  EXPECT_EQ(scalar_parent.exit_code, 2);
  EXPECT_NE(scalar_parent.err.find("plant is given a value"), std::string::npos)
      << scalar_parent.err;
  const Outcome bad_axis =
      run({"analyze", "map", "--x", "T:0:1", "--y", "F:0:1:3", "--out", "x.csv"});
  EXPECT_EQ(bad_axis.exit_code, 2);
  EXPECT_NE(bad_axis.err.find("T:0:1"), std::string::npos) << bad_axis.err;
}

// map writes a CSV with a header and one row per grid cell.
TEST(AnalyzeCommand, MapWritesOneCsvRowPerCell) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("indisim_analysis_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "map.csv").string();
  const Outcome outcome = run({"analyze", "map", "--x", "period_s:0.001:0.2:6:log", "--y",
                               "K_x:1:20:4", "--out", csv, "--no-plot"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "controller.period_s,controller.K_x,spectral_radius,stable");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 24);
  std::filesystem::remove_all(dir);
}

// margin prints seed 003's worked values for the Citation case.
TEST(AnalyzeCommand, MarginPrintsSeed003Bounds) {
  const Outcome outcome = run({"analyze", "margin", "--lambda", "0.8", "--beta", "2", "--tau",
                               "0.01", "--tau-a", "0.08", "--k-p", "10"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("tau_star_s: 0.625"), std::string::npos) << outcome.out;
  EXPECT_NE(outcome.out.find("lambda_c_star: 0.07"), std::string::npos) << outcome.out;
}

}  // namespace
}  // namespace indisim::analysis
