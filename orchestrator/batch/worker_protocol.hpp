// The rendezvous of batches and workers (`indisim node worker`) over DDS: a worker publishes its
// WorkerOffer, a batch claims its lane slots with LaneRequests, the worker answers each with a
// LaneState. All three topics live in one partition of their own, apart from every session.
#pragma once

#include <chrono>

namespace indisim::batch {

inline constexpr char kWorkerPartition[] = "indisim-workers";
/// WorkerOffer and LaneRequest samples are republished this often (heartbeat field + 1)...
inline constexpr std::chrono::milliseconds kWorkerHeartbeat{250};
/// ...and their sender counts as gone after this silence (the participant lease, config/qos.xml).
inline constexpr std::chrono::milliseconds kWorkerSilence{2000};

}  // namespace indisim::batch
