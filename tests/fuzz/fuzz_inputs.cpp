#include "tests/fuzz/fuzz_inputs.hpp"

#include <stdlib.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "orchestrator/batch/batch_spec.hpp"

namespace fs = std::filesystem;

namespace indisim::fuzz {

ConfigCopy::ConfigCopy(const fs::path& config_directory) {
  std::string pattern = (fs::temp_directory_path() / "indisim_fuzz_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed: " + pattern);
  root_ = pattern;
  fs::copy(config_directory, root_ / "config", fs::copy_options::recursive);
}

ConfigCopy::~ConfigCopy() {
  std::error_code ignored;
  fs::remove_all(root_, ignored);
}

void parse_batch_input(std::string_view input, const fs::path& directory) {
  const batch::BatchSpec spec = batch::parse_batch(std::string(input), directory);
  const std::uint64_t count = spec.run_count();
  for (std::uint64_t index = 0; index < count && index < kMaxPoints; ++index) spec.point(index);
}

}  // namespace indisim::fuzz
