// trace.csv as docs/reference/outputs.md fixes it, written through the formatter thread: every row
// in order, every double round-tripping exactly, the stale flags between the measurements and the
// commands, the controller in charge after the commands and the standby's own command last,
// whatever the number of rows relative to the writer's blocks and queue.
#include "orchestrator/trace_writer.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace indisim::orchestrator {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

// A value that needs all 17 significant digits, different in every row and column.
double value_at(int row, int column) {
  return (row + 1) / 3.0 + column * 1e-3 - 1.0 / 7.0;
}

// 5000 rows: more than the blocks the writer queues before the simulation thread waits, and not a
// whole number of blocks, so the hand-over, the back-pressure and the final partial block all run.
TEST(TraceWriter, WritesEveryRowInOrderWithExactValuesAcrossBlocks) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("indisim_trace_writer_test_" + std::to_string(::getpid()) + ".csv");
  const SignalLayout truth(std::vector<SignalInfo>{{"x", "m"}, {"y", ""}});
  const SignalLayout references(std::vector<SignalInfo>{{"x", "m"}});
  const SignalLayout actuators(std::vector<SignalInfo>{{"u", "rad"}});
  constexpr int kRows = 5000;
  {
    TraceWriter writer(file, truth, references, truth, actuators, {}, {"shadow"});
    for (int k = 0; k < kRows; ++k) {
      const std::vector<double> x_y = {value_at(k, 0), value_at(k, 1)};
      const std::vector<double> reference = {value_at(k, 2)};
      const std::vector<double> measured = {value_at(k, 3), value_at(k, 4)};
      const std::vector<std::uint8_t> stale = {static_cast<std::uint8_t>(k % 2), 0};
      const std::vector<double> command = {value_at(k, 5)};
      const std::vector<double> standby = {value_at(k, 6)};
      writer.write_row(k * 10'000'000LL, x_y, reference, measured, stale, command, {},
                       k < kRows / 2 ? "controller" : "shadow", standby);
    }
    writer.close();
  }
  std::ifstream in(file);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line,
            "t,x_m,y,x_ref_m,x_meas_m,y_meas,x_stale,y_stale,u_cmd_rad,in_charge,u_cmd_rad@shadow");
  int k = 0;
  for (; std::getline(in, line); ++k) {
    const auto fields = split(line);
    ASSERT_EQ(fields.size(), 11u) << line;
    EXPECT_EQ(fields[0], format_seconds_exact(k * 10'000'000LL));
    for (int column = 0; column < 5; ++column) {
      EXPECT_EQ(std::strtod(fields[static_cast<std::size_t>(1 + column)].c_str(), nullptr),
                value_at(k, column))
          << "row " << k << " column " << column;
    }
    EXPECT_EQ(fields[6], k % 2 ? "1" : "0");
    EXPECT_EQ(fields[7], "0");
    EXPECT_EQ(std::strtod(fields[8].c_str(), nullptr), value_at(k, 5)) << "row " << k;
    EXPECT_EQ(fields[9], k < kRows / 2 ? "controller" : "shadow");
    EXPECT_EQ(std::strtod(fields[10].c_str(), nullptr), value_at(k, 6)) << "row " << k;
  }
  EXPECT_EQ(k, kRows);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace indisim::orchestrator
