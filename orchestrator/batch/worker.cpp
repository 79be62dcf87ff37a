#include "orchestrator/batch/worker.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <thread>

#include "common/dds/node_support.hpp"
#include "orchestrator/batch/lane.hpp"
#include "orchestrator/batch/worker_protocol.hpp"

namespace indisim::batch {

using Clock = std::chrono::steady_clock;

namespace {

// Children told to shut down exit within ~0.3 s; the wait stays well below kWorkerSilence, so the
// offer never falls silent while a lane stops.
constexpr double kShutdownGrace_s = 1.0;

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace

Worker::Worker(WorkerOptions options)
    : options_(std::move(options)),
      id_(dds::draw_session_id()),
      host_(host_name()),
      participant_(dds::ParticipantOptions{options_.domain, 0, "worker", false}, kWorkerPartition),
      offer_writer_(participant_, participant_.topic<WorkerOfferPubSubType>(), "status"),
      state_writer_(participant_, participant_.topic<LaneStatePubSubType>(), "status"),
      slots_(static_cast<std::size_t>(options_.lanes)) {
  request_reader_ = std::make_unique<dds::Reader<LaneRequest>>(
      participant_, participant_.topic<LaneRequestPubSubType>(), "status", dispatcher_,
      [this](const LaneRequest& request) { on_request(request); });
  offer_.worker(id_);
  offer_.host(host_);
  offer_.lanes(static_cast<std::uint32_t>(options_.lanes));
  for (std::uint32_t lane = 0; lane < slots_.size(); ++lane)
    publish_state(lane, 0, LANE_STOPPED, "");
  publish_offer();
}

Worker::~Worker() {
  for (std::uint32_t lane = 0; lane < slots_.size(); ++lane) stop_slot(lane, kShutdownGrace_s);
  dispatcher_.stop();
  request_reader_.reset();
}

void Worker::on_request(const LaneRequest& request) {
  if (request.worker() != id_ || request.lane() >= slots_.size()) return;
  std::lock_guard lock(mutex_);
  requests_[request.lane()] = Heard{request, Clock::now()};
}

void Worker::publish_state(std::uint32_t lane, std::uint32_t session, LaneCondition condition,
                           const std::string& reason) {
  LaneState state;
  state.worker(id_);
  state.lane(lane);
  state.session(session);
  state.condition(condition);
  state.reason(reason);
  state_writer_.write(state);
}

void Worker::publish_offer() {
  offer_.batch(batch_);
  offer_.heartbeat(offer_.heartbeat() + 1);
  offer_writer_.write(offer_);
  last_offer_ = Clock::now();
}

void Worker::stop_slot(std::uint32_t lane, double grace_s) {
  Slot& slot = slots_[lane];
  if (!slot.supervisor) return;
  stop_lane_components(*slot.supervisor, grace_s);
  slot.supervisor.reset();
}

void Worker::step() {
  std::map<std::uint32_t, Heard> requests;
  {
    std::lock_guard lock(mutex_);
    requests = requests_;
  }
  const auto now = Clock::now();
  // A live request of the batch served (or, when free, of any batch) names each slot's session.
  auto wanted = [&](std::uint32_t lane) -> std::uint32_t {
    const auto found = requests.find(lane);
    if (found == requests.end() || now - found->second.when > kWorkerSilence) return 0;
    const LaneRequest& request = found->second.request;
    return request.batch() == batch_ ? request.session() : 0;
  };
  if (batch_ == 0) {
    for (const auto& [lane, heard] : requests) {
      if (heard.request.session() != 0 && now - heard.when <= kWorkerSilence) {
        batch_ = heard.request.batch();
        spdlog::info("serving batch {:08x}", batch_);
        publish_offer();
        break;
      }
    }
  }
  bool busy = false;
  for (std::uint32_t lane = 0; lane < slots_.size(); ++lane) {
    Slot& slot = slots_[lane];
    const std::uint32_t session = batch_ == 0 ? 0 : wanted(lane);
    busy = busy || session != 0;
    if (slot.session != session) {
      if (slot.supervisor) {
        stop_slot(lane, kShutdownGrace_s);
        spdlog::info("lane {}: stopped session {:08x}", lane, slot.session);
      }
      slot.session = session;
      if (session != 0) {
        slot.supervisor = std::make_unique<orchestrator::ProcessSupervisor>();
        spawn_lane_components(*slot.supervisor, session, options_.domain, options_.log_dir,
                              "lane" + std::to_string(lane), LaneMode::processes);
        spdlog::info("lane {}: started session {:08x}", lane, session);
        publish_state(lane, session, LANE_RUNNING, "");
      } else {
        publish_state(lane, 0, LANE_STOPPED, "");
      }
    } else if (slot.supervisor) {
      if (const auto death = slot.supervisor->check()) {
        // The rest of the lane goes too: the batch restarts it under a new session.
        spdlog::warn("lane {}: {}", lane, *death);
        stop_slot(lane, 0.2);
        publish_state(lane, session, LANE_DIED, *death);
      }
    }
  }
  if (batch_ != 0 && !busy) {
    spdlog::info("batch {:08x} released its lanes", batch_);
    batch_ = 0;
    publish_offer();
  }
  if (now - last_offer_ >= kWorkerHeartbeat) publish_offer();
}

void Worker::serve(const std::function<bool()>& stop) {
  spdlog::info("worker {:08x} on {} offers {} lanes on domain {}", id_, host_, options_.lanes,
               options_.domain);
  while (!stop()) {
    step();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (std::uint32_t lane = 0; lane < slots_.size(); ++lane) stop_slot(lane, kShutdownGrace_s);
  spdlog::info("worker {:08x} stopping", id_);
}

}  // namespace indisim::batch
