// Lockstep integrity and crash semantics (docs/reference/outputs.md "summary.json"): every
// component sees each step exactly once, in order, from its own run (the counters each component
// reports in summary.json "lockstep"), in both modes and with two invocations running at once; an
// unstable design ends early with crashed true, status completed and exit 0, its last trace row at
// the crash instant.
#include <gtest/gtest.h>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// The plant integrates the commands of steps 0..N-2; the last one is held after the last row.
void expect_exact_lockstep(const std::string& summary, long long steps, const std::string& label) {
  const auto counters = lockstep_counters(summary);
  for (const std::string component :
       {"plant", "sensors", "controller:controller", "orchestrator"}) {
    ASSERT_TRUE(counters.count(component)) << label << ": no counters for " << component << "\n"
                                           << summary;
    const auto& c = counters.at(component);
    EXPECT_EQ(c.frames_in, component == "plant" ? steps - 1 : steps) << label << " " << component;
    EXPECT_EQ(c.out_of_order, 0) << label << " " << component;
    EXPECT_EQ(c.foreign, 0) << label << " " << component;
  }
}

// 1.5 s at T = 0.01 s is 150 steps: each of the four components took in exactly 150 frames (the
// plant integrated 149 commands), none out of order or from another run, whether they are four
// processes or one.
TEST(Lockstep, EveryComponentSeesEachStepOnceInOrderInBothModes) {
  TempDir dir;
  for (const std::string mode : {"processes", "inprocess"}) {
    const auto run = run_scenario(scenario_path("linear_siso"), dir / mode,
                                  {"--mode", mode, "--set", "duration_s=1.5"});
    ASSERT_EQ(run.exit_code, 0) << mode << ": " << run.standard_output << run.standard_error;
    const std::string summary = read_text(dir / mode / "summary.json");
    EXPECT_EQ(json_raw_field(summary, "steps"), "150") << mode;
    expect_exact_lockstep(summary, 150, mode);
  }
}

// Two invocations on the same DDS domain at the same time never mix samples: each gives the
// counters and the trace it gives alone (isolation by session id, docs/reference/environment.md).
TEST(Lockstep, SimultaneousInvocationsDoNotMixSamples) {
  TempDir dir;
  const std::vector<std::string> a{"--set", "duration_s=2", "--set", "controller.K_x=7"};
  const std::vector<std::string> b{"--set", "duration_s=2", "--set", "controller.K_x=3"};
  ASSERT_EQ(run_scenario(scenario_path("linear_siso"), dir / "a_alone", a).exit_code, 0);
  ASSERT_EQ(run_scenario(scenario_path("linear_siso"), dir / "b_alone", b).exit_code, 0);
  auto start = [&](const std::string& name, std::vector<std::string> extra) {
    fs::create_directories(dir / name);
    std::vector<std::string> arguments{"run", scenario_path("linear_siso"), "--out",
                                       (dir / name).string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return std::make_unique<IndisimProcess>(arguments, dir / name);
  };
  auto first = start("a_together", a);
  auto second = start("b_together", b);
  EXPECT_EQ(first->wait(120), 0) << first->standard_output() << first->standard_error();
  EXPECT_EQ(second->wait(120), 0) << second->standard_output() << second->standard_error();
  EXPECT_TRUE(read_text(dir / "a_together" / "trace.csv") ==
              read_text(dir / "a_alone" / "trace.csv"));
  EXPECT_TRUE(read_text(dir / "b_together" / "trace.csv") ==
              read_text(dir / "b_alone" / "trace.csv"));
  EXPECT_FALSE(read_text(dir / "a_alone" / "trace.csv") ==
               read_text(dir / "b_alone" / "trace.csv"));
  expect_exact_lockstep(read_text(dir / "a_together" / "summary.json"), 200, "a_together");
  expect_exact_lockstep(read_text(dir / "b_together" / "summary.json"), 200, "b_together");
}

// Checks the crash contract on a finished run: completed, crashed, exit 0, stopped before the full
// duration, every row but the last inside the envelope |x| <= x_max and the last one outside it (or
// NaN).
void expect_crash_at_last_row(const TempDir& dir, const std::string& name, const Completed& run,
                              std::size_t full_steps, double x_max) {
  EXPECT_EQ(run.exit_code, 0) << name << ": " << run.standard_output << run.standard_error;
  const std::string summary = read_text(dir / name / "summary.json");
  EXPECT_EQ(json_string_field(summary, "status"), "completed") << name;
  EXPECT_EQ(json_raw_field(summary, "crashed"), "true") << name;
  const Trace trace = read_trace(dir / name / "trace.csv");
  ASSERT_GT(trace.rows.size(), 1u) << name;
  EXPECT_LT(trace.rows.size(), full_steps) << name << ": the run did not stop early";
  EXPECT_EQ(json_raw_field(summary, "steps"), std::to_string(trace.rows.size())) << name;
  const std::size_t x = trace.column("x");
  for (std::size_t k = 0; k + 1 < trace.rows.size(); ++k) {
    ASSERT_LE(std::abs(trace.rows[k][x]), x_max)
        << name << ": already outside the envelope at row " << k;
  }
  const double last = trace.rows.back()[x];
  EXPECT_TRUE(!std::isfinite(last) || std::abs(last) > x_max) << name << ": last row x = " << last;
}

// A positive-feedback outer loop (K_x = -5 with F = 2) diverges like e^{(F+5)t}·…; it leaves |x| <=
// 1000 within a few seconds, and the run stops at that control instant instead of flying the 10 s.
TEST(Crash, DivergingDesignEndsEarlyAsCompletedAtTheCrashInstant) {
  TempDir dir;
  const auto run = run_scenario(scenario_path("linear_siso"), dir / "negative_gain",
                                {"--set", "controller.K_x=-5", "--set", "duration_s=10"});
  expect_crash_at_last_row(dir, "negative_gain", run, 1000, 1000.0);
}

// F = 50 (time constant 20 ms) sampled at T = 0.05 s is far beyond what INDI at this period can
// hold: the state grows by e^{2.5} per period and crosses the envelope in well under the 20 s of
// the run.
TEST(Crash, FastUnstablePlantAtCoarsePeriodEndsEarlyAsCompleted) {
  TempDir dir;
  const auto run = run_scenario(scenario_path("linear_siso"), dir / "fast_plant",
                                {"--mode", "inprocess", "--set", "plant.F=50", "--set",
                                 "controller.period_s=0.05", "--set", "duration_s=20"});
  expect_crash_at_last_row(dir, "fast_plant", run, 400, 1000.0);
}

}  // namespace
}  // namespace indisim::test
