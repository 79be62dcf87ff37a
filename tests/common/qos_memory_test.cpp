// What a sample kept in a writer's history costs on the run control profile (config/qos.xml): a
// lane's orchestrator keeps the run control samples of many runs while their instances wait to be
// unregistered, so the cost of each decides how much the batch process grows.
#include <gtest/gtest.h>

#include <cstdint>

#include "common/dds/node_support.hpp"
#include "common/dds/participant.hpp"
#include "idl/RunControlPubSubTypes.h"
#include "tests/heap_in_use.hpp"

namespace indisim::dds {
namespace {

// A kept run control sample costs its own size and the history's bookkeeping (the change, its
// place in the instance's list and the instance's entry: well under 2 kB), not the largest sample
// its type could describe: about 267 kB for RunControl (100 configuration blocks and 100 signals of
// each kind, strings of 255 bytes, as Fast DDS bounds unbounded sequences and strings), which a
// writer that preallocates its samples takes for each. Each sample here is the RUN_END of a run of
// its own, as a lane's writer keeps them, and serialises to about 100 bytes; no reader
// acknowledges them, so the writer keeps every one. The first half of them fill what the writer
// allocates up front (Fast DDS's default of 100 samples); the second half is measured.
TEST(QosMemory, AKeptRunControlSampleCostsItsOwnSizeNotItsTypesLargest) {
  Participant participant({0, draw_session_id(), "qos_memory_test", false});
  Writer<RunControl> writer(participant, participant.topic<RunControlPubSubType>(), "control");
  constexpr int kSamples = 256;
  RunControl sample;
  sample.session(1);
  sample.command(RUN_END);
  ASSERT_LT(RunControl::getCdrSerializedSize(sample), 256u);
  std::int64_t half = 0;
  for (int run = 0; run < kSamples; ++run) {
    if (run == kSamples / 2) half = static_cast<std::int64_t>(heap_in_use());
    sample.run(static_cast<std::uint32_t>(run));
    writer.write(sample);
  }
  const double per_sample =
      static_cast<double>(static_cast<std::int64_t>(heap_in_use()) - half) / (kSamples / 2);
  EXPECT_LT(per_sample, 2048.0) << "heap bytes per kept run control sample";
}

}  // namespace
}  // namespace indisim::dds
