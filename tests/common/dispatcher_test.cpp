// The dispatcher's ordering guarantees, without DDS.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "common/dds/dispatcher.hpp"

namespace indisim::dds {
namespace {

// A target that re-posts itself a fixed number of times, as an in-process lockstep chain does
// (plant -> sensors -> controller -> plant ...), each link taking a little time.
class Chain final : public DispatchTarget {
 public:
  Chain(Dispatcher& dispatcher, int links) : dispatcher_(dispatcher), remaining_(links) {}
  void process() override {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (--remaining_ > 0) dispatcher_.post(this);
    ++done_;
  }
  std::atomic<int> done_{0};

 private:
  Dispatcher& dispatcher_;
  int remaining_;
};

class Flag final : public DispatchTarget {
 public:
  void process() override { ran_at_ = chain_->done_.load(); }
  const Chain* chain_ = nullptr;
  std::atomic<int> ran_at_{-1};
};

// Work posted from another thread (a heartbeat) runs while a long chain of locally posted work is
// still going, not after it: the chain here lasts 400 links (about 0.4 s), the heartbeat is posted
// after about 50 links and must run before the chain's last link.
TEST(Dispatcher, WorkFromOtherThreadsRunsDuringALongLocalChain) {
  Dispatcher dispatcher(Dispatcher::Mode::dedicated_thread);
  Chain chain(dispatcher, 400);
  Flag heartbeat;
  heartbeat.chain_ = &chain;
  dispatcher.post(&chain);
  while (chain.done_ < 50) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  dispatcher.post(&heartbeat);
  while (chain.done_ < 400) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  dispatcher.stop();
  ASSERT_GE(heartbeat.ran_at_.load(), 0);
  EXPECT_LT(heartbeat.ran_at_.load(), 400);
}

}  // namespace
}  // namespace indisim::dds
