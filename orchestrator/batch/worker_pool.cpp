#include "orchestrator/batch/worker_pool.hpp"

#include <spdlog/spdlog.h>

#include "orchestrator/batch/worker_protocol.hpp"

namespace indisim::batch {

using Clock = std::chrono::steady_clock;

WorkerPool::WorkerPool(int domain, std::uint32_t batch)
    : batch_(batch),
      participant_(dds::ParticipantOptions{domain, 0, "batch", false}, kWorkerPartition),
      request_writer_(participant_, participant_.topic<LaneRequestPubSubType>(), "status") {
  offer_reader_ = std::make_unique<dds::Reader<WorkerOffer>>(
      participant_, participant_.topic<WorkerOfferPubSubType>(), "status", dispatcher_,
      [this](const WorkerOffer& offer) { on_offer(offer); });
  state_reader_ = std::make_unique<dds::Reader<LaneState>>(
      participant_, participant_.topic<LaneStatePubSubType>(), "status", dispatcher_,
      [this](const LaneState& state) { on_state(state); });
  thread_ = std::thread([this] { heartbeat_loop(); });
}

WorkerPool::~WorkerPool() {
  stopping_ = true;
  thread_.join();
  // Stop every lane still requested, so the workers are free at once rather than after the
  // silence.
  std::lock_guard lock(mutex_);
  for (auto& [slot, request] : requests_) {
    if (request.session() == 0) continue;
    request.session(0);
    request.heartbeat(request.heartbeat() + 1);
    request_writer_.write(request);
  }
  dispatcher_.stop();
  offer_reader_.reset();
  state_reader_.reset();
}

void WorkerPool::on_offer(const WorkerOffer& offer) {
  std::lock_guard lock(mutex_);
  auto [found, inserted] = offers_.try_emplace(offer.worker(), Heard{offer, Clock::now()});
  if (!inserted && found->second.offer.heartbeat() != offer.heartbeat())
    found->second = Heard{offer, Clock::now()};
}

void WorkerPool::on_state(const LaneState& state) {
  std::lock_guard lock(mutex_);
  states_[{state.worker(), state.lane()}] = state;
}

bool WorkerPool::gone_locked(std::uint32_t worker) const {
  const auto found = offers_.find(worker);
  if (found == offers_.end()) return true;
  const auto& offer = found->second.offer;
  return Clock::now() - found->second.when > kWorkerSilence ||
         (offer.batch() != 0 && offer.batch() != batch_);
}

bool WorkerPool::gone(std::uint32_t worker) const {
  std::lock_guard lock(mutex_);
  return gone_locked(worker);
}

bool WorkerPool::answering(std::uint32_t worker) const {
  std::lock_guard lock(mutex_);
  const auto found = offers_.find(worker);
  return !gone_locked(worker) && Clock::now() - found->second.when <= 2 * kWorkerHeartbeat;
}

std::vector<WorkerPool::Worker> WorkerPool::wait_for(int count, double timeout_s,
                                                     const std::function<bool()>& interrupted) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  std::vector<Worker> found;
  while (true) {
    found.clear();
    {
      std::lock_guard lock(mutex_);
      for (const auto& [id, heard] : offers_) {
        if (!gone_locked(id) && heard.offer.lanes() > 0)
          found.push_back(Worker{id, heard.offer.host(), static_cast<int>(heard.offer.lanes())});
      }
    }
    if (static_cast<int>(found.size()) >= count || Clock::now() >= deadline || interrupted()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (static_cast<int>(found.size()) > count) found.resize(count);
  return found;
}

void WorkerPool::request(std::uint32_t worker, std::uint32_t lane, std::uint32_t session) {
  std::lock_guard lock(mutex_);
  LaneRequest& request = requests_[{worker, lane}];
  request.worker(worker);
  request.lane(lane);
  request.batch(batch_);
  request.session(session);
  request.heartbeat(request.heartbeat() + 1);
  request_writer_.write(request);
}

std::optional<std::string> WorkerPool::lost(std::uint32_t worker, std::uint32_t lane,
                                            std::uint32_t session) {
  std::lock_guard lock(mutex_);
  auto& reported = reported_[{worker, lane}];
  if (reported == session) return std::nullopt;
  std::optional<std::string> reason;
  const auto offer = offers_.find(worker);
  const auto state = states_.find({worker, lane});
  if (state != states_.end() && state->second.session() == session &&
      state->second.condition() == LANE_DIED) {
    reason = state->second.reason();
  } else if (offer == offers_.end() || Clock::now() - offer->second.when > kWorkerSilence) {
    reason = fmt::format("worker stopped answering (silent for {:.1f} s)",
                         std::chrono::duration<double>(kWorkerSilence).count());
  } else if (offer->second.offer.batch() != 0 && offer->second.offer.batch() != batch_) {
    reason = "worker was taken by another batch";
  }
  if (reason) reported = session;
  return reason;
}

void WorkerPool::heartbeat_loop() {
  while (!stopping_) {
    std::this_thread::sleep_for(kWorkerHeartbeat);
    std::lock_guard lock(mutex_);
    for (auto& [slot, request] : requests_) {
      if (request.session() == 0) continue;
      request.heartbeat(request.heartbeat() + 1);
      try {
        request_writer_.write(request);
      } catch (const std::exception& error) {
        // The worker notices the silence and stops the lane; the lane then reports it lost.
        spdlog::warn("lane request to worker {:08x}: {}", slot.first, error.what());
      }
    }
  }
}

void RemoteHost::start(std::uint32_t session) {
  session_ = session;
  pool_.request(worker_.id, lane_, session);
}

std::optional<std::string> RemoteHost::check() {
  return session_ == 0 ? std::nullopt : pool_.lost(worker_.id, lane_, session_);
}

void RemoteHost::stop() {
  pool_.request(worker_.id, lane_, 0);
  session_ = 0;
}

std::string RemoteHost::where() const {
  char id[16];
  std::snprintf(id, sizeof id, "%08x", worker_.id);
  return " on worker " + worker_.host + "/" + id + " slot " + std::to_string(lane_);
}

}  // namespace indisim::batch
