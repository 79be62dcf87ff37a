// `indisim swap RUN NAME --at T`: asks the orchestrator of a running run to hand control to
// controller NAME at simulated time T and waits for its decision (SwapRequest, SwapDecision).
#pragma once

#include <optional>
#include <string>

#include "common/dds/node_support.hpp"
#include "common/time.hpp"

namespace indisim::orchestrator {

struct SwapAnswer {
  bool accepted = false;
  std::int64_t step = -1;  // the control step the swap takes effect at
  Nanoseconds t = 0;       // ns, its time
  std::string reason;      // why it was refused
};

/// Sends the request and waits up to `timeout_s` for the answer; nullopt when none came.
std::optional<SwapAnswer> request_swap(const dds::RunKey& run, const std::string& controller,
                                       Nanoseconds at, int domain, double timeout_s);

}  // namespace indisim::orchestrator
