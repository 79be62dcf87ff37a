// libFuzzer target, built twice (CMakeLists.txt): scenario_fuzzer, the scenario loader with --set
// overrides, and batch_fuzzer (INDISIM_FUZZ_BATCH), the batch file parser. fuzz_inputs.hpp says
// what an input is and what counts as a finding; scripts/fuzz builds and runs them.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "common/config.hpp"
#include "tests/fuzz/fuzz_inputs.hpp"

namespace {

std::unique_ptr<indisim::fuzz::ConfigCopy> config;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  config = std::make_unique<indisim::fuzz::ConfigCopy>(INDISIM_CONFIG_DIR);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  try {
#ifdef INDISIM_FUZZ_BATCH
    indisim::fuzz::parse_batch_input(input, config->studies_directory());
#else
    indisim::fuzz::load_scenario_input(input, config->scenario_file());
#endif
  } catch (const indisim::config::ConfigError&) {
    // The answer to a bad input: exit 2 naming the key path.
  }
  return 0;
}
