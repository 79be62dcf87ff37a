// The Bebop 2 of seed 001 end to end: its two-rotor-loss scenario gives the same trace bytes with
// every component in its own process and all in one process (OptiTrack positions sampled at 120 Hz
// between the 500 Hz control instants), and its bad inputs are refused before anything starts.
#include <gtest/gtest.h>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// Processes and in-process runs of 1 s (500 rows) give byte-identical traces.
TEST(Bebop2EndToEnd, TwoRotorLossTraceIsTheSameInProcessesAndInProcess) {
  TempDir dir;
  std::vector<std::string> traces;
  for (const std::string mode : {"processes", "inprocess"}) {
    const auto run = run_scenario(
        scenario_path("bebop_two_rotor_loss"), dir / mode,
        {"--mode", mode, "--set", "duration_s=1.2", "--set", "sensors.profile=optitrack"});
    ASSERT_EQ(run.exit_code, 0) << mode << ": " << run.standard_error;
    traces.push_back(read_text(dir / mode / "trace.csv"));
  }
  ASSERT_EQ(std::count(traces[0].begin(), traces[0].end(), '\n'), 601);
  EXPECT_TRUE(traces[0] == traces[1]) << "processes and inprocess traces differ";
}

// Exit 2 with the key path (and nothing started) for each bad input.
void expect_refused(const std::vector<std::string>& sets, const std::string& key_path) {
  TempDir dir;
  std::vector<std::string> arguments{"--mode", "processes"};
  for (const auto& set : sets) arguments.insert(arguments.end(), {"--set", set});
  const auto run = run_scenario(scenario_path("bebop_two_rotor_loss"), dir / "run", arguments, 30);
  EXPECT_EQ(run.exit_code, 2) << run.standard_output << run.standard_error;
  EXPECT_NE(run.standard_error.find(key_path), std::string::npos) << run.standard_error;
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
}

// |chi| must lie in (0, 180] deg.
TEST(Bebop2EndToEnd, ChiOutsideItsRangeIsRefused) {
  expect_refused({"controller.chi_deg=0"}, "controller.chi_deg");
  expect_refused({"controller.chi_deg=200"}, "controller.chi_deg");
}

// Rotors are numbered 1 to 4.
TEST(Bebop2EndToEnd, RotorIndexOutsideOneToFourIsRefused) {
  expect_refused({"plant.faults.rotors_lost=[2, 5]"}, "plant.faults.rotors_lost");
}

// Two adjacent rotors lost with mode two_opposing: the controller refuses, naming its mode (the
// fault comes at t = 1 s, so the plant's own trim, flown on four rotors until then, exists).
TEST(Bebop2EndToEnd, AdjacentRotorsWithTwoOpposingModeAreRefused) {
  expect_refused(
      {"plant.faults.rotors_lost=[1, 2]", "plant.faults.t_s=1", "controller.mode=two_opposing"},
      "controller.mode");
}

}  // namespace
}  // namespace indisim::test
