// load_scenario_input in a file of its own: it links every component's loader, which the batch
// target does not need.
#include <fstream>
#include <string>
#include <vector>

#include "orchestrator/component_builders.hpp"
#include "tests/fuzz/fuzz_inputs.hpp"

namespace fs = std::filesystem;

namespace indisim::fuzz {

void load_scenario_input(std::string_view input, const fs::path& scenario_file) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t nul = input.find('\0'); nul != std::string_view::npos;
       nul = input.find('\0', start)) {
    parts.emplace_back(input.substr(start, nul - start));
    start = nul + 1;
  }
  parts.emplace_back(input.substr(start));
  std::ofstream(scenario_file, std::ios::binary | std::ios::trunc) << parts.front();
  const std::vector<std::string> sets(parts.begin() + 1, parts.end());
  orchestrator::load_scenario_file(scenario_file.string(), sets, {});
}

}  // namespace indisim::fuzz
