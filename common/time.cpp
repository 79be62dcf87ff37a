#include "common/time.hpp"

#include <cstdio>
#include <cstdlib>

namespace indisim {

std::string format_seconds_exact(Nanoseconds t) {
  const bool negative = t < 0;
  const std::uint64_t magnitude =
      negative ? static_cast<std::uint64_t>(-(t + 1)) + 1u : static_cast<std::uint64_t>(t);
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%s%llu.%09llu", negative ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1'000'000'000u),
                static_cast<unsigned long long>(magnitude % 1'000'000'000u));
  return buffer;
}

}  // namespace indisim
