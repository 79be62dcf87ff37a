// Local delivery of the step topics in one process (common/dds/local_delivery.hpp): a writer hands
// its samples to the readers in this process directly while they are all its readers, and writes
// through Fast DDS for good once a reader elsewhere matched, without losing, repeating or
// reordering a sample for the readers here.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "common/dds/node_support.hpp"
#include "common/dds/participant.hpp"
#include "idl/StepGrantPubSubTypes.h"

namespace indisim::dds {
namespace {

using namespace std::chrono_literals;

// The steps of the grants a reader took, in the order it took them.
struct Taken {
  std::mutex mutex;
  std::vector<std::int64_t> steps;
  void add(const StepGrant& grant) {
    std::lock_guard lock(mutex);
    steps.push_back(grant.step());
  }
  std::vector<std::int64_t> get() {
    std::lock_guard lock(mutex);
    return steps;
  }
};

template <class Condition>
bool eventually(Condition condition) {
  for (int i = 0; i < 1000 && !condition(); ++i) std::this_thread::sleep_for(10ms);
  return condition();
}

std::vector<std::int64_t> steps_from(std::int64_t first, std::int64_t last) {
  std::vector<std::int64_t> out;
  for (std::int64_t step = first; step <= last; ++step) out.push_back(step);
  return out;
}

// Five grants while the only reader is in this process go by local delivery; a reader elsewhere
// (a participant that is not local_only, as another process has, on the best-effort profile the
// writer offers) then matches, the writer turns to Fast DDS, and of the next five the local reader
// takes every one after the first five and the other reader all five, each in the order written.
TEST(LocalDelivery, WriterTurnsToDdsWhenAReaderElsewhereMatchesAndKeepsTheOrder) {
  Dispatcher dispatcher(Dispatcher::Mode::dedicated_thread);
  const std::uint32_t session = draw_session_id();
  Participant writing({0, session, "writer", true});
  Participant reading({0, session, "reader", true});
  Writer<StepGrant> writer(writing, writing.topic<StepGrantPubSubType>(), "step");
  Taken local, elsewhere;
  Reader<StepGrant> local_reader(reading, reading.topic<StepGrantPubSubType>(), "step", dispatcher,
                                 [&](const StepGrant& grant) { local.add(grant); });
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  StepGrant grant;
  grant.session(session);
  for (std::int64_t step = 0; step < 5; ++step) {
    grant.step(step);
    writer.write(grant);
    EXPECT_TRUE(writer.delivers_locally()) << step;
  }

  Participant other({0, session, "elsewhere", false});
  Reader<StepGrant> other_reader(other, other.topic<StepGrantPubSubType>(), "step_local",
                                 dispatcher, [&](const StepGrant& g) { elsewhere.add(g); });
  ASSERT_TRUE(eventually(
      [&] { return writer.matched_readers() == 2 && other_reader.matched_writers() == 1; }));
  for (std::int64_t step = 5; step < 10; ++step) {
    grant.step(step);
    writer.write(grant);
    EXPECT_FALSE(writer.delivers_locally()) << step;
  }
  ASSERT_TRUE(eventually([&] { return local.get().size() >= 10 && elsewhere.get().size() >= 5; }));
  std::this_thread::sleep_for(100ms);  // anything repeated would arrive by now
  dispatcher.stop();
  EXPECT_EQ(local.get(), steps_from(0, 9));
  EXPECT_EQ(elsewhere.get(), steps_from(5, 9));
}

}  // namespace
}  // namespace indisim::dds
