// `indisim plot RUN_DIR` draws a run's time histories from its trace.csv and summary.json: three
// PNGs whose sizes follow from the run's signals (1200 px wide, 100 + 250 px per row of panels, as
// docs/reference/cli.md fixes them) and that hold a drawing, not one flat colour.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/integration/indisim_process.hpp"
#include "tests/integration/png_image.hpp"

namespace indisim::test {
namespace {

// Panels a figure holds `rows` rows of: 100 px of title and margins, 250 px a row.
std::uint32_t height_for_rows(std::size_t rows) {
  return static_cast<std::uint32_t>(100 + 250 * rows);
}

// Counts the trace's header columns by their role (docs/reference/outputs.md): one `_stale` flag
// per truth signal, `<sig>_ref...` per reference, `<act>_cmd...` per actuator (without `@NAME`).
struct Columns {
  std::size_t truth = 0, references = 0, actuators = 0;
};
Columns columns_of(const Trace& trace) {
  Columns out;
  for (const auto& name : trace.columns) {
    if (name.size() > 6 && name.ends_with("_stale")) ++out.truth;
    if (name.find("_ref") != std::string::npos) ++out.references;
    if (name.find("_cmd") != std::string::npos && name.find('@') == std::string::npos)
      ++out.actuators;
  }
  return out;
}

void expect_drawing(const fs::path& png, std::uint32_t height) {
  const PngImage image = read_png(png);
  ASSERT_TRUE(image.valid) << png;
  EXPECT_EQ(image.width, 1200u) << png;
  EXPECT_EQ(image.height, height) << png;
  // White paper, black text and at least the line colours of truth and reference or measurement.
  EXPECT_GT(image.colours, 3) << png;
}

// The Citation 3211 run (seed 000; 10 s of it): three references (phi, theta, beta), so
// plot_tracking.png has three rows; plot_commands.png one row per surface; plot_measurements.png
// ceil(truth / 3) rows.
TEST(Plot, CitationRunGivesTrackingMeasurementAndCommandFigures) {
  TempDir dir;
  const fs::path out = dir.path() / "citation";
  ASSERT_EQ(run_scenario(scenario_path("citation_3211"), out,
                         {"--mode", "inprocess", "--set", "duration_s=10"})
                .exit_code,
            0);
  const auto plotted = run_indisim({"plot", out.string()}, dir.path());
  ASSERT_EQ(plotted.exit_code, 0) << plotted.standard_error;
  const Columns columns = columns_of(read_trace(out / "trace.csv"));
  EXPECT_EQ(columns.references, 3u);
  expect_drawing(out / "plot_tracking.png", height_for_rows(columns.references));
  expect_drawing(out / "plot_measurements.png", height_for_rows((columns.truth + 2) / 3));
  expect_drawing(out / "plot_commands.png", height_for_rows(columns.actuators));
}

// The missile run of the live-swap study (seed 002; INDI -> PI at 2.5 s -> INDI at 5 s) drawn for
// `--signals q,delta_e`: one tracking panel (q), the measurements of q and delta_e in one row, one
// command panel; a signal the run does not have is refused with exit 2, naming it.
TEST(Plot, MissileRunWithSwapsDrawsTheChosenSignals) {
  TempDir dir;
  const fs::path out = dir.path() / "missile";
  ASSERT_EQ(run_scenario(scenario_path("missile_pitch_rate"), out,
                         {"--mode", "inprocess", "--swap", "2.5:pi_incremental,5:indi_rate"})
                .exit_code,
            0);
  const auto plotted = run_indisim({"plot", out.string(), "--signals", "q,delta_e"}, dir.path());
  ASSERT_EQ(plotted.exit_code, 0) << plotted.standard_error;
  expect_drawing(out / "plot_tracking.png", height_for_rows(1));
  expect_drawing(out / "plot_measurements.png", height_for_rows(1));
  expect_drawing(out / "plot_commands.png", height_for_rows(1));

  const auto refused = run_indisim({"plot", out.string(), "--signals", "q,nz"}, dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.standard_error.find("nz"), std::string::npos) << refused.standard_error;
  EXPECT_EQ(run_indisim({"plot", dir.path().string()}, dir.path()).exit_code, 2)
      << "a directory without a run";
}

}  // namespace
}  // namespace indisim::test
