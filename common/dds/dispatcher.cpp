#include "common/dds/dispatcher.hpp"

namespace indisim::dds {
namespace {

// Per-thread trampoline state: set while this thread runs dispatched work, with the work it posted.
// A queue that lets go of each item as it runs: an in-process run is one chain from its first step
// to its last (about ten items a step), and a list that kept what already ran would grow by about
// 80 bytes a step, 800 MB over 10^7 steps.
struct ThreadQueue {
  const Dispatcher* owner = nullptr;
  std::deque<DispatchTarget*> pending;
};
thread_local ThreadQueue this_thread_queue;

}  // namespace

Dispatcher::Dispatcher(Mode mode) : mode_(mode) {
  if (mode_ == Mode::dedicated_thread) thread_ = std::thread([this] { run_thread(); });
}

Dispatcher::~Dispatcher() {
  stop();
}

void Dispatcher::stop() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    shared_queue_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

void Dispatcher::drain_local() {
  auto& queue = this_thread_queue.pending;
  while (!queue.empty()) {
    DispatchTarget* target = queue.front();
    queue.pop_front();
    target->process();
    // Only the dedicated thread drains a dedicated dispatcher, so this takes work posted from
    // other threads into the chain instead of leaving it until the chain ends.
    if (mode_ == Mode::dedicated_thread && shared_waiting_.load(std::memory_order_acquire)) {
      std::lock_guard lock(mutex_);
      queue.insert(queue.end(), shared_queue_.begin(), shared_queue_.end());
      shared_queue_.clear();
      shared_waiting_.store(false, std::memory_order_release);
    }
  }
}

void Dispatcher::post(DispatchTarget* target) {
  if (this_thread_queue.owner == this) {
    this_thread_queue.pending.push_back(target);
    return;
  }
  if (mode_ == Mode::dedicated_thread) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;  // after stop() nothing runs: the targets may be about to be destroyed
      shared_queue_.push_back(target);
      shared_waiting_.store(true, std::memory_order_release);
    }
    wake_.notify_one();
    return;
  }
  if (this_thread_queue.owner != nullptr) {
    // Running another dispatcher's work on this thread (several in one process): queue there too.
    this_thread_queue.pending.push_back(target);
    return;
  }
  this_thread_queue.owner = this;
  target->process();
  drain_local();
  this_thread_queue.owner = nullptr;
}

void Dispatcher::run_thread() {
  this_thread_queue.owner = this;
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || !shared_queue_.empty(); });
    if (shared_queue_.empty()) break;
    DispatchTarget* target = shared_queue_.front();
    shared_queue_.pop_front();
    shared_waiting_.store(!shared_queue_.empty(), std::memory_order_release);
    lock.unlock();
    target->process();
    drain_local();
    lock.lock();
  }
  this_thread_queue.owner = nullptr;
}

}  // namespace indisim::dds
