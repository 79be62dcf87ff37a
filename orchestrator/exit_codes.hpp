// Exit status of `indisim` (docs/reference/cli.md "Exit status"): 0 completed (also when the
// vehicle crashed), 2 bad configuration or usage (nothing was started), 1 a run that failed, 130
// interrupted by SIGINT.
#pragma once

namespace indisim {

inline constexpr int kExitCompleted = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInterrupted = 130;

}  // namespace indisim
