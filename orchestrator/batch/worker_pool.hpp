// The batch side of the worker rendezvous (worker_protocol.hpp): finds free workers, asks them to
// start and stop lanes, and tells each remote lane when its components died or its worker fell
// silent. One pool per batch; its heartbeat thread republishes the requests every 250 ms, so a
// worker stops the lanes of a batch that was killed.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "common/dds/participant.hpp"
#include "idl/LaneRequestPubSubTypes.h"
#include "idl/LaneStatePubSubTypes.h"
#include "idl/WorkerOfferPubSubTypes.h"
#include "orchestrator/batch/lane.hpp"

namespace indisim::batch {

class WorkerPool {
 public:
  struct Worker {
    std::uint32_t id = 0;
    std::string host;
    int lanes = 0;
  };

  /// `batch`: this batch's session id (claims and requests carry it).
  WorkerPool(int domain, std::uint32_t batch);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Waits up to `timeout_s` (or until `interrupted()`) for `count` free workers; returns the
  /// workers found, ordered by id (fewer than `count` when the time ran out).
  std::vector<Worker> wait_for(int count, double timeout_s,
                               const std::function<bool()>& interrupted);
  /// Asks `worker` to run its lane slot `lane` for `session` (0: stop it).
  void request(std::uint32_t worker, std::uint32_t lane, std::uint32_t session);
  /// Why the components of (worker, lane) serving `session` stopped, once; nullopt while they
  /// serve.
  std::optional<std::string> lost(std::uint32_t worker, std::uint32_t lane, std::uint32_t session);
  /// True when `worker` fell silent or serves another batch.
  bool gone(std::uint32_t worker) const;
  /// True when `worker` was heard within the last two of its heartbeats and serves no other batch.
  bool answering(std::uint32_t worker) const;

 private:
  struct Heard {
    WorkerOffer offer;
    std::chrono::steady_clock::time_point when;
  };
  void on_offer(const WorkerOffer& offer);
  void on_state(const LaneState& state);
  bool gone_locked(std::uint32_t worker) const;
  void heartbeat_loop();

  std::uint32_t batch_;
  dds::Dispatcher dispatcher_{dds::Dispatcher::Mode::inline_in_listener};
  dds::Participant participant_;
  mutable std::mutex mutex_;
  std::map<std::uint32_t, Heard> offers_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, LaneState> states_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, LaneRequest> requests_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> reported_;  // session told lost
  dds::Writer<LaneRequest> request_writer_;
  std::unique_ptr<dds::Reader<WorkerOffer>> offer_reader_;
  std::unique_ptr<dds::Reader<LaneState>> state_reader_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

/// A lane whose components a worker runs: slot `lane` of `worker` in `pool`.
class RemoteHost final : public LaneHost {
 public:
  RemoteHost(WorkerPool& pool, WorkerPool::Worker worker, std::uint32_t lane)
      : pool_(pool), worker_(std::move(worker)), lane_(lane) {}
  void start(std::uint32_t session) override;
  std::optional<std::string> check() override;
  void stop() override;
  bool gone() const override { return pool_.gone(worker_.id); }
  bool answering() const override { return pool_.answering(worker_.id); }
  std::string where() const override;

 private:
  WorkerPool& pool_;
  WorkerPool::Worker worker_;
  std::uint32_t lane_;
  std::uint32_t session_ = 0;
};

}  // namespace indisim::batch
