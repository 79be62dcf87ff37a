// Replays every input a fuzz target once crashed on (regressions/<target>/, scripts/fuzz keeps
// them) through the same entry point with the default compiler, so that each stays fixed in a
// build without clang: every one must load or be refused with a configuration error.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "tests/fuzz/fuzz_inputs.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> kept_inputs(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(INDISIM_FUZZ_REGRESSIONS) / target))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

void expect_configuration_answers(const std::string& target,
                                  const std::function<void(std::string_view)>& run_input) {
  const auto files = kept_inputs(target);
  ASSERT_FALSE(files.empty()) << "no kept input in regressions/" << target;
  for (const auto& file : files) {
    std::ifstream stream(file, std::ios::binary);
    const std::string input{std::istreambuf_iterator<char>(stream), {}};
    try {
      run_input(input);
    } catch (const indisim::config::ConfigError&) {
      // Refused with the key path: what the CLI turns into exit 2.
    } catch (const std::exception& error) {
      ADD_FAILURE() << file.filename() << ": " << error.what();
    }
  }
}

}  // namespace

// Each kept scenario input (file text, then NUL-separated --set overrides) loads or is refused
// with a configuration error, never another exception.
TEST(FuzzRegression, KeptScenarioInputsLoadOrAreConfigurationErrors) {
  const indisim::fuzz::ConfigCopy config(INDISIM_CONFIG_DIR);
  expect_configuration_answers("scenario_fuzzer", [&](std::string_view input) {
    indisim::fuzz::load_scenario_input(input, config.scenario_file());
  });
}

// Each kept batch file parses or is refused with a configuration error, never another exception.
TEST(FuzzRegression, KeptBatchInputsParseOrAreConfigurationErrors) {
  const indisim::fuzz::ConfigCopy config(INDISIM_CONFIG_DIR);
  expect_configuration_answers("batch_fuzzer", [&](std::string_view input) {
    indisim::fuzz::parse_batch_input(input, config.studies_directory());
  });
}

// NaN and both infinities are refused naming the key, wherever a number is read: an infinity
// passed the open range of `reference.value` and gave a trace of inf and NaN.
TEST(FuzzRegression, NonFiniteNumbersAreRefusedWithTheirKeyPath) {
  const indisim::fuzz::ConfigCopy config(INDISIM_CONFIG_DIR);
  std::ifstream stream(fs::path(INDISIM_CONFIG_DIR) / "scenarios/linear_siso.yaml");
  const std::string linear{std::istreambuf_iterator<char>(stream), {}};
  for (const std::string assignment :
       {"reference.value=.inf", "controller.K_x=-.inf", "plant.F=.nan"}) {
    const std::string key = assignment.substr(0, assignment.find('='));
    try {
      indisim::fuzz::load_scenario_input(linear + '\0' + assignment, config.scenario_file());
      ADD_FAILURE() << assignment << " was accepted";
    } catch (const indisim::config::ConfigError& error) {
      EXPECT_EQ(error.key_path(), key) << error.what();
    }
  }
}
