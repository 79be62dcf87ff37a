// `indisim node worker`: a host offering batch lanes. It publishes its WorkerOffer, serves one
// batch at a time (the first that requests a lane, until that batch stopped or fell silent), and
// runs each requested lane's plant, sensors and controller as its own children (they die with it;
// the shared memory of killed children is cleaned). A component that dies is reported in the
// lane's LaneState, so the batch fails the runs on that lane exactly as for a local lane, and
// restarts it under a new session.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "idl/LaneRequestPubSubTypes.h"
#include "idl/LaneStatePubSubTypes.h"
#include "idl/WorkerOfferPubSubTypes.h"
#include "orchestrator/process_supervisor.hpp"

namespace indisim::batch {

struct WorkerOptions {
  int domain = 0;
  int lanes = 1;
  std::filesystem::path log_dir;  // lane<slot>-<component>.log
};

class Worker {
 public:
  explicit Worker(WorkerOptions options);
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  std::uint32_t id() const { return id_; }
  /// Serves lanes until `stop()` returns true; then stops every lane.
  void serve(const std::function<bool()>& stop);

 private:
  struct Slot {
    std::uint32_t session = 0;  // served (or, after a death, last served) session; 0: none
    std::unique_ptr<orchestrator::ProcessSupervisor> supervisor;
  };
  struct Heard {
    LaneRequest request;
    std::chrono::steady_clock::time_point when;
  };
  void on_request(const LaneRequest& request);
  void step();
  void publish_state(std::uint32_t lane, std::uint32_t session, LaneCondition condition,
                     const std::string& reason);
  void publish_offer();
  /// Waits up to `grace_s` for the slot's children to exit, then kills them.
  void stop_slot(std::uint32_t lane, double grace_s);

  WorkerOptions options_;
  std::uint32_t id_;
  std::string host_;
  dds::Dispatcher dispatcher_{dds::Dispatcher::Mode::inline_in_listener};
  dds::Participant participant_;
  dds::Writer<WorkerOffer> offer_writer_;
  dds::Writer<LaneState> state_writer_;
  std::mutex mutex_;
  std::map<std::uint32_t, Heard> requests_;  // by lane slot
  std::unique_ptr<dds::Reader<LaneRequest>> request_reader_;
  std::vector<Slot> slots_;
  std::uint32_t batch_ = 0;  // the batch served (0: free)
  WorkerOffer offer_;
  std::chrono::steady_clock::time_point last_offer_;
};

}  // namespace indisim::batch
