#include "orchestrator/batch/in_process_lane.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "idl/LaneOrderPubSubTypes.h"
#include "orchestrator/batch/batch_spec.hpp"
#include "orchestrator/batch/run_resolution.hpp"
#include "orchestrator/exit_codes.hpp"
#include "orchestrator/in_process_components.hpp"

namespace indisim::batch {
namespace {

std::vector<NamedValue> named_values(const std::vector<std::pair<std::string, double>>& values) {
  std::vector<NamedValue> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    out[i].name(values[i].first);
    out[i].value(values[i].second);
  }
  return out;
}

std::vector<std::pair<std::string, double>> pairs(const std::vector<NamedValue>& values) {
  std::vector<std::pair<std::string, double>> out;
  out.reserve(values.size());
  for (const auto& value : values) out.emplace_back(value.name(), value.value());
  return out;
}

// The lane process's end of the channel: the batch's orders, queued for the main loop, and the
// results it answers with. Its reader runs on a dispatcher of its own, in the listener, so that
// it can go before the session's nodes (their dispatcher stops first) while their participant
// is still there.
class LaneServer {
 public:
  explicit LaneServer(dds::Participant& participant)
      : result_writer_(participant, participant.topic<LaneResultPubSubType>(), "control") {
    order_reader_ = std::make_unique<dds::Reader<LaneOrder>>(
        participant, participant.topic<LaneOrderPubSubType>(), "control", dispatcher_,
        [this](const LaneOrder& order) {
          std::lock_guard lock(mutex_);
          orders_.push_back(order);
        });
  }
  ~LaneServer() {
    dispatcher_.stop();
    order_reader_.reset();
  }

  std::deque<LaneOrder> take_orders() {
    std::lock_guard lock(mutex_);
    return std::exchange(orders_, {});
  }

  void answer(LaneResult& result) {
    result_writer_.write(result);
    // The batch has taken it once acknowledged: the instance then holds no writer memory.
    result_writer_.forget(result);
  }
  /// Unregisters the answered runs whose results were acknowledged meanwhile.
  void forget_acknowledged() { result_writer_.forget_acknowledged(); }

 private:
  dds::Writer<LaneResult> result_writer_;
  dds::Dispatcher dispatcher_{dds::Dispatcher::Mode::inline_in_listener};
  std::unique_ptr<dds::Reader<LaneOrder>> order_reader_;
  std::mutex mutex_;
  std::deque<LaneOrder> orders_;
};

}  // namespace

LaneResult lane_result_of(const dds::RunKey& key, const orchestrator::RunResult& result) {
  LaneResult out;
  out.session(key.session);
  out.run(key.run);
  out.status(std::string(orchestrator::to_string(result.status)));
  out.reason(result.reason);
  out.output_failed(result.output_failed);
  out.steps(result.steps);
  out.crashed(result.crashed);
  out.wall_time_s(result.wall_time_s);
  out.startup_s(result.startup_s);
  out.rms(named_values(result.rms));
  out.max_abs(named_values(result.max_abs));
  out.controller(named_values(result.controller));
  out.summary_json(result.to_json());
  return out;
}

orchestrator::RunResult row_result_of(const LaneResult& result) {
  orchestrator::RunResult out;
  out.status =
      orchestrator::run_status_named(result.status()).value_or(orchestrator::RunStatus::failed);
  out.reason = result.reason();
  out.output_failed = result.output_failed();
  out.steps = result.steps();
  out.crashed = result.crashed();
  out.wall_time_s = result.wall_time_s();
  out.startup_s = result.startup_s();
  out.rms = pairs(result.rms());
  out.max_abs = pairs(result.max_abs());
  out.controller = pairs(result.controller());
  return out;
}

int serve_in_process_lane(const InProcessLaneOptions& options,
                          const std::atomic<int>& interrupt_signal) {
  const BatchSpec spec = load_batch_file(options.batch_file);
  orchestrator::SessionNodes nodes({options.domain, options.session, true, {}, {}});
  auto server = std::make_unique<LaneServer>(nodes.participant());
  orchestrator::OrchestratorNode& orchestrator = nodes.orchestrator();
  spdlog::info("lane serving domain {} session {:08x}", options.domain, options.session);
  bool stopped = false;
  while (interrupt_signal == 0 && !stopped) {
    // The orchestrator's poll watches the runs' timeouts; a run's steps never wait for it.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    for (const LaneOrder& order : server->take_orders()) {
      if (order.command() == LANE_STOP) {
        stopped = true;
        break;
      }
      const dds::RunKey key{order.session(), order.run()};
      try {
        // Resolved here, on this thread, while the dispatcher steps the other runs.
        auto s = resolve_validated(spec, spec.point(order.run()), order.text_hash());
        orchestrator.start(
            orchestrator::RunSpec{key, std::move(s), order.trace_file(), 0, order.run_id()});
      } catch (const config::ConfigError& error) {
        LaneResult refused;
        refused.session(key.session);
        refused.run(key.run);
        refused.status(std::string(orchestrator::to_string(orchestrator::RunStatus::failed)));
        refused.configuration_error(error.reason());
        refused.configuration_key(error.key_path());
        server->answer(refused);
      }
    }
    for (const auto& [key, result] : orchestrator.poll()) {
      LaneResult answer = lane_result_of(key, result);
      server->answer(answer);
    }
    server->forget_acknowledged();
  }
  spdlog::info("lane stopping");
  server.reset();
  nodes.shut_down();
  return interrupt_signal == SIGINT ? kExitInterrupted : kExitCompleted;
}

}  // namespace indisim::batch
