// Simulation time: int64 nanoseconds everywhere (docs/reference/README.md "Conventions").
// Sample times such as 0.0192 s and delays such as 0.0397 s are exact in ns, and instants are
// computed as n * period, never by accumulating floating-point steps.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace indisim {

using Nanoseconds = std::int64_t;

inline constexpr Nanoseconds kNanosecondsPerSecond = 1'000'000'000;

/// Converts a duration given in seconds (configuration) to ns, rounded to nearest.
inline Nanoseconds seconds_to_ns(double seconds) {
  return static_cast<Nanoseconds>(std::llround(seconds * 1e9));
}

/// Converts ns to seconds for use in model equations; exact for |t| < 2^53 ns (104 days).
inline double ns_to_seconds(Nanoseconds t) {
  return static_cast<double>(t) * 1e-9;
}

/// Prints t exactly as seconds with 9 decimals ("12.019200000"), for trace.csv.
std::string format_seconds_exact(Nanoseconds t);

/// Largest integer n with n * period <= t (floor division that is also right for negative t).
inline std::int64_t floor_div(Nanoseconds t, Nanoseconds period) {
  std::int64_t q = t / period;
  if ((t % period != 0) && ((t < 0) != (period < 0))) --q;
  return q;
}

/// Smallest integer n with n * period >= t.
inline std::int64_t ceil_div(Nanoseconds t, Nanoseconds period) {
  return -floor_div(-t, period);
}

}  // namespace indisim
