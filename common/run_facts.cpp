#include "common/run_facts.hpp"

#include <stdexcept>

namespace indisim {

bool RunFacts::has_block(std::string_view path) const {
  for (const auto& block : blocks) {
    if (block.path == path) return true;
  }
  return false;
}

const ConfigBlock& RunFacts::block(std::string_view path) const {
  for (const auto& block : blocks) {
    if (block.path == path) return block;
  }
  throw std::out_of_range("the run's facts hold no block " + std::string(path));
}

}  // namespace indisim
