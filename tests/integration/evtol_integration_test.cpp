// The seed 004 eVTOL end to end: the roll-disturbance scenario gives the same trace bytes with
// every component in its own process and all in one process (noise, allocator and trace.diagnostics
// columns included), and bad allocation parameters are refused with exit 2 naming the key before
// anything starts.
#include <gtest/gtest.h>

#include <algorithm>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// evtol_roll_disturbance.yaml (MEMS IMU noise, the WLS allocator active during the climb, the
// allocator's diagnostics traced per step): processes and inprocess give byte-identical traces, and
// the allocator was active in them (the ca_active column is not all zero).
TEST(EvtolIntegration, RollDisturbanceTraceIsByteIdenticalInProcessesAndInprocess) {
  TempDir dir;
  std::vector<std::string> traces;
  for (const char* mode : {"processes", "inprocess"}) {
    const auto out = dir / mode;
    const auto run = run_scenario(scenario_path("evtol_roll_disturbance"), out, {"--mode", mode});
    ASSERT_EQ(run.exit_code, 0) << run.standard_output << run.standard_error;
    traces.push_back(read_text(out / "trace.csv"));
  }
  // 1500 rows plus the header.
  ASSERT_EQ(std::count(traces[0].begin(), traces[0].end(), '\n'), 1501);
  EXPECT_TRUE(traces[1] == traces[0]) << "inprocess differs from processes";
  const Trace trace = read_trace(dir / "inprocess" / "trace.csv");
  const std::size_t active = trace.column("ca_active");
  double steps_active = 0;
  for (const auto& row : trace.rows) steps_active += row[active];
  EXPECT_GT(steps_active, 0);
}

// Section 3.3's parameters are validated: W_v of the wrong size or with a non-positive entry,
// gamma <= 0 and max_iterations < 1 exit 2 naming the key, with nothing started.
TEST(EvtolIntegration, BadAllocationParametersAreRejectedNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"controller.wls.W_v=[1000,1000,100,50]", "controller.wls.W_v"},
      {"controller.wls.W_v=[1000,1000,-100,50,50]", "controller.wls.W_v"},
      {"controller.wls.gamma=0", "controller.wls.gamma"},
      {"controller.wls.max_iterations=0", "controller.wls.max_iterations"},
  };
  for (const auto& [assignment, key] : cases) {
    TempDir dir;
    const auto run = run_scenario(scenario_path("evtol_roll_disturbance"), dir / "run",
                                  {"--mode", "processes", "--set", assignment}, 30);
    EXPECT_EQ(run.exit_code, 2) << assignment << ": " << run.standard_error;
    EXPECT_NE(run.standard_error.find(key), std::string::npos)
        << "'" << key << "' not in: " << run.standard_error;
    EXPECT_FALSE(fs::exists(dir / "run" / "summary.json")) << assignment << ": a run was started";
  }
}

}  // namespace
}  // namespace indisim::test
