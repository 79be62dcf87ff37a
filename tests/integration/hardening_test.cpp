// Hardening against faults and bad input found by probing the product as an outside tester:
// each test reproduces one probe (a configuration the validator must refuse, an output that
// cannot be written, a result store that is damaged, a parent killed mid-run) and checks what
// `indisim` does instead: exit 2 naming the cause before anything starts, exit 1 with a reason,
// or nothing left behind.
#include <gtest/gtest.h>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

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

}  // namespace
}  // namespace indisim::test
