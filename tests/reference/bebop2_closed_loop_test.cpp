// The closed loop without DDS (closed_loop.hpp) is the co-simulation: its rows equal the trace of
// `indisim run` on the Bebop 2 scenario (in process, 1 s, every truth and command column parsed
// back from trace.csv's shortest round-trip doubles, compared exactly), so the reference tests that
// use it prove what `indisim run` would give.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "closed_loop.hpp"

namespace indisim::test {
namespace {

TEST(Bebop2ClosedLoop, RowsEqualTheCoSimulationTrace) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("indisim_bebop2_closed_loop_" + std::to_string(::getpid()));
  const std::string command = std::string(INDISIM_BINARY) + " run " + INDISIM_CONFIG_DIR +
                              "/scenarios/bebop_two_rotor_loss.yaml --mode inprocess --set "
                              "duration_s=1.2 --set timeouts.step_s=60 --out " +
                              out.string() + " > " + out.string() + ".log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto loop = run_closed_loop("bebop_two_rotor_loss", {"duration_s=1.2"});

  std::ifstream trace(out / "trace.csv");
  std::string line;
  std::getline(trace, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string cell; std::getline(names, cell, ',');) header.push_back(cell);
  std::size_t row = 0;
  while (std::getline(trace, line)) {
    std::vector<double> values;
    std::stringstream cells(line);
    // in_charge names a controller slot; every other column is a number.
    for (std::string cell; std::getline(cells, cell, ',');)
      values.push_back(header[values.size()] == "in_charge" ? 0.0 : std::stod(cell));
    ASSERT_LT(row, loop.truth_rows.size());
    for (std::size_t i = 0; i < loop.truth.size(); ++i) {
      const auto column = std::find(header.begin(), header.end(), column_name(loop.truth[i]));
      ASSERT_NE(column, header.end());
      EXPECT_EQ(values[column - header.begin()], loop.truth_rows[row][i])
          << loop.truth[i].name << " row " << row;
    }
    for (std::size_t i = 0; i < loop.actuators.size(); ++i) {
      const auto column =
          std::find(header.begin(), header.end(), column_name(loop.actuators[i], "_cmd"));
      ASSERT_NE(column, header.end());
      EXPECT_EQ(values[column - header.begin()], loop.command_rows[row][i]) << "row " << row;
    }
    ++row;
  }
  EXPECT_EQ(row, loop.truth_rows.size());
  EXPECT_EQ(row, 600u);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace indisim::test
