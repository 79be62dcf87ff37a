// Where DDS callbacks do their work.
//
// Processes mode: work runs inline in the reader listener (the cheapest delivery path: a WaitSet
// costs about 20 us more per hop with Fast DDS 2.9). In-process mode every write is delivered
// synchronously in the writer's thread (Fast DDS intraprocess delivery), so inline work would
// recurse through the whole run (plant -> sensors -> controller -> plant ...). The dispatcher turns
// that recursion into a loop: work posted while the current thread is already running dispatched
// work is queued on that thread and run when the current item returns. In `dedicated_thread` mode
// all work runs on one thread owned by the dispatcher, so no work ever runs while Fast DDS holds a
// lock of another entity. Work posted from other threads (heartbeats, run control) joins that
// thread's local queue after the item running now: an in-process run is one unbroken chain of local
// work, and the orchestrator must still hear heartbeats while it lasts.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

namespace indisim::dds {

/// A unit of work that can be posted repeatedly (a reader with samples to take).
class DispatchTarget {
 public:
  virtual ~DispatchTarget() = default;
  virtual void process() = 0;
};

class Dispatcher {
 public:
  enum class Mode { inline_in_listener, dedicated_thread };
  explicit Dispatcher(Mode mode);
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  void post(DispatchTarget* target);
  /// Stops the dedicated thread after the queued work ran (no-op inline).
  void stop();

 private:
  void run_thread();
  void drain_local();

  Mode mode_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<DispatchTarget*> shared_queue_;
  std::atomic<bool> shared_waiting_{false};  // shared_queue_ is not empty
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace indisim::dds
