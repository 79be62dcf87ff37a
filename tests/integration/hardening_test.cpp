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

// A batch of two short runs of the linear demo in `dir`.
fs::path write_small_batch(const TempDir& dir) {
  const fs::path file = dir / "batch.yaml";
  std::ofstream(file) << "base: " << scenario_path("linear_siso") << "\n"
                      << "set: { duration_s: 0.5 }\n"
                      << "sweep: { controller.K_x: [3, 5] }\n";
  return file;
}

// --resume on a result store that exists but is empty (truncated to 0 bytes) or is no store at
// all is refused (exit 2, nothing run) and the file is left as it was, instead of being taken for
// a new batch and every run repeated.
TEST(Hardening, ResumeOfAnEmptyOrForeignResultStoreIsRefusedAndLeavesIt) {
  for (const std::string& content : {std::string(), std::string("not a database\n")}) {
    TempDir dir;
    const fs::path out = dir / "out";
    fs::create_directories(out);
    std::ofstream(out / "results.sqlite") << content;
    const auto batch =
        run_indisim({"batch", write_small_batch(dir).string(), "--out", out.string(), "--resume"},
                    dir.path(), 120);
    EXPECT_EQ(batch.exit_code, 2) << batch.standard_error;
    EXPECT_NE(batch.standard_error.find("results.sqlite"), std::string::npos)
        << batch.standard_error;
    EXPECT_TRUE(read_text(out / "results.sqlite") == content) << "the store was overwritten";
    EXPECT_FALSE(fs::exists(out / "results.csv"));
  }
}

}  // namespace
}  // namespace indisim::test
