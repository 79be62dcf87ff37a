// summary.json "timing" (docs/reference/outputs.md): each component's wall time inside its library
// calls, summed over the run, and the in-process overhead ratio. It is a measurement, never a
// result: the trace bytes are the same with the clock switched off (INDISIM_TEST_NO_TIMING=1) and
// in either mode.
#include <gtest/gtest.h>

#include <cstdlib>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

struct Timing {
  double wall_time_s = 0, plant_s = 0, sensors_s = 0, controller_s = 0, trace_s = 0;
  std::string overhead_ratio;  // as printed: a number or null
};

Timing timing_of(const fs::path& out) {
  const std::string json = read_text(out / "summary.json");
  const auto number = [&](const std::string& key) {
    const std::string text = json_raw_field(json, key);
    EXPECT_NE(text, "<missing>") << key;
    return text == "<missing>" ? -1.0 : std::stod(text);
  };
  std::string ratio = json_raw_field(json, "overhead_ratio");
  ratio.erase(ratio.find_last_not_of(' ') + 1);  // the field is the last of its object: "null }"
  return Timing{number("wall_time_s"),  number("plant_s"), number("sensors_s"),
                number("controller_s"), number("trace_s"), ratio};
}

// Runs the 2 s Citation 3211 (1 kHz truth grid, every component busy each step) in `mode`; with
// `timed` false the test-only switch turns every clock off.
Timing citation_run(const fs::path& out, const std::string& mode, bool timed) {
  if (!timed) setenv("INDISIM_TEST_NO_TIMING", "1", 1);
  const auto run =
      run_scenario(scenario_path("citation_3211"), out, {"--set", "duration_s=2", "--mode", mode});
  unsetenv("INDISIM_TEST_NO_TIMING");
  EXPECT_EQ(run.exit_code, 0) << run.standard_output << run.standard_error;
  return timing_of(out);
}

// In process the components run one after another on one thread between the first step and the
// last, so every sum is positive, they add up to at most the wall time, and the ratio printed is
// that wall time over their sum (checked to print precision).
TEST(Timing, InProcessSumsAreWithinTheWallTimeAndGiveTheOverheadRatio) {
  TempDir dir;
  const Timing t = citation_run(dir / "inprocess", "inprocess", true);
  EXPECT_GT(t.plant_s, 0);
  EXPECT_GT(t.sensors_s, 0);
  EXPECT_GT(t.controller_s, 0);
  EXPECT_GT(t.trace_s, 0);
  const double components_s = t.plant_s + t.sensors_s + t.controller_s;
  EXPECT_LE(components_s, t.wall_time_s);
  ASSERT_NE(t.overhead_ratio, "null");
  EXPECT_NEAR(std::stod(t.overhead_ratio), t.wall_time_s / components_s,
              1e-12 * t.wall_time_s / components_s);
}

// In processes mode each component reports its own sum, each within the wall time of the run it
// served, and there is no ratio (the components overlap).
TEST(Timing, ProcessesModeReportsEachComponentsSumAndNoRatio) {
  TempDir dir;
  const Timing t = citation_run(dir / "processes", "processes", true);
  for (const double component_s : {t.plant_s, t.sensors_s, t.controller_s}) {
    EXPECT_GT(component_s, 0);
    EXPECT_LE(component_s, t.wall_time_s);
  }
  EXPECT_GT(t.trace_s, 0);
  EXPECT_EQ(t.overhead_ratio, "null");
}

// With every clock off (the sums stay 0, so the switch reached every component of both modes)
// the trace has the same bytes as a timed run, in process and in processes.
TEST(Timing, SwitchingTheClocksOffChangesNoTraceByte) {
  TempDir dir;
  citation_run(dir / "timed", "inprocess", true);
  const std::string timed = read_text(dir / "timed" / "trace.csv");
  ASSERT_EQ(std::count(timed.begin(), timed.end(), '\n'), 201);  // 200 rows and the header
  for (const std::string mode : {"inprocess", "processes"}) {
    const Timing t = citation_run(dir / mode, mode, false);
    EXPECT_EQ(t.plant_s + t.sensors_s + t.controller_s + t.trace_s, 0) << mode;
    EXPECT_EQ(t.overhead_ratio, "null") << mode;
    EXPECT_TRUE(read_text(dir / mode / "trace.csv") == timed) << mode << " differs";
  }
}

}  // namespace
}  // namespace indisim::test
