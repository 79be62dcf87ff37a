// The dispatcher's ordering guarantees, without DDS.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>

#include "common/dds/dispatcher.hpp"
#include "tests/heap_in_use.hpp"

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

// A chain of work without pause that notes the heap in use at its last link.
class Tally final : public DispatchTarget {
 public:
  Tally(Dispatcher& dispatcher, int links) : dispatcher_(dispatcher), remaining_(links) {}
  void process() override {
    if (--remaining_ > 0) {
      dispatcher_.post(this);
    } else {
      heap_at_end_ = heap_in_use();
      done_ = true;
    }
  }
  std::atomic<std::size_t> heap_at_end_{0};
  std::atomic<bool> done_{false};

 private:
  Dispatcher& dispatcher_;
  int remaining_;
};

// A chain of 10^6 links (an in-process run of about 10^5 steps) holds no memory for the links that
// already ran: keeping them would take 8 bytes a link, 8 MB; the heap may grow by at most 1 MB
// (the queue's block and the allocator's own bookkeeping need a few kB).
TEST(Dispatcher, ALongLocalChainKeepsNoMemoryForTheWorkThatRan) {
  for (const auto mode :
       {Dispatcher::Mode::inline_in_listener, Dispatcher::Mode::dedicated_thread}) {
    Dispatcher dispatcher(mode);
    Tally chain(dispatcher, 1'000'000);
    const std::size_t before = heap_in_use();
    dispatcher.post(&chain);
    while (!chain.done_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_LT(chain.heap_at_end_.load(), before + (1u << 20));
  }
}

}  // namespace
}  // namespace indisim::dds
