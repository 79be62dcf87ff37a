#include "common/busy_time.hpp"

#include <cstdlib>
#include <cstring>

namespace indisim {

bool timing_enabled() {
  static const bool enabled = [] {
    const char* value = std::getenv("INDISIM_TEST_NO_TIMING");
    return value == nullptr || std::strcmp(value, "1") != 0;
  }();
  return enabled;
}

}  // namespace indisim
